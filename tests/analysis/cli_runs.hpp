// The synthetic runs and checks the command-line tests share (test_cli_*.cpp), and their
// vocabulary: each test file says `using namespace sandpile::test::cli;`.
#pragma once

#include "run_analyze.hpp"
#include "temp_dir.hpp"

#include <sandpile/series.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sandpile::test::cli {

using sandpile::Series;
using sandpile::test::fresh_dir;
using sandpile::test::run_analyze;
using sandpile::test::slurp_file;
using sandpile::test::ToolResult;
using sandpile::test::write_text;
namespace fs = std::filesystem;

// A small run: switching modes with Pareto waiting times (D = -2, tau >= 30), K_l / K_r
// exponential noise whose mean depends on the mode, x_top drifting opposite to the active side.
void write_run(const std::string &prefix, double T, std::uint64_t seed, std::size_t n_top = 20000);

// A run recorded with its transient: `transient` time units in which x_top climbs steeply and
// K_l dominates (K = -1 throughout), then the steady run of write_run. Times continue
// uniformly (top every 1, energy every 0.1 time units from 0).
void write_run_with_transient(const std::string &prefix, double transient, std::uint64_t seed,
                              std::size_t n_top);

bool is_png(const std::string &path);

void expect_contains(const std::string &text, const std::vector<std::string> &fragments);

// Nothing that looks like finished output: no summary, no series, no hidden temporaries.
void expect_no_output(const std::string &out_dir);

// The series with its first `rows` rows removed (same values, same times).
sandpile::Series without_first_rows(sandpile::Series s, std::size_t rows);

} // namespace sandpile::test::cli
