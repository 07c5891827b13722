// Verlet pair list built with a cell list, with per-pair contact history.
//
// A pair (i < j, not both floor discs) is listed if |x_i - x_j| < r_i + r_j + skin at the
// build positions. An unlisted pair was at least `skin` apart, so the list stays valid (holds
// every touching pair) as long as no unlisted pair's two displacements since the build add up
// to its gap at the build. `needs_rebuild` tells, by one of two rules:
// - global: the two largest displacements add up to less than the skin (one fast disc, rolling
//   down the slope, may move almost a whole skin while the rest of the pile creeps);
// - local: every disc moved at most skin/2, or each disc that moved more is tested against the
//   unlisted discs near it at the build, pair by pair (displacements against the pair's own gap).
//   Two discs rolling far apart no longer add up, so the builds do not grow more frequent as
//   the pile grows wider (the global rule's are: the more discs, the likelier two fast ones).
// A disc with no other disc within a gap M = 2 r_max + 2 skin (a fed disc falling through the
// air) is left out of either test and may move M/2; every other disc may move at most M/2 too
// (the global rule's bound, the skin, is smaller): a pair with such a disc can only close if
// the two displacements add up to more than the gap M. This keeps the falling discs from
// forcing a rebuild every few steps.
//
// Pairs touching at the build positions come first, the others after them; each part is ordered
// by i, then j. The order (and so the order in which forces are summed) depends only on the
// state at the build. The force loop (contact/force_loop.hpp) skips blocks of pairs none of which
// touches; it learns of a new pair order from `generation()`.
//
// The history (h0, h1, touching) of each pair is carried over a rebuild, also across an
// index change (old_of_new) by stable compaction, by appended discs or by a renumbering.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "archive/binary.hpp"
#include "model/discs.hpp"
#include "model/parameters.hpp"
#include "model/staggered_array.hpp"

namespace sandpile::dem {

class VerletList {
public:
  // The contact history of every pair, as the force loop updates it: h0, h1 (paper mode: u_t and
  // the previous rate of u_t; LAMMPS-equivalent mode: u_t and unused) and whether the pair
  // touched at the last evaluation (0 or 1; 64 bits wide like the doubles: with a byte flag GCC
  // vectorises the pair loop 64 pairs at a time and spills most of its registers).
  struct History {
    double *h0, *h1;
    std::uint64_t *touching;
  };
  using RebuildRule = dem::RebuildRule; // --rebuild-rule (model/parameters.hpp)
  explicit VerletList(double skin = 0.3, RebuildRule rule = RebuildRule::global)
      : skin_(skin), rule_(rule)
  {}

  // Build from the current positions. `old_of_new[k]` = index disc k had when the current
  // list was built (SIZE_MAX for a new disc); empty = same indices (appended discs are new).
  void build(const Discs &d, const std::vector<std::size_t> &old_of_new = {});

  // Since the build, a disc moved more than M/2, or discs were added or removed, or by the
  // rule: the two largest displacements of the discs that are not alone add up to the skin
  // (global), or those of an unlisted pair to its gap at the build (local; see above).
  bool needs_rebuild(const Discs &d) const;

  std::size_t pairs() const { return first_.size(); }
  // pair p is (first()[p], second()[p]), first < second
  const StaggeredArray<std::uint32_t> &first() const { return first_; }
  const StaggeredArray<std::uint32_t> &second() const { return second_; }
  const StaggeredArray<double> &reduced_mass() const { return reduced_mass_; }
  const StaggeredArray<double> &radius_i() const { return radius_i_; }
  const StaggeredArray<double> &radius_j() const { return radius_j_; }
  const StaggeredArray<double> &h0() const { return h0_; }
  const StaggeredArray<double> &h1() const { return h1_; }
  const StaggeredArray<std::uint64_t> &touching() const { return touching_; }
  History history() { return {h0_.data(), h1_.data(), touching_.data()}; }
  // each disc's squared displacement limit since the build: (M/2)^2 for a disc alone,
  // (skin/2)^2 for the others (which needs_rebuild holds to the two-largest rule)
  const std::vector<double> &limit_sq() const { return limit_sq_; }
  // the list was built (or restored) for this many discs
  std::size_t discs_at_build() const { return x_ref_.size(); }

  double skin() const { return skin_; }
  RebuildRule rule() const { return rule_; }
  long builds() const { return builds_; }
  // changes whenever the pairs are replaced (build, restore): the force loop's cue that the
  // pair order, and so its per-block flags, are new
  std::uint64_t generation() const { return generation_; }

  // The checkpoint's state block holds the pairs (first second reduced_mass), their history (h0
  // h1 touching, touching as bytes 0/1) and the build positions with each disc's squared
  // displacement limit (x_ref y_ref limit_sq); the per-pair radii come from the discs. read_state
  // replaces the list by the saved one for the discs `d` (already read), checking it against
  // them. The run block holds the count of builds.
  void write_state(BinaryWriter &w) const;
  void read_state(BinaryReader &r, const Discs &d);
  void write_run(BinaryWriter &w) const;
  void read_run(BinaryReader &r);
  // A saved list used as a new start (a saved pile, rebuilt on the first step): build positions
  // for every disc of `d`, so that the build carries the saved history over. Fails (r.fail) if
  // a pair indexes no disc of `d` (a pile saved at the step of a removal, its list not yet
  // rebuilt, with a pair of the last discs).
  void start_from(const Discs &d, const BinaryReader &r);

private:
  // A cell list over the bounding box of the discs; a cell is at least 2 r_max + skin wide so
  // that all partners of a disc lie in its own and the 8 surrounding cells.
  struct Grid {
    double xmin = 0.0, ymin = 0.0, cell = 1.0, inv_cell = 1.0, rmax = 0.0;
    std::size_t ncx = 1, ncy = 1;
  };

  // the steps of build()
  void keep_previous_list();
  void bin_discs(const Discs &d, const std::vector<double> &x, const std::vector<double> &y);
  void list_partners(std::size_t n);
  bool unlisted_pair_closes(const Discs &d, double largest_sq) const;
  void find_pairs(const Discs &d, const std::vector<std::size_t> &old_of_new);
  void carry_history(std::size_t old_i, std::size_t old_j);
  void touching_first(const Discs &d);
  void set_displacement_limits(const Discs &d);

  // the pairs (structure of arrays) and their history, on lanes 0-7 of staggered_array.hpp (the
  // force loop's per-pair scratch takes 8-15); each array keeps its storage, and so its lane,
  // across builds
  StaggeredArray<std::uint32_t> first_ = staggered<std::uint32_t>(0);
  StaggeredArray<std::uint32_t> second_ = staggered<std::uint32_t>(1);
  StaggeredArray<double> reduced_mass_ = staggered<double>(2);
  StaggeredArray<double> radius_i_ = staggered<double>(3), radius_j_ = staggered<double>(4);
  StaggeredArray<double> h0_ = staggered<double>(5), h1_ = staggered<double>(6);
  StaggeredArray<std::uint64_t> touching_ = staggered<std::uint64_t>(7);
  // positions of the build and the displacement limits
  std::vector<double> x_ref_, y_ref_, limit_sq_;
  double skin_;
  RebuildRule rule_;
  long builds_ = 0;
  std::uint64_t generation_ = 0;

  // cell list of the last build (grow-only scratch)
  Grid grid_;
  std::vector<std::uint32_t> cell_start_, cell_items_, cell_of_;
  std::vector<std::uint32_t> candidates_, pair_count_;
  std::vector<double> sorted_x_, sorted_y_, sorted_r_; // positions, radii in cell order
  std::vector<unsigned char> touches_;                 // touching_first's flags
  // needs_rebuild's scratch: the largest squared displacement in each block of check_block
  // discs (from the first mobile one) that are not alone
  static constexpr std::size_t check_block = 64;
  mutable std::vector<double> block_largest_;
  // each disc's partners in the list (the local rule's test), in rows by disc
  std::vector<std::uint32_t> partner_start_, partners_;
  // previous list, for the history carry-over
  std::size_t n_old_ = 0;
  // (the same lanes as the arrays they swap with)
  StaggeredArray<std::uint32_t> old_first_ = staggered<std::uint32_t>(0);
  StaggeredArray<std::uint32_t> old_second_ = staggered<std::uint32_t>(1);
  std::vector<std::uint32_t> old_row_start_, old_by_row_;
  StaggeredArray<double> old_h0_ = staggered<double>(5), old_h1_ = staggered<double>(6);
  StaggeredArray<std::uint64_t> old_touching_ = staggered<std::uint64_t>(7);
};

} // namespace sandpile::dem
