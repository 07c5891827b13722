// Several runs at once (seeds, a T sweep or an H sweep): alpha of x_top for every run, then a
// table alpha(T) or alpha(H) with one row per distinct value: the mean alpha over the runs at
// that value, the standard deviation over those runs (the spread over runs), the mean
// single-fit standard error and the mean single-segment spread.
#pragma once

#include "run/run_analysis.hpp"

#include <string>
#include <vector>

namespace sandpile {

struct SweepRun {
  std::string top_path;
  double value = 0;                // T or H of the run
  std::size_t skipped_samples = 0; // leading samples dropped by options.skip
  SpectrumResult x_top;
};

struct SweepRow {
  double value = 0;
  std::size_t runs = 0;
  double alpha_mean = 0;
  double alpha_run_sd = 0;      // SD over runs (NaN for one run: undefined)
  double alpha_stderr_mean = 0; // mean of the runs' fit standard errors
  double alpha_segment_sd = 0;  // mean of the runs' single-segment SDs
};

// `by` is "T" or "H". Each entry of `top_paths` is a top series file or a run prefix.
// Throws SeriesError if a run lacks the parameter (and no override is possible).
std::vector<SweepRun> analyze_sweep_runs(const std::vector<std::string> &top_paths,
                                         const std::string &by, const AnalysisOptions &options);
std::vector<SweepRow> sweep_table(const std::vector<SweepRun> &runs);

} // namespace sandpile
