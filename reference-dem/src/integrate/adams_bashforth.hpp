// Second-order Adams-Bashforth for every first-order variable of the paper (SPEC section 2):
//   x_{n+1} = x_n + dt (3/2 v_n - 1/2 v_{n-1}),   v_{n+1} = v_n + dt (3/2 a_n - 1/2 a_{n-1}),
//   w_{n+1} = w_n + dt (3/2 alpha_n - 1/2 alpha_{n-1}),  a = F/m + g (g = gravity (sin angle, -cos
//   angle)),  alpha = torque/I.
// (u_t is advanced the same way in the force loop.) A disc without a previous rate (the
// first step of a run, or a freshly fed disc) makes an Euler step: its previous rates are set
// to the current ones, and 3/2 r - 1/2 r = r. The disc orientation enters no force or
// observable and is not integrated.
#pragma once

#include <cstddef>

#include "model/discs.hpp"

namespace sandpile::dem {

// Make disc k's next step an Euler step (call after its forces at this instant are known).
inline void ab2_start(Discs &d, std::size_t k, double gx, double gy)
{
  d.vx_prev[k] = d.vx[k];
  d.vy_prev[k] = d.vy[k];
  d.ax_prev[k] = d.fx[k] * d.inv_mass[k] + gx;
  d.ay_prev[k] = d.fy[k] * d.inv_mass[k] + gy;
  d.alpha_prev[k] = d.torque[k] * d.inv_inertia[k];
}

// One AB2 step of all mobile discs from the forces in d.fx, d.fy, d.torque.
inline void ab2_step(Discs &d, double dt, double gx, double gy)
{
  const double c1 = 1.5 * dt, c0 = 0.5 * dt;
  double *x = d.x.data(), *y = d.y.data(), *vx = d.vx.data(), *vy = d.vy.data();
  double *w = d.omega.data();
  double *vxp = d.vx_prev.data(), *vyp = d.vy_prev.data();
  double *axp = d.ax_prev.data(), *ayp = d.ay_prev.data(), *alp = d.alpha_prev.data();
  const double *fx = d.fx.data(), *fy = d.fy.data(), *tq = d.torque.data();
  const double *im = d.inv_mass.data(), *ii = d.inv_inertia.data();
  const std::size_t n = d.size();
#pragma omp simd // the arrays never overlap
  for (std::size_t k = d.n_fixed; k < n; ++k) {
    const double ax = fx[k] * im[k] + gx;
    const double ay = fy[k] * im[k] + gy;
    const double al = tq[k] * ii[k];
    x[k] += c1 * vx[k] - c0 * vxp[k];
    y[k] += c1 * vy[k] - c0 * vyp[k];
    vxp[k] = vx[k];
    vyp[k] = vy[k];
    vx[k] += c1 * ax - c0 * axp[k];
    vy[k] += c1 * ay - c0 * ayp[k];
    w[k] += c1 * al - c0 * alp[k];
    axp[k] = ax;
    ayp[k] = ay;
    alp[k] = al;
  }
}

} // namespace sandpile::dem
