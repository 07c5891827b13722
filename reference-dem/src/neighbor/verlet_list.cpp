// The Verlet pair list, built with a cell list, with per-pair contact history.
#include "neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

namespace sandpile::dem {

void VerletList::build(const Discs &d, const std::vector<std::size_t> &old_of_new)
{
  ++builds_;
  ++generation_;
  keep_previous_list();
  x_ref_.assign(d.x.begin(), d.x.end());
  y_ref_.assign(d.y.begin(), d.y.end());
  if (d.size() == 0) {
    limit_sq_.clear();
    return;
  }
  bin_discs(d, d.x, d.y);
  find_pairs(d, old_of_new);
  touching_first(d);
  set_displacement_limits(d);
  if (rule_ == RebuildRule::local) list_partners(d.size());
}

void VerletList::list_partners(std::size_t n)
{
  partner_start_.assign(n + 1, 0);
  for (std::size_t p = 0; p < first_.size(); ++p)
    ++partner_start_[first_[p] + 1], ++partner_start_[second_[p] + 1];
  for (std::size_t k = 0; k < n; ++k) partner_start_[k + 1] += partner_start_[k];
  partners_.resize(2 * first_.size());
  std::vector<std::uint32_t> &fill = pair_count_;
  fill.assign(partner_start_.begin(), partner_start_.end() - 1);
  for (std::size_t p = 0; p < first_.size(); ++p) {
    partners_[fill[first_[p]]++] = second_[p];
    partners_[fill[second_[p]]++] = first_[p];
  }
}

void VerletList::keep_previous_list()
{
  // The previous list, for the history carry-over, indexed by first disc (counting sort; it is
  // sorted by first only within each of its two parts).
  n_old_ = x_ref_.size();
  old_first_.swap(first_);
  old_second_.swap(second_);
  old_h0_.swap(h0_);
  old_h1_.swap(h1_);
  old_touching_.swap(touching_);
  old_row_start_.assign(n_old_ + 1, 0);
  for (std::uint32_t i : old_first_) ++old_row_start_[i + 1];
  for (std::size_t k = 0; k < n_old_; ++k) old_row_start_[k + 1] += old_row_start_[k];
  old_by_row_.resize(old_first_.size());
  std::vector<std::uint32_t> &fill = pair_count_;
  fill.assign(old_row_start_.begin(), old_row_start_.end() - 1);
  for (std::size_t p = 0; p < old_first_.size(); ++p)
    old_by_row_[fill[old_first_[p]]++] = static_cast<std::uint32_t>(p);
  first_.clear();
  second_.clear();
  reduced_mass_.clear();
  radius_i_.clear();
  radius_j_.clear();
  h0_.clear();
  h1_.clear();
  touching_.clear();
}

// The cell binning of libsandpile's pile_membership (the analysis's cell list) is not shared:
// this one is the list build's hot part and its own in every detail that decides the pair order
// (cells of 2 r_max + skin, up to 16 cells per disc, x * 1/cell instead of x / cell, uint32
// indices, positions copied in cell order for the pair search). The pair order is the order in
// which contact forces are summed, so a shared binning would change the trajectories' last bits
// (and the series), and a common interface would cost the hot loop its flat uint32 arrays.
void VerletList::bin_discs(const Discs &d, const std::vector<double> &x,
                           const std::vector<double> &y)
{
  const std::size_t n = d.size();
  Grid &g = grid_;
  g.xmin = x[0];
  g.ymin = y[0];
  double xmax = x[0], ymax = y[0];
  g.rmax = 0.0;
  bool in_range = true;
  for (std::size_t k = 0; k < n; ++k) {
    g.xmin = std::min(g.xmin, x[k]);
    xmax = std::max(xmax, x[k]);
    g.ymin = std::min(g.ymin, y[k]);
    ymax = std::max(ymax, y[k]);
    g.rmax = std::max(g.rmax, d.radius[k]);
    in_range = in_range && std::fabs(x[k]) <= 1e300 && std::fabs(y[k]) <= 1e300;
  }
  // A diverged run (positions not finite, or so far apart that their span is not) would give
  // the grid a cell count that is not a number: stop with a message instead.
  if (!in_range)
    for (std::size_t k = 0; k < n; ++k)
      if (!(std::fabs(x[k]) <= 1e300 && std::fabs(y[k]) <= 1e300)) {
        char what[128];
        std::snprintf(what, sizeof what, "the run diverged: disc %ld is at (%g, %g)", d.id[k], x[k],
                      y[k]);
        throw std::runtime_error(what);
      }
  g.cell = 2.0 * g.rmax + skin_;
  // A few far-flung discs must not blow up the grid: cap the cell count at ~16 per disc.
  const double max_cells = std::max<double>(16.0 * static_cast<double>(n), 4096.0);
  while (((xmax - g.xmin) / g.cell + 1.0) * ((ymax - g.ymin) / g.cell + 1.0) > max_cells)
    g.cell *= 2.0;
  g.ncx = static_cast<std::size_t>((xmax - g.xmin) / g.cell) + 1;
  g.ncy = static_cast<std::size_t>((ymax - g.ymin) / g.cell) + 1;
  const std::size_t ncell = g.ncx * g.ncy;
  g.inv_cell = 1.0 / g.cell;

  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  cell_items_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t cx = std::min(g.ncx - 1, static_cast<std::size_t>((x[k] - g.xmin) * g.inv_cell));
    std::size_t cy = std::min(g.ncy - 1, static_cast<std::size_t>((y[k] - g.ymin) * g.inv_cell));
    cell_of_[k] = static_cast<std::uint32_t>(cx + g.ncx * cy);
    ++cell_start_[cell_of_[k] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  // counting sort, disc order kept inside a cell; positions and radii copied in cell order so
  // that the pair search reads each row of 3 cells as one contiguous run
  std::vector<std::uint32_t> &fill = candidates_;
  fill.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t k = 0; k < n; ++k)
    cell_items_[fill[cell_of_[k]]++] = static_cast<std::uint32_t>(k);
  sorted_x_.resize(n);
  sorted_y_.resize(n);
  sorted_r_.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const std::uint32_t k = cell_items_[s];
    sorted_x_[s] = x[k];
    sorted_y_[s] = y[k];
    sorted_r_[s] = d.radius[k];
  }
}

void VerletList::find_pairs(const Discs &d, const std::vector<std::size_t> &old_of_new)
{
  const std::size_t n = d.size(), n_fixed = d.n_fixed, ncx = grid_.ncx, ncy = grid_.ncy;
  const double *sx = sorted_x_.data(), *sy = sorted_y_.data(), *sr = sorted_r_.data();
  const std::uint32_t *items = cell_items_.data(), *starts = cell_start_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t cx = cell_of_[i] % ncx;
    const std::size_t cy = cell_of_[i] / ncx;
    const double xi = d.x[i], yi = d.y[i], ri = d.radius[i];
    // partners k > i; a floor disc has no floor partner
    const std::uint32_t lowest =
        static_cast<std::uint32_t>(i < n_fixed ? std::max(i + 1, n_fixed) : i + 1);
    const std::size_t x_lo = cx > 0 ? cx - 1 : 0, x_hi = std::min(cx + 1, ncx - 1);
    const std::size_t y_lo = cy > 0 ? cy - 1 : 0, y_hi = std::min(cy + 1, ncy - 1);
    std::size_t scanned = 0;
    for (std::size_t yy = y_lo; yy <= y_hi; ++yy)
      scanned += starts[x_hi + 1 + ncx * yy] - starts[x_lo + ncx * yy];
    if (candidates_.size() < scanned) candidates_.resize(scanned);
    // Branch-free: every scanned disc is written, the count advances only for a partner (the
    // test is a coin flip for the branch predictor).
    std::uint32_t *cand = candidates_.data();
    std::size_t nc = 0;
    for (std::size_t yy = y_lo; yy <= y_hi; ++yy) {
      const std::uint32_t s_end = starts[x_hi + 1 + ncx * yy];
      for (std::uint32_t s = starts[x_lo + ncx * yy]; s < s_end; ++s) {
        const double dx = xi - sx[s], dy = yi - sy[s];
        const double cut = ri + sr[s] + skin_;
        cand[nc] = items[s];
        nc += static_cast<std::size_t>((items[s] >= lowest) & (dx * dx + dy * dy < cut * cut));
      }
    }
    // insertion sort: a handful of candidates
    for (std::size_t a = 1; a < nc; ++a)
      for (std::size_t b = a; b > 0 && cand[b - 1] > cand[b]; --b) std::swap(cand[b - 1], cand[b]);
    const std::size_t oi = old_of_new.empty() ? i : old_of_new[i];
    for (std::size_t c = 0; c < nc; ++c) {
      const std::uint32_t k = cand[c];
      first_.push_back(static_cast<std::uint32_t>(i));
      second_.push_back(k);
      reduced_mass_.push_back(d.mass[i] * d.mass[k] / (d.mass[i] + d.mass[k]));
      radius_i_.push_back(d.radius[i]);
      radius_j_.push_back(d.radius[k]);
      // a renumbering may have swapped the pair's order (the history is symmetric in i and j:
      // the slip and so u_t do not change sign when both n and t do)
      const std::size_t ok = old_of_new.empty() ? k : old_of_new[k];
      carry_history(std::min(oi, ok), std::max(oi, ok));
    }
  }
}

void VerletList::carry_history(std::size_t old_i, std::size_t old_j)
{
  // the history of the pair (old_i, old_j) of the previous list, or none (a new disc has the
  // old index SIZE_MAX)
  double a = 0.0, b = 0.0;
  std::uint64_t t = 0;
  if (old_i < n_old_ && old_j < n_old_) {
    for (std::uint32_t q = old_row_start_[old_i]; q < old_row_start_[old_i + 1]; ++q) {
      const std::uint32_t p = old_by_row_[q];
      if (old_second_[p] == old_j) {
        a = old_h0_[p];
        b = old_h1_[p];
        t = old_touching_[p];
        break;
      }
    }
  }
  h0_.push_back(a);
  h1_.push_back(b);
  touching_.push_back(t);
}

void VerletList::set_displacement_limits(const Discs &d)
{
  // M/2 for a mobile disc with nobody within the gap M (alone), skin/2 for the others
  // (needs_rebuild holds those to the rule of the two largest displacements). Cells are
  // >= 2 r_max + skin wide, so the 5 x 5 block around a disc holds every disc within
  // r_i + r_k + M, M = 2 r_max + 2 skin.
  const std::size_t n = d.size(), ncx = grid_.ncx, ncy = grid_.ncy;
  const double rmax = grid_.rmax;
  const double margin = 2.0 * rmax + 2.0 * skin_;
  pair_count_.assign(n, 0);
  for (std::size_t p = 0; p < first_.size(); ++p)
    ++pair_count_[first_[p]], ++pair_count_[second_[p]];
  limit_sq_.assign(n, 0.25 * skin_ * skin_);
  for (std::size_t i = d.n_fixed; i < n; ++i) {
    if (pair_count_[i] != 0 || grid_.cell < 2.0 * rmax + skin_) continue;
    const std::size_t cx = cell_of_[i] % ncx;
    const std::size_t cy = cell_of_[i] / ncx;
    bool alone = true;
    for (std::size_t yy = (cy > 1 ? cy - 2 : 0); alone && yy <= std::min(cy + 2, ncy - 1); ++yy)
      for (std::size_t xx = (cx > 1 ? cx - 2 : 0); alone && xx <= std::min(cx + 2, ncx - 1); ++xx) {
        const std::size_t c = xx + ncx * yy;
        for (std::uint32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
          const std::uint32_t k = cell_items_[s];
          if (k == i) continue;
          const double dx = d.x[i] - d.x[k], dy = d.y[i] - d.y[k];
          const double reach = d.radius[i] + d.radius[k] + margin;
          if (dx * dx + dy * dy < reach * reach) {
            alone = false;
            break;
          }
        }
      }
    if (alone) limit_sq_[i] = 0.25 * margin * margin;
  }
}

void VerletList::touching_first(const Discs &d)
{
  // stable partition of the (first, second)-ordered pairs: touching at the build positions
  // first (the test of the force loop: rsq < (r_i + r_j)^2, bit for bit)
  const std::size_t np = first_.size();
  std::vector<std::uint32_t> &order = pair_count_;
  order.resize(np);
  std::vector<unsigned char> &touches = touches_;
  touches.resize(np);
  std::size_t n_touch = 0;
  for (std::size_t p = 0; p < np; ++p) {
    const std::uint32_t i = first_[p], j = second_[p];
    const double dx = d.x[i] - d.x[j], dy = d.y[i] - d.y[j];
    const double rsum = radius_i_[p] + radius_j_[p];
    touches[p] = dx * dx + dy * dy < rsum * rsum;
    n_touch += touches[p];
  }
  std::size_t next_touch = 0, next_apart = n_touch;
  for (std::size_t p = 0; p < np; ++p)
    order[touches[p] ? next_touch++ : next_apart++] = static_cast<std::uint32_t>(p);
  // in place through a copy, so that each array keeps its storage (and its lane)
  const auto permute = [&order, np](auto &v, auto &scratch) {
    scratch.assign(v.begin(), v.end());
    for (std::size_t q = 0; q < np; ++q) v[q] = scratch[order[q]];
  };
  permute(first_, old_first_); // the old list is not needed any more
  permute(second_, old_first_);
  permute(reduced_mass_, old_h0_);
  permute(radius_i_, old_h0_);
  permute(radius_j_, old_h0_);
  permute(h0_, old_h0_);
  permute(h1_, old_h0_);
  permute(touching_, old_touching_);
}

bool VerletList::needs_rebuild(const Discs &d) const
{
  if (d.size() != x_ref_.size() || d.size() != limit_sq_.size()) return true;
  const double *x = d.x.data(), *y = d.y.data(), *xr = x_ref_.data(), *yr = y_ref_.data();
  const double *lim = limit_sq_.data();
  const double half_skin_sq = 0.25 * skin_ * skin_;
  const auto displacement_sq = [&](std::size_t k) {
    const double dx = x[k] - xr[k], dy = y[k] - yr[k];
    return dx * dx + dy * dy;
  };
  // The largest squared displacement of the discs that are not alone, per block of
  // check_block discs: the passes below read only the blocks that hold a disc beyond skin/2.
  int over = 0;
  double largest = 0.0;
  const std::size_t n = d.size(), first = d.n_fixed;
  block_largest_.resize((n - first + check_block - 1) / check_block);
  for (std::size_t b = 0; b < block_largest_.size(); ++b) {
    const std::size_t begin = first + b * check_block, end = std::min(n, begin + check_block);
    double block = 0.0;
#pragma omp simd reduction(| : over) reduction(max : block)
    for (std::size_t k = begin; k < end; ++k) {
      const double d2 = displacement_sq(k);
      const bool alone = lim[k] > half_skin_sq;
      over |= alone & (d2 > lim[k]);
      block = std::max(block, alone ? 0.0 : d2);
    }
    block_largest_[b] = block;
    largest = std::max(largest, block);
  }
  if (over) return true;
  if (largest <= half_skin_sq) return false;
  if (rule_ == RebuildRule::local) {
    // every disc within M/2 (the global rule's sum below bounds each by the skin)
    const double half_margin = grid_.rmax + skin_;
    if (largest > half_margin * half_margin) return true;
  }
  // One disc beyond skin/2: the list still holds every touching pair while the two largest
  // displacements add up to less than the skin (an unlisted pair was at least skin apart). The
  // runner-up: the largest of the other blocks, and within the block of the (first) largest
  // disc the largest of its other discs.
  std::size_t b_largest = 0;
  while (block_largest_[b_largest] != largest) ++b_largest;
  double runner_up = 0.0;
  for (std::size_t b = 0; b < block_largest_.size(); ++b)
    if (b != b_largest) runner_up = std::max(runner_up, block_largest_[b]);
  const std::size_t begin = first + b_largest * check_block;
  bool seen = false;
  for (std::size_t k = begin; k < std::min(n, begin + check_block); ++k) {
    if (lim[k] > half_skin_sq) continue;
    const double d2 = displacement_sq(k);
    if (d2 == largest && !seen)
      seen = true;
    else
      runner_up = std::max(runner_up, d2);
  }
  // a margin of 1e-9 skin for the rounding of the squares and roots
  const bool global_closes = std::sqrt(largest) + std::sqrt(runner_up) > skin_ * (1.0 - 1e-9);
  // the local rule holds whenever the global one does: it tests only where that one fails
  if (!global_closes || rule_ == RebuildRule::global) return global_closes;
  return unlisted_pair_closes(d, largest);
}

bool VerletList::unlisted_pair_closes(const Discs &d, double largest_sq) const
{
  // For each disc a that moved more than skin/2 (few, mostly rolling down a slope), each disc b
  // not listed with it and not alone, within reach of it at the build: the pair closes (may
  // touch now) once D_a + D_b reaches its gap at the build, |x_a - x_b| - r_a - r_b. Discs
  // farther than 2 r_max + D_a + D_max at the build cannot close on a; the cells of the build
  // (at least 2 r_max + skin wide) are searched `rings` deep. Pairs of two discs within skin/2
  // cannot close (their gap is at least the skin); pairs with a disc alone neither (their gap is
  // at least M, both displacements at most M/2).
  const double *x = d.x.data(), *y = d.y.data(), *xr = x_ref_.data(), *yr = y_ref_.data();
  const double *lim = limit_sq_.data(), *r = d.radius.data();
  const double half_skin_sq = 0.25 * skin_ * skin_;
  const double d_max = std::sqrt(largest_sq);
  const std::size_t ncx = grid_.ncx, ncy = grid_.ncy;
  for (std::size_t a = d.n_fixed; a < d.size(); ++a) {
    if (block_largest_[(a - d.n_fixed) / check_block] <= half_skin_sq) {
      a += check_block - 1 - (a - d.n_fixed) % check_block; // no disc of this block is fast
      continue;
    }
    if (lim[a] > half_skin_sq) continue; // alone
    const double ax = x[a] - xr[a], ay = y[a] - yr[a];
    const double da_sq = ax * ax + ay * ay;
    if (da_sq <= half_skin_sq) continue;
    const double da = std::sqrt(da_sq);
    const double reach = 2.0 * grid_.rmax + da + d_max;
    const std::size_t rings = static_cast<std::size_t>(reach * grid_.inv_cell) + 1;
    if (rings > 2) return true; // a rare disc that fast: not worth searching farther
    const std::size_t cx = cell_of_[a] % ncx, cy = cell_of_[a] / ncx;
    const std::uint32_t *partner = partners_.data() + partner_start_[a];
    const std::uint32_t *partner_end = partners_.data() + partner_start_[a + 1];
    for (std::size_t yy = cy > rings ? cy - rings : 0; yy <= std::min(cy + rings, ncy - 1); ++yy)
      for (std::size_t xx = cx > rings ? cx - rings : 0; xx <= std::min(cx + rings, ncx - 1);
           ++xx) {
        const std::size_t c = xx + ncx * yy;
        for (std::uint32_t s = cell_start_[c]; s < cell_start_[c + 1]; ++s) {
          const std::uint32_t b = cell_items_[s];
          if (b == a || lim[b] > half_skin_sq) continue;
          if (std::find(partner, partner_end, b) != partner_end) continue;
          const double bx = x[b] - xr[b], by = y[b] - yr[b];
          const double db = std::sqrt(bx * bx + by * by);
          const double gx = xr[a] - xr[b], gy = yr[a] - yr[b];
          const double gap = std::sqrt(gx * gx + gy * gy) - r[a] - r[b];
          // a margin of 1e-9 skin for the rounding of the squares and roots
          if (da + db > gap - 1e-9 * skin_) return true;
        }
      }
  }
  return false;
}

void VerletList::write_state(BinaryWriter &w) const
{
  w.put(first_), w.put(second_), w.put(reduced_mass_);
  w.put(h0_), w.put(h1_);
  w.put(std::vector<std::uint8_t>(touching_.begin(), touching_.end())); // 0 or 1
  w.put(x_ref_), w.put(y_ref_), w.put(limit_sq_);
}

void VerletList::read_state(BinaryReader &r, const Discs &d)
{
  std::vector<std::uint32_t> first, second;
  std::vector<double> reduced_mass, h0, h1;
  std::vector<std::uint8_t> touching;
  std::vector<double> x_ref, y_ref, limit_sq;
  r.get(first), r.get(second), r.get(reduced_mass);
  r.get(h0), r.get(h1), r.get(touching);
  r.get(x_ref), r.get(y_ref), r.get(limit_sq);
  for (std::uint8_t t : touching)
    if (t > 1) r.fail("pair contact flag is not 0 or 1");
  const std::size_t np = first.size();
  for (std::size_t s : {second.size(), reduced_mass.size(), h0.size(), h1.size(), touching.size()})
    if (s != np) r.fail("pair arrays of unequal length");
  if (x_ref.size() != y_ref.size() || limit_sq.size() != x_ref.size())
    r.fail("reference positions of unequal length");
  // The pairs index the discs as they were at the build (x_ref holds their positions): after a
  // removal and before the rebuild, that is more discs than there are now.
  const std::size_t n_build = x_ref.size();
  for (std::size_t p = 0; p < np; ++p)
    if (first[p] >= n_build || second[p] >= n_build) r.fail("pair index out of range");
  const double any = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::min();
  constexpr double max_coordinate = 1e300;
  r.check_range(reduced_mass, "pair", "reduced_mass", tiny, any);
  r.check_range(h0, "pair", "history h0", -any, any);
  r.check_range(h1, "pair", "history h1", -any, any);
  r.check_range(x_ref, "disc", "x at the list build", -max_coordinate, max_coordinate);
  r.check_range(y_ref, "disc", "y at the list build", -max_coordinate, max_coordinate);
  r.check_range(limit_sq, "disc", "displacement limit", 0.0, any);

  ++generation_;
  first_.assign(first.begin(), first.end());
  second_.assign(second.begin(), second.end());
  reduced_mass_.assign(reduced_mass.begin(), reduced_mass.end());
  h0_.assign(h0.begin(), h0.end());
  h1_.assign(h1.begin(), h1.end());
  touching_.assign(touching.begin(), touching.end());
  x_ref_ = std::move(x_ref);
  y_ref_ = std::move(y_ref);
  limit_sq_ = std::move(limit_sq);
  // the radii as build() copies them; a list waiting for its rebuild after a removal indexes
  // discs that have moved or gone, and its radii are not read before the rebuild replaces them
  const std::size_t n = d.size();
  radius_i_.resize(first_.size());
  radius_j_.resize(first_.size());
  for (std::size_t p = 0; p < first_.size(); ++p) {
    radius_i_[p] = first_[p] < n ? d.radius[first_[p]] : 0.0;
    radius_j_[p] = second_[p] < n ? d.radius[second_[p]] : 0.0;
  }
  // the local rule's cells and partners, as the build made them (from the build positions); a
  // list waiting for its rebuild (other discs than at the build) needs none
  if (rule_ == RebuildRule::local && n == x_ref_.size() && n > 0) {
    bin_discs(d, x_ref_, y_ref_);
    list_partners(n);
  }
}

void VerletList::write_run(BinaryWriter &w) const
{
  w.put<std::int64_t>(builds_);
}

void VerletList::read_run(BinaryReader &r)
{
  builds_ = r.get<std::int64_t>();
}

void VerletList::start_from(const Discs &d, const BinaryReader &r)
{
  for (std::size_t p = 0; p < first_.size(); ++p)
    if (first_[p] >= d.size() || second_[p] >= d.size()) r.fail("pair index out of range");
  if (x_ref_.size() != d.size()) x_ref_ = d.x;
  if (y_ref_.size() != d.size()) y_ref_ = d.y;
}

} // namespace sandpile::dem
