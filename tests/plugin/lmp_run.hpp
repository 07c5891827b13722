// Helpers for the plugin tests: run the real lmp on a small input in a scratch
// directory, read back what it wrote (print output, dumps; time series are read with
// sandpile::read_series).
#pragma once

#include "io/dump_sequence.hpp"
#include "io/lammps_dump.hpp"

#include <cstddef>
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

// key=value pairs printed by an input's "print" lines of the form "RESULT key value".
std::map<std::string, double> read_results(const std::string &output);

// The last snapshot of a dump, read with the analysis library's sandpile::DumpReader (columns
// id type x y vx vy omegaz radius [mass], by name). Throws if the dump holds no snapshot.
sandpile::DumpSnapshot read_last_snapshot(const std::string &path);

// The index of each disc of a snapshot in its arrays, by atom ID.
std::map<long, std::size_t> index_by_id(const sandpile::DumpSnapshot &snap);

// The atom IDs that appear in any snapshot of a dump, in increasing order.
std::vector<long> dumped_ids(const std::string &path);

} // namespace plugin_test
