// Avalanches from the pile's kinetic energy E(t) = K_l(t) + K_r(t) (the follow-up, C. Urabe,
// arXiv:0706.3432: the surface is characterised by the lifetime of an avalanche, T_a, and the
// time needed to cause one, T_c; docs/analysis.md, "Avalanches", gives the rule and its
// justification).
//
// The rule, with two thresholds E_on > E_off (hysteresis, so that the noise of a decaying
// avalanche around one threshold does not split it):
//   - an avalanche starts at the first sample with E > E_on after the pile was quiet;
//   - it ends at the first later sample with E < E_off; the pile is quiet again from there;
//   - avalanches whose quiet spell between them is shorter than merge_gap are one avalanche;
//   - the series starts in an unknown state: the first avalanche counted starts after the
//     first quiet sample (E < E_off), and an avalanche still running at the end is dropped.
// T_a = t_end - t_start of an avalanche; T_c = t_start of the next - t_end of this one (the quiet
// time the feed needs to set off the next one).
//
// Errors of the means. SD/sqrt(n) treats the events as independent; they are not (a long quiet
// time builds the slope that a long avalanche then empties), so the means also get a block
// error: the observed time is cut into `blocks` equal blocks (the run's M segments), each event
// (its T_a and the T_c that follows it) belongs to the block its start lies in, and the
// delete-one-block jackknife of the pooled mean (and of mean T_c / mean T_a) gives the error.
#pragma once

#include "avalanche/feed_phase.hpp"
#include "fit/power_law_mle.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace sandpile {

struct AvalancheOptions {
  double threshold = 0;      // E_on, energy units (m g d of a disc of diameter 1 = 1); must be > 0
  double end_fraction = 0.5; // E_off = end_fraction * E_on, in (0, 1]
  double merge_gap = 0;      // quiet spells shorter than this (time units) do not end an avalanche
  std::size_t blocks = 0;    // blocks of the jackknife errors (0 or 1: none, the errors NaN)
  PowerLawMleOptions mle;    // the tails of T_a and T_c
};

struct Avalanche {
  double start = 0, end = 0; // times of the first sample above E_on and of the first below E_off
  double peak = 0;           // largest E during it
  double work = 0;           // integral of E over it (energy x time)
};

struct DurationStatistics {
  std::size_t count = 0;
  double mean = 0, mean_stderr = 0, sd = 0, median = 0, max = 0;
  // the mean's delete-one-block jackknife error (NaN: fewer than 2 blocks, or a block without
  // values whose removal leaves none)
  double mean_block_stderr = 0;
  std::optional<PowerLawMle> tail; // p(x) ~ x^-a above x_min (absent: too few values)
};

struct AvalancheStatistics {
  double threshold_on = 0, threshold_off = 0, merge_gap = 0;
  double observed_time = 0;   // the series' length, time units
  double active_fraction = 0; // fraction of that time inside counted avalanches
  std::vector<Avalanche> events;
  std::vector<double> lifetimes; // T_a of each event
  std::vector<double> causing;   // T_c: between the end of event k and the start of event k+1
  DurationStatistics T_a, T_c;
  // mean T_c / mean T_a; its error from the two means' SD/sqrt(n) in quadrature, and its
  // delete-one-block jackknife error (which sees the correlation of T_a and T_c)
  double ratio = 0, ratio_stderr = 0, ratio_block_stderr = 0;
  std::size_t blocks = 0; // of the jackknife (0: none)
  // Of the samples inside counted avalanches, the fraction in which both slopes move (K_l and
  // K_r each above E_off), and what that fraction would be were the two slopes independent
  // (the product of each one's fraction). NaN without the two slopes' series or avalanches.
  double both_slopes = 0, both_slopes_independent = 0;
  // The feed phase of the starts (feed_phase.hpp), when the run's T is known.
  std::optional<FeedPhase> start_phase;
};

// Fills both_slopes and both_slopes_independent of `a` (detected on K_l + K_r at these times).
void measure_both_slopes(AvalancheStatistics &a, const std::vector<double> &time,
                         const std::vector<double> &K_l, const std::vector<double> &K_r);

// `time` strictly increasing and uniformly sampled (sampling is checked by the series reader),
// `energy` the same length, finite and >= 0. Throws std::invalid_argument naming `what` on bad
// options or data.
AvalancheStatistics detect_avalanches(const std::vector<double> &time,
                                      const std::vector<double> &energy,
                                      const AvalancheOptions &options,
                                      const std::string &what = "energy series");

// Mean, standard error of the mean, SD, median and max of `values`, and the MLE tail when
// there are enough values (mean_block_stderr NaN: see block_jackknife).
DurationStatistics duration_statistics(const std::vector<double> &values,
                                       const PowerLawMleOptions &mle);

// The delete-one-block jackknife error from the estimates theta_b, each computed without block b:
// sqrt((B - 1) / B * sum_b (theta_b - mean theta_b)^2). NaN with fewer than 2 estimates or any
// of them NaN.
double jackknife_stderr(const std::vector<double> &leave_one_out);

} // namespace sandpile
