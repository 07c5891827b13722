// Whole runs: mass balance, determinism, the series files.
#include <algorithm>
#include <cmath>
#include <csignal>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sandpile/series.hpp>

#include "engine/checkpoint.hpp"
#include "engine/run_outputs.hpp"
#include "io/state_text.hpp"
#include "test_support.hpp"

using namespace sandpile::dem;
using namespace sandpile::dem::test;

namespace {
// Discs run off the edges of the 6-disc floor within a few tens of time units.
Parameters small_pile(Mode mode, const std::string &name)
{
  Parameters p = small_fed_pile(mode, name);
  p.coulomb = CoulombRule::truncate;
  p.duration = 60.0;
  p.transient = 10.0;
  p.seed = 42;
  return p;
}
} // namespace

TEST(Run, MassBalanceInsertedEqualsPresentPlusRemoved)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    Parameters p = small_pile(mode, "balance");
    p.duration = 150.0;
    Simulation sim(p);
    sim.run();
    const RunCounters &c = sim.counters();
    // one disc per T, the last queued one (at t = duration) is not inserted
    EXPECT_EQ(c.fed, 49) << to_string(mode);
    EXPECT_EQ(c.overlaps, 0) << to_string(mode);
    EXPECT_GT(c.removed, 2) << to_string(mode) << ": the test needs discs leaving";
    EXPECT_EQ(c.initial + c.fed, static_cast<long>(sim.discs().mobile()) + c.removed);
    // the series' removal count is the counter's
    EXPECT_EQ(sim.top_series().columns[5].back(), static_cast<double>(c.removed));
    // nothing below the removal line survives a removal check
    for (std::size_t k = sim.discs().n_fixed; k < sim.discs().size(); ++k)
      EXPECT_GE(sim.discs().y[k], -2.0 - 0.1 * 0.1 * 20);
  }
}

TEST(Run, SameSeedSameSeriesOtherSeedOtherSeries)
{
  Parameters p = small_pile(Mode::paper, "seed");
  p.duration = 30.0;
  Simulation a(p), b(p);
  a.run();
  b.run();
  EXPECT_EQ(a.top_series().columns, b.top_series().columns);
  EXPECT_EQ(a.energy_series().columns, b.energy_series().columns);
  p.seed = 43;
  Simulation c(p);
  c.run();
  EXPECT_NE(a.top_series().columns, c.top_series().columns);
}

TEST(Run, SeriesFilesReadBackInTextAndHdf5)
{
  Parameters p = small_pile(Mode::paper, "files");
  p.duration = 20.0;
  Simulation sim(p);
  sim.run();
  write_run_outputs(sim);
  for (const char *ext : {".txt", ".h5"}) {
    sandpile::Series top = sandpile::read_series(p.output + ".top" + ext);
    sandpile::Series energy = sandpile::read_series(p.output + ".energy" + ext);
    // samples for transient < t <= duration: every 1 and every 0.1
    ASSERT_EQ(top.rows(), 10u) << ext;
    ASSERT_EQ(energy.rows(), 100u) << ext;
    EXPECT_EQ(top.column("time").front(), 11.0);
    EXPECT_EQ(top.column("time").back(), 20.0);
    EXPECT_NEAR(energy.column("time").front(), 10.1, 1e-12);
    EXPECT_EQ(top.column("x_top"), sim.top_series().columns[1]) << ext; // exact round trip
    EXPECT_EQ(energy.column("K_l"), sim.energy_series().columns[1]) << ext;
    for (const char *key : {"engine", "T", "H", "seed", "dt", "contact_law", "version"})
      EXPECT_TRUE(top.parameter(key).has_value()) << key << ext;
    EXPECT_EQ(*top.parameter("engine"), "sandpile-dem");
    EXPECT_EQ(*top.parameter("T"), "3");
    EXPECT_EQ(*top.parameter("coulomb"), "truncate");
    // a non-empty pile has its top above the floor discs' centres; an empty one reports 0
    for (std::size_t r = 0; r < top.rows(); ++r) {
      if (top.column("n_pile")[r] > 0) {
        EXPECT_GT(top.column("y_top")[r], 0.5);
      } else {
        EXPECT_EQ(top.column("y_top")[r], 0.0);
      }
      EXPECT_LE(top.column("n_pile")[r], 8.0); // at most the 8 discs fed by t = 20
    }
  }
}

TEST(Run, FedDiscsAreReleasedAtTheTopPlusH)
{
  Parameters p = small_pile(Mode::paper, "release");
  p.duration = 30.0;
  p.floor_discs = 20;
  p.release_jitter = 0.0;
  Simulation sim(p);
  // step to a feed time (multiple of T = 3) at which the pile is not empty
  double y_top = 0.0;
  long fed_before = 0;
  for (int tick = 1; tick < 8 && !(y_top > 0.5); ++tick) {
    while (sim.time() < 3.0 * tick) sim.step();
    y_top = sim.observe().y_top;
    fed_before = sim.counters().fed;
  }
  ASSERT_GT(y_top, 0.5);
  // the disc queued at this feed time is inserted on the next step at y_top + H, x = x0 = 0,
  // at rest, and makes one Euler step of free fall: y = y0 + dt * 0, vy = -g dt
  sim.step();
  const Discs &d = sim.discs();
  const std::size_t k = d.size() - 1;
  EXPECT_EQ(d.x[k], 0.0);
  EXPECT_NEAR(d.y[k], y_top + 5.0, 1e-12);
  EXPECT_NEAR(d.vy[k], -p.dt, 1e-15);
  EXPECT_EQ(sim.counters().fed, fed_before + 1);
}

// Found by fuzzing the checkpoint reader (tests/fuzz/fuzz_checkpoint.cpp), whose --initial path
// reads a file without the checkpoint magic as a text state file: an id of 2e118 was converted
// to a long (undefined behaviour), a type of 2.5 was cut to 2, and a disc at x = 1e308 was
// taken. Each is now an error naming the file, the line and the column.
TEST(Run, InitialStateFileRowsMustBeDiscsARunCanTake)
{
  Parameters p = small_pile(Mode::paper, "state-file");
  p.initial = temp_path("initial.state");
  auto start_from = [&p](const std::string &row) {
    std::ofstream(p.initial) << "# sandpile-dem state\n# id type x y vx vy omega diameter\n"
                             << row << "\n";
    Simulation sim(p);
    return sim.discs().mobile();
  };
  EXPECT_EQ(start_from("7 2 0 3 0 0 0 0.9"), 1u);
  auto expect_refused = [&](const std::string &row, const char *what) {
    try {
      start_from(row);
      ADD_FAILURE() << "accepted the row '" << row << "'";
    } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find("initial.state:3: "), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_refused("2.03333e118 2 0 3 0 0 0 0.9", "column 'id': 2.03333e+118 is not a whole number");
  expect_refused("7 2.5 0 3 0 0 0 0.9", "column 'type': 2.5 is not a whole number");
  expect_refused("7 2 1e308 3 0 0 0 0.9", "column 'x': 1e+308 is beyond +-1e300");
}

// The spatial disc order changes only the order in which each disc's contact forces are summed:
// from the same pile, its run follows the insertion order's to rounding until the chaos of the
// pile amplifies the last bits (runs of the w = 160 pile agree to 1e-9 after 3 time units; a
// contact history lost in a renumbering parts them by O(1) within 0.1). The files that list the
// discs list them by id in either order.
TEST(Run, TheSpatialOrderFollowsTheInsertionOrderToRoundingAndListsDiscsById)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    Parameters grow = small_fed_pile(mode, "order-grow");
    grow.coulomb = CoulombRule::truncate;
    grow.floor_discs = 20;
    grow.feed_interval = 0.5;
    grow.release_jitter = 4.0;
    grow.duration = 60.0;
    grow.seed = 3;
    const std::string pile = temp_path("order-pile.ckpt");
    {
      Simulation g(grow);
      g.run();
      save_checkpoint(g, pile);
      ASSERT_GT(g.discs().mobile(), 60u);
    }
    Parameters p = grow;
    p.initial = pile;
    p.duration = 1.0;
    p.feed_interval = 0.25;
    Parameters q = p;
    q.disc_order = DiscOrder::spatial;
    p.output = temp_path("order-insertion");
    q.output = temp_path("order-spatial");
    Simulation a(p), b(q);
    a.run();
    b.run();
    ASSERT_EQ(a.counters().fed, b.counters().fed);
    const auto &ea = a.energy_series().columns, &eb = b.energy_series().columns;
    ASSERT_EQ(ea.size(), eb.size());
    bool differs = false;
    for (std::size_t c = 1; c < ea.size(); ++c) {
      ASSERT_EQ(ea[c].size(), eb[c].size());
      for (std::size_t r = 0; r < ea[c].size(); ++r) {
        EXPECT_NEAR(ea[c][r], eb[c][r], 1e-9 * std::fabs(ea[c][r]) + 1e-15)
            << to_string(mode) << ", column " << c << ", row " << r;
        differs = differs || ea[c][r] != eb[c][r];
      }
    }
    EXPECT_TRUE(std::is_sorted(a.discs().id.begin(), a.discs().id.end()));
    EXPECT_FALSE(std::is_sorted(b.discs().id.begin(), b.discs().id.end()))
        << "the spatial order should have renumbered the discs";
    EXPECT_TRUE(differs) << "the sums' order should have changed some last bit";
    const std::string final_state = temp_path("order-final.txt");
    write_state_text(b, final_state);
    const std::vector<StateDisc> listed = read_state_text(final_state);
    ASSERT_EQ(listed.size(), b.discs().mobile());
    for (std::size_t k = 1; k < listed.size(); ++k) EXPECT_LT(listed[k - 1].id, listed[k].id);
  }
}

// run() lets the LAMMPS-equivalent mode do the second half kick of a step with the first of the
// next when nothing happens between them (Simulation::quiet_after): every disc's state, the
// series, the counters and the dumped frames must be those of the same run taken one step() at
// a time, bit for bit, at the end and where a stop flag ends the run early (with feeding,
// removals, and checkpoints and dumps at intervals that are not multiples of the sampling one).
TEST(Run, RunLeavesTheStateOfOneStepAtATime)
{
  const auto same_state = [](const Simulation &a, const Simulation &b, const std::string &when) {
    const Discs &da = a.discs(), &db = b.discs();
    ASSERT_EQ(da.size(), db.size()) << when;
    EXPECT_EQ(da.x, db.x) << when;
    EXPECT_EQ(da.y, db.y) << when;
    EXPECT_EQ(da.vx, db.vx) << when;
    EXPECT_EQ(da.vy, db.vy) << when;
    EXPECT_EQ(da.omega, db.omega) << when;
    EXPECT_EQ(a.pairs().h0(), b.pairs().h0()) << when;
    EXPECT_EQ(a.top_series().columns, b.top_series().columns) << when;
    EXPECT_EQ(a.energy_series().columns, b.energy_series().columns) << when;
    EXPECT_EQ(a.counters().removed, b.counters().removed) << when;
  };
  const auto contents = [](const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  };
  for (Mode mode : {Mode::lammps, Mode::paper}) {
    const std::string name = to_string(mode);
    Parameters p = small_pile(mode, "fused");
    p.duration = 40.0;
    p.checkpoint = temp_path("fused.ckpt");
    p.checkpoint_interval = 7.05;
    Parameters p_run = p, p_step = p;
    p_run.dump_interval = p_step.dump_interval = 0.35;
    p_run.dump = temp_path("fused-run.dump");
    p_step.dump = temp_path("fused-step.dump");
    {
      Simulation whole(p_run), stepped(p_step);
      whole.run();
      while (stepped.steps_done() < stepped.total_steps()) stepped.step();
      ASSERT_GT(whole.counters().removed, 0) << name << ": the test needs removals";
      same_state(whole, stepped, name + ", at the end");
    }
    const std::string run_frames = contents(p_run.dump);
    EXPECT_GT(run_frames.size(), 20000u) << name; // about 85 frames after the transient
    EXPECT_EQ(run_frames, contents(p_step.dump)) << name << ": the dumped frames";
    // a stop flag (checked every 1024 steps) ends run_until with a complete state
    Simulation stopped(p), stepped_to(p);
    volatile std::sig_atomic_t stop = 1;
    EXPECT_FALSE(stopped.run_until(&stop));
    ASSERT_EQ(stopped.steps_done(), 1024);
    while (stepped_to.steps_done() < 1024) stepped_to.step();
    same_state(stopped, stepped_to, name + ", stopped");
  }
}
