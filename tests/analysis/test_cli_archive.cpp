// The sandpile-analyze executable end to end, `archive`: a run kept compactly, analysed as the run,
// written whole or not at all.
#include "cli_runs.hpp"

#include <nlohmann/json.hpp>

#include <cmath>

using namespace sandpile::test::cli;

// `archive` then `all` on the archive: K(t) is kept exact, so every switching number equals the
// text run's; x_top is float32 (relative 6e-8) and K_l, K_r carry 1.2e-4, so their alphas move
// by far less than their standard errors (bounds below: 1e-6 and 1e-3 relative).
TEST(Cli, AnArchiveAnalysesLikeTheRunItKeeps)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 21, 10000);
  const ToolResult a = run_analyze(dir, "archive " + dir + "/run --out " + dir + "/kept/run");
  ASSERT_EQ(a.status, 0) << a.err;
  expect_contains(a.out,
                  {"run.top.h5", "run.energy.h5", "K_l float32 12 bits", "largest relative error"});
  ASSERT_EQ(
      run_analyze(dir, "all " + dir + "/run --segments 4 --no-plots --out " + dir + "/full").status,
      0);
  const ToolResult k = run_analyze(dir, "all " + dir + "/kept/run --segments 4 --no-plots --out " +
                                            dir + "/kept/an");
  ASSERT_EQ(k.status, 0) << k.err;
  const auto full = nlohmann::json::parse(slurp_file(dir + "/full/summary.json"));
  const auto kept = nlohmann::json::parse(slurp_file(dir + "/kept/an/summary.json"));
  for (const char *key : {"n_waiting_times", "n_waiting_times_unfiltered", "fraction_K_minus",
                          "D_lsq", "D_mle", "alpha_K", "alpha_K_filtered"})
    EXPECT_EQ(full["switching"][key], kept["switching"][key]) << key;
  const auto close = [&](const char *series, double rel) {
    const double x = full["spectrum"][series]["alpha"], y = kept["spectrum"][series]["alpha"];
    EXPECT_NEAR(y, x, rel * std::fabs(x)) << series;
  };
  close("x_top", 1e-6);
  close("K_l", 1e-3);
  close("K_r", 1e-3);
  EXPECT_EQ(kept["inputs"]["energy"], dir + "/kept/run.energy.h5");
  EXPECT_EQ(run_analyze(dir, "help").out.find("archive PREFIX") != std::string::npos, true);
}

// A switching archive keeps K(t) alone: `all` on it gives the full run's switching statistics,
// K spectra and P(K = -1 | x_top) exactly, no K_l, K_r spectra and no avalanches, and the
// avalanche command says what is missing.
TEST(Cli, ASwitchingArchiveKeepsEveryNumberOfKAndSaysWhatItCannotGive)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 23, 10000);
  const ToolResult a =
      run_analyze(dir, "archive " + dir + "/run --out " + dir + "/k/run --energy-columns K");
  ASSERT_EQ(a.status, 0) << a.err;
  expect_contains(a.out, {"K int8 (exact: K(t)", "K_l and K_r not kept"});
  const ToolResult e = run_analyze(dir, "archive " + dir + "/run --out " + dir + "/e/run");
  ASSERT_EQ(e.status, 0) << e.err;
  // K(t) is a small part of the energies' archive
  EXPECT_LT(fs::file_size(dir + "/k/run.energy.h5") * 10, fs::file_size(dir + "/e/run.energy.h5"));
  const Series back = sandpile::read_series(dir + "/k/run.energy.h5");
  EXPECT_EQ(back.names, (std::vector<std::string>{"time", "K"}));
  const Series raw = sandpile::read_series(dir + "/run.energy.txt");
  for (std::size_t i = 0; i < raw.rows(); ++i)
    ASSERT_EQ(back.columns[1][i], raw.columns[1][i] < raw.columns[2][i] ? 1.0 : -1.0) << i;
  ASSERT_EQ(
      run_analyze(dir, "all " + dir + "/run --segments 4 --no-plots --out " + dir + "/full").status,
      0);
  const ToolResult k =
      run_analyze(dir, "all " + dir + "/k/run --segments 4 --no-plots --out " + dir + "/k/an");
  ASSERT_EQ(k.status, 0) << k.err;
  const auto full = nlohmann::json::parse(slurp_file(dir + "/full/summary.json"));
  const auto kept = nlohmann::json::parse(slurp_file(dir + "/k/an/summary.json"));
  EXPECT_EQ(full["switching"], kept["switching"]);
  // the conditional's counts and P exactly (its bin centres come from x_top, float32 here)
  ASSERT_EQ(full["conditional"]["bins"].size(), kept["conditional"]["bins"].size());
  for (std::size_t b = 0; b < full["conditional"]["bins"].size(); ++b)
    for (const char *key : {"count", "P", "stderr"})
      EXPECT_EQ(full["conditional"]["bins"][b][key], kept["conditional"]["bins"][b][key]) << b;
  for (const char *series : {"K", "K_filtered"})
    EXPECT_EQ(full["spectrum"][series], kept["spectrum"][series]) << series;
  EXPECT_NEAR(kept["spectrum"]["x_top"]["alpha"].get<double>(),
              full["spectrum"]["x_top"]["alpha"].get<double>(), 1e-6);
  EXPECT_TRUE(full["spectrum"].contains("K_l"));
  EXPECT_FALSE(kept["spectrum"].contains("K_l"));
  EXPECT_FALSE(kept["spectrum"].contains("K_r"));
  EXPECT_TRUE(full.contains("avalanches") && !full["avalanches"].is_null());
  EXPECT_TRUE(!kept.contains("avalanches") || kept["avalanches"].is_null());
  const ToolResult av =
      run_analyze(dir, "avalanches " + dir + "/k/run.energy.h5 --out " + dir + "/k/av");
  EXPECT_EQ(av.status, 1);
  expect_contains(av.err, {"run.energy.h5", "K_l"});
  const ToolResult bad =
      run_analyze(dir, "archive " + dir + "/run --out " + dir + "/b/run --energy-columns K_l");
  EXPECT_EQ(bad.status, 2);
  expect_contains(bad.err, {"--energy-columns", "K_l,K_r", "'K_l'"});
  expect_no_output(dir + "/b");
}

// An energy series the archive cannot hold (a K_l beyond float32): exit 1 naming the file, the
// column and the row, and neither archive file is left, though the top series was fine.
TEST(Cli, AnArchiveIsWrittenWholeOrNotAtAll)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 22, 2000);
  Series e = sandpile::read_series(dir + "/run.energy.txt");
  e.columns[1][77] = 1e45;
  sandpile::write_series_text(dir + "/run.energy.txt", e);
  fs::create_directories(dir + "/kept");
  const ToolResult a = run_analyze(dir, "archive " + dir + "/run --out " + dir + "/kept/run");
  EXPECT_EQ(a.status, 1);
  expect_contains(a.err, {"run.energy.h5", "K_l", "row 77", "float32"});
  expect_no_output(dir + "/kept");
  const ToolResult bits =
      run_analyze(dir, "archive " + dir + "/run --out " + dir + "/kept/run --energy-bits 30");
  EXPECT_EQ(bits.status, 2);
  expect_contains(bits.err, {"--energy-bits must be 1 to 23"});
  for (const char *floor : {"3", "-127", "-17.5", "tiny"}) {
    const ToolResult f = run_analyze(dir, "archive " + dir + "/run --out " + dir +
                                              "/kept/run --energy-floor=" + floor);
    EXPECT_EQ(f.status, 2) << floor;
    expect_contains(f.err, {"--energy-floor", floor});
    expect_no_output(dir + "/kept");
  }
  const ToolResult no_out = run_analyze(dir, "archive " + dir + "/run");
  EXPECT_EQ(no_out.status, 2);
  expect_contains(no_out.err, {"--out"});
}

// An archive stages its files under names of its own process (hidden, with its id): another
// archive of the same prefix staging at the same time keeps its file (they shared
// "<archive>.staged.h5", and one's staging file was written over or renamed by the other).
TEST(Cli, TwoArchivesOfOnePrefixStageApart)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 22, 2000);
  fs::create_directories(dir + "/kept");
  for (const char *kind : {"top", "energy"})
    write_text(dir + "/kept/run." + kind + ".h5.staged.h5", "another archive's staging file\n");
  const ToolResult a = run_analyze(dir, "archive " + dir + "/run --out " + dir + "/kept/run");
  ASSERT_EQ(a.status, 0) << a.err;
  for (const char *kind : {"top", "energy"}) {
    EXPECT_EQ(slurp_file(dir + "/kept/run." + kind + ".h5.staged.h5"),
              "another archive's staging file\n")
        << kind;
    EXPECT_EQ(sandpile::read_series(dir + "/run." + kind + ".txt").rows(),
              sandpile::read_series(dir + "/kept/run." + kind + ".h5").rows());
  }
  for (const auto &e : fs::directory_iterator(dir + "/kept")) // its own staging files gone
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
}
