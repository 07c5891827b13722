// The committed results are the analysis of the committed archives: for every point of
// results/ that keeps an archive, `sandpile-analyze all` (with the workflow's options) and
// `avalanches` at the extra thresholds are run again on the archive, and every number of the
// new summary.json and avalanches_E*.json must equal the committed one (relative 1e-12: the
// same code on the same data; only the input paths and the build's commit may differ).
#include "run_analyze.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>
#include <vector>

using sandpile::test::fresh_dir;
using sandpile::test::run_analyze;
using sandpile::test::slurp_file;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> archived_points()
{
  std::vector<fs::path> points;
  const fs::path results = fs::path(SANDPILE_TEST_REPO) / "results";
  for (const auto &setup : fs::directory_iterator(results))
    if (setup.is_directory())
      for (const auto &point : fs::directory_iterator(setup.path()))
        if (fs::exists(point.path() / "archive" / "run.top.h5")) points.push_back(point.path());
  std::sort(points.begin(), points.end());
  return points;
}

// Every difference between two JSON documents, as "path: committed vs recomputed".
void compare(const nlohmann::json &a, const nlohmann::json &b, const std::string &path,
             std::vector<std::string> &out)
{
  const auto ends_with = [&path](const std::string &tail) {
    return path.size() >= tail.size() &&
           path.compare(path.size() - tail.size(), tail.size(), tail) == 0;
  };
  if (ends_with("/inputs") || ends_with("/sandpile_analyze_commit"))
    return; // where and which build
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!b.contains(it.key()))
        out.push_back(path + "/" + it.key() + ": missing");
      else
        compare(*it, b[it.key()], path + "/" + it.key(), out);
    }
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key())) out.push_back(path + "/" + it.key() + ": new");
  } else if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (std::size_t i = 0; i < a.size(); ++i)
      compare(a[i], b[i], path + "[" + std::to_string(i) + "]", out);
  } else if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    if (!(std::fabs(x - y) <= 1e-12 * std::max(std::fabs(x), std::fabs(y))))
      out.push_back(path + ": " + a.dump() + " vs " + b.dump());
  } else if (a != b) {
    out.push_back(path + ": " + a.dump() + " vs " + b.dump());
  }
}

} // namespace

TEST(Results, EveryArchivedPointReanalysesToItsCommittedNumbers)
{
  const auto points = archived_points();
  ASSERT_FALSE(points.empty()) << "no point of results/ keeps an archive";
  const std::string dir = fresh_dir();
  for (const auto &point : points) {
    SCOPED_TRACE(point.string());
    std::smatch m;
    const std::string name = point.filename().string();
    ASSERT_TRUE(std::regex_search(name, m, std::regex("_M([0-9]+)"))) << name;
    const std::string archive = "'" + (point / "archive" / "run").string() + "'";
    const std::string out = dir + "/" + point.parent_path().filename().string() + "_" + name;
    const auto all = run_analyze(dir, "all " + archive + " --segments " + m[1].str() +
                                          " --no-plots --out '" + out + "'");
    ASSERT_EQ(all.status, 0) << all.err;
    std::vector<std::string> diffs;
    compare(nlohmann::json::parse(slurp_file((point / "summary.json").string())),
            nlohmann::json::parse(slurp_file(out + "/summary.json")), "", diffs);
    for (const auto &entry : fs::directory_iterator(point)) {
      const std::string f = entry.path().filename().string();
      std::smatch e;
      if (!std::regex_match(f, e, std::regex("avalanches_E([0-9.]+)\\.json"))) continue;
      const std::string av_out = out + "/avalanches_E" + e[1].str();
      const auto av =
          run_analyze(dir, "avalanches '" + (point / "archive" / "run.energy.h5").string() +
                               "' --avalanche-threshold " + e[1].str() + " --segments " +
                               m[1].str() + " --out '" + av_out + "'");
      ASSERT_EQ(av.status, 0) << av.err;
      compare(nlohmann::json::parse(slurp_file(entry.path().string())),
              nlohmann::json::parse(slurp_file(av_out + "/avalanches.json")), "/" + f, diffs);
    }
    EXPECT_TRUE(diffs.empty()) << diffs.size() << " numbers differ, the first: " << diffs.front();
  }
}
