// Helpers for the plugin tests: run the real lmp on a small input in a scratch
// directory, read back what it wrote (print output, time series, dumps).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace plugin_test {

struct LmpResult {
  int exit_code = -1;
  std::string dir;    // scratch directory the run used
  std::string output; // screen output (stdout + stderr)
};

// Scratch directory for one test, emptied first.
std::string scratch_dir(const std::string &name);

// Write `input` to <dir>/in.lmp and run lmp on `nprocs` MPI ranks (1: no mpirun).
// `args` are extra lmp command-line arguments (e.g. "-var T 5").
LmpResult run_lmp(const std::string &dir, const std::string &input, int nprocs = 1,
                  const std::string &args = "");

// The commands every test input starts with: the plugin, a 2D box with shrink-wrapped
// x, y, the 80-disc floor (type 1, diameter 1, mass 1), `ntypes` atom types, a granular
// contact law with an explicit cutoff 1.0, nve/sphere disc + gravity on group mobile
// (empty), and compute top (sandpile/top) on group mobile.
std::string preamble(int ntypes = 2, bool with_integrator = true);

std::string read_text(const std::string &path);

// A time-series file: '# key: value' parameter lines, the last comment line names the
// columns, then rows.
struct Series {
  std::vector<std::string> names;
  std::map<std::string, std::string> parameters;
  std::vector<std::vector<double>> rows;
  std::vector<double> column(const std::string &name) const;
};
Series read_series(const std::string &path);

// key=value pairs printed by an input's "print" lines of the form "RESULT key value".
std::map<std::string, double> read_results(const std::string &output);

// The atoms of the last snapshot of a dump with columns "id type x y vx vy ...": by id.
struct DumpAtom {
  int type = 0;
  std::vector<double> values; // the columns after id and type, in dump order
};
std::map<long, DumpAtom> read_last_dump(const std::string &path);
// Every atom that appears in any snapshot of the dump (its last appearance).
std::map<long, DumpAtom> read_dump_union(const std::string &path);

} // namespace plugin_test
