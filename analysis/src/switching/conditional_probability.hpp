// P(K = -1 | x_top) on bins of x_top, from the samples of x_top and K taken at common times.
//
// x_top (every 1 t.u.) and K (every 0.1 t.u.) are matched by time: a K sample belongs to an
// x_top sample if their times differ by less than half the finer interval. Bins: `bins`
// equal-width bins over [min x_top, max x_top] of the matched samples (the last bin closed).
// Per bin: count, P = (number with K = -1) / count, and the binomial standard error
// sqrt(P (1 - P) / count).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sandpile {

struct ConditionalProbability {
  std::vector<double> bin_lower, bin_upper, bin_centre, probability, stderr_;
  std::vector<long> count;
  std::size_t matched_samples = 0;
};

// Throws std::invalid_argument if no times match.
ConditionalProbability probability_K_minus_given_x_top(const std::vector<double> &top_time,
                                                       const std::vector<double> &x_top,
                                                       const std::vector<double> &k_time,
                                                       const std::vector<std::int8_t> &k,
                                                       std::size_t bins = 20);

} // namespace sandpile
