// Reader for LAMMPS `dump custom` text files, and the recomputation of the pile observables
// (x_top, y_top, n_pile, K_l, K_r with sandpile::measure_pile, SPEC section 2) from them.
//
// Each snapshot: ITEM: TIMESTEP, [ITEM: TIME, ITEM: UNITS,] ITEM: NUMBER OF ATOMS, ITEM: BOX
// BOUNDS (3 lines), ITEM: ATOMS <columns>, then one line per atom. Columns are found by name
// from the ITEM: ATOMS header: id, type, x (or xu, or scaled xs/xsu), y (yu, ys, ysu), vx, vy,
// omegaz, radius or diameter, and mass (optional: if absent m = (2 r)^2, the project's rho0 =
// 4/pi). Other columns are skipped. Floor discs are those of `floor_type` (default 1).
// Time of a snapshot: ITEM: TIME if present, else timestep * timestep_size.
// Several files are read in order as one sequence; a snapshot with the same timestep as the one
// before is skipped (LAMMPS writes the last step of a run again at the start of the next run);
// a smaller timestep is an error. The file is memory-mapped; numbers are parsed with
// std::from_chars.
#pragma once

#include <sandpile/pile.hpp>
#include <sandpile/series.hpp>

#include <memory>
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
  std::size_t bytes() const;

private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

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
  std::size_t snapshots = 0, skipped_duplicates = 0, bytes = 0;
};

RecomputedSeries recompute_from_dumps(const std::vector<std::string> &paths,
                                      const RecomputeOptions &options);

} // namespace sandpile
