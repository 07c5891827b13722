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
// Resume the run of the checkpoint at `path`. Throws CheckpointError naming the file if it is
// damaged, was written with other physics parameters or lies beyond the end of this run.
void restore_checkpoint(Simulation &sim, const std::string &path);
// Only the state block of the checkpoint at `path` (a saved pile); the run starts afresh and
// the list is rebuilt on the first step.
void load_saved_pile(Simulation &sim, const std::string &path);

} // namespace sandpile::dem
