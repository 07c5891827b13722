// p(tau): probability density of waiting times on logarithmic bins, and the exponent D of
// p(tau) ~ tau^D by least squares on log10 p against log10 tau over the non-empty bins
// (the paper's way).
//
// Bin edges: e_k = tau_lo 10^(k / b), k = 0, 1, ..., with tau_lo the smallest waiting time
// and b bins per decade, up to the first edge above the largest. Density in bin k:
// count_k / (n (e_{k+1} - e_k)); bin centre: the geometric mean sqrt(e_k e_{k+1}).
#pragma once

#include <cstddef>
#include <vector>

namespace sandpile {

struct WaitingTimeDensity {
  std::vector<double> bin_lower, bin_upper, bin_centre, density;
  std::vector<long> count;
  double D_lsq = 0, D_lsq_stderr = 0;
  std::size_t fit_bins = 0;
};

// Throws std::invalid_argument if there are no waiting times; D_lsq needs >= 2 non-empty bins
// with tau >= fit_tau_min (else D_lsq is NaN).
WaitingTimeDensity waiting_time_density(const std::vector<double> &tau,
                                        std::size_t bins_per_decade = 5, double fit_tau_min = 0);

} // namespace sandpile
