// The pile rule of SPEC section 2, one disc or one pair at a time: the definitions every
// engine and the analysis apply, each in its own loop (a cell list in sandpile::pile, the
// Verlet pairs in the reference DEM, the neighbor lists and MPI reductions of the LAMMPS
// plugin's compute sandpile/top).
//
// - A mobile disc is in the pile if it touches at least one other disc, floor discs included:
//   centre distance < r_i + r_j, strictly (discs touching at exactly r_i + r_j are apart).
// - The top is the centre of the highest pile disc; among discs at the same height the one
//   with the smallest id.
// - K_l (K_r) sums the kinetic energy, translational m v^2/2 plus rotational I w^2/2 with
//   I = m r^2/2 (a disc), of the pile discs with x < -w (x > w): the strip |x| <= w is left out.
//
// Header-only and free of any library (the LAMMPS plugin includes it without linking
// libsandpile). The arithmetic is written once here so that every caller rounds the same way.
#pragma once

#include <sandpile/disc.hpp>

namespace sandpile {

// Two discs whose centres differ by (dx, dy) touch: dx^2 + dy^2 < (r_i + r_j)^2, strict.
inline bool touches(double dx, double dy, double radius_sum)
{
  return dx * dx + dy * dy < radius_sum * radius_sum;
}

inline bool touches(double x_i, double y_i, double r_i, double x_j, double y_j, double r_j)
{
  return touches(x_i - x_j, y_i - y_j, r_i + r_j);
}

// Kinetic energy of one disc: m (v_x^2 + v_y^2)/2 + I w^2/2 with I = m r^2/2 (disc.hpp; 2D:
// w about z). (0.5 I w^2 rounds as 0.25 m r^2 w^2 did: the factors 1/2 are exact.)
inline double disc_kinetic_energy(double mass, double radius, double vx, double vy, double omega)
{
  return 0.5 * mass * (vx * vx + vy * vy) + 0.5 * disc_inertia(mass, radius) * omega * omega;
}

// A pile disc at height y with this id is a higher top than the best so far (y_best, id_best):
// higher, or as high with a smaller id.
template <class Id> inline bool is_higher_top(double y, Id id, double y_best, Id id_best)
{
  return y > y_best || (y == y_best && id < id_best);
}

// The strip test of K_l and K_r: a pile disc at x counts in K_l if x < -w, in K_r if x > w
// (strict; neither inside the strip |x| <= w).
inline bool left_of_strip(double x, double strip_half_width)
{
  return x < -strip_half_width;
}

inline bool right_of_strip(double x, double strip_half_width)
{
  return x > strip_half_width;
}

} // namespace sandpile
