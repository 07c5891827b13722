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
struct VerletArrays {
  double *x, *y, *vx, *vy, *w;
  const double *fx, *fy, *tq, *inv_mass, *inv_inertia;
  std::size_t first, n; // the mobile discs [first, n)
  explicit VerletArrays(Discs &d)
      : x(d.x.data()), y(d.y.data()), vx(d.vx.data()), vy(d.vy.data()), w(d.omega.data()),
        fx(d.fx.data()), fy(d.fy.data()), tq(d.torque.data()), inv_mass(d.inv_mass.data()),
        inv_inertia(d.inv_inertia.data()), first(d.n_fixed), n(d.size())
  {}
  // disc k's half kick: dt/2 (F/m + g) and dt/2 torque/I
  struct Kick {
    double vx, vy, w;
  };
  Kick half_kick(std::size_t k, double dtf, double gx, double gy) const
  {
    return {dtf * (fx[k] * inv_mass[k] + gx), dtf * (fy[k] * inv_mass[k] + gy),
            dtf * tq[k] * inv_inertia[k]};
  }
};

inline void verlet_initial(Discs &d, double dt, double gx, double gy)
{
  const VerletArrays a(d);
  const double dtf = 0.5 * dt;
#pragma omp simd
  for (std::size_t k = a.first; k < a.n; ++k) {
    const VerletArrays::Kick kick = a.half_kick(k, dtf, gx, gy);
    a.vx[k] += kick.vx;
    a.vy[k] += kick.vy;
    a.x[k] += dt * a.vx[k];
    a.y[k] += dt * a.vy[k];
    a.w[k] += kick.w;
  }
}

inline void verlet_final(Discs &d, double dt, double gx, double gy)
{
  const VerletArrays a(d);
  const double dtf = 0.5 * dt;
#pragma omp simd
  for (std::size_t k = a.first; k < a.n; ++k) {
    const VerletArrays::Kick kick = a.half_kick(k, dtf, gx, gy);
    a.vx[k] += kick.vx;
    a.vy[k] += kick.vy;
    a.w[k] += kick.w;
  }
}

// verlet_final of one step and verlet_initial of the next in one pass, for two steps with
// nothing between them (the same forces, gravity and discs): per disc the same operations in the
// same order, the two kicks being the same value added twice.
inline void verlet_final_initial(Discs &d, double dt, double gx, double gy)
{
  const VerletArrays a(d);
  const double dtf = 0.5 * dt;
#pragma omp simd
  for (std::size_t k = a.first; k < a.n; ++k) {
    const VerletArrays::Kick kick = a.half_kick(k, dtf, gx, gy);
    a.vx[k] = (a.vx[k] + kick.vx) + kick.vx;
    a.vy[k] = (a.vy[k] + kick.vy) + kick.vy;
    a.x[k] += dt * a.vx[k];
    a.y[k] += dt * a.vy[k];
    a.w[k] = (a.w[k] + kick.w) + kick.w;
  }
}

} // namespace sandpile::dem
