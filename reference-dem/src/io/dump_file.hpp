// Snapshots in LAMMPS's text dump format (custom: id type x y vx vy omegaz radius mass), the
// format the analysis reads from LAMMPS runs, so one reader serves both engines. Frames are
// appended; after a restart the frames since the checkpoint are written again.
#pragma once

#include <cstdio>
#include <string>

#include "model/discs.hpp"

namespace sandpile::dem {

class DumpFile {
public:
  DumpFile() = default;
  DumpFile(const DumpFile &) = delete;
  DumpFile &operator=(const DumpFile &) = delete;
  ~DumpFile();
  // Throws std::runtime_error naming the file.
  void open(const std::string &path, bool append);
  bool is_open() const { return file_ != nullptr; }
  void write_frame(long step, const Discs &d);

private:
  std::FILE *file_ = nullptr;
  std::string path_;
};

} // namespace sandpile::dem
