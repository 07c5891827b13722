// Contact forces of all listed pairs: geometry per pair, the law's evaluator, accumulation
// into the discs' fx, fy, torque (contact forces only; gravity is the integrator's).
#pragma once

#include "contact/lammps_law.hpp"
#include "contact/paper_law.hpp"
#include "core/discs.hpp"
#include "neighbor/verlet_list.hpp"

namespace sandpile::dem {

// Paper mode. Also advances each pair's u_t by one step of Adams-Bashforth 2 from its rate at
// this instant (h0 = u_t, h1 = previous rate); a contact's first step (no previous rate) is an
// Euler step; a pair not touching has u_t = 0.
void paper_forces(Discs &d, VerletList &list, const PaperContactLaw &law, double dt);

// LAMMPS-equivalent mode (h0 = tangential history u_t, see lammps_law.hpp). history_update = false
// reproduces LAMMPS's setup() evaluation.
void lammps_forces(Discs &d, VerletList &list, const LammpsContactLaw &law, double dt,
                   bool history_update);

} // namespace sandpile::dem
