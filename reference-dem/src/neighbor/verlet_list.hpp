// Verlet pair list built with a cell list, with per-pair contact history.
//
// A pair (i < j, not both floor discs) is listed if |x_i - x_j| < r_i + r_j + skin at the
// build positions. An unlisted pair was at least `skin` apart, so the list stays valid (holds
// every touching pair) as long as the two largest displacements since the build add up to less
// than the skin: `needs_rebuild` tells (one fast disc, rolling down the slope, may move almost
// a whole skin while the rest of the pile creeps). A disc with no other disc within a gap
// M = 2 r_max + 2 skin (a fed disc falling through the air) is left out of that sum and may
// move M/2: a pair it is in can only close if the two displacements add up to more than the
// gap, and M/2 + skin < M. This keeps the falling discs from forcing a rebuild every few steps.
//
// Pairs touching at the build positions come first, the others after them; each part is ordered
// by i, then j. The order (and so the order in which forces are summed) depends only on the
// state at the build. Between rebuilds the list is evaluated in blocks of `block_size` pairs,
// and a block of which no pair touches now or touched at the previous evaluation is skipped
// (its pairs have no force and zero history): about a third of the listed pairs of a pile do
// not touch, and most of them sit in such blocks.
//
// The history (h0, h1, touching) of each pair is carried over a rebuild, also across an
// index change by stable compaction (old_of_new) or by appended discs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/discs.hpp"

namespace sandpile::dem {

class VerletList {
public:
  // pair arrays (structure of arrays)
  std::vector<std::uint32_t> first, second;
  std::vector<double> reduced_mass, radius_i, radius_j;
  std::vector<double> h0, h1; // history: paper (u_t, previous rate of u_t), lammps (u_t, -)
  // pair was in contact at the last evaluation (0 or 1). 64 bits wide like the doubles: with a
  // byte flag GCC vectorises the pair loop 64 pairs at a time and spills most of its registers.
  std::vector<std::uint64_t> touching;
  // scratch of the force loop: each pair's force on i and torques (sized with the list)
  std::vector<double> pair_fx, pair_fy, pair_torque_i, pair_torque_j;
  // scratch of contact/pair_differences: x_i - x_j, y_i - y_j, vx_i - vx_j, vy_i - vy_j per pair,
  // and (x, y, vx, vy) per disc
  std::vector<double> pair_dx, pair_dy, pair_dvx, pair_dvy, packed_state;
  // per block of block_size pairs: some pair touched at the last evaluation (1 after a build)
  static constexpr std::size_t block_size = 8;
  std::vector<unsigned char> block_touching;
  std::vector<unsigned char> block_live;         // scratch: blocks evaluated this time
  std::vector<unsigned char> block_touching_now; // scratch: written by pair_differences
  // positions of the build; each disc's squared displacement limit: (M/2)^2 for a disc alone,
  // (skin/2)^2 for the others (which needs_rebuild holds to the two-largest rule)
  std::vector<double> x_ref, y_ref, limit_sq;
  double skin = 0.3;
  long builds = 0;

  std::size_t pairs() const { return first.size(); }

  // Build from the current positions. `old_of_new[k]` = index disc k had when the current
  // list was built (SIZE_MAX for a new disc); empty = same indices (appended discs are new).
  void build(const Discs &d, const std::vector<std::size_t> &old_of_new = {});

  void reserve_scratch()
  {
    if (pair_fx.size() != first.size()) {
      pair_fx.resize(first.size());
      pair_fy.resize(first.size());
      pair_torque_i.resize(first.size());
      pair_torque_j.resize(first.size());
      pair_dx.resize(first.size());
      pair_dy.resize(first.size());
      pair_dvx.resize(first.size());
      pair_dvy.resize(first.size());
    }
  }

  // Puts the pairs touching at the positions of `d` first (both parts keep their order) and
  // marks every block for evaluation. Called by build().
  void touching_first(const Discs &d);
  // Every block is evaluated at the next evaluation (after the pairs are set directly).
  void mark_all_blocks() { block_touching.assign((pairs() + block_size - 1) / block_size, 1); }

  // Since the build, the two largest displacements of the discs that are not alone add up to
  // the skin, or a disc alone moved more than M/2 (or discs were added or removed).
  bool needs_rebuild(const Discs &d) const;

private:
  // cell list scratch (grow-only)
  std::vector<std::uint32_t> cell_start_, cell_items_, cell_of_;
  std::vector<std::uint32_t> candidates_, pair_count_;
  std::vector<double> sorted_x_, sorted_y_, sorted_r_; // positions, radii in cell order
  std::vector<unsigned char> touches_;                 // touching_first's flags
  // previous list, for the history carry-over
  std::vector<std::uint32_t> old_first_, old_second_, old_row_start_, old_by_row_;
  std::vector<double> old_h0_, old_h1_;
  std::vector<std::uint64_t> old_touching_;
};

} // namespace sandpile::dem
