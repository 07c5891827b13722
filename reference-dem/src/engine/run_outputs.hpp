// The files a run writes at its end, and the metadata every series file carries: the series
// (text and/or HDF5, `formats`), a checkpoint-format saved pile (`save_state`), the final disc
// state as text (`write_final`) and as a LAMMPS data file (`write_lammps_data`).
#pragma once

#include <sandpile/io/output_lock.hpp>

#include <string>
#include <utility>
#include <vector>

namespace sandpile::dem {

class Simulation;
struct Parameters;

// The parameter lines of the series files: engine, version, commit, T, H, seed, dt, the contact
// law and integrator, every other parameter except the file names, and the run's disc counts
// and end time.
std::vector<std::pair<std::string, std::string>> run_parameters(const Simulation &sim);
// Before a run: every output the parameters name (series, checkpoint, end-of-run files) can be
// created where it is to go (a file is created next to it and removed again). Throws
// std::runtime_error naming the first one that cannot, so that a typo in a folder fails at the
// start, not after the run.
// (Also first refuses, as a ConfigError, two outputs that name one file: a dump over a series,
// a saved pile over a checkpoint; check_outputs_distinct.)
void check_outputs_writable(const Parameters &p);
// Throws ConfigError when two of the files the parameters ask for are one file.
void check_outputs_distinct(const Parameters &p);
// Every file the parameters ask for, each written atomically.
void write_run_outputs(const Simulation &sim);

// Holds the output prefix for one run (sandpile/io/output_lock.hpp): <dir>/.<name>.lock,
// taken before the run; a second run to the same -o is refused at its start instead of
// writing its series over the first's.
OutputLock lock_output_prefix(const std::string &output);

// A run stopped before its end (a signal): the series so far as <output>.partial.top.* and
// <output>.partial.energy.* (never under the names of a finished run), each with the parameter
// "incomplete: <reason>". Returns the paths written.
std::vector<std::string> write_partial_series(const Simulation &sim, const std::string &reason);
// The mobile discs as a text state file (io/state_text.hpp).
void write_state_text(const Simulation &sim, const std::string &path);

} // namespace sandpile::dem
