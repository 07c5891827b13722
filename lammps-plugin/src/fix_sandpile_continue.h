/* -*- c++ -*- ----------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   fix sandpile/continue: a run continued from a restart file (or by a
   later run command) goes on as the run that wrote it. At the setup of a
   run LAMMPS computes the forces again, from the full-step velocities
   v(t), where the step that ended the run had computed them from the
   half-step velocities v(t - dt/2) of velocity Verlet, and its pair
   granular truncates each sliding contact's tangential history again at
   the Coulomb limit of those forces: a damped, frictional pile then goes
   on differently from the run that was not split. This fix keeps, per
   disc, the position, velocity, angular velocity, force and torque at the
   end of each run (in restart files too); at the next setup, when every
   disc is where and as fast as it was, it puts back the forces and
   torques of that step and the contact histories as they were before the
   setup's force computation. With "rebuild N" the neighbor lists are also
   rebuilt at every multiple of N steps, so that a run split at such a
   step builds them where the unsplit run does (the setup always builds
   them): the order of the force sums is then the same.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_SANDPILE_CONTINUE_H
#define LMP_FIX_SANDPILE_CONTINUE_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixSandpileContinue : public Fix {
public:
  FixSandpileContinue(class LAMMPS *, int, char **);
  ~FixSandpileContinue() override;
  int setmask() override;
  void init() override;
  void setup_pre_force(int) override;
  void setup(int) override;
  void pre_force(int) override {}
  void pre_exchange() override;
  void post_run() override;

  double memory_usage() override;
  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;

private:
  // per disc: [0] 1 if the state is kept, then x, v, omega, f, torque (3 each)
  static constexpr int NVALUES = 16;
  double **state;
  int rebuild_every;           // > 0: neighbor lists also rebuilt at every multiple of this step
  int restoring;               // 1 from setup_pre_force() to setup() when the state is put back
  std::vector<double> history; // the contact histories before the setup's force computation

  class FixNeighHistory *pair_history();
  void save_history();
  void restore_history();
};

} // namespace LAMMPS_NS

#endif
