// The one writer of an HDF5 series file's layout (series.hpp), shared by the plain series
// (write_series_hdf5) and the archives (write_series_archive), which differ only in how each
// column is stored.
#pragma once

#include <sandpile/io/hdf5_file.hpp>
#include <sandpile/series.hpp>

#include <cstddef>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sandpile::detail {

// Writes path under a temporary name and renames it when complete: the root attribute
// `columns` (the column order), s's parameters (except those named `columns` or in `extra`),
// the `extra` attributes, then column c by write_column(file, c) for every c. Throws
// SeriesError naming the path (a parameter named twice: before anything is written).
void write_hdf5_series_file(
    const std::string &path, const Series &s,
    const std::vector<std::pair<std::string, std::string>> &extra,
    const std::function<void(const hdf5::Location &, std::size_t)> &write_column);

} // namespace sandpile::detail
