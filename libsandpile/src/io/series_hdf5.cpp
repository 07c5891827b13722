// HDF5 time series: one 1-D float64 dataset per column at the root, root attribute `columns`
// with the order, every parameter a root string attribute.
#include <sandpile/series.hpp>

#include "io/series_hdf5_file.hpp"

#include <sandpile/io/atomic_output.hpp>
#include <sandpile/io/hdf5_file.hpp>

#include <cmath>
#include <sstream>

namespace sandpile {

Series read_series_hdf5(const std::string &path)
{
  try {
    const hdf5::Location file = hdf5::open_file(path);
    Series s;
    s.source = path;
    if (file.has_attribute("columns")) {
      std::istringstream words(file.read_attribute("columns"));
      for (std::string w; words >> w;) s.names.push_back(w);
    } else {
      s.names = file.dataset_names();
    }
    if (s.names.empty()) throw SeriesError(path + ": no columns (no datasets at the root)");
    for (std::size_t c = 0; c < s.names.size(); ++c)
      for (std::size_t k = 0; k < c; ++k)
        if (s.names[k] == s.names[c])
          throw SeriesError(path + ": column '" + s.names[c] +
                            "' appears twice in the root attribute 'columns'");
    for (const auto &name : s.names) {
      s.columns.push_back(file.read_doubles(name));
      const auto &col = s.columns.back();
      if (col.size() != s.columns.front().size())
        throw SeriesError(path + ": dataset '" + name + "' has " + std::to_string(col.size()) +
                          " rows, '" + s.names.front() + "' has " +
                          std::to_string(s.columns.front().size()));
      for (std::size_t i = 0; i < col.size(); ++i)
        if (!std::isfinite(col[i]))
          throw SeriesError(path + ": dataset '" + name + "' row " + std::to_string(i) +
                            " is not finite");
    }
    if (s.rows() == 0) throw SeriesError(path + ": no data rows");
    for (const auto &key : file.attribute_names())
      if (key != "columns") s.parameters.emplace_back(key, file.read_attribute(key));
    return s;
  } catch (const hdf5::Hdf5Error &e) {
    throw SeriesError(e.what());
  }
}

void write_series_hdf5(const std::string &path, const Series &s)
{
  if (s.names.size() != s.columns.size())
    throw SeriesError(path + ": series has " + std::to_string(s.names.size()) + " names but " +
                      std::to_string(s.columns.size()) + " columns");
  for (std::size_t c = 0; c < s.columns.size(); ++c)
    if (s.columns[c].size() != s.rows())
      throw SeriesError(path + ": column '" + s.names[c] + "' has " +
                        std::to_string(s.columns[c].size()) + " rows, expected " +
                        std::to_string(s.rows()));
  detail::write_hdf5_series_file(path, s, {}, [&s](const hdf5::Location &file, std::size_t c) {
    file.write(s.names[c], s.columns[c]);
  });
}

namespace detail {

void write_hdf5_series_file(
    const std::string &path, const Series &s,
    const std::vector<std::pair<std::string, std::string>> &extra,
    const std::function<void(const hdf5::Location &, std::size_t)> &write_column)
{
  const auto is_extra = [&extra](const std::string &key) {
    for (const auto &[name, value] : extra)
      if (name == key) return true;
    return false;
  };
  for (std::size_t i = 0; i < s.parameters.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (s.parameters[k].first == s.parameters[i].first)
        throw SeriesError(path + ": parameter '" + s.parameters[i].first +
                          "' appears twice; an HDF5 attribute name must be unique");
  AtomicOutput out(path);
  try {
    {
      hdf5::Location file = hdf5::create_file(out.temporary_path());
      std::string order;
      for (const auto &name : s.names) order += (order.empty() ? "" : " ") + name;
      file.write_attribute("columns", order);
      for (const auto &[key, value] : s.parameters)
        if (key != "columns" && !is_extra(key)) file.write_attribute(key, value);
      for (const auto &[key, value] : extra) file.write_attribute(key, value);
      for (std::size_t c = 0; c < s.columns.size(); ++c) write_column(file, c);
      file.close(); // written here, checked (a full disk shows here)
    }
    out.commit();
  } catch (const hdf5::Hdf5Error &e) {
    throw SeriesError(out.named(e.what()));
  } catch (const std::runtime_error &e) {
    if (dynamic_cast<const SeriesError *>(&e)) throw;
    throw SeriesError(out.named(e.what()));
  }
}

} // namespace detail

} // namespace sandpile
