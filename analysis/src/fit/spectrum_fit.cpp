// alpha of S(f) ~ f^alpha: the fit over the paper's range, its errors and the per-segment fits.
#include "fit/spectrum_fit.hpp"

#include <sandpile/number.hpp>

#include "fit/line_fit.hpp"
#include "fit/log_bins.hpp"

#include <cmath>
#include <stdexcept>

namespace sandpile {

namespace {

// Indices j with f_min <= f_j <= f_max (a relative slack of 1e-9 absorbs rounding of j / T_s).
std::vector<std::size_t> indices_in_range(const Spectrum &s, double f_min, double f_max)
{
  std::vector<std::size_t> idx;
  for (std::size_t j = 1; j < s.frequency.size(); ++j) {
    const double f = s.frequency[j];
    if (f >= f_min * (1 - 1e-9) && f <= f_max * (1 + 1e-9)) idx.push_back(j);
  }
  return idx;
}

LineFit fit_points(const std::vector<double> &f, const std::vector<double> &p,
                   const std::string &what)
{
  std::vector<double> lx, ly;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!(p[i] > 0)) continue; // log of a zero power is undefined; skip such a point
    lx.push_back(std::log10(f[i]));
    ly.push_back(std::log10(p[i]));
  }
  if (lx.size() < 3)
    throw std::invalid_argument(what + ": fewer than 3 positive points in the fit range");
  return fit_line(lx, ly);
}

} // namespace

void default_fit_range(const Spectrum &s, const SpectrumFitOptions &o, double &f_min, double &f_max)
{
  f_min = o.f_min > 0 ? o.f_min : 5.0 / s.segment_length;
  if (o.f_max > 0)
    f_max = o.f_max;
  else if (o.feed_interval > 0)
    f_max = 1.0 / (2.0 * o.feed_interval);
  else
    f_max = 0.5 / s.sample_interval; // Nyquist
}

SpectrumFit fit_spectrum(const Spectrum &s, const SpectrumFitOptions &options,
                         const std::string &what)
{
  SpectrumFit fit;
  default_fit_range(s, options, fit.f_min, fit.f_max);
  const auto idx = indices_in_range(s, fit.f_min, fit.f_max);
  if (idx.size() < 3)
    throw std::invalid_argument(what + ": the fit range " + format_number(fit.f_min) + " <= f <= " +
                                format_number(fit.f_max) + " holds " + std::to_string(idx.size()) +
                                " frequencies, at least 3 are needed (longer segments, or a "
                                "wider --fmin/--fmax)");
  auto points_of = [&](const std::vector<double> &power, std::vector<double> &fx,
                       std::vector<double> &px) {
    std::vector<double> f, p;
    for (auto j : idx) {
      f.push_back(s.frequency[j]);
      p.push_back(power[j]);
    }
    if (options.log_bins_per_decade > 0)
      log_bin_average(f, p, options.log_bins_per_decade, fx, px);
    else {
      fx = std::move(f);
      px = std::move(p);
    }
  };
  points_of(s.power, fit.fit_frequency, fit.fit_power);
  fit.log_binned = options.log_bins_per_decade > 0;
  const LineFit line = fit_points(fit.fit_frequency, fit.fit_power, what);
  fit.alpha = line.slope;
  fit.alpha_stderr = line.slope_stderr;
  fit.intercept = line.intercept;
  fit.points = line.points;

  // A segment whose spectrum vanishes in the range (e.g. a binary series that never switches
  // within it) has no alpha: it is recorded as NaN and left out of the SD.
  double mean = 0, used = 0;
  for (const auto &sm : s.segment_power) {
    std::vector<double> fx, px;
    points_of(sm, fx, px);
    try {
      fit.segment_alpha.push_back(fit_points(fx, px, what + " (one segment)").slope);
      mean += fit.segment_alpha.back();
      used += 1;
    } catch (const std::invalid_argument &) {
      fit.segment_alpha.push_back(std::nan(""));
    }
  }
  fit.segments_fitted = static_cast<std::size_t>(used);
  mean = used > 0 ? mean / used : 0.0;
  double var = 0;
  for (double a : fit.segment_alpha)
    if (std::isfinite(a)) var += (a - mean) * (a - mean);
  fit.alpha_segment_sd = used > 1 ? std::sqrt(var / (used - 1)) : std::nan("");
  return fit;
}

} // namespace sandpile
