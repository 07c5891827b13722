// Snapshots in LAMMPS's text dump format (custom: id type x y vx vy omegaz radius mass), the
// format the analysis reads from LAMMPS runs, so one reader serves both engines. Frames are
// appended; a checkpoint records the file's size (bytes()), and a run resumed from it cuts the
// file back to that size first (open with keep_bytes), so that the frames since the checkpoint
// (and a frame a killed run left half-written) are written again once, whole.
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
  // Throws std::runtime_error naming the file. keep_bytes >= 0 (append only): the file is cut
  // to that size first; a file shorter than that is refused (frames lost since the checkpoint),
  // a missing one started anew. Returns the bytes cut off (0 if none).
  long open(const std::string &path, bool append, long keep_bytes = -1);
  // The bytes written so far (every frame is flushed whole).
  long bytes() const;
  bool is_open() const { return file_ != nullptr; }
  void write_frame(long step, const Discs &d);

private:
  std::FILE *file_ = nullptr;
  std::string path_;
};

} // namespace sandpile::dem
