// Reader for LAMMPS `dump custom` text files (the sequence of several files is
// io/dump_sequence.hpp, the recomputation of the pile observables from them
// io/dump_recompute.hpp).
//
// Each snapshot, in the order LAMMPS writes it (header_item of its dump_custom.cpp and
// dump_atom.cpp): [ITEM: UNITS (dump_modify units yes; the file's first snapshot),] [ITEM: TIME
// (dump_modify time yes),] ITEM: TIMESTEP, ITEM: NUMBER OF ATOMS, ITEM: BOX BOUNDS (3 lines),
// ITEM: ATOMS <columns>, then one line per atom. Columns are found by name
// from the ITEM: ATOMS header: id, type, x (or xu, or scaled xs/xsu), y (yu, ys, ysu), vx, vy,
// omegaz, radius or diameter, and mass (optional: if absent m = (2 r)^2, the project's rho0 =
// 4/pi). Other columns are skipped. Floor discs are those of `floor_type` (default 1); the
// snapshot keeps every disc's type too. Every value must be finite, every radius > 0, and
// every position within +-1e300 (so that its span is a finite double, as the pile rule needs;
// scaled coordinates are checked scaled).
// Time of a snapshot: ITEM: TIME if present, else timestep * timestep_size.
// Several files are read in order as one sequence; a snapshot with the same timestep as the one
// before is skipped (LAMMPS writes the last step of a run again at the start of the next run);
// a smaller timestep is an error. A plain file is memory-mapped; a gzip-compressed one (by its
// magic bytes: LAMMPS's `dump custom/gz`, or gzip) is decompressed through zlib as it is read,
// with the same errors and line numbers. Numbers are parsed with the fast path of
// io/fast_number.hpp (bit-identical to std::from_chars).
#pragma once

#include <sandpile/pile.hpp>
#include <sandpile/series.hpp>

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sandpile {

class DumpError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

struct DumpSnapshot {
  long timestep = 0;
  double time = 0;
  bool has_time = false;
  DiscState discs;
  std::vector<long> type; // the atom type of disc i, as the dump gives it
};

// Streams the snapshots of one dump file. Throws DumpError("<file>:<line>: <problem>").
class DumpReader {
public:
  DumpReader(const std::string &path, int floor_type = 1);
  ~DumpReader();
  DumpReader(const DumpReader &) = delete;
  DumpReader &operator=(const DumpReader &) = delete;
  // Reads the next snapshot into `snap`; false at the end of the file.
  bool next(DumpSnapshot &snap);
  std::size_t bytes() const;      // size of the file on disk
  std::size_t text_bytes() const; // dump text read so far (decompressed, for a gzip file)
  bool compressed() const;
  // Most significant digits of a non-floor disc's x or y in the file's first snapshot with at
  // least low_precision_min_atoms non-floor discs (0 before such a snapshot is read). The floor
  // discs do not count: they sit at exactly representable positions in any format.
  int coordinate_digits() const;
  // That snapshot has no such coordinate with more than low_precision_digits significant
  // digits: written with LAMMPS's default %g. False until such a snapshot is read.
  bool low_precision() const;
  static constexpr int low_precision_digits = 6;
  static constexpr std::size_t low_precision_min_atoms = 20;

private:
  bool read_snapshot(DumpSnapshot &snap);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

} // namespace sandpile
