// The paper's contact law (Urabe 2005, eqs. 2-5; SPEC section 2) for one contact at one
// instant. A value type: it knows nothing of neighbour lists, storage or time stepping.
//
// Geometry (both laws of this folder): n = (x_i - x_j) / |x_i - x_j| points from j to i,
// t = (n_y, -n_x), overlap delta = r_i + r_j - |x_i - x_j| > 0. The paper writes the same
// force with n_ij = -n (from i to j), hence its minus signs:
//   F~_n = -k_n m_r delta - eta m_r n_ij.(v_i - v_j)      (negative = repulsive)
//   F_n  = F~_n Theta(-F~_n)                               (the contact never pulls)
// Here f_n = -F_n >= 0 is the repulsive magnitude; the force on i is f_n n + f_t t.
//   slip  = (v_i - v_j).t + r_i w_i + r_j w_j   (velocity of i's contact point relative to j's)
//   f_t   = k_t m_r u_t,   du_t/dt = -slip Theta(mu |f_n| - |f_t|)
// Torques: r_i f_t on i and r_j f_t on j (the arm is the radius, as in the paper's eq. 1).
//
// Both sides of the Coulomb test carry the factor m_r, so it is done on u_t:
//   mu |f_n| - |f_t| > 0  <=>  |u_t| < u_limit = mu max(0, k_n delta - eta v_n) / k_t.
// The code is branch-free (selects only) so that the pair loop vectorises.
#pragma once

#include <cmath>

#include "model/parameters.hpp"

namespace sandpile::dem {

struct PaperContactForce {
  double f_n;      // repulsive normal force magnitude, >= 0
  double f_t;      // tangential force along t
  double u_t;      // spring elongation used for f_t (changed only by the truncation rule)
  double u_t_rate; // du_t/dt at this instant
};

struct PaperContactLaw {
  double k_n, k_t, eta, mu;
  CoulombRule rule;

  static PaperContactLaw from(const Parameters &p)
  {
    return {p.k_n, p.k_t, p.eta, p.mu, p.coulomb};
  }

  // delta > 0 overlap, v_n = (v_i - v_j).n (> 0: separating), slip as above, m_r reduced
  // mass, u_t current tangential elongation.
  PaperContactForce evaluate(double delta, double v_n, double slip, double m_r, double u_t) const
  {
    switch (rule) {
    case CoulombRule::freeze:
      return evaluate_with<CoulombRule::freeze>(delta, v_n, slip, m_r, u_t);
    case CoulombRule::freeze_growth:
      return evaluate_with<CoulombRule::freeze_growth>(delta, v_n, slip, m_r, u_t);
    case CoulombRule::truncate:
      break;
    }
    return evaluate_with<CoulombRule::truncate>(delta, v_n, slip, m_r, u_t);
  }

  // The same with the rule fixed at compile time (the pair loop's form).
  template <CoulombRule Rule>
  PaperContactForce evaluate_with(double delta, double v_n, double slip, double m_r,
                                  double u_t) const
  {
    const double f_trial = k_n * delta - eta * v_n;      // -F~_n per unit m_r
    const double f_unit = f_trial > 0.0 ? f_trial : 0.0; // Theta: never attractive
    const double u_per_f = k_t > 0.0 ? mu / k_t : 0.0;   // loop-invariant: hoisted
    const double u_limit = u_per_f * f_unit;
    double rate;
    if constexpr (Rule == CoulombRule::freeze) {
      // Literal: u_t integrates only while |f_t| < mu |f_n| (Theta(0) = 0), else it is frozen
      // and f_t is not cut back.
      rate = std::fabs(u_t) < u_limit ? -slip : 0.0;
    } else if constexpr (Rule == CoulombRule::freeze_growth) {
      // The same Theta, applied only to a change that would increase |u_t| (-slip of the sign
      // of u_t): a spring at the limit is held, and relaxes as soon as the slip reverses.
      // (| not ||: no branch, so that the pair loop vectorises)
      const bool below = std::fabs(u_t) < u_limit;
      const bool relaxing = u_t * slip > 0.0;
      rate = (below | relaxing) ? -slip : 0.0;
    } else {
      // Cundall-Strack: the spring is cut back so that |f_t| <= mu |f_n|, and keeps sliding.
      u_t = u_t > u_limit ? u_limit : (u_t < -u_limit ? -u_limit : u_t);
      rate = -slip;
    }
    return {m_r * f_unit, k_t * m_r * u_t, u_t, rate};
  }
};

} // namespace sandpile::dem
