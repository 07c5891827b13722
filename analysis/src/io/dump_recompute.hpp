// The time series recomputed from LAMMPS dumps (sandpile-analyze recompute): every snapshot's
// x_top, y_top, n_pile, top_id, K_l and K_r by the pile rule of SPEC section 2, the same code as
// the engines (sandpile::measure_pile).
#pragma once

#include <sandpile/series.hpp>

#include <string>
#include <utility>
#include <vector>

namespace sandpile {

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
