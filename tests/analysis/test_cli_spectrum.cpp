// The sandpile-analyze executable end to end, `spectrum` and `sweep`: one column of a series, and
// alpha tabulated over runs.
#include "cli_runs.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

using namespace sandpile::test::cli;

TEST(Cli, SpectrumOfOneColumnAndHdf5Input)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 2, 10000);
  // The same series through HDF5 gives the same alpha.
  write_series_hdf5(dir + "/run.energy.h5", sandpile::read_series(dir + "/run.energy.txt"));
  const ToolResult a = run_analyze(dir, "spectrum '" + dir +
                                            "/run.energy.txt' --column K_l --lorentzian "
                                            "--no-plots --out '" +
                                            dir + "/t'");
  ASSERT_EQ(a.status, 0) << a.err;
  const ToolResult b = run_analyze(dir, "spectrum '" + dir +
                                            "/run.energy.h5' --column K_l --lorentzian "
                                            "--out '" +
                                            dir + "/h'");
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(slurp_file(dir + "/t/summary.json"));
  const auto jb = nlohmann::json::parse(slurp_file(dir + "/h/summary.json"));
  EXPECT_EQ(ja["spectrum"]["K_l"]["alpha"], jb["spectrum"]["K_l"]["alpha"]);
  EXPECT_EQ(ja["spectrum"]["K_l"]["samples_per_segment"], 10000);
  EXPECT_TRUE(is_png(dir + "/h/spectrum_K_l.png"));
  EXPECT_FALSE(fs::exists(dir + "/t/spectrum_K_l.png"));
}

TEST(Cli, SweepTabulatesAlphaAgainstT)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/a", 2.0, 11, 10000);
  write_run(dir + "/b", 2.0, 12, 10000);
  write_run(dir + "/c", 10.0, 13, 10000);
  write_run(dir + "/d", 10.0, 14, 10000);
  const ToolResult r =
      run_analyze(dir, "sweep '" + dir + "/a' '" + dir + "/b' '" + dir + "/c.top.txt' '" + dir +
                           "/d' --by T --out '" + dir + "/s'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp_file(dir + "/s/sweep.json"));
  ASSERT_EQ(j["rows"].size(), 2u);
  EXPECT_EQ(j["rows"][0]["T"], 2.0);
  EXPECT_EQ(j["rows"][0]["runs"], 2);
  EXPECT_EQ(j["rows"][1]["T"], 10.0);
  const double a1 = j["runs"][0]["alpha"], a2 = j["runs"][1]["alpha"];
  EXPECT_NEAR(j["rows"][0]["alpha_mean"].get<double>(), 0.5 * (a1 + a2), 1e-12);
  EXPECT_NEAR(j["rows"][0]["alpha_run_sd"].get<double>(), std::abs(a1 - a2) / std::sqrt(2.0),
              1e-12);
  EXPECT_EQ(j["runs"][2]["fit_fmax"], 0.05); // 1 / (2 T) with T = 10
  EXPECT_TRUE(is_png(dir + "/s/alpha_vs_T.png"));
  EXPECT_NE(slurp_file(dir + "/s/sweep.tsv").find("# T runs alpha_mean"), std::string::npos);
}

// One run per T: the spread over runs is undefined, and says so (null in sweep.json, not 0);
// the segments used are printed (sweep splits each run into --segments M, 10 by default).
TEST(Cli, SweepOfSingleRunsLeavesTheRunSpreadUndefined)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/a", 2.0, 11, 10000);
  const ToolResult r = run_analyze(
      dir, "sweep '" + dir + "/a' --by T --segments 4 --no-plots --out '" + dir + "/s'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("SD over runs: undefined (one run)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("M = 4 segments of 2500 time units"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp_file(dir + "/s/sweep.json"));
  EXPECT_TRUE(j["rows"][0]["alpha_run_sd"].is_null());
}

// spectrum refuses a series whose T is not > 0, as all does (it used to fit up to Nyquist).
TEST(Cli, SpectrumRefusesANonPositiveFeedInterval)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 5, 2000);
  for (const char *T : {"0", "-5"}) {
    std::string text = slurp_file(dir + "/run.top.txt");
    const auto at = text.find("# T: 2\n");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 7, std::string("# T: ") + T + "\n");
    write_text(dir + "/bad.top.txt", text);
    const ToolResult r = run_analyze(dir, "spectrum '" + dir + "/bad.top.txt' --no-plots --out '" +
                                              dir + "/s" + T + "'");
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.err.find("bad.top.txt: feed interval T must be > 0, got " + std::string(T)),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir + "/s" + std::string(T) + "/summary.json"));
  }
}
