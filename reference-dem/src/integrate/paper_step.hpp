// The order of one step of paper mode (Adams-Bashforth 2), with the flags only this mode has:
// insert a queued fed disc; rebuild the pair list if needed; contact forces at the state of
// time t (u_t advanced in the same loop); an Euler start for the discs without previous rates
// (every disc on the first step of a run, a fed disc on its first step); AB2 update to t + dt.
#pragma once

#include <cstddef>
#include <vector>

#include "contact/force_loop.hpp"
#include "contact/paper_law.hpp"
#include "model/parameters.hpp"
#include "state/population.hpp"

namespace sandpile::dem {

class PaperStepper {
public:
  explicit PaperStepper(const Parameters &p) : law_(PaperContactLaw::from(p)), dt_(p.dt) {}

  // One step from t to t + dt under gravity (gx, gy).
  void step(Population &population, ForceLoop &forces, double gx, double gy);

  // a disc added between steps starts with an Euler step
  void disc_added(std::size_t k) { fresh_.push_back(k); }
  // the indices of discs waiting for their Euler start move with a compaction
  void discs_compacted(const std::vector<std::size_t> &old_of_new);
  // a saved pile as a new start: every disc starts with an Euler step
  void new_start() { all_fresh_ = true; }

private:
  friend struct CheckpointCodec; // engine/checkpoint.cpp: the checkpoint format

  PaperContactLaw law_;
  double dt_;
  std::vector<std::size_t> fresh_; // discs whose next step is an Euler start
  bool all_fresh_ = true;          // first step of a run: every disc starts
};

} // namespace sandpile::dem
