// Storage of all discs, structure of arrays. The first `n_fixed` entries are the floor discs
// (never moved, never removed); mobile discs follow, in insertion order unless a run renumbers
// them (--disc-order spatial: state/population.hpp). Removal keeps the order of the remaining
// discs (stable compaction). A disc is known by its id, which never changes.
#pragma once

#include <cstddef>
#include <vector>

#include "archive/binary.hpp"

namespace sandpile::dem {

struct Discs {
  // state
  std::vector<double> x, y, vx, vy, omega;
  // contact forces and torque of the last evaluation (gravity is added by the integrator)
  std::vector<double> fx, fy, torque;
  // previous rates for Adams-Bashforth 2: velocity (rate of x) and acceleration (rate of v)
  std::vector<double> vx_prev, vy_prev, ax_prev, ay_prev, alpha_prev;
  // properties
  std::vector<double> radius, mass, inv_mass, inv_inertia;
  std::vector<long> id;  // 1-based, unique, increasing in insertion order
  std::vector<int> type; // 1 = floor, 2..1+K = diameter class (0 for continuous diameters)
  std::size_t n_fixed = 0;

  std::size_t size() const { return x.size(); }
  std::size_t mobile() const { return x.size() - n_fixed; }

  void reserve(std::size_t n);
  // Append a disc; returns its index. Rates are zero.
  std::size_t add(long disc_id, int disc_type, double px, double py, double diameter,
                  double mass_value);
  // Keep disc k iff keep[k]; keeps order. Returns old index of each new index.
  std::vector<std::size_t> compact(const std::vector<char> &keep);
  // Renumber: disc k takes the state disc old_of_new[k] had (a permutation of 0..size()-1).
  // The arrays keep their storage (and so their addresses: see reserve).
  void reorder(const std::vector<std::size_t> &old_of_new);
  // The indices of the discs in the order of their ids (identity in insertion order), for the
  // files that list every disc.
  std::vector<std::size_t> in_id_order() const;
  void resize(std::size_t n);

  // The checkpoint: n_fixed, then every array above (the arrays add, compact and resize go
  // through, in one list in discs.cpp), in the order they are declared. read_state checks the
  // arrays' lengths and the values a run computes with: positions within +-1e300 (the cell lists
  // bin the discs over the span of the positions, which must stay a finite double), the rates
  // finite, radii in (0, 1/2] (diameters up to the unit d = 1), masses > 0. A checkpoint this
  // program wrote always passes; one that does not is damaged in a way the checksum does not
  // catch.
  void write_state(BinaryWriter &w) const;
  void read_state(BinaryReader &r);
};

} // namespace sandpile::dem
