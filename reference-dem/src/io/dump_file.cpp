// Snapshots in LAMMPS's text dump format, so that one reader serves both engines.
#include "io/dump_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace sandpile::dem {

DumpFile::~DumpFile()
{
  if (file_) std::fclose(file_);
}

void DumpFile::open(const std::string &path, bool append)
{
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!file_) throw std::runtime_error(path + ": cannot open dump file: " + std::strerror(errno));
  path_ = path;
}

void DumpFile::write_frame(long step, const Discs &d)
{
  double xlo = -40.0, xhi = 40.0, ylo = -1.0, yhi = 1.0;
  for (std::size_t k = 0; k < d.size(); ++k) {
    xlo = std::min(xlo, d.x[k] - d.radius[k]);
    xhi = std::max(xhi, d.x[k] + d.radius[k]);
    ylo = std::min(ylo, d.y[k] - d.radius[k]);
    yhi = std::max(yhi, d.y[k] + d.radius[k]);
  }
  std::fprintf(file_,
               "ITEM: TIMESTEP\n%ld\nITEM: NUMBER OF ATOMS\n%zu\nITEM: BOX BOUNDS mm mm pp\n"
               "%.10g %.10g\n%.10g %.10g\n-0.5 0.5\nITEM: ATOMS id type x y vx vy omegaz radius "
               "mass\n",
               step, d.size(), xlo, xhi, ylo, yhi);
  for (std::size_t k : d.in_id_order())
    std::fprintf(file_, "%ld %d %.10g %.10g %.10g %.10g %.10g %.10g %.10g\n", d.id[k], d.type[k],
                 d.x[k], d.y[k], d.vx[k], d.vy[k], d.omega[k], d.radius[k], d.mass[k]);
  if (std::fflush(file_) != 0) throw std::runtime_error(path_ + ": write failed");
}

} // namespace sandpile::dem
