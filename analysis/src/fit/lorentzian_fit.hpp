// Lorentzian fit S(f) ~ A / (1 + (f / f_c)^2) to a power spectrum, by least squares of
// log S (so every decade of f counts alike, as on the paper's double-logarithmic plots).
// The spectrum is first averaged on logarithmic frequency bins (bins_per_decade, default 20),
// which keeps the fit cheap for N = 1e5 and weighs every decade alike.
// For a fixed f_c the best log A is the mean of log S + log(1 + (f/f_c)^2), so the fit is a
// one-dimensional minimisation over log f_c: a scan of 200 points per decade over the fitted
// frequency range widened by a decade on both sides, then golden-section refinement.
#pragma once

#include "spectrum/spectrum.hpp"

#include <cstddef>
#include <string>

namespace sandpile {

struct LorentzianFit {
  double amplitude = 0;        // A
  double corner_frequency = 0; // f_c
  double log_residual_rms = 0; // rms of log10 S - log10 model
  double f_min = 0, f_max = 0;
  std::size_t points = 0;            // log bins fitted
  bool corner_at_range_edge = false; // f_c ended at the edge of the search: not determined
};

// Fits over f_min <= f <= f_max (0 = from the first non-zero frequency / up to Nyquist).
LorentzianFit fit_lorentzian(const Spectrum &s, double f_min = 0, double f_max = 0,
                             const std::string &what = "spectrum",
                             std::size_t bins_per_decade = 20);

} // namespace sandpile
