// The phase of events in the feed cycle: is a series of events locked to the releases?
//
// For releases at t = k T (the reference DEM's, on its run clock), an event at t has the phase phi
// = ((t - offset) mod T) / T after the last release; offset is dt/2 for events known only to a
// sample (the middle of the sample's interval). The resultant length R = |mean exp(2 pi i phi)| is
// 0 for phases spread evenly over the cycle and 1 for all at one phase; for events independent of
// the feed, n R^2 is asymptotically exponential (Rayleigh's test, p ~ exp(-n R^2)). A phase
// resolved only to dt / T of the cycle (T = 2 with dt = 1: two phases) still gives R, on those
// phases.
#pragma once

#include <cstddef>
#include <vector>

namespace sandpile {

struct FeedPhase {
  std::size_t events = 0;
  double resultant = 0;               // R in [0, 1]
  double mean_phase = 0;              // arg of the resultant / 2 pi, in [0, 1)
  double rayleigh_p = 0;              // exp(-n R^2) (large-n form), NaN without events
  std::vector<std::size_t> histogram; // `bins` equal bins of phi in [0, 1)
};

// The feed phase of `times` for releases at t = k T; `offset` is subtracted from every time
// first (dt/2 for events known to a sample). Throws std::invalid_argument unless T > 0 and
// bins >= 1.
FeedPhase feed_phase(const std::vector<double> &times, double T, double offset = 0,
                     std::size_t bins = 10);

} // namespace sandpile
