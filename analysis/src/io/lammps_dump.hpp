// Reader for LAMMPS `dump custom` text files, and the recomputation of the pile observables
// (x_top, y_top, n_pile, K_l, K_r with sandpile::measure_pile, SPEC section 2) from them.
//
// Each snapshot: ITEM: TIMESTEP, [ITEM: TIME, ITEM: UNITS,] ITEM: NUMBER OF ATOMS, ITEM: BOX
// BOUNDS (3 lines), ITEM: ATOMS <columns>, then one line per atom. Columns are found by name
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

// Time of a snapshot: ITEM: TIME if the dump has it, else timestep * timestep_size.
double snapshot_time(const DumpSnapshot &snap, double timestep_size);

// The snapshots of several dump files read in order as one sequence: a snapshot with the same
// timestep as the one before is skipped (LAMMPS writes the last step of a run again at the
// start of the next run); a smaller timestep, and a file without a snapshot, are errors.
class DumpSequence {
public:
  explicit DumpSequence(std::vector<std::string> paths, int floor_type = 1);
  // The next snapshot of the sequence into `snap`; false after the last file.
  bool next(DumpSnapshot &snap);
  const std::string &path() const; // the file of the snapshot next() returned last
  std::size_t snapshots() const { return snapshots_; }
  std::size_t skipped_duplicates() const { return skipped_duplicates_; }
  std::size_t bytes() const;      // on disk, of the files opened so far
  std::size_t text_bytes() const; // of dump text, likewise
  // The file names joined by ", " (for messages).
  std::string describe() const;
  // One warning per file whose coordinates were written with too few digits (see
  // DumpReader::low_precision), for the caller to print.
  const std::vector<std::string> &warnings() const { return warnings_; }

private:
  std::vector<std::string> paths_;
  int floor_type_;
  std::size_t file_ = 0, in_file_ = 0, snapshots_ = 0, skipped_duplicates_ = 0;
  bool precision_warned_ = false; // the current file's precision warning is given
  std::size_t bytes_done_ = 0, text_bytes_done_ = 0;
  std::unique_ptr<DumpReader> reader_;
  bool have_previous_ = false;
  long previous_ = 0;
  std::vector<std::string> warnings_;
};

// The warning for a dump whose coordinates have at most `digits` significant digits.
std::string low_precision_warning(const std::string &path, int digits);

// Which snapshot `snapshot` and `movie` draw: a timestep, a time, or (neither) the last one.
struct SnapshotChoice {
  std::optional<long> timestep;
  std::optional<double> time; // matched within 1e-6 max(1, |time|)
  double timestep_size = 1e-3;
  int floor_type = 1;
};

struct ChosenSnapshot {
  DumpSnapshot snapshot;
  double time = 0;
  std::string path;                  // the file it is in
  std::size_t index = 0;             // 0-based position in the sequence
  std::size_t snapshots = 0;         // snapshots read to find it (all of them for the last one)
  std::vector<std::string> warnings; // dumps written with too few digits (DumpSequence)
};

// Throws DumpError naming the files and the snapshots they hold if there is no such snapshot.
ChosenSnapshot choose_snapshot(const std::vector<std::string> &paths, const SnapshotChoice &choice);

// The time series written beside a dump by the same run, to take its parameters (T, H) from:
// for "<prefix>.<ext>" or "<prefix>.<ext>.gz" (e.g. run.dump, run.dump.gz), the first of
// <prefix>.top.txt, .top.h5, .energy.txt, .energy.h5 that exists; empty if none does.
std::string neighbour_series_path(const std::string &dump_path);

struct RecomputeOptions {
  int floor_type = 1;
  double timestep_size = 1e-3;   // dt, for files without ITEM: TIME
  double strip_half_width = 1.0; // w of K_l (x < -w) and K_r (x > w)
  double top_interval = 0;       // keep top rows at multiples of this time (0: every snapshot)
  double energy_interval = 0;    // likewise for the energy rows
  std::vector<std::pair<std::string, std::string>> parameters; // added to both series
};

struct RecomputedSeries {
  Series top;    // time x_top y_top n_pile top_id
  Series energy; // time K_l K_r
  std::size_t snapshots = 0, skipped_duplicates = 0;
  std::size_t bytes = 0;             // of the files on disk
  std::size_t text_bytes = 0;        // of dump text (more than bytes for gzip files)
  std::vector<std::string> warnings; // dumps written with too few digits (DumpSequence)
};

RecomputedSeries recompute_from_dumps(const std::vector<std::string> &paths,
                                      const RecomputeOptions &options);

} // namespace sandpile
