// K(t), its median filter and the waiting times between switchings.
#include "switching/binary_series.hpp"

#include <algorithm>
#include <cmath>

#include <stdexcept>

namespace sandpile {

std::vector<std::int8_t> binarize(const std::vector<double> &K_l, const std::vector<double> &K_r)
{
  if (K_l.size() != K_r.size())
    throw std::invalid_argument("binarize: K_l and K_r differ in length");
  std::vector<std::int8_t> k(K_l.size());
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = K_l[i] < K_r[i] ? 1 : -1;
  return k;
}

std::vector<std::int8_t> median_filter_binary(const std::vector<std::int8_t> &k,
                                              std::size_t width_samples)
{
  if (width_samples == 0) throw std::invalid_argument("median filter width must be >= 1 sample");
  const std::size_t n = k.size();
  std::vector<std::int8_t> out(n);
  if (n == 0) return out;
  // Window [i - before, i + after].
  const std::size_t before = width_samples / 2;
  const std::size_t after = (width_samples - 1) / 2;
  // Running sum over the window cut to [0, n).
  long sum = 0;
  std::size_t lo = 0, hi = 0; // current window [lo, hi)
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t want_lo = i >= before ? i - before : 0;
    const std::size_t want_hi = std::min(n, i + after + 1);
    while (hi < want_hi) sum += k[hi++];
    while (lo < want_lo) sum -= k[lo++];
    if (sum > 0)
      out[i] = 1;
    else if (sum < 0)
      out[i] = -1;
    else
      out[i] = i == 0 ? k[0] : out[i - 1];
  }
  return out;
}

std::vector<double> waiting_times(const std::vector<std::int8_t> &k, double dt)
{
  std::vector<double> tau;
  long last_switch = -1;
  for (std::size_t i = 1; i < k.size(); ++i) {
    if (k[i] == k[i - 1]) continue;
    if (last_switch >= 0)
      tau.push_back(static_cast<double>(static_cast<long>(i) - last_switch) * dt);
    last_switch = static_cast<long>(i);
  }
  return tau;
}

std::vector<double> to_double(const std::vector<std::int8_t> &k)
{
  return std::vector<double>(k.begin(), k.end());
}

std::size_t median_width_samples(double width, double dt)
{
  return std::max<std::size_t>(1, static_cast<std::size_t>(std::llround(width / dt)));
}

} // namespace sandpile
