// Avalanches of the outflow on synthetic n_removed series with known bursts: their times, sizes,
// T_a and T_c, the merge gap and its scan, the checks on n_removed, and the feed phase of
// events locked to the releases and of events independent of them.
#include "avalanche/outflow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace sandpile;

namespace {

struct Top {
  std::vector<double> time, n_removed;
};

// n_removed sampled every time unit at t = 0, 1, ..., n - 1, with q[t] discs leaving in (t-1, t].
Top outflow(std::size_t n, const std::vector<std::pair<std::size_t, double>> &departures)
{
  Top s;
  std::vector<double> q(n, 0);
  for (auto [i, count] : departures) q.at(i) += count;
  double total = 7; // the count before the series starts
  for (std::size_t i = 0; i < n; ++i) {
    total += q[i];
    s.time.push_back(static_cast<double>(i));
    s.n_removed.push_back(total);
  }
  return s;
}

} // namespace

// Three bursts: (2 discs at t = 10, 1 at 11), (5 at 20), (1 at 30, 1 at 32): with no merging the
// last is two avalanches; each starts at its first sample, ends at the first sample without a
// departure, and carries its discs.
TEST(Outflow, BurstsAreFoundWithTheirTimesAndSizes)
{
  const auto s = outflow(50, {{10, 2}, {11, 1}, {20, 5}, {30, 1}, {32, 1}});
  const auto r = detect_outflow_avalanches(s.time, s.n_removed, std::nullopt, OutflowOptions{});
  ASSERT_EQ(r.avalanches.events.size(), 4u);
  EXPECT_DOUBLE_EQ(r.avalanches.events[0].start, 10);
  EXPECT_DOUBLE_EQ(r.avalanches.events[0].end, 12);
  EXPECT_DOUBLE_EQ(r.avalanches.events[1].start, 20);
  EXPECT_DOUBLE_EQ(r.avalanches.events[1].end, 21);
  EXPECT_DOUBLE_EQ(r.avalanches.events[3].start, 32);
  ASSERT_EQ(r.sizes.size(), 4u);
  EXPECT_DOUBLE_EQ(r.sizes[0], 3);
  EXPECT_DOUBLE_EQ(r.sizes[1], 5);
  EXPECT_DOUBLE_EQ(r.sizes[2], 1);
  EXPECT_DOUBLE_EQ(r.sizes[3], 1);
  EXPECT_DOUBLE_EQ(r.departures, 10);
  // T_a: 2, 1, 1, 1; T_c: 20 - 12, 30 - 21, 32 - 31
  EXPECT_DOUBLE_EQ(r.avalanches.T_a.mean, 5.0 / 4);
  ASSERT_EQ(r.avalanches.causing.size(), 3u);
  EXPECT_DOUBLE_EQ(r.avalanches.causing[0], 8);
  EXPECT_DOUBLE_EQ(r.avalanches.causing[1], 9);
  EXPECT_DOUBLE_EQ(r.avalanches.causing[2], 1);
  EXPECT_DOUBLE_EQ(r.avalanches.ratio, (18.0 / 3) / (5.0 / 4));
  EXPECT_FALSE(r.start_phase); // no T given
}

// A merge gap of 2 joins bursts one empty sample apart (quiet time 1) but not two (quiet time
// 2); the scan reports each gap's count and mean size, and its first row (gap 0) is the primary.
TEST(Outflow, TheMergeGapJoinsShortQuietSpellsAndTheScanFollowsIt)
{
  const auto s = outflow(60, {{10, 1}, {12, 1}, {20, 1}, {23, 2}, {40, 4}});
  OutflowOptions o;
  o.merge_gap = 2;
  o.gap_scan = {0, 2, 3, 50};
  const auto r = detect_outflow_avalanches(s.time, s.n_removed, std::nullopt, o);
  ASSERT_EQ(r.avalanches.events.size(), 4u); // {10,12} one; 20 and 23 apart; 40
  EXPECT_DOUBLE_EQ(r.avalanches.events[0].start, 10);
  EXPECT_DOUBLE_EQ(r.avalanches.events[0].end, 13);
  EXPECT_DOUBLE_EQ(r.sizes[0], 2);
  ASSERT_EQ(r.scan.size(), 4u);
  EXPECT_EQ(r.scan[0].count, 5u);
  EXPECT_EQ(r.scan[1].count, 4u);
  EXPECT_EQ(r.scan[2].count, 3u); // 20 and 23: quiet time 2 < 3
  EXPECT_EQ(r.scan[3].count, 1u); // the first event starts after the first quiet sample: all one
  EXPECT_DOUBLE_EQ(r.scan[0].mean_size, 9.0 / 5);
  EXPECT_DOUBLE_EQ(r.scan[2].mean_size, 3);
  EXPECT_TRUE(std::isnan(r.scan[3].ratio)); // one avalanche: no T_c
}

// The series must count: a falling, a fractional or a NaN n_removed is refused with its row.
TEST(Outflow, ACountThatFallsOrIsNotAnIntegerIsRefusedWithItsRow)
{
  auto s = outflow(20, {{5, 1}});
  auto bad = s;
  bad.n_removed[9] -= 3;
  try {
    detect_outflow_avalanches(bad.time, bad.n_removed, std::nullopt, {}, "run.top.h5");
    FAIL() << "a falling count was accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("run.top.h5: row 9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("falls"), std::string::npos) << e.what();
  }
  bad = s;
  bad.n_removed[4] += 0.5;
  EXPECT_THROW(detect_outflow_avalanches(bad.time, bad.n_removed, std::nullopt, {}),
               std::invalid_argument);
  bad = s;
  bad.n_removed[4] = std::nan("");
  EXPECT_THROW(detect_outflow_avalanches(bad.time, bad.n_removed, std::nullopt, {}),
               std::invalid_argument);
  EXPECT_THROW(detect_outflow_avalanches(s.time, s.n_removed, 0.0, {}), std::invalid_argument);
  bad = s;
  bad.n_removed.pop_back();
  EXPECT_THROW(detect_outflow_avalanches(bad.time, bad.n_removed, std::nullopt, {}),
               std::invalid_argument);
}

// Events all 0.35 T after a release: R = 1 and the mean phase 0.35, every event in the 4th bin.
// Events at the four quarters of the cycle in equal numbers: R = 0.
TEST(FeedPhase, LockedEventsHaveResultantOneAndEvenlySpreadOnesZero)
{
  std::vector<double> locked, spread;
  for (int k = 0; k < 40; ++k) {
    locked.push_back(20.0 * k + 7.0);
    spread.push_back(20.0 * k + 5.0 * (k % 4));
  }
  const auto p = feed_phase(locked, 20.0);
  EXPECT_NEAR(p.resultant, 1.0, 1e-12);
  EXPECT_NEAR(p.mean_phase, 0.35, 1e-12);
  EXPECT_EQ(p.histogram[3], 40u);
  EXPECT_LT(p.rayleigh_p, 1e-15);
  const auto q = feed_phase(spread, 20.0);
  EXPECT_NEAR(q.resultant, 0.0, 1e-12);
  EXPECT_EQ(q.histogram[0] + q.histogram[2] + q.histogram[5] + q.histogram[7], 40u);
  // the offset shifts every phase: dt/2 = 0.5 before 7.5 is 7
  std::vector<double> shifted;
  for (double t : locked) shifted.push_back(t + 0.5);
  EXPECT_NEAR(feed_phase(shifted, 20.0, 0.5).mean_phase, 0.35, 1e-12);
  EXPECT_THROW(feed_phase(locked, 0.0), std::invalid_argument);
  EXPECT_TRUE(std::isnan(feed_phase({}, 20.0).resultant));
}

// The use the analysis makes of it. A pile fed every T = 20 whose outflow is a Poisson process
// independent of the feed has starts spread over the cycle (R of order 1/sqrt(n), Rayleigh's p
// not small); an outflow whose bursts follow each release by 6 to 8 time units is locked
// (R near 1). Mass balance: the sizes add up to the departures inside counted avalanches.
TEST(Outflow, FeedPhaseTellsAnOutflowLockedToTheReleasesFromOneThatIsNot)
{
  const std::size_t n = 40000;
  const double T = 20;
  std::mt19937_64 rng(12345);
  std::bernoulli_distribution leave(0.03);
  std::vector<std::pair<std::size_t, double>> poisson, locked;
  for (std::size_t i = 1; i < n; ++i)
    if (leave(rng)) poisson.push_back({i, 1});
  std::uniform_int_distribution<int> lag(6, 8);
  for (std::size_t k = 1; 20 * k + 10 < n; ++k)
    if (k % 3 == 0) locked.push_back({20 * k + static_cast<std::size_t>(lag(rng)), 2});
  const auto a = outflow(n, poisson);
  const auto ra = detect_outflow_avalanches(a.time, a.n_removed, T, OutflowOptions{});
  ASSERT_TRUE(ra.start_phase);
  EXPECT_GT(ra.avalanches.events.size(), 900u);
  EXPECT_LT(ra.start_phase->resultant, 4.0 / std::sqrt(double(ra.avalanches.events.size())));
  EXPECT_GT(ra.start_phase->rayleigh_p, 1e-4);
  double inside = 0;
  for (double s : ra.sizes) inside += s;
  EXPECT_LE(inside, ra.departures);
  EXPECT_GE(inside, ra.departures - 2); // at most the edges' departures are outside
  const auto b = outflow(n, locked);
  const auto rb = detect_outflow_avalanches(b.time, b.n_removed, T, OutflowOptions{});
  ASSERT_TRUE(rb.start_phase);
  EXPECT_GT(rb.start_phase->resultant, 0.9);
  EXPECT_NEAR(rb.start_phase->mean_phase, (7.0 - 0.5) / T, 0.02);
  EXPECT_NEAR(rb.avalanches_per_feed, 1.0 / 3, 0.01);
  EXPECT_NEAR(rb.departures_per_feed, 2.0 / 3, 0.01);
}
