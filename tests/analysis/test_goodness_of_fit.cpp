// Goodness of fit of the waiting-time power law: the semi-parametric bootstrap p-value of the
// KS distance (Clauset, Shalizi and Newman 2009, section 4) and the likelihood-ratio tests
// against exponential and truncated log-normal tails (section 5), on samples drawn from each
// model with fixed seeds. Thresholds come from 20 seeds per case (docs/analysis.md); a wrong
// sign, a wrong alternative fit, a bootstrap that does not rescan x_min or that draws the wrong
// synthetic sets fails them.
#include "fit/power_law_bootstrap.hpp"
#include "fit/power_law_mle.hpp"
#include "fit/tail_likelihood_ratio.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

using namespace sandpile;

namespace {

double uniform01(std::mt19937_64 &rng)
{
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// p(x) = (a-1)/x_min (x/x_min)^-a, x >= x_min.
std::vector<double> pareto(double a, double x_min, std::size_t n, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::vector<double> x(n);
  for (auto &v : x) v = x_min * std::pow(1.0 - uniform01(rng), -1.0 / (a - 1.0));
  return x;
}

// offset + exponential of mean `mean`.
std::vector<double> shifted_exponential(double offset, double mean, std::size_t n,
                                        std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::vector<double> x(n);
  for (auto &v : x) v = offset - mean * std::log(1.0 - uniform01(rng));
  return x;
}

// ln x normal (mu, sigma), truncated below at x_min (rejection).
std::vector<double> truncated_lognormal(double mu, double sigma, double x_min, std::size_t n,
                                        std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(mu, sigma);
  std::vector<double> x;
  while (x.size() < n) {
    const double v = std::exp(g(rng));
    if (v >= x_min) x.push_back(v);
  }
  return x;
}

PowerLawMleOptions fixed_x_min(double x_min)
{
  PowerLawMleOptions o;
  o.fixed_x_min = x_min;
  return o;
}

// The truncated log-normal log-likelihood written out directly (Gaussian of ln x, Q by erfc):
// an independent check of fit_lognormal_tail and lognormal_log_density for moderate xi.
double direct_lognormal_log_likelihood(const std::vector<double> &x, double mu, double sigma,
                                       double x_min)
{
  const double pi = std::acos(-1.0);
  const double q = 0.5 * std::erfc((std::log(x_min) - mu) / (sigma * std::sqrt(2.0)));
  double sum = 0;
  for (const double v : x) {
    const double z = (std::log(v) - mu) / sigma;
    sum += -0.5 * z * z - std::log(v * sigma * std::sqrt(2 * pi)) - std::log(q);
  }
  return sum;
}

} // namespace

// --- the bootstrap -------------------------------------------------------------------------

TEST(PowerLawBootstrap, SyntheticSetsFollowTheSemiParametricModel)
{
  // Body {1, 2, 3}, tail fraction 0.6 above x_min = 10 with a = 2.5: in 200000 draws the tail
  // fraction is 0.6 +- 0.0011 (binomial SD), the body values come back exactly and equally
  // often, and the tail has the MLE exponent 2.5 +- 1.5 / sqrt(120000) = 0.0043 (SD).
  const std::vector<double> body = {1.0, 2.0, 3.0};
  std::mt19937_64 rng(11);
  std::vector<double> x(200000);
  draw_semi_parametric_set(body, 0.6, 10.0, 2.5, rng, x);
  std::map<double, long> body_counts;
  std::vector<double> tail;
  for (const double v : x) {
    if (v >= 10.0)
      tail.push_back(v);
    else
      body_counts[v]++;
  }
  EXPECT_NEAR(static_cast<double>(tail.size()) / x.size(), 0.6, 0.005);
  ASSERT_EQ(body_counts.size(), 3u);
  for (const auto &[value, count] : body_counts) {
    EXPECT_TRUE(value == 1.0 || value == 2.0 || value == 3.0) << value;
    EXPECT_NEAR(static_cast<double>(count) / (x.size() - tail.size()), 1.0 / 3, 0.01);
  }
  const PowerLawMle fit = fit_power_law_mle(tail, fixed_x_min(10.0));
  EXPECT_NEAR(fit.exponent, 2.5, 0.02);
  EXPECT_GE(*std::min_element(tail.begin(), tail.end()), 10.0);
  // No body: every value from the power law.
  std::vector<double> y(1000);
  draw_semi_parametric_set({}, 0.1, 5.0, 2.0, rng, y);
  EXPECT_GE(*std::min_element(y.begin(), y.end()), 5.0);
}

TEST(PowerLawBootstrap, PValueOfPowerLawDataIsNotSmall)
{
  // 500 values: 200 uniform in [1, 10) below a Pareto tail a = 2.5 from 10 (the semi-parametric
  // model itself). p is a fraction of the 500 sets.
  std::vector<double> x = pareto(2.5, 10.0, 300, 3);
  std::mt19937_64 rng(4);
  for (int i = 0; i < 200; ++i) x.push_back(1.0 + 9.0 * uniform01(rng));
  const PowerLawMle fit = fit_power_law_mle(x);
  const PowerLawBootstrap b = power_law_ks_bootstrap(x, fit, {}, {500, 1});
  EXPECT_EQ(b.sets, 500u);
  EXPECT_EQ(b.ks_distances.size(), 500u);
  EXPECT_DOUBLE_EQ(b.p_value * 500, static_cast<double>(b.at_least_as_far));
  EXPECT_EQ(static_cast<std::size_t>(std::count_if(b.ks_distances.begin(), b.ks_distances.end(),
                                                   [&](double d) { return d >= fit.ks_distance; })),
            b.at_least_as_far);
  EXPECT_GT(b.p_value, 0.1);
}

TEST(PowerLawBootstrap, PValuesOfPowerLawDataAreCalibrated)
{
  // Over 40 pure power-law samples (n = 200, 100 sets each) p is close to uniform: the mean is
  // 0.595 here (0.572 +- 0.020 over 200 samples: the test is slightly conservative). A bootstrap
  // that refits the synthetic sets at the data's x_min instead of rescanning gives 0.79 on the
  // same samples, one that reports the fraction below gives ~0.4: the window is [0.45, 0.72].
  double mean = 0;
  int small = 0;
  for (std::uint64_t d = 0; d < 40; ++d) {
    const std::vector<double> x = pareto(2.5, 1.0, 200, 1000 + d);
    const PowerLawMle fit = fit_power_law_mle(x);
    const double p = power_law_ks_bootstrap(x, fit, {}, {100, d + 1}).p_value;
    mean += p / 40;
    small += p < 0.1;
  }
  EXPECT_GT(mean, 0.45);
  EXPECT_LT(mean, 0.72);
  EXPECT_LE(small, 8); // 4 expected for a uniform p
}

TEST(PowerLawBootstrap, ExponentialDataIsRejected)
{
  // Waiting times 60 + exponential of mean 300, n = 500. With x_min at the start of the data
  // (--tau-min) no synthetic set is as far from its fit as the data: p = 0. With the KS scan
  // the far tail of an exponential looks like a steep power law (exponent ~ 1 + x_min / 300),
  // so the scan is made to keep half of the data (--mle-min-tail 250): p = 0 for 6 of 6 seeds.
  const std::vector<double> x = shifted_exponential(60.0, 300.0, 500, 1);
  const PowerLawMleOptions fixed = fixed_x_min(60.0);
  const PowerLawBootstrap at_start =
      power_law_ks_bootstrap(x, fit_power_law_mle(x, fixed), fixed, {200, 1});
  EXPECT_EQ(at_start.p_value, 0.0);
  PowerLawMleOptions half;
  half.min_tail = 250;
  const PowerLawMle fit = fit_power_law_mle(x, half);
  EXPECT_GE(fit.n_tail, 250u);
  EXPECT_LE(power_law_ks_bootstrap(x, fit, half, {200, 1}).p_value, 0.01);
}

TEST(PowerLawBootstrap, IsReproducibleFromItsSeed)
{
  const std::vector<double> x = pareto(2.0, 1.0, 300, 8);
  const PowerLawMle fit = fit_power_law_mle(x);
  const PowerLawBootstrap a = power_law_ks_bootstrap(x, fit, {}, {200, 42});
  const PowerLawBootstrap b = power_law_ks_bootstrap(x, fit, {}, {200, 42});
  const PowerLawBootstrap c = power_law_ks_bootstrap(x, fit, {}, {200, 43});
  EXPECT_EQ(a.ks_distances, b.ks_distances);
  EXPECT_EQ(a.p_value, b.p_value);
  EXPECT_EQ(a.seed, 42u);
  EXPECT_NE(a.ks_distances, c.ks_distances);
  // Two estimates of the same p: difference within 4 SD of sqrt(2 p (1-p) / 200).
  EXPECT_NEAR(a.p_value, c.p_value, 4 * std::sqrt(2 * 0.25 / 200));
}

TEST(PowerLawBootstrap, RejectsNoSetsAndAFitOfOtherData)
{
  const std::vector<double> x = pareto(2.0, 1.0, 100, 9);
  const PowerLawMle fit = fit_power_law_mle(x);
  EXPECT_THROW(power_law_ks_bootstrap(x, fit, {}, {0, 1}), std::invalid_argument);
  const std::vector<double> other(x.begin(), x.begin() + 50);
  EXPECT_THROW(power_law_ks_bootstrap(other, fit, {}, {10, 1}), std::invalid_argument);
}

// --- the likelihood-ratio tests --------------------------------------------------------------

TEST(TailLikelihoodRatio, PrefersThePowerLawForPowerLawData)
{
  // Pareto a = 2.5, n = 1000, x_min = 1. Over 20 seeds: R_exp in [2.9, 6.1] (p <= 0.004);
  // R_ln in [-1.1, 0], p_ln >= 0.27. The power law is a limit of the log-normal family, so
  // R_ln <= 0 always: against the log-normal the test can only fail to decide.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const std::vector<double> x = pareto(2.5, 1.0, 1000, seed);
    const PowerLawMle fit = fit_power_law_mle(x, fixed_x_min(1.0));
    const TailLikelihoodRatios lr = power_law_likelihood_ratios(x, fit);
    EXPECT_EQ(lr.n_tail, 1000u);
    EXPECT_GT(lr.vs_exponential.R, 2.0);
    EXPECT_LT(lr.vs_exponential.p_value, 0.05);
    EXPECT_LE(lr.vs_lognormal.R, 1e-9);
    EXPECT_GT(lr.vs_lognormal.p_value, 0.1);
  }
}

TEST(TailLikelihoodRatio, PrefersTheExponentialForExponentialData)
{
  // 60 + exponential of mean 300, n = 500, tail from the start. Over 20 seeds R_exp <= -8.6.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const std::vector<double> x = shifted_exponential(60.0, 300.0, 500, seed);
    const PowerLawMle fit = fit_power_law_mle(x, fixed_x_min(60.0));
    const TailLikelihoodRatios lr = power_law_likelihood_ratios(x, fit);
    EXPECT_LT(lr.vs_exponential.R, -5.0);
    EXPECT_LT(lr.vs_exponential.p_value, 1e-6);
    // lambda = 1 / mean(x - x_min), x_min the smallest value: 1/300 within 4 SD (4.5%).
    EXPECT_NEAR(lr.exponential.rate, 1.0 / 300, 0.18 / 300);
  }
}

TEST(TailLikelihoodRatio, PrefersTheLogNormalForLogNormalData)
{
  // ln x ~ N(2, 1) truncated at x_min = e^1.5, n = 2000. Over 20 seeds R_ln <= -10.2 while
  // R_exp is in [-4.9, -0.7]: the log-normal is the better alternative.
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    SCOPED_TRACE(seed);
    const std::vector<double> x = truncated_lognormal(2.0, 1.0, std::exp(1.5), 2000, seed);
    const PowerLawMle fit = fit_power_law_mle(x, fixed_x_min(std::exp(1.5)));
    const TailLikelihoodRatios lr = power_law_likelihood_ratios(x, fit);
    EXPECT_LT(lr.vs_lognormal.R, -5.0);
    EXPECT_LT(lr.vs_lognormal.p_value, 1e-6);
    EXPECT_LT(lr.vs_lognormal.R, lr.vs_exponential.R);
    EXPECT_FALSE(lr.lognormal.power_law_limit);
  }
}

TEST(LogNormalTail, RecoversItsParameters)
{
  // n = 5000, truncation half a sigma below mu: over 40 seeds mu_hat has SD 0.038, sigma_hat
  // 0.020, no bias: 4 SD.
  const std::vector<double> x = truncated_lognormal(2.0, 1.0, std::exp(1.5), 5000, 21);
  const double x_min = *std::min_element(x.begin(), x.end());
  const LogNormalTail l = fit_lognormal_tail(x, x_min);
  EXPECT_NEAR(l.mu, 2.0, 0.15);
  EXPECT_NEAR(l.sigma, 1.0, 0.08);
}

TEST(LogNormalTail, IsTheMaximumOfTheLikelihood)
{
  // The directly written likelihood is lower at every neighbour of the fit, its derivatives
  // vanish there (central differences, relative 1e-6 of n), and the fitted density agrees with
  // the direct formula value by value.
  const std::vector<double> x = truncated_lognormal(1.0, 0.7, 2.0, 3000, 5);
  const LogNormalTail l = fit_lognormal_tail(x, 2.0);
  ASSERT_FALSE(l.power_law_limit);
  const double best = direct_lognormal_log_likelihood(x, l.mu, l.sigma, 2.0);
  for (const double dm : {-1e-3, 0.0, 1e-3})
    for (const double ds : {-1e-3, 0.0, 1e-3}) {
      if (dm == 0 && ds == 0) continue;
      EXPECT_LT(direct_lognormal_log_likelihood(x, l.mu + dm, l.sigma + ds, 2.0), best)
          << dm << " " << ds;
    }
  const double h = 1e-5;
  const double d_mu = (direct_lognormal_log_likelihood(x, l.mu + h, l.sigma, 2.0) -
                       direct_lognormal_log_likelihood(x, l.mu - h, l.sigma, 2.0)) /
                      (2 * h);
  const double d_sigma = (direct_lognormal_log_likelihood(x, l.mu, l.sigma + h, 2.0) -
                          direct_lognormal_log_likelihood(x, l.mu, l.sigma - h, 2.0)) /
                         (2 * h);
  EXPECT_NEAR(d_mu, 0.0, 1e-6 * x.size());
  EXPECT_NEAR(d_sigma, 0.0, 1e-6 * x.size());
  double sum = 0;
  for (const double v : x) sum += lognormal_log_density(v, l, 2.0);
  EXPECT_NEAR(sum, best, 1e-9 * std::abs(best));
}

TEST(LogNormalTail, DensityIsNormalisedFromModerateToExtremeTruncation)
{
  // Integral over x >= x_min, substituting x = x_min e^u (trapezoid, du = 1e-4 up to
  // u = 60 sigma + 60): 1 within 1e-6, for a truncation point xi from -2 to 1e4 (the
  // continued-fraction branch and the near-power-law regime included).
  const double x_min = 3.0;
  for (const double xi : {-2.0, 0.0, 4.0, 6.0, 50.0, 1e4}) {
    SCOPED_TRACE(xi);
    LogNormalTail l;
    l.sigma = xi > 10 ? xi / 2.0 : 0.8; // beta = xi / sigma = 2 for large xi: p ~ x^-3
    l.mu = std::log(x_min) - xi * l.sigma;
    const double du = 1e-4, u_max = xi > 10 ? 60.0 : 60 * l.sigma;
    double integral = 0;
    for (double u = 0; u <= u_max; u += du) {
      const double x = x_min * std::exp(u);
      const double w = (u == 0) ? 0.5 : 1.0;
      integral += w * std::exp(lognormal_log_density(x, l, x_min)) * x * du;
    }
    EXPECT_NEAR(integral, 1.0, 1e-6);
  }
}

TEST(LogNormalTail, PowerLawDataReachesThePowerLawLimit)
{
  // var(ln(x/x_min)) >= mean^2: no finite maximum, the supremum is the fitted power law, R = 0.
  // (13 of the first 20 seeds of Pareto samples are in the limit; seed 1 is.)
  const std::vector<double> x = pareto(2.5, 1.0, 1000, 1);
  const TailLikelihoodRatios lr =
      power_law_likelihood_ratios(x, fit_power_law_mle(x, fixed_x_min(1.0)));
  ASSERT_TRUE(lr.lognormal.power_law_limit);
  double mean = 0, var = 0;
  const double x_min = *std::min_element(x.begin(), x.end());
  for (const double v : x) mean += std::log(v / x_min) / x.size();
  for (const double v : x) var += std::pow(std::log(v / x_min) - mean, 2) / x.size();
  EXPECT_GE(var, mean * mean);
  EXPECT_TRUE(std::isnan(lr.lognormal.mu));
  EXPECT_EQ(lr.vs_lognormal.R, 0.0);
  EXPECT_EQ(lr.vs_lognormal.p_value, 1.0);
  EXPECT_THROW(lognormal_log_density(2.0, lr.lognormal, x_min), std::invalid_argument);
}

TEST(LogNormalTail, RejectsTailsItCannotFit)
{
  EXPECT_THROW(fit_lognormal_tail({2.0}, 1.0), std::invalid_argument);
  EXPECT_THROW(fit_lognormal_tail({2.0, 2.0}, 2.0), std::invalid_argument);
  EXPECT_THROW(fit_lognormal_tail({1.0, 2.0}, 1.5), std::invalid_argument); // 1 < x_min
  EXPECT_THROW(fit_exponential_tail({1.0, 1.0}, 1.0), std::invalid_argument);
}

TEST(MillsRatio, MatchesErfcAndItsAsymptoticSeries)
{
  // ln(Q/phi) against long double erfcl (1e-13 relative; the double branch switches to the
  // continued fraction at z = 5), and against M ~ (1/z)(1 - 1/z^2 + 3/z^4 - 15/z^6) far out.
  const long double pi = std::acos(-1.0L);
  for (double z = -30; z <= 25; z += 0.25) {
    const long double zl = z;
    const long double ref =
        std::log(0.5L * std::erfc(zl / std::sqrt(2.0L))) + 0.5L * zl * zl + 0.5L * std::log(2 * pi);
    EXPECT_NEAR(log_mills_ratio(z), static_cast<double>(ref),
                1e-13 * std::max(1.0, std::abs(static_cast<double>(ref))))
        << z;
  }
  for (const double z : {100.0, 1e3, 1e6}) {
    const double series =
        -std::log(z) + std::log1p(-1 / (z * z) + 3 / std::pow(z, 4) - 15 / std::pow(z, 6));
    EXPECT_NEAR(log_mills_ratio(z), series, 1e-14 * std::abs(series)) << z;
  }
}

TEST(VuongTest, HandComputedValues)
{
  // l = {1, 2, 3, -1}: sum 5, s^2 = 2.1875, R = 5 / sqrt(4 s^2), p = erfc(R / sqrt 2)
  // (values from Python's math.erfc).
  const VuongTest t = vuong_test({1.0, 2.0, 3.0, -1.0});
  EXPECT_DOUBLE_EQ(t.log_likelihood_ratio, 5.0);
  EXPECT_NEAR(t.R, 1.6903085094570331, 1e-14);
  EXPECT_NEAR(t.p_value, 0.09096894797535778, 1e-14);
  const VuongTest zero = vuong_test({0.0, 0.0, 0.0});
  EXPECT_EQ(zero.R, 0.0);
  EXPECT_EQ(zero.p_value, 1.0);
  const VuongTest negative = vuong_test({-1.0, -2.0, -3.0, 1.0});
  EXPECT_NEAR(negative.R, -t.R, 1e-14);
  EXPECT_NEAR(negative.p_value, t.p_value, 1e-14);
  EXPECT_THROW(vuong_test({1.0}), std::invalid_argument);
}

TEST(ExponentialTail, IsTheClosedFormMle)
{
  const std::vector<double> x = {2.0, 3.0, 5.0, 10.0};
  const ExponentialTail e = fit_exponential_tail(x, 2.0);
  EXPECT_DOUBLE_EQ(e.rate, 4.0 / (0 + 1 + 3 + 8));
  EXPECT_DOUBLE_EQ(exponential_log_density(5.0, e, 2.0), std::log(e.rate) - 3 * e.rate);
}
