// Archives of series: the column rules of series_archive.hpp and the rounding they use.
#include <sandpile/series_archive.hpp>

#include <sandpile/io/hdf5_file.hpp>
#include <sandpile/series_schema.hpp>

#include "io/series_hdf5_file.hpp"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace sandpile {

namespace {

bool is_one_of(const std::string &name, std::initializer_list<const char *> names)
{
  for (const char *n : names)
    if (name == n) return true;
  return false;
}

std::string row_of(const Series &s, std::size_t i)
{
  return s.source.empty() ? "row " + std::to_string(i)
                          : "row " + std::to_string(i) + " of " + s.source;
}

std::ptrdiff_t index_of(const Series &s, const char *name)
{
  for (std::size_t c = 0; c < s.names.size(); ++c)
    if (s.names[c] == name) return static_cast<std::ptrdiff_t>(c);
  return -1;
}

// K(t) = +1 where K_l < K_r (eq. K). Rounding is monotone, so it can only turn K_l < K_r into
// K_l == K_r: those rows keep 23 bits; if even that ties them, K_l and K_r are kept exact.
void keep_energy_order(const Series &s, std::vector<std::vector<double>> &stored,
                       std::vector<ColumnStorage> &storage, const std::string &path)
{
  const auto l = index_of(s, column_name(EnergyColumn::K_l));
  const auto r = index_of(s, column_name(EnergyColumn::K_r));
  if (l < 0 || r < 0) return;
  auto &sl = storage[static_cast<std::size_t>(l)], &sr = storage[static_cast<std::size_t>(r)];
  if (sl.type != ColumnStorage::Type::float32 || sr.type != ColumnStorage::Type::float32) return;
  const auto &kl = s.columns[static_cast<std::size_t>(l)];
  const auto &kr = s.columns[static_cast<std::size_t>(r)];
  auto &ol = stored[static_cast<std::size_t>(l)], &orr = stored[static_cast<std::size_t>(r)];
  std::size_t finer = 0;
  for (std::size_t i = 0; i < kl.size(); ++i) {
    if ((kl[i] < kr[i]) == (ol[i] < orr[i])) continue;
    const std::string what = path + ": row " + std::to_string(i);
    ol[i] = round_to_float32(kl[i], 23, what + " K_l");
    orr[i] = round_to_float32(kr[i], 23, what + " K_r");
    ++finer;
    if ((kl[i] < kr[i]) != (ol[i] < orr[i])) { // float32 cannot tell them apart: keep both exact
      ol = kl;
      orr = kr;
      for (auto *st : {&sl, &sr}) *st = {st->column, ColumnStorage::Type::float64, 52, 0.0, 0};
      return;
    }
  }
  sl.finer_rows = sr.finer_rows = finer;
}

} // namespace

std::string ColumnStorage::describe() const
{
  char buf[256];
  switch (type) {
  case Type::float64:
    std::snprintf(buf, sizeof buf, "%s float64 (exact)", column.c_str());
    break;
  case Type::int32:
    std::snprintf(buf, sizeof buf, "%s int32 (exact)", column.c_str());
    break;
  case Type::float32:
    if (finer_rows > 0)
      std::snprintf(buf, sizeof buf,
                    "%s float32 %d bits (relative error <= %.1e; 23 bits in %zu rows where %d "
                    "would make K_l and K_r equal)",
                    column.c_str(), mantissa_bits, max_relative_error, finer_rows, mantissa_bits);
    else
      std::snprintf(buf, sizeof buf, "%s float32 %d bits (relative error <= %.1e)", column.c_str(),
                    mantissa_bits, max_relative_error);
    break;
  }
  return buf;
}

std::vector<ColumnStorage> archive_storage(const Series &s, const ArchiveOptions &o)
{
  const int bits = o.energy_mantissa_bits;
  if (bits < 1 || bits > 23)
    throw SeriesError("archive: the mantissa bits of K_l and K_r must be 1 to 23, got " +
                      std::to_string(bits));
  const auto float32 = [](const std::string &name, int b) {
    return ColumnStorage{name, ColumnStorage::Type::float32, b, std::ldexp(1.0, -(b + 1)), 0};
  };
  std::vector<ColumnStorage> out;
  for (const std::string &name : s.names) {
    if (is_one_of(name, {column_name(TopColumn::n_pile), column_name(TopColumn::top_id),
                         column_name(TopColumn::n_removed)}))
      out.push_back({name, ColumnStorage::Type::int32, 0, 0.0, 0});
    else if (is_one_of(name, {column_name(TopColumn::x_top), column_name(TopColumn::y_top)}))
      out.push_back(float32(name, 23));
    else if (is_one_of(name, {column_name(EnergyColumn::K_l), column_name(EnergyColumn::K_r)}))
      out.push_back(float32(name, bits));
    else
      out.push_back({name, ColumnStorage::Type::float64, 52, 0.0, 0});
  }
  return out;
}

double round_to_float32(double v, int bits, const std::string &what)
{
  if (v == 0.0) return 0.0;
  if (!std::isfinite(v) || std::fabs(v) < FLT_MIN || std::fabs(v) > FLT_MAX)
    throw SeriesError(what + ": " + std::to_string(v) +
                      " is outside float32's normal range, which the archive stores");
  // Round the double's 52-bit significand to `bits` bits, half away from zero: adding half of
  // the last kept bit to the magnitude carries into the exponent where it must.
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  const int drop = 52 - bits;
  u += std::uint64_t{1} << (drop - 1);
  u &= ~((std::uint64_t{1} << drop) - 1);
  double r;
  std::memcpy(&r, &u, sizeof r);
  if (std::fabs(r) > FLT_MAX)
    throw SeriesError(what + ": " + std::to_string(v) + " rounds beyond float32's range");
  // `bits` <= 23 and a normal exponent: exact in float32
  return static_cast<double>(static_cast<float>(r));
}

std::vector<ColumnStorage> write_series_archive(const std::string &path, const Series &s,
                                                const ArchiveOptions &o)
{
  if (s.names.size() != s.columns.size())
    throw SeriesError(path + ": series has " + std::to_string(s.names.size()) + " names but " +
                      std::to_string(s.columns.size()) + " columns");
  if (s.rows() == 0) throw SeriesError(path + ": an archive needs at least one row");
  std::vector<ColumnStorage> storage = archive_storage(s, o);
  std::vector<std::vector<double>> stored(s.columns.size());
  for (std::size_t c = 0; c < s.columns.size(); ++c) {
    const auto &col = s.columns[c];
    if (col.size() != s.rows())
      throw SeriesError(path + ": column '" + s.names[c] + "' has " + std::to_string(col.size()) +
                        " rows, expected " + std::to_string(s.rows()));
    auto &out = stored[c];
    out.resize(col.size());
    for (std::size_t i = 0; i < col.size(); ++i) {
      const double v = col[i];
      switch (storage[c].type) {
      case ColumnStorage::Type::float64:
        out[i] = v;
        break;
      case ColumnStorage::Type::int32:
        if (!(v == std::floor(v) && std::fabs(v) <= 2147483647.0))
          throw SeriesError(path + ": column '" + s.names[c] + "' " + row_of(s, i) + " is " +
                            std::to_string(v) + ", not an integer an int32 holds");
        out[i] = v;
        break;
      case ColumnStorage::Type::float32:
        out[i] = round_to_float32(v, storage[c].mantissa_bits,
                                  path + ": column '" + s.names[c] + "' " + row_of(s, i));
        break;
      }
    }
  }
  keep_energy_order(s, stored, storage, path);
  std::string description;
  for (const auto &st : storage) description += (description.empty() ? "" : "; ") + st.describe();
  detail::write_hdf5_series_file(
      path, s, {{"archive", description}},
      [&s, &stored, &storage](const hdf5::Location &file, std::size_t c) {
        const auto type =
            storage[c].type == ColumnStorage::Type::float64   ? hdf5::StoredType::float64
            : storage[c].type == ColumnStorage::Type::float32 ? hdf5::StoredType::float32
                                                              : hdf5::StoredType::int32;
        file.write_compressed(s.names[c], stored[c], type);
      });
  return storage;
}

} // namespace sandpile
