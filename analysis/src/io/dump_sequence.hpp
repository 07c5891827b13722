// Several dump files read in order as one sequence of snapshots, the snapshot `snapshot` and
// `movie` draw, and the series written beside a dump by the same run.
#pragma once

#include "io/lammps_dump.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sandpile {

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

} // namespace sandpile
