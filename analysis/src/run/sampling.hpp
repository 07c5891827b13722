// Checks on a loaded series before it is analysed: the time column is uniformly sampled, and
// a parameter such as T can be read as a number. Errors are SeriesError naming file and line.
#pragma once

#include <sandpile/series.hpp>

#include <optional>
#include <string>

namespace sandpile {

// Returns the sample interval; throws SeriesError naming the file, the line of the first
// offending row (text files) and the problem if the time step varies by more than 1e-6
// relative, if time does not increase, or if there are fewer than 2 rows.
double uniform_sample_interval(const Series &s, const std::string &time_column = "time");

// (last time - first time) / (rows - 1): the interval uniform_sample_interval returns, without
// its checks (for a series already checked, e.g. after skip_leading_time).
double sample_interval(const Series &s, const std::string &time_column = "time");

// The line number of data row `row` (0-based) of a text series file, 0 if unknown.
std::size_t text_line_of_row(const std::string &path, std::size_t row);

// "file:line" for messages (just "file" for HDF5 or an unknown line).
std::string where_row(const Series &s, std::size_t row);

// Drops the leading samples with time < (first sample's time + skip), for a series recorded
// without discarding its transient; a sample within 1e-6 of the sampling interval of that
// time counts as at it (accumulated rounding of the times does not drop one sample more).
// Returns the number of rows dropped. Throws SeriesError naming the file if skip is negative or
// not finite, or if fewer than 2 samples would remain.
std::size_t skip_leading_time(Series &s, double skip, const std::string &time_column = "time");

// A numeric run parameter (e.g. "T"); nullopt if absent; SeriesError if not a number.
std::optional<double> numeric_parameter(const Series &s, const std::string &key);

} // namespace sandpile
