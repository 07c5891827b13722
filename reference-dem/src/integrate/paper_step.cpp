// One step of paper mode (Adams-Bashforth 2).
#include "integrate/paper_step.hpp"

#include "integrate/adams_bashforth.hpp"
#include "timing/phase_clock.hpp"

namespace sandpile::dem {

void PaperStepper::step(Population &population, ForceLoop &forces, double gx, double gy)
{
  {
    const PhaseTimer timer(Phase::insert);
    const std::size_t fed = population.insert_queued();
    if (fed != Population::none) disc_added(fed);
  }
  const std::vector<std::size_t> renumbered = population.update_pairs();
  if (!renumbered.empty()) discs_compacted(renumbered);
  Discs &d = population.discs();
  forces.paper_forces(d, population.pairs(), law_, dt_);
  const PhaseTimer timer(Phase::integrate);
  if (all_fresh_) {
    for (std::size_t k = d.n_fixed; k < d.size(); ++k) ab2_start(d, k, gx, gy);
    all_fresh_ = false;
  } else {
    for (std::size_t k : fresh_) ab2_start(d, k, gx, gy);
  }
  fresh_.clear();
  ab2_step(d, dt_, gx, gy);
}

void PaperStepper::discs_compacted(const std::vector<std::size_t> &old_of_new)
{
  std::vector<std::size_t> fresh;
  for (std::size_t k = 0; k < old_of_new.size(); ++k)
    for (std::size_t f : fresh_)
      if (old_of_new[k] == f) fresh.push_back(k);
  fresh_ = std::move(fresh);
}

} // namespace sandpile::dem
