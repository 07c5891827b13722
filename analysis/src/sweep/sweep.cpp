// Several runs at once: alpha of each, then alpha(T) or alpha(H) with the spread over runs.
#include "sweep/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

namespace sandpile {

std::vector<SweepRun> analyze_sweep_runs(const std::vector<std::string> &top_paths,
                                         const std::string &by, const AnalysisOptions &options)
{
  if (by != "T" && by != "H") throw std::invalid_argument("--by must be T or H, got '" + by + "'");
  if (top_paths.empty()) throw std::invalid_argument("sweep: no runs given");
  std::vector<SweepRun> runs;
  for (const auto &arg : top_paths) {
    // An existing file is a top series; anything else is a run prefix.
    const bool is_file = std::ifstream(arg).good();
    const std::string path = is_file ? arg : series_path_for(arg, "top");
    AnalysisOptions o = options;
    RunInput in = load_run(path, "", o);
    if (by == "T" && !in.feed_interval)
      throw SeriesError(path + ": no parameter 'T' (needed for the sweep table)");
    if (by == "H" && !in.drop_height)
      throw SeriesError(path + ": no parameter 'H' (needed for the sweep table)");
    SweepRun run;
    run.top_path = path;
    run.value = by == "T" ? *in.feed_interval : *in.drop_height;
    run.skipped_samples = in.top_skipped;
    run.x_top = analyze_spectrum(
        in.top.column(o.x_column),
        {o.x_column, path, in.top_dt, o.spectrum.samples_per_segment, in.feed_interval}, o);
    runs.push_back(std::move(run));
  }
  return runs;
}

std::vector<SweepRow> sweep_table(const std::vector<SweepRun> &runs)
{
  std::map<double, std::vector<const SweepRun *>> groups;
  for (const auto &r : runs) groups[r.value].push_back(&r);
  std::vector<SweepRow> rows;
  for (const auto &[value, group] : groups) {
    SweepRow row;
    row.value = value;
    row.runs = group.size();
    for (const auto *r : group) {
      row.alpha_mean += r->x_top.fit.alpha;
      row.alpha_stderr_mean += r->x_top.fit.alpha_stderr;
      row.alpha_segment_sd += r->x_top.fit.alpha_segment_sd;
    }
    const double n = static_cast<double>(group.size());
    row.alpha_mean /= n;
    row.alpha_stderr_mean /= n;
    row.alpha_segment_sd /= n;
    double var = 0;
    for (const auto *r : group) var += std::pow(r->x_top.fit.alpha - row.alpha_mean, 2);
    row.alpha_run_sd = group.size() > 1 ? std::sqrt(var / (n - 1)) : std::nan("");
    rows.push_back(row);
  }
  return rows;
}

} // namespace sandpile
