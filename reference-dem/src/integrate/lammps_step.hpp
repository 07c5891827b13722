// The order of one step of the LAMMPS-equivalent mode (velocity Verlet, as LAMMPS orders a
// step), with the flag only this mode has: before the first step, and after a disc was added
// between steps, LAMMPS's setup() evaluates the forces without a history update; then the first
// half kick and drift; insertion of a queued fed disc (LAMMPS inserts in pre_exchange, after the
// drift, with v = 0); rebuild if needed; forces; second half kick.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

#include "archive/binary.hpp"
#include "contact/force_loop.hpp"
#include "contact/lammps_law.hpp"
#include "integrate/stepper_flags.hpp"
#include "model/parameters.hpp"
#include "state/population.hpp"

namespace sandpile::dem {

class LammpsStepper {
public:
  explicit LammpsStepper(const Parameters &p) : law_(LammpsContactLaw::from(p)), dt_(p.dt) {}

  // One step from t to t + dt under gravity (gx, gy). With defer_final the second half kick is
  // left pending (final_pending()), for the next step to do in one pass with its first half
  // kick and drift: only for two steps with nothing between them (Simulation::run_until), the
  // velocities being half a kick short until then.
  void step(Population &population, ForceLoop &forces, double gx, double gy,
            bool defer_final = false);
  bool final_pending() const { return final_pending_; }

  // forces on a disc added between steps are computed before its first kick
  void disc_added(std::size_t) { setup_done_ = false; }
  void discs_compacted(const std::vector<std::size_t> &) {}
  void new_start() { setup_done_ = false; }

  // The checkpoint (integrate/stepper_flags.hpp): whether the setup() evaluation is done, for a
  // run of `discs` discs.
  // (never with a half kick pending: Simulation writes checkpoints only at steps that complete)
  void write_state(BinaryWriter &w) const
  {
    if (final_pending_)
      throw std::logic_error("LammpsStepper: a checkpoint with the second half kick pending");
    StepperFlags{{}, false, setup_done_}.write(w);
  }
  void read_state(BinaryReader &r, std::size_t discs)
  {
    StepperFlags flags;
    flags.read(r, discs);
    setup_done_ = flags.setup_done;
  }

private:
  // a pending second half kick alone (before a setup() evaluation changes the forces)
  void complete(Population &population, double gx, double gy);

  LammpsContactLaw law_;
  double dt_;
  bool setup_done_ = false;    // the setup() force evaluation is done
  bool final_pending_ = false; // the last step's second half kick is not done yet
};

} // namespace sandpile::dem
