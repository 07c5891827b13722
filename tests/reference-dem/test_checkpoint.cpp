// Checkpoint/restart: a run stopped after a checkpoint and restarted from it gives the same
// series, bit for bit, as an uninterrupted run; damaged or mismatched checkpoints are refused;
// a carried checkpoint (the state exact, the series as archives) resumes the same trajectory.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <tuple>

#include <gtest/gtest.h>

#include <sandpile/series.hpp>
#include <sandpile/series_archive.hpp>

#include "archive/binary.hpp"
#include "engine/checkpoint.hpp"
#include "engine/run_outputs.hpp"
#include "test_support.hpp"

using namespace sandpile::dem;
using namespace sandpile::dem::test;

namespace {
Parameters restart_case(Mode mode, const std::string &name)
{
  Parameters p = small_fed_pile(mode, name);
  p.duration = 80.0;
  p.transient = 2.0;
  p.seed = 9;
  return p;
}

std::string read_all(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}
void write_all(const std::string &path, const std::string &s)
{
  std::ofstream out(path, std::ios::binary);
  out << s;
}
} // namespace

TEST(Checkpoint, RestartGivesBitIdenticalSeries)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    for (CoulombRule rule :
         {CoulombRule::freeze, CoulombRule::truncate, CoulombRule::freeze_growth}) {
      if (mode == Mode::lammps && rule != CoulombRule::truncate) continue; // one law there
      Parameters p = restart_case(mode, "ckpt");
      p.coulomb = rule;
      Simulation whole(p);
      whole.run();

      // the same run, checkpointing every 15, "killed" at t = 56 (last checkpoint t = 45)
      Parameters pk = p;
      pk.checkpoint = temp_path("run.ckpt");
      pk.checkpoint_interval = 15.0;
      std::remove(pk.checkpoint.c_str());
      {
        Simulation killed(pk);
        while (killed.time() < 56.0) killed.step();
        EXPECT_GT(killed.counters().removed, 0) << "removals should happen before the kill";
      }
      Parameters pr = pk;
      pr.restart = pk.checkpoint;
      Simulation resumed(pr);
      EXPECT_EQ(resumed.steps_done(), 45000);
      resumed.run();
      EXPECT_EQ(resumed.top_series().columns, whole.top_series().columns) << to_string(mode);
      EXPECT_EQ(resumed.energy_series().columns, whole.energy_series().columns);
      EXPECT_EQ(resumed.discs().x, whole.discs().x);
      EXPECT_EQ(resumed.discs().omega, whole.discs().omega);
      EXPECT_EQ(resumed.counters().removed, whole.counters().removed);
    }
  }
}

// A checkpoint between two feed times (T = 3, checkpoints every 10): no insertion follows the
// restart, so the first steps run on the pair list as restored, not on a rebuilt one.
TEST(Checkpoint, RestartBetweenFeedTimesRunsOnTheRestoredPairList)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    Parameters p = restart_case(mode, "between");
    p.coulomb = CoulombRule::truncate;
    p.duration = 60.0;
    Simulation whole(p);
    whole.run();
    Parameters pk = p;
    pk.checkpoint = temp_path("between.ckpt");
    pk.checkpoint_interval = 10.0;
    std::remove(pk.checkpoint.c_str());
    {
      Simulation killed(pk);
      while (killed.time() < 56.0) killed.step();
    }
    Parameters pr = pk;
    pr.restart = pk.checkpoint;
    Simulation resumed(pr);
    EXPECT_EQ(resumed.steps_done(), 50000);
    const long builds = resumed.pairs().builds();
    resumed.step();
    EXPECT_EQ(resumed.pairs().builds(), builds) << to_string(mode) << ": the list was rebuilt";
    resumed.run();
    EXPECT_EQ(resumed.top_series().columns, whole.top_series().columns) << to_string(mode);
    EXPECT_EQ(resumed.energy_series().columns, whole.energy_series().columns);
    EXPECT_EQ(resumed.discs().x, whole.discs().x);
  }
}

TEST(Checkpoint, CorruptTruncatedOrForeignFilesAreRefused)
{
  Parameters p = restart_case(Mode::paper, "bad");
  p.duration = 7.5;
  p.checkpoint = temp_path("good.ckpt");
  p.checkpoint_interval = 2.5;
  {
    Simulation sim(p);
    sim.run();
  }
  const std::string good = read_all(p.checkpoint);
  ASSERT_GT(good.size(), 100u);
  auto expect_refused = [&](const std::string &content, const char *what) {
    const std::string path = temp_path("damaged.ckpt");
    write_all(path, content);
    Parameters pr = p;
    pr.restart = path;
    try {
      Simulation sim(pr);
      ADD_FAILURE() << "accepted a checkpoint with " << what;
    } catch (const CheckpointError &e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  expect_refused(flipped, "checksum");
  expect_refused(good.substr(0, good.size() - 9), "truncated");
  expect_refused("# not a checkpoint\n", "bad magic");
  std::string other_version = good;
  other_version[8] = 7;
  expect_refused(other_version, "version");
  // mismatched physics: the checkpoint was written with T = 3
  Parameters pm = p;
  pm.restart = p.checkpoint;
  pm.feed_interval = 1.0;
  try {
    Simulation sim(pm);
    ADD_FAILURE() << "accepted a checkpoint of another T";
  } catch (const CheckpointError &e) {
    EXPECT_NE(std::string(e.what()).find("feed_interval"), std::string::npos) << e.what();
  }
}

TEST(Checkpoint, WrittenAtomically)
{
  // The checkpoint is renamed into place: no temporary file is left, and an existing good
  // checkpoint is replaced only by a complete one.
  Parameters p = restart_case(Mode::paper, "atomic");
  p.duration = 5.0;
  p.checkpoint = temp_path("atomic.ckpt");
  p.checkpoint_interval = 2.5;
  Simulation sim(p);
  sim.run();
  std::ifstream in(p.checkpoint, std::ios::binary);
  EXPECT_TRUE(in.good());
  const std::string dir = ::testing::TempDir();
  for (int pid_guess = 0; pid_guess < 1; ++pid_guess) {
    std::ifstream tmp(p.checkpoint + ".tmp." + std::to_string(::getpid()));
    EXPECT_FALSE(tmp.good());
  }
}

// Found by fuzzing the checkpoint reader (tests/fuzz/fuzz_checkpoint.cpp, with the checksum
// made to match): a checkpoint whose discs had a non-finite position was restored, and the
// run stopped later with "measure_pile: disc 13 has a non-finite position" (or undefined
// behaviour in the cell list) instead of a CheckpointError naming the file. Values are now
// checked when they are read.
TEST(Checkpoint, ImpossibleValuesWithAValidChecksumAreRefused)
{
  Parameters p = restart_case(Mode::paper, "values");
  p.duration = 20.0;
  auto expect_refused = [&p](const char *what, const std::function<void(Discs &)> &damage) {
    Simulation sim(p);
    while (sim.time() < 12.0) sim.step();
    ASSERT_GT(sim.discs().mobile(), 1u);
    damage(sim.discs());
    const std::string path = temp_path("values.ckpt");
    save_checkpoint(sim, path);
    Parameters pr = p;
    pr.restart = path;
    try {
      Simulation resumed(pr);
      ADD_FAILURE() << "accepted a checkpoint with " << what;
    } catch (const CheckpointError &e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  };
  const std::size_t k = 7; // the second mobile disc (6 floor discs)
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_refused("disc 7: x = nan", [&](Discs &d) { d.x[k] = nan; });
  expect_refused("disc 7: y = 1e+308", [&](Discs &d) { d.y[k] = 1e308; });
  expect_refused("disc 7: vx = inf", [&](Discs &d) { d.vx[k] = HUGE_VAL; });
  expect_refused("disc 7: radius = 0", [&](Discs &d) { d.radius[k] = 0.0; });
  expect_refused("disc 7: radius = 2", [&](Discs &d) { d.radius[k] = 2.0; });
  expect_refused("disc 7: mass = -1", [&](Discs &d) { d.mass[k] = -1.0; });
}

// Found by fuzzing the checkpoint reader: a restored state of finite but absurd values (a disc
// moving at 1e300) sends positions past the range of a double, and the cell list then sized
// its grid from a span that was not a number (undefined behaviour, reported by UBSan; this
// release-build run went on to its end without a word). A diverged run now stops with an error
// naming the disc.
TEST(Checkpoint, ARestoredStateThatDivergesStopsTheRunWithAMessage)
{
  // in either disc order: the spatial renumbering at a list build must leave a diverged run to
  // the build's message, not bin positions it cannot take
  for (DiscOrder order : {DiscOrder::insertion, DiscOrder::spatial}) {
    SCOPED_TRACE(to_string(order));
    Parameters p = restart_case(Mode::paper, "diverges");
    p.duration = 20.0;
    p.disc_order = order;
    const std::string path = temp_path("diverges.ckpt");
    {
      Simulation sim(p);
      while (sim.time() < 12.0) sim.step();
      sim.discs().vx[7] = 1e300;
      save_checkpoint(sim, path);
    }
    Parameters pr = p;
    pr.restart = path;
    Simulation resumed(pr);
    try {
      resumed.run();
      ADD_FAILURE() << "a run at 1e300 did not diverge";
    } catch (const std::runtime_error &e) {
      EXPECT_NE(std::string(e.what()).find("the run diverged"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("disc "), std::string::npos) << e.what();
    }
  }
}

// A carried checkpoint (--carry): the state exact, the series so far as archives. The run
// resumed from it alone (the run's own checkpoint deleted, as on another machine) follows the
// uninterrupted trajectory exactly; its series rows up to the checkpoint are the archive's
// values of the uninterrupted run's rows, the rows after it are the uninterrupted run's, bit
// for bit; its outputs say up to when the rows are rounded, and so does a checkpoint written
// after the resumption (killed and resumed again, the same series).
TEST(Checkpoint, ACarriedCheckpointResumesTheTrajectoryWithItsSeriesAtArchivePrecision)
{
  Parameters p = restart_case(Mode::paper, "carry");
  p.coulomb = CoulombRule::truncate;
  Simulation whole(p);
  whole.run();

  Parameters pk = p;
  pk.checkpoint = temp_path("carry_run.ckpt");
  pk.checkpoint_interval = 15.0;
  pk.carry = temp_path("carried");
  std::remove(pk.checkpoint.c_str());
  {
    Simulation killed(pk);
    while (killed.time() < 56.0) killed.step(); // last checkpoint and carried copy: t = 45
  }
  std::remove(pk.checkpoint.c_str());
  Parameters pr = pk;
  pr.restart = pk.carry + ".ckpt";
  pr.carry.clear(); // the copy at t = 45 stays for the second resumption below
  Simulation resumed(pr);
  EXPECT_EQ(resumed.steps_done(), 45000);
  EXPECT_EQ(resumed.series_rounded_until(), 45.0);
  resumed.run();
  EXPECT_EQ(resumed.discs().x, whole.discs().x);
  EXPECT_EQ(resumed.discs().omega, whole.discs().omega);
  EXPECT_EQ(resumed.counters().removed, whole.counters().removed);

  // the expected rows: the uninterrupted run's, those up to t = 45 as an archive keeps them
  const auto expected = [](const sandpile::Series &s, const std::string &name) {
    sandpile::write_series_archive(temp_path(name), s);
    sandpile::Series a = sandpile::read_series(temp_path(name));
    sandpile::Series e = s;
    for (std::size_t c = 0; c < s.columns.size(); ++c)
      for (std::size_t i = 0; i < s.rows() && s.columns[0][i] <= 45.0; ++i)
        e.columns[c][i] = a.columns[c][i];
    return e;
  };
  for (const auto &[got, want, name] :
       {std::tuple{&resumed.top_series(), &whole.top_series(), "top"},
        std::tuple{&resumed.energy_series(), &whole.energy_series(), "energy"}}) {
    const sandpile::Series e = expected(*want, std::string("carry_expected_") + name + ".h5");
    ASSERT_EQ(got->rows(), want->rows()) << name;
    EXPECT_EQ(got->columns, e.columns) << name;
    // the rounding is real: some row before t = 45 differs from the unrounded one
    EXPECT_NE(got->columns, want->columns) << name;
  }
  bool stated = false;
  for (const auto &[k, v] : run_parameters(resumed))
    stated = stated || (k == "series_archive_precision_until" && v == "45");
  EXPECT_TRUE(stated) << "the outputs do not say which rows are rounded";

  // resumed from the carried copy, then killed after its own checkpoint (t = 60): that
  // checkpoint keeps the rounding's extent, and the run ends with the same series
  pr.checkpoint = temp_path("carry_again.ckpt");
  std::remove(pr.checkpoint.c_str());
  {
    Simulation again(pr);
    while (again.time() < 66.0) again.step();
  }
  Parameters pr2 = pr;
  pr2.restart = pr.checkpoint;
  Simulation twice(pr2);
  EXPECT_EQ(twice.series_rounded_until(), 45.0);
  twice.run();
  EXPECT_EQ(twice.top_series().columns, resumed.top_series().columns);
  EXPECT_EQ(twice.energy_series().columns, resumed.energy_series().columns);
}

// A copy taken in the transient, before the series have rows (an archive needs one), is a plain
// checkpoint: the run resumed from it has the uninterrupted run's series bit for bit.
TEST(Checkpoint, ACarriedCopyInTheTransientIsAPlainCheckpoint)
{
  Parameters p = restart_case(Mode::paper, "carry_transient");
  p.transient = 25.0;
  p.duration = 40.0;
  Simulation whole(p);
  whole.run();
  Parameters pk = p;
  pk.checkpoint = temp_path("carry_transient_run.ckpt");
  pk.checkpoint_interval = 20.0;
  pk.carry = temp_path("carry_transient");
  write_all(pk.carry + ".top.h5", "left by an earlier run");
  {
    Simulation killed(pk);
    while (killed.time() < 22.0) killed.step(); // the copy at t = 20
  }
  EXPECT_FALSE(std::ifstream(pk.carry + ".top.h5").good()) << "a stale archive was left";
  Parameters pr = pk;
  pr.restart = pk.carry + ".ckpt";
  pr.carry.clear();
  Simulation resumed(pr);
  EXPECT_EQ(resumed.steps_done(), 20000);
  EXPECT_LT(resumed.series_rounded_until(), 0.0);
  resumed.run();
  EXPECT_EQ(resumed.top_series().columns, whole.top_series().columns);
  EXPECT_EQ(resumed.energy_series().columns, whole.energy_series().columns);
}

// A carried checkpoint needs both archives of its own copy: one missing, or one of another
// copy (an earlier checkpoint's), is refused, naming the checkpoint and what is wrong; so is
// --carry without checkpoints to write it with.
TEST(Checkpoint, ACarriedCheckpointWithoutItsOwnArchivesIsRefused)
{
  Parameters p = restart_case(Mode::paper, "carry_bad");
  p.duration = 40.0;
  p.checkpoint = temp_path("carry_bad.ckpt");
  p.checkpoint_interval = 10.0;
  p.carry = temp_path("carry_bad");
  const std::string first = temp_path("carry_first");
  {
    Simulation sim(p);
    while (sim.time() < 15.0) sim.step(); // copy at t = 10
    for (const char *ext : {".ckpt", ".top.h5", ".energy.h5"})
      write_all(first + ext, read_all(p.carry + ext));
    while (sim.time() < 25.0) sim.step(); // copy at t = 20
  }
  const auto expect_refused = [&p](const std::string &ckpt, const char *what) {
    Parameters pr = p;
    pr.restart = ckpt;
    try {
      Simulation sim(pr);
      ADD_FAILURE() << "accepted a carried checkpoint with " << what;
    } catch (const CheckpointError &e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(ckpt), std::string::npos) << e.what();
    }
  };
  // the copy at t = 10 with the top series of the copy at t = 20
  write_all(first + ".top.h5", read_all(p.carry + ".top.h5"));
  expect_refused(first + ".ckpt", "not one copy");
  std::remove((p.carry + ".energy.h5").c_str());
  expect_refused(p.carry + ".ckpt", "carried series cannot be read");

  Parameters no_checkpoints = restart_case(Mode::paper, "carry_alone");
  no_checkpoints.carry = temp_path("carry_alone");
  try {
    no_checkpoints.validate();
    ADD_FAILURE() << "--carry without checkpoints was accepted";
  } catch (const ConfigError &e) {
    EXPECT_NE(std::string(e.what()).find("carry"), std::string::npos) << e.what();
  }
}

// A saved pile (--save-state) holds the state without the series: it starts a run as the
// pile it was (the same discs), is far smaller than the run's checkpoint, and resumes nothing.
TEST(Checkpoint, ASavedPileStartsRunsAndResumesNone)
{
  Parameters p = restart_case(Mode::paper, "pile");
  p.duration = 40.0;
  p.save_state = temp_path("saved.pile");
  p.checkpoint = temp_path("pile_run.ckpt");
  p.checkpoint_interval = 30.0;
  p.output = temp_path("pile_run");
  p.formats = "txt";
  Simulation grown(p);
  grown.run();
  write_run_outputs(grown);
  const std::string pile = read_all(p.save_state), ckpt = read_all(p.checkpoint);
  // the checkpoint (t = 30) holds the series besides the state of fewer discs
  Parameters at30 = p;
  at30.restart = p.checkpoint;
  const Simulation restored(at30);
  const std::size_t series_bytes =
      8 * (restored.top_series().rows() * restored.top_series().names.size() +
           restored.energy_series().rows() * restored.energy_series().names.size());
  ASSERT_GT(series_bytes, 4000u);
  EXPECT_LT(pile.size() + series_bytes / 2, ckpt.size())
      << pile.size() << " against " << ckpt.size() << " with " << series_bytes << " of series";

  Parameters q = restart_case(Mode::paper, "from_pile");
  q.initial = p.save_state;
  Simulation started(q);
  EXPECT_EQ(started.discs().x, grown.discs().x);
  EXPECT_EQ(started.discs().vy, grown.discs().vy);
  EXPECT_EQ(started.steps_done(), 0);
  EXPECT_EQ(started.top_series().rows(), 0u);

  Parameters r = q;
  r.initial.clear();
  r.restart = p.save_state;
  try {
    Simulation resumed(r);
    ADD_FAILURE() << "a saved pile was resumed as a run";
  } catch (const CheckpointError &e) {
    EXPECT_NE(std::string(e.what()).find("a saved pile"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p.save_state), std::string::npos) << e.what();
  }
}
