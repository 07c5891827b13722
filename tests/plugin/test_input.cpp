// inputs/sandpile.in's own checks and its floor: a bad -var value is answered the same way
// every time, with the variable named, and -var floor N lays N floor discs centred on x = 0.
#include "lmp_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

using namespace plugin_test;

namespace {

const std::string input_file = std::string(SANDPILE_TEST_INPUTS) + "/sandpile.in";

LmpResult run_input(const std::string &dir, const std::string &vars)
{
  return run_lmp(dir, read_text(input_file), 1, "-var prefix out " + vars);
}

// The ERROR line of an output, without LAMMPS's source location.
std::string error_line(const std::string &output)
{
  auto at = output.find("ERROR");
  if (at == std::string::npos) return "";
  auto end = output.find('\n', at);
  std::string line = output.substr(at, end == std::string::npos ? std::string::npos : end - at);
  auto loc = line.find(" (");
  return loc == std::string::npos ? line : line.substr(0, loc);
}

struct Case {
  const char *name;
  const char *vars;
  const char *message;
};

void PrintTo(const Case &c, std::ostream *os)
{
  *os << c.name;
}

// A word where the input compares a number: LAMMPS 29 Sep 2021's `if "abc < 0"` reads memory
// that was never set, so without the check this was answered two ways at random.
const Case words[] = {
    {"Run", "-var run abc", "ERROR: -var run abc: not a number"},
    {"Transient", "-var transient soon", "ERROR: -var transient soon: not a number"},
    {"Thermo", "-var thermo often", "ERROR: -var thermo often: not a number"},
    {"Balance", "-var start grow -var balance high", "ERROR: -var balance high: not a number"},
    {"Floor", "-var floor wide", "ERROR: -var floor wide: not a number"},
    {"OddFloor", "-var floor 41",
     "ERROR: -var floor 41: the floor must be an even number >= 2 of discs"},
    {"Rebalance", "-var rebalance often", "ERROR: -var rebalance often: not a number"},
    {"NegativeRebalance", "-var rebalance -1",
     "ERROR: -var rebalance -1: the interval must be >= 0 time units, 0 for never"},
    {"Layout", "-var layout y",
     "ERROR: -var layout y: use auto, the grid LAMMPS chooses, or x, slabs across the floor"},
};

class InputWord : public ::testing::TestWithParam<Case> {};

} // namespace

// Five runs, one answer: the variable and its value named, exit status 1.
TEST_P(InputWord, IsRefusedTheSameWayEveryTime)
{
  const Case &c = GetParam();
  for (int run = 0; run < 5; ++run) {
    auto r = run_input(scratch_dir(std::string("input_word_") + c.name), c.vars);
    EXPECT_NE(r.exit_code, 0) << "run " << run << ":\n" << r.output;
    EXPECT_EQ(error_line(r.output), c.message) << "run " << run << ":\n" << r.output;
  }
}

INSTANTIATE_TEST_SUITE_P(SandpileInput, InputWord, ::testing::ValuesIn(words),
                         [](const ::testing::TestParamInfo<Case> &param) {
                           return std::string(param.param.name);
                         });

// -var floor 40: 40 floor discs of diameter 1 at x = -19.5 ... 19.5, y = 0 (the paper's 80 by
// default), and the feed drops onto them.
TEST(SandpileInput, FloorVariableLaysThatManyDiscsCentredOnZero)
{
  for (int floor : {40, 80}) {
    std::string dir = scratch_dir("input_floor_" + std::to_string(floor));
    std::string vars = "-var T 2 -var H 5 -var seed 3 -var run 0 -var dump 1";
    if (floor != 80) vars += " -var floor " + std::to_string(floor);
    auto r = run_input(dir, vars);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    auto snap = read_last_snapshot(dir + "/out.dump");
    int n_floor = 0;
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = 0; i < snap.discs.x.size(); ++i) {
      if (snap.type[i] != 1) continue;
      ++n_floor;
      lo = std::min(lo, snap.discs.x[i]);
      hi = std::max(hi, snap.discs.x[i]);
      EXPECT_EQ(snap.discs.y[i], 0.0);
      EXPECT_EQ(snap.discs.radius[i], 0.5);
    }
    EXPECT_EQ(n_floor, floor);
    EXPECT_DOUBLE_EQ(lo, -0.5 * floor + 0.5);
    EXPECT_DOUBLE_EQ(hi, 0.5 * floor - 0.5);
  }
}

// -var walltime: LAMMPS's timer stops the run at the limit; the input then keeps the state
// (out.timeout.restart), leaves the series under their .tmp names, says so and exits 3; the
// state continues as any saved pile does, with the disc balance holding.
TEST(SandpileInput, WalltimeStopsTheRunKeepingItsState)
{
  std::string dir = scratch_dir("input_walltime");
  // 2000 time units (2e6 steps) cannot finish in 1 s
  auto r = run_input(dir, "-var T 2 -var H 5 -var seed 3 -var run 2000 -var walltime 1");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(
      error_line(r.output).find("ERROR: -var walltime 1: the time limit stopped the run at step"),
      std::string::npos)
      << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/out.timeout.restart")) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out.top.txt"))
      << "an incomplete series under its final name";
  EXPECT_TRUE(std::filesystem::exists(dir + "/out.top.txt.tmp"));
  auto next = run_lmp(dir, read_text(input_file), 1,
                      "-var prefix next -var T 2 -var H 5 -var seed 3 -var run 4 -var start pile "
                      "-var pile out.timeout.restart");
  ASSERT_EQ(next.exit_code, 0) << next.output;
  const auto at = next.output.find("sandpile: inserted ");
  ASSERT_NE(at, std::string::npos) << next.output;
  long inserted = 0, removed = 0, present = 0;
  ASSERT_EQ(std::sscanf(next.output.c_str() + at,
                        "sandpile: inserted %ld, removed %ld, present %ld", &inserted, &removed,
                        &present),
            3);
  EXPECT_GT(inserted, 0);
  EXPECT_EQ(inserted, removed + present);
}
