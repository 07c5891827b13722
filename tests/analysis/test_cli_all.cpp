// The sandpile-analyze executable end to end, `all`, `switching`, `avalanches` and the help: the
// outputs of a whole analysis, its options and the runs it refuses to mix.
#include "cli_runs.hpp"

#include <sandpile/number.hpp>

#include <hdf5.h>
#include <nlohmann/json.hpp>

using namespace sandpile::test::cli;

TEST(Cli, HelpListsTheCommands)
{
  const std::string dir = fresh_dir();
  const ToolResult r = run_analyze(dir, "--help");
  EXPECT_EQ(r.status, 0);
  expect_contains(r.out, {"all PREFIX", "spectrum FILE", "switching FILE", "recompute DUMP",
                          "sweep RUN", "Exit status"});
  const ToolResult a = run_analyze(dir, "all --help");
  EXPECT_EQ(a.status, 0);
  expect_contains(a.out, {"--segments", "--median-width", "--no-plots", "summary.json", "--skip",
                          "--bootstrap", "--bootstrap-seed"});
  for (const char *command : {"spectrum", "switching", "sweep"})
    expect_contains(run_analyze(dir, std::string(command) + " --help").out, {"--skip TIME"});
  EXPECT_EQ(run_analyze(dir, "").status, 2);
  const ToolResult bad = run_analyze(dir, "all x --frobnicate 3");
  EXPECT_EQ(bad.status, 2);
  expect_contains(bad.err, {"unknown option --frobnicate"});
  EXPECT_EQ(run_analyze(dir, "nonsense").status, 2);
  // help of a command that does not exist: an error naming it, not the general help
  const ToolResult unknown = run_analyze(dir, "help nonsense");
  EXPECT_EQ(unknown.status, 2);
  expect_contains(unknown.err, {"unknown command 'nonsense'"});
  EXPECT_EQ(unknown.out, "");
  EXPECT_EQ(run_analyze(dir, "help spectrum").status, 0);
}

TEST(Cli, AllWritesJsonHdf5AndPlots)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 1);
  const ToolResult r = run_analyze(dir, "all '" + dir + "/run' --out '" + dir + "/out'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp_file(dir + "/out/summary.json"));
  const auto &x = j.at("spectrum").at("x_top");
  for (const char *key : {"alpha", "alpha_stderr", "alpha_segment_sd", "fit_fmin", "fit_fmax",
                          "n_fit_points", "segments", "samples_per_segment", "segment_length"})
    EXPECT_TRUE(x.contains(key)) << key;
  EXPECT_EQ(x.at("segments"), 10);
  EXPECT_EQ(x.at("samples_per_segment"), 2000);
  EXPECT_DOUBLE_EQ(x.at("segment_length").get<double>(), 2000.0);
  EXPECT_DOUBLE_EQ(x.at("fit_fmin").get<double>(), 5.0 / 2000); // 5 / T_s
  EXPECT_DOUBLE_EQ(x.at("fit_fmax").get<double>(), 0.25);       // 1 / (2T), T from the file
  EXPECT_LT(x.at("alpha").get<double>(), -0.5);                 // a red spectrum
  const auto &w = j.at("switching");
  for (const char *key : {"D_lsq", "D_mle", "tau_min_mle", "n_waiting_times", "alpha_K",
                          "alpha_plus_D", "alpha_K_filtered"})
    EXPECT_TRUE(w.contains(key) && w.at(key).is_number()) << key;
  EXPECT_NEAR(w.at("alpha_plus_D").get<double>(),
              w.at("alpha_K").get<double>() + w.at("D_mle").get<double>(), 1e-12);
  // Waiting times are Pareto with D = -2 above 30 t.u., but only ~100 of them, and the filter
  // (width 60 > 30) merges the short ones: this checks the wiring, not the estimator (that is
  // PowerLawMle.RecoversAKnownExponentAndItsXmin), so a wide bracket.
  EXPECT_GT(w.at("D_mle").get<double>(), -3.5);
  EXPECT_LT(w.at("D_mle").get<double>(), -1.5);
  EXPECT_GT(w.at("n_waiting_times").get<int>(), 20);
  // Goodness of fit: the default bootstrap (500 sets, seed 1) and both likelihood ratios.
  EXPECT_EQ(w.at("D_mle_bootstrap_sets"), 500);
  EXPECT_EQ(w.at("D_mle_bootstrap_seed"), 1);
  const double p = w.at("D_mle_ks_p_value").get<double>();
  EXPECT_GE(p, 0.0);
  EXPECT_LE(p, 1.0);
  EXPECT_DOUBLE_EQ(p * 500, std::round(p * 500)); // a fraction of the 500 sets
  for (const char *key : {"lr_exponential_R", "lr_exponential_p", "lr_exponential_rate",
                          "lr_lognormal_R", "lr_lognormal_p"})
    EXPECT_TRUE(w.at(key).is_number()) << key;
  EXPECT_TRUE(w.at("lr_lognormal_power_law_limit").is_boolean());
  EXPECT_LE(w.at("lr_lognormal_R").get<double>(), 1e-9); // the power law is a log-normal limit
  EXPECT_EQ(j.at("inputs").at("skip"), 0.0);
  EXPECT_EQ(j.at("inputs").at("skipped_samples").at("top"), 0);
  EXPECT_EQ(j.at("inputs").at("skipped_samples").at("energy"), 0);
  EXPECT_GT(j.at("spectrum").at("K_l").at("lorentzian").at("f_c").get<double>(), 0.0);
  // P(K=-1 | x_top) increases with x_top (x_top drifts away from the avalanching side).
  const auto &bins = j.at("conditional").at("bins");
  double first = -1, last = -1;
  for (const auto &b : bins)
    if (b.at("count").get<long>() > 200) {
      if (first < 0) first = b.at("P").get<double>();
      last = b.at("P").get<double>();
    }
  EXPECT_LT(first, 0.3);
  EXPECT_GT(last, 0.7);

  // HDF5: read back with the C API; the attribute matches the JSON.
  const std::string h5 = dir + "/out/analysis.h5";
  const hid_t f = H5Fopen(h5.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "/spectrum/x_top/power", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  const hid_t sp = H5Dget_space(d);
  hsize_t n = 0;
  H5Sget_simple_extent_dims(sp, &n, nullptr);
  EXPECT_EQ(n, 1001u);
  H5Sclose(sp);
  H5Dclose(d);
  const hid_t g = H5Gopen2(f, "/spectrum/x_top", H5P_DEFAULT);
  const hid_t a = H5Aopen(g, "alpha", H5P_DEFAULT);
  double alpha = 0;
  H5Aread(a, H5T_NATIVE_DOUBLE, &alpha);
  EXPECT_EQ(alpha, x.at("alpha").get<double>());
  H5Aclose(a);
  H5Gclose(g);
  for (const char *path :
       {"/switching/K", "/switching/waiting_times", "/switching/density/density",
        "/conditional/bins/P", "/spectrum/K_l/frequency", "/switching/bootstrap_ks_distance"})
    EXPECT_GT(H5Lexists(f, path, H5P_DEFAULT), 0) << path;
  EXPECT_GT(H5Aexists(f, "seed"), 0);
  EXPECT_GT(H5Aexists(f, "skip"), 0);
  {
    const hid_t ks = H5Dopen2(f, "/switching/bootstrap_ks_distance", H5P_DEFAULT);
    const hid_t ks_space = H5Dget_space(ks);
    hsize_t sets = 0;
    H5Sget_simple_extent_dims(ks_space, &sets, nullptr);
    EXPECT_EQ(sets, 500u);
    H5Sclose(ks_space);
    H5Dclose(ks);
    const hid_t sw = H5Gopen2(f, "/switching", H5P_DEFAULT);
    const hid_t pa = H5Aopen(sw, "D_mle_ks_p_value", H5P_DEFAULT);
    double p_h5 = -1;
    H5Aread(pa, H5T_NATIVE_DOUBLE, &p_h5);
    EXPECT_EQ(p_h5, p);
    H5Aclose(pa);
    H5Gclose(sw);
  }
  H5Fclose(f);
  // h5dump (hdf5-tools) reads it too.
  EXPECT_EQ(std::system(("h5dump -H '" + h5 + "' > /dev/null").c_str()), 0);

  for (const char *png : {"spectrum_x_top.png", "spectrum_energy.png", "spectrum_K.png",
                          "timeseries.png", "waiting_times.png", "conditional.png"})
    EXPECT_TRUE(is_png(dir + "/out/" + png)) << png;
  // no temporary left; .outputs is the set's manifest (what a rerun replaces)
  for (const auto &e : fs::directory_iterator(dir + "/out"))
    if (e.path().filename() != ".outputs") {
      EXPECT_NE(e.path().filename().string().front(), '.') << "temporary left: " << e.path();
    }
  EXPECT_NE(slurp_file(dir + "/out/.outputs").find("analysis.h5\n"), std::string::npos);
  EXPECT_EQ(slurp_file(dir + "/out/.outputs").substr(slurp_file(dir + "/out/.outputs").size() - 13),
            "summary.json\n");
}

TEST(Cli, ARunWithoutSwitchingsStillGivesItsSpectra)
{
  // K_l > K_r at all times: K(t) = -1 throughout, no waiting time, alpha_K undefined. The
  // analysis must still succeed, with the switching numbers null.
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 4, 10000);
  Series e = sandpile::read_series(dir + "/run.energy.txt");
  for (auto &v : e.columns[1]) v += 100.0; // K_r is exponential with mean <= 1: never above
  write_series_text(dir + "/run.energy.txt", e);
  const ToolResult r = run_analyze(dir, "all '" + dir + "/run' --out '" + dir + "/out'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp_file(dir + "/out/summary.json"));
  EXPECT_EQ(j["switching"]["n_waiting_times"], 0);
  EXPECT_TRUE(j["switching"]["D_mle"].is_null());
  EXPECT_TRUE(j["switching"]["D_lsq"].is_null());
  EXPECT_TRUE(j["switching"]["alpha_K"].is_null());
  for (const char *key : {"D_mle_ks_p_value", "lr_exponential_R", "lr_exponential_p",
                          "lr_lognormal_R", "lr_lognormal_p", "lr_lognormal_power_law_limit"})
    EXPECT_TRUE(j["switching"][key].is_null()) << key;
  EXPECT_EQ(j["switching"]["D_mle_bootstrap_sets"], 0);
  EXPECT_EQ(j["switching"]["fraction_K_minus"], 1.0);
  EXPECT_TRUE(j["spectrum"]["x_top"]["alpha"].is_number());
  EXPECT_TRUE(is_png(dir + "/out/spectrum_x_top.png"));
  EXPECT_FALSE(fs::exists(dir + "/out/waiting_times.png"));
}

TEST(Cli, SwitchingCommandWithAndWithoutTop)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 5, 10000);
  const ToolResult a = run_analyze(dir, "switching '" + dir +
                                            "/run.energy.txt' --median-width 30 --no-plots "
                                            "--out '" +
                                            dir + "/a'");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto ja = nlohmann::json::parse(slurp_file(dir + "/a/summary.json"));
  EXPECT_EQ(ja["switching"]["median_filter_width"], 30.0);
  EXPECT_EQ(ja["switching"]["median_filter_samples"], 300);
  EXPECT_TRUE(ja["conditional"].is_null());
  EXPECT_FALSE(ja["spectrum"].contains("x_top"));
  EXPECT_TRUE(ja["spectrum"].contains("K_filtered"));
  EXPECT_FALSE(ja["inputs"]["skipped_samples"].contains("top"));
  const ToolResult b = run_analyze(dir, "switching '" + dir + "/run.energy.txt' --top '" + dir +
                                            "/run.top.txt' --x-bins 7 --out '" + dir + "/b'");
  ASSERT_EQ(b.status, 0) << b.err;
  const auto jb = nlohmann::json::parse(slurp_file(dir + "/b/summary.json"));
  EXPECT_EQ(jb["conditional"]["bins"].size(), 7u);
  EXPECT_EQ(jb["conditional"]["matched_samples"], 10000);
  EXPECT_TRUE(is_png(dir + "/b/conditional.png"));
  EXPECT_TRUE(is_png(dir + "/b/waiting_times.png"));
}

// The two series of `all --top A --energy B` must be of one run (T, seed, engine ... agree
// where both give them); `all PREFIX` with a .txt and an .h5 of different runs under the
// prefix (a stale .txt beside a newer .h5) is refused, not resolved by preferring the .txt.
TEST(Cli, AllRefusesSeriesOfDifferentRuns)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/a", 2.0, 1, 4000);
  write_run(dir + "/b", 5.0, 7, 4000);
  const std::string opts = " --no-plots --bootstrap 0 --segments 2 --out '" + dir + "/out'";
  ToolResult r = run_analyze(dir, "all --top '" + dir + "/a.top.txt' --energy '" + dir +
                                      "/b.energy.txt'" + opts);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_contains(r.err, {dir + "/a.top.txt and " + dir + "/b.energy.txt",
                          "not the two series of one run", "T is '2' in the first, '5'"});
  expect_no_output(dir + "/out");
  // the same run in both formats is one run; a stale text series beside it is not
  const Series top = sandpile::read_series(dir + "/a.top.txt");
  write_series_hdf5(dir + "/a.top.h5", top);
  r = run_analyze(dir, "all '" + dir + "/a'" + opts);
  EXPECT_EQ(r.status, 0) << r.err;
  fs::remove_all(dir + "/out");
  write_series_hdf5(dir + "/a.top.h5", sandpile::read_series(dir + "/b.top.txt"));
  r = run_analyze(dir, "all '" + dir + "/a'" + opts);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_contains(r.err, {dir + "/a.top.txt and " + dir + "/a.top.h5", "series of different runs",
                          "give --top and --energy"});
  expect_no_output(dir + "/out");
}

// The series a stopped run left (marked "# incomplete: ...") are analysed with a warning.
TEST(Cli, ASeriesMarkedIncompleteIsAnalysedWithAWarning)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 3, 4000);
  for (const char *kind : {"top", "energy"}) {
    Series s = sandpile::read_series(dir + "/run." + kind + ".txt");
    s.parameters.emplace_back("incomplete", "stopped by SIGTERM at t = 3999");
    write_series_text(dir + "/run.partial." + kind + ".txt", s);
  }
  const ToolResult r = run_analyze(
      dir, "all '" + dir + "/run.partial' --no-plots --bootstrap 0 --out '" + dir + "/out'");
  EXPECT_EQ(r.status, 0) << r.err;
  expect_contains(r.err, {"warning: " + dir + "/run.partial.top.txt is marked incomplete",
                          "(stopped by SIGTERM at t = 3999)", "run.partial.energy.txt"});
  const ToolResult whole =
      run_analyze(dir, "all '" + dir + "/run' --no-plots --bootstrap 0 --out '" + dir + "/out2'");
  EXPECT_EQ(whole.err.find("incomplete"), std::string::npos) << whole.err;
}

TEST(Cli, BootstrapSetsAndSeedAreOptions)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 5, 10000);
  const std::string energy = "switching '" + dir + "/run.energy.txt' --no-plots ";
  const auto summary = [&](const std::string &args, const std::string &out) {
    const ToolResult r = run_analyze(dir, energy + args + " --out '" + dir + "/" + out + "'");
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(slurp_file(dir + "/" + out + "/summary.json")).at("switching");
  };
  const auto off = summary("--bootstrap 0", "off");
  EXPECT_TRUE(off.at("D_mle_ks_p_value").is_null());
  EXPECT_EQ(off.at("D_mle_bootstrap_sets"), 0);
  EXPECT_TRUE(off.at("lr_exponential_R").is_number()); // the likelihood ratios need no sets
  const auto a = summary("--bootstrap 40 --bootstrap-seed 7", "a");
  const auto b = summary("--bootstrap 40 --bootstrap-seed 7", "b");
  EXPECT_EQ(a.at("D_mle_bootstrap_sets"), 40);
  EXPECT_EQ(a.at("D_mle_bootstrap_seed"), 7);
  EXPECT_EQ(a.at("D_mle_ks_p_value"), b.at("D_mle_ks_p_value")); // same seed, same p
  const std::string h5dump = "h5dump -d /switching/bootstrap_ks_distance -H '" + dir +
                             "/a/analysis.h5' | grep -q 'SIMPLE { ( 40 )'";
  EXPECT_EQ(std::system(h5dump.c_str()), 0);
}

TEST(Cli, SkipDropsTheTransientOfEverySeries)
{
  // A run recorded with a 1000 t.u. transient (1000 top rows, 10000 energy rows). `all --skip
  // 1000` must give exactly the summary of the same files with those rows deleted: one row
  // more or less would change N = rows / M or start the segments on a transient sample.
  const std::string dir = fresh_dir();
  write_run_with_transient(dir + "/run", 1000.0, 21, 10000);
  const Series top = sandpile::read_series(dir + "/run.top.txt");
  const Series energy = sandpile::read_series(dir + "/run.energy.txt");
  write_series_text(dir + "/cut.top.txt", without_first_rows(top, 1000));
  write_series_text(dir + "/cut.energy.txt", without_first_rows(energy, 10000));
  const ToolResult s =
      run_analyze(dir, "all '" + dir + "/run' --skip 1000 --no-plots --out '" + dir + "/s'");
  ASSERT_EQ(s.status, 0) << s.err;
  const ToolResult c = run_analyze(dir, "all '" + dir + "/cut' --no-plots --out '" + dir + "/c'");
  ASSERT_EQ(c.status, 0) << c.err;
  const ToolResult n = run_analyze(dir, "all '" + dir + "/run' --no-plots --out '" + dir + "/n'");
  ASSERT_EQ(n.status, 0) << n.err;
  auto js = nlohmann::json::parse(slurp_file(dir + "/s/summary.json"));
  auto jc = nlohmann::json::parse(slurp_file(dir + "/c/summary.json"));
  const auto jn = nlohmann::json::parse(slurp_file(dir + "/n/summary.json"));
  EXPECT_EQ(js["inputs"]["skip"], 1000.0);
  EXPECT_EQ(js["inputs"]["skipped_samples"]["top"], 1000);
  EXPECT_EQ(js["inputs"]["skipped_samples"]["energy"], 10000);
  EXPECT_EQ(js["spectrum"]["x_top"]["samples_per_segment"], 1000);
  EXPECT_EQ(js["spectrum"]["K_l"]["samples_per_segment"], 10000);
  // Everything but the input record is identical to the analysis of the cut files...
  for (auto *j : {&js, &jc}) {
    j->erase("inputs");
    j->erase("sandpile_analyze_commit");
  }
  EXPECT_EQ(js.dump(), jc.dump());
  // ...and differs from the analysis with the transient.
  EXPECT_NE(js["spectrum"]["x_top"]["alpha"], jn["spectrum"]["x_top"]["alpha"]);
  EXPECT_NE(js["spectrum"]["K_l"]["alpha"], jn["spectrum"]["K_l"]["alpha"]);
  EXPECT_NE(js["switching"]["fraction_K_minus"], jn["switching"]["fraction_K_minus"]);

  // The same for `switching`, `spectrum` and `sweep`.
  const ToolResult sw =
      run_analyze(dir, "switching '" + dir + "/run.energy.txt' --top '" + dir +
                           "/run.top.txt' --skip 1000 --no-plots --out '" + dir + "/sw'");
  ASSERT_EQ(sw.status, 0) << sw.err;
  auto jsw = nlohmann::json::parse(slurp_file(dir + "/sw/summary.json"));
  EXPECT_EQ(jsw["switching"], jc["switching"]);
  EXPECT_EQ(jsw["conditional"], jc["conditional"]);
  EXPECT_EQ(jsw["inputs"]["skipped_samples"]["energy"], 10000);
  const ToolResult sp = run_analyze(
      dir, "spectrum '" + dir + "/run.top.txt' --skip 1000 --lorentzian --no-plots --out '" + dir +
               "/sp'");
  ASSERT_EQ(sp.status, 0) << sp.err;
  const auto jsp = nlohmann::json::parse(slurp_file(dir + "/sp/summary.json"));
  EXPECT_EQ(jsp["spectrum"]["x_top"], jc["spectrum"]["x_top"]);
  EXPECT_EQ(jsp["inputs"]["skipped_samples"]["series"], 1000);
  const ToolResult sweep = run_analyze(
      dir, "sweep '" + dir + "/run' --by T --skip 1000 --no-plots --out '" + dir + "/sweep'");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const auto jsweep = nlohmann::json::parse(slurp_file(dir + "/sweep/sweep.json"));
  EXPECT_EQ(jsweep["skip"], 1000.0);
  EXPECT_EQ(jsweep["runs"][0]["skipped_samples"], 1000);
  EXPECT_EQ(jsweep["runs"][0]["alpha"], jc["spectrum"]["x_top"]["alpha"]);
}

// avalanches: the events of a made-up energy series with three known pulses, the statistics in
// avalanches.json, the same numbers under `all`; a bad threshold is a usage error.
TEST(Cli, AvalanchesFindKnownPulsesAndAllReportsThem)
{
  const std::string dir = fresh_dir();
  std::string text = "# T: 20\n# H: 20\n# time K_l K_r\n";
  for (int i = 0; i < 2000; ++i) {
    const double t = i * 0.1;
    const bool on = (t >= 50 && t < 54) || (t >= 100 && t < 106) || (t >= 150 && t < 152);
    text += sandpile::format_number(t) + " " + (on ? "0.3" : "0.001") + " 0.002\n";
  }
  write_text(dir + "/run.energy.txt", text);
  const ToolResult a =
      run_analyze(dir, "avalanches '" + dir + "/run.energy.txt' --out '" + dir + "/a'");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto j = nlohmann::json::parse(slurp_file(dir + "/a/avalanches.json"));
  EXPECT_EQ(j["n_avalanches"], 3);
  EXPECT_NEAR(j["T_a"]["mean"].get<double>(), (4.0 + 6.0 + 2.0) / 3, 1e-9);
  EXPECT_NEAR(j["T_c"]["mean"].get<double>(), ((100.0 - 54.0) + (150.0 - 106.0)) / 2, 1e-9);
  EXPECT_EQ(j["threshold_on"], 0.05);
  EXPECT_EQ(j["threshold_off"], 0.025);
  const std::string rows = slurp_file(dir + "/a/avalanches.txt");
  EXPECT_NE(rows.find("\n50 54 4 "), std::string::npos) << rows;
  // a threshold above the pulses: none
  const ToolResult high =
      run_analyze(dir, "avalanches '" + dir + "/run.energy.txt' --avalanche-threshold 1 " +
                           "--out '" + dir + "/high'");
  ASSERT_EQ(high.status, 0) << high.err;
  EXPECT_EQ(nlohmann::json::parse(slurp_file(dir + "/high/avalanches.json"))["n_avalanches"], 0);
  const ToolResult bad =
      run_analyze(dir, "avalanches '" + dir + "/run.energy.txt' --avalanche-threshold -1 --out '" +
                           dir + "/bad'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--avalanche-threshold must be > 0"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad/avalanches.json"));
}

// The defaults --help shows are read from the option declarations, never typed again: each
// must be what an analysis given no options records in its summary.json.
TEST(Cli, HelpDefaultsAreWhatAnAnalysisWithoutOptionsUses)
{
  const std::string dir = fresh_dir();
  const std::string help = run_analyze(dir, "all --help").out;
  const auto shown = [&](const std::string &option) {
    const auto at = help.find("  --" + option + " ");
    EXPECT_NE(at, std::string::npos) << option;
    const auto open = help.find('[', at), close = help.find(']', at);
    EXPECT_LT(open, help.find("\n  --", at + 1)) << option << " shows no default";
    return std::stod(help.substr(open + 1, close - open - 1));
  };
  write_run(dir + "/run", 2.0, 23, 10000);
  ASSERT_EQ(run_analyze(dir, "all " + dir + "/run --no-plots").status, 0);
  const auto s = nlohmann::json::parse(slurp_file(dir + "/run.analysis/summary.json"));
  EXPECT_EQ(shown("segments"), s["spectrum"]["x_top"]["segments"].get<double>());
  EXPECT_EQ(shown("log-bins"),
            s["spectrum"]["x_top"]["log_binned"]["bins_per_decade"].get<double>());
  EXPECT_EQ(shown("median-width"), s["switching"]["median_filter_width"].get<double>());
  EXPECT_EQ(shown("density-bins"), s["switching"]["density_bins_per_decade"].get<double>());
  EXPECT_EQ(shown("bootstrap"), s["switching"]["D_mle_bootstrap_sets"].get<double>());
  EXPECT_EQ(shown("bootstrap-seed"), s["switching"]["D_mle_bootstrap_seed"].get<double>());
  EXPECT_EQ(shown("x-bins"), static_cast<double>(s["conditional"]["bins"].size()));
  EXPECT_EQ(shown("avalanche-threshold"), s["avalanches"]["threshold_on"].get<double>());
  EXPECT_EQ(shown("avalanche-threshold") * shown("avalanche-end-fraction"),
            s["avalanches"]["threshold_off"].get<double>());
  EXPECT_EQ(shown("avalanche-merge-gap"), s["avalanches"]["merge_gap"].get<double>());
  EXPECT_EQ(shown("skip"), s["inputs"]["skip"].get<double>());
  // and every option --help lists is one the command takes
  std::size_t listed = 0;
  for (std::size_t at = help.find("\n  --"); at != std::string::npos;
       at = help.find("\n  --", at + 1)) {
    const std::string option = help.substr(at + 5, help.find_first_of(" \n", at + 5) - at - 5);
    const ToolResult r = run_analyze(dir, "all " + dir + "/nothing --" + option + " 1");
    EXPECT_EQ(r.err.find("unknown option"), std::string::npos) << option << ": " << r.err;
    ++listed;
  }
  EXPECT_GE(listed, 25u);
}
