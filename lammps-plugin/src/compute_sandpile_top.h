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

private:
  double strip_half_width; // w: K_l sums pile discs with x < -w, K_r those with x > w
  class NeighList *list;

  void check_cutoff();
};

} // namespace LAMMPS_NS

#endif
