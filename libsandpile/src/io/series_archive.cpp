// Archives of series: the column rules of series_archive.hpp and the rounding they use.
#include <sandpile/series_archive.hpp>

#include <sandpile/io/hdf5_file.hpp>
#include <sandpile/series_schema.hpp>

#include "io/series_hdf5_file.hpp"

#include <algorithm>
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
// K_l == K_r. With a floor, the larger of such a pair is raised by one step; without one, the
// row keeps 23 bits, and if even that ties them, K_l and K_r are kept exact.
void keep_energy_order(const Series &s, std::vector<std::vector<double>> &stored,
                       std::vector<ColumnStorage> &storage, const ArchiveOptions &o,
                       const std::string &path)
{
  const auto l = index_of(s, column_name(EnergyColumn::K_l));
  const auto r = index_of(s, column_name(EnergyColumn::K_r));
  if (l < 0 || r < 0) return;
  auto &sl = storage[static_cast<std::size_t>(l)], &sr = storage[static_cast<std::size_t>(r)];
  if (sl.type != ColumnStorage::Type::float32 || sr.type != ColumnStorage::Type::float32) return;
  const auto &kl = s.columns[static_cast<std::size_t>(l)];
  const auto &kr = s.columns[static_cast<std::size_t>(r)];
  auto &ol = stored[static_cast<std::size_t>(l)], &orr = stored[static_cast<std::size_t>(r)];
  const bool floored = o.energy_floor_exponent != ArchiveOptions::kNoEnergyFloor;
  std::size_t changed = 0;
  for (std::size_t i = 0; i < kl.size(); ++i) {
    if ((kl[i] < kr[i]) == (ol[i] < orr[i])) continue;
    ++changed;
    if (floored) { // ol == orr; raise the larger (K_r where K_l < K_r, as K = +1 says)
      double &up = kl[i] < kr[i] ? orr[i] : ol[i];
      up += floored_step(up, sl.mantissa_bits, o.energy_floor_exponent);
      continue;
    }
    const std::string what = path + ": row " + std::to_string(i);
    ol[i] = round_to_float32(kl[i], 23, what + " K_l");
    orr[i] = round_to_float32(kr[i], 23, what + " K_r");
    if ((kl[i] < kr[i]) != (ol[i] < orr[i])) { // float32 cannot tell them apart: keep both exact
      ol = kl;
      orr = kr;
      for (auto *st : {&sl, &sr}) *st = {st->column, ColumnStorage::Type::float64, 52, 0.0};
      return;
    }
  }
  if (floored)
    sl.raised_rows = sr.raised_rows = changed;
  else
    sl.finer_rows = sr.finer_rows = changed;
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
  case Type::int8:
    std::snprintf(buf, sizeof buf,
                  "%s int8 (exact: K(t), +1 where K_l < K_r, else -1; K_l and K_r not kept)",
                  column.c_str());
    break;
  case Type::float32:
    if (floor_step > 0.0)
      std::snprintf(buf, sizeof buf,
                    "%s float32 %d bits, floor step 2^%d (relative error <= %.1e above %.3g, at "
                    "most %.1e below; the larger raised a step in %zu rows where rounding would "
                    "make K_l and K_r equal)",
                    column.c_str(), mantissa_bits, std::ilogb(floor_step), max_relative_error,
                    std::ldexp(floor_step, mantissa_bits), floor_step / 2, raised_rows);
    else if (finer_rows > 0)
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

double ColumnStorage::bound(double v, bool raised) const
{
  if (type != Type::float32) return max_relative_error * std::fabs(v);
  if (floor_step == 0.0) return max_relative_error * std::fabs(v);
  const double step =
      v == 0.0 ? floor_step : std::max(std::ldexp(1.0, std::ilogb(v) - mantissa_bits), floor_step);
  return (raised ? 2.5 : 0.5) * step;
}

Series kept_series(const Series &s, const ArchiveOptions &o)
{
  if (o.energy_columns == ArchiveOptions::EnergyColumns::energies) return s;
  const auto l = index_of(s, column_name(EnergyColumn::K_l));
  const auto r = index_of(s, column_name(EnergyColumn::K_r));
  if (l < 0 || r < 0) return s; // a top series, or K(t) alone already
  Series k;
  k.source = s.source;
  k.parameters = s.parameters;
  for (std::size_t c = 0; c < s.names.size(); ++c) {
    if (static_cast<std::ptrdiff_t>(c) == r) continue;
    if (static_cast<std::ptrdiff_t>(c) != l) {
      k.names.push_back(s.names[c]);
      k.columns.push_back(s.columns[c]);
      continue;
    }
    k.names.emplace_back(switching_column_name());
    const auto &kl = s.columns[c];
    const auto &kr = s.columns[static_cast<std::size_t>(r)];
    std::vector<double> K(kl.size());
    for (std::size_t i = 0; i < K.size(); ++i) K[i] = kl[i] < kr[i] ? 1.0 : -1.0; // eq. K
    k.columns.push_back(std::move(K));
  }
  return k;
}

std::vector<ColumnStorage> archive_storage(const Series &s, const ArchiveOptions &o)
{
  const int bits = o.energy_mantissa_bits;
  if (bits < 1 || bits > 23)
    throw SeriesError("archive: the mantissa bits of K_l and K_r must be 1 to 23, got " +
                      std::to_string(bits));
  const int fe = o.energy_floor_exponent;
  if (fe != ArchiveOptions::kNoEnergyFloor && (fe < -126 || fe > 0))
    throw SeriesError("archive: the floor exponent of K_l and K_r must be -126 to 0, got " +
                      std::to_string(fe));
  const auto float32 = [](const std::string &name, int b) {
    return ColumnStorage{name, ColumnStorage::Type::float32, b, std::ldexp(1.0, -(b + 1))};
  };
  std::vector<ColumnStorage> out;
  for (const std::string &name : s.names) {
    if (is_one_of(name, {column_name(TopColumn::n_pile), column_name(TopColumn::top_id),
                         column_name(TopColumn::n_removed)}))
      out.push_back({name, ColumnStorage::Type::int32, 0, 0.0});
    else if (name == switching_column_name())
      out.push_back({name, ColumnStorage::Type::int8, 0, 0.0});
    else if (is_one_of(name, {column_name(TopColumn::x_top), column_name(TopColumn::y_top)}))
      out.push_back(float32(name, 23));
    else if (is_one_of(name, {column_name(EnergyColumn::K_l), column_name(EnergyColumn::K_r)})) {
      out.push_back(float32(name, bits));
      if (fe != ArchiveOptions::kNoEnergyFloor) out.back().floor_step = std::ldexp(1.0, fe);
    } else
      out.push_back({name, ColumnStorage::Type::float64, 52, 0.0});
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

double floored_step(double r, int bits, int floor_exponent)
{
  const double floor = std::ldexp(1.0, floor_exponent);
  return r == 0.0 ? floor : std::max(std::ldexp(1.0, std::ilogb(r) - bits), floor);
}

double round_to_float32_floored(double v, int bits, int floor_exponent, const std::string &what)
{
  if (!std::isfinite(v) || std::fabs(v) > FLT_MAX)
    throw SeriesError(what + ": " + std::to_string(v) +
                      " is outside float32's range, which the archive stores");
  if (v == 0.0 || std::ilogb(v) - bits >= floor_exponent) return round_to_float32(v, bits, what);
  // below 2^(floor + bits): the nearest multiple of 2^floor, at most bits + 1 significant bits,
  // exact in float32 for floor >= -126 - 23 + bits
  const double n = std::round(std::ldexp(v, -floor_exponent));
  return static_cast<double>(static_cast<float>(std::ldexp(n, floor_exponent)));
}

std::vector<ColumnStorage> write_series_archive(const std::string &path, const Series &given,
                                                const ArchiveOptions &o)
{
  if (given.names.size() != given.columns.size())
    throw SeriesError(path + ": series has " + std::to_string(given.names.size()) + " names but " +
                      std::to_string(given.columns.size()) + " columns");
  // a switching archive writes K in place of K_l and K_r; else the series itself, not a copy
  Series converted;
  if (o.energy_columns == ArchiveOptions::EnergyColumns::switching)
    converted = kept_series(given, o);
  const Series &s =
      o.energy_columns == ArchiveOptions::EnergyColumns::switching ? converted : given;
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
      case ColumnStorage::Type::int8:
        if (!(v == 1.0 || v == -1.0))
          throw SeriesError(path + ": column '" + s.names[c] + "' " + row_of(s, i) + " is " +
                            std::to_string(v) + ", not a K(t) of +1 or -1");
        out[i] = v;
        break;
      case ColumnStorage::Type::float32:
        out[i] =
            storage[c].floor_step > 0.0
                ? round_to_float32_floored(v, storage[c].mantissa_bits, o.energy_floor_exponent,
                                           path + ": column '" + s.names[c] + "' " + row_of(s, i))
                : round_to_float32(v, storage[c].mantissa_bits,
                                   path + ": column '" + s.names[c] + "' " + row_of(s, i));
        break;
      }
    }
  }
  keep_energy_order(s, stored, storage, o, path);
  std::string description;
  for (const auto &st : storage) description += (description.empty() ? "" : "; ") + st.describe();
  // an archive of an archive keeps what the first one did: its bounds add to these
  if (const auto earlier = s.parameter("archive"))
    description += ". Archived again from an archive whose rule was: " + *earlier;
  detail::write_hdf5_series_file(
      path, s, {{"archive", description}},
      [&s, &stored, &storage](const hdf5::Location &file, std::size_t c) {
        const auto type =
            storage[c].type == ColumnStorage::Type::float64   ? hdf5::StoredType::float64
            : storage[c].type == ColumnStorage::Type::float32 ? hdf5::StoredType::float32
            : storage[c].type == ColumnStorage::Type::int32   ? hdf5::StoredType::int32
                                                              : hdf5::StoredType::int8;
        file.write_compressed(s.names[c], stored[c], type);
      });
  return storage;
}

} // namespace sandpile
