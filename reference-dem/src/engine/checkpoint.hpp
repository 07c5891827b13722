// Checkpoints of a run (the payload inside io/checkpoint_file.hpp's container): the complete
// state of a Simulation, so that a run killed and resumed from its last checkpoint writes
// series bit-identical to an uninterrupted one; and a saved pile (the same payload) as the
// start of a new run.
#pragma once

#include <string>

namespace sandpile::dem {

class Simulation;

// The payload: the parameters as text, the state block (discs, pair list with history, the
// bookkeeping of insertions and removals, the stepper's flags) and the run block (step,
// counters, random generator, queued disc, series rows so far).
std::string checkpoint_payload(const Simulation &sim);
// Written atomically (write_checkpoint_file).
void save_checkpoint(const Simulation &sim, const std::string &path);
// A saved pile (--save-state): the parameters and the state block, without the run block (no
// series, no counters): a run starts from it (--initial, load_saved_pile), none resumes it.
void save_pile(const Simulation &sim, const std::string &path);
// A carried checkpoint, for moving an unfinished run to another machine (the workflow
// commits it): <prefix>.ckpt holds the state exactly and the series only by their extents;
// <prefix>.top.h5 and <prefix>.energy.h5 hold the series so far as archives
// (sandpile/series_archive.hpp: x_top float32, K_l and K_r 12 mantissa bits, K(t) exact),
// about a sixth of their size in a checkpoint. A run resumed from it follows the same trajectory
// (the state is exact); its series rows before the checkpoint carry the archive's precision, which
// its outputs state (series_rounded_until). Each file is staged and renamed into place. Before
// the series have rows (the transient) the copy is a plain checkpoint.
void save_carried_checkpoint(const Simulation &sim, const std::string &prefix);
// Resume the run of the checkpoint at `path` (a carried one: its archives beside it). Throws
// CheckpointError naming the file if it is damaged, was written with other physics parameters or
// lies beyond the end of this run.
void restore_checkpoint(Simulation &sim, const std::string &path);
// Only the state block of the checkpoint at `path` (a saved pile); the run starts afresh and
// the list is rebuilt on the first step.
void load_saved_pile(Simulation &sim, const std::string &path);

} // namespace sandpile::dem
