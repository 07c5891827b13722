// Snapshots in LAMMPS's text dump format, so that one reader serves both engines.
#include "io/dump_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace sandpile::dem {

DumpFile::~DumpFile()
{
  if (file_) std::fclose(file_);
}

long DumpFile::open(const std::string &path, bool append, long keep_bytes)
{
  long cut = 0;
  struct stat st {};
  if (append && keep_bytes >= 0 && ::stat(path.c_str(), &st) == 0) {
    if (st.st_size < keep_bytes)
      throw std::runtime_error(path + ": the dump holds " + std::to_string(st.st_size) +
                               " bytes, the checkpoint was written when it held " +
                               std::to_string(keep_bytes) +
                               ": frames before the checkpoint are lost (another file?)");
    if (st.st_size > keep_bytes) {
      if (::truncate(path.c_str(), keep_bytes) != 0)
        throw std::runtime_error(path +
                                 ": cannot cut the dump back to its size at the "
                                 "checkpoint (" +
                                 std::string(std::strerror(errno)) + ")");
      cut = static_cast<long>(st.st_size) - keep_bytes;
    }
  }
  file_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!file_) throw std::runtime_error(path + ": cannot open dump file: " + std::strerror(errno));
  path_ = path;
  return cut;
}

long DumpFile::bytes() const
{
  return file_ ? std::ftell(file_) : 0;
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
