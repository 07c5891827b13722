// Goodness of fit of the power-law tail fitted by fit_power_law_mle: the p-value of its
// Kolmogorov-Smirnov distance by the semi-parametric bootstrap of Clauset, Shalizi and Newman,
// SIAM Rev. 51, 661 (2009), section 4.1. Each synthetic set has as many values as the data
// (n); each value is, with probability n_tail / n, drawn from the fitted power law
// (x_min, a_hat), and otherwise drawn uniformly from the data below x_min. Every synthetic set
// is fitted like the data, its own x_min scan included (with a fixed x_min only the exponent is
// refitted), and p = the fraction of sets whose KS distance is >= the data's.
//
// The generator is std::mt19937_64 (its output is fixed by the C++ standard) turned into
// uniforms as (r >> 11) 2^-53, so a seed gives the same synthetic sets on every platform.
// p is a multiple of 1/sets; its Monte Carlo standard error is sqrt(p (1 - p) / sets).
#pragma once

#include "fit/power_law_mle.hpp"

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace sandpile {

struct PowerLawBootstrapOptions {
  std::size_t sets = 500; // synthetic data sets (0: no bootstrap)
  std::uint64_t seed = 1;
};

struct PowerLawBootstrap {
  double p_value = 0;              // fraction of synthetic sets with KS distance >= the data's
  std::size_t sets = 0;            // synthetic sets fitted
  std::size_t at_least_as_far = 0; // of them, with KS distance >= the data's
  std::uint64_t seed = 0;
  std::vector<double> ks_distances; // the synthetic sets' KS distances, in order of drawing
};

// One synthetic set, out.size() values: each is, with probability tail_fraction (always if
// `body` is empty), x_min (1 - u)^(-1/(exponent - 1)) with u uniform in [0, 1), else a value of
// `body` chosen uniformly.
void draw_semi_parametric_set(const std::vector<double> &body, double tail_fraction, double x_min,
                              double exponent, std::mt19937_64 &rng, std::vector<double> &out);

// `values` are the data `fit` was fitted to (non-positive values are ignored, as by the fit),
// `mle_options` the options of that fit (min_tail, candidates, fixed x_min), reused for every
// synthetic set. Throws std::invalid_argument if options.sets == 0 or the fit does not belong
// to the values (n_total differs). A synthetic set that cannot be fitted (all its values
// equal: possible only if the data below x_min are all equal and no value is drawn from the
// power law) is left out of `sets`.
PowerLawBootstrap power_law_ks_bootstrap(const std::vector<double> &values, const PowerLawMle &fit,
                                         const PowerLawMleOptions &mle_options,
                                         const PowerLawBootstrapOptions &options);

} // namespace sandpile
