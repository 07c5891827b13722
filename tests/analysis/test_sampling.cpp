// Checks on a loaded series before it is analysed: --skip drops exactly the samples before
// first time + TIME, also when the times carry accumulated rounding, and refuses to leave
// fewer than 2 samples.
#include "run/sampling.hpp"

#include <gtest/gtest.h>

using namespace sandpile;

namespace {

Series series_with_times(const std::vector<double> &t)
{
  Series s;
  s.names = {"time", "x_top"};
  s.columns = {t, {}};
  for (std::size_t i = 0; i < t.size(); ++i) s.columns[1].push_back(100.0 + i);
  s.source = "run.top.txt";
  return s;
}

} // namespace

TEST(SkipLeadingTime, DropsTheSamplesBeforeFirstTimePlusSkip)
{
  // t = 5, 6, ..., 24: --skip 3 drops t = 5, 6, 7 and keeps t = 8 (= 5 + 3) onwards.
  std::vector<double> t;
  for (int i = 0; i < 20; ++i) t.push_back(5.0 + i);
  Series s = series_with_times(t);
  EXPECT_EQ(skip_leading_time(s, 3.0), 3u);
  ASSERT_EQ(s.rows(), 17u);
  EXPECT_EQ(s.column("time").front(), 8.0);
  EXPECT_EQ(s.column("x_top").front(), 103.0); // every column is cut alike
  Series between = series_with_times(t);
  EXPECT_EQ(skip_leading_time(between, 2.5), 3u); // t = 7 < 7.5 dropped, t = 8 kept
  Series none = series_with_times(t);
  EXPECT_EQ(skip_leading_time(none, 0.0), 0u);
  EXPECT_EQ(none.rows(), 20u);
}

TEST(SkipLeadingTime, AccumulatedRoundingDoesNotDropOneSampleMore)
{
  // Times written by t += 0.1: t_1000 = 99.9999999999986 < 100. Exactly 1000 samples precede
  // time 100 in the sampling; the tolerance of 1e-6 dt keeps the 1001st.
  std::vector<double> t;
  double time = 0;
  for (int i = 0; i < 3000; ++i, time += 0.1) t.push_back(time);
  ASSERT_LT(t[1000], 100.0);
  Series s = series_with_times(t);
  EXPECT_EQ(skip_leading_time(s, 100.0), 1000u);
  EXPECT_EQ(s.rows(), 2000u);
}

TEST(SkipLeadingTime, RefusesToLeaveFewerThanTwoSamples)
{
  Series s = series_with_times({0, 1, 2, 3});
  try {
    skip_leading_time(s, 3.0);
    FAIL() << "no error";
  } catch (const SeriesError &e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run.top.txt"), std::string::npos) << m;
    EXPECT_NE(m.find("leaves 1 of 4 samples"), std::string::npos) << m;
  }
  EXPECT_EQ(s.rows(), 4u); // untouched
  EXPECT_EQ(skip_leading_time(s, 2.0), 2u);
  EXPECT_THROW(skip_leading_time(s, -1.0), SeriesError);
}
