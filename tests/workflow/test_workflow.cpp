// The sweep workflow end to end: workflow.TinyCampaignRuns (run_tiny.sh, a ctest fixture)
// ran workflow/tiny.yaml from scratch in SANDPILE_TEST_DIR; these tests check what it wrote
// and how Snakemake sees the result afterwards.

#include <sandpile/series.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path dir = SANDPILE_TEST_DIR;
const std::string dem_point = "dem_truncate_continuous/T2_H20_s1_M2";
const std::string lammps_point = "lammps_truncate_classes/T2_H20_s1_M2";

std::string slurp(const fs::path &p)
{
  std::ifstream in(p);
  if (!in) throw std::runtime_error(p.string() + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json summary(const std::string &point)
{
  return nlohmann::json::parse(slurp(dir / "results" / point / "summary.json"));
}

// stdout and stderr of a shell command, and its exit status
std::pair<int, std::string> run(const std::string &command)
{
  std::string out;
  FILE *p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) throw std::runtime_error("popen failed: " + command);
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int status = ::pclose(p);
  return {status, out};
}

std::string snakemake_dry_run(const std::string &configfile, const fs::path &workdir)
{
  const std::string cmd = std::string("cd ") + SANDPILE_TEST_REPO + " && " +
                          SANDPILE_TEST_SNAKEMAKE + " -n --configfile " + configfile +
                          " --directory " + workdir.string() +
                          " --config build=" + SANDPILE_TEST_BUILD;
  auto [status, out] = run(cmd);
  EXPECT_EQ(status, 0) << out;
  return out;
}

} // namespace

TEST(TinyCampaign, BothPointsHaveASummaryNamingTheirEngineAndCommit)
{
  for (const auto &[point, engine] :
       {std::pair{dem_point, "sandpile-dem"}, std::pair{lammps_point, "lammps+sandpile-plugin"}}) {
    SCOPED_TRACE(point);
    const auto s = summary(point);
    EXPECT_EQ(s["parameters"]["engine"], engine);
    const std::string commit = s["parameters"]["engine_commit"];
    // a 40-digit hash, "-dirty" when built from a modified tree
    ASSERT_GE(commit.size(), 40U) << commit;
    EXPECT_EQ(commit.substr(0, 40).find_first_not_of("0123456789abcdef"), std::string::npos)
        << commit;
    EXPECT_EQ(s["T"], 2.0);
    EXPECT_EQ(s["H"], 20.0);
    if (engine == std::string("sandpile-dem")) { // tiny.yaml's rebuild_rule, not the default
      EXPECT_EQ(s["parameters"]["rebuild_rule"], "global");
    }
    EXPECT_EQ(s["spectrum"]["x_top"]["segments"], 2);
    EXPECT_TRUE(s["spectrum"]["x_top"]["alpha"].is_number());
  }
}

TEST(TinyCampaign, LammpsChunksJoinToTheSampleCountOfOneUninterruptedRun)
{
  // The LAMMPS point ran as two chunks (lammps_chunk 200 of 300 recorded time units), each
  // repeating the split-time sample; the joined series must hold exactly as many samples
  // as the DEM's single run of the same protocol.
  const auto d = summary(dem_point)["spectrum"];
  const auto l = summary(lammps_point)["spectrum"];
  EXPECT_EQ(l["x_top"]["samples_used"], d["x_top"]["samples_used"]);
  EXPECT_EQ(l["K_l"]["samples_used"], d["K_l"]["samples_used"]);
  EXPECT_EQ(d["x_top"]["samples_used"], 300); // 2 segments of 150 time units, 1 per unit
}

TEST(TinyCampaign, FigureTablesHoldTheSpectrumAndTheTopSeries)
{
  for (const auto &point : {dem_point, lammps_point}) {
    SCOPED_TRACE(point);
    const auto s = summary(point);
    const int n = s["spectrum"]["x_top"]["samples_per_segment"];
    const sandpile::Series spec =
        sandpile::read_series((dir / "results" / point / "spectrum_x_top.tsv").string());
    ASSERT_EQ(spec.names, (std::vector<std::string>{"f", "S"}));
    ASSERT_EQ(spec.rows(), static_cast<std::size_t>(n / 2)); // f_j, j = 1..N/2
    const std::vector<double> &f = spec.column("f");
    const double ts = s["spectrum"]["x_top"]["segment_length"];
    EXPECT_NEAR(f.front(), 1.0 / ts, 1e-9);
    EXPECT_NEAR(f.back(), 0.5, 1e-9); // Nyquist of 1 sample per time unit
    for (double S : spec.column("S")) EXPECT_GE(S, 0.0);
    const sandpile::Series top =
        sandpile::read_series((dir / "results" / point / "xtop_excerpt.tsv").string());
    ASSERT_EQ(top.names, (std::vector<std::string>{"time", "x_top"}));
    const std::vector<double> &time = top.column("time");
    for (std::size_t k = 1; k < time.size(); ++k) EXPECT_GT(time[k], time[k - 1]);
  }
}

TEST(TinyCampaign, TablesAndReportCoverBothPoints)
{
  const std::string report = slurp(dir / "reproduction.md");
  EXPECT_NE(report.find(dem_point), std::string::npos);
  EXPECT_NE(report.find(lammps_point), std::string::npos);
  EXPECT_NE(report.find("2 of 2 points of the campaign are analysed"), std::string::npos);
  EXPECT_NE(report.find("## The paper's claims beside ours"), std::string::npos);
  for (const char *t : {"alpha_T.tsv", "alpha_H.tsv"})
    EXPECT_TRUE(fs::exists(dir / "results" / "tables" / t)) << t;
}

TEST(TinyCampaign, ReportPartsCarryTheAnalysisFitsWithTheErrorRule)
{
  // report.py's "shape of S(f)" table prints the analysis tool's fits over the parts of the
  // range (summary.json's long_times, ..., and the whole range), each with the error rule of
  // alpha: the SD of the single-segment fits over sqrt(M), not a least-squares error.
  const std::string report = slurp(dir / "reproduction.md");
  const auto row = report.find("| `" + dem_point + "` | ", report.find("## The shape of S(f)"));
  ASSERT_NE(row, std::string::npos) << report;
  const std::string line = report.substr(row, report.find('\n', row) - row);
  // | point | 5/T_s..0.01 | 0.01..0.05 | 0.05..1/(2T) | whole range | ...
  std::vector<std::string> cells;
  std::istringstream in(line);
  for (std::string cell; std::getline(in, cell, '|');) cells.push_back(cell);
  ASSERT_GT(cells.size(), 5U) << line;
  const auto x = summary(dem_point)["spectrum"]["x_top"];
  const double M = x["segments"];
  const auto check = [&](const std::string &cell, const nlohmann::json &fit) {
    if (fit.is_null()) { // a part without 3 frequencies (T_s = 150: none below 0.01)
      EXPECT_NE(cell.find("n/a"), std::string::npos) << line;
      return;
    }
    const auto pm = cell.find("±");
    ASSERT_NE(pm, std::string::npos) << cell;
    EXPECT_NEAR(std::stod(cell), fit["alpha"].get<double>(), 1.5e-3) << line;
    EXPECT_NEAR(std::stod(cell.substr(pm + std::string("±").size())),
                fit["alpha_segment_sd"].get<double>() / std::sqrt(M), 1.5e-3)
        << line;
  };
  check(cells[2], x["long_times"]);
  check(cells[4], x["short_times"]);
  check(cells[5], x);
  EXPECT_FALSE(x["short_times"].is_null()) << line; // 0.05..0.25 holds 30 frequencies
}

TEST(TinyCampaign, NothingRerunsOnceTheRawSeriesAreGone)
{
  // The raw series are temporary outputs, removed once analysed (as on a fresh clone that
  // holds only results/): Snakemake must not rerun the campaign to rebuild them.
  EXPECT_FALSE(fs::exists(dir / "runs" / dem_point / "run.top.txt"));
  EXPECT_FALSE(fs::exists(dir / "runs" / lammps_point / "run.top.txt"));
  const auto out = snakemake_dry_run("workflow/tiny.yaml", dir);
  EXPECT_NE(out.find("Nothing to be done"), std::string::npos) << out;
}

TEST(TinyCampaign, NoCarriedCopyOutlivesItsRun)
{
  // The pile and the DEM point each kept a carried copy while they ran (checkpoints every 100
  // time units); both are removed once the pile is saved and the point archived.
  ASSERT_TRUE(fs::exists(dir / "results/dem_truncate_continuous/pile.ckpt"));
  std::vector<std::string> left;
  if (fs::exists(dir / "carry"))
    for (const auto &e : fs::recursive_directory_iterator(dir / "carry"))
      if (e.is_regular_file()) left.push_back(e.path().string());
  EXPECT_TRUE(left.empty()) << left.front();
  EXPECT_NE(slurp(dir / "runs/dem_truncate_continuous/grow.log").find("steps in"),
            std::string::npos);
}

namespace {
// A copy of the campaign's directory as a fresh clone holds it: no runs/ (series, piles,
// checkpoints) and no Snakemake state, every file with one modification time (a checkout
// writes them within moments, in no order that follows the workflow's).
fs::path fresh_copy(const std::string &name)
{
  const fs::path to = dir.parent_path() / name;
  fs::remove_all(to);
  fs::create_directories(to);
  for (const auto &entry : fs::directory_iterator(dir)) {
    const std::string base = entry.path().filename().string();
    if (base == "runs" || base == ".snakemake" || base == "carry") continue;
    fs::copy(entry.path(), to / base, fs::copy_options::recursive);
  }
  const auto now = fs::file_time_type::clock::now();
  for (const auto &entry : fs::recursive_directory_iterator(to))
    fs::last_write_time(entry.path(), now);
  return to;
}
} // namespace

TEST(TinyCampaign, NothingRerunsOnAFreshCloneWithoutRunsOrCarry)
{
  // Without runs/ (series, checkpoints, logs): the piles are in results/ beside the points'
  // archives, so Snakemake finds nothing to redo.
  const fs::path fresh = fresh_copy("tiny-fresh-clone");
  // a clone checks each setup's pile out after its points (git writes paths in order): newer
  const auto later = fs::file_time_type::clock::now() + std::chrono::seconds(60);
  int piles = 0;
  for (const auto &entry : fs::recursive_directory_iterator(fresh / "results"))
    if (entry.path().stem() == "pile") {
      fs::last_write_time(entry.path(), later);
      ++piles;
    }
  ASSERT_EQ(piles, 2); // the DEM's and LAMMPS's
  const auto out = snakemake_dry_run("workflow/tiny.yaml", fresh);
  EXPECT_NE(out.find("Nothing to be done"), std::string::npos) << out;
  // a point with its summary but no archive (analysed before archives existed) is run again
  fs::remove_all(fresh / "results" / dem_point / "archive");
  const auto again = snakemake_dry_run("workflow/tiny.yaml", fresh);
  EXPECT_NE(again.find("rule dem_run"), std::string::npos) << again;
  EXPECT_NE(again.find(dem_point + "/run.top.txt"), std::string::npos) << again;
  EXPECT_EQ(again.find("lammps_chunk"), std::string::npos) << again; // the other point stays
  fs::remove_all(fresh);
}

TEST(TinyCampaign, ACarriedRunFinishesOnAnotherMachineWithTheSameNumbers)
{
  // The DEM point, stopped at t = 200 of 350 on one machine, its carried copy (carry/, the
  // state and the series so far as archives) committed and the point's results not: on a
  // fresh clone, the workflow resumes the run from the copy, removes
  // the copy once the point is archived, and gets the uninterrupted run's numbers (its
  // analysis reads archives, which the copy's rounding of the first rows does not change).
  const fs::path fresh = fresh_copy("tiny-carried");
  fs::remove_all(fresh / "results" / dem_point);
  const std::string dem = std::string(SANDPILE_TEST_BUILD) + "/bin/sandpile-dem";
  const fs::path carry = fresh / "carry" / dem_point;
  fs::create_directories(carry);
  // workflow/tiny.yaml's point as the Snakefile's dem_run runs it (tiny.yaml's rebuild rule), from
  // the setup's committed pile, the run stopping at t = 250 (its last checkpoint and carried copy:
  // t = 200)
  const fs::path work = fresh / "elsewhere";
  fs::create_directories(work);
  auto [stopped, stop_out] =
      run(dem +
          " --mode paper --diameters continuous --coulomb truncate --floor-discs 80 --quiet"
          " --rebuild-rule global"
          " --initial " +
          (fresh / "results/dem_truncate_continuous/pile.ckpt").string() +
          " --transient 50 --duration 250 -T 2 -H 20 --seed 1 --checkpoint " +
          (work / "run.ckpt").string() + " --checkpoint-interval 100 --carry " +
          (carry / "run").string() + " -o " + (work / "run").string());
  ASSERT_EQ(stopped, 0) << stop_out;
  fs::remove_all(work);
  ASSERT_TRUE(fs::exists(carry / "run.ckpt"));

  const std::string cmd = std::string("cd ") + SANDPILE_TEST_REPO + " && " +
                          SANDPILE_TEST_SNAKEMAKE + " --cores 1 results/" + dem_point +
                          "/summary.json --configfile workflow/tiny.yaml" + " --directory " +
                          fresh.string() + " --config build=" + SANDPILE_TEST_BUILD;
  auto [status, out] = run(cmd);
  ASSERT_EQ(status, 0) << out;
  EXPECT_EQ(out.find("rule dem_pile"), std::string::npos) << "a pile was grown:\n" << out;
  EXPECT_EQ(out.find("rule lammps"), std::string::npos) << "the LAMMPS point was redone:\n" << out;
  EXPECT_NE(slurp(fresh / "results" / dem_point / "run.log").find("(carried)"), std::string::npos);
  EXPECT_FALSE(fs::exists(carry)) << "the carried copy outlived the point's archive";

  const auto again = nlohmann::json::parse(slurp(fresh / "results" / dem_point / "summary.json"));
  const auto once = summary(dem_point);
  for (const char *part : {"spectrum", "switching", "avalanches", "conditional"})
    EXPECT_EQ(again[part], once[part]) << part;
  EXPECT_EQ(again["parameters"]["series_archive_precision_until"], "200");
  fs::remove_all(fresh);
}

TEST(TinyCampaign, ACarriedLammpsRunFinishesOnAnotherMachineWithTheSameNumbers)
{
  // The LAMMPS point's first chunk (of two) run on one machine, which leaves its carried copy
  // (carry/: the chunk's series as archives and its restart); then, on a fresh clone without
  // runs/ or Snakemake's state, the workflow runs the second chunk alone, from the carried
  // restart, joins the carried series with it, removes the copy once the point is archived,
  // and gets the uninterrupted run's numbers.
  const fs::path fresh = fresh_copy("tiny-lammps-carried");
  fs::remove_all(fresh / "results" / lammps_point);
  // targets before --config, which takes every word after it
  const auto snakemake = [&fresh](const std::string &targets) {
    return std::string("cd ") + SANDPILE_TEST_REPO + " && " + SANDPILE_TEST_SNAKEMAKE +
           " --cores 1 " + targets + " --configfile workflow/tiny.yaml --directory " +
           fresh.string() + " --config build=" + SANDPILE_TEST_BUILD;
  };
  const std::string chunk0 = "runs/" + lammps_point + "/chunk0";
  auto [first, first_out] =
      run(snakemake(chunk0 + ".top.txt " + chunk0 + ".energy.txt " + chunk0 + ".end.restart"));
  ASSERT_EQ(first, 0) << first_out;
  const fs::path carry = fresh / "carry" / lammps_point;
  for (const char *f : {"chunk0.top.h5", "chunk0.energy.h5", "chunk0.end.restart"})
    ASSERT_TRUE(fs::exists(carry / f)) << f << " was not carried";
  // the other machine
  fs::remove_all(fresh / "runs");
  fs::remove_all(fresh / ".snakemake");
  auto [status, out] = run(snakemake("results/" + lammps_point + "/summary.json"));
  ASSERT_EQ(status, 0) << out;
  std::size_t chunks = 0;
  for (std::size_t at = out.find("rule lammps_chunk:"); at != std::string::npos;
       at = out.find("rule lammps_chunk:", at + 1))
    ++chunks;
  EXPECT_EQ(chunks, 1u) << "not the second chunk alone:\n" << out;
  EXPECT_NE(out.find("chunk1.top.txt"), std::string::npos) << out;
  EXPECT_EQ(out.find("rule lammps_pile"), std::string::npos) << "a pile was grown:\n" << out;
  EXPECT_FALSE(fs::exists(carry)) << "the carried copy outlived the point's archive";

  const auto again =
      nlohmann::json::parse(slurp(fresh / "results" / lammps_point / "summary.json"));
  const auto once = summary(lammps_point);
  for (const char *part : {"spectrum", "switching", "avalanches", "conditional"})
    EXPECT_EQ(again[part], once[part]) << part;
  fs::remove_all(fresh);
}

namespace {
// The tiny campaign's results and runs copied to a work directory beside it, and tiny.yaml with
// one group added to its groups (which the figures block follows) as WORK/NAME.yaml; then
// Snakemake made to build `target` there. Returns the work directory, or an empty path (with a
// failure recorded) if the config or the run failed.
fs::path run_with_group(const std::string &name, const std::string &group,
                        const std::string &target)
{
  const fs::path work = dir.parent_path() / ("tiny-" + name);
  fs::remove_all(work);
  fs::create_directories(work);
  for (const char *part : {"results", "runs"})
    fs::copy(dir / part, work / part, fs::copy_options::recursive);
  std::string cfg = slurp(fs::path(SANDPILE_TEST_REPO) / "workflow/tiny.yaml");
  const auto at = cfg.find("\nfigures:");
  if (at == std::string::npos) {
    ADD_FAILURE() << "workflow/tiny.yaml has no figures block";
    return {};
  }
  cfg.insert(at + 1, group);
  const fs::path config = work / (name + ".yaml");
  std::ofstream(config) << cfg;
  const std::string cmd = std::string("cd ") + SANDPILE_TEST_REPO + " && " +
                          SANDPILE_TEST_SNAKEMAKE + " --cores 1 " + target + " --configfile " +
                          config.string() + " --directory " + work.string() +
                          " --config build=" + SANDPILE_TEST_BUILD;
  auto [status, out] = run(cmd);
  if (status != 0) {
    ADD_FAILURE() << out;
    return {};
  }
  return work;
}
} // namespace

TEST(TinyCampaign, APointWithMoreSegmentsContinuesTheShorterRun)
{
  // The DEM point with a third segment (a config adding M = 3): the same run continued, it
  // starts from the M = 2 run's last checkpoint (t = 300 of 350) instead of the pile, and its
  // series up to the end of the M = 2 run are that run's, value for value.
  const std::string longer = "dem_truncate_continuous/T2_H20_s1_M3";
  const fs::path work =
      run_with_group("longer",
                     "  - {name: longer, engine: dem, coulomb: truncate, diameters: continuous,\n"
                     "     T: [2], H: [20], seeds: [1], segments: 3}\n",
                     "results/" + longer + "/summary.json");
  ASSERT_FALSE(work.empty());
  EXPECT_NE(slurp(work / "results" / longer / "run.log").find("the same run with fewer segments"),
            std::string::npos);
  for (const char *kind : {"top", "energy"}) {
    SCOPED_TRACE(kind);
    const std::string file = std::string("archive/run.") + kind + ".h5";
    const sandpile::Series shorter =
        sandpile::read_series((dir / "results" / dem_point / file).string());
    const sandpile::Series whole =
        sandpile::read_series((work / "results" / longer / file).string());
    ASSERT_EQ(whole.names, shorter.names);
    ASSERT_GT(whole.rows(), shorter.rows());
    ASSERT_GT(shorter.rows(), 0U);
    for (std::size_t c = 0; c < shorter.columns.size(); ++c)
      EXPECT_TRUE(std::equal(shorter.columns[c].begin(), shorter.columns[c].end(),
                             whole.columns[c].begin()))
          << shorter.names[c];
  }
  fs::remove_all(work);
}

TEST(TinyCampaign, AGroupWithoutEnergiesArchivesKAloneAndAnalysesIt)
{
  // A group with `archive_energies: false`: its point's archive keeps K(t) alone (time, K), and
  // its summary has the switching statistics and no K_l spectrum or avalanches.
  const std::string point = "dem_truncate_continuous/T3_H20_s1_M2";
  const fs::path work = run_with_group(
      "switching",
      "  - {name: switching, engine: dem, coulomb: truncate, diameters: continuous,\n"
      "     T: [3], H: [20], seeds: [1], segments: 2, archive_energies: false}\n",
      "results/" + point + "/summary.json");
  ASSERT_FALSE(work.empty());
  const sandpile::Series e =
      sandpile::read_series((work / "results" / point / "archive/run.energy.h5").string());
  EXPECT_EQ(e.names, (std::vector<std::string>{"time", "K"}));
  EXPECT_EQ(e.rows(), 3000u); // 300 time units every 0.1
  const auto s = nlohmann::json::parse(slurp(work / "results" / point / "summary.json"));
  EXPECT_TRUE(s["switching"].contains("n_waiting_times"));
  EXPECT_TRUE(s["spectrum"].contains("K"));
  EXPECT_FALSE(s["spectrum"].contains("K_l"));
  EXPECT_TRUE(!s.contains("avalanches") || s["avalanches"].is_null());
  // the energies' point of the same config still keeps K_l and K_r
  EXPECT_EQ(
      sandpile::read_series((dir / "results" / dem_point / "archive/run.energy.h5").string()).names,
      (std::vector<std::string>{"time", "K_l", "K_r"}));
  fs::remove_all(work);
}

// lammps_layout / lammps_rebalance reach every LAMMPS command (the pile's growth and each chunk)
// as inputs/sandpile.in's -var layout / -var rebalance; by default nothing is added, and a
// layout the input does not know is refused before anything runs.
TEST(TinyCampaign, LammpsLayoutReachesEveryLammpsCommand)
{
  const fs::path empty = dir.parent_path() / "layout-dry-run";
  fs::remove_all(empty);
  fs::create_directories(empty);
  const std::string base = std::string("cd ") + SANDPILE_TEST_REPO + " && " +
                           SANDPILE_TEST_SNAKEMAKE + " -n -p --configfile workflow/tiny.yaml" +
                           " --directory " + empty.string() +
                           " --config build=" + SANDPILE_TEST_BUILD;
  const auto count = [](const std::string &text, const std::string &what) {
    std::size_t n = 0;
    for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  auto [status, out] = run(base + " lammps_layout=x lammps_rebalance=0.5");
  ASSERT_EQ(status, 0) << out;
  const std::size_t commands = count(out, "/bin/lmp -in ");
  EXPECT_GE(commands, 2u) << out; // the pile and at least one chunk
  EXPECT_EQ(count(out, " -var layout x -var rebalance 0.5"), commands) << out;
  auto [status0, out0] = run(base);
  ASSERT_EQ(status0, 0) << out0;
  EXPECT_EQ(count(out0, "/bin/lmp -in "), commands);
  EXPECT_EQ(out0.find("-var layout"), std::string::npos) << out0;
  EXPECT_EQ(out0.find("-var rebalance"), std::string::npos) << out0;
  auto [status1, out1] = run(base + " lammps_layout=y");
  EXPECT_NE(status1, 0) << out1;
  EXPECT_NE(out1.find("config lammps_layout: 'y': use auto or x"), std::string::npos) << out1;
  fs::remove_all(empty);
}

TEST(PaperCampaign, DryRunListsEveryPointOfTheIssue)
{
  const fs::path empty = dir.parent_path() / "paper-dry-run";
  fs::remove_all(empty);
  fs::create_directories(empty);
  const auto out = snakemake_dry_run("workflow/paper.yaml", empty);
  for (const char *T : {"2", "3", "5", "10", "20", "40", "60", "80"})
    EXPECT_NE(out.find(std::string("dem_truncate_continuous/T") + T + "_H20_s1_M10/summary.json"),
              std::string::npos)
        << "T = " << T;
  for (const char *H : {"40", "60", "80", "110"})
    EXPECT_NE(out.find(std::string("dem_truncate_continuous/T2_H") + H + "_s1_M10/summary.json"),
              std::string::npos)
        << "H = " << H;
  for (const char *p :
       {"dem_truncate_continuous/T80_H110_s1_M10", "dem_truncate_continuous/T2_H20_s2_M10",
        "dem_truncate_continuous/T20_H20_s2_M10", "dem_freeze-growth_continuous/T2_H20_s1_M2",
        "dem_freeze-growth_continuous/T20_H20_s1_M2", "lammps_truncate_classes/T2_H20_s1_M10",
        "lammps_truncate_classes/T20_H20_s1_M10"})
    EXPECT_NE(out.find(p), std::string::npos) << p;
  // the shorter LAMMPS runs the M = 10 ones replace: two runs of one T would count as two seeds
  for (const char *p :
       {"lammps_truncate_classes/T2_H20_s1_M2", "lammps_truncate_classes/T20_H20_s1_M4"})
    EXPECT_EQ(out.find(p), std::string::npos) << p;
  fs::remove_all(empty);
}
