// The columns of the two series every engine writes (SPEC sections 3 and 5), named once:
//   top series    time x_top y_top n_pile top_id [n_removed]   every top_interval (1)
//   energy series time K_l K_r                                  every energy_interval (0.1)
// n_removed (discs removed below the floor so far) is the reference DEM's last column; the
// LAMMPS path (inputs/sandpile.in, whose `fix print` titles tests/plugin checks against these
// names) and the recomputation from dumps end the top series with top_id.
// Writers make the series with top_series()/energy_series() and fill it with column(series, C)
// for a column C; readers find columns by name (Series::column), never by position.
#pragma once

#include <sandpile/series.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace sandpile {

enum class TopColumn : std::size_t { time, x_top, y_top, n_pile, top_id, n_removed };
enum class EnergyColumn : std::size_t { time, K_l, K_r };

inline const char *column_name(TopColumn c)
{
  static constexpr const char *names[] = {"time",   "x_top",  "y_top",
                                          "n_pile", "top_id", "n_removed"};
  return names[static_cast<std::size_t>(c)];
}

inline const char *column_name(EnergyColumn c)
{
  static constexpr const char *names[] = {"time", "K_l", "K_r"};
  return names[static_cast<std::size_t>(c)];
}

// K(t) alone, as a switching archive keeps an energy series (series_archive.hpp): the column K,
// +1 where K_l < K_r, else -1.
inline const char *switching_column_name()
{
  return "K";
}

// The columns an analysis reads of an energy series: K_l and K_r, or K where the series holds
// K(t) alone (and not K_l).
inline std::vector<std::string> energy_columns_of(const Series &s)
{
  const auto has = [&s](const char *name) {
    for (const auto &n : s.names)
      if (n == name) return true;
    return false;
  };
  if (!has(column_name(EnergyColumn::K_l)) && has(switching_column_name()))
    return {switching_column_name()};
  return {column_name(EnergyColumn::K_l), column_name(EnergyColumn::K_r)};
}

// An empty top series with the columns time ... last, in order.
inline Series top_series(TopColumn last = TopColumn::n_removed)
{
  Series s;
  for (std::size_t c = 0; c <= static_cast<std::size_t>(last); ++c)
    s.names.emplace_back(column_name(static_cast<TopColumn>(c)));
  s.columns.assign(s.names.size(), {});
  return s;
}

// An empty energy series: time K_l K_r.
inline Series energy_series()
{
  Series s;
  for (EnergyColumn c : {EnergyColumn::time, EnergyColumn::K_l, EnergyColumn::K_r})
    s.names.emplace_back(column_name(c));
  s.columns.assign(s.names.size(), {});
  return s;
}

// Readers: column c of a series read from a file, found by its name (Series::column throws
// SeriesError naming the file if it is missing).
inline const std::vector<double> &read_column(const Series &s, TopColumn c)
{
  return s.column(column_name(c));
}
inline const std::vector<double> &read_column(const Series &s, EnergyColumn c)
{
  return s.column(column_name(c));
}

// The values of column c of a series made by top_series() (energy_series()).
inline std::vector<double> &column(Series &s, TopColumn c)
{
  return s.columns.at(static_cast<std::size_t>(c));
}

inline std::vector<double> &column(Series &s, EnergyColumn c)
{
  return s.columns.at(static_cast<std::size_t>(c));
}

} // namespace sandpile
