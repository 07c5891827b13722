// The power-law MLE, its KS scan of x_min and its bootstrap p-value against an independent
// implementation: plfit (T. Nepusz, Debian's libplfit-dev 0.9.4), on the same data.
//
// plfit's continuous fit uses the same estimator a = 1 + n / sum ln(x / x_min) (no
// finite-size correction by default), but its KS statistic is max_i |P(x_i) - i/n|, the
// empirical CDF's value below each step only (as in Clauset's MATLAB plfit.m), where ours is
// the supremum over both sides of every step. So for every x_min
//   D_plfit(x_min) <= D_ours(x_min) <= D_plfit(x_min) + 1/n_tail,
// and since each scan minimises its own statistic over the same candidates (our --mle-min-tail
// set to 2, plfit's PLFIT_LINEAR_ONLY: every distinct value with a tail of >= 2),
//   0 <= D_ours(x_plfit) - D_ours(x_ours)   <= 1/n_tail(x_plfit),
//   0 <= D_plfit(x_ours) - D_plfit(x_plfit) <= 1/n_tail(x_plfit).
// The p-values are Monte Carlo estimates of two slightly different tests (different statistic,
// different random numbers); docs/analysis.md gives the measured spread behind the tolerances.
#include "fit/power_law_bootstrap.hpp"
#include "fit/power_law_mle.hpp"

#include <plfit.h>
#include <plfit_error.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace sandpile;

namespace {

double uniform01(std::mt19937_64 &rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct Dataset {
  const char *name;
  std::vector<double> x;
};

// 40% uniform body below a Pareto tail; `quantum` > 0 rounds to multiples (ties, as waiting
// times that are multiples of the sampling interval).
std::vector<double> body_and_tail(std::size_t n, double body_lo, double x_min, double a,
                                  double body_fraction, double quantum, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::vector<double> x(n);
  for (auto &v : x) {
    v = uniform01(rng) < body_fraction ? body_lo + (x_min - body_lo) * uniform01(rng)
                                       : x_min * std::pow(1.0 - uniform01(rng), -1.0 / (a - 1.0));
    if (quantum > 0) v = std::round(v / quantum) * quantum;
  }
  return x;
}

std::vector<Dataset> datasets(std::size_t n)
{
  return {{"pareto a=2.5", body_and_tail(n, 1.0, 1.0, 2.5, 0.0, 0.0, 1)},
          {"uniform body + pareto a=2.5 from 10", body_and_tail(n, 1.0, 10.0, 2.5, 0.4, 0.0, 2)},
          {"waiting times, multiples of 0.1", body_and_tail(n, 60.0, 200.0, 2.0, 0.4, 0.1, 3)}};
}

// plfit's generator seeded from std::mt19937 (deterministic, no use of rand()).
plfit_mt_rng_t plfit_rng(std::uint32_t seed)
{
  plfit_mt_rng_t rng;
  std::mt19937 source(seed);
  for (auto &word : rng.mt_buffer) word = static_cast<std::uint32_t>(source());
  rng.mt_index = 0;
  return rng;
}

// Options for `sets` synthetic sets: plfit runs 0.25 / precision^2 of them (truncated).
plfit_continuous_options_t plfit_options(std::size_t sets, plfit_mt_rng_t *rng)
{
  plfit_continuous_options_t o;
  plfit_continuous_options_init(&o);
  o.finite_size_correction = 0;
  o.xmin_method = PLFIT_LINEAR_ONLY;
  o.p_value_method = sets > 0 ? PLFIT_P_VALUE_EXACT : PLFIT_P_VALUE_SKIP;
  o.p_value_precision = sets > 0 ? std::sqrt(0.25 / (static_cast<double>(sets) + 0.5)) : 0.01;
  o.rng = rng;
  return o;
}

plfit_result_t plfit_at(std::vector<double> x, double x_min, std::size_t sets = 0,
                        std::uint32_t seed = 1)
{
  plfit_mt_rng_t rng = plfit_rng(seed);
  const plfit_continuous_options_t o = plfit_options(sets, &rng);
  plfit_result_t r;
  EXPECT_EQ(plfit_estimate_alpha_continuous(x.data(), x.size(), x_min, &o, &r), PLFIT_SUCCESS);
  return r;
}

plfit_result_t plfit_scan(std::vector<double> x, std::size_t sets = 0, std::uint32_t seed = 1)
{
  plfit_mt_rng_t rng = plfit_rng(seed);
  const plfit_continuous_options_t o = plfit_options(sets, &rng);
  plfit_result_t r;
  EXPECT_EQ(plfit_continuous(x.data(), x.size(), &o, &r), PLFIT_SUCCESS);
  return r;
}

PowerLawMle ours_at(const std::vector<double> &x, double x_min)
{
  PowerLawMleOptions o;
  o.fixed_x_min = x_min;
  return fit_power_law_mle(x, o);
}

std::size_t tail_size(const std::vector<double> &x, double x_min)
{
  return static_cast<std::size_t>(
      std::count_if(x.begin(), x.end(), [&](double v) { return v >= x_min; }));
}

} // namespace

TEST(Plfit, SameExponentAndKsBoundAtTheSameXmin)
{
  // Same closed form: the exponents agree to rounding (1e-12 relative); the KS statistics
  // differ by the one-sided evaluation only: 0 <= D_ours - D_plfit <= 1/n_tail.
  for (const auto &d : datasets(500)) {
    SCOPED_TRACE(d.name);
    std::vector<double> sorted = d.x;
    std::sort(sorted.begin(), sorted.end());
    for (const double q : {0.0, 0.2, 0.5, 0.8, 0.95}) {
      const double x_min = sorted[static_cast<std::size_t>(q * (sorted.size() - 1))];
      SCOPED_TRACE(x_min);
      const PowerLawMle ours = ours_at(d.x, x_min);
      const plfit_result_t theirs = plfit_at(d.x, x_min);
      EXPECT_EQ(ours.x_min, theirs.xmin);
      EXPECT_NEAR(ours.exponent, theirs.alpha, 1e-12 * theirs.alpha);
      EXPECT_GE(ours.ks_distance, theirs.D - 1e-12);
      EXPECT_LE(ours.ks_distance, theirs.D + 1.0 / static_cast<double>(ours.n_tail) + 1e-12);
    }
  }
}

TEST(Plfit, KsScansAgreeWithinTheDifferenceOfTheirStatistics)
{
  for (const auto &d : datasets(500)) {
    SCOPED_TRACE(d.name);
    PowerLawMleOptions o;
    o.min_tail = 2; // plfit's candidates
    const PowerLawMle ours = fit_power_law_mle(d.x, o);
    const plfit_result_t theirs = plfit_scan(d.x);
    const double one_step = 1.0 / static_cast<double>(tail_size(d.x, theirs.xmin));
    // Each x_min is (near-)optimal for the other statistic, as the bounds above require.
    const double ours_at_theirs = ours_at(d.x, theirs.xmin).ks_distance;
    EXPECT_GE(ours_at_theirs - ours.ks_distance, -1e-12);
    EXPECT_LE(ours_at_theirs - ours.ks_distance, one_step + 1e-12);
    const double theirs_at_ours = plfit_at(d.x, ours.x_min).D;
    EXPECT_GE(theirs_at_ours - theirs.D, -1e-12);
    EXPECT_LE(theirs_at_ours - theirs.D, one_step + 1e-12);
    // plfit's exponent is ours at its x_min; the two exponents come from nested tails, so
    // their difference has SD <= (a - 1) / sqrt(smaller tail): 3 SD.
    EXPECT_NEAR(ours_at(d.x, theirs.xmin).exponent, theirs.alpha, 1e-12 * theirs.alpha);
    const double smaller = static_cast<double>(std::min(ours.n_tail, tail_size(d.x, theirs.xmin)));
    EXPECT_NEAR(ours.exponent, theirs.alpha, 3 * (ours.exponent - 1) / std::sqrt(smaller));
    // With our default smallest tail (10) the scan picks the same x_min on these samples.
    const PowerLawMle ours_default = fit_power_law_mle(d.x);
    EXPECT_EQ(ours_default.x_min, ours.x_min);
  }
}

TEST(Plfit, BootstrapPValuesAgreeAtAFixedXmin)
{
  // x_min fixed (only the exponent refitted in each set), 500 sets each. Over 30 samples of the
  // body + tail kind (n = 300) the difference ours - plfit had mean -0.008, rms 0.054, max
  // 0.10 (Monte Carlo alone: SD <= 0.032): tolerance 0.15.
  const std::vector<double> x = body_and_tail(500, 1.0, 10.0, 2.5, 0.4, 0.0, 2);
  std::vector<double> sorted = x;
  std::sort(sorted.begin(), sorted.end());
  const double x_min = *std::lower_bound(sorted.begin(), sorted.end(), 10.0);
  PowerLawMleOptions o;
  o.fixed_x_min = x_min;
  const PowerLawMle fit = fit_power_law_mle(x, o);
  const double ours = power_law_ks_bootstrap(x, fit, o, {500, 1}).p_value;
  const double theirs = plfit_at(x, x_min, 500, 1).p;
  EXPECT_NEAR(ours, theirs, 0.15);
  // Exponential data (60 + mean 300) fitted from its start: both reject, p = 0.
  std::mt19937_64 rng(1);
  std::vector<double> e(500);
  for (auto &v : e) v = 60.0 - 300.0 * std::log(1.0 - uniform01(rng));
  const double e_min = *std::min_element(e.begin(), e.end());
  PowerLawMleOptions eo;
  eo.fixed_x_min = e_min;
  EXPECT_EQ(power_law_ks_bootstrap(e, fit_power_law_mle(e, eo), eo, {500, 1}).p_value, 0.0);
  EXPECT_EQ(plfit_at(e, e_min, 500, 1).p, 0.0);
}

TEST(Plfit, BootstrapPValuesWithTheKsScanAgreeOnPowerLawData)
{
  // With the scan the two statistics may choose different x_min (in half of 30 samples), and
  // the p-values then differ more (rms 0.11-0.16, no mean offset), so the scan is compared
  // where the answer is clear: power-law data, p > 0.1 from both. 200 sets, n = 300 (plfit's
  // scan has no early exit: O(n^2) per set).
  for (const auto &d : datasets(300)) {
    SCOPED_TRACE(d.name);
    PowerLawMleOptions o;
    o.min_tail = 2;
    const PowerLawMle fit = fit_power_law_mle(d.x, o);
    EXPECT_GT(power_law_ks_bootstrap(d.x, fit, o, {200, 1}).p_value, 0.1);
    EXPECT_GT(plfit_scan(d.x, 200, 1).p, 0.1);
  }
}
