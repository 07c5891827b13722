// One step of the LAMMPS-equivalent mode (velocity Verlet, LAMMPS's order).
#include "integrate/lammps_step.hpp"

#include "integrate/velocity_verlet.hpp"
#include "timing/phase_clock.hpp"

namespace sandpile::dem {

void LammpsStepper::step(Population &population, ForceLoop &forces, double gx, double gy)
{
  Discs &d = population.discs();
  if (!setup_done_) {
    population.update_pairs();
    forces.lammps_forces(d, population.pairs(), law_, dt_, LammpsEvaluation::setup);
    setup_done_ = true;
  }
  {
    const PhaseTimer timer(Phase::integrate);
    verlet_initial(d, dt_, gx, gy);
  }
  {
    // the fed disc is at rest: its first kick uses the forces below
    const PhaseTimer timer(Phase::insert);
    population.insert_queued();
  }
  population.update_pairs();
  forces.lammps_forces(d, population.pairs(), law_, dt_, LammpsEvaluation::step);
  const PhaseTimer timer(Phase::integrate);
  verlet_final(d, dt_, gx, gy);
}

} // namespace sandpile::dem
