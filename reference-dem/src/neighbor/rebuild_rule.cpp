// When the Verlet list must be rebuilt (VerletList's rebuild rule): the displacement limit of
// each disc, set at a build (skin/2, or half the gap M for a disc alone), and the test of the
// displacements since that build, global (any disc beyond its limit) or local (a listed pair or
// an unlisted one that may have closed).
#include "neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>

namespace sandpile::dem {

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

} // namespace sandpile::dem
