// The pile observables of SPEC section 2, from the state of all discs at one instant.
//
// A mobile disc belongs to the pile if it touches (centre distance < r_i + r_j, strict) at
// least one other disc, floor discs included; floor (fixed) discs are never pile members.
// The top is the highest pile disc centre (ties: smallest id). K_l (K_r) is the kinetic energy,
// translational m v^2/2 plus rotational I w^2/2 with I = m r^2/2, of the pile discs with
// x < -w (x > w), strict. An empty pile gives x_top = y_top = 0, n_pile = 0, top_id = 0.
#pragma once

#include <cstddef>
#include <vector>

namespace sandpile {

struct DiscState {
  std::vector<double> x, y, vx, vy, omega, radius, mass;
  std::vector<long> id;    // may be empty: then the id of disc i is i + 1
  std::vector<char> fixed; // non-zero = floor disc; may be empty: no floor discs
};

struct PileObservables {
  double x_top, y_top, K_l, K_r;
  long n_pile;
  long top_id;
};

// O(N) cell-list contact test. Throws std::invalid_argument if array sizes disagree or a
// position or radius is not finite (radius must be > 0).
PileObservables measure_pile(const DiscState &s, double strip_half_width = 1.0);

// Kinetic energy of disc i, translational m v^2/2 plus rotational I w^2/2 with I = m r^2/2:
// the per-disc term of K_l and K_r.
inline double kinetic_energy(const DiscState &s, std::size_t i)
{
  const double m = s.mass[i], r = s.radius[i];
  return 0.5 * m * (s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]) +
         0.25 * m * r * r * s.omega[i] * s.omega[i];
}

// Per-disc pile membership (same rule), for callers that need more than the summary.
std::vector<char> pile_membership(const DiscState &s);

// The observables of measure_pile from a membership found by the caller (an engine that has
// its own list of close pairs); measure_pile(s, w) = pile_observables(s, pile_membership(s), w).
PileObservables pile_observables(const DiscState &s, const std::vector<char> &in_pile,
                                 double strip_half_width = 1.0);

} // namespace sandpile
