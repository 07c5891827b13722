// Velocity Verlet as LAMMPS's fix nve/sphere with `disc` (I = m r^2 / 2), plus fix gravity:
//   initial_integrate: v += dt/2 F/m,  x += dt v,  w += dt/2 torque/I
//   (forces at the new positions with the half-step velocities)
//   final_integrate:   v += dt/2 F/m,  w += dt/2 torque/I
// F here is the contact force plus m g (gravity along -y). A run fuses the final half of a step
// with the initial half of the next when nothing happens between them (verlet_final_initial).
#pragma once

#include <cstddef>

#include "model/discs.hpp"

namespace sandpile::dem {

// The arrays of one Discs never overlap: `omp simd` lets the compiler vectorise without
// runtime alias checks (-fopenmp-simd, no threads).
inline void verlet_initial(Discs &d, double dt, double gx, double gy)
{
  const double dtf = 0.5 * dt;
  double *x = d.x.data(), *y = d.y.data(), *vx = d.vx.data(), *vy = d.vy.data();
  double *w = d.omega.data();
  const double *fx = d.fx.data(), *fy = d.fy.data(), *tq = d.torque.data();
  const double *im = d.inv_mass.data(), *ii = d.inv_inertia.data();
  const std::size_t n = d.size();
#pragma omp simd
  for (std::size_t k = d.n_fixed; k < n; ++k) {
    vx[k] += dtf * (fx[k] * im[k] + gx);
    vy[k] += dtf * (fy[k] * im[k] + gy);
    x[k] += dt * vx[k];
    y[k] += dt * vy[k];
    w[k] += dtf * tq[k] * ii[k];
  }
}

inline void verlet_final(Discs &d, double dt, double gx, double gy)
{
  const double dtf = 0.5 * dt;
  double *vx = d.vx.data(), *vy = d.vy.data(), *w = d.omega.data();
  const double *fx = d.fx.data(), *fy = d.fy.data(), *tq = d.torque.data();
  const double *im = d.inv_mass.data(), *ii = d.inv_inertia.data();
  const std::size_t n = d.size();
#pragma omp simd
  for (std::size_t k = d.n_fixed; k < n; ++k) {
    vx[k] += dtf * (fx[k] * im[k] + gx);
    vy[k] += dtf * (fy[k] * im[k] + gy);
    w[k] += dtf * tq[k] * ii[k];
  }
}

// verlet_final of one step and verlet_initial of the next in one pass, for two steps with
// nothing between them (the same forces, gravity and discs): per disc the same operations in the
// same order, the two kicks being the same value added twice.
inline void verlet_final_initial(Discs &d, double dt, double gx, double gy)
{
  const double dtf = 0.5 * dt;
  double *x = d.x.data(), *y = d.y.data(), *vx = d.vx.data(), *vy = d.vy.data();
  double *w = d.omega.data();
  const double *fx = d.fx.data(), *fy = d.fy.data(), *tq = d.torque.data();
  const double *im = d.inv_mass.data(), *ii = d.inv_inertia.data();
  const std::size_t n = d.size();
#pragma omp simd
  for (std::size_t k = d.n_fixed; k < n; ++k) {
    const double kick_x = dtf * (fx[k] * im[k] + gx), kick_y = dtf * (fy[k] * im[k] + gy);
    const double kick_w = dtf * tq[k] * ii[k];
    vx[k] = (vx[k] + kick_x) + kick_x;
    vy[k] = (vy[k] + kick_y) + kick_y;
    x[k] += dt * vx[k];
    y[k] += dt * vy[k];
    w[k] = (w[k] + kick_w) + kick_w;
  }
}

} // namespace sandpile::dem
