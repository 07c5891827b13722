// Continuous power law p(x) = (a - 1) / x_min (x / x_min)^(-a) for x >= x_min, fitted by
// maximum likelihood with x_min chosen to minimise the Kolmogorov-Smirnov distance between the
// empirical and the fitted tail distribution (Clauset, Shalizi and Newman, SIAM Rev. 51, 661
// (2009), eqs. 3.1, 3.7 and section 3.3):
//   a_hat = 1 + n / sum_i ln(x_i / x_min),  sigma = (a_hat - 1) / sqrt(n).
// In the paper's notation p(tau) ~ tau^D, so D = -a_hat.
#pragma once

#include <cstddef>
#include <vector>

namespace sandpile {

struct PowerLawMleOptions {
  std::size_t min_tail = 10;         // smallest tail (n >= x_min) considered for x_min
  std::size_t max_candidates = 2000; // x_min candidates: the distinct values, thinned to this
  double fixed_x_min = 0;            // > 0: use this x_min, no KS scan
};

struct PowerLawMle {
  double exponent = 0;        // a_hat (p ~ x^-a)
  double exponent_stderr = 0; // (a_hat - 1) / sqrt(n_tail)
  double x_min = 0;
  double ks_distance = 0;
  std::size_t n_tail = 0;
  std::size_t n_total = 0;
};

// Throws std::invalid_argument if fewer than min_tail positive values (or all equal).
PowerLawMle fit_power_law_mle(std::vector<double> values, const PowerLawMleOptions &options = {});

} // namespace sandpile
