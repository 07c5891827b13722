// The order of one step of paper mode (Adams-Bashforth 2), with the flags only this mode has:
// insert a queued fed disc; rebuild the pair list if needed; contact forces at the state of
// time t (u_t advanced in the same loop); an Euler start for the discs without previous rates
// (every disc on the first step of a run, a fed disc on its first step); AB2 update to t + dt.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

#include "archive/binary.hpp"
#include "contact/force_loop.hpp"
#include "contact/paper_law.hpp"
#include "integrate/stepper_flags.hpp"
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
  // the indices of discs waiting for their Euler start move with a compaction or renumbering
  void discs_compacted(const std::vector<std::size_t> &old_of_new);
  // a saved pile as a new start: every disc starts with an Euler step
  void new_start() { all_fresh_ = true; }

  // The checkpoint (integrate/stepper_flags.hpp): the discs waiting for their Euler start and
  // whether every disc starts, for a run of `discs` discs.
  void write_state(BinaryWriter &w) const { StepperFlags{fresh_, all_fresh_, false}.write(w); }
  void read_state(BinaryReader &r, std::size_t discs)
  {
    StepperFlags flags;
    flags.read(r, discs);
    fresh_ = std::move(flags.fresh);
    all_fresh_ = flags.all_fresh;
  }

private:
  PaperContactLaw law_;
  double dt_;
  std::vector<std::size_t> fresh_; // discs whose next step is an Euler start
  bool all_fresh_ = true;          // first step of a run: every disc starts
};

} // namespace sandpile::dem
