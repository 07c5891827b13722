// The files of a sweep (sandpile-analyze sweep): the table alpha(T) or alpha(H) as text
// (sweep.tsv) and HDF5 (sweep.h5, one dataset per column, attribute `by`), and the JSON
// summary with the table and every run's fit (sweep.json). Layout in docs/analysis.md.
#pragma once

#include "run/run_analysis.hpp"
#include "sweep/sweep.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace sandpile {

// `by` is "T" or "H"; `column` the series column whose alpha the table holds (x_top).
// Both files are written atomically (temporary name + rename).
void write_sweep_tsv(const std::string &path, const std::string &by, const std::string &column,
                     const std::vector<SweepRow> &rows);
void write_sweep_hdf5(const std::string &path, const std::string &by,
                      const std::vector<SweepRow> &rows);

nlohmann::json sweep_json(const std::string &by, const std::vector<SweepRow> &rows,
                          const std::vector<SweepRun> &runs, const AnalysisOptions &options);

} // namespace sandpile
