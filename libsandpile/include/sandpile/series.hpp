// Time series of one run, as written by either engine (SPEC section 5).
//
// Text files: comment lines start with '#'; parameter lines read '# key: value'; the last
// comment line before the data names the columns; then one whitespace-separated row per
// sample. HDF5 files (.h5 / .hdf5): one 1-D float64 dataset per column at the root, the root
// string attribute `columns` gives their order, every run parameter is a root string attribute.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sandpile {

// Every problem with a series file: the message names the file, the line (text files) and
// the problem, e.g. "run.top.txt:17: expected 4 fields, found 3".
class SeriesError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

struct Series {
  std::vector<std::string> names;                              // column names in order
  std::vector<std::vector<double>> columns;                    // columns[i][row]
  std::vector<std::pair<std::string, std::string>> parameters; // in order
  std::string source;                                          // path it was read from

  std::size_t rows() const;
  bool has(const std::string &name) const;
  // Throws SeriesError naming the source and the missing column.
  const std::vector<double> &column(const std::string &name) const;
  std::optional<std::string> parameter(const std::string &key) const;
};

// Reads a series; files ending in .h5 or .hdf5 are HDF5, everything else is text.
// Rejects: missing file, empty file, no header, duplicate column names, ragged rows,
// non-numeric fields, NaN or infinite values, no data rows.
Series read_series(const std::string &path);
Series read_series_text(const std::string &path);
Series read_series_hdf5(const std::string &path);

// Write to a temporary name in the same directory and rename when complete, so a reader never
// sees a partial file under the final name. Doubles are written in the shortest form that reads
// back to the identical value.
void write_series_text(const std::string &path, const Series &s);
void write_series_hdf5(const std::string &path, const Series &s);
// Dispatch on the extension like read_series.
void write_series(const std::string &path, const Series &s);

// True if the path ends in .h5 or .hdf5 (case-sensitive).
bool is_hdf5_path(const std::string &path);

} // namespace sandpile
