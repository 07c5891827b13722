// A run's archive (sandpile-analyze archive): its top and energy series written as
// OUT.top.h5 and OUT.energy.h5 by the column rules of sandpile/series_archive.hpp, both or
// neither (OUT's directory is created if need be), each read back and checked value by value
// against its rule's bound before it takes its final name. `sandpile-analyze all OUT` then analyses
// the archive.
#pragma once

#include <sandpile/series_archive.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sandpile {

struct ArchivedSeries {
  std::string source; // the series read
  std::string path;   // the archive written
  std::uintmax_t source_bytes = 0;
  std::uintmax_t archive_bytes = 0;
  std::size_t rows = 0;
  std::vector<ColumnStorage> storage;
  std::vector<double> largest_relative_error;    // measured, per column (0 where exact); of a
                                                 // floored column, over its values above 2^B F
  std::vector<double> largest_error_below_floor; // measured |error| of the values below 2^B F
};

// Throws SeriesError naming the file and the problem (an unreadable series, a value its rule
// cannot store, a value read back beyond its bound); nothing is left under the final names
// then.
std::vector<ArchivedSeries> archive_run(const std::string &top, const std::string &energy,
                                        const std::string &out_prefix,
                                        const ArchiveOptions &options = {});

} // namespace sandpile
