// A LAMMPS data file of a state, for LAMMPS to start from exactly these discs.
#include "io/lammps_data.hpp"

#include <sandpile/number.hpp>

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
  // numbers as the project writes them (sandpile/number.hpp: the shortest text that reads back
  // exactly)
  const auto num = sandpile::format_number;
  std::ostringstream os;
  os << "LAMMPS data file: sandpile-dem state at t = " << num(time) << "\n\n"
     << d.size() << " atoms\n"
     << atom_types << " atom types\n\n"
     << num(xlo) << ' ' << num(xhi) << " xlo xhi\n"
     << num(ylo) << ' ' << num(yhi) << " ylo yhi\n-0.5 0.5 zlo zhi\n\nAtoms # sphere\n\n";
  const std::vector<std::size_t> order = d.in_id_order();
  for (std::size_t k : order) {
    const double r = d.radius[k];
    const double density = d.mass[k] / (4.0 * pi / 3.0 * r * r * r);
    os << d.id[k] << ' ' << d.type[k] << ' ' << num(2.0 * r) << ' ' << num(density) << ' '
       << num(d.x[k]) << ' ' << num(d.y[k]) << " 0\n";
  }
  os << "\nVelocities\n\n";
  for (std::size_t k : order)
    os << d.id[k] << ' ' << num(d.vx[k]) << ' ' << num(d.vy[k]) << " 0 0 0 " << num(d.omega[k])
       << '\n';
  write_file_atomically(path, os.str());
}

} // namespace sandpile::dem
