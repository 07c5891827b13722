// Averaging points on logarithmic bins of the abscissa: bin k holds the points with
// floor(b log10(x / x_0)) = k (x_0 = the first abscissa, b bins per decade); each non-empty bin
// gives the geometric mean of its x and the arithmetic mean of its y.
#pragma once

#include <cstddef>
#include <vector>

namespace sandpile {

// x must be positive and ascending.
void log_bin_average(const std::vector<double> &x, const std::vector<double> &y,
                     std::size_t bins_per_decade, std::vector<double> &bin_x,
                     std::vector<double> &bin_y);

} // namespace sandpile
