// The sandpile-analyze executable end to end: a small synthetic run analysed by `all` (JSON
// keys, HDF5 read back by the HDF5 C API and by h5dump, PNG files), `spectrum`, `sweep`,
// `recompute`, and every bad input of the issue (exit status 1, a message naming the file, the
// line and the problem, no output that looks complete).
#include <sandpile/number.hpp>
#include <sandpile/series.hpp>

#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

using sandpile::Series;
using sandpile::test::fresh_dir;
using sandpile::test::write_text;
namespace fs = std::filesystem;

namespace {

struct Result {
  int status = -1;
  std::string out, err;
};

std::string slurp(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

Result run(const std::string &dir, const std::string &args)
{
  const std::string cmd = std::string("'") + SANDPILE_ANALYZE + "' " + args + " > '" + dir +
                          "/stdout.log' 2> '" + dir + "/stderr.log'";
  const int rc = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp(dir + "/stdout.log");
  r.err = slurp(dir + "/stderr.log");
  return r;
}

// A small run: switching modes with Pareto waiting times (D = -2, tau >= 30), K_l / K_r
// exponential noise whose mean depends on the mode, x_top drifting opposite to the active side.
void write_run(const std::string &prefix, double T, std::uint64_t seed, std::size_t n_top = 20000)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::exponential_distribution<double> e(1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  const std::size_t n_energy = 10 * n_top;
  std::vector<int> mode(n_energy);
  int s = 1;
  double next = 30.0 / (1.0 - u(rng));
  for (std::size_t i = 0; i < n_energy; ++i) {
    while (0.1 * static_cast<double>(i) >= next) {
      s = -s;
      next += 30.0 / (1.0 - u(rng));
    }
    mode[i] = s;
  }
  Series energy, top;
  energy.names = {"time", "K_l", "K_r"};
  energy.columns.assign(3, {});
  for (std::size_t i = 0; i < n_energy; ++i) {
    energy.columns[0].push_back(0.1 * static_cast<double>(i));
    energy.columns[1].push_back((mode[i] < 0 ? 1.0 : 0.05) * e(rng));
    energy.columns[2].push_back((mode[i] > 0 ? 1.0 : 0.05) * e(rng));
  }
  top.names = {"time", "x_top", "y_top", "n_pile"};
  top.columns.assign(4, {});
  double x = 0;
  for (std::size_t k = 0; k < n_top; ++k) {
    x += 0.05 * (-2.0 * mode[10 * k] - x) + 0.3 * g(rng);
    top.columns[0].push_back(static_cast<double>(k));
    top.columns[1].push_back(x);
    top.columns[2].push_back(30.0);
    top.columns[3].push_back(1000.0);
  }
  char t[32];
  std::snprintf(t, sizeof t, "%g", T);
  top.parameters = {{"engine", "test"}, {"T", t}, {"H", "20"}, {"seed", std::to_string(seed)}};
  energy.parameters = top.parameters;
  write_series_text(prefix + ".top.txt", top);
  write_series_text(prefix + ".energy.txt", energy);
}

bool is_png(const std::string &path)
{
  const std::string head = slurp(path).substr(0, 8);
  return head == std::string("\x89PNG\r\n\x1a\n", 8);
}

void expect_contains(const std::string &text, const std::vector<std::string> &fragments)
{
  for (const auto &f : fragments)
    EXPECT_NE(text.find(f), std::string::npos) << "'" << text << "' lacks '" << f << "'";
}

// Nothing that looks like finished output: no summary, no series, no hidden temporaries.
void expect_no_output(const std::string &out_dir)
{
  if (!fs::exists(out_dir)) return;
  for (const auto &e : fs::directory_iterator(out_dir))
    ADD_FAILURE() << "left behind: " << e.path();
}

// The series with its first `rows` rows removed (same values, same times).
Series without_first_rows(Series s, std::size_t rows)
{
  for (auto &c : s.columns) c.erase(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(rows));
  return s;
}

// A run recorded with its transient: `transient` time units in which x_top climbs steeply and
// K_l dominates (K = -1 throughout), then the steady run of write_run. Times continue
// uniformly (top every 1, energy every 0.1 time units from 0).
void write_run_with_transient(const std::string &prefix, double transient, std::uint64_t seed,
                              std::size_t n_top)
{
  write_run(prefix + ".steady", 2.0, seed, n_top);
  const Series top = sandpile::read_series(prefix + ".steady.top.txt");
  const Series energy = sandpile::read_series(prefix + ".steady.energy.txt");
  const auto n_top_transient = static_cast<std::size_t>(transient);
  const std::size_t n_energy_transient = 10 * n_top_transient;
  Series t = top, e = energy;
  for (auto &c : t.columns) c.clear();
  for (auto &c : e.columns) c.clear();
  for (std::size_t i = 0; i < n_top_transient + top.rows(); ++i) {
    const bool steady = i >= n_top_transient;
    t.columns[0].push_back(static_cast<double>(i));
    for (std::size_t c = 1; c < t.columns.size(); ++c)
      t.columns[c].push_back(steady ? top.columns[c][i - n_top_transient]
                                    : (c == 1 ? 100.0 + 0.5 * static_cast<double>(i) : 10.0));
  }
  for (std::size_t i = 0; i < n_energy_transient + energy.rows(); ++i) {
    const bool steady = i >= n_energy_transient;
    e.columns[0].push_back(0.1 * static_cast<double>(i));
    e.columns[1].push_back(steady ? energy.columns[1][i - n_energy_transient] : 5.0);
    e.columns[2].push_back(steady ? energy.columns[2][i - n_energy_transient] : 0.01);
  }
  write_series_text(prefix + ".top.txt", t);
  write_series_text(prefix + ".energy.txt", e);
}

} // namespace

TEST(Cli, HelpListsTheCommands)
{
  const std::string dir = fresh_dir();
  const Result r = run(dir, "--help");
  EXPECT_EQ(r.status, 0);
  expect_contains(r.out, {"all PREFIX", "spectrum FILE", "switching FILE", "recompute DUMP",
                          "sweep RUN", "Exit status"});
  const Result a = run(dir, "all --help");
  EXPECT_EQ(a.status, 0);
  expect_contains(a.out, {"--segments", "--median-width", "--no-plots", "summary.json", "--skip",
                          "--bootstrap", "--bootstrap-seed"});
  for (const char *command : {"spectrum", "switching", "sweep"})
    expect_contains(run(dir, std::string(command) + " --help").out, {"--skip TIME"});
  EXPECT_EQ(run(dir, "").status, 2);
  const Result bad = run(dir, "all x --frobnicate 3");
  EXPECT_EQ(bad.status, 2);
  expect_contains(bad.err, {"unknown option --frobnicate"});
  EXPECT_EQ(run(dir, "nonsense").status, 2);
  // help of a command that does not exist: an error naming it, not the general help
  const Result unknown = run(dir, "help nonsense");
  EXPECT_EQ(unknown.status, 2);
  expect_contains(unknown.err, {"unknown command 'nonsense'"});
  EXPECT_EQ(unknown.out, "");
  EXPECT_EQ(run(dir, "help spectrum").status, 0);
}

TEST(Cli, AllWritesJsonHdf5AndPlots)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 1);
  const Result r = run(dir, "all '" + dir + "/run' --out '" + dir + "/out'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/out/summary.json"));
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
  EXPECT_NE(slurp(dir + "/out/.outputs").find("analysis.h5\n"), std::string::npos);
  EXPECT_EQ(slurp(dir + "/out/.outputs").substr(slurp(dir + "/out/.outputs").size() - 13),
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
  const Result r = run(dir, "all '" + dir + "/run' --out '" + dir + "/out'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/out/summary.json"));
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
  const Result a = run(dir, "switching '" + dir +
                                "/run.energy.txt' --median-width 30 --no-plots "
                                "--out '" +
                                dir + "/a'");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto ja = nlohmann::json::parse(slurp(dir + "/a/summary.json"));
  EXPECT_EQ(ja["switching"]["median_filter_width"], 30.0);
  EXPECT_EQ(ja["switching"]["median_filter_samples"], 300);
  EXPECT_TRUE(ja["conditional"].is_null());
  EXPECT_FALSE(ja["spectrum"].contains("x_top"));
  EXPECT_TRUE(ja["spectrum"].contains("K_filtered"));
  EXPECT_FALSE(ja["inputs"]["skipped_samples"].contains("top"));
  const Result b = run(dir, "switching '" + dir + "/run.energy.txt' --top '" + dir +
                                "/run.top.txt' --x-bins 7 --out '" + dir + "/b'");
  ASSERT_EQ(b.status, 0) << b.err;
  const auto jb = nlohmann::json::parse(slurp(dir + "/b/summary.json"));
  EXPECT_EQ(jb["conditional"]["bins"].size(), 7u);
  EXPECT_EQ(jb["conditional"]["matched_samples"], 10000);
  EXPECT_TRUE(is_png(dir + "/b/conditional.png"));
  EXPECT_TRUE(is_png(dir + "/b/waiting_times.png"));
}

TEST(Cli, SpectrumOfOneColumnAndHdf5Input)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 2, 10000);
  // The same series through HDF5 gives the same alpha.
  write_series_hdf5(dir + "/run.energy.h5", sandpile::read_series(dir + "/run.energy.txt"));
  const Result a = run(dir, "spectrum '" + dir +
                                "/run.energy.txt' --column K_l --lorentzian "
                                "--no-plots --out '" +
                                dir + "/t'");
  ASSERT_EQ(a.status, 0) << a.err;
  const Result b = run(dir, "spectrum '" + dir +
                                "/run.energy.h5' --column K_l --lorentzian "
                                "--out '" +
                                dir + "/h'");
  ASSERT_EQ(b.status, 0) << b.err;
  const auto ja = nlohmann::json::parse(slurp(dir + "/t/summary.json"));
  const auto jb = nlohmann::json::parse(slurp(dir + "/h/summary.json"));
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
  const Result r = run(dir, "sweep '" + dir + "/a' '" + dir + "/b' '" + dir + "/c.top.txt' '" +
                                dir + "/d' --by T --out '" + dir + "/s'");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/s/sweep.json"));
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
  EXPECT_NE(slurp(dir + "/s/sweep.tsv").find("# T runs alpha_mean"), std::string::npos);
}

// One run per T: the spread over runs is undefined, and says so (null in sweep.json, not 0);
// the segments used are printed (sweep splits each run into --segments M, 10 by default).
TEST(Cli, SweepOfSingleRunsLeavesTheRunSpreadUndefined)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/a", 2.0, 11, 10000);
  const Result r =
      run(dir, "sweep '" + dir + "/a' --by T --segments 4 --no-plots --out '" + dir + "/s'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("SD over runs: undefined (one run)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("M = 4 segments of 2500 time units"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(slurp(dir + "/s/sweep.json"));
  EXPECT_TRUE(j["rows"][0]["alpha_run_sd"].is_null());
}

TEST(Cli, RecomputeFromDumpsWritesSeries)
{
  const std::string dir = fresh_dir();
  std::string dump;
  for (int step = 0; step < 5; ++step)
    dump += "ITEM: TIMESTEP\n" + std::to_string(step * 1000) +
            "\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n-40 40\n-5 50\n-0.5 0.5\n"
            "ITEM: ATOMS id type x y vx vy omegaz radius mass\n"
            "1 1 -0.5 0 0 0 0 0.5 1\n2 1 0.5 0 0 0 0 0.5 1\n"
            "3 2 " +
            std::to_string(0.5 * step) + " 0.9 1 0 0 0.45 0.81\n";
  write_text(dir + "/d.dump", dump);
  const Result r =
      run(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir + "/rc' --param T=2 --param H=20");
  ASSERT_EQ(r.status, 0) << r.err;
  const Series top = sandpile::read_series(dir + "/rc.top.txt");
  const Series en = sandpile::read_series(dir + "/rc.energy.txt");
  EXPECT_EQ(top.column("time"), (std::vector<double>{0, 1, 2, 3, 4}));
  // Disc 3 at x = 0.5 step touches a floor disc while |x - (+-0.5)| < 0.95 (steps 0..2 here:
  // x = 0, 0.5, 1.0 -> distances to the nearer floor disc sqrt(0.25+0.81)=1.03?  No: the
  // nearer floor centre is at |dx| = 0.5, 0, 0.5 -> distances 1.03, 0.9, 1.03: only step 1.
  EXPECT_EQ(top.column("n_pile"), (std::vector<double>{0, 1, 0, 0, 0}));
  EXPECT_EQ(top.column("x_top")[1], 0.5);
  EXPECT_EQ(en.column("K_l"), (std::vector<double>(5, 0.0)));
  EXPECT_EQ(en.column("K_r"), (std::vector<double>(5, 0.0))); // x = 0.5 is inside the strip
  EXPECT_EQ(*top.parameter("T"), "2");
  // the numbers the recomputation records are written as every number is (sandpile/number.hpp):
  // shortest, read back exactly, not std::to_string's six decimals
  EXPECT_EQ(*top.parameter("dt"), "0.001");
  EXPECT_EQ(*top.parameter("strip_half_width"), "1");
  const Result narrow = run(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir +
                                     "/rc2' --strip-half-width 0.25 --dt 2.5e-4");
  ASSERT_EQ(narrow.status, 0) << narrow.err;
  const Series top2 = sandpile::read_series(dir + "/rc2.top.txt");
  EXPECT_EQ(*top2.parameter("strip_half_width"), "0.25");
  EXPECT_EQ(*top2.parameter("dt"), "0.00025");
  // a negative strip width is refused, as snapshot and movie refuse it, and nothing is written
  const Result negative =
      run(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir + "/rc3' --strip-half-width -1");
  EXPECT_EQ(negative.status, 2);
  expect_contains(negative.err, {"--strip-half-width must be >= 0"});
  EXPECT_FALSE(std::filesystem::exists(dir + "/rc3.top.txt"));
}

// recompute --prefix may replace the series an earlier recompute wrote, never an engine's
// series; a frame with an atom id twice (it would count the disc twice in K_l) is refused.
// Both before anything is written.
TEST(Cli, RecomputeRefusesToOverwriteARunsSeriesAndAFrameWithAnAtomTwice)
{
  const std::string dir = fresh_dir();
  const std::string frame =
      "ITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n-40 40\n-5 50\n-0.5 0.5\n"
      "ITEM: ATOMS id type x y vx vy omegaz radius mass\n"
      "1 1 -0.5 0 0 0 0 0.5 1\n2 1 0.5 0 0 0 0 0.5 1\n";
  std::string dump;
  for (int step = 0; step < 3; ++step)
    dump += "ITEM: TIMESTEP\n" + std::to_string(step * 1000) + "\n" + frame + "3 2 " +
            std::to_string(-5.0 + step) + " 0.9 1 0 0 0.45 0.81\n";
  write_text(dir + "/d.dump", dump);
  const std::string engine = "# engine: sandpile-dem\n# time x_top y_top n_pile\n0 1 2 3\n";
  write_text(dir + "/run.top.txt", engine);
  const Result r = run(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir + "/run'");
  EXPECT_EQ(r.status, 2) << r.err;
  expect_contains(r.err, {dir + "/run.top.txt", "not a series recompute wrote", "--prefix"});
  EXPECT_EQ(slurp(dir + "/run.top.txt"), engine);
  EXPECT_FALSE(fs::exists(dir + "/run.energy.txt"));
  // a series recompute wrote is replaced
  ASSERT_EQ(run(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir + "/rc'").status, 0);
  const Result again = run(dir, "recompute '" + dir + "/d.dump' --prefix '" + dir + "/rc'");
  EXPECT_EQ(again.status, 0) << again.err;
  // atom 2 twice in the second frame (lines 22 and 23)
  std::string twice = dump;
  const std::string second = "ITEM: TIMESTEP\n1000\n";
  const auto at = twice.find("\n1 1 -0.5", twice.find(second));
  twice.replace(at, 9, "\n2 1 -0.5");
  write_text(dir + "/twice.dump", twice);
  const Result t = run(dir, "recompute '" + dir + "/twice.dump' --prefix '" + dir + "/tw'");
  EXPECT_EQ(t.status, 1) << t.err;
  expect_contains(
      t.err, {"twice.dump:23:", "atom id 2 appears twice", "timestep 1000", "first on line 22"});
  EXPECT_FALSE(fs::exists(dir + "/tw.top.txt"));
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
  Result r =
      run(dir, "all --top '" + dir + "/a.top.txt' --energy '" + dir + "/b.energy.txt'" + opts);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_contains(r.err, {dir + "/a.top.txt and " + dir + "/b.energy.txt",
                          "not the two series of one run", "T is '2' in the first, '5'"});
  expect_no_output(dir + "/out");
  // the same run in both formats is one run; a stale text series beside it is not
  const Series top = sandpile::read_series(dir + "/a.top.txt");
  write_series_hdf5(dir + "/a.top.h5", top);
  r = run(dir, "all '" + dir + "/a'" + opts);
  EXPECT_EQ(r.status, 0) << r.err;
  fs::remove_all(dir + "/out");
  write_series_hdf5(dir + "/a.top.h5", sandpile::read_series(dir + "/b.top.txt"));
  r = run(dir, "all '" + dir + "/a'" + opts);
  EXPECT_EQ(r.status, 1) << r.err;
  expect_contains(r.err, {dir + "/a.top.txt and " + dir + "/a.top.h5", "series of different runs",
                          "give --top and --energy"});
  expect_no_output(dir + "/out");
}

// An end of the fit range of 0 or below is refused, not replaced by the default range.
TEST(Cli, FitRangeEndsOfZeroOrBelowAreRefused)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 3, 4000);
  for (const char *option : {"--fmin 0", "--fmax -0.1", "--lorentz-fmin 0", "--lorentz-fmax -1"}) {
    SCOPED_TRACE(option);
    const Result r = run(dir, "spectrum '" + dir + "/run.top.txt' --no-plots " + option +
                                  " --out '" + dir + "/out'");
    EXPECT_EQ(r.status, 2) << r.err;
    expect_contains(r.err, {"must be > 0", "leave it out for the default"});
    EXPECT_FALSE(fs::exists(dir + "/out"));
  }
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
  const Result r =
      run(dir, "all '" + dir + "/run.partial' --no-plots --bootstrap 0 --out '" + dir + "/out'");
  EXPECT_EQ(r.status, 0) << r.err;
  expect_contains(r.err, {"warning: " + dir + "/run.partial.top.txt is marked incomplete",
                          "(stopped by SIGTERM at t = 3999)", "run.partial.energy.txt"});
  const Result whole =
      run(dir, "all '" + dir + "/run' --no-plots --bootstrap 0 --out '" + dir + "/out2'");
  EXPECT_EQ(whole.err.find("incomplete"), std::string::npos) << whole.err;
}

TEST(Cli, BootstrapSetsAndSeedAreOptions)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 5, 10000);
  const std::string energy = "switching '" + dir + "/run.energy.txt' --no-plots ";
  const auto summary = [&](const std::string &args, const std::string &out) {
    const Result r = run(dir, energy + args + " --out '" + dir + "/" + out + "'");
    EXPECT_EQ(r.status, 0) << r.err;
    return nlohmann::json::parse(slurp(dir + "/" + out + "/summary.json")).at("switching");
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
  const Result s = run(dir, "all '" + dir + "/run' --skip 1000 --no-plots --out '" + dir + "/s'");
  ASSERT_EQ(s.status, 0) << s.err;
  const Result c = run(dir, "all '" + dir + "/cut' --no-plots --out '" + dir + "/c'");
  ASSERT_EQ(c.status, 0) << c.err;
  const Result n = run(dir, "all '" + dir + "/run' --no-plots --out '" + dir + "/n'");
  ASSERT_EQ(n.status, 0) << n.err;
  auto js = nlohmann::json::parse(slurp(dir + "/s/summary.json"));
  auto jc = nlohmann::json::parse(slurp(dir + "/c/summary.json"));
  const auto jn = nlohmann::json::parse(slurp(dir + "/n/summary.json"));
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
  const Result sw = run(dir, "switching '" + dir + "/run.energy.txt' --top '" + dir +
                                 "/run.top.txt' --skip 1000 --no-plots --out '" + dir + "/sw'");
  ASSERT_EQ(sw.status, 0) << sw.err;
  auto jsw = nlohmann::json::parse(slurp(dir + "/sw/summary.json"));
  EXPECT_EQ(jsw["switching"], jc["switching"]);
  EXPECT_EQ(jsw["conditional"], jc["conditional"]);
  EXPECT_EQ(jsw["inputs"]["skipped_samples"]["energy"], 10000);
  const Result sp =
      run(dir, "spectrum '" + dir + "/run.top.txt' --skip 1000 --lorentzian --no-plots --out '" +
                   dir + "/sp'");
  ASSERT_EQ(sp.status, 0) << sp.err;
  const auto jsp = nlohmann::json::parse(slurp(dir + "/sp/summary.json"));
  EXPECT_EQ(jsp["spectrum"]["x_top"], jc["spectrum"]["x_top"]);
  EXPECT_EQ(jsp["inputs"]["skipped_samples"]["series"], 1000);
  const Result sweep =
      run(dir, "sweep '" + dir + "/run' --by T --skip 1000 --no-plots --out '" + dir + "/sweep'");
  ASSERT_EQ(sweep.status, 0) << sweep.err;
  const auto jsweep = nlohmann::json::parse(slurp(dir + "/sweep/sweep.json"));
  EXPECT_EQ(jsweep["skip"], 1000.0);
  EXPECT_EQ(jsweep["runs"][0]["skipped_samples"], 1000);
  EXPECT_EQ(jsweep["runs"][0]["alpha"], jc["spectrum"]["x_top"]["alpha"]);
}

TEST(Cli, BadGoodnessOfFitAndSkipOptions)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 6, 3000);
  struct Case {
    std::string args;
    int status;
    std::vector<std::string> message;
  };
  const std::vector<Case> cases = {
      {"--skip -5", 2, {"--skip must be >= 0", "-5"}},
      {"--skip soon", 2, {"--skip", "'soon' is not a number"}},
      {"--bootstrap -1", 2, {"--bootstrap", "not a non-negative integer"}},
      {"--bootstrap-seed x", 2, {"--bootstrap-seed", "not a non-negative integer"}},
      {"--skip 1e9", 1, {"run.top.txt", "leaves 0 of 3000 samples"}},
  };
  for (const auto &c : cases) {
    SCOPED_TRACE(c.args);
    const std::string out = dir + "/out";
    const Result r = run(dir, "all '" + dir + "/run' " + c.args + " --out '" + out + "'");
    EXPECT_EQ(r.status, c.status);
    expect_contains(r.err, c.message);
    expect_no_output(out);
  }
}

TEST(Cli, BadInputsFailCleanly)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/good", 2.0, 3, 10000);
  const std::string good_energy = dir + "/good.energy.txt";
  const std::string header = "# T: 2\n# time x_top y_top n_pile\n";
  struct Case {
    std::string name, top_text, extra_args;
    std::vector<std::string> message;
  };
  std::string rows;
  for (int i = 0; i < 3000; ++i) rows += std::to_string(i) + " 0.5 1 10\n";
  const std::vector<Case> cases = {
      {"missing_column",
       "# T: 2\n# time y_top n_pile\n0 1 10\n1 1 10\n",
       "",
       {"missing_column.top.txt", "missing column 'x_top'"}},
      {"ragged", header + "0 1 1 10\n1 1 1\n", "", {"ragged.top.txt:4:", "expected 4 fields"}},
      {"non_numeric",
       header + "0 1 1 10\n1 x1 1 10\n",
       "",
       {"non_numeric.top.txt:4:", "'x1'", "not a number"}},
      {"nan", header + "0 1 1 10\n1 nan 1 10\n", "", {"nan.top.txt:4:", "not finite"}},
      {"inf", header + "0 1 1 10\n1 -inf 1 10\n", "", {"inf.top.txt:4:", "not finite"}},
      {"non_uniform",
       header + "0 1 1 10\n1 1 1 10\n2 1 1 10\n4 1 1 10\n5 1 1 10\n",
       "",
       {"non_uniform.top.txt:6:", "non-uniform sampling"}},
      {"too_short",
       header + rows,
       "--segment-samples 1000",
       {"too_short.top.txt", "3000 samples, but 10 segments of 1000 samples need 10000"}},
      {"empty", "", "", {"empty.top.txt", "empty file"}},
  };
  for (const auto &c : cases) {
    SCOPED_TRACE(c.name);
    const std::string top = dir + "/" + c.name + ".top.txt";
    write_text(top, c.top_text);
    const std::string out = dir + "/out_" + c.name;
    const Result r = run(dir, "all --top '" + top + "' --energy '" + good_energy + "' --out '" +
                                  out + "' " + c.extra_args);
    EXPECT_EQ(r.status, 1);
    expect_contains(r.err, c.message);
    expect_no_output(out);
  }
  {
    const Result r = run(dir, "all '" + dir + "/no_such_run' --out '" + dir + "/out_none'");
    EXPECT_EQ(r.status, 1);
    expect_contains(r.err, {"no_such_run.top.txt", "does not exist"});
    EXPECT_FALSE(fs::exists(dir + "/out_none"));
    const Result s = run(dir, "spectrum '" + dir + "/missing.txt' --out '" + dir + "/out_m'");
    EXPECT_EQ(s.status, 1);
    expect_contains(s.err, {"missing.txt", "cannot open"});
  }
  {
    // A truncated dump: recompute fails naming file and line and writes no series.
    write_text(dir + "/t.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS "
                                "pp pp pp\n-1 1\n-1 1\n-1 1\nITEM: ATOMS id type x y vx vy "
                                "omegaz radius mass\n1 1 0 0 0 0 0 0.5 1\n");
    const Result r = run(dir, "recompute '" + dir + "/t.dump' --prefix '" + dir + "/t'");
    EXPECT_EQ(r.status, 1);
    expect_contains(r.err, {"t.dump:10:", "truncated", "1 of 3"});
    EXPECT_FALSE(fs::exists(dir + "/t.top.txt"));
    EXPECT_FALSE(fs::exists(dir + "/t.energy.txt"));
  }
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
  const Result a = run(dir, "avalanches '" + dir + "/run.energy.txt' --out '" + dir + "/a'");
  ASSERT_EQ(a.status, 0) << a.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/a/avalanches.json"));
  EXPECT_EQ(j["n_avalanches"], 3);
  EXPECT_NEAR(j["T_a"]["mean"].get<double>(), (4.0 + 6.0 + 2.0) / 3, 1e-9);
  EXPECT_NEAR(j["T_c"]["mean"].get<double>(), ((100.0 - 54.0) + (150.0 - 106.0)) / 2, 1e-9);
  EXPECT_EQ(j["threshold_on"], 0.05);
  EXPECT_EQ(j["threshold_off"], 0.025);
  const std::string rows = slurp(dir + "/a/avalanches.txt");
  EXPECT_NE(rows.find("\n50 54 4 "), std::string::npos) << rows;
  // a threshold above the pulses: none
  const Result high = run(dir, "avalanches '" + dir + "/run.energy.txt' --avalanche-threshold 1 " +
                                   "--out '" + dir + "/high'");
  ASSERT_EQ(high.status, 0) << high.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(dir + "/high/avalanches.json"))["n_avalanches"], 0);
  const Result bad =
      run(dir, "avalanches '" + dir + "/run.energy.txt' --avalanche-threshold -1 --out '" + dir +
                   "/bad'");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--avalanche-threshold must be > 0"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/bad/avalanches.json"));
}

// spectrum refuses a series whose T is not > 0, as all does (it used to fit up to Nyquist).
TEST(Cli, SpectrumRefusesANonPositiveFeedInterval)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 5, 2000);
  for (const char *T : {"0", "-5"}) {
    std::string text = slurp(dir + "/run.top.txt");
    const auto at = text.find("# T: 2\n");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 7, std::string("# T: ") + T + "\n");
    write_text(dir + "/bad.top.txt", text);
    const Result r =
        run(dir, "spectrum '" + dir + "/bad.top.txt' --no-plots --out '" + dir + "/s" + T + "'");
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.err.find("bad.top.txt: feed interval T must be > 0, got " + std::string(T)),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(dir + "/s" + std::string(T) + "/summary.json"));
  }
}

// `archive` then `all` on the archive: K(t) is kept exact, so every switching number equals the
// text run's; x_top is float32 (relative 6e-8) and K_l, K_r carry 1.2e-4, so their alphas move
// by far less than their standard errors (bounds below: 1e-6 and 1e-3 relative).
TEST(Cli, AnArchiveAnalysesLikeTheRunItKeeps)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 21, 10000);
  const Result a = run(dir, "archive " + dir + "/run --out " + dir + "/kept/run");
  ASSERT_EQ(a.status, 0) << a.err;
  expect_contains(a.out,
                  {"run.top.h5", "run.energy.h5", "K_l float32 12 bits", "largest relative error"});
  ASSERT_EQ(run(dir, "all " + dir + "/run --segments 4 --no-plots --out " + dir + "/full").status,
            0);
  const Result k =
      run(dir, "all " + dir + "/kept/run --segments 4 --no-plots --out " + dir + "/kept/an");
  ASSERT_EQ(k.status, 0) << k.err;
  const auto full = nlohmann::json::parse(slurp(dir + "/full/summary.json"));
  const auto kept = nlohmann::json::parse(slurp(dir + "/kept/an/summary.json"));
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
  EXPECT_EQ(run(dir, "help").out.find("archive PREFIX") != std::string::npos, true);
}

// A switching archive keeps K(t) alone: `all` on it gives the full run's switching statistics,
// K spectra and P(K = -1 | x_top) exactly, no K_l, K_r spectra and no avalanches, and the
// avalanche command says what is missing.
TEST(Cli, ASwitchingArchiveKeepsEveryNumberOfKAndSaysWhatItCannotGive)
{
  const std::string dir = fresh_dir();
  write_run(dir + "/run", 2.0, 23, 10000);
  const Result a = run(dir, "archive " + dir + "/run --out " + dir + "/k/run --energy-columns K");
  ASSERT_EQ(a.status, 0) << a.err;
  expect_contains(a.out, {"K int8 (exact: K(t)", "K_l and K_r not kept"});
  const Result e = run(dir, "archive " + dir + "/run --out " + dir + "/e/run");
  ASSERT_EQ(e.status, 0) << e.err;
  // K(t) is a small part of the energies' archive
  EXPECT_LT(fs::file_size(dir + "/k/run.energy.h5") * 10, fs::file_size(dir + "/e/run.energy.h5"));
  const Series back = sandpile::read_series(dir + "/k/run.energy.h5");
  EXPECT_EQ(back.names, (std::vector<std::string>{"time", "K"}));
  const Series raw = sandpile::read_series(dir + "/run.energy.txt");
  for (std::size_t i = 0; i < raw.rows(); ++i)
    ASSERT_EQ(back.columns[1][i], raw.columns[1][i] < raw.columns[2][i] ? 1.0 : -1.0) << i;
  ASSERT_EQ(run(dir, "all " + dir + "/run --segments 4 --no-plots --out " + dir + "/full").status,
            0);
  const Result k = run(dir, "all " + dir + "/k/run --segments 4 --no-plots --out " + dir + "/k/an");
  ASSERT_EQ(k.status, 0) << k.err;
  const auto full = nlohmann::json::parse(slurp(dir + "/full/summary.json"));
  const auto kept = nlohmann::json::parse(slurp(dir + "/k/an/summary.json"));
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
  const Result av = run(dir, "avalanches " + dir + "/k/run.energy.h5 --out " + dir + "/k/av");
  EXPECT_EQ(av.status, 1);
  expect_contains(av.err, {"run.energy.h5", "K_l"});
  const Result bad =
      run(dir, "archive " + dir + "/run --out " + dir + "/b/run --energy-columns K_l");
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
  const Result a = run(dir, "archive " + dir + "/run --out " + dir + "/kept/run");
  EXPECT_EQ(a.status, 1);
  expect_contains(a.err, {"run.energy.h5", "K_l", "row 77", "float32"});
  expect_no_output(dir + "/kept");
  const Result bits =
      run(dir, "archive " + dir + "/run --out " + dir + "/kept/run --energy-bits 30");
  EXPECT_EQ(bits.status, 2);
  expect_contains(bits.err, {"--energy-bits must be 1 to 23"});
  for (const char *floor : {"3", "-127", "-17.5", "tiny"}) {
    const Result f =
        run(dir, "archive " + dir + "/run --out " + dir + "/kept/run --energy-floor=" + floor);
    EXPECT_EQ(f.status, 2) << floor;
    expect_contains(f.err, {"--energy-floor", floor});
    expect_no_output(dir + "/kept");
  }
  const Result no_out = run(dir, "archive " + dir + "/run");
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
  const Result a = run(dir, "archive " + dir + "/run --out " + dir + "/kept/run");
  ASSERT_EQ(a.status, 0) << a.err;
  for (const char *kind : {"top", "energy"}) {
    EXPECT_EQ(slurp(dir + "/kept/run." + kind + ".h5.staged.h5"),
              "another archive's staging file\n")
        << kind;
    EXPECT_EQ(sandpile::read_series(dir + "/run." + kind + ".txt").rows(),
              sandpile::read_series(dir + "/kept/run." + kind + ".h5").rows());
  }
  for (const auto &e : fs::directory_iterator(dir + "/kept")) // its own staging files gone
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
}

// The defaults --help shows are read from the option declarations, never typed again: each
// must be what an analysis given no options records in its summary.json.
TEST(Cli, HelpDefaultsAreWhatAnAnalysisWithoutOptionsUses)
{
  const std::string dir = fresh_dir();
  const std::string help = run(dir, "all --help").out;
  const auto shown = [&](const std::string &option) {
    const auto at = help.find("  --" + option + " ");
    EXPECT_NE(at, std::string::npos) << option;
    const auto open = help.find('[', at), close = help.find(']', at);
    EXPECT_LT(open, help.find("\n  --", at + 1)) << option << " shows no default";
    return std::stod(help.substr(open + 1, close - open - 1));
  };
  write_run(dir + "/run", 2.0, 23, 10000);
  ASSERT_EQ(run(dir, "all " + dir + "/run --no-plots").status, 0);
  const auto s = nlohmann::json::parse(slurp(dir + "/run.analysis/summary.json"));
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
    const Result r = run(dir, "all " + dir + "/nothing --" + option + " 1");
    EXPECT_EQ(r.err.find("unknown option"), std::string::npos) << option << ": " << r.err;
    ++listed;
  }
  EXPECT_GE(listed, 25u);
}
