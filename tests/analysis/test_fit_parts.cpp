// The fits over the parts of the fit range (long, middle and short times), each with its
// segment SD: on a series whose spectrum is built to be f^-1 below f = 0.01 and f^-2 above, the
// long-time part gives -1 and the short-time part -2 (the whole range something between), and
// segments that differ give a segment SD that a fit of the averaged spectrum alone cannot.
#include "run/run_analysis.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <random>

using namespace sandpile;

namespace {

constexpr double pi = 3.14159265358979323846;

// M segments of N samples (dt = 1), each a sum of cosines on the segment's own frequency grid
// k / N with amplitude sqrt(S(f) f^tilt_m) and random phases: segment m's periodogram is
// S(f) f^tilt_m up to a constant factor, at every bin.
std::vector<double> synthesised(std::size_t M, std::size_t N,
                                const std::function<double(double)> &S,
                                const std::vector<double> &tilt, unsigned seed = 7)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> phase(0, 2 * pi);
  std::vector<double> x;
  for (std::size_t m = 0; m < M; ++m) {
    std::vector<double> seg(N, 0);
    for (std::size_t k = 1; k < N / 2; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(N);
      const double a = std::sqrt(S(f) * std::pow(f, tilt[m]));
      const double p = phase(rng);
      for (std::size_t i = 0; i < N; ++i)
        seg[i] += a * std::cos(2 * pi * f * static_cast<double>(i) + p);
    }
    x.insert(x.end(), seg.begin(), seg.end());
  }
  return x;
}

// f^-1 below the corner and f^-2 above, continuous at the corner
std::vector<double> synthesised(std::size_t M, std::size_t N, double corner,
                                const std::vector<double> &tilt)
{
  return synthesised(
      M, N, [corner](double f) { return f < corner ? 1 / f : corner / (f * f); }, tilt);
}

} // namespace

TEST(FitParts, LongAndShortTimesGiveTheirOwnExponents)
{
  const std::size_t M = 4, N = 4096;
  const auto x = synthesised(M, N, 0.01, std::vector<double>(M, 0.0));
  AnalysisOptions o;
  o.spectrum.segments = M;
  o.f_min = 5.0 / N;
  o.f_max = 0.25;
  SpectrumRequest q{"x_top", "synthetic", 1.0, N, std::nullopt};
  const SpectrumResult r = analyze_spectrum(x, q, o);
  ASSERT_TRUE(r.long_times_fit);
  ASSERT_TRUE(r.short_times_fit);
  ASSERT_TRUE(r.middle_times_fit);
  EXPECT_NEAR(r.long_times_fit->alpha, -1.0, 1e-6);
  EXPECT_NEAR(r.short_times_fit->alpha, -2.0, 1e-6);
  EXPECT_NEAR(r.middle_times_fit->alpha, -2.0, 1e-6); // above the corner too
  EXPECT_DOUBLE_EQ(r.long_times_fit->f_min, r.fit.f_min);
  EXPECT_LE(r.long_times_fit->f_max, 0.01);
  EXPECT_GE(r.short_times_fit->f_min, 0.05);
  EXPECT_LT(r.fit.alpha, -1.05); // the whole range mixes the two
  EXPECT_GT(r.fit.alpha, -1.95);
  EXPECT_NEAR(r.long_times_fit->alpha_segment_sd, 0.0, 1e-6); // identical segments
}

// Segments tilted by -0.1, 0, +0.1, 0 in the exponent: each part's single-segment fits spread
// with SD 0.0816 (the tilts' SD), which the part's segment SD must show.
TEST(FitParts, EachPartCarriesItsSegmentSpread)
{
  const std::size_t M = 4, N = 4096;
  const std::vector<double> tilt = {-0.1, 0.0, 0.1, 0.0};
  const auto x = synthesised(M, N, 0.01, tilt);
  AnalysisOptions o;
  o.spectrum.segments = M;
  o.f_min = 5.0 / N;
  o.f_max = 0.25;
  SpectrumRequest q{"x_top", "synthetic", 1.0, N, std::nullopt};
  const SpectrumResult r = analyze_spectrum(x, q, o);
  ASSERT_TRUE(r.long_times_fit);
  const double sd = std::sqrt((0.01 + 0 + 0.01 + 0) / 3);
  EXPECT_NEAR(r.long_times_fit->alpha_segment_sd, sd, 1e-6);
  EXPECT_NEAR(r.short_times_fit->alpha_segment_sd, sd, 1e-6);
  ASSERT_EQ(r.long_times_fit->segment_alpha.size(), M);
  EXPECT_NEAR(r.long_times_fit->segment_alpha[0], -1.1, 1e-6);
  EXPECT_NEAR(r.short_times_fit->segment_alpha[2], -1.9, 1e-6);
}

// A fit range that ends below the long-times bound has no middle or short part; one that holds
// fewer than 3 frequencies in a part has none for that part.
TEST(FitParts, PartsOutsideTheFitRangeAreAbsent)
{
  const std::size_t M = 4, N = 4096;
  const auto x = synthesised(M, N, 0.01, std::vector<double>(M, 0.0));
  AnalysisOptions o;
  o.spectrum.segments = M;
  o.f_min = 5.0 / N;
  o.f_max = 0.008;
  SpectrumRequest q{"x_top", "synthetic", 1.0, N, std::nullopt};
  const SpectrumResult r = analyze_spectrum(x, q, o);
  ASSERT_TRUE(r.long_times_fit);
  EXPECT_NEAR(r.long_times_fit->alpha, -1.0, 1e-6);
  EXPECT_DOUBLE_EQ(r.long_times_fit->f_max, r.fit.f_max);
  EXPECT_FALSE(r.middle_times_fit);
  EXPECT_FALSE(r.short_times_fit);
}

// A Lorentzian spectrum with its corner at 0.005: the fit above the corner starts at the fitted
// f_c and is steeper than the fit over the whole range (the local slope runs from -1 at f_c to
// -2); with T = 2 and the default range, the fit to the feed frequency ends below 1/T = 0.5
// (the feed's line, here the Nyquist bin, left out) and above 1/(2T).
TEST(FitParts, AboveTheCornerAndUpToTheFeedFrequency)
{
  const std::size_t M = 4, N = 4096;
  const auto x = synthesised(
      M, N, [](double f) { return 1 / (1 + (f / 0.005) * (f / 0.005)); },
      std::vector<double>(M, 0.0), 11);
  AnalysisOptions o;
  o.spectrum.segments = M;
  SpectrumRequest q{"x_top", "synthetic", 1.0, N, 2.0};
  q.lorentzian = true;
  const SpectrumResult r = analyze_spectrum(x, q, o);
  ASSERT_TRUE(r.lorentzian);
  EXPECT_NEAR(r.lorentzian->corner_frequency, 0.005, 2e-4);
  ASSERT_TRUE(r.above_corner_fit);
  EXPECT_DOUBLE_EQ(r.above_corner_fit->f_min, r.lorentzian->corner_frequency);
  EXPECT_LT(r.above_corner_fit->alpha, r.fit.alpha);
  EXPECT_GT(r.above_corner_fit->alpha, -2.0);
  EXPECT_LT(r.above_corner_fit->alpha, -1.8);
  ASSERT_TRUE(r.to_feed_frequency_fit);
  EXPECT_DOUBLE_EQ(r.fit.f_max, 0.25);
  EXPECT_GT(r.to_feed_frequency_fit->f_max, 0.25);
  EXPECT_LT(r.to_feed_frequency_fit->f_max, 0.5);
  EXPECT_DOUBLE_EQ(r.to_feed_frequency_fit->f_min, r.fit.f_min);
}
