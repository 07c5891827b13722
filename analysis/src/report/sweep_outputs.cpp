// The sweep's table as TSV, HDF5 and JSON.
#include "report/sweep_outputs.hpp"

#include <sandpile/number.hpp>

#include "report/summary_json.hpp"

#include <sandpile/io/atomic_output.hpp>
#include <sandpile/io/hdf5_file.hpp>

#include <cstdio>

#include <cmath>

namespace sandpile {

void write_sweep_tsv(const std::string &path, const std::string &by, const std::string &column,
                     const std::vector<SweepRow> &rows)
{
  std::string tsv = "# sandpile-analyze sweep: alpha of " + column + " against " + by + "\n# " +
                    by + " runs alpha_mean alpha_run_sd alpha_stderr_mean alpha_segment_sd\n";
  const auto num = format_number; // sandpile/number.hpp: the shortest text that reads back
  for (const auto &r : rows)
    tsv += num(r.value) + " " + std::to_string(r.runs) + " " + num(r.alpha_mean) + " " +
           num(r.alpha_run_sd) + " " + num(r.alpha_stderr_mean) + " " + num(r.alpha_segment_sd) +
           "\n";
  write_file_atomically(path, tsv);
}

void write_sweep_hdf5(const std::string &path, const std::string &by,
                      const std::vector<SweepRow> &rows)
{
  AtomicOutput h5(path);
  try {
    auto f = hdf5::create_file(h5.temporary_path());
    f.write_attribute("by", by);
    std::vector<double> value, runs, mean, run_sd, stderr_mean, segment_sd;
    for (const auto &r : rows) {
      value.push_back(r.value);
      runs.push_back(static_cast<double>(r.runs));
      mean.push_back(r.alpha_mean);
      run_sd.push_back(r.alpha_run_sd);
      stderr_mean.push_back(r.alpha_stderr_mean);
      segment_sd.push_back(r.alpha_segment_sd);
    }
    f.write(by, value);
    f.write("runs", runs);
    f.write("alpha_mean", mean);
    f.write("alpha_run_sd", run_sd);
    f.write("alpha_stderr_mean", stderr_mean);
    f.write("alpha_segment_sd", segment_sd);
    f.close(); // written here, checked (a full disk shows here)
  } catch (const hdf5::Hdf5Error &e) {
    throw std::runtime_error(h5.named(e.what()));
  }
  h5.commit();
}

nlohmann::json sweep_json(const std::string &by, const std::vector<SweepRow> &rows,
                          const std::vector<SweepRun> &runs, const AnalysisOptions &options)
{
  nlohmann::json j;
  j["by"] = by;
  j["skip"] = options.skip;
  j["rows"] = nlohmann::json::array();
  j["runs"] = nlohmann::json::array();
  for (const auto &r : rows)
    j["rows"].push_back(
        {{by, r.value},
         {"runs", r.runs},
         {"alpha_mean", r.alpha_mean},
         {"alpha_run_sd",
          std::isfinite(r.alpha_run_sd) ? nlohmann::json(r.alpha_run_sd) : nlohmann::json(nullptr)},
         {"alpha_stderr_mean", r.alpha_stderr_mean},
         {"alpha_segment_sd", r.alpha_segment_sd}});
  for (const auto &r : runs) {
    nlohmann::json rj = spectrum_json(r.x_top, options);
    rj["top"] = r.top_path;
    rj["skipped_samples"] = r.skipped_samples;
    rj[by] = r.value;
    j["runs"].push_back(rj);
  }
  return j;
}

} // namespace sandpile
