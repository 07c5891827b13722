// A LAMMPS data file of a state, for LAMMPS to start from exactly these discs.
#include "io/lammps_data.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "io/checkpoint_file.hpp"

namespace sandpile::dem {

void write_lammps_data(const std::string &path, const Discs &d, int atom_types, double time)
{
  constexpr double pi = 3.14159265358979323846;
  double xlo = -45.0, xhi = 45.0, ylo = -3.0, yhi = 30.0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    xlo = std::min(xlo, d.x[k] - 2.0);
    xhi = std::max(xhi, d.x[k] + 2.0);
    ylo = std::min(ylo, d.y[k] - 2.0);
    yhi = std::max(yhi, d.y[k] + 2.0);
  }
  std::ostringstream os;
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "LAMMPS data file: sandpile-dem state at t = %.17g\n\n%zu atoms\n%d atom types\n\n"
                "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n",
                time, d.size(), atom_types, xlo, xhi, ylo, yhi);
  os << buf;
  for (std::size_t k = 0; k < d.size(); ++k) {
    const double r = d.radius[k];
    const double density = d.mass[k] / (4.0 * pi / 3.0 * r * r * r);
    std::snprintf(buf, sizeof buf, "%ld %d %.17g %.17g %.17g %.17g 0\n", d.id[k], d.type[k],
                  2.0 * r, density, d.x[k], d.y[k]);
    os << buf;
  }
  os << "\nVelocities\n\n";
  for (std::size_t k = 0; k < d.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%ld %.17g %.17g 0 0 0 %.17g\n", d.id[k], d.vx[k], d.vy[k],
                  d.omega[k]);
    os << buf;
  }
  write_file_atomically(path, os.str());
}

} // namespace sandpile::dem
