// Archives (sandpile/series_archive.hpp): the rounding against an independent computation of
// it, every column read back within its stated bound (exact ones bit for bit), K(t) kept
// exact where rounding would tie K_l and K_r, and every value the rules cannot store refused
// with the file, the column and the row named and nothing left behind.
#include <sandpile/series.hpp>
#include <sandpile/series_archive.hpp>

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>

using sandpile::ArchiveOptions;
using sandpile::ColumnStorage;
using sandpile::read_series;
using sandpile::round_to_float32;
using sandpile::Series;
using sandpile::SeriesError;
using sandpile::write_series_archive;
using sandpile::test::fresh_dir;

namespace fs = std::filesystem;

namespace {

// The same rounding by another road: the significand in [0.5, 1) scaled to bits + 1 binary
// digits (the leading one included), rounded half away from zero by std::round, scaled back.
double reference_rounding(double v, int bits)
{
  int e = 0;
  const double m = std::frexp(v, &e);
  return std::ldexp(std::round(std::ldexp(m, bits + 1)), e - bits - 1);
}

std::uint32_t float_bits(double v)
{
  const float f = static_cast<float>(v);
  std::uint32_t u;
  std::memcpy(&u, &f, sizeof u);
  return u;
}

std::uint64_t double_bits(double v)
{
  std::uint64_t u;
  std::memcpy(&u, &v, sizeof u);
  return u;
}

// A run's energy series: K_l and K_r spread over 10 decades, a quarter of the rows with K_l
// and K_r 1e-6 apart (12 bits tie them), times 0.1 apart (not exact in binary).
Series energy_series(std::size_t n, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> decade(-8.0, 2.0);
  Series s;
  s.names = {"time", "K_l", "K_r"};
  s.columns.assign(3, {});
  for (std::size_t i = 0; i < n; ++i) {
    const double kl = std::pow(10.0, decade(rng));
    const double kr =
        i % 4 == 0 ? kl * (1.0 + (i % 8 == 0 ? 1e-6 : -1e-6)) : std::pow(10.0, decade(rng));
    s.columns[0].push_back(2000.0 + 0.1 * static_cast<double>(i));
    s.columns[1].push_back(kl);
    s.columns[2].push_back(kr);
  }
  s.parameters = {{"engine", "test"}, {"T", "20"}};
  return s;
}

Series top_series(std::size_t n, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 3.0);
  Series s;
  s.names = {"time", "x_top", "y_top", "n_pile", "top_id", "n_removed", "extra"};
  s.columns.assign(7, {});
  for (std::size_t i = 0; i < n; ++i) {
    s.columns[0].push_back(2000.0 + static_cast<double>(i));
    s.columns[1].push_back(g(rng));
    s.columns[2].push_back(30.0 + g(rng));
    s.columns[3].push_back(1000.0 + static_cast<double>(i % 17));
    s.columns[4].push_back(static_cast<double>(i * 7919 % 100003));
    s.columns[5].push_back(static_cast<double>(i / 3));
    s.columns[6].push_back(1.0 / (1.0 + static_cast<double>(i))); // kept exact
  }
  s.parameters = {{"engine", "test"}, {"T", "20"}, {"H", "20"}};
  return s;
}

const ColumnStorage &storage_of(const std::vector<ColumnStorage> &st, const std::string &name)
{
  for (const auto &c : st)
    if (c.column == name) return c;
  throw std::runtime_error("no storage for " + name);
}

} // namespace

TEST(Archive, RoundingAgreesWithAnIndependentComputationAndKeepsItsBound)
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> exponent(-37.0, 38.0), sign(-1.0, 1.0);
  for (int bits = 1; bits <= 23; ++bits) {
    const double bound = std::ldexp(1.0, -(bits + 1));
    for (int k = 0; k < 20000; ++k) {
      const double v = (sign(rng) < 0 ? -1.0 : 1.0) * std::pow(10.0, exponent(rng));
      const double r = round_to_float32(v, bits, "test");
      ASSERT_EQ(double_bits(r), double_bits(reference_rounding(v, bits))) << v << " " << bits;
      ASSERT_LE(std::fabs(r - v), bound * std::fabs(v)) << v << " " << bits;
      ASSERT_EQ(static_cast<double>(static_cast<float>(r)), r) << "not a float32: " << r;
      // at most `bits` significand bits after the leading one: the rest are zero
      ASSERT_EQ(float_bits(r) & ((1u << (23 - bits)) - 1u), 0u) << v << " " << bits;
    }
  }
  // ties go away from zero, and a carry moves into the exponent
  EXPECT_EQ(round_to_float32(1.5, 1, "t"), 1.5);
  EXPECT_EQ(round_to_float32(1.25, 1, "t"), 1.5);
  EXPECT_EQ(round_to_float32(-1.25, 1, "t"), -1.5);
  EXPECT_EQ(round_to_float32(1.75, 1, "t"), 2.0);
  EXPECT_EQ(round_to_float32(0.0, 12, "t"), 0.0);
}

TEST(Archive, EveryColumnReadsBackWithinItsBoundAndExactOnesBitForBit)
{
  const std::string dir = fresh_dir();
  const Series top = top_series(30000, 1);
  const auto st = write_series_archive(dir + "/run.top.h5", top);
  const Series back = read_series(dir + "/run.top.h5");
  ASSERT_EQ(back.names, top.names);
  ASSERT_EQ(back.rows(), top.rows());
  for (std::size_t c = 0; c < top.names.size(); ++c) {
    const ColumnStorage &s = storage_of(st, top.names[c]);
    for (std::size_t i = 0; i < top.rows(); ++i) {
      const double v = top.columns[c][i], w = back.columns[c][i];
      if (s.max_relative_error == 0.0)
        ASSERT_EQ(double_bits(w), double_bits(v)) << top.names[c] << " row " << i;
      else
        ASSERT_LE(std::fabs(w - v), s.max_relative_error * std::fabs(v)) << top.names[c];
    }
  }
  EXPECT_EQ(storage_of(st, "time").type, ColumnStorage::Type::float64);
  EXPECT_EQ(storage_of(st, "n_pile").type, ColumnStorage::Type::int32);
  EXPECT_EQ(storage_of(st, "x_top").type, ColumnStorage::Type::float32);
  EXPECT_EQ(storage_of(st, "extra").type, ColumnStorage::Type::float64);
  // the run's parameters come back, and the archive says what it did
  EXPECT_EQ(back.parameter("T"), std::optional<std::string>("20"));
  ASSERT_TRUE(back.parameter("archive"));
  EXPECT_NE(back.parameter("archive")->find("x_top float32 23 bits"), std::string::npos);
  EXPECT_NE(back.parameter("archive")->find("n_pile int32 (exact)"), std::string::npos);
}

ArchiveOptions without_floor()
{
  ArchiveOptions o;
  o.energy_floor_exponent = ArchiveOptions::kNoEnergyFloor;
  return o;
}

TEST(Archive, KOfEveryRowIsExactAndOnlyTiedRowsKeepMoreBitsWithoutAFloor)
{
  const std::string dir = fresh_dir();
  const Series e = energy_series(40000, 2);
  // the rows whose order 12 bits would lose, counted independently
  std::size_t tied = 0;
  for (std::size_t i = 0; i < e.rows(); ++i) {
    const double kl = e.columns[1][i], kr = e.columns[2][i];
    if ((kl < kr) != (reference_rounding(kl, 12) < reference_rounding(kr, 12))) ++tied;
  }
  ASSERT_GT(tied, 1000u); // the series was built to have them
  const auto st = write_series_archive(dir + "/run.energy.h5", e, without_floor());
  EXPECT_EQ(storage_of(st, "K_l").finer_rows, tied);
  EXPECT_EQ(storage_of(st, "K_r").finer_rows, tied);
  const Series back = read_series(dir + "/run.energy.h5");
  std::size_t at_12_bits = 0;
  for (std::size_t i = 0; i < e.rows(); ++i) {
    const double kl = e.columns[1][i], kr = e.columns[2][i];
    const double bl = back.columns[1][i], br = back.columns[2][i];
    ASSERT_EQ(kl < kr, bl < br) << "K changed at row " << i;
    ASSERT_LE(std::fabs(bl - kl), std::ldexp(1.0, -13) * kl);
    if (bl == reference_rounding(kl, 12) && br == reference_rounding(kr, 12)) ++at_12_bits;
    ASSERT_EQ(double_bits(back.columns[0][i]), double_bits(e.columns[0][i]));
  }
  EXPECT_GE(at_12_bits, e.rows() - tied); // every other row is at the stated 12 bits
  // and the archive is far smaller than the series in plain HDF5
  sandpile::write_series_hdf5(dir + "/plain.h5", e);
  EXPECT_LT(fs::file_size(dir + "/run.energy.h5") * 2, fs::file_size(dir + "/plain.h5"));
}

// The floored rounding by another road: the step max(2^(E - bits), 2^floor) with E from frexp,
// v / step rounded half away from zero by std::round.
double reference_floored(double v, int bits, int floor_exponent)
{
  if (v == 0.0) return 0.0;
  int e = 0;
  std::frexp(v, &e); // |v| in [2^(e-1), 2^e)
  const int step = std::max(e - 1 - bits, floor_exponent);
  return std::ldexp(std::round(std::ldexp(v, -step)), step);
}

TEST(Archive, FlooredRoundingAgreesWithAnIndependentComputationAndKeepsItsBound)
{
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> exponent(-40.0, 2.0);
  for (int bits : {1, 8, 12, 23})
    for (int floor_exponent : {-126, -40, -17, -5, 0}) {
      const double floor = std::ldexp(1.0, floor_exponent);
      for (int k = 0; k < 20000; ++k) {
        const double v = std::pow(10.0, exponent(rng)) * (k % 2 ? 1.0 : -1.0);
        const double r = sandpile::round_to_float32_floored(v, bits, floor_exponent, "test");
        ASSERT_EQ(double_bits(r), double_bits(reference_floored(v, bits, floor_exponent)))
            << v << " " << bits << " " << floor_exponent;
        ASSERT_EQ(static_cast<double>(static_cast<float>(r)), r) << "not a float32: " << r;
        const double step = std::max(std::ldexp(1.0, std::ilogb(v) - bits), floor);
        ASSERT_LE(std::fabs(r - v), step / 2) << v;
        if (std::fabs(v) >= std::ldexp(floor, bits)) // relative there, as without the floor
          ASSERT_EQ(double_bits(r), double_bits(round_to_float32(v, bits, "test"))) << v;
        else // a multiple of the floor step
          ASSERT_EQ(std::fmod(r, floor), 0.0) << r;
      }
    }
  // below half the floor step a value becomes 0; half of it goes away from zero
  EXPECT_EQ(sandpile::round_to_float32_floored(0.49 * std::ldexp(1.0, -17), 12, -17, "t"), 0.0);
  EXPECT_EQ(sandpile::round_to_float32_floored(0.5 * std::ldexp(1.0, -17), 12, -17, "t"),
            std::ldexp(1.0, -17));
}

TEST(Archive, WithAFloorKStaysExactByRaisingTheLargerOfATiedPairOneStep)
{
  const std::string dir = fresh_dir();
  const Series e = energy_series(40000, 12); // 10 decades: most values below 2^12 F
  ArchiveOptions o;                          // the default: B = 12, F = 2^-19
  ASSERT_EQ(o.energy_floor_exponent, -19);
  std::size_t tied = 0;
  for (std::size_t i = 0; i < e.rows(); ++i) {
    const double kl = e.columns[1][i], kr = e.columns[2][i];
    // K = +1 where K_l < K_r: a tie loses it there only (where K_l > K_r it is -1 anyway)
    tied += kl < kr && reference_floored(kl, 12, -19) == reference_floored(kr, 12, -19);
  }
  ASSERT_GT(tied, 3000u);
  const auto st = write_series_archive(dir + "/run.energy.h5", e, o);
  EXPECT_EQ(storage_of(st, "K_l").raised_rows, tied);
  EXPECT_EQ(storage_of(st, "K_l").finer_rows, 0u);
  const Series back = read_series(dir + "/run.energy.h5");
  std::size_t raised = 0;
  for (std::size_t i = 0; i < e.rows(); ++i) {
    const double kl = e.columns[1][i], kr = e.columns[2][i];
    const double bl = back.columns[1][i], br = back.columns[2][i];
    ASSERT_EQ(kl < kr, bl < br) << "K changed at row " << i;
    const double gl = reference_floored(kl, 12, -19), gr = reference_floored(kr, 12, -19);
    if (gl != gr || kl > kr) { // K kept by the plain floored rounding of both
      ASSERT_EQ(bl, gl) << i;
      ASSERT_EQ(br, gr) << i;
      continue;
    }
    ++raised; // the smaller stays, the larger is one step above it, within 5/2 of its step
    const double low = std::min(bl, br), high = std::max(bl, br), larger = std::max(kl, kr);
    ASSERT_EQ(low, gl) << i;
    ASSERT_GT(high, low);
    const double step_larger =
        std::max(std::ldexp(1.0, std::ilogb(larger) - 12), std::ldexp(1.0, -19));
    ASSERT_LE(high - larger, 2.5 * step_larger) << i;
    ASSERT_LE(storage_of(st, "K_l").bound(larger, true), 2.5 * step_larger);
  }
  EXPECT_EQ(raised, tied);
  EXPECT_NE(back.parameter("archive")->find("floor step 2^-19"), std::string::npos);
  // the floor is what makes the archive small: the same series without it is larger
  write_series_archive(dir + "/unfloored.h5", e, without_floor());
  EXPECT_LT(fs::file_size(dir + "/run.energy.h5") * 5, fs::file_size(dir + "/unfloored.h5") * 4);
}

TEST(Archive, ASwitchingArchiveKeepsKOfEveryRowAndNothingOfTheEnergies)
{
  const std::string dir = fresh_dir();
  const Series e = energy_series(20000, 13);
  ArchiveOptions o;
  o.energy_columns = ArchiveOptions::EnergyColumns::switching;
  const auto st = write_series_archive(dir + "/run.energy.h5", e, o);
  ASSERT_EQ(st.size(), 2u);
  EXPECT_EQ(storage_of(st, "K").type, ColumnStorage::Type::int8);
  const Series back = read_series(dir + "/run.energy.h5");
  ASSERT_EQ(back.names, (std::vector<std::string>{"time", "K"}));
  std::size_t plus = 0;
  for (std::size_t i = 0; i < e.rows(); ++i) {
    const double K = e.columns[1][i] < e.columns[2][i] ? 1.0 : -1.0;
    ASSERT_EQ(back.columns[1][i], K) << i;
    ASSERT_EQ(double_bits(back.columns[0][i]), double_bits(e.columns[0][i]));
    plus += K > 0;
  }
  EXPECT_GT(plus, 5000u); // both signs present
  EXPECT_LT(plus, 15000u);
  EXPECT_EQ(back.parameter("T"), std::optional<std::string>("20"));
  // an archive of it again keeps it; a top series is not touched by the option
  write_series_archive(dir + "/again.h5", back, o);
  EXPECT_EQ(read_series(dir + "/again.h5").columns, back.columns);
  const Series top = top_series(100, 14);
  EXPECT_EQ(sandpile::kept_series(top, o).names, top.names);
  // a K column that is not K(t) is refused, naming the row
  Series bad = back;
  bad.columns[1][17] = 0.0;
  try {
    write_series_archive(dir + "/bad.h5", bad, o);
    ADD_FAILURE() << "a K of 0 was accepted";
  } catch (const SeriesError &err) {
    EXPECT_NE(std::string(err.what()).find("row 17"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("+1 or -1"), std::string::npos) << err.what();
  }
  EXPECT_FALSE(fs::exists(dir + "/bad.h5"));
}

TEST(Archive, RowsFloat32CannotTellApartKeepBothEnergiesExact)
{
  const std::string dir = fresh_dir();
  Series e = energy_series(100, 3);
  e.columns[1][50] = 1.0;
  e.columns[2][50] = std::nextafter(1.0, 2.0); // K = +1, but float32 holds both as 1
  const auto st = write_series_archive(dir + "/run.energy.h5", e, without_floor());
  EXPECT_EQ(storage_of(st, "K_l").type, ColumnStorage::Type::float64);
  EXPECT_EQ(storage_of(st, "K_r").type, ColumnStorage::Type::float64);
  const Series back = read_series(dir + "/run.energy.h5");
  for (std::size_t i = 0; i < e.rows(); ++i) {
    ASSERT_EQ(double_bits(back.columns[1][i]), double_bits(e.columns[1][i]));
    ASSERT_EQ(double_bits(back.columns[2][i]), double_bits(e.columns[2][i]));
  }
}

TEST(Archive, ValuesTheRulesCannotStoreAreRefusedAndNothingIsLeft)
{
  const std::string dir = fresh_dir();
  const auto expect_refused = [&](Series s, const std::vector<std::string> &words,
                                  ArchiveOptions o = {}) {
    const std::string path = dir + "/bad.h5";
    try {
      write_series_archive(path, s, o);
      ADD_FAILURE() << "accepted: " << words.front();
    } catch (const SeriesError &err) {
      for (const auto &w : words)
        EXPECT_NE(std::string(err.what()).find(w), std::string::npos) << err.what();
    }
    EXPECT_FALSE(fs::exists(path));
    for (const auto &f : fs::directory_iterator(dir)) ADD_FAILURE() << "left: " << f.path();
  };
  Series top = top_series(10, 4);
  top.columns[3][6] = 1000.5;
  expect_refused(top, {"bad.h5", "n_pile", "row 6", "not an integer"});
  top = top_series(10, 4);
  top.columns[4][2] = 3e9;
  expect_refused(top, {"top_id", "row 2", "int32"});
  Series e = energy_series(10, 5);
  e.columns[1][3] = 1e-40; // without a floor: below float32's normal range
  expect_refused(e, {"bad.h5", "K_l", "row 3", "float32"}, without_floor());
  e = energy_series(10, 5);
  e.columns[2][4] = 1e39;
  expect_refused(e, {"K_r", "row 4", "float32"});
  ArchiveOptions o;
  o.energy_floor_exponent = 1;
  expect_refused(energy_series(10, 6), {"floor exponent", "-126 to 0", "1"}, o);
  o.energy_floor_exponent = -127;
  expect_refused(energy_series(10, 6), {"floor exponent", "-127"}, o);
  o = {};
  o.energy_mantissa_bits = 24;
  expect_refused(energy_series(10, 6), {"1 to 23", "24"}, o);
  o.energy_mantissa_bits = 0;
  expect_refused(energy_series(10, 6), {"1 to 23"}, o);
  Series empty;
  empty.names = {"time", "K_l"};
  empty.columns.assign(2, {});
  expect_refused(empty, {"bad.h5", "at least one row"});
}
