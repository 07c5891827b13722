// The KS p-value of a fitted power-law tail by the semi-parametric bootstrap.
#include "fit/power_law_bootstrap.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

namespace sandpile {

namespace {

// Uniform in [0, 1) from the top 53 bits: the same numbers on every platform (the standard
// distributions' algorithms are implementation-defined).
double uniform01(std::mt19937_64 &rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

} // namespace

void draw_semi_parametric_set(const std::vector<double> &body, double tail_fraction, double x_min,
                              double exponent, std::mt19937_64 &rng, std::vector<double> &out)
{
  const double inverse_exponent = -1.0 / (exponent - 1.0);
  for (auto &x : out) {
    if (body.empty() || uniform01(rng) < tail_fraction) {
      // Inverse CDF of p(x) = (a-1)/x_min (x/x_min)^-a; 1 - u is in (0, 1].
      x = x_min * std::pow(1.0 - uniform01(rng), inverse_exponent);
    } else {
      const auto k = static_cast<std::size_t>(uniform01(rng) * static_cast<double>(body.size()));
      x = body[std::min(k, body.size() - 1)];
    }
  }
}

PowerLawBootstrap power_law_ks_bootstrap(const std::vector<double> &values, const PowerLawMle &fit,
                                         const PowerLawMleOptions &mle_options,
                                         const PowerLawBootstrapOptions &options)
{
  if (options.sets == 0) throw std::invalid_argument("power-law bootstrap: 0 synthetic sets");
  std::vector<double> body; // the data below x_min, resampled uniformly
  std::size_t n = 0;
  for (const double v : values)
    if (v > 0) {
      ++n;
      if (v < fit.x_min) body.push_back(v);
    }
  if (n != fit.n_total || n - body.size() != fit.n_tail)
    throw std::invalid_argument("power-law bootstrap: the fit (" + std::to_string(fit.n_total) +
                                " values, " + std::to_string(fit.n_tail) +
                                " in the tail) is not a fit of these " + std::to_string(n) +
                                " values");
  const double tail_fraction = static_cast<double>(fit.n_tail) / static_cast<double>(n);

  PowerLawBootstrap out;
  out.seed = options.seed;
  out.ks_distances.reserve(options.sets);
  std::mt19937_64 rng(options.seed);
  std::vector<double> synthetic(n);
  for (std::size_t set = 0; set < options.sets; ++set) {
    draw_semi_parametric_set(body, tail_fraction, fit.x_min, fit.exponent, rng, synthetic);
    double ks = 0;
    try {
      ks = fit_power_law_mle(synthetic, mle_options).ks_distance;
    } catch (const std::invalid_argument &) {
      continue;
    }
    out.ks_distances.push_back(ks);
    if (ks >= fit.ks_distance) ++out.at_least_as_far;
  }
  out.sets = out.ks_distances.size();
  out.p_value = out.sets > 0
                    ? static_cast<double>(out.at_least_as_far) / static_cast<double>(out.sets)
                    : std::nan("");
  return out;
}

} // namespace sandpile
