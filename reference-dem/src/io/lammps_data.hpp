// LAMMPS data file (atom_style sphere) of a state, so that LAMMPS can start from exactly the
// discs of this engine (cross-checks, benchmarks). Types: 1 = floor, 2.. = diameter classes.
// The density column is set so that LAMMPS's rmass = 4 pi/3 r^3 density equals the disc mass
// D^2 of SPEC section 1. Velocities include the spin omega_z.
#pragma once

#include <string>

#include "model/discs.hpp"

namespace sandpile::dem {

void write_lammps_data(const std::string &path, const Discs &d, int atom_types, double time);

} // namespace sandpile::dem
