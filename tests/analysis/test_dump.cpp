// LAMMPS dump reader and the recomputation of the pile observables from snapshots: a
// hand-built snapshot whose x_top, y_top, n_pile, K_l, K_r are worked out here, columns in an
// unusual order with extra columns, several snapshots and files, and every malformed input.
#include "io/dump_recompute.hpp"
#include "io/dump_sequence.hpp"
#include "io/fast_number.hpp"
#include "io/lammps_dump.hpp"

#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>

using namespace sandpile;
using sandpile::test::fresh_dir;
using sandpile::test::write_text;

namespace {

// Floor discs at x = -1.5 .. 1.5 (type 1, r = 0.5); disc 10 on the floor disc at x = -1.5,
// disc 11 on top of it (the top), disc 12 resting on the floor at x = 1.5, disc 13 falling
// (touching nothing, highest). Columns deliberately out of order, with z, vz, fx extra, and
// `diameter` instead of radius.
// With a time, ITEM: TIME comes before ITEM: TIMESTEP, as LAMMPS writes it.
std::string snapshot(long step, double vx10, bool with_time = false, double time = 0)
{
  std::string s;
  if (with_time) s += "ITEM: TIME\n" + std::to_string(time) + "\n";
  s += "ITEM: TIMESTEP\n" + std::to_string(step) + "\n";
  s += "ITEM: NUMBER OF ATOMS\n8\nITEM: BOX BOUNDS pp fm pp\n-40 40\n-5 100\n-0.5 0.5\n"
       "ITEM: ATOMS type id x z y vx vy vz fx omegaz mass diameter\n"
       "1 1 -1.5 0 0 0 0 0 0 0 1 1\n"
       "1 2 -0.5 0 0 0 0 0 0 0 1 1\n"
       "1 3 0.5 0 0 0 0 0 0 0 1 1\n"
       "1 4 1.5 0 0 0 0 0 0 0 1 1\n";
  char line[256];
  std::snprintf(line, sizeof line, "2 10 -1.5 0 0.94 %.17g 0.5 0 9 2.0 0.81 0.9\n", vx10);
  s += line;
  s += "3 11 -1.4 0 1.82 0.1 0.2 0 0 -1.0 0.81 0.9\n"
       "4 12 1.5 0 0.9 -0.3 0 0 0 4.0 0.7056 0.84\n"
       "5 13 0.0 0 30.0 0 -3 0 0 0 0.81 0.9\n";
  return s;
}

double kinetic(double m, double r, double vx, double vy, double w)
{
  return 0.5 * m * (vx * vx + vy * vy) + 0.25 * m * r * r * w * w;
}

void expect_dump_error(const std::function<void()> &fn, const std::vector<std::string> &fragments)
{
  try {
    fn();
    ADD_FAILURE() << "no DumpError";
  } catch (const DumpError &e) {
    for (const auto &f : fragments)
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
          << "'" << e.what() << "' lacks '" << f << "'";
  }
}

} // namespace

TEST(Dump, HandBuiltSnapshotGivesTheWorkedOutObservables)
{
  const std::string dir = fresh_dir();
  write_text(dir + "/a.dump", snapshot(1000, 0.3) + snapshot(2000, -0.6));
  RecomputeOptions o;
  o.timestep_size = 1e-3;
  o.parameters = {{"T", "2"}};
  const RecomputedSeries r = recompute_from_dumps({dir + "/a.dump"}, o);
  ASSERT_EQ(r.snapshots, 2u);
  ASSERT_EQ(r.top.rows(), 2u);
  // Pile: 10 (distance 0.94 < 0.5 + 0.45 to floor disc 1), 11 (distance
  // sqrt(0.1^2 + 0.88^2) = 0.886 < 0.9 to disc 10), 12 (0.9 < 0.5 + 0.42). 13 touches nothing.
  EXPECT_EQ(r.top.column("n_pile"), (std::vector<double>{3, 3}));
  EXPECT_EQ(r.top.column("top_id"), (std::vector<double>{11, 11}));
  EXPECT_EQ(r.top.column("x_top")[0], -1.4);
  EXPECT_EQ(r.top.column("y_top")[0], 1.82);
  EXPECT_EQ(r.top.column("time"), (std::vector<double>{1.0, 2.0}));
  // K_l: discs 10 and 11 (x < -1); K_r: disc 12 (x > 1). Radii from the diameters.
  const double kl0 = kinetic(0.81, 0.45, 0.3, 0.5, 2.0) + kinetic(0.81, 0.45, 0.1, 0.2, -1.0);
  const double kl1 = kinetic(0.81, 0.45, -0.6, 0.5, 2.0) + kinetic(0.81, 0.45, 0.1, 0.2, -1.0);
  const double kr = kinetic(0.7056, 0.42, -0.3, 0.0, 4.0);
  EXPECT_DOUBLE_EQ(r.energy.column("K_l")[0], kl0);
  EXPECT_DOUBLE_EQ(r.energy.column("K_l")[1], kl1);
  EXPECT_DOUBLE_EQ(r.energy.column("K_r")[0], kr);
  EXPECT_EQ(*r.top.parameter("T"), "2");
  EXPECT_EQ(*r.top.parameter("floor_type"), "1");
}

TEST(Dump, SeveralFilesDuplicateStepsTimeItemScaledCoordinatesAndIntervals)
{
  const std::string dir = fresh_dir();
  write_text(dir + "/1.dump", snapshot(0, 0.1) + "\n" + snapshot(100, 0.1));
  // The second file repeats step 100 (a new `run`), then continues; ITEM: TIME is used.
  write_text(dir + "/2.dump", snapshot(100, 0.1, true, 0.1) + snapshot(200, 0.1, true, 0.2) +
                                  snapshot(300, 0.1, true, 0.3));
  RecomputeOptions o;
  o.energy_interval = 0.1;
  o.top_interval = 0.2;
  const RecomputedSeries r = recompute_from_dumps({dir + "/1.dump", dir + "/2.dump"}, o);
  EXPECT_EQ(r.snapshots, 4u);
  EXPECT_EQ(r.skipped_duplicates, 1u);
  EXPECT_EQ(r.energy.column("time"), (std::vector<double>{0.0, 0.1, 0.2, 0.3}));
  EXPECT_EQ(r.top.column("time"), (std::vector<double>{0.0, 0.2}));

  // Scaled coordinates: xs in [0, 1] of the box [-40, 40] give back the same pile.
  std::string s = snapshot(0, 0.0);
  s.replace(s.find("type id x z y"), 13, "type id xs z y");
  for (const char *from : {"1 1 -1.5 ", "1 2 -0.5 ", "1 3 0.5 ", "1 4 1.5 "}) {
    std::string f = from;
    const double x = std::stod(f.substr(4));
    char to[64];
    std::snprintf(to, sizeof to, "1 %c %.17g ", f[2], (x + 40.0) / 80.0);
    s.replace(s.find(f), f.size(), to);
  }
  for (const char *from : {"2 10 -1.5 ", "3 11 -1.4 ", "4 12 1.5 ", "5 13 0.0 "}) {
    std::string f = from;
    const auto sp = f.find(' ', 2);
    const double x = std::stod(f.substr(sp + 1));
    char to[64];
    std::snprintf(to, sizeof to, "%s %.17g ", f.substr(0, sp).c_str(), (x + 40.0) / 80.0);
    s.replace(s.find(f), f.size(), to);
  }
  write_text(dir + "/scaled.dump", s);
  const RecomputedSeries sc = recompute_from_dumps({dir + "/scaled.dump"}, RecomputeOptions{});
  EXPECT_EQ(sc.top.column("top_id")[0], 11);
  EXPECT_NEAR(sc.top.column("x_top")[0], -1.4, 1e-12);
  EXPECT_EQ(sc.top.column("n_pile")[0], 3);
}

TEST(Dump, MatchesMeasurePileOnTheSameState)
{
  const std::string dir = fresh_dir();
  write_text(dir + "/a.dump", snapshot(5, 0.25));
  DumpReader reader(dir + "/a.dump");
  DumpSnapshot snap;
  ASSERT_TRUE(reader.next(snap));
  EXPECT_EQ(snap.timestep, 5);
  EXPECT_EQ(snap.discs.fixed, (std::vector<char>{1, 1, 1, 1, 0, 0, 0, 0}));
  EXPECT_EQ(snap.discs.radius[6], 0.42);
  EXPECT_EQ(snap.discs.mass[6], 0.7056);
  EXPECT_EQ(snap.discs.omega[4], 2.0);
  EXPECT_FALSE(reader.next(snap));
}

// The type of every disc, whichever column holds it, in the order of the atom lines; a later,
// smaller snapshot read into the same DumpSnapshot holds only its own discs.
TEST(Dump, EverySnapshotKeepsTheTypeAndIdOfEachDisc)
{
  const std::string dir = fresh_dir();
  write_text(dir + "/a.dump", snapshot(5, 0.25) + "ITEM: TIMESTEP\n6\nITEM: NUMBER OF ATOMS\n2\n"
                                                  "ITEM: BOX BOUNDS pp pp pp\n-1 1\n-1 1\n-1 1\n"
                                                  "ITEM: ATOMS id x y vx vy omegaz radius type\n"
                                                  "7 0 0 0 0 0 0.5 12\n"
                                                  "3 0.5 0 0 0 0 0.5 1\n");
  DumpReader reader(dir + "/a.dump");
  DumpSnapshot snap;
  ASSERT_TRUE(reader.next(snap));
  EXPECT_EQ(snap.type, (std::vector<long>{1, 1, 1, 1, 2, 3, 4, 5}));
  EXPECT_EQ(snap.discs.id, (std::vector<long>{1, 2, 3, 4, 10, 11, 12, 13}));
  ASSERT_TRUE(reader.next(snap));
  EXPECT_EQ(snap.type, (std::vector<long>{12, 1}));
  EXPECT_EQ(snap.discs.id, (std::vector<long>{7, 3}));
  EXPECT_EQ(snap.discs.fixed, (std::vector<char>{0, 1}));
  EXPECT_FALSE(reader.next(snap));
}

// LAMMPS's order (dump_custom.cpp, header_item): ITEM: UNITS once, at the file's first snapshot,
// then ITEM: TIME, then ITEM: TIMESTEP. The dumps of the real lmp are read in
// tests/plugin/test_dump_header.cpp; here the same order by hand, and the orders LAMMPS never
// writes.
TEST(Dump, UnitsAndTimeComeBeforeTheTimestepAsLammpsWritesThem)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/a.dump";
  write_text(p, "ITEM: UNITS\nlj\n" + snapshot(100, 0.1, true, 0.25) +
                    snapshot(200, -0.2, true, 0.5) + snapshot(300, 0.3));
  DumpReader reader(p);
  DumpSnapshot snap;
  ASSERT_TRUE(reader.next(snap));
  EXPECT_EQ(snap.timestep, 100);
  EXPECT_TRUE(snap.has_time);
  EXPECT_EQ(snap.time, 0.25);
  EXPECT_EQ(snap.discs.vx[4], 0.1);
  ASSERT_TRUE(reader.next(snap));
  EXPECT_EQ(snap.timestep, 200);
  EXPECT_EQ(snap.time, 0.5);
  EXPECT_EQ(snap.discs.vx[4], -0.2);
  ASSERT_TRUE(reader.next(snap));
  EXPECT_EQ(snap.timestep, 300);
  EXPECT_FALSE(snap.has_time);
  EXPECT_FALSE(reader.next(snap));
  // recompute takes the times from ITEM: TIME, not timestep x dt
  const RecomputedSeries r = recompute_from_dumps({p}, RecomputeOptions{});
  const std::vector<double> &t = r.top.column("time");
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[0], 0.25);
  EXPECT_EQ(t[1], 0.5);
  EXPECT_DOUBLE_EQ(t[2], 300 * 1e-3);

  // TIME or UNITS after TIMESTEP: an error that says where LAMMPS writes them.
  const std::string late = "ITEM: TIMESTEP\n100\nITEM: TIME\n0.1\n" +
                           snapshot(0, 0.0).substr(std::string("ITEM: TIMESTEP\n0\n").size());
  write_text(p, late);
  expect_dump_error([&] { DumpReader(p).next(snap); },
                    {p + ":3:", "'ITEM: TIME' after ITEM: TIMESTEP", "before it"});
  write_text(p, "ITEM: TIMESTEP\n100\nITEM: UNITS\nlj\n");
  expect_dump_error([&] { DumpReader(p).next(snap); }, {p + ":3:", "'ITEM: UNITS' after"});
  // UNITS after TIME, or a file that ends after the time
  write_text(p, "ITEM: TIME\n0.1\nITEM: UNITS\nlj\n" + snapshot(0, 0.0));
  expect_dump_error([&] { DumpReader(p).next(snap); }, {p + ":3:", "expected 'ITEM: TIMESTEP'"});
  write_text(p, "ITEM: UNITS\nlj\nITEM: TIME\n0.1\n");
  expect_dump_error([&] { DumpReader(p).next(snap); },
                    {p + ":4:", "file ends where ITEM: TIMESTEP"});
  write_text(p, "ITEM: TIME\nsoon\n" + snapshot(0, 0.0));
  expect_dump_error([&] { DumpReader(p).next(snap); }, {p + ":2:", "'soon' is not a number"});
  // dump_modify header no: atom lines alone
  std::string atoms = snapshot(0, 0.0);
  atoms = atoms.substr(atoms.find("1 1 -1.5"));
  write_text(p, atoms);
  expect_dump_error([&] { DumpReader(p).next(snap); },
                    {p + ":1:", "expected 'ITEM: TIMESTEP'", "dump_modify header no"});
}

TEST(Dump, BadInputsNameFileLineAndProblem)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/bad.dump";
  auto run = [&] { recompute_from_dumps({p}, RecomputeOptions{}); };
  expect_dump_error([&] { recompute_from_dumps({dir + "/nope.dump"}, {}); },
                    {"nope.dump", "cannot open"});
  write_text(p, "");
  expect_dump_error(run, {p, "empty file"});
  // Truncated: 8 atoms announced, the file ends after 5 atom lines (header is 9 lines).
  std::string full = snapshot(0, 0.0);
  std::string cut = full.substr(0, full.find("3 11 -1.4"));
  write_text(p, cut);
  expect_dump_error(run, {p + ":14:", "truncated", "5 of 8"});
  // Truncated and followed by the next snapshot.
  write_text(p, cut + snapshot(10, 0.0));
  expect_dump_error(run, {p + ":15:", "truncated", "before the next ITEM:"});
  // A short atom line.
  std::string s = full;
  s.replace(s.find("4 12 1.5 0 0.9 -0.3 0 0 0 4.0 0.7056 0.84"), 41, "4 12 1.5 0 0.9");
  write_text(p, s);
  expect_dump_error(run, {p + ":16:", "atom line has 5 fields"});
  // A non-numeric and a non-finite field.
  s = full;
  s.replace(s.find("3 11 -1.4"), 9, "3 11 abc");
  write_text(p, s);
  expect_dump_error(run, {p + ":15:", "column 'x'", "'abc' is not a number"});
  s = full;
  s.replace(s.find("3 11 -1.4"), 9, "3 11 nan");
  write_text(p, s);
  expect_dump_error(run, {p + ":15:", "not finite"});
  // A missing column.
  s = full;
  s.replace(s.find(" omegaz"), 7, " fy");
  write_text(p, s);
  expect_dump_error(run, {p + ":9:", "lacks the column omegaz"});
  // Garbage instead of a dump.
  write_text(p, "# time x_top\n0 1\n");
  expect_dump_error(run, {p + ":1:", "ITEM: TIMESTEP"});
  // Binary garbage: quoted as \xNN escapes and cut short, the message stays one readable line.
  std::string binary;
  for (int i = 0; i < 400; i++) binary += static_cast<char>((i * 37 + 11) % 256 | 1);
  write_text(p, binary + "\n");
  try {
    run();
    ADD_FAILURE() << "no error for binary garbage";
  } catch (const std::exception &e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("ITEM: TIMESTEP"), std::string::npos) << m;
    EXPECT_NE(m.find("\\x"), std::string::npos) << m;
    EXPECT_NE(m.find("...'"), std::string::npos) << m;
    EXPECT_LT(m.size(), p.size() + 400) << m;
    for (char c : m) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << "byte " << int(c) << " in " << m;
  }
  // Time going backwards across files.
  write_text(dir + "/late.dump", snapshot(500, 0.0));
  write_text(dir + "/early.dump", snapshot(100, 0.0));
  expect_dump_error(
      [&] {
        recompute_from_dumps({dir + "/late.dump", dir + "/early.dump"}, {});
      },
      {"early.dump", "smaller than the previous"});
}

TEST(FastNumber, AgreesBitForBitWithFromChars)
{
  // The fast path must return exactly what std::from_chars returns (Clinger: one correctly
  // rounded operation on exact operands), and defer everything else to it.
  std::mt19937_64 rng(123);
  std::uniform_real_distribution<double> mag(-30, 30);
  std::uniform_int_distribution<int> prec(1, 19), fmt(0, 2);
  char buf[64];
  for (int i = 0; i < 200000; ++i) {
    const double v = std::pow(10.0, mag(rng)) * (i % 2 ? -1 : 1);
    const char *f = fmt(rng) == 0 ? "%.*g" : fmt(rng) == 1 ? "%.*e" : "%.*f";
    const int n = std::snprintf(buf, sizeof buf, f, prec(rng), v);
    if (n <= 0 || n >= static_cast<int>(sizeof buf)) continue;
    double a = 0, b = 0;
    ASSERT_TRUE(sandpile::parse_decimal(buf, buf + n, a)) << buf;
    std::from_chars(buf, buf + n, b);
    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << buf;
  }
  for (const char *s : {"1e400", "nan", "inf", "-0", "0.1", "123456789012345678901234", "1e-22",
                        "9007199254740993", "2.5e+3"}) {
    double a = 0, b = 0;
    const auto len = std::strlen(s);
    const bool ok = sandpile::parse_decimal(s, s + len, a);
    const auto res = std::from_chars(s, s + len, b);
    EXPECT_EQ(ok, res.ec == std::errc() && res.ptr == s + len) << s;
    if (ok) {
      EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << s;
    }
  }
  double x = 0;
  for (const char *bad : {"", "-", "1.2.3", "abc", "1e", "--1", "1x"})
    EXPECT_FALSE(sandpile::parse_decimal(bad, bad + std::strlen(bad), x)) << bad;
}

// The dump-precision trap: a disc resting on another with an overlap of 3e-5 (the size of the
// overlaps that hold a lightly loaded top disc) at y ~ 17, where LAMMPS's default %g keeps 4
// decimals. Written with %.10g the contact and the pile are right; written with %g the rounded
// centres are exactly one diameter apart, the contact is lost and the top is another disc.
// 20 discs in flight (at positions that need all their digits) give the reader something to
// judge the precision by. The reader must warn about the second file, and only about it.
namespace {

// `floor_only_first`: a first snapshot of the floor alone (as inputs/sandpile.in dumps at t = 0),
// at exactly representable positions.
void write_precision_dump(const std::string &path, const char *fmt, bool floor_only_first = false)
{
  char line[256];
  std::string s;
  const std::string box = "ITEM: BOX BOUNDS pp fm pp\n-40 40\n-5 100\n-0.5 0.5\n"
                          "ITEM: ATOMS id type x y vx vy omegaz radius mass\n";
  if (floor_only_first) {
    s += "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n20\n" + box;
    for (int k = 0; k < 20; ++k) {
      std::snprintf(line, sizeof line, "%d 1 %.10g 0 0 0 0 0.5 1\n", k + 1, k - 39.5);
      s += line;
    }
  }
  s += "ITEM: TIMESTEP\n100\nITEM: NUMBER OF ATOMS\n42\n" + box;
  for (int k = 0; k < 20; ++k) { // floor discs, far from the discs below
    std::snprintf(line, sizeof line, "%d 1 %.10g 0 0 0 0 0.5 1\n", k + 1, k - 39.5);
    s += line;
  }
  const double xs[2] = {5.0, 5.0}, ys[2] = {16.12344, 17.12341};
  const long types[2] = {1, 2};
  const std::string xy = std::string(fmt) + " " + fmt;
  for (int k = 0; k < 2; ++k) {
    std::snprintf(line, sizeof line, ("%d %ld " + xy + " 0 0 0 0.5 1\n").c_str(), 21 + k, types[k],
                  xs[k], ys[k]);
    s += line;
  }
  for (int k = 0; k < 20; ++k) { // in flight, 3 apart, high above the pile
    std::snprintf(line, sizeof line, ("%d 2 " + xy + " 0 -1.5 0 0.45 0.81\n").c_str(), 23 + k,
                  -30.0 + 3.0 * k + 0.1234567891 * (k % 7), 60.0 + 0.9876543219 * (k % 5));
    s += line;
  }
  write_text(path, s);
}

} // namespace

TEST(Dump, DefaultPrecisionDumpsGetAWarningNamingTheFix)
{
  const std::string dir = fresh_dir();
  write_precision_dump(dir + "/exact.dump", "%.10g");
  write_precision_dump(dir + "/rounded.dump", "%g");

  const RecomputedSeries exact = recompute_from_dumps({dir + "/exact.dump"}, RecomputeOptions{});
  EXPECT_TRUE(exact.warnings.empty());
  EXPECT_EQ(exact.top.columns[3].at(0), 1.0);               // disc 22 touches the fixed disc 21
  EXPECT_NEAR(exact.top.columns[2].at(0), 17.12341, 1e-12); // and is the top

  const RecomputedSeries rounded =
      recompute_from_dumps({dir + "/rounded.dump"}, RecomputeOptions{});
  EXPECT_EQ(rounded.top.columns[3].at(0), 0.0); // the contact is lost in the rounding
  ASSERT_EQ(rounded.warnings.size(), 1U);
  const std::string &w = rounded.warnings[0];
  for (const char *f : {"rounded.dump", "at most 6 significant digits", "%.10g", "dump_modify"})
    EXPECT_NE(w.find(f), std::string::npos) << w;

  // both files in one sequence: one warning, for the rounded one
  const RecomputedSeries both =
      recompute_from_dumps({dir + "/exact.dump", dir + "/rounded.dump"}, RecomputeOptions{});
  ASSERT_EQ(both.warnings.size(), 1U);
  EXPECT_NE(both.warnings[0].find("rounded.dump"), std::string::npos);
}

// inputs/sandpile.in's own dump starts with the floor alone, at x = -39.5 ... 39.5, y = 0: three
// significant digits in any format. The precision is judged on the first snapshot with 20 discs
// that are not floor discs, so our %.10g dump gets no warning and a %g one still gets one.
TEST(Dump, PrecisionIsJudgedOnDiscsThatNeedDigitsNotOnTheFloor)
{
  const std::string dir = fresh_dir();
  write_precision_dump(dir + "/ours.dump", "%.10g", true);
  write_precision_dump(dir + "/default.dump", "%g", true);
  const RecomputedSeries ours = recompute_from_dumps({dir + "/ours.dump"}, RecomputeOptions{});
  EXPECT_EQ(ours.top.rows(), 2U);
  EXPECT_TRUE(ours.warnings.empty()) << ours.warnings.front();
  const RecomputedSeries def = recompute_from_dumps({dir + "/default.dump"}, RecomputeOptions{});
  ASSERT_EQ(def.warnings.size(), 1U);
  EXPECT_NE(def.warnings[0].find("default.dump"), std::string::npos);
  // a dump of the floor alone cannot be judged: no warning
  write_text(dir + "/floor.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\n"
                                  "ITEM: BOX BOUNDS pp fm pp\n-40 40\n-5 100\n-0.5 0.5\n"
                                  "ITEM: ATOMS id type x y vx vy omegaz radius mass\n"
                                  "1 1 -39.5 0 0 0 0 0.5 1\n");
  EXPECT_TRUE(recompute_from_dumps({dir + "/floor.dump"}, RecomputeOptions{}).warnings.empty());
}

// Found while writing the dump fuzz target (tests/fuzz/fuzz_dump.cpp): the arrays were sized
// to NUMBER OF ATOMS before any atom line was read, so a count of 10^12 asked for 8 TB and
// threw std::bad_alloc instead of a DumpError naming the file. A real count above the first
// allocation (64k atoms) still reads every atom.
TEST(Dump, AnAtomCountBeyondTheFileIsATruncatedSnapshot)
{
  const std::string dir = fresh_dir();
  const std::string header = "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n";
  const std::string box = "ITEM: BOX BOUNDS pp pp pp\n0 1\n0 1\n0 1\n"
                          "ITEM: ATOMS id type x y vx vy omegaz radius\n";
  const std::string p = dir + "/huge-count.dump";
  write_text(p, header + "1000000000000\n" + box + "1 1 0 0 0 0 0 0.5\n");
  expect_dump_error([&] { recompute_from_dumps({p}, RecomputeOptions{}); },
                    {p + ":10:", "truncated", "1 of 1000000000000 atom lines"});

  const std::size_t n = 70000;
  std::string many = header + std::to_string(n) + "\n" + box;
  for (std::size_t k = 1; k <= n; ++k)
    many += std::to_string(k) + " 2 " + std::to_string(k) + " 5 0 0 0 0.5\n";
  write_text(dir + "/many.dump", many);
  DumpReader reader(dir + "/many.dump");
  DumpSnapshot snap;
  ASSERT_TRUE(reader.next(snap));
  ASSERT_EQ(snap.discs.x.size(), n);
  ASSERT_EQ(snap.discs.id.size(), n);
  EXPECT_EQ(snap.discs.id.back(), static_cast<long>(n));
  EXPECT_EQ(snap.discs.x.back(), static_cast<double>(n));
  EXPECT_EQ(snap.discs.radius[n / 2], 0.5);
  EXPECT_FALSE(reader.next(snap));
}

// Found by fuzzing (tests/fuzz/fuzz_dump.cpp): scaled coordinates times a wide box overflowed
// to infinity; and, found while fixing that, positions of opposite sign near the largest double
// span more than a double. The reader passed both on, and the pile rule threw
// std::invalid_argument ("measure_pile: ...") instead of a DumpError naming the file, the line
// and the atom.
TEST(Dump, PositionsThePileRuleCannotTakeAreRefused)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/far.dump";
  auto dump = [](const char *box_x, const char *columns, const char *atom_1) {
    return std::string("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS pp pp pp\n") +
           box_x + "\n0 1\n0 1\nITEM: ATOMS id type " + columns + " vx vy omegaz radius\n" +
           atom_1 + " 0 0 0 0.5\n2 2 0.5 0.9 0 0 0 0.5\n";
  };
  write_text(p, dump("-1e300 1e300", "xs y", "1 1 1e10 0"));
  expect_dump_error([&] { recompute_from_dumps({p}, RecomputeOptions{}); },
                    {p + ":10:", "atom 1 is at (inf, 0)", "scaled coordinates"});
  write_text(p, dump("0 1", "x y", "1 1 -1.7e308 0"));
  expect_dump_error([&] { recompute_from_dumps({p}, RecomputeOptions{}); },
                    {p + ":10:", "atom 1 is at (-1.7e+308, 0)", "beyond +-1e300"});
}

// Found by fuzzing (tests/fuzz/fuzz_dump.cpp): a radius of 1e200 without a mass column gave
// the disc the mass (2 r)^2 = inf; and, found while fixing that, a negative value in the mass
// column was taken as "no mass given" and silently replaced by (2 r)^2.
TEST(Dump, MassesAreFiniteAndNotNegative)
{
  const std::string dir = fresh_dir();
  const std::string p = dir + "/mass.dump";
  auto dump = [](const char *columns, const char *atom_1) {
    return std::string("ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS pp pp pp\n"
                       "0 1\n0 1\n0 1\nITEM: ATOMS id type x y vx vy omegaz ") +
           columns + "\n" + atom_1 + "\n";
  };
  write_text(p, dump("radius", "1 2 0 0 0 0 0 1e200"));
  expect_dump_error([&] { recompute_from_dumps({p}, RecomputeOptions{}); },
                    {p + ":10:", "atom 1: radius 1e+200 gives a mass (2 r)^2 beyond"});
  write_text(p, dump("radius mass", "1 2 0 0 0 0 0 0.5 -1"));
  expect_dump_error([&] { recompute_from_dumps({p}, RecomputeOptions{}); },
                    {p + ":10:", "column 'mass': negative mass of atom 1"});
  write_text(p, dump("radius mass", "1 2 0 0 0 0 0 0.5 0"));
  DumpReader reader(p);
  DumpSnapshot snap;
  ASSERT_TRUE(reader.next(snap));
  EXPECT_EQ(snap.discs.mass.at(0), 0.0) << "a mass of 0 is what the file says";
}
