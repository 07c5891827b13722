// P(K = -1 | x_top) on bins of x_top.
#include "switching/conditional_probability.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sandpile {

ConditionalProbability probability_K_minus_given_x_top(const std::vector<double> &top_time,
                                                       const std::vector<double> &x_top,
                                                       const std::vector<double> &k_time,
                                                       const std::vector<std::int8_t> &k,
                                                       std::size_t bins)
{
  if (bins == 0) throw std::invalid_argument("P(K=-1|x_top): 0 bins");
  if (top_time.size() != x_top.size() || k_time.size() != k.size())
    throw std::invalid_argument("P(K=-1|x_top): time and value arrays differ in length");
  if (k_time.size() < 2 || top_time.empty())
    throw std::invalid_argument("P(K=-1|x_top): too few samples");
  const double dk = k_time[1] - k_time[0];
  const double dtop = top_time.size() > 1 ? top_time[1] - top_time[0] : dk;
  const double tolerance = 0.5 * std::min(dk, dtop);

  // Both series are uniformly sampled and increasing: match by index arithmetic.
  std::vector<double> xs;
  std::vector<std::int8_t> ks;
  for (std::size_t i = 0; i < top_time.size(); ++i) {
    const double pos = (top_time[i] - k_time.front()) / dk;
    if (pos < -0.5) continue;
    const auto j = static_cast<std::size_t>(std::llround(pos));
    if (j >= k_time.size()) break;
    if (std::abs(k_time[j] - top_time[i]) < tolerance) {
      xs.push_back(x_top[i]);
      ks.push_back(k[j]);
    }
  }
  if (xs.empty())
    throw std::invalid_argument("P(K=-1|x_top): the x_top and energy series share no sample times");
  // more bins than matched samples cannot all be filled (--x-bins 1e8 asked for gigabytes)
  if (bins > xs.size())
    throw std::invalid_argument("P(K=-1|x_top): " + std::to_string(bins) + " bins of x_top, more " +
                                "than the " + std::to_string(xs.size()) +
                                " matched samples can fill (--x-bins)");
  ConditionalProbability c;
  c.matched_samples = xs.size();
  const auto [mn, mx] = std::minmax_element(xs.begin(), xs.end());
  double lo = *mn, hi = *mx;
  if (hi <= lo) hi = lo + 1.0;
  const double width = (hi - lo) / static_cast<double>(bins);
  std::vector<long> minus(bins, 0);
  c.count.assign(bins, 0);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    auto b = static_cast<std::size_t>((xs[i] - lo) / width);
    b = std::min(b, bins - 1);
    c.count[b]++;
    if (ks[i] < 0) minus[b]++;
  }
  for (std::size_t b = 0; b < bins; ++b) {
    c.bin_lower.push_back(lo + width * static_cast<double>(b));
    c.bin_upper.push_back(lo + width * static_cast<double>(b + 1));
    c.bin_centre.push_back(lo + width * (static_cast<double>(b) + 0.5));
    const double n = static_cast<double>(c.count[b]);
    const double p = n > 0 ? static_cast<double>(minus[b]) / n : std::nan("");
    c.probability.push_back(p);
    c.stderr_.push_back(n > 0 ? std::sqrt(p * (1 - p) / n) : std::nan(""));
  }
  return c;
}

} // namespace sandpile
