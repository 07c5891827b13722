// fix sandpile/feed: when, where and what it inserts, what it removes.
#include "lmp_run.hpp"

#include <sandpile/series.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

using namespace plugin_test;

namespace {

// The hand-built pile used by the release tests (no integrator: nothing moves).
// Floor discs have IDs 1..80; these get 81.. in order.
//   81: d 0.9 resting on the floor disc at x = 0.5 (overlap 0.001)
//   82: d 0.8 on top of 81 (overlap 0.001): the top of the pile, y = 1.798
//   83, 84: d 1.0 side by side at y = 6, exactly touching distance apart (1.0 = r + r,
//           not a contact: strict inequality), both in free flight, higher than the top
const char *hand_built_pile = "create_atoms 2 single 0.5 0.949 0.0\n"
                              "create_atoms 2 single 0.5 1.798 0.0\n"
                              "create_atoms 2 single -3.0 6.0 0.0\n"
                              "create_atoms 2 single -2.0 6.0 0.0\n"
                              "set atom 81 diameter 0.9\n"
                              "set atom 82 diameter 0.8\n"
                              "set atom 83*84 diameter 1.0\n"
                              "set atom 81*84 mass 0.81\n"
                              "group mobile type 2\n";
constexpr double hand_built_top = 1.798;

} // namespace

// After n T exactly n discs, inserted at steps T, 2T, ..., n T (in steps: 500 k).
TEST(FeedSchedule, InsertsOneDiscEveryTStartingAfterT)
{
  std::string dir = scratch_dir("feed_schedule");
  std::string input =
      preamble() +
      "fix feed mobile sandpile/feed 0.5 3.0 4242 top top\n"
      "variable n equal f_feed[1]\n"
      "fix log all print 1 \"$(step) ${n}\" file steps.txt screen no title \"# step inserted\"\n"
      "run 5000\n"
      "print \"RESULT inserted $(f_feed[1])\"\n"
      "print \"RESULT present $(count(mobile))\"\n"
      "print \"RESULT next $(f_feed[4])\"\n";
  auto r = run_lmp(dir, input);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto res = read_results(r.output);
  EXPECT_EQ(res.at("inserted"), 10.0);
  EXPECT_EQ(res.at("present"), 10.0);
  EXPECT_EQ(res.at("next"), 5500.0);

  const sandpile::Series steps = sandpile::read_series(dir + "/steps.txt");
  const std::vector<double> &step = steps.column("step"), &inserted = steps.column("inserted");
  ASSERT_EQ(steps.rows(), 5001u);
  for (std::size_t k = 0; k < steps.rows(); k++) {
    ASSERT_EQ(step[k], static_cast<double>(k));
    // the disc of step 500 k is there from step 500 k on
    ASSERT_EQ(inserted[k], static_cast<double>(k / 500)) << "at step " << step[k];
  }
}

// The release point is y_top + H above the top of the *pile* (not the highest atom:
// two free discs fly higher), at x0 exactly when the offset is 0.
TEST(FeedRelease, ReleasedAboveTheTopOfAHandBuiltPile)
{
  std::string dir = scratch_dir("feed_release");
  std::string input =
      preamble(2, false) + hand_built_pile +
      "fix feed mobile sandpile/feed 0.01 4.0 7 top top x0 0.25 offset 0.0\n"
      "run 10\n"
      "write_dump mobile custom discs.dump id type x y vx vy omegaz radius mass modify format "
      "float %.17g\n"
      "print \"RESULT inserted $(f_feed[1])\"\n"
      "print \"RESULT x $(f_feed[5]:%.17g)\"\n"
      "print \"RESULT y $(f_feed[6]:%.17g)\"\n"
      "print \"RESULT ytop $(f_feed[8]:%.17g)\"\n"
      "print \"RESULT overlaps $(f_feed[3])\"\n";
  auto r = run_lmp(dir, input);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto res = read_results(r.output);
  EXPECT_EQ(res.at("inserted"), 1.0);
  EXPECT_EQ(res.at("overlaps"), 0.0);
  // y_top is a stored position: exact; y_top + H is one floating-point addition
  EXPECT_DOUBLE_EQ(res.at("ytop"), hand_built_top);
  EXPECT_DOUBLE_EQ(res.at("y"), hand_built_top + 4.0);
  EXPECT_DOUBLE_EQ(res.at("x"), 0.25);

  const sandpile::DumpSnapshot snap = read_last_snapshot(dir + "/discs.dump");
  const auto index = index_by_id(snap);
  ASSERT_EQ(index.count(85), 1u);
  const std::size_t i = index.at(85);
  EXPECT_DOUBLE_EQ(snap.discs.x[i], 0.25);
  EXPECT_DOUBLE_EQ(snap.discs.y[i], hand_built_top + 4.0);
  // diameter drawn from the default [0.8, 1.0]
  EXPECT_GE(snap.discs.radius[i], 0.4);
  EXPECT_LE(snap.discs.radius[i], 0.5);
}

// The default offset: release x uniform in [x0 - 0.01, x0 + 0.01], and not all equal.
TEST(FeedRelease, DefaultOffsetIsWithinOneHundredthOfX0)
{
  std::string dir = scratch_dir("feed_offset");
  std::string input =
      preamble() +
      // off the floor, one disc every 1.5: the previous one has fallen 1.125 > d
      "fix feed mobile sandpile/feed 1.5 40.0 99 top top x0 60.0\n"
      "fix log all print 1500 \"$(f_feed[5]:%.17g)\" file x.txt screen no title \"# x\"\n"
      "run 300000\n";
  auto r = run_lmp(dir, input);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<double> x = sandpile::read_series(dir + "/x.txt").column("x");
  ASSERT_EQ(x.size(), 201u);
  // the row of step 0 precedes the first insertion
  const auto [lo, hi] = std::minmax_element(x.begin() + 1, x.end());
  EXPECT_GE(*lo, 60.0 - 0.01);
  EXPECT_LE(*hi, 60.0 + 0.01);
  // 200 uniform draws spread over most of the range (P(range < 0.01) ~ 1e-58)
  EXPECT_GT(*hi - *lo, 0.01);
}

// A release point on an existing disc is reported (warning, counted) by default and
// stops the run with "overlap error".
TEST(FeedRelease, OverlapAtTheReleasePointIsNeverSilent)
{
  std::string base = preamble(2, false) + hand_built_pile;
  // two insertions at the same point onto a pile that does not move: the second
  // disc lands on the first
  std::string dir = scratch_dir("feed_overlap_warn");
  auto r = run_lmp(dir, base + "fix feed mobile sandpile/feed 0.01 4.0 7 top top offset 0.0\n"
                               "run 20\n"
                               "print \"RESULT overlaps $(f_feed[3])\"\n"
                               "print \"RESULT inserted $(f_feed[1])\"\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto res = read_results(r.output);
  EXPECT_EQ(res.at("inserted"), 2.0);
  EXPECT_EQ(res.at("overlaps"), 1.0);
  EXPECT_NE(r.output.find("WARNING: fix sandpile/feed: the disc released at step 20"),
            std::string::npos)
      << r.output;

  dir = scratch_dir("feed_overlap_error");
  r = run_lmp(dir, base +
                       "fix feed mobile sandpile/feed 0.01 4.0 7 top top offset 0.0 overlap error\n"
                       "run 20\n");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("ERROR: fix sandpile/feed: the disc released at step 20"),
            std::string::npos)
      << r.output;
}

// Discs that run off the floor are drained and counted: inserted = present + removed,
// in number and in mass; every disc has mass rho0 pi r^2 = D^2.
TEST(FeedDrain, InsertedEqualsPresentPlusRemoved)
{
  std::string dir = scratch_dir("feed_drain");
  std::string input =
      preamble() +
      // release over the floor's edge disc: some stay, most fall off
      "fix feed mobile sandpile/feed 0.2 2.0 31 top top x0 39.9\n"
      "run 30000\n"
      "write_dump mobile custom discs.dump id type x y vx vy omegaz radius mass modify format "
      "float %.17g\n"
      "print \"RESULT inserted $(f_feed[1])\"\n"
      "print \"RESULT removed $(f_feed[2])\"\n"
      "print \"RESULT present $(count(mobile))\"\n"
      "print \"RESULT mass_inserted $(f_feed[9]:%.17g)\"\n"
      "print \"RESULT mass_removed $(f_feed[10]:%.17g)\"\n"
      "print \"RESULT mass_present $(mass(mobile):%.17g)\"\n"
      "print \"RESULT lowest $(bound(mobile,ymin):%.17g)\"\n";
  auto r = run_lmp(dir, input);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto res = read_results(r.output);
  EXPECT_EQ(res.at("inserted"), 150.0);
  EXPECT_GT(res.at("removed"), 10.0); // the test must see removals to mean anything
  EXPECT_GT(res.at("present"), 0.0);
  EXPECT_EQ(res.at("inserted"), res.at("present") + res.at("removed"));
  // sums of ~150 masses of order 1: agree to rounding
  EXPECT_NEAR(res.at("mass_inserted"), res.at("mass_present") + res.at("mass_removed"), 1e-10);
  // the drain runs every 100 steps at y = -2: nothing survives far below it
  // (a disc falls less than 0.1 * 2.5 + g 0.1^2 / 2 < 0.3 in 100 steps from speed < 2.5)
  EXPECT_GT(res.at("lowest"), -2.5);

  const sandpile::DumpSnapshot snap = read_last_snapshot(dir + "/discs.dump");
  const sandpile::DiscState &discs = snap.discs;
  ASSERT_EQ(discs.id.size(), static_cast<std::size_t>(res.at("present")));
  for (std::size_t i = 0; i < discs.id.size(); i++) {
    double d = 2.0 * discs.radius[i];
    EXPECT_NEAR(discs.mass[i], d * d, 1e-14) << "disc " << discs.id[i];
    EXPECT_GE(d, 0.8);
    EXPECT_LE(d, 1.0);
  }
}

// Diameter classes map to consecutive atom types, each drawn with probability 1/N.
TEST(FeedClasses, ClassesMapToTypesWithEqualProbability)
{
  std::string dir = scratch_dir("feed_classes");
  std::string input = preamble(4) + "fix feed mobile sandpile/feed 1.5 40.0 5 top top x0 60.0 "
                                    "diameter classes 3 0.8 0.9 1.0 type 2 density 2.0\n"
                                    "dump d mobile custom 1500 discs.dump id type x y vx vy "
                                    "omegaz radius mass\n"
                                    "dump_modify d format float %.17g\n"
                                    "run 450000\n";
  auto r = run_lmp(dir, input);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // every disc in every snapshot: its class fixes its type, diameter and mass
  sandpile::DumpReader dump(dir + "/discs.dump");
  std::map<long, long> type_of; // by atom ID
  const double pi = std::acos(-1.0);
  for (sandpile::DumpSnapshot snap; dump.next(snap);) {
    const sandpile::DiscState &discs = snap.discs;
    for (std::size_t i = 0; i < discs.id.size(); i++) {
      const long id = discs.id[i], type = snap.type[i];
      ASSERT_GE(type, 2) << "disc " << id;
      ASSERT_LE(type, 4) << "disc " << id;
      ASSERT_EQ(type_of.emplace(id, type).first->second, type) << "disc " << id;
      double d = 0.8 + 0.1 * static_cast<double>(type - 2);
      EXPECT_NEAR(2.0 * discs.radius[i], d, 1e-15) << "disc " << id;
      // density 2: mass = 2 pi r^2
      EXPECT_NEAR(discs.mass[i], 2.0 * pi * discs.radius[i] * discs.radius[i], 1e-14)
          << "disc " << id;
    }
  }
  ASSERT_EQ(type_of.size(), 300u);
  int count[5] = {0, 0, 0, 0, 0};
  for (const auto &[id, type] : type_of) count[type]++;
  // binomial(300, 1/3): mean 100, sd 8.2; 60 is ~5 sd below
  for (int t = 2; t <= 4; t++) EXPECT_GT(count[t], 60) << "type " << t;
}

// A disc that drained takes its atom ID with it; the next disc must not get it again
// (top_id and ID-sorted dumps would confuse two discs). Off the floor, every disc falls
// below the drain level before the next one is released, so the highest ID is gone at
// every insertion.
TEST(FeedIds, IdsAreNotReusedWhenTheNewestDiscDrained)
{
  std::string dir = scratch_dir("feed_ids");
  std::string input = preamble() +
                      // from y = 3 to y = -2 takes sqrt(10) = 3.2 < T = 5 time units
                      "fix feed mobile sandpile/feed 5.0 3.0 11 top top x0 60.0\n"
                      "dump d mobile custom 5000 discs.dump id type x y vx vy omegaz radius "
                      "mass\n"
                      "run 50000\n"
                      "print \"RESULT inserted $(f_feed[1])\"\n"
                      "print \"RESULT removed $(f_feed[2])\"\n";
  auto r = run_lmp(dir, input);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto res = read_results(r.output);
  EXPECT_EQ(res.at("inserted"), 10.0);
  EXPECT_EQ(res.at("removed"), 9.0); // all but the disc released at the last step
  // each snapshot (one per release) holds the new disc: 10 discs, 10 IDs
  EXPECT_EQ(dumped_ids(dir + "/discs.dump"),
            (std::vector<long>{81, 82, 83, 84, 85, 86, 87, 88, 89, 90}));
}

// minimize advances the step without this fix (it does not run during a minimization).
// The next run shifts the schedule by the steps the minimizer took, so the feed keeps
// its phase: the next disc comes as many steps after the start of the run as it was due
// after the end of the previous one.
TEST(FeedSchedule, MinimizeBetweenRunsShiftsTheSchedule)
{
  std::string dir = scratch_dir("feed_minimize");
  std::string input = preamble(2, false) + hand_built_pile +
                      "fix feed mobile sandpile/feed 0.5 3.0 4242 top top x0 20.0\n"
                      // a force that does not vanish, so the minimizer takes every iteration
                      "fix push mobile addforce 0.0 -1.0 0.0\n"
                      "run 200\n"
                      "min_style quickmin\n"
                      "minimize 0.0 0.0 300 1000\n"
                      "print \"RESULT step_after_minimize $(step)\"\n"
                      "run 1000\n"
                      "print \"RESULT inserted $(f_feed[1])\"\n"
                      "print \"RESULT next $(f_feed[4])\"\n";
  auto r = run_lmp(dir, input);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto res = read_results(r.output);
  ASSERT_EQ(res.at("step_after_minimize"), 500.0);
  // due 300 steps after step 200, i.e. at 800 after the minimizer's 300 steps; then 1300
  EXPECT_EQ(res.at("inserted"), 2.0);
  EXPECT_EQ(res.at("next"), 1800.0);
  EXPECT_NE(r.output.find("fix sandpile/feed: the step moved from 200 to 500 while this fix did "
                          "not run; the next insertion moves from step 500 to 800"),
            std::string::npos)
      << r.output;
}
