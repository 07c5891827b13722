// Switching statistics against exact or analytic results: the median filter's edge and tie
// rules, waiting times, the binary alternating renewal process with Pareto waiting times
// (alpha = -(D + 3), Lowen and Teich 1993), the power-law MLE with the KS choice of x_min,
// the log-binned density, P(K = -1 | x_top) and the Lorentzian fit.
#include "fit/lorentzian_fit.hpp"
#include "fit/power_law_mle.hpp"
#include "fit/spectrum_fit.hpp"
#include "spectrum/spectrum.hpp"
#include "switching/binary_series.hpp"
#include "switching/conditional_probability.hpp"
#include "switching/waiting_time_density.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sandpile;
using K = std::vector<std::int8_t>;

TEST(Binarize, LeftLessThanRightIsPlusOneTiesAreMinusOne)
{
  EXPECT_EQ(binarize({0.1, 2.0, 1.0, 0.0}, {0.2, 1.0, 1.0, 0.0}), (K{1, -1, -1, -1}));
  EXPECT_THROW(binarize({1.0}, {}), std::invalid_argument);
}

TEST(MedianFilter, OddWindowIsCentredAndEdgesAreCut)
{
  // Width 3: window i-1..i+1; at i = 0 the window is {0, 1} (cut), a tie -> input K_0.
  EXPECT_EQ(median_filter_binary(K{1, -1, 1, 1, -1, -1, 1}, 3), (K{1, 1, 1, 1, -1, -1, -1}));
  // An isolated flip shorter than half the window disappears.
  EXPECT_EQ(median_filter_binary(K{-1, -1, -1, 1, -1, -1, -1}, 3), (K(7, -1)));
  EXPECT_EQ(median_filter_binary(K{1, -1, 1}, 1), (K{1, -1, 1}));
}

TEST(MedianFilter, EvenWindowTakesOneMoreSampleBeforeAndTiesKeepThePreviousValue)
{
  // Width 4: window i-2 .. i+1.
  //  i=0: {K0,K1} = {1,-1} tie -> K_0 = 1
  //  i=1: {K0..K2} = {1,-1,-1} -> -1
  //  i=2: {K0..K3} = {1,-1,-1,1} tie -> previous (-1)
  //  i=3: {K1..K4} = {-1,-1,1,1} tie -> previous (-1)
  //  i=4: {K2..K5} = {-1,1,1,1} -> 1
  //  i=5: {K3..K5} = {1,1,1} (cut at the end) -> 1
  EXPECT_EQ(median_filter_binary(K{1, -1, -1, 1, 1, 1}, 4), (K{1, -1, -1, -1, 1, 1}));
  EXPECT_EQ(median_filter_binary(K{-1, 1}, 2), (K{-1, -1})); // i=0 {-1} ; i=1 {-1,1} tie
  EXPECT_THROW(median_filter_binary(K{1}, 0), std::invalid_argument);
  EXPECT_TRUE(median_filter_binary(K{}, 5).empty());
}

TEST(MedianFilter, MatchesABruteForceMedianOnRandomInput)
{
  std::mt19937 rng(3);
  std::bernoulli_distribution coin(0.5);
  K k(2000);
  for (auto &v : k) v = coin(rng) ? 1 : -1;
  for (std::size_t w : {1u, 2u, 7u, 60u, 601u}) {
    const K f = median_filter_binary(k, w);
    for (std::size_t i = 0; i < k.size(); ++i) {
      const long lo = static_cast<long>(i) - static_cast<long>(w / 2);
      const long hi = static_cast<long>(i) + static_cast<long>((w - 1) / 2);
      int sum = 0;
      for (long j = std::max(0l, lo); j <= std::min<long>(hi, k.size() - 1); ++j) sum += k[j];
      const int expect = sum > 0 ? 1 : sum < 0 ? -1 : (i == 0 ? k[0] : f[i - 1]);
      ASSERT_EQ(f[i], expect) << "w=" << w << " i=" << i;
    }
  }
}

TEST(WaitingTimes, IncompleteFirstAndLastIntervalsAreDropped)
{
  // Switchings between samples 2|3, 5|6, 6|7, 10|11: complete intervals 3, 1, 4 samples.
  const K k{1, 1, 1, -1, -1, -1, 1, -1, -1, -1, -1, 1, 1};
  EXPECT_EQ(waiting_times(k, 0.5), (std::vector<double>{1.5, 0.5, 2.0}));
  EXPECT_TRUE(waiting_times(K{1, 1, -1, -1}, 1.0).empty()); // one switching: nothing complete
  EXPECT_TRUE(waiting_times(K(10, 1), 1.0).empty());
}

namespace {

// Alternating renewal process: +-1 with Pareto waiting times p(tau) = (a-1) tau^-a, tau >= 1,
// sampled every dt.
K renewal_process(double a, double dt, std::size_t samples, std::uint64_t seed)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  K k(samples);
  std::int8_t state = 1;
  double next = std::pow(1.0 - u(rng), -1.0 / (a - 1.0));
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = static_cast<double>(i) * dt;
    while (t >= next) {
      state = static_cast<std::int8_t>(-state);
      next += std::pow(1.0 - u(rng), -1.0 / (a - 1.0));
    }
    k[i] = state;
  }
  return k;
}

std::vector<double> pareto(double a, double x_min, std::size_t n, std::mt19937_64 &rng)
{
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> x(n);
  for (auto &v : x) v = x_min * std::pow(1.0 - u(rng), -1.0 / (a - 1.0));
  return x;
}

} // namespace

struct RenewalCase {
  double a;         // p(tau) ~ tau^-a, D = -a
  double tolerance; // on alpha
};

class RenewalSpectrum : public ::testing::TestWithParam<RenewalCase> {};

TEST_P(RenewalSpectrum, AlphaIsMinusDPlusThree)
{
  // p(tau) ~ tau^D with D = -a, 1 < a < 3: S(f) ~ f^-(D+3) for 1/b << f << 1/tau_0 (the paper's
  // S_b; Lowen and Teich, PRE 47, 992 (1993)). tau_0 = 1 t.u., dt = 0.1 as for K(t); 4 segments
  // of 1e6 samples (T_s = 1e5) and a fit over 5/T_s <= f <= 0.005 = 1/(200 tau_0), where the
  // corrections of relative order (f tau_0)^(3-a) are small. Tolerances from 10 seeds
  // (docs/analysis.md): a = 2: mean -1.05, SD 0.05 -> 0.2; a = 2.5: mean -0.61, SD 0.05 (the
  // (f tau_0)^0.5 correction is still ~0.1) -> 0.25; a = 1.5: infinite mean, the process ages
  // and alpha scatters more, mean -1.49, SD 0.13 -> 0.4.
  const RenewalCase c = GetParam();
  const K k = renewal_process(c.a, 0.1, 4000000, 42);
  const Spectrum s = power_spectrum(to_double(k), 0.1, SpectrumOptions{4, 1000000, false, false});
  SpectrumFitOptions fo;
  fo.f_max = 0.005;
  const SpectrumFit fit = fit_spectrum(s, fo);
  EXPECT_NEAR(fit.alpha, -(3.0 - c.a), c.tolerance) << "a = " << c.a;
}

INSTANTIATE_TEST_SUITE_P(ParetoExponents, RenewalSpectrum,
                         ::testing::Values(RenewalCase{1.5, 0.4}, RenewalCase{2.0, 0.2},
                                           RenewalCase{2.5, 0.25}));

TEST(PowerLawMle, RecoversAKnownExponentAndItsXmin)
{
  // 4000 Pareto samples (a = 2.5 above x_min = 10) on top of 3000 samples uniform in [1, 10):
  // the KS scan must find x_min near 10 and a within 3 sigma = 3 (a-1)/sqrt(4000) = 0.07.
  std::mt19937_64 rng(99);
  std::vector<double> x = pareto(2.5, 10.0, 4000, rng);
  std::uniform_real_distribution<double> body(1.0, 10.0);
  for (int i = 0; i < 3000; ++i) x.push_back(body(rng));
  const PowerLawMle fit = fit_power_law_mle(x);
  EXPECT_NEAR(fit.exponent, 2.5, 0.07);
  EXPECT_GT(fit.x_min, 8.0);
  EXPECT_LT(fit.x_min, 13.0);
  EXPECT_NEAR(fit.exponent_stderr, 1.5 / std::sqrt(static_cast<double>(fit.n_tail)), 0.01);
  EXPECT_LT(fit.ks_distance, 0.03);
  EXPECT_EQ(fit.n_total, 7000u);
}

TEST(PowerLawMle, FixedXminUsesTheClosedForm)
{
  std::mt19937_64 rng(5);
  const std::vector<double> x = pareto(2.0, 1.0, 500, rng);
  PowerLawMleOptions o;
  o.fixed_x_min = 1.0;
  const PowerLawMle fit = fit_power_law_mle(x, o);
  double sum = 0;
  for (double v : x) sum += std::log(v / *std::min_element(x.begin(), x.end()));
  EXPECT_NEAR(fit.exponent, 1.0 + 500.0 / sum, 1e-12);
  EXPECT_EQ(fit.n_tail, 500u);
  EXPECT_THROW(fit_power_law_mle({1.0, 2.0}), std::invalid_argument);
}

TEST(WaitingTimeDensity, IsNormalisedAndItsSlopeIsD)
{
  std::mt19937_64 rng(17);
  const std::vector<double> x = pareto(2.0, 60.0, 20000, rng);
  const WaitingTimeDensity d = waiting_time_density(x, 5);
  double integral = 0;
  long total = 0;
  for (std::size_t b = 0; b < d.density.size(); ++b) {
    integral += d.density[b] * (d.bin_upper[b] - d.bin_lower[b]);
    total += d.count[b];
  }
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_EQ(total, 20000);
  // Least squares on log bins of a pure power law: the slope is D = -2 up to the noise of the
  // sparse last bins (a few counts): 0.15.
  EXPECT_NEAR(d.D_lsq, -2.0, 0.15);
  EXPECT_THROW(waiting_time_density({}, 5), std::invalid_argument);
}

TEST(ConditionalProbability, MatchesCommonTimesAndCountsPerBin)
{
  // x_top every 1 t.u. at t = 0..3, K every 0.1 t.u. over [0, 3.9]; K = -1 exactly for t >= 2.
  const std::vector<double> top_t{0, 1, 2, 3}, x{-1.0, -1.0, 1.0, 1.0};
  std::vector<double> kt;
  K k;
  for (int i = 0; i < 40; ++i) {
    kt.push_back(0.1 * i);
    k.push_back(0.1 * i >= 2.0 - 1e-9 ? -1 : 1);
  }
  const auto c = probability_K_minus_given_x_top(top_t, x, kt, k, 2);
  EXPECT_EQ(c.matched_samples, 4u);
  ASSERT_EQ(c.probability.size(), 2u);
  EXPECT_EQ(c.count, (std::vector<long>{2, 2}));
  EXPECT_DOUBLE_EQ(c.probability[0], 0.0);
  EXPECT_DOUBLE_EQ(c.probability[1], 1.0);
  EXPECT_DOUBLE_EQ(c.bin_centre[0], -0.5);
  EXPECT_THROW(probability_K_minus_given_x_top({100, 101}, x, kt, k, 2), std::invalid_argument);
}

TEST(LorentzianFit, RecoversTheCornerOfAnExactLorentzian)
{
  Spectrum s;
  s.sample_interval = 0.1;
  s.segment_length = 1000;
  for (int j = 0; j <= 5000; ++j) {
    const double f = j / 1000.0;
    s.frequency.push_back(f);
    s.power.push_back(3.0 / (1 + (f / 0.07) * (f / 0.07)));
  }
  const LorentzianFit fit = fit_lorentzian(s);
  // The log-bin averaging shifts the model within a bin by < 0.5%: 1% on f_c and A.
  EXPECT_NEAR(fit.corner_frequency, 0.07, 0.01 * 0.07);
  EXPECT_NEAR(fit.amplitude, 3.0, 0.03);
  EXPECT_FALSE(fit.corner_at_range_edge);
}

TEST(LorentzianFit, OrnsteinUhlenbeckCornerIsGammaOverTwoPi)
{
  // x' = -gamma x + noise has S(f) ~ 1 / (gamma^2 + (2 pi f)^2): f_c = gamma / (2 pi). The
  // exact AR(1) discretisation is used; aliasing near Nyquist is excluded by f <= 1.
  const double gamma = 0.5, dt = 0.1;
  const double phi = std::exp(-gamma * dt);
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(1000000);
  double v = 0;
  for (auto &e : x) e = v = phi * v + g(rng);
  const Spectrum s = power_spectrum(x, dt, SpectrumOptions{});
  const LorentzianFit fit = fit_lorentzian(s, 0, 1.0);
  // Statistical error of f_c with 10 segments x 1e4 points: ~1%; 5% covers it.
  EXPECT_NEAR(fit.corner_frequency, gamma / (2 * std::acos(-1.0)),
              0.05 * gamma / (2 * std::acos(-1.0)));
}

// Bins the data cannot fill are refused before they are allocated: --density-bins 1e8 and
// --x-bins 1e8 asked for gigabytes of empty bins. The defaults are far inside the bounds.
TEST(Switching, MoreBinsThanTheDataCanFillAreRefused)
{
  const std::vector<double> tau = {0.1, 0.2, 0.5, 1.0, 3.0, 10.0};
  EXPECT_NO_THROW(waiting_time_density(tau, 5, 0.0));
  EXPECT_NO_THROW(waiting_time_density(tau, 20, 0.0));
  try {
    waiting_time_density(tau, 100000000, 0.0);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("more than the at most 101 values the waiting times"),
              std::string::npos)
        << e.what();
  }
  std::vector<double> time, x;
  for (int i = 0; i < 50; ++i) {
    time.push_back(i);
    x.push_back(std::sin(i));
  }
  const K k(50, 1);
  EXPECT_NO_THROW(probability_K_minus_given_x_top(time, x, time, k, 20));
  try {
    probability_K_minus_given_x_top(time, x, time, k, 100000000);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument &e) {
    EXPECT_NE(std::string(e.what()).find("more than the 50 matched samples can fill"),
              std::string::npos)
        << e.what();
  }
}
