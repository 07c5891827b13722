// The maximum-likelihood power-law tail with x_min chosen by the KS distance.
#include "fit/power_law_mle.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sandpile {

namespace {

// Fit on the sorted tail x[start..n) (log_x[i] = ln x[i]): returns a_hat and the KS distance.
// The scan only needs the candidate with the smallest distance, so the distance is computed
// only until it reaches `bound` (then ks >= bound is returned and the candidate loses).
void fit_tail(const std::vector<double> &x, const std::vector<double> &log_x, std::size_t start,
              double bound, double &a, double &ks)
{
  const std::size_t n = x.size() - start;
  const double log_xmin = log_x[start];
  double sum_log = 0;
  for (std::size_t i = start; i < x.size(); ++i) sum_log += log_x[i] - log_xmin;
  if (!(sum_log > 0)) {
    a = std::numeric_limits<double>::infinity();
    ks = 1.0;
    return;
  }
  a = 1.0 + static_cast<double>(n) / sum_log;
  // KS distance: max |S_emp - P_fit| with P(x) = 1 - (x/xmin)^(1-a); compare on both sides of
  // every step of the empirical CDF. Ties share the upper value.
  ks = 0;
  for (std::size_t i = start; i < x.size();) {
    std::size_t k = i;
    while (k + 1 < x.size() && x[k + 1] == x[i]) ++k;
    const double model = -std::expm1((1.0 - a) * (log_x[i] - log_xmin));
    const double below = static_cast<double>(i - start) / static_cast<double>(n);
    const double above = static_cast<double>(k + 1 - start) / static_cast<double>(n);
    ks = std::max(ks, std::max(std::abs(model - below), std::abs(above - model)));
    if (ks >= bound) return;
    i = k + 1;
  }
}

} // namespace

PowerLawMle fit_power_law_mle(std::vector<double> values, const PowerLawMleOptions &options)
{
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !(v > 0); }),
               values.end());
  std::sort(values.begin(), values.end());
  const std::size_t min_tail = std::max<std::size_t>(options.min_tail, 2);
  if (values.size() < min_tail)
    throw std::invalid_argument("power-law MLE: " + std::to_string(values.size()) +
                                " positive values, at least " + std::to_string(min_tail) +
                                " are needed");
  PowerLawMle best;
  best.n_total = values.size();
  best.ks_distance = std::numeric_limits<double>::infinity();

  std::vector<std::size_t> starts; // first index of each distinct value with a big enough tail
  if (options.fixed_x_min > 0) {
    const auto it = std::lower_bound(values.begin(), values.end(), options.fixed_x_min);
    starts.push_back(static_cast<std::size_t>(it - values.begin()));
    if (values.size() - starts.back() < 2)
      throw std::invalid_argument("power-law MLE: fewer than 2 values above the given x_min");
  } else {
    for (std::size_t i = 0; i + min_tail <= values.size(); ++i)
      if (i == 0 || values[i] != values[i - 1]) starts.push_back(i);
    if (starts.size() > options.max_candidates && options.max_candidates > 1) {
      std::vector<std::size_t> thinned;
      for (std::size_t k = 0; k < options.max_candidates; ++k)
        thinned.push_back(starts[k * (starts.size() - 1) / (options.max_candidates - 1)]);
      thinned.erase(std::unique(thinned.begin(), thinned.end()), thinned.end());
      starts.swap(thinned);
    }
  }
  std::vector<double> log_values(values.size());
  std::transform(values.begin(), values.end(), log_values.begin(),
                 [](double v) { return std::log(v); });
  for (const std::size_t start : starts) {
    double a = 0, ks = 0;
    fit_tail(values, log_values, start, best.ks_distance, a, ks);
    if (std::isfinite(a) && ks < best.ks_distance) {
      best.ks_distance = ks;
      best.exponent = a;
      best.x_min = values[start];
      best.n_tail = values.size() - start;
    }
  }
  if (!std::isfinite(best.ks_distance))
    throw std::invalid_argument("power-law MLE: all values in every candidate tail are equal");
  best.exponent_stderr = (best.exponent - 1.0) / std::sqrt(static_cast<double>(best.n_tail));
  return best;
}

} // namespace sandpile
