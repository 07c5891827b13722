// The exponent alpha of S(f) ~ f^alpha: least squares of log10 S against log10 f over
// f_min <= f <= f_max (the paper: 5/T_s <= f <= 1/(2T)), its standard error, and the standard
// deviation of alpha over the M single-segment spectra S_m fitted on the same points.
// Optionally on log-binned frequencies: the points in each of `bins_per_decade` logarithmic
// bins are averaged (mean S, geometric mean f) before the fit, so each decade weighs the same.
#pragma once

#include "spectrum/spectrum.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace sandpile {

struct SpectrumFitOptions {
  double f_min = 0;                    // 0: 5 / T_s
  double f_max = 0;                    // 0: 1 / (2 T) (needs feed_interval), else Nyquist
  double feed_interval = 0;            // T; 0 = unknown
  std::size_t log_bins_per_decade = 0; // 0: fit the raw frequencies
};

struct SpectrumFit {
  double alpha = 0, alpha_stderr = 0, intercept = 0; // log10 S = intercept + alpha log10 f
  double alpha_segment_sd = 0;                       // SD over the M single-segment fits
  std::vector<double> segment_alpha;                 // alpha of each S_m (NaN: no fit)
  std::size_t segments_fitted = 0;                   // segments with a finite alpha
  double f_min = 0, f_max = 0;                       // the range actually used
  std::size_t points = 0;                            // frequencies (or bins) in the fit
  bool log_binned = false;
  std::vector<double> fit_frequency, fit_power; // the points fitted
};

// Throws std::invalid_argument (message names `what`) if the range holds fewer than 3 points.
SpectrumFit fit_spectrum(const Spectrum &s, const SpectrumFitOptions &options,
                         const std::string &what = "spectrum");

// The resolved default range [f_min, f_max] for a spectrum.
void default_fit_range(const Spectrum &s, const SpectrumFitOptions &options, double &f_min,
                       double &f_max);

} // namespace sandpile
