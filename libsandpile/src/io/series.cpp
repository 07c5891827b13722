// Series accessors and the extension dispatch.
#include <sandpile/series.hpp>

#include <algorithm>

namespace sandpile {

std::size_t Series::rows() const
{
  return columns.empty() ? 0 : columns.front().size();
}

bool Series::has(const std::string &name) const
{
  return std::find(names.begin(), names.end(), name) != names.end();
}

const std::vector<double> &Series::column(const std::string &name) const
{
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    std::string have;
    for (const auto &n : names) have += (have.empty() ? "" : " ") + n;
    throw SeriesError((source.empty() ? std::string("series") : source) + ": missing column '" +
                      name + "' (columns present: " + have + ")");
  }
  return columns[static_cast<std::size_t>(it - names.begin())];
}

std::optional<std::string> Series::parameter(const std::string &key) const
{
  for (const auto &[k, v] : parameters)
    if (k == key) return v;
  return std::nullopt;
}

bool is_hdf5_path(const std::string &path)
{
  auto ends_with = [&](const std::string &suffix) {
    return path.size() >= suffix.size() &&
           path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends_with(".h5") || ends_with(".hdf5");
}

Series read_series(const std::string &path)
{
  return is_hdf5_path(path) ? read_series_hdf5(path) : read_series_text(path);
}

void write_series(const std::string &path, const Series &s)
{
  if (is_hdf5_path(path))
    write_series_hdf5(path, s);
  else
    write_series_text(path, s);
}

} // namespace sandpile
