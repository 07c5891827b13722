// The HDF5 file of an analysis: every array, with the run's parameters and the analysis
// options as attributes. Layout (documented in docs/analysis.md):
//   /                    attributes: every run parameter, T, H, sandpile_analyze_version
//   /spectrum/<name>/    the spectrum's fields (report/result_fields.hpp): arrays as datasets,
//                        scalars as attributes, parts (long_times, lorentzian, ...) as groups
//   /switching/          time, K, K_filtered (int8), waiting_times, waiting_times_unfiltered,
//                        density/{bin_lower, bin_upper, bin_centre, density, count}
//   /conditional/        bin_lower, bin_upper, bins/{x_top, count, P, stderr}
#pragma once

#include "run/run_analysis.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace sandpile {

// Atomic (temporary name + rename). Each result's group is rendered from its fields
// (report/result_fields.hpp); `summary` supplies the attributes of the groups not yet declared
// there.
void write_results_hdf5(const std::string &path, const RunResults &r,
                        const AnalysisOptions &options, const nlohmann::json &summary);

} // namespace sandpile
