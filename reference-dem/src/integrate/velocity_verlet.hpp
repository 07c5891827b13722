// Velocity Verlet as LAMMPS's fix nve/sphere with `disc` (I = m r^2 / 2), plus fix gravity:
//   initial_integrate: v += dt/2 F/m,  x += dt v,  w += dt/2 torque/I
//   (forces at the new positions with the half-step velocities)
//   final_integrate:   v += dt/2 F/m,  w += dt/2 torque/I
// F here is the contact force plus m g (gravity along -y).
#pragma once

#include <cstddef>

#include "core/discs.hpp"

namespace sandpile::dem {

inline void verlet_initial(Discs &d, double dt, double gx, double gy)
{
  const double dtf = 0.5 * dt;
  for (std::size_t k = d.n_fixed, n = d.size(); k < n; ++k) {
    d.vx[k] += dtf * (d.fx[k] * d.inv_mass[k] + gx);
    d.vy[k] += dtf * (d.fy[k] * d.inv_mass[k] + gy);
    d.x[k] += dt * d.vx[k];
    d.y[k] += dt * d.vy[k];
    d.omega[k] += dtf * d.torque[k] * d.inv_inertia[k];
  }
}

inline void verlet_final(Discs &d, double dt, double gx, double gy)
{
  const double dtf = 0.5 * dt;
  for (std::size_t k = d.n_fixed, n = d.size(); k < n; ++k) {
    d.vx[k] += dtf * (d.fx[k] * d.inv_mass[k] + gx);
    d.vy[k] += dtf * (d.fy[k] * d.inv_mass[k] + gy);
    d.omega[k] += dtf * d.torque[k] * d.inv_inertia[k];
  }
}

} // namespace sandpile::dem
