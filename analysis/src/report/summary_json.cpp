// summary.json: the numbers of an analysis under stable keys (docs/analysis.md).
#include "report/summary_json.hpp"

#include "report/result_fields.hpp"

#include "sandpile_git_commit.hpp"

#include <sandpile/io/atomic_output.hpp>

#include <cmath>

#ifndef SANDPILE_VERSION
#define SANDPILE_VERSION "unknown"
#endif

namespace sandpile {

namespace {

nlohmann::json number_or_null(double v)
{
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json optional_number(const std::optional<double> &v)
{
  return v ? number_or_null(*v) : nlohmann::json(nullptr);
}

} // namespace

nlohmann::json spectrum_json(const SpectrumResult &r, const AnalysisOptions &options)
{
  return fields_json(field_values(spectrum_fields(), r, FieldContext{options}));
}

nlohmann::json switching_json(const RunResults &r, const AnalysisOptions &options)
{
  return fields_json(field_values(switching_fields(), *r.switching, FieldContext{options, &r}));
}

nlohmann::json duration_json(const DurationStatistics &d)
{
  nlohmann::json j;
  j["count"] = d.count;
  j["mean"] = number_or_null(d.mean);
  j["mean_stderr"] = number_or_null(d.mean_stderr);
  j["mean_block_stderr"] = number_or_null(d.mean_block_stderr);
  j["sd"] = number_or_null(d.sd);
  j["median"] = number_or_null(d.median);
  j["max"] = number_or_null(d.max);
  if (d.tail) {
    j["tail_exponent"] = -d.tail->exponent; // p(x) ~ x^(tail_exponent)
    j["tail_exponent_stderr"] = d.tail->exponent_stderr;
    j["tail_x_min"] = d.tail->x_min;
    j["tail_n"] = d.tail->n_tail;
    j["tail_ks_distance"] = d.tail->ks_distance;
  } else {
    for (const char *k :
         {"tail_exponent", "tail_exponent_stderr", "tail_x_min", "tail_n", "tail_ks_distance"})
      j[k] = nullptr;
  }
  return j;
}

nlohmann::json feed_phase_json(const std::optional<FeedPhase> &p)
{
  if (!p) return nullptr;
  nlohmann::json j;
  j["events"] = p->events;
  j["resultant"] = number_or_null(p->resultant);
  j["mean_phase"] = number_or_null(p->mean_phase);
  j["rayleigh_p"] = number_or_null(p->rayleigh_p);
  j["histogram"] = p->histogram;
  return j;
}

nlohmann::json outflow_json(const OutflowAvalancheStatistics &o)
{
  const AvalancheStatistics &a = o.avalanches;
  nlohmann::json j;
  j["merge_gap"] = a.merge_gap;
  j["observed_time"] = a.observed_time;
  j["sample_interval"] = o.sample_interval;
  j["departures"] = o.departures;
  j["departures_per_feed"] = number_or_null(o.departures_per_feed);
  j["n_avalanches"] = a.events.size();
  j["avalanches_per_feed"] = number_or_null(o.avalanches_per_feed);
  j["active_fraction"] = a.active_fraction;
  j["T_a"] = duration_json(a.T_a);
  j["T_c"] = duration_json(a.T_c);
  j["size"] = duration_json(o.size);
  j["T_c_over_T_a"] = number_or_null(a.ratio);
  j["T_c_over_T_a_stderr"] = number_or_null(a.ratio_stderr);
  j["T_c_over_T_a_block_stderr"] = number_or_null(a.ratio_block_stderr);
  j["blocks"] = a.blocks;
  j["start_phase"] = feed_phase_json(o.start_phase);
  nlohmann::json scan = nlohmann::json::array();
  for (const auto &s : o.scan)
    scan.push_back({{"merge_gap", s.merge_gap},
                    {"n_avalanches", s.count},
                    {"T_a_mean", number_or_null(s.T_a)},
                    {"T_c_mean", number_or_null(s.T_c)},
                    {"T_c_over_T_a", number_or_null(s.ratio)},
                    {"T_c_over_T_a_block_stderr", number_or_null(s.ratio_block_stderr)},
                    {"size_mean", number_or_null(s.mean_size)}});
  j["merge_gap_scan"] = scan;
  return j;
}

nlohmann::json avalanches_json(const AvalancheStatistics &a)
{
  nlohmann::json j;
  j["threshold_on"] = a.threshold_on;
  j["threshold_off"] = a.threshold_off;
  j["merge_gap"] = a.merge_gap;
  j["observed_time"] = a.observed_time;
  j["n_avalanches"] = a.events.size();
  j["active_fraction"] = a.active_fraction;
  j["T_a"] = duration_json(a.T_a);
  j["T_c"] = duration_json(a.T_c);
  j["T_c_over_T_a"] = number_or_null(a.ratio);
  j["T_c_over_T_a_stderr"] = number_or_null(a.ratio_stderr);
  j["T_c_over_T_a_block_stderr"] = number_or_null(a.ratio_block_stderr);
  j["blocks"] = a.blocks;
  j["both_slopes_fraction"] = number_or_null(a.both_slopes);
  j["both_slopes_fraction_independent"] = number_or_null(a.both_slopes_independent);
  j["start_phase"] = feed_phase_json(a.start_phase);
  return j;
}

nlohmann::json inputs_json(const std::vector<std::pair<std::string, std::string>> &files,
                           const std::vector<std::size_t> &skipped, const AnalysisOptions &o)
{
  nlohmann::json j = nlohmann::json::object();
  nlohmann::json dropped = nlohmann::json::object();
  for (std::size_t i = 0; i < files.size(); ++i) {
    j[files[i].first] = files[i].second;
    dropped[files[i].first] = skipped[i];
  }
  j["skip"] = o.skip;
  j["skipped_samples"] = dropped;
  return j;
}

nlohmann::json run_summary_json(const RunResults &r, const AnalysisOptions &options,
                                const nlohmann::json &inputs)
{
  nlohmann::json j;
  j["sandpile_analyze_version"] = SANDPILE_VERSION;
  j["sandpile_analyze_commit"] = SANDPILE_GIT_COMMIT;
  j["inputs"] = inputs;
  nlohmann::json params = nlohmann::json::object();
  for (const auto &[k, v] : r.parameters) params[k] = v;
  j["parameters"] = params;
  j["T"] = optional_number(r.feed_interval);
  j["H"] = optional_number(r.drop_height);
  nlohmann::json spectra = nlohmann::json::object();
  for (const auto &s : r.spectra) spectra[s.name] = spectrum_json(s, options);
  j["spectrum"] = spectra;
  j["switching"] = r.switching ? switching_json(r, options) : nlohmann::json(nullptr);
  j["avalanches"] = r.avalanches ? avalanches_json(*r.avalanches) : nlohmann::json(nullptr);
  j["outflow_avalanches"] = r.outflow ? outflow_json(*r.outflow) : nlohmann::json(nullptr);
  j["conditional"] = r.conditional ? fields_json(field_values(conditional_fields(), *r.conditional,
                                                              FieldContext{options, &r}))
                                   : nlohmann::json(nullptr);
  return j;
}

void write_json(const std::string &path, const nlohmann::json &j)
{
  write_file_atomically(path, j.dump(2) + "\n");
}

} // namespace sandpile
