// The dumps the real lmp writes, read by the analysis' DumpReader: one run writes the same
// snapshots with every dump_modify option that changes a dump's header or its columns (units,
// time, sort, the float format, image flag and scaled columns, header no), as `dump custom`,
// `dump custom` through gzip, `dump custom/gz` and `dump atom`, and each is checked against a
// reference dump of the same run (all columns, 17 significant digits). LAMMPS writes ITEM:
// UNITS (first snapshot) and ITEM: TIME before ITEM: TIMESTEP (header_item of its
// dump_custom.cpp and dump_atom.cpp).
#include "io/dump_recompute.hpp"
#include "lmp_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include <unistd.h>

using namespace plugin_test;

namespace {

constexpr int every = 100; // steps between snapshots
constexpr int steps = 300; // of the run: snapshots at 0, 100, 200, 300
constexpr double dt = 0.001;

const char *const columns = "id type x y vx vy omegaz radius";

// The floor of preamble() and 24 discs of type 2 above it (at heights that need all their digits,
// so that the float format shows from the first snapshot on), falling with random velocities; the
// dumps named after their options. Run once per test process.
const std::string &dump_dir()
{
  static const std::string dir = [] {
    // one directory per test process: ctest runs each test of this file as a process of its
    // own, in parallel under -j, and each makes the dumps once
    const std::string d = scratch_dir("dump_header_" + std::to_string(::getpid()));
    std::string in = preamble(2);
    in += "variable j loop 24\n"
          "label disc_loop\n"
          "create_atoms 2 single $(-12.0+v_j*1.01) $(2.0+0.1*sqrt(v_j)) 0.0\n"
          "next j\n"
          "jump SELF disc_loop\n"
          "set type 2 diameter 0.9\n"
          "set type 2 mass 0.81\n"
          "group mobile type 2\n"
          "velocity mobile create 0.5 87287 loop geom rot no\n";
    const std::string c = columns;
    const std::string e = std::to_string(every);
    in += "dump ref all custom " + e + " ref.dump " + c + "\n";
    in += "dump_modify ref format float %.17g\n";
    in += "dump ut all custom " + e + " ut.dump " + c + "\n";
    in += "dump_modify ut format float %.17g units yes time yes\n";
    in += "dump sorted all custom " + e + " sorted.dump " + c + "\n";
    in += "dump_modify sorted format float %.17g sort id\n";
    in += "dump down all custom " + e + " down.dump " + c + "\n";
    in += "dump_modify down format float %.17g sort -1\n";
    in += "dump g all custom " + e + " g.dump " + c + "\n";     // LAMMPS's %g
    in += "dump ten all custom " + e + " ten.dump " + c + "\n"; // what inputs/sandpile.in writes
    in += "dump_modify ten format float %.10g\n";
    in += "dump img all custom " + e +
          " img.dump id type xs ys ix iy iz vx vy omegaz diameter mass\n";
    in += "dump_modify img format float %.17g time yes\n";
    in += "dump pipe all custom " + e + " pipe.dump.gz " + c + "\n";
    in += "dump_modify pipe format float %.17g units yes time yes\n";
    in += "dump zlib all custom/gz " + e + " zlib.dump.gz " + c + "\n";
    in += "dump_modify zlib format float %.17g units yes time yes\n";
    in += "dump atom all atom " + e + " atom.dump\n";
    in += "dump_modify atom units yes time yes\n";
    in += "dump bare all custom " + e + " bare.dump " + c + "\n";
    in += "dump_modify bare header no\n";
    in += "run " + std::to_string(steps) + "\n";
    const LmpResult r = run_lmp(d, in);
    if (r.exit_code != 0)
      throw std::runtime_error("lmp failed (" + std::to_string(r.exit_code) + "): " + r.output);
    return d;
  }();
  return dir;
}

std::vector<sandpile::DumpSnapshot> read_all(const std::string &name)
{
  sandpile::DumpReader reader(dump_dir() + "/" + name);
  std::vector<sandpile::DumpSnapshot> all;
  for (sandpile::DumpSnapshot s; reader.next(s);) all.push_back(s);
  return all;
}

// Every snapshot of `got` is the reference's, disc by disc (matched by ID), to `tolerance`
// relative (0: the same doubles).
void expect_same_snapshots(const std::vector<sandpile::DumpSnapshot> &got,
                           const std::vector<sandpile::DumpSnapshot> &ref, double tolerance)
{
  ASSERT_EQ(got.size(), ref.size());
  for (std::size_t k = 0; k < ref.size(); ++k) {
    SCOPED_TRACE("snapshot " + std::to_string(k));
    EXPECT_EQ(got[k].timestep, ref[k].timestep);
    const auto &a = got[k].discs, &b = ref[k].discs;
    ASSERT_EQ(a.id.size(), b.id.size());
    const auto at = index_by_id(got[k]);
    for (std::size_t i = 0; i < b.id.size(); ++i) {
      ASSERT_EQ(at.count(b.id[i]), 1u) << "disc " << b.id[i];
      const std::size_t j = at.at(b.id[i]);
      EXPECT_EQ(got[k].type[j], ref[k].type[i]);
      EXPECT_EQ(a.fixed[j], b.fixed[i]);
      const std::vector<std::pair<const std::vector<double> *, const std::vector<double> *>> f = {
          {&a.x, &b.x},         {&a.y, &b.y},           {&a.vx, &b.vx},    {&a.vy, &b.vy},
          {&a.omega, &b.omega}, {&a.radius, &b.radius}, {&a.mass, &b.mass}};
      for (std::size_t m = 0; m < f.size(); ++m) {
        const double u = (*f[m].first)[j], v = (*f[m].second)[i];
        if (tolerance == 0)
          EXPECT_EQ(u, v) << "field " << m << " of disc " << b.id[i];
        else
          EXPECT_NEAR(u, v, tolerance * std::max(1.0, std::fabs(v)))
              << "field " << m << " of disc " << b.id[i];
      }
    }
  }
}

void expect_dump_error(const std::function<void()> &fn, const std::vector<std::string> &fragments)
{
  try {
    fn();
    ADD_FAILURE() << "no DumpError";
  } catch (const sandpile::DumpError &e) {
    for (const auto &f : fragments)
      EXPECT_NE(std::string(e.what()).find(f), std::string::npos)
          << "'" << e.what() << "' lacks '" << f << "'";
  }
}

} // namespace

// The reference itself: four snapshots of 104 discs, moving, no time item.
TEST(DumpHeader, TheReferenceDumpHoldsTheRun)
{
  const auto ref = read_all("ref.dump");
  ASSERT_EQ(ref.size(), std::size_t(steps / every + 1));
  for (std::size_t k = 0; k < ref.size(); ++k) {
    EXPECT_EQ(ref[k].timestep, long(k) * every);
    EXPECT_FALSE(ref[k].has_time);
    ASSERT_EQ(ref[k].discs.id.size(), 104u);
  }
  const auto at0 = index_by_id(ref[0]), at3 = index_by_id(ref[3]);
  EXPECT_NE(ref[0].discs.y[at0.at(100)], ref[3].discs.y[at3.at(100)]);
  EXPECT_NE(ref[3].discs.vx[at3.at(100)], 0.0);
}

// dump_modify units yes time yes: ITEM: UNITS and ITEM: TIME before ITEM: TIMESTEP.
TEST(DumpHeader, UnitsAndTimeAreReadAndTheTimeIsLammpsOwn)
{
  const std::string text = read_text(dump_dir() + "/ut.dump");
  ASSERT_EQ(text.rfind("ITEM: UNITS\nlj\nITEM: TIME\n0\nITEM: TIMESTEP\n0\n", 0), 0u)
      << text.substr(0, 80);
  const auto ut = read_all("ut.dump");
  expect_same_snapshots(ut, read_all("ref.dump"), 0);
  for (const auto &s : ut) {
    EXPECT_TRUE(s.has_time);
    EXPECT_NEAR(s.time, s.timestep * dt, 1e-15);
  }
  EXPECT_EQ(ut[2].time, 0.2);
  // recompute: the same series as from the reference, the times from ITEM: TIME
  const sandpile::RecomputedSeries a =
      sandpile::recompute_from_dumps({dump_dir() + "/ut.dump"}, {});
  const sandpile::RecomputedSeries b =
      sandpile::recompute_from_dumps({dump_dir() + "/ref.dump"}, {});
  ASSERT_EQ(a.top.rows(), 4u);
  for (const char *c : {"x_top", "y_top", "n_pile", "top_id"})
    EXPECT_EQ(a.top.column(c), b.top.column(c)) << c;
  EXPECT_EQ(a.energy.column("K_l"), b.energy.column("K_l"));
  EXPECT_EQ(a.top.column("time")[2], 0.2);
}

// dump_modify sort id and sort -1 (descending IDs): the same discs, in the order written.
TEST(DumpHeader, SortedDumpsGiveEachDiscItsOwnNumbers)
{
  const auto ref = read_all("ref.dump");
  const auto up = read_all("sorted.dump"), down = read_all("down.dump");
  expect_same_snapshots(up, ref, 0);
  expect_same_snapshots(down, ref, 0);
  for (const auto &s : up) EXPECT_TRUE(std::is_sorted(s.discs.id.begin(), s.discs.id.end()));
  for (const auto &s : down) {
    EXPECT_TRUE(std::is_sorted(s.discs.id.rbegin(), s.discs.id.rend()));
    EXPECT_EQ(s.discs.id.front(), 104);
  }
}

// dump_modify format float: LAMMPS's default %g is judged low precision, %.10g is not, and the
// values are the reference's to the digits written.
TEST(DumpHeader, TheFloatFormatIsJudgedAndItsDigitsRead)
{
  const auto ref = read_all("ref.dump");
  sandpile::DumpReader g(dump_dir() + "/g.dump"), ten(dump_dir() + "/ten.dump");
  std::vector<sandpile::DumpSnapshot> gs, tens;
  for (sandpile::DumpSnapshot s; g.next(s);) gs.push_back(s);
  for (sandpile::DumpSnapshot s; ten.next(s);) tens.push_back(s);
  EXPECT_TRUE(g.low_precision());
  EXPECT_LE(g.coordinate_digits(), 6);
  EXPECT_FALSE(ten.low_precision());
  EXPECT_GE(ten.coordinate_digits(), 9);
  expect_same_snapshots(gs, ref, 6e-6);
  expect_same_snapshots(tens, ref, 6e-10);
}

// Scaled coordinates (xs ys, unscaled with each snapshot's shrink-wrapped box), image flag
// columns (ix iy iz, skipped), diameter and mass, with time yes.
TEST(DumpHeader, ScaledAndImageFlagColumnsGiveTheReferencePositions)
{
  const auto img = read_all("img.dump");
  expect_same_snapshots(img, read_all("ref.dump"), 1e-13);
  for (const auto &s : img) EXPECT_NEAR(s.time, s.timestep * dt, 1e-15);
}

// A dump piped through gzip (a file named *.gz) and dump custom/gz (zlib, the COMPRESS package),
// both with units and time: the plain dump's snapshots.
TEST(DumpHeader, GzipDumpsAreThePlainDump)
{
  const auto ut = read_all("ut.dump");
  for (const char *name : {"pipe.dump.gz", "zlib.dump.gz"}) {
    SCOPED_TRACE(name);
    sandpile::DumpReader reader(dump_dir() + "/" + name);
    std::vector<sandpile::DumpSnapshot> all;
    for (sandpile::DumpSnapshot s; reader.next(s);) all.push_back(s);
    EXPECT_TRUE(reader.compressed());
    expect_same_snapshots(all, ut, 0);
    ASSERT_EQ(all.size(), ut.size());
    for (std::size_t k = 0; k < ut.size(); ++k) EXPECT_EQ(all[k].time, ut[k].time);
  }
}

// dump atom has no velocities nor radii: refused naming the column, after its header (units and
// time first) is read; dump_modify header no leaves no ITEM: line: refused saying so.
TEST(DumpHeader, DumpAtomAndHeaderlessDumpsAreRefusedNamingTheProblem)
{
  const std::string atom = dump_dir() + "/atom.dump";
  ASSERT_EQ(read_text(atom).rfind("ITEM: UNITS\nlj\nITEM: TIME\n0\nITEM: TIMESTEP\n0\n", 0), 0u);
  expect_dump_error([&] { read_all("atom.dump"); },
                    {atom + ":13:", "ITEM: ATOMS header lacks the column vx"});
  const std::string bare = dump_dir() + "/bare.dump";
  expect_dump_error([&] { read_all("bare.dump"); },
                    {bare + ":1:", "expected 'ITEM: TIMESTEP'", "dump_modify header no"});
}
