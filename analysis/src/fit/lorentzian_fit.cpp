// The Lorentzian fit A / (1 + (f/f_c)^2) of a spectrum: a scan of f_c, then golden section.
#include "fit/lorentzian_fit.hpp"

#include "fit/log_bins.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace sandpile {

namespace {

struct LogData {
  std::vector<double> f, log_s;
};

// Sum of squared log residuals at corner frequency 10^u, with log A at its optimum.
double cost(const LogData &d, double u, double *log_a = nullptr)
{
  const double fc = std::pow(10.0, u);
  const std::size_t n = d.f.size();
  std::vector<double> g(n);
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = d.f[i] / fc;
    g[i] = std::log10(1.0 + r * r);
    mean += d.log_s[i] + g[i];
  }
  mean /= static_cast<double>(n);
  double ssr = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double res = d.log_s[i] - (mean - g[i]);
    ssr += res * res;
  }
  if (log_a) *log_a = mean;
  return ssr;
}

} // namespace

LorentzianFit fit_lorentzian(const Spectrum &s, double f_min, double f_max, const std::string &what,
                             std::size_t bins_per_decade)
{
  LorentzianFit fit;
  fit.f_min = f_min > 0 ? f_min : (s.frequency.size() > 1 ? s.frequency[1] : 0);
  fit.f_max = f_max > 0 ? f_max : 0.5 / s.sample_interval;
  std::vector<double> f, p, bf, bp;
  for (std::size_t j = 1; j < s.frequency.size(); ++j)
    if (s.frequency[j] >= fit.f_min * (1 - 1e-9) && s.frequency[j] <= fit.f_max * (1 + 1e-9) &&
        s.power[j] > 0) {
      f.push_back(s.frequency[j]);
      p.push_back(s.power[j]);
    }
  if (bins_per_decade > 0)
    log_bin_average(f, p, bins_per_decade, bf, bp);
  else {
    bf = f;
    bp = p;
  }
  LogData d;
  d.f = bf;
  for (double v : bp) d.log_s.push_back(std::log10(v));
  if (d.f.size() < 3)
    throw std::invalid_argument(what + ": fewer than 3 positive points for the Lorentzian fit");
  fit.points = d.f.size();

  const double lo = std::log10(d.f.front()) - 1.0, hi = std::log10(d.f.back()) + 1.0;
  const auto steps = static_cast<std::size_t>(std::ceil((hi - lo) * 200.0));
  double best_u = lo, best = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k <= steps; ++k) {
    const double u = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(steps);
    const double c = cost(d, u);
    if (c < best) {
      best = c;
      best_u = u;
    }
  }
  // Golden section on [best_u - h, best_u + h].
  const double h = (hi - lo) / static_cast<double>(steps);
  double a = std::max(lo, best_u - h), b = std::min(hi, best_u + h);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - phi * (b - a), x2 = a + phi * (b - a);
  double c1 = cost(d, x1), c2 = cost(d, x2);
  for (int it = 0; it < 60; ++it) {
    if (c1 < c2) {
      b = x2;
      x2 = x1;
      c2 = c1;
      x1 = b - phi * (b - a);
      c1 = cost(d, x1);
    } else {
      a = x1;
      x1 = x2;
      c1 = c2;
      x2 = a + phi * (b - a);
      c2 = cost(d, x2);
    }
  }
  const double u = 0.5 * (a + b);
  double log_a = 0;
  const double ssr = cost(d, u, &log_a);
  fit.corner_frequency = std::pow(10.0, u);
  fit.amplitude = std::pow(10.0, log_a);
  fit.log_residual_rms = std::sqrt(ssr / static_cast<double>(d.f.size()));
  fit.corner_at_range_edge = (u - lo) < 2 * h || (hi - u) < 2 * h;
  return fit;
}

} // namespace sandpile
