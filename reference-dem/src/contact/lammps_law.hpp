// LAMMPS 29 Sep 2021 `pair_style granular` for one contact, with exactly the options of
// inputs/sandpile.in: per type pair  hooke k_IJ eta  damping mass_velocity
// tangential linear_history kt_IJ 0.0 mu  limit_damping, with k_IJ = k_n m_r(I,J) and
// kt_IJ = k_t m_r(I,J). Follows PairGranular::compute() line by line for the 2D case
// (z components zero); the comments name the LAMMPS variables.
//
// Geometry: n = (x_i - x_j)/r (LAMMPS nx, ny), delta = r_i + r_j - r, dv = v_i - v_j
// (vr1, vr2), w_sum = r_i w_i + r_j w_j (wr3). Velocities are the half-step velocities of
// velocity Verlet, as in LAMMPS. The tangential history h is the 2D displacement vector
// (history[0], history[1]).
#pragma once

#include <cmath>

#include "core/parameters.hpp"

namespace sandpile::dem {

struct LammpsContactForce {
  double fx, fy;             // force on i (on j: minus this)
  double torque_i, torque_j; // z torques
  double f_n;                // Fntot
};

struct LammpsContactLaw {
  double k_n, k_t, eta, mu;
  static constexpr double epsilon = 1e-10; // EPSILON of pair_granular.cpp

  static LammpsContactLaw from(const Parameters &p) { return {p.k_n, p.k_t, p.eta, p.mu}; }

  // m_eff = m_i m_j / (m_i + m_j) (no fix freeze: floor discs enter with mass 1).
  // history_update = 0 during LAMMPS's setup() force evaluation.
  LammpsContactForce evaluate(double delta, double nx, double ny, double dvx, double dvy,
                              double w_sum, double r_i, double r_j, double m_eff, double dt,
                              bool history_update, double &hx, double &hy) const
  {
    double vnnr = dvx * nx + dvy * ny;
    // normal: Fne = knfac*delta (hooke), Fdamp = -eta*meff*vnnr (mass_velocity)
    double Fne = k_n * m_eff * delta;
    double damp_normal_prefactor = eta * m_eff;
    double Fdamp = -damp_normal_prefactor * vnnr;
    double Fntot = Fne + Fdamp;
    if (Fntot < 0.0) Fntot = 0.0; // limit_damping
    // tangential relative velocity: vtr = vt - (n x wr), wr = (0, 0, w_sum)
    double vt1 = dvx - nx * vnnr;
    double vt2 = dvy - ny * vnnr;
    double vtr1 = vt1 + ny * w_sum;
    double vtr2 = vt2 - nx * w_sum;
    double Fscrit = mu * std::fabs(Fntot);
    double k_tangential = k_t * m_eff;
    if (history_update) {
      // rotate the history into the current tangent plane, keeping its magnitude
      double rsht = hx * nx + hy * ny;
      if (std::fabs(rsht) * k_tangential > epsilon * Fscrit) {
        double shrmag = std::sqrt(hx * hx + hy * hy);
        hx -= rsht * nx;
        hy -= rsht * ny;
        double prjmag = std::sqrt(hx * hx + hy * hy);
        double scalefac = prjmag > 0 ? shrmag / prjmag : 0;
        hx *= scalefac;
        hy *= scalefac;
      }
      hx += vtr1 * dt;
      hy += vtr2 * dt;
    }
    // tangential force, no tangential damping (x_gamma_t = 0)
    double fs1 = -k_tangential * hx;
    double fs2 = -k_tangential * hy;
    double fs = std::sqrt(fs1 * fs1 + fs2 * fs2);
    if (fs > Fscrit) {
      double shrmag = std::sqrt(hx * hx + hy * hy);
      if (shrmag != 0.0) {
        hx = -1.0 / k_tangential * (Fscrit * fs1 / fs);
        hy = -1.0 / k_tangential * (Fscrit * fs2 / fs);
        fs1 *= Fscrit / fs;
        fs2 *= Fscrit / fs;
      } else {
        fs1 = fs2 = 0.0;
      }
    }
    double tor3 = nx * fs2 - ny * fs1;
    // dist_to_contact = radius - 0.5*delta; torque -= dist_to_contact*tor
    return {nx * Fntot + fs1, ny * Fntot + fs2, -(r_i - 0.5 * delta) * tor3,
            -(r_j - 0.5 * delta) * tor3, Fntot};
  }
};

} // namespace sandpile::dem
