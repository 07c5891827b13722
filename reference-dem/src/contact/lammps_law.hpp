// LAMMPS 29 Sep 2021 `pair_style granular` for one contact, with exactly the options of
// inputs/sandpile.in: per type pair  hooke k_IJ eta  tangential linear_history kt_IJ 0.0 mu
// damping mass_velocity  limit_damping, with k_IJ = k_n m_r(I,J), kt_IJ = k_t m_r(I,J).
// PairGranular::compute() for these options reads (3D vectors, z = 0 in 2D):
//   vnnr = (v_i - v_j).n;  Fne = k_IJ delta;  Fdamp = -eta m_eff vnnr
//   Fntot = Fne + Fdamp;  Fntot = max(Fntot, 0)                      (limit_damping)
//   vtr = (v_i - v_j) - vnnr n - n x (r_i w_i + r_j w_j)               (half-step velocities)
//   Fscrit = mu |Fntot|
//   history update: rotate h into the tangent plane keeping |h| (when |h.n| kt > 1e-10
//   Fscrit), then h += vtr dt
//   fs = -kt h;  if |fs| > Fscrit: h = -(Fscrit fs/|fs|)/kt, fs = Fscrit fs/|fs|
//   force on i: Fntot n + fs;  torque on i: -(r_i - delta/2) n x fs, on j: -(r_j - delta/2) n x fs
// In 2D the tangent "plane" is the line t = (n_y, -n_x) and vtr = slip t with the slip of
// paper_law.hpp, so after the rotation h = -u_t t with a scalar u_t (the paper's sign), and
// the whole update is: u_t -= slip dt; u_t = clamp(u_t, +-mu Fntot/kt); f_t = kt u_t along t.
// The rotation skipped below the 1e-10 threshold leaves a normal part of relative size
// < 1e-10, which this scalar form drops. tests/reference-dem/test_contact_law.cpp checks the
// scalar form against a literal transcription of the 3D code.
#pragma once

#include <cmath>

#include "model/parameters.hpp"

namespace sandpile::dem {

struct LammpsContactForce {
  double f_n;                // Fntot (force on i along n)
  double f_t;                // tangential force on i along t
  double torque_i, torque_j; // z torques
};

struct LammpsContactLaw {
  double k_n, k_t, eta, mu;

  static LammpsContactLaw from(const Parameters &p) { return {p.k_n, p.k_t, p.eta, p.mu}; }

  // m_eff = m_i m_j / (m_i + m_j) (no fix freeze: floor discs enter with mass 1).
  // history_update = false reproduces LAMMPS's setup() evaluation. u_t is updated in place.
  LammpsContactForce evaluate(double delta, double v_n, double slip, double m_eff, double r_i,
                              double r_j, double dt, bool history_update, double &u_t) const
  {
    return history_update ? evaluate_with<true>(delta, v_n, slip, m_eff, r_i, r_j, dt, u_t)
                          : evaluate_with<false>(delta, v_n, slip, m_eff, r_i, r_j, dt, u_t);
  }

  template <bool HistoryUpdate>
  LammpsContactForce evaluate_with(double delta, double v_n, double slip, double m_eff, double r_i,
                                   double r_j, double dt, double &u_t) const
  {
    const double f_trial = k_n * delta - eta * v_n;      // (Fne + Fdamp) / m_eff
    const double f_unit = f_trial > 0.0 ? f_trial : 0.0; // limit_damping
    // |fs| > Fscrit  <=>  kt |u_t| > mu Fntot (both carry m_eff)
    const double u_per_f = k_t > 0.0 ? mu / k_t : 0.0; // loop-invariant: hoisted
    const double u_limit = u_per_f * f_unit;
    double u = HistoryUpdate ? u_t - slip * dt : u_t;
    u = u > u_limit ? u_limit : (u < -u_limit ? -u_limit : u);
    u_t = u;
    const double f_t = k_t * m_eff * u;
    // dist_to_contact = r - delta/2; torque = -dist (n x fs)_z = dist * f_t
    return {m_eff * f_unit, f_t, (r_i - 0.5 * delta) * f_t, (r_j - 0.5 * delta) * f_t};
  }
};

} // namespace sandpile::dem
