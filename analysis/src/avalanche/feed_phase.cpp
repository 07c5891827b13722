// The feed phase of events: histogram, resultant length, Rayleigh's p.
#include "avalanche/feed_phase.hpp"

#include <sandpile/number.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sandpile {

namespace {
constexpr double two_pi = 2 * 3.14159265358979323846;
}

FeedPhase feed_phase(const std::vector<double> &times, double T, double offset, std::size_t bins)
{
  if (!(T > 0) || !std::isfinite(T))
    throw std::invalid_argument("feed phase: the feed interval must be > 0, got " +
                                format_number(T));
  if (bins == 0) throw std::invalid_argument("feed phase: at least one bin");
  FeedPhase p;
  p.events = times.size();
  p.histogram.assign(bins, 0);
  double c = 0, s = 0;
  for (double t : times) {
    const double u = (t - offset) / T;
    double phi = u - std::floor(u);
    if (phi >= 1) phi = 0; // u - floor(u) rounds up to 1 just below an integer
    const auto b = std::min(bins - 1, static_cast<std::size_t>(phi * static_cast<double>(bins)));
    ++p.histogram[b];
    c += std::cos(two_pi * phi);
    s += std::sin(two_pi * phi);
  }
  if (times.empty()) {
    p.resultant = p.mean_phase = p.rayleigh_p = std::nan("");
    return p;
  }
  const double n = static_cast<double>(times.size());
  p.resultant = std::hypot(c, s) / n;
  double m = std::atan2(s, c) / two_pi;
  p.mean_phase = m < 0 ? m + 1 : m;
  p.rayleigh_p = std::exp(-n * p.resultant * p.resultant);
  return p;
}

} // namespace sandpile
