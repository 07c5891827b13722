// inputs/sandpile.in end to end: the same run on 1 and 2 MPI ranks, and the same run
// split by write_restart / read_restart, give the same discs and the same series.
#include "lmp_run.hpp"

#include <sandpile/series.hpp>
#include <sandpile/series_schema.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace plugin_test;
using sandpile::DiscState;
using sandpile::DumpSnapshot;
using sandpile::read_series;
using sandpile::Series;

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

// The row of each time of a series; its times must increase from row to row.
std::map<double, std::size_t> rows_by_time(const Series &s)
{
  std::map<double, std::size_t> rows;
  const std::vector<double> &time = s.column("time");
  for (std::size_t k = 0; k < s.rows(); k++) {
    if (k > 0) {
      EXPECT_GT(time[k], time[k - 1]) << s.source << " row " << k;
    }
    rows[time[k]] = k;
  }
  return rows;
}

// Two runs agree when rows at the same time agree. Different rank counts or a restart
// change the order of floating-point sums (forces, ghost exchange), so trajectories
// differ by rounding (1e-16) amplified over a few collisions: 1e-6 absolute on
// positions and energies of order 1 is far above that and far below any real change.
void expect_same_series(const Series &a, const Series &b, std::size_t min_common)
{
  ASSERT_EQ(a.names, b.names);
  const auto rows_b = rows_by_time(b);
  std::size_t common = 0;
  for (const auto &[t, ka] : rows_by_time(a)) {
    auto it = rows_b.find(t);
    if (it == rows_b.end()) continue;
    common++;
    for (std::size_t c = 0; c < a.names.size(); c++)
      EXPECT_NEAR(a.columns[c][ka], b.columns[c][it->second], 1e-6)
          << "column " << a.names[c] << " at time " << t;
  }
  EXPECT_GE(common, min_common);
}

// The same discs (IDs, types, radii, masses) at nearly the same place and speed.
void expect_same_discs(const DumpSnapshot &a, const DumpSnapshot &b)
{
  ASSERT_EQ(a.discs.id.size(), b.discs.id.size());
  const auto index_b = index_by_id(b);
  ASSERT_EQ(index_b.size(), b.discs.id.size()) << "an atom ID appears twice";
  const std::pair<const char *, std::vector<double> DiscState::*> moving[] = {
      {"x", &DiscState::x},
      {"y", &DiscState::y},
      {"vx", &DiscState::vx},
      {"vy", &DiscState::vy},
      {"omegaz", &DiscState::omega}};
  for (std::size_t i = 0; i < a.discs.id.size(); i++) {
    const long id = a.discs.id[i];
    auto it = index_b.find(id);
    ASSERT_NE(it, index_b.end()) << "disc " << id << " missing";
    const std::size_t j = it->second;
    EXPECT_EQ(a.type[i], b.type[j]) << "disc " << id;
    for (const auto &[name, column] : moving)
      EXPECT_NEAR((a.discs.*column)[i], (b.discs.*column)[j], 1e-6)
          << "disc " << id << " column " << name;
    // radius and mass come from the random stream alone: exactly equal
    EXPECT_EQ(a.discs.radius[i], b.discs.radius[j]) << "radius of disc " << id;
    EXPECT_EQ(a.discs.mass[i], b.discs.mass[j]) << "mass of disc " << id;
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
  ASSERT_EQ(top1.rows(), 17u);
  expect_same_series(top1, top2, 17);
  auto e1 = read_series(one.dir + "/out.energy.txt"), e2 = read_series(two.dir + "/out.energy.txt");
  ASSERT_EQ(e1.rows(), 161u);
  expect_same_series(e1, e2, 161);

  auto d1 = read_last_snapshot(one.dir + "/out.dump");
  auto d2 = read_last_snapshot(two.dir + "/out.dump");
  // 80 floor discs + 8 fed in 16 time units
  EXPECT_EQ(d1.discs.id.size(), 88u);
  expect_same_discs(d1, d2);
  // the pile exists by then: the test compares something
  EXPECT_GE(top1.column("n_pile").back(), 2.0);
}

// -var layout x (slabs across the floor) and -var rebalance (fix balance moving the slabs'
// boundaries) change which rank holds a disc, not the physics: the discs and series of one
// rank, to the tolerance of the rank-count comparison above.
TEST(SandpileInput, SlabLayoutAndRebalanceKeepTheDiscsAndSeries)
{
  auto one = run_sandpile("layout_np1", "-var run 16");
  ASSERT_EQ(one.exit_code, 0) << one.output;
  auto two = run_sandpile("layout_np2", "-var run 16 -var layout x -var rebalance 2", 2);
  ASSERT_EQ(two.exit_code, 0) << two.output;
  EXPECT_NE(two.output.find("2 by 1 by 1 MPI processor grid"), std::string::npos) << two.output;
  expect_same_series(read_series(one.dir + "/out.top.txt"), read_series(two.dir + "/out.top.txt"),
                     17);
  expect_same_series(read_series(one.dir + "/out.energy.txt"),
                     read_series(two.dir + "/out.energy.txt"), 161);
  expect_same_discs(read_last_snapshot(one.dir + "/out.dump"),
                    read_last_snapshot(two.dir + "/out.dump"));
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
  expect_same_discs(read_last_snapshot(whole.dir + "/out.dump"),
                    read_last_snapshot(dir + "/second.dump"));
  auto res_whole = whole.output.substr(whole.output.find("sandpile: inserted"));
  auto res_second = second.output.substr(second.output.find("sandpile: inserted"));
  EXPECT_EQ(res_whole.substr(0, res_whole.find(';')), res_second.substr(0, res_second.find(';')));
}

namespace {

// The rows of a series file as printed (comment lines dropped), from row `from` on.
std::vector<std::string> printed_rows(const std::string &path, std::size_t from = 0)
{
  std::vector<std::string> rows;
  std::istringstream in(read_text(path));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') rows.push_back(line);
  if (from >= rows.size()) return {};
  return {rows.begin() + static_cast<std::ptrdiff_t>(from), rows.end()};
}

} // namespace

// On a real pile (the committed LAMMPS pile of the 40-disc floor, 330 discs whose contacts slide
// and are damped), a run split by write_restart / read_restart is the unsplit run bit for bit:
// every row of both series as printed (10 significant digits), on 1 and on 2 ranks, split at a
// whole time unit (after 10 of 20) and at a step that is not one (after 5.3, as a time limit's
// stop may be). At the setup of the second part LAMMPS alone computes the forces again from the
// full-step velocities (velocity Verlet's step used the half-step ones) and truncates the
// sliding contacts' histories again: without fix sandpile/continue the series parted at the
// first sample after the split. The setup also rebuilds the neighbour lists and sorts the
// atoms: without the fix's rebuild every 100 steps and the input's sort every 100 steps, the
// split after 5.3 parted 3 time units later (1 rank; 1 time unit on 2).
TEST(SandpileInput, ASplitRunOnARealPileIsTheUnsplitRunBitForBit)
{
  // the campaign's w = 40 pile (results/), written by LAMMPS 29 Sep 2021; a restart file is
  // LAMMPS's own format, which another version need not read (4 Feb 2025 cannot read its pair
  // granular section), so with another LAMMPS the test makes the pile that LAMMPS's restart from
  // the reference DEM's committed w = 40 pile (its LAMMPS data file, made a restart by
  // bench/reference-dem/lammps-pile.in; the tangential histories start from zero)
  std::string pile =
      std::string(SANDPILE_TEST_RESULTS) + "/lammps_truncate_classes_w40/pile.restart";
  const std::string input = read_text(input_file);
  if (SANDPILE_TEST_LAMMPS_VERSION_ID != 20210929) {
    const std::string made = scratch_dir("bitwise_pile");
    const std::string dem = std::string(SANDPILE_TEST_DEM) + " --mode lammps --initial " +
                            SANDPILE_TEST_RESULTS +
                            "/dem_truncate_continuous_w40/pile.ckpt --floor-discs 40 "
                            "--duration 0 --formats txt -o " +
                            made + "/zero --write-lammps-data " + made + "/pile.data --quiet";
    ASSERT_EQ(std::system((dem + " > " + made + "/dem.out 2>&1").c_str()), 0)
        << dem << "\n"
        << read_text(made + "/dem.out");
    auto convert = run_lmp(made, read_text(SANDPILE_TEST_LAMMPS_PILE_INPUT), 1,
                           "-var data pile.data -var feed no -var steps 0 -var save yes "
                           "-var restart pile.restart");
    ASSERT_EQ(convert.exit_code, 0) << convert.output;
    pile = made + "/pile.restart";
  }
  ASSERT_FALSE(read_text(pile).empty()) << pile;
  const std::string common = " -var T 2 -var H 10 -var seed 2024";
  for (int np : {1, 2}) {
    SCOPED_TRACE(std::to_string(np) + " rank(s)");
    const std::string dir = scratch_dir("bitwise_np" + std::to_string(np));
    auto whole = run_lmp(
        dir, input, np, "-var run 20 -var prefix whole -var start pile -var pile " + pile + common);
    ASSERT_EQ(whole.exit_code, 0) << whole.output;
    // the pile is there: the test compares a pile, not discs in free fall
    EXPECT_GE(read_series(dir + "/whole.top.txt").column("n_pile").back(), 300.0);
    for (const auto &[split_at, rest] : {std::pair{"10", "10"}, std::pair{"5.3", "14.7"}}) {
      SCOPED_TRACE(std::string("split after ") + split_at + " time units");
      auto first =
          run_lmp(dir, input, np,
                  std::string("-var run ") + split_at +
                      " -var save 1 -var prefix first -var start pile -var pile " + pile + common);
      ASSERT_EQ(first.exit_code, 0) << first.output;
      auto second =
          run_lmp(dir, input, np,
                  std::string("-var run ") + rest +
                      " -var prefix second -var start pile -var pile first.end.restart" + common);
      ASSERT_EQ(second.exit_code, 0) << second.output;
      EXPECT_NE(second.output.find("fix sandpile/continue: the run goes on with the forces"),
                std::string::npos)
          << second.output;
      for (const char *kind : {"top", "energy"}) {
        SCOPED_TRACE(kind);
        const auto unsplit = printed_rows(dir + "/whole." + kind + ".txt");
        auto split = printed_rows(dir + "/first." + kind + ".txt");
        ASSERT_FALSE(split.empty());
        // the second part's rows after the first part's last (a split at a sample time
        // prints that sample again)
        const double last = std::stod(split.back());
        for (const auto &row : printed_rows(dir + "/second." + kind + ".txt"))
          if (std::stod(row) > last + 1e-9) split.push_back(row);
        ASSERT_EQ(unsplit.size(), std::string(kind) == "top" ? 21u : 201u);
        ASSERT_EQ(split.size(), unsplit.size());
        for (std::size_t k = 0; k < unsplit.size(); k++)
          ASSERT_EQ(split[k], unsplit[k]) << "row " << k << " (of " << unsplit.size() << ")";
      }
    }
  }
}

// A restart file does not depend on the rank count that wrote it (LAMMPS restarts hold the atoms,
// not their decomposition): written on 1 rank and continued on 2, and written on 2 and
// continued on 1, the run goes on as the unsplit one (the same series, the same discs at the
// end) and the feed's balance of inserted, removed and present discs holds. The workflow
// relies on it: a LAMMPS point's chunks may run on any rank count (docs/workflow.md).
TEST(SandpileInput, RestartAcrossRankCountsMatchesTheUnsplitRun)
{
  auto whole = run_sandpile("unsplit_ranks", "-var run 16");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  auto e_whole = read_series(whole.dir + "/out.energy.txt");
  auto top_whole = read_series(whole.dir + "/out.top.txt");
  const auto balance = [](const std::string &out) {
    const auto at = out.find("sandpile: inserted");
    return at == std::string::npos ? std::string("(no balance line)")
                                   : out.substr(at, out.find(';', at) - at);
  };
  for (auto [np_first, np_second] : {std::pair{1, 2}, std::pair{2, 1}}) {
    SCOPED_TRACE("written on " + std::to_string(np_first) + " rank(s), continued on " +
                 std::to_string(np_second));
    std::string dir =
        scratch_dir("ranks_" + std::to_string(np_first) + "_" + std::to_string(np_second));
    auto first = run_sandpile("", "-var run 8 -var save 1", np_first, dir);
    ASSERT_EQ(first.exit_code, 0) << first.output;
    auto second =
        run_sandpile("", "-var run 8 -var start pile -var pile out.end.restart -var prefix second",
                     np_second, dir);
    ASSERT_EQ(second.exit_code, 0) << second.output;
    expect_same_series(top_whole, read_series(dir + "/second.top.txt"), 9);
    expect_same_series(e_whole, read_series(dir + "/second.energy.txt"), 81);
    expect_same_discs(read_last_snapshot(whole.dir + "/out.dump"),
                      read_last_snapshot(dir + "/second.dump"));
    EXPECT_EQ(balance(second.output), balance(whole.output));
  }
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
  expect_same_discs(read_last_snapshot(dir + "/plain.dump"),
                    read_last_snapshot(dir + "/perturbed.dump"));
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
    EXPECT_TRUE(top.parameter(key)) << key;
    EXPECT_TRUE(energy.parameter(key)) << key;
  }
  EXPECT_EQ(top.parameter("T").value_or("(none)"), "2");
  EXPECT_EQ(top.parameter("seed").value_or("(none)"), "2024");
  // every 1 time unit and every 0.1 time unit
  auto t = top.column("time");
  for (std::size_t k = 0; k < t.size(); k++) EXPECT_NEAR(t[k], 1.0 * k, 1e-9);
  auto te = energy.column("time");
  EXPECT_EQ(te.size(), 31u);
  for (std::size_t k = 0; k < te.size(); k++) EXPECT_NEAR(te[k], 0.1 * k, 1e-9);
  // no temporary file left behind
  EXPECT_TRUE(read_text(r.dir + "/out.top.txt.tmp").empty());
}
