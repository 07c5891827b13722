// The pile observables of SPEC section 2, from the state of all discs at one instant.
//
// A mobile disc belongs to the pile if it touches (centre distance < r_i + r_j, strict) at
// least one other disc, floor discs included; floor (fixed) discs are never pile members.
// The top is the highest pile disc centre (ties: smallest id). K_l (K_r) is the kinetic energy,
// translational m v^2/2 plus rotational I w^2/2 with I = m r^2/2, of the pile discs with
// x < -w (x > w), strict. An empty pile gives x_top = y_top = 0, n_pile = 0, top_id = 0.
// The per-disc rules themselves are in sandpile/pile_rule.hpp; this is the whole-snapshot
// part: a cell list for the contacts, or the pair list of an engine, and the sums.
#pragma once

#include <sandpile/pile_rule.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace sandpile {

struct DiscState {
  std::vector<double> x, y, vx, vy, omega, radius, mass;
  std::vector<long> id;    // may be empty: then the id of disc i is i + 1
  std::vector<char> fixed; // non-zero = floor disc; may be empty: no floor discs
};

// The same discs as pointers into arrays the caller owns (an engine's structure of arrays),
// so that measuring a snapshot copies nothing. `id` may be null (the id of disc i is i + 1),
// `fixed` may be null (no disc flagged); the first `leading_fixed` discs are floor discs too
// (the reference DEM keeps its floor first).
struct DiscView {
  std::size_t n = 0;
  const double *x = nullptr, *y = nullptr, *vx = nullptr, *vy = nullptr, *omega = nullptr,
               *radius = nullptr, *mass = nullptr;
  const long *id = nullptr;
  const char *fixed = nullptr;
  std::size_t leading_fixed = 0;

  bool is_fixed(std::size_t i) const
  {
    return i < leading_fixed || (fixed != nullptr && fixed[i] != 0);
  }
  long disc_id(std::size_t i) const { return id != nullptr ? id[i] : static_cast<long>(i) + 1; }
  double kinetic_energy(std::size_t i) const
  {
    return disc_kinetic_energy(mass[i], radius[i], vx[i], vy[i], omega[i]);
  }
};

// A view of the first n discs of any struct of arrays with the members x, y, vx, vy, omega,
// radius and mass (contiguous doubles, e.g. std::vector<double>); id and the fixed discs are
// the caller's to set.
template <class Arrays> DiscView view_of_arrays(const Arrays &a, std::size_t n)
{
  DiscView v;
  v.n = n;
  v.x = a.x.data();
  v.y = a.y.data();
  v.vx = a.vx.data();
  v.vy = a.vy.data();
  v.omega = a.omega.data();
  v.radius = a.radius.data();
  v.mass = a.mass.data();
  return v;
}

// A view of s. Throws std::invalid_argument if the array sizes of s disagree.
DiscView view_of(const DiscState &s);

struct PileObservables {
  double x_top, y_top, K_l, K_r;
  long n_pile;
  long top_id;
};

// O(N) cell-list contact test. Throws std::invalid_argument if array sizes disagree or a
// position or radius is not finite (radius must be > 0).
PileObservables measure_pile(const DiscState &s, double strip_half_width = 1.0);
PileObservables measure_pile(const DiscView &s, double strip_half_width = 1.0);

// Kinetic energy of disc i, translational m v^2/2 plus rotational I w^2/2 with I = m r^2/2:
// the per-disc term of K_l and K_r.
inline double kinetic_energy(const DiscState &s, std::size_t i)
{
  return disc_kinetic_energy(s.mass[i], s.radius[i], s.vx[i], s.vy[i], s.omega[i]);
}

// Per-disc pile membership (same rule), for callers that need more than the summary.
std::vector<char> pile_membership(const DiscState &s);
std::vector<char> pile_membership(const DiscView &s);

// The membership from the pairs (first[p], second[p]) of an engine's pair list, which must hold
// every touching pair (a Verlet list valid for the current positions): in_pile is resized to
// s.n and set by the same rule. Throws std::invalid_argument if a pair names a disc >= s.n.
void pile_membership_from_pairs(const DiscView &s, const std::uint32_t *first,
                                const std::uint32_t *second, std::size_t n_pairs,
                                std::vector<char> &in_pile);

// The observables of measure_pile from a membership found by the caller (an engine that has
// its own list of close pairs); measure_pile(s, w) = pile_observables(s, pile_membership(s), w).
PileObservables pile_observables(const DiscState &s, const std::vector<char> &in_pile,
                                 double strip_half_width = 1.0);
PileObservables pile_observables(const DiscView &s, const std::vector<char> &in_pile,
                                 double strip_half_width = 1.0);

} // namespace sandpile
