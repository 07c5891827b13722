// The JSON summary of an analysis: stable key names, documented in docs/analysis.md. Each
// result's object is rendered from its fields (report/result_fields.hpp).
#pragma once

#include "run/run_analysis.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sandpile {

nlohmann::json spectrum_json(const SpectrumResult &r, const AnalysisOptions &options);
nlohmann::json switching_json(const RunResults &r, const AnalysisOptions &options);
nlohmann::json avalanches_json(const AvalancheStatistics &a, const AnalysisOptions &options);
nlohmann::json outflow_json(const OutflowAvalancheStatistics &o, const AnalysisOptions &options);
// The whole summary: {"sandpile_analyze_version", "inputs", "parameters", "T", "H",
// "spectrum": {name: ...}, "switching": {...}, "conditional": {...}}.
// The summary's "inputs": the files read (role -> path, or how a series in memory is named),
// the skip time and how many leading samples it dropped from each.
nlohmann::json inputs_json(const std::vector<std::pair<std::string, std::string>> &files,
                           const std::vector<std::size_t> &skipped, const AnalysisOptions &o);

nlohmann::json run_summary_json(const RunResults &r, const AnalysisOptions &options,
                                const nlohmann::json &inputs);

// Writes JSON atomically (pretty-printed, 2-space indent); throws std::runtime_error.
void write_json(const std::string &path, const nlohmann::json &j);

} // namespace sandpile
