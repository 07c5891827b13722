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

nlohmann::json avalanches_json(const AvalancheStatistics &a, const AnalysisOptions &options)
{
  return fields_json(field_values(avalanches_fields(), a, FieldContext{options}));
}

nlohmann::json outflow_json(const OutflowAvalancheStatistics &o, const AnalysisOptions &options)
{
  return fields_json(field_values(outflow_fields(), o, FieldContext{options}));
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
  j["avalanches"] =
      r.avalanches ? avalanches_json(*r.avalanches, options) : nlohmann::json(nullptr);
  j["outflow_avalanches"] = r.outflow ? outflow_json(*r.outflow, options) : nlohmann::json(nullptr);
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
