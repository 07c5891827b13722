#include "contact/force_loop.hpp"

#include <algorithm>
#include <cmath>

namespace sandpile::dem {

namespace {
void clear_forces(Discs &d)
{
  std::fill(d.fx.begin(), d.fx.end(), 0.0);
  std::fill(d.fy.begin(), d.fy.end(), 0.0);
  std::fill(d.torque.begin(), d.torque.end(), 0.0);
}
} // namespace

void paper_forces(Discs &d, VerletList &list, const PaperContactLaw &law, double dt)
{
  clear_forces(d);
  const std::size_t np = list.pairs();
  const std::uint32_t *first = list.first.data();
  const std::uint32_t *second = list.second.data();
  const double *m_r = list.reduced_mass.data();
  double *u_t = list.h0.data();
  double *rate_prev = list.h1.data();
  unsigned char *touching = list.touching.data();
  const double *x = d.x.data(), *y = d.y.data(), *vx = d.vx.data(), *vy = d.vy.data();
  const double *w = d.omega.data(), *rad = d.radius.data();
  double *fx = d.fx.data(), *fy = d.fy.data(), *tq = d.torque.data();

  for (std::size_t p = 0; p < np; ++p) {
    const std::uint32_t i = first[p], j = second[p];
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    const double rsq = dx * dx + dy * dy;
    const double rsum = rad[i] + rad[j];
    if (rsq >= rsum * rsum) {
      // not in contact: u_t = 0 (SPEC: u_t is zero when the discs do not touch)
      u_t[p] = 0.0;
      rate_prev[p] = 0.0;
      touching[p] = 0;
      continue;
    }
    const double r = std::sqrt(rsq);
    const double inv_r = 1.0 / r;
    const double nx = dx * inv_r, ny = dy * inv_r;
    const double delta = rsum - r;
    const double dvx = vx[i] - vx[j], dvy = vy[i] - vy[j];
    const double v_n = dvx * nx + dvy * ny;
    const double slip = dvx * ny - dvy * nx + rad[i] * w[i] + rad[j] * w[j];
    const PaperContactForce c = law.evaluate(delta, v_n, slip, m_r[p], u_t[p]);
    // AB2 for u_t; Euler on the contact's first step
    const double increment =
        touching[p] ? dt * (1.5 * c.u_t_rate - 0.5 * rate_prev[p]) : dt * c.u_t_rate;
    u_t[p] = c.u_t + increment;
    rate_prev[p] = c.u_t_rate;
    touching[p] = 1;
    // force on i: f_n n + f_t t with t = (n_y, -n_x)
    const double fxp = c.f_n * nx + c.f_t * ny;
    const double fyp = c.f_n * ny - c.f_t * nx;
    fx[i] += fxp;
    fy[i] += fyp;
    fx[j] -= fxp;
    fy[j] -= fyp;
    tq[i] += rad[i] * c.f_t;
    tq[j] += rad[j] * c.f_t;
  }
}

void lammps_forces(Discs &d, VerletList &list, const LammpsContactLaw &law, double dt,
                   bool history_update)
{
  clear_forces(d);
  const std::size_t np = list.pairs();
  const std::uint32_t *first = list.first.data();
  const std::uint32_t *second = list.second.data();
  const double *m_eff = list.reduced_mass.data();
  double *hx = list.h0.data();
  double *hy = list.h1.data();
  unsigned char *touching = list.touching.data();
  const double *x = d.x.data(), *y = d.y.data(), *vx = d.vx.data(), *vy = d.vy.data();
  const double *w = d.omega.data(), *rad = d.radius.data();
  double *fx = d.fx.data(), *fy = d.fy.data(), *tq = d.torque.data();

  for (std::size_t p = 0; p < np; ++p) {
    const std::uint32_t i = first[p], j = second[p];
    const double dx = x[i] - x[j], dy = y[i] - y[j];
    const double rsq = dx * dx + dy * dy;
    const double rsum = rad[i] + rad[j];
    if (rsq >= rsum * rsum) {
      // untouchflag: LAMMPS zeroes the history of a listed pair that does not touch
      hx[p] = 0.0;
      hy[p] = 0.0;
      touching[p] = 0;
      continue;
    }
    const double r = std::sqrt(rsq);
    const double inv_r = 1.0 / r;
    const double nx = dx * inv_r, ny = dy * inv_r;
    const double delta = rsum - r;
    const LammpsContactForce c =
        law.evaluate(delta, nx, ny, vx[i] - vx[j], vy[i] - vy[j], rad[i] * w[i] + rad[j] * w[j],
                     rad[i], rad[j], m_eff[p], dt, history_update, hx[p], hy[p]);
    touching[p] = 1;
    fx[i] += c.fx;
    fy[i] += c.fy;
    fx[j] -= c.fx;
    fy[j] -= c.fy;
    tq[i] += c.torque_i;
    tq[j] += c.torque_j;
  }
}

} // namespace sandpile::dem
