// The interface through which the pair loop (force_loop.hpp) drives a contact law, after
// HOOMD-blue's PotentialPair<Evaluator>: per pair, the contact's geometry, reduced mass and radii
// and the pair's history go in; the normal and tangential force on i, the torques on i and j
// and the updated history come out. A contact law adds an evaluator, not a loop.
//
// An evaluator E has
//   static constexpr bool uses_rate;   // whether the loop keeps ContactHistory::rate
//   ContactForce operator()(const ContactInput &, ContactHistory &) const;
// It is called for every pair of an evaluated block, touching or not, and must be branch-free
// (selects only) so that the loop vectorises; the loop drops the forces and zeroes the history
// of a pair that does not touch.
#pragma once

namespace sandpile::dem {

// Geometry as in paper_law.hpp: n from j to i, t = (n_y, -n_x).
struct ContactInput {
  double delta; // overlap r_i + r_j - |x_i - x_j| (> 0 touching)
  double v_n;   // (v_i - v_j).n (> 0 separating)
  double slip;  // (v_i - v_j).t + r_i w_i + r_j w_j
  double m_r;   // reduced mass m_i m_j / (m_i + m_j)
  double r_i, r_j;
};

// In: as the last evaluation left it; out: for the next one.
struct ContactHistory {
  double u_t;   // tangential spring elongation (f_t = k_t m_r u_t)
  double rate;  // du_t/dt at the last evaluation (kept only if the evaluator uses_rate)
  bool touched; // the pair touched at the last evaluation
};

// On i: f_n along n, f_t along t (on j the opposite); z torques on i and j.
struct ContactForce {
  double f_n, f_t, torque_i, torque_j;
};

} // namespace sandpile::dem
