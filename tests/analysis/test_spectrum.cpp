// The paper's S(f) with real FFTW against analytic results: a sinusoid's peak bin and power,
// Parseval's theorem, white noise (alpha = 0), a random walk (alpha = -2).
#include "fit/spectrum_fit.hpp"
#include "spectrum/fftw_plan.hpp"
#include "spectrum/spectrum.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace sandpile;

namespace {
const double pi = std::acos(-1.0);
}

TEST(Spectrum, SinusoidPeakBinAndPower)
{
  // x_n = A cos(2 pi k0 n / N + phi): |sum x_n e^{-2 pi i n k0/N}| = N A / 2, so
  // S(f_k0) = N A^2 / 4 exactly, and every other bin is zero up to rounding.
  const std::size_t N = 1000, M = 3, k0 = 37;
  const double A = 2.5, dt = 0.5, phi = 0.3;
  std::vector<double> x(N * M);
  for (std::size_t n = 0; n < x.size(); ++n)
    x[n] = A * std::cos(2 * pi * static_cast<double>(k0 * n) / N + phi);
  SpectrumOptions o;
  o.segments = M;
  const Spectrum s = power_spectrum(x, dt, o);
  ASSERT_EQ(s.frequency.size(), N / 2 + 1);
  EXPECT_DOUBLE_EQ(s.segment_length, N * dt);
  std::size_t peak = 0;
  for (std::size_t j = 0; j < s.power.size(); ++j)
    if (s.power[j] > s.power[peak]) peak = j;
  EXPECT_EQ(peak, k0);
  EXPECT_DOUBLE_EQ(s.frequency[peak], k0 / (N * dt));
  // Rounding of N = 1000 terms of size A: relative error ~1e-13; 1e-9 is a safe bound.
  EXPECT_NEAR(s.power[k0], N * A * A / 4, 1e-9 * N * A * A / 4);
  for (std::size_t j = 0; j < s.power.size(); ++j)
    if (j != k0) {
      EXPECT_LT(s.power[j], 1e-18 * N * A * A) << "bin " << j;
    }
}

TEST(Spectrum, ParsevalHoldsForEverySegment)
{
  // sum_{j=0}^{N-1} S_m(f_j) = sum_n x_n^2; with the half spectrum of a real series:
  // S_0 + 2 sum_{0<j<N/2} S_j + S_{N/2} (N even).
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0.3, 1.7);
  const std::size_t N = 4096, M = 4;
  std::vector<double> x(N * M + 123); // trailing samples beyond M N are ignored
  for (auto &v : x) v = g(rng);
  SpectrumOptions o;
  o.segments = M;
  o.samples_per_segment = N;
  const Spectrum s = power_spectrum(x, 1.0, o);
  EXPECT_EQ(s.samples_used, N * M);
  for (std::size_t m = 0; m < M; ++m) {
    double energy = 0;
    for (std::size_t n = 0; n < N; ++n) energy += x[m * N + n] * x[m * N + n];
    const auto &sm = s.segment_power[m];
    double sum = sm[0] + sm[N / 2];
    for (std::size_t j = 1; j < N / 2; ++j) sum += 2 * sm[j];
    EXPECT_NEAR(sum, energy, 1e-10 * energy) << "segment " << m; // double rounding only
  }
  // S is the mean of the S_m.
  for (std::size_t j : {0ul, 1ul, 100ul, N / 2}) {
    double mean = 0;
    for (const auto &sm : s.segment_power) mean += sm[j];
    EXPECT_NEAR(s.power[j], mean / M, 1e-12 * mean);
  }
}

TEST(Spectrum, MeanRemovalAndHannWindow)
{
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(5.0, 1.0);
  std::vector<double> x(200000);
  for (auto &v : x) v = g(rng);
  SpectrumOptions o;
  o.segments = 10;
  o.remove_mean = true;
  EXPECT_LT(power_spectrum(x, 1.0, o).power[0], 1e-20);
  // Hann window with the 1/mean(w^2) normalisation keeps the white-noise level sigma^2 = 1:
  // the mean of 10^5 bins, each exponential with mean 1 over 10 segments, scatters ~0.1%.
  o.hann_window = true;
  const Spectrum s = power_spectrum(x, 1.0, o);
  double mean = 0;
  for (std::size_t j = 10; j < s.power.size(); ++j) mean += s.power[j];
  mean /= static_cast<double>(s.power.size() - 10);
  EXPECT_NEAR(mean, 1.0, 0.02);
}

TEST(Spectrum, WhiteNoiseHasAlphaNearZero)
{
  std::mt19937_64 rng(2005);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(100000);
  for (auto &v : x) v = g(rng);
  SpectrumOptions o;
  const Spectrum s = power_spectrum(x, 1.0, o);
  SpectrumFitOptions fo;
  fo.feed_interval = 1.0; // fit range [5/T_s, 1/(2T)] = [5e-4, 0.5]
  const SpectrumFit fit = fit_spectrum(s, fo);
  EXPECT_EQ(fit.points, 4996u);
  EXPECT_DOUBLE_EQ(fit.f_min, 5.0 / 10000);
  EXPECT_DOUBLE_EQ(fit.f_max, 0.5);
  // Each log S has SD 0.56/sqrt(10) decades: the slope stderr is ~0.005; 0.03 is 6 sigma.
  EXPECT_NEAR(fit.alpha, 0.0, 0.03);
  EXPECT_GT(fit.alpha_stderr, 0.001);
  EXPECT_LT(fit.alpha_stderr, 0.02);
  EXPECT_EQ(fit.segment_alpha.size(), 10u);
  EXPECT_GT(fit.alpha_segment_sd, 0.0);
  EXPECT_LT(fit.alpha_segment_sd, 0.05);
  fo.log_bins_per_decade = 10;
  const SpectrumFit binned = fit_spectrum(s, fo);
  EXPECT_TRUE(binned.log_binned);
  EXPECT_LE(binned.points, 31u); // 3 decades, 10 bins each
  EXPECT_NEAR(binned.alpha, 0.0, 0.05);
}

TEST(Spectrum, RandomWalkHasAlphaNearMinusTwo)
{
  // A random walk's spectrum is 1 / (4 sin^2(pi f dt)) ~ f^-2 for f << 1/dt; the segments are
  // not periodic, and the leakage of the jump at the segment ends is also ~f^-2. Fit well below
  // Nyquist (f <= 0.02) where the sine is linear to 0.07%.
  std::mt19937_64 rng(1);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<double> x(100000);
  double walk = 0;
  for (auto &v : x) v = walk += g(rng);
  const Spectrum s = power_spectrum(x, 1.0, SpectrumOptions{});
  SpectrumFitOptions fo;
  fo.f_max = 0.02;
  const SpectrumFit fit = fit_spectrum(s, fo);
  EXPECT_NEAR(fit.alpha, -2.0, 0.08); // 150 points, stderr ~0.03
  EXPECT_LT(std::abs(fit.alpha + 2.0), 4 * fit.alpha_stderr + 0.02);
}

TEST(Spectrum, TooFewSamplesIsAClearError)
{
  std::vector<double> x(5000, 1.0);
  SpectrumOptions o;
  o.samples_per_segment = 1000;
  try {
    power_spectrum(x, 1.0, o, "run.top.txt");
    FAIL() << "no error";
  } catch (const std::invalid_argument &e) {
    EXPECT_STREQ(e.what(), "run.top.txt: 5000 samples, but 10 segments of 1000 samples need 10000");
  }
  std::vector<double> ok(10000, 1.0);
  SpectrumFitOptions fo;
  fo.f_min = 0.4;
  fo.f_max = 0.4001;
  EXPECT_THROW(fit_spectrum(power_spectrum(ok, 1.0, o), fo), std::invalid_argument);
}

TEST(FftPlan, IsMoveOnlyAndReusable)
{
  RealFftPlan a(8);
  for (int i = 0; i < 8; ++i) a.input()[i] = 1.0;
  a.execute();
  EXPECT_DOUBLE_EQ(a.output()[0][0], 8.0);
  RealFftPlan b(std::move(a));
  EXPECT_THROW(a.execute(), FftwError); // NOLINT(bugprone-use-after-move): moved-from is empty
  for (int i = 0; i < 8; ++i) b.input()[i] = (i % 2) ? -1.0 : 1.0;
  b.execute();
  EXPECT_DOUBLE_EQ(b.output()[4][0], 8.0);
  EXPECT_NEAR(b.output()[0][0], 0.0, 1e-15);
  a = std::move(b);
  EXPECT_EQ(a.size(), 8u);
  EXPECT_THROW(RealFftPlan(1), FftwError);
  static_assert(!std::is_copy_constructible_v<RealFftPlan>);
}

// Segment counts and lengths whose product is beyond a size_t (--segments 1e19) are refused
// with the number of samples they would need, not a wrapped-around product (that could pass).
TEST(Spectrum, SegmentsBeyondTheSamplesAreRefusedWithoutOverflow)
{
  const std::vector<double> x(400, 1.0);
  const auto message = [&x](std::size_t segments, std::size_t samples) {
    SpectrumOptions o;
    o.segments = segments;
    o.samples_per_segment = samples;
    try {
      power_spectrum(x, 1.0, o, "x");
    } catch (const std::invalid_argument &e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message(300, 0), "x: 400 samples, but 300 segments of 2 samples need 600");
  EXPECT_EQ(message(18446744073709551615ULL, 0),
            "x: 400 samples, but 18446744073709551615 segments of 2 samples need 3.69e+19");
  // 4 * 2^62 wraps to 0 in a size_t: the old check let it through
  EXPECT_EQ(message(4, 4611686018427387904ULL),
            "x: 400 samples, but 4 segments of 4611686018427387904 samples need 1.84e+19");
}
