// Averages of points on logarithmic bins of the abscissa.
#include "fit/log_bins.hpp"

#include <cmath>

namespace sandpile {

void log_bin_average(const std::vector<double> &x, const std::vector<double> &y,
                     std::size_t bins_per_decade, std::vector<double> &bin_x,
                     std::vector<double> &bin_y)
{
  bin_x.clear();
  bin_y.clear();
  if (x.empty()) return;
  const double base = std::log10(x.front());
  long current = -1;
  double sum_logx = 0, sum_y = 0;
  std::size_t count = 0;
  auto flush = [&] {
    if (count == 0) return;
    bin_x.push_back(std::pow(10.0, sum_logx / static_cast<double>(count)));
    bin_y.push_back(sum_y / static_cast<double>(count));
  };
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lx = std::log10(x[i]);
    const auto bin =
        static_cast<long>(std::floor((lx - base) * static_cast<double>(bins_per_decade) + 1e-9));
    if (bin != current) {
      flush();
      current = bin;
      sum_logx = sum_y = 0;
      count = 0;
    }
    sum_logx += lx;
    sum_y += y[i];
    ++count;
  }
  flush();
}

} // namespace sandpile
