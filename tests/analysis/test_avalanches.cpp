// Avalanche detection on synthetic energy series with known events: rectangular and decaying
// pulses on a noisy background, the hysteresis, the merge gap, the edges, and the statistics
// of a renewal process with known mean lifetime and quiet time.
#include "avalanche/avalanches.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sandpile;

namespace {

struct Synthetic {
  std::vector<double> time, energy;
};

// `n` samples every dt of a background level, with pulses of height `height` over
// [start, start + length) added.
Synthetic pulses(std::size_t n, double dt, double background,
                 const std::vector<std::pair<double, double>> &events, double height)
{
  Synthetic s;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * dt;
    double e = background;
    for (auto [start, length] : events)
      if (t >= start - 1e-9 && t < start + length - 1e-9) e += height;
    s.time.push_back(t);
    s.energy.push_back(e);
  }
  return s;
}

AvalancheOptions threshold(double on, double end_fraction = 0.5, double merge_gap = 0)
{
  AvalancheOptions o;
  o.threshold = on;
  o.end_fraction = end_fraction;
  o.merge_gap = merge_gap;
  return o;
}

} // namespace

// Three rectangular pulses: each found with its start and end to the sample, T_a its length
// and T_c the quiet time between it and the next.
TEST(Avalanches, RectangularPulsesAreFoundWithTheirTimes)
{
  const double dt = 0.1;
  auto s = pulses(1000, dt, 0.05, {{10.0, 2.0}, {30.0, 5.0}, {60.0, 0.5}}, 10.0);
  auto r = detect_avalanches(s.time, s.energy, threshold(1.0));
  ASSERT_EQ(r.events.size(), 3u);
  EXPECT_NEAR(r.events[0].start, 10.0, 1e-9);
  EXPECT_NEAR(r.events[0].end, 12.0, 1e-9); // the first sample below E_off
  EXPECT_NEAR(r.events[1].start, 30.0, 1e-9);
  EXPECT_NEAR(r.events[1].end, 35.0, 1e-9);
  EXPECT_NEAR(r.events[2].end - r.events[2].start, 0.5, 1e-9);
  ASSERT_EQ(r.lifetimes.size(), 3u);
  ASSERT_EQ(r.causing.size(), 2u);
  EXPECT_NEAR(r.causing[0], 30.0 - 12.0, 1e-9);
  EXPECT_NEAR(r.causing[1], 60.0 - 35.0, 1e-9);
  EXPECT_NEAR(r.T_a.mean, (2.0 + 5.0 + 0.5) / 3, 1e-9);
  EXPECT_NEAR(r.T_c.mean, (18.0 + 25.0) / 2, 1e-9);
  EXPECT_DOUBLE_EQ(r.events[1].peak, 10.05);
  // the work: 10.05 over 5 time units
  EXPECT_NEAR(r.events[1].work, 10.05 * 5.0, 1e-6);
  EXPECT_NEAR(r.active_fraction, 7.5 / 99.9, 1e-9);
}

// An exponentially decaying pulse E = A exp(-(t - t0)/tau): it starts at t0 and ends where
// A exp(-x/tau) first falls below E_off, i.e. after tau ln(A / E_off), to a sample.
TEST(Avalanches, DecayingPulseEndsWhereItFallsBelowTheLowerThreshold)
{
  const double dt = 0.01, A = 50.0, tau = 0.7, t0 = 3.0;
  Synthetic s;
  for (int i = 0; i < 2000; ++i) {
    const double t = i * dt;
    s.time.push_back(t);
    s.energy.push_back(t >= t0 - 1e-9 ? A * std::exp(-(t - t0) / tau) : 0.0);
  }
  auto r = detect_avalanches(s.time, s.energy, threshold(2.0, 0.25));
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_NEAR(r.events[0].start, t0, 1e-9);
  EXPECT_NEAR(r.events[0].end - r.events[0].start, tau * std::log(A / 0.5), dt);
  EXPECT_DOUBLE_EQ(r.events[0].peak, A);
  // the work is A tau (1 - E_off / A) up to the rectangle rule's error, about A dt / 2
  EXPECT_NEAR(r.events[0].work, A * tau * (1 - 0.5 / A), A * dt);
}

// Noise that crosses E_on and E_off back and forth inside one avalanche: the hysteresis keeps it
// one event; a single threshold (end_fraction 1) splits it.
TEST(Avalanches, HysteresisKeepsANoisyAvalancheWhole)
{
  Synthetic s;
  for (int i = 0; i < 400; ++i) {
    s.time.push_back(i * 0.1);
    double e = 0.1;
    if (i >= 100 && i < 200) e = (i % 2) ? 1.3 : 0.8; // around E_on = 1, above E_off = 0.5
    s.energy.push_back(e);
  }
  EXPECT_EQ(detect_avalanches(s.time, s.energy, threshold(1.0, 0.5)).events.size(), 1u);
  EXPECT_EQ(detect_avalanches(s.time, s.energy, threshold(1.0, 1.0)).events.size(), 50u);
}

// Two pulses 0.3 apart are two avalanches, or one when the merge gap is longer than 0.3.
TEST(Avalanches, MergeGapJoinsPulsesCloserThanIt)
{
  auto s = pulses(300, 0.1, 0.0, {{5.0, 1.0}, {6.3, 1.0}, {20.0, 1.0}}, 5.0);
  auto apart = detect_avalanches(s.time, s.energy, threshold(1.0));
  ASSERT_EQ(apart.events.size(), 3u);
  auto merged = detect_avalanches(s.time, s.energy, threshold(1.0, 0.5, 0.5));
  ASSERT_EQ(merged.events.size(), 2u);
  EXPECT_NEAR(merged.events[0].start, 5.0, 1e-9);
  EXPECT_NEAR(merged.events[0].end, 7.3, 1e-9);
  EXPECT_NEAR(merged.lifetimes[0], 2.3, 1e-9);
  ASSERT_EQ(merged.causing.size(), 1u);
  EXPECT_NEAR(merged.causing[0], 20.0 - 7.3, 1e-9);
}

// A series that starts inside an avalanche, or ends inside one: neither is counted (its
// lifetime is unknown), and no T_c is measured against it.
TEST(Avalanches, EventsCutByTheSeriesEdgesAreDropped)
{
  auto s = pulses(500, 0.1, 0.0, {{0.0, 3.0}, {10.0, 2.0}, {20.0, 2.0}, {45.0, 100.0}}, 5.0);
  auto r = detect_avalanches(s.time, s.energy, threshold(1.0));
  ASSERT_EQ(r.events.size(), 2u);
  EXPECT_NEAR(r.events[0].start, 10.0, 1e-9);
  EXPECT_NEAR(r.events[1].start, 20.0, 1e-9);
  ASSERT_EQ(r.causing.size(), 1u);
  EXPECT_NEAR(r.causing[0], 8.0, 1e-9);
}

// An alternating renewal process with exponential lifetimes (mean 2) and quiet times (mean 15)
// sampled every 0.05: the means come back within 4 standard errors plus the sampling's bias
// (the end is the first sample below E_off: lifetimes are rounded up to the grid, quiet times
// down, by at most dt), and T_c / T_a near 7.5.
TEST(Avalanches, RenewalProcessMeansComeBack)
{
  std::mt19937_64 rng(17);
  std::exponential_distribution<double> life(1.0 / 2.0), quiet(1.0 / 15.0);
  std::vector<std::pair<double, double>> events;
  double t = 10.0;
  while (t < 40000.0) {
    const double a = life(rng);
    events.push_back({t, a});
    t += a + quiet(rng);
  }
  const double dt = 0.05;
  Synthetic s;
  std::size_t k = 0;
  std::normal_distribution<double> noise(0.0, 0.05);
  for (std::size_t i = 0; static_cast<double>(i) * dt < 40100.0; ++i) {
    const double ti = static_cast<double>(i) * dt;
    while (k < events.size() && ti >= events[k].first + events[k].second) ++k;
    const bool on = k < events.size() && ti >= events[k].first;
    s.time.push_back(ti);
    s.energy.push_back(std::abs((on ? 4.0 : 0.1) + noise(rng)));
  }
  AvalancheOptions o = threshold(1.0);
  o.blocks = 20;
  auto r = detect_avalanches(s.time, s.energy, o);
  // events shorter than one sample can be missed; all others are found
  EXPECT_GT(r.events.size(), events.size() * 95 / 100);
  EXPECT_LE(r.events.size(), events.size());
  EXPECT_NEAR(r.T_a.mean, 2.0, 4 * r.T_a.mean_stderr + dt);
  EXPECT_NEAR(r.T_c.mean, 15.0, 4 * r.T_c.mean_stderr + dt);
  EXPECT_NEAR(r.ratio, 7.5, 4 * r.ratio_stderr + 0.2);
  // exponential lifetimes: SD = mean
  EXPECT_NEAR(r.T_a.sd / r.T_a.mean, 1.0, 0.1);
  // independent events: the block (jackknife) errors estimate what SD/sqrt(n) does; over 20
  // blocks a jackknife error scatters by about 1/sqrt(2 * 19) = 16 %, so 0.6..1.5 is 2.5 of
  // those either way (an error that forgot the sqrt of the blocks would be 4.5x off)
  ASSERT_EQ(r.blocks, 20u);
  EXPECT_GT(r.T_a.mean_block_stderr / r.T_a.mean_stderr, 0.6);
  EXPECT_LT(r.T_a.mean_block_stderr / r.T_a.mean_stderr, 1.5);
  EXPECT_GT(r.T_c.mean_block_stderr / r.T_c.mean_stderr, 0.6);
  EXPECT_LT(r.T_c.mean_block_stderr / r.T_c.mean_stderr, 1.5);
  EXPECT_GT(r.ratio_block_stderr / r.ratio_stderr, 0.6);
  EXPECT_LT(r.ratio_block_stderr / r.ratio_stderr, 1.5);
}

// Events correlated within blocks: 4 blocks of 1000 time units, each with 10 events of one
// lifetime a_b and one quiet time c_b = 100 - a_b (so the quiet time into the next block is c_b
// too). SD/sqrt(n) sees 40 independent events; the jackknife sees
// 4 blocks. Its values are checked against the leave-one-block-out means computed here from the
// placed events, and for T_a (equal counts per block) against the closed form SD(block means) /
// sqrt(4).
TEST(Avalanches, BlockErrorsSeeEventsCorrelatedWithinABlock)
{
  const double a[4] = {1.0, 3.0, 2.0, 5.0}, c[4] = {99.0, 97.0, 98.0, 95.0};
  std::vector<std::pair<double, double>> events;
  std::vector<int> block;
  for (int b = 0; b < 4; ++b)
    for (int k = 0; k < 10; ++k) {
      events.push_back({1000.0 * b + 10.0 + k * (a[b] + c[b]), a[b]});
      block.push_back(b);
    }
  const double dt = 0.1;
  auto s = pulses(40001, dt, 0.05, events, 10.0); // 0 .. 4000: blocks of 1000
  AvalancheOptions o = threshold(1.0);
  o.blocks = 4;
  auto r = detect_avalanches(s.time, s.energy, o);
  ASSERT_EQ(r.events.size(), events.size());
  ASSERT_EQ(r.blocks, 4u);

  // the leave-one-block-out estimates, from the placed events
  std::vector<double> ta, tc, ratio;
  for (int out = 0; out < 4; ++out) {
    double sa = 0, na = 0, sc = 0, nc = 0;
    for (std::size_t k = 0; k < events.size(); ++k) {
      if (block[k] == out) continue;
      sa += events[k].second;
      na += 1;
      if (k + 1 < events.size()) {
        sc += events[k + 1].first - (events[k].first + events[k].second);
        nc += 1;
      }
    }
    ta.push_back(sa / na);
    tc.push_back(sc / nc);
    ratio.push_back(tc.back() / ta.back());
  }
  auto jackknife = [](const std::vector<double> &t) {
    double m = 0, ss = 0;
    for (double v : t) m += v / t.size();
    for (double v : t) ss += (v - m) * (v - m);
    return std::sqrt((t.size() - 1.0) / t.size() * ss);
  };
  EXPECT_NEAR(r.T_a.mean_block_stderr, jackknife(ta), 1e-9);
  EXPECT_NEAR(r.T_c.mean_block_stderr, jackknife(tc), 1e-9);
  EXPECT_NEAR(r.ratio_block_stderr, jackknife(ratio), 1e-9);
  // equal counts: SD of the block means (1, 3, 2, 5: SD = sqrt(35/12)) over sqrt(4)
  EXPECT_NEAR(r.T_a.mean_block_stderr, std::sqrt(35.0 / 12.0) / 2.0, 1e-9);
  // SD/sqrt(40) of 40 values in four clusters is far smaller
  EXPECT_GT(r.T_a.mean_block_stderr, 2.5 * r.T_a.mean_stderr);
  EXPECT_GT(r.T_c.mean_block_stderr, 2.5 * r.T_c.mean_stderr);
}

// No blocks (0 or 1), or all events in one block: no block error, never a made-up one.
TEST(Avalanches, BlockErrorsAreAbsentWhereNoBlockCanBeLeftOut)
{
  auto s = pulses(10001, 0.1, 0.05, {{10.0, 2.0}, {30.0, 5.0}, {60.0, 0.5}}, 10.0);
  for (std::size_t blocks : {0u, 1u, 4u}) {
    AvalancheOptions o = threshold(1.0);
    o.blocks = blocks;
    auto r = detect_avalanches(s.time, s.energy, o);
    ASSERT_EQ(r.events.size(), 3u);
    EXPECT_TRUE(std::isfinite(r.T_a.mean_stderr));
    // all three events lie in the first of the 4 blocks: leaving it out leaves none
    EXPECT_TRUE(std::isnan(r.T_a.mean_block_stderr)) << blocks;
    EXPECT_TRUE(std::isnan(r.T_c.mean_block_stderr)) << blocks;
    EXPECT_TRUE(std::isnan(r.ratio_block_stderr)) << blocks;
    EXPECT_EQ(r.blocks, blocks >= 2 ? blocks : 0u);
  }
}

TEST(Avalanches, BadOptionsAndDataAreRefusedByName)
{
  std::vector<double> t{0, 1, 2}, e{0, 1, 0};
  auto message = [&](const AvalancheOptions &o, std::vector<double> tt, std::vector<double> ee) {
    try {
      detect_avalanches(tt, ee, o, "run.energy.txt");
    } catch (const std::invalid_argument &x) {
      return std::string(x.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(threshold(0.0), t, e),
            "run.energy.txt: the avalanche threshold must be > 0, got 0");
  EXPECT_EQ(message(threshold(1.0, 1.5), t, e),
            "run.energy.txt: the avalanche end fraction must be in (0, 1], got 1.5");
  EXPECT_EQ(message(threshold(1.0, 0.5, -1), t, e),
            "run.energy.txt: the avalanche merge gap must be >= 0, got -1");
  EXPECT_EQ(message(threshold(1.0), t, {0, 1}), "run.energy.txt: 3 times but 2 energies");
  EXPECT_EQ(message(threshold(1.0), t, {0, -1, 0}),
            "run.energy.txt: sample 1 (time 1): kinetic energy -1 is not a finite value >= 0");
}

// Both slopes: inside the avalanches, the fraction of samples with K_l and K_r both above E_off,
// beside the product of the two fractions (what independent slopes would give). Two avalanches
// of 10 samples each: the first on the left alone, the second on both slopes for its last 4.
TEST(Avalanches, BothSlopesFractionCountsSamplesWithBothSlopesMoving)
{
  std::vector<double> t, kl, kr, e;
  for (int i = 0; i < 100; ++i) {
    t.push_back(i * 0.1);
    double l = 0.001, r = 0.001;
    if (i >= 20 && i < 30) l = 1.0;
    if (i >= 60 && i < 70) r = 1.0;
    if (i >= 66 && i < 70) l = 1.0;
    kl.push_back(l);
    kr.push_back(r);
    e.push_back(l + r);
  }
  auto a = detect_avalanches(t, e, threshold(0.5));
  ASSERT_EQ(a.events.size(), 2u);
  measure_both_slopes(a, t, kl, kr);
  EXPECT_DOUBLE_EQ(a.both_slopes, 4.0 / 20.0);
  EXPECT_DOUBLE_EQ(a.both_slopes_independent, (14.0 / 20.0) * (10.0 / 20.0));
}
