// inputs/sandpile.in end to end: the same run on 1 and 2 MPI ranks, and the same run
// split by write_restart / read_restart, give the same discs and the same series.
#include "lmp_run.hpp"

#include <sandpile/series_schema.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>

using namespace plugin_test;

namespace {

const std::string input_file = std::string(SANDPILE_TEST_INPUTS) + "/sandpile.in";

// A short, fast, deterministic run: a disc every 2 from H = 10 for `run` time units
// (T = 2: a released disc has fallen g T^2/2 = 2 > d + (a drop of y_top) when the next
// one comes). The first -var of a name wins in LAMMPS: `extra` comes first.
std::string sandpile_args(const std::string &extra)
{
  return extra + " -var T 2 -var H 10 -var seed 2024 -var prefix out -var dump 1";
}

LmpResult run_sandpile(const std::string &name, const std::string &extra, int nprocs = 1,
                       const std::string &dir_in = "")
{
  std::string dir = dir_in.empty() ? scratch_dir(name) : dir_in;
  return run_lmp(dir, read_text(input_file), nprocs, sandpile_args(extra));
}

std::map<double, std::vector<double>> rows_by_time(const Series &s)
{
  std::map<double, std::vector<double>> m;
  auto time = s.column("time");
  for (std::size_t k = 0; k < s.rows.size(); k++) m[time[k]] = s.rows[k];
  return m;
}

// Two runs agree when rows at the same time agree. Different rank counts or a restart
// change the order of floating-point sums (forces, ghost exchange), so trajectories
// differ by rounding (1e-16) amplified over a few collisions: 1e-6 absolute on
// positions and energies of order 1 is far above that and far below any real change.
void expect_same_series(const Series &a, const Series &b, std::size_t min_common)
{
  ASSERT_EQ(a.names, b.names);
  auto ra = rows_by_time(a), rb = rows_by_time(b);
  std::size_t common = 0;
  for (const auto &[t, row] : ra) {
    auto it = rb.find(t);
    if (it == rb.end()) continue;
    common++;
    for (std::size_t k = 0; k < row.size(); k++)
      EXPECT_NEAR(row[k], it->second[k], 1e-6) << "column " << a.names[k] << " at time " << t;
  }
  EXPECT_GE(common, min_common);
}

void expect_same_discs(const std::map<long, DumpAtom> &a, const std::map<long, DumpAtom> &b)
{
  ASSERT_EQ(a.size(), b.size());
  for (const auto &[id, atom] : a) {
    auto it = b.find(id);
    ASSERT_NE(it, b.end()) << "disc " << id << " missing";
    EXPECT_EQ(atom.type, it->second.type) << "disc " << id;
    for (std::size_t k = 0; k < atom.values.size(); k++)
      EXPECT_NEAR(atom.values[k], it->second.values[k], 1e-6) << "disc " << id << " column " << k;
    // radius and mass come from the random stream alone: exactly equal
    EXPECT_EQ(atom.values[5], it->second.values[5]) << "radius of disc " << id;
    EXPECT_EQ(atom.values[6], it->second.values[6]) << "mass of disc " << id;
  }
}

} // namespace

TEST(SandpileInput, SameDiscsAndSeriesOnOneAndTwoRanks)
{
  auto one = run_sandpile("np1", "-var run 16");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  auto two = run_sandpile("np2", "-var run 16", 2);
  ASSERT_EQ(two.exit_code, 0) << two.output;

  auto top1 = read_series(one.dir + "/out.top.txt"), top2 = read_series(two.dir + "/out.top.txt");
  ASSERT_EQ(top1.rows.size(), 17u);
  expect_same_series(top1, top2, 17);
  auto e1 = read_series(one.dir + "/out.energy.txt"), e2 = read_series(two.dir + "/out.energy.txt");
  ASSERT_EQ(e1.rows.size(), 161u);
  expect_same_series(e1, e2, 161);

  auto d1 = read_last_dump(one.dir + "/out.dump"), d2 = read_last_dump(two.dir + "/out.dump");
  // 80 floor discs + 8 fed in 16 time units
  EXPECT_EQ(d1.size(), 88u);
  expect_same_discs(d1, d2);
  // the pile exists by then: the test compares something
  EXPECT_GE(top1.column("n_pile").back(), 2.0);
}

TEST(SandpileInput, RestartSplitRunMatchesTheUnsplitRun)
{
  auto whole = run_sandpile("unsplit", "-var run 16");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;

  std::string dir = scratch_dir("split");
  // split at t = 8, a step at which a disc is inserted
  auto first = run_sandpile("", "-var run 8 -var save 1", 1, dir);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  // the second half reads the pile and the feed's state (same fix ID: same seed)
  auto second = run_sandpile(
      "", "-var run 8 -var start pile -var pile out.end.restart -var prefix second", 1, dir);
  ASSERT_EQ(second.exit_code, 0) << second.output;

  auto top_whole = read_series(whole.dir + "/out.top.txt");
  auto top_first = read_series(dir + "/out.top.txt");
  auto top_second = read_series(dir + "/second.top.txt");
  expect_same_series(top_whole, top_first, 9);
  expect_same_series(top_whole, top_second, 9); // times 8 ... 16
  auto e_whole = read_series(whole.dir + "/out.energy.txt");
  expect_same_series(e_whole, read_series(dir + "/second.energy.txt"), 81);

  // the same discs (IDs, types, radii, masses, positions) at the end
  expect_same_discs(read_last_dump(whole.dir + "/out.dump"), read_last_dump(dir + "/second.dump"));
  auto res_whole = whole.output.substr(whole.output.find("sandpile: inserted"));
  auto res_second = second.output.substr(second.output.find("sandpile: inserted"));
  EXPECT_EQ(res_whole.substr(0, res_whole.find(';')), res_second.substr(0, res_second.find(';')));
}

// A run from a saved pile must not depend on what the allocator leaves in fresh memory: after
// read_restart, LAMMPS 29 Sep 2021's pair granular has its history flags unset until
// pair_style sets them (inputs/sandpile.in issues it again). glibc's MALLOC_PERTURB_ fills
// every allocation with a byte pattern, as the sanitizer build's allocator does; without the
// pair_style the run from the pile crashed.
TEST(SandpileInput, APileStartsTheSameWhateverTheAllocatorLeftInMemory)
{
  std::string dir = scratch_dir("perturbed");
  auto first = run_sandpile("", "-var run 8 -var save 1", 1, dir);
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const std::string from_pile = "-var run 4 -var start pile -var pile out.end.restart";
  auto plain = run_sandpile("", from_pile + " -var prefix plain", 1, dir);
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  setenv("MALLOC_PERTURB_", "165", 1);
  auto perturbed = run_sandpile("", from_pile + " -var prefix perturbed", 1, dir);
  unsetenv("MALLOC_PERTURB_");
  ASSERT_EQ(perturbed.exit_code, 0) << perturbed.output;
  expect_same_series(read_series(dir + "/plain.top.txt"), read_series(dir + "/perturbed.top.txt"),
                     5);
  expect_same_series(read_series(dir + "/plain.energy.txt"),
                     read_series(dir + "/perturbed.energy.txt"), 41);
  expect_same_discs(read_last_dump(dir + "/plain.dump"), read_last_dump(dir + "/perturbed.dump"));
}

TEST(SandpileInput, SeriesFilesFollowTheSharedFormat)
{
  auto r = run_sandpile("format", "-var run 3");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto top = read_series(r.dir + "/out.top.txt");
  auto energy = read_series(r.dir + "/out.energy.txt");
  // inputs/sandpile.in names the columns in its `fix print` titles: they must be the schema's
  // (the top series of the LAMMPS path ends with top_id).
  EXPECT_EQ(top.names, sandpile::top_series(sandpile::TopColumn::top_id).names);
  EXPECT_EQ(energy.names, sandpile::energy_series().names);
  for (const char *key : {"engine", "T", "H", "seed", "dt", "contact_law", "version"}) {
    EXPECT_EQ(top.parameters.count(key), 1u) << key;
    EXPECT_EQ(energy.parameters.count(key), 1u) << key;
  }
  EXPECT_EQ(top.parameters["T"], "2");
  EXPECT_EQ(top.parameters["seed"], "2024");
  // every 1 time unit and every 0.1 time unit
  auto t = top.column("time");
  for (std::size_t k = 0; k < t.size(); k++) EXPECT_NEAR(t[k], 1.0 * k, 1e-9);
  auto te = energy.column("time");
  EXPECT_EQ(te.size(), 31u);
  for (std::size_t k = 0; k < te.size(); k++) EXPECT_NEAR(te[k], 0.1 * k, 1e-9);
  // no temporary file left behind
  EXPECT_TRUE(read_text(r.dir + "/out.top.txt.tmp").empty());
}
