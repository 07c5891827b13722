/* -*- c++ -*- ----------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   compute sandpile/top: the pile (discs of the group touching any other
   disc), its top (x_top, y_top), the kinetic energies K_l, K_r of the
   pile discs left and right of the central strip, the number of pile
   discs and the atom ID of the top disc.
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_SANDPILE_TOP_H
#define LMP_COMPUTE_SANDPILE_TOP_H

#include "compute.h"

namespace LAMMPS_NS {

class ComputeSandpileTop : public Compute {
public:
  // the entries of the global vector, in order (c_ID[1] ... c_ID[6] in input scripts)
  enum { X_TOP, Y_TOP, K_LEFT, K_RIGHT, N_PILE, TOP_ID, VECTOR_LENGTH };

  ComputeSandpileTop(class LAMMPS *, int, char **);
  ~ComputeSandpileTop() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void setup() override;
  void compute_vector() override;
  double memory_usage() override;

  // y_top now, for fix sandpile/feed: computes the whole vector at this step
  double measure_y_top();

private:
  double strip_half_width; // w: K_l sums pile discs with x < x0 - w, K_r those with x > x0 + w
  double centre_x;         // x0: the centre line of the strip (keyword x0, default 0)
  class NeighList *list;   // occasional full list
  int *in_contact;         // per owned disc: touches another disc
  int maxlocal;
  int pair_list_ok;  // 1: the pair style is granular (its list covers contacts)
  int setup_pending; // 1: a run was set up since the occasional list was last built
  int first_init;

  void check_cutoff();
  void mark_contacts();
  bool pair_list_usable() const;
};

} // namespace LAMMPS_NS

#endif
