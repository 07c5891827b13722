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
  ComputeSandpileTop(class LAMMPS *, int, char **);
  ~ComputeSandpileTop() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_vector() override;

  // compute_vector() with a choice: allow_pair_list = false forces the occasional list
  // (for callers between the position update and the reneighboring of a step)
  void measure(bool allow_pair_list);

private:
  double strip_half_width; // w: K_l sums pile discs with x < -w, K_r those with x > w
  class NeighList *list;   // occasional full list
  int *in_contact;         // per owned disc: touches another disc
  int maxlocal;
  int pair_list_ok; // 1: the pair style is granular (its list covers contacts)
  int first_init;

  void check_cutoff();
  void mark_contacts(bool allow_pair_list);
  bool pair_list_usable() const;
};

} // namespace LAMMPS_NS

#endif
