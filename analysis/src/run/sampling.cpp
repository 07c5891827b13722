// Checks on a loaded series: uniform sampling, numeric parameters, --skip.
#include "run/sampling.hpp"

#include <sandpile/io/read_file.hpp>
#include <sandpile/number.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace sandpile {

std::size_t text_line_of_row(const std::string &path, std::size_t row)
{
  if (is_hdf5_path(path) || path.empty()) return 0;
  std::string text;
  try {
    text = read_whole_file(path);
  } catch (...) {
    return 0;
  }
  std::size_t line = 0, data_rows = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string::npos) eol = text.size();
    ++line;
    std::size_t first = pos;
    while (first < eol && (text[first] == ' ' || text[first] == '\t' || text[first] == '\r'))
      ++first;
    if (first < eol && text[first] != '#') {
      if (data_rows == row) return line;
      ++data_rows;
    }
    pos = eol + 1;
  }
  return 0;
}

std::string where_row(const Series &s, std::size_t row)
{
  const std::size_t line = text_line_of_row(s.source, row);
  if (line > 0) return s.source + ":" + std::to_string(line);
  return s.source + " (row " + std::to_string(row) + ")";
}

double uniform_sample_interval(const Series &s, const std::string &time_column)
{
  const auto &t = s.column(time_column);
  if (t.size() < 2)
    throw SeriesError(s.source + ": " + std::to_string(t.size()) +
                      " sample(s); at least 2 are needed to know the sampling interval");
  const double first = t[1] - t[0];
  if (!(first > 0)) throw SeriesError(where_row(s, 1) + ": time does not increase");
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double step = t[i] - t[i - 1];
    // 1e-6 relative: text files with 17-digit times are exact to ~1e-16 relative; a real
    // sampling error (a dropped or doubled sample) is a change of 100%.
    if (std::abs(step - first) > 1e-6 * first + 1e-9 * std::abs(t[i]))
      throw SeriesError(where_row(s, i) + ": non-uniform sampling: time step " +
                        format_number(step) + " (from " + format_number(t[i - 1]) + " to " +
                        format_number(t[i]) + "), the first step is " + format_number(first));
  }
  return sample_interval(s, time_column);
}

double sample_interval(const Series &s, const std::string &time_column)
{
  const auto &t = s.column(time_column);
  if (t.size() < 2)
    throw SeriesError(s.source + ": " + std::to_string(t.size()) +
                      " sample(s); at least 2 are needed to know the sampling interval");
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

std::size_t skip_leading_time(Series &s, double skip, const std::string &time_column)
{
  if (!(skip >= 0) || !std::isfinite(skip))
    throw SeriesError(s.source + ": the time to skip must be >= 0, got " + format_number(skip));
  const auto &t = s.column(time_column);
  if (skip == 0 || t.empty()) return 0;
  const double step = t.size() > 1 ? std::abs(t[1] - t[0]) : 0.0;
  const double start = t.front() + skip;
  const double tolerance = 1e-6 * step + 1e-9 * std::abs(start);
  const auto first_kept = static_cast<std::size_t>(
      std::find_if(t.begin(), t.end(), [&](double v) { return v >= start - tolerance; }) -
      t.begin());
  if (t.size() - first_kept < 2)
    throw SeriesError(s.source + ": skipping " + format_number(skip) + " time units (to time " +
                      format_number(start) + ") leaves " + std::to_string(t.size() - first_kept) +
                      " of " + std::to_string(t.size()) + " samples (time " +
                      format_number(t.front()) + " to " + format_number(t.back()) +
                      "); at least 2 are needed");
  for (auto &c : s.columns) c.erase(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(first_kept));
  return first_kept;
}

std::optional<double> numeric_parameter(const Series &s, const std::string &key)
{
  const auto v = s.parameter(key);
  if (!v) return std::nullopt;
  double x = 0;
  const char *b = v->data(), *e = v->data() + v->size();
  while (b < e && *b == ' ') ++b;
  const auto res = std::from_chars(b, e, x);
  if (res.ec != std::errc() || res.ptr != e || !std::isfinite(x))
    throw SeriesError(s.source + ": parameter '" + key + "' = '" + *v + "' is not a number");
  return x;
}

} // namespace sandpile
