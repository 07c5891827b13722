// The JSON summary of an analysis: stable key names, documented in docs/analysis.md.
#pragma once

#include "run/run_analysis.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sandpile {

nlohmann::json spectrum_json(const SpectrumResult &r, const AnalysisOptions &options);
nlohmann::json switching_json(const RunResults &r, const AnalysisOptions &options);
nlohmann::json avalanches_json(const AvalancheStatistics &a);
// The whole summary: {"sandpile_analyze_version", "inputs", "parameters", "T", "H",
// "spectrum": {name: ...}, "switching": {...}, "conditional": {...}}.
nlohmann::json run_summary_json(const RunResults &r, const AnalysisOptions &options,
                                const nlohmann::json &inputs);

// Writes JSON atomically (pretty-printed, 2-space indent); throws std::runtime_error.
void write_json(const std::string &path, const nlohmann::json &j);

} // namespace sandpile
