/* -*- c++ -*- ----------------------------------------------------------
   sandpile-top: LAMMPS plugin for the sandpile of C. Urabe,
   J. Phys. Soc. Jpn. 74, 2475 (2005).

   What fix sandpile/feed and compute sandpile/top both need: the checks
   of the system they run on and the largest disc of each atom type.
------------------------------------------------------------------------- */

#ifndef LMP_SANDPILE_UTILS_H
#define LMP_SANDPILE_UTILS_H

#include <string>
#include <vector>

namespace LAMMPS_NS {

class LAMMPS;

namespace SandpileUtils {

// stop with an error naming `style` (e.g. "fix sandpile/feed") unless the
// system is one of 2d discs: dimension 2, atom_style sphere (radius, rmass,
// omega), atom IDs
void check_disc_system(LAMMPS *lmp, const std::string &style);

// the largest radius of each atom type over all ranks: element t for type
// t = 1 ... ntypes, 0 for a type without atoms; element 0 is unused
std::vector<double> largest_radius_per_type(LAMMPS *lmp);

} // namespace SandpileUtils
} // namespace LAMMPS_NS

#endif
