// One step of the LAMMPS-equivalent mode (velocity Verlet, LAMMPS's order).
#include "integrate/lammps_step.hpp"

#include "integrate/velocity_verlet.hpp"
#include "timing/phase_clock.hpp"

namespace sandpile::dem {

void LammpsStepper::step(Population &population, ForceLoop &forces, double gx, double gy,
                         bool defer_final)
{
  Discs &d = population.discs();
  if (!setup_done_) {
    complete(population, gx, gy); // the forces are about to change
    population.update_pairs();
    forces.lammps_forces(d, population.pairs(), law_, dt_, LammpsEvaluation::setup);
    setup_done_ = true;
  }
  {
    const PhaseTimer timer(Phase::integrate);
    if (final_pending_)
      verlet_final_initial(d, dt_, gx, gy);
    else
      verlet_initial(d, dt_, gx, gy);
    final_pending_ = false;
  }
  {
    // the fed disc is at rest: its first kick uses the forces below
    const PhaseTimer timer(Phase::insert);
    population.insert_queued();
  }
  population.update_pairs();
  forces.lammps_forces(d, population.pairs(), law_, dt_, LammpsEvaluation::step);
  if (defer_final) {
    final_pending_ = true;
    return;
  }
  const PhaseTimer timer(Phase::integrate);
  verlet_final(d, dt_, gx, gy);
}

void LammpsStepper::complete(Population &population, double gx, double gy)
{
  if (!final_pending_) return;
  const PhaseTimer timer(Phase::integrate);
  verlet_final(population.discs(), dt_, gx, gy);
  final_pending_ = false;
}

} // namespace sandpile::dem
