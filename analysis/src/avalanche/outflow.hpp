// Avalanches of the outflow: discs leaving the pile over the floor's edges, counted by the
// reference DEM's n_removed column (docs/analysis.md, "Avalanches of the outflow").
//
// Why a second definition. The energy rule (avalanches.hpp) sees every landing: a fed disc
// carries m g H onto the pile, so at T >= 20 most energy "avalanches" start one fall time after
// a release and there are more of them than fed discs; and K_l + K_r is summed over the whole
// pile, so a fixed threshold means another thing at every width. The outflow counts discs, not
// energy, and sees only mass that an avalanche carried all the way down a slope; a disc that
// lands and stops adds nothing to it.
//
// The rule: q_i = n_removed(t_i) - n_removed(t_{i-1}) discs left in (t_{i-1}, t_i]. An avalanche
// starts at the first sample with q_i > 0 after a sample with none and ends at the first later
// sample with q_i = 0 (the energy rule with E_on = E_off = 1/2 on q); quiet spells shorter than
// merge_gap do not end one. T_a = t_end - t_start (a multiple of the sampling interval: a burst
// inside one sample has T_a = dt), T_c = the quiet time to the next one, size = the discs it
// carried off. The primary rule merges nothing (merge_gap 0, no parameter); a scan over merge
// gaps gives the sensitivity of T_c / T_a.
//
// Mass balance in a steady state: every fed disc leaves once, so n_avalanches x mean size =
// n_fed, and mean T_a + mean T_c = T x mean size. T_c / T_a therefore carries T through the mean
// size; what is not fixed by the feed is how the outflow is bunched (the size distribution and
// T_a).
//
// Feed locking: the phase of each start after the last release (feed_phase.hpp), with the
// sample's middle, t - dt/2, as its time.
#pragma once

#include "avalanche/avalanches.hpp"
#include "avalanche/feed_phase.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sandpile {

struct OutflowOptions {
  double merge_gap = 0;         // quiet spells shorter than this do not end an avalanche
  std::vector<double> gap_scan; // further merge gaps for the sensitivity scan
  std::size_t blocks = 0;       // jackknife blocks (the run's segments)
  PowerLawMleOptions mle;       // the tails of T_a and T_c
};

struct OutflowScanRow {
  double merge_gap = 0;
  std::size_t count = 0;
  double T_a = 0, T_c = 0, ratio = 0, ratio_block_stderr = 0, mean_size = 0;
};

struct OutflowAvalancheStatistics {
  AvalancheStatistics avalanches; // on q_i (thresholds 1/2), events, T_a, T_c, ratio, blocks
  std::vector<double> sizes;      // discs carried off by each event
  DurationStatistics size;        // their statistics (count, mean, tail, ...)
  double departures = 0;          // discs that left over the series
  double sample_interval = 0;     // dt of the series
  std::optional<double> feed_interval;
  double departures_per_feed = 0, avalanches_per_feed = 0; // NaN without T
  std::optional<FeedPhase> start_phase;                    // of the events' starts (with T)
  std::vector<OutflowScanRow> scan;                        // one row per gap_scan entry
};

// `time` uniformly sampled and strictly increasing, `n_removed` the same length, integers,
// never decreasing. Throws std::invalid_argument naming `what` on bad data or options.
OutflowAvalancheStatistics detect_outflow_avalanches(const std::vector<double> &time,
                                                     const std::vector<double> &n_removed,
                                                     std::optional<double> feed_interval,
                                                     const OutflowOptions &options,
                                                     const std::string &what = "top series");

} // namespace sandpile
