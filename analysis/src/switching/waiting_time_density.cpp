// p(tau) on logarithmic bins and its least-squares exponent D.
#include "switching/waiting_time_density.hpp"

#include "fit/line_fit.hpp"

#include <sandpile/number.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sandpile {

WaitingTimeDensity waiting_time_density(const std::vector<double> &tau, std::size_t bins_per_decade,
                                        double fit_tau_min)
{
  if (tau.empty()) throw std::invalid_argument("waiting-time density: no waiting times");
  if (bins_per_decade == 0) throw std::invalid_argument("waiting-time density: 0 bins per decade");
  const auto [mn, mx] = std::minmax_element(tau.begin(), tau.end());
  if (!(*mn > 0)) throw std::invalid_argument("waiting-time density: waiting times must be > 0");
  const double lo = *mn, hi = *mx;
  const double step = 1.0 / static_cast<double>(bins_per_decade);
  const double span = std::floor(std::log10(hi / lo) / step * (1 + 1e-12)) + 1;
  // Waiting times are whole multiples of the sampling interval, which is at most lo: between lo
  // and hi they take at most hi/lo + 1 values, and more bins than that stay empty whatever
  // the run (--density-bins 1e8 asked for gigabytes of empty bins).
  if (span > hi / lo + 1)
    throw std::invalid_argument(
        "waiting-time density: " + std::to_string(bins_per_decade) + " bins per decade give " +
        format_number(span) + " bins from " + format_number(lo) + " to " + format_number(hi) +
        ", more than the at most " + format_number(std::floor(hi / lo) + 1) +
        " values the waiting times (multiples of the sampling interval) can take there "
        "(--density-bins)");
  const auto nbins = static_cast<std::size_t>(span);
  WaitingTimeDensity d;
  d.count.assign(nbins, 0);
  for (double t : tau) {
    auto k = static_cast<std::size_t>(std::floor(std::log10(t / lo) / step * (1 + 1e-12)));
    d.count[std::min(k, nbins - 1)]++;
  }
  const double n = static_cast<double>(tau.size());
  std::vector<double> lx, ly;
  for (std::size_t k = 0; k < nbins; ++k) {
    const double e0 = lo * std::pow(10.0, step * static_cast<double>(k));
    const double e1 = lo * std::pow(10.0, step * static_cast<double>(k + 1));
    d.bin_lower.push_back(e0);
    d.bin_upper.push_back(e1);
    d.bin_centre.push_back(std::sqrt(e0 * e1));
    d.density.push_back(static_cast<double>(d.count[k]) / (n * (e1 - e0)));
    if (d.count[k] > 0 && d.bin_centre.back() >= fit_tau_min) {
      lx.push_back(std::log10(d.bin_centre.back()));
      ly.push_back(std::log10(d.density.back()));
    }
  }
  d.fit_bins = lx.size();
  if (lx.size() >= 2) {
    const LineFit f = fit_line(lx, ly);
    d.D_lsq = f.slope;
    d.D_lsq_stderr = f.slope_stderr;
  } else {
    d.D_lsq = d.D_lsq_stderr = std::numeric_limits<double>::quiet_NaN();
  }
  return d;
}

} // namespace sandpile
