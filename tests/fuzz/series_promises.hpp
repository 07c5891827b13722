// What every series a reader accepts must be, for the series fuzz targets: one column per
// distinct name, at least one, all of the same non-zero length, every value finite.
#pragma once

#include "fuzz_input.hpp"

#include <sandpile/series.hpp>

#include <cmath>
#include <set>
#include <string>

namespace sandpile::fuzz {

inline void check_series_promises(const Series &s)
{
  if (s.names.empty()) contract_broken("a series without columns was accepted");
  if (s.columns.size() != s.names.size()) contract_broken("names and columns differ in number");
  if (std::set<std::string>(s.names.begin(), s.names.end()).size() != s.names.size())
    contract_broken("duplicate column names were accepted");
  if (s.rows() == 0) contract_broken("a series without rows was accepted");
  for (const auto &column : s.columns) {
    if (column.size() != s.rows()) contract_broken("ragged columns were accepted");
    for (double v : column)
      if (!std::isfinite(v)) contract_broken("a non-finite value was accepted");
  }
}

} // namespace sandpile::fuzz
