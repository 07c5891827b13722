// Ordinary least squares of y = intercept + slope x, with the usual standard errors.
#pragma once

#include <cstddef>
#include <vector>

namespace sandpile {

struct LineFit {
  double slope = 0, intercept = 0;
  double slope_stderr = 0; // sqrt(SSR / (n - 2) / Sxx); 0 if n <= 2
  double residual_rms = 0; // sqrt(SSR / n)
  std::size_t points = 0;
};

// Throws std::invalid_argument if fewer than 2 points or all x are equal.
LineFit fit_line(const std::vector<double> &x, const std::vector<double> &y);

} // namespace sandpile
