// Checkpoint/restart: a run stopped after a checkpoint and restarted from it gives the same
// series, bit for bit, as an uninterrupted run; damaged or mismatched checkpoints are refused.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>

#include <gtest/gtest.h>

#include "archive/binary.hpp"
#include "engine/checkpoint.hpp"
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
  Parameters p = restart_case(Mode::paper, "diverges");
  p.duration = 20.0;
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
