#include "neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sandpile::dem {

void VerletList::build(const Discs &d, const std::vector<std::size_t> &old_of_new)
{
  const std::size_t n = d.size();
  const std::size_t n_old = x_ref.size();
  ++builds;

  // Keep the previous list for the history carry-over.
  old_first_.swap(first);
  old_second_.swap(second);
  old_h0_.swap(h0);
  old_h1_.swap(h1);
  old_touching_.swap(touching);
  // old pairs by first disc (counting sort; the old list is sorted by first only within each
  // of its two parts)
  old_row_start_.assign(n_old + 1, 0);
  for (std::uint32_t i : old_first_) ++old_row_start_[i + 1];
  for (std::size_t k = 0; k < n_old; ++k) old_row_start_[k + 1] += old_row_start_[k];
  old_by_row_.resize(old_first_.size());
  {
    std::vector<std::uint32_t> &fill = pair_count_;
    fill.assign(old_row_start_.begin(), old_row_start_.end() - 1);
    for (std::size_t p = 0; p < old_first_.size(); ++p)
      old_by_row_[fill[old_first_[p]]++] = static_cast<std::uint32_t>(p);
  }
  first.clear();
  second.clear();
  reduced_mass.clear();
  radius_i.clear();
  radius_j.clear();
  h0.clear();
  h1.clear();
  touching.clear();

  x_ref.assign(d.x.begin(), d.x.end());
  y_ref.assign(d.y.begin(), d.y.end());
  if (n == 0) return;

  // Cell list over the bounding box; a cell is at least one cutoff wide so that all partners
  // of a disc lie in its own and the 8 surrounding cells.
  double xmin = d.x[0], xmax = d.x[0], ymin = d.y[0], ymax = d.y[0], rmax = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    xmin = std::min(xmin, d.x[k]);
    xmax = std::max(xmax, d.x[k]);
    ymin = std::min(ymin, d.y[k]);
    ymax = std::max(ymax, d.y[k]);
    rmax = std::max(rmax, d.radius[k]);
  }
  double cell = 2.0 * rmax + skin;
  // A few far-flung discs must not blow up the grid: cap the cell count at ~16 per disc.
  const double max_cells = std::max<double>(16.0 * static_cast<double>(n), 4096.0);
  while (((xmax - xmin) / cell + 1.0) * ((ymax - ymin) / cell + 1.0) > max_cells) cell *= 2.0;
  const std::size_t ncx = static_cast<std::size_t>((xmax - xmin) / cell) + 1;
  const std::size_t ncy = static_cast<std::size_t>((ymax - ymin) / cell) + 1;
  const std::size_t ncell = ncx * ncy;
  const double inv_cell = 1.0 / cell;

  cell_of_.resize(n);
  cell_start_.assign(ncell + 1, 0);
  cell_items_.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::size_t cx = std::min(ncx - 1, static_cast<std::size_t>((d.x[k] - xmin) * inv_cell));
    std::size_t cy = std::min(ncy - 1, static_cast<std::size_t>((d.y[k] - ymin) * inv_cell));
    cell_of_[k] = static_cast<std::uint32_t>(cx + ncx * cy);
    ++cell_start_[cell_of_[k] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  {
    // counting sort, disc order kept inside a cell; positions and radii copied in cell order so
    // that the scan below reads each row of 3 cells as one contiguous run
    std::vector<std::uint32_t> &fill = candidates_;
    fill.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
      cell_items_[fill[cell_of_[k]]++] = static_cast<std::uint32_t>(k);
    sorted_x_.resize(n);
    sorted_y_.resize(n);
    sorted_r_.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
      const std::uint32_t k = cell_items_[s];
      sorted_x_[s] = d.x[k];
      sorted_y_[s] = d.y[k];
      sorted_r_[s] = d.radius[k];
    }
  }

  const std::size_t n_fixed = d.n_fixed;
  const std::size_t no_disc = std::numeric_limits<std::size_t>::max();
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
        const double cut = ri + sr[s] + skin;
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
      first.push_back(static_cast<std::uint32_t>(i));
      second.push_back(k);
      reduced_mass.push_back(d.mass[i] * d.mass[k] / (d.mass[i] + d.mass[k]));
      radius_i.push_back(d.radius[i]);
      radius_j.push_back(d.radius[k]);
      double a = 0.0, b = 0.0;
      std::uint64_t t = 0;
      const std::size_t ok = old_of_new.empty() ? k : old_of_new[k];
      if (oi != no_disc && ok != no_disc && oi < n_old && ok < n_old) {
        for (std::uint32_t q = old_row_start_[oi]; q < old_row_start_[oi + 1]; ++q) {
          const std::uint32_t p = old_by_row_[q];
          if (old_second_[p] == ok) {
            a = old_h0_[p];
            b = old_h1_[p];
            t = old_touching_[p];
            break;
          }
        }
      }
      h0.push_back(a);
      h1.push_back(b);
      touching.push_back(t);
    }
  }
  touching_first(d);
  reserve_scratch();

  // Displacement limits: M/2 for a mobile disc with nobody within the gap M (alone), skin/2
  // for the others (needs_rebuild holds those to the rule of the two largest displacements).
  // Cells are >= 2 r_max + skin wide, so the 5 x 5 block around a disc holds every disc
  // within r_i + r_k + M, M = 2 r_max + 2 skin.
  const double margin = 2.0 * rmax + 2.0 * skin;
  pair_count_.assign(n, 0);
  for (std::size_t p = 0; p < first.size(); ++p) ++pair_count_[first[p]], ++pair_count_[second[p]];
  limit_sq.assign(n, 0.25 * skin * skin);
  for (std::size_t i = n_fixed; i < n; ++i) {
    if (pair_count_[i] != 0 || cell < 2.0 * rmax + skin) continue;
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
    if (alone) limit_sq[i] = 0.25 * margin * margin;
  }
}

void VerletList::touching_first(const Discs &d)
{
  // stable partition of the (first, second)-ordered pairs: touching at the build positions
  // first (the test of the force loop: rsq < (r_i + r_j)^2, bit for bit)
  const std::size_t np = first.size();
  std::vector<std::uint32_t> &order = pair_count_;
  order.resize(np);
  std::vector<unsigned char> &touches = touches_;
  touches.resize(np);
  std::size_t n_touch = 0;
  for (std::size_t p = 0; p < np; ++p) {
    const std::uint32_t i = first[p], j = second[p];
    const double dx = d.x[i] - d.x[j], dy = d.y[i] - d.y[j];
    const double rsum = radius_i[p] + radius_j[p];
    touches[p] = dx * dx + dy * dy < rsum * rsum;
    n_touch += touches[p];
  }
  std::size_t next_touch = 0, next_apart = n_touch;
  for (std::size_t p = 0; p < np; ++p)
    order[touches[p] ? next_touch++ : next_apart++] = static_cast<std::uint32_t>(p);
  const auto permute = [&order, np](auto &v, auto &scratch) {
    scratch.swap(v);
    v.resize(np);
    for (std::size_t q = 0; q < np; ++q) v[q] = scratch[order[q]];
  };
  permute(first, old_first_); // the old list is not needed any more
  permute(second, old_first_);
  permute(reduced_mass, old_h0_);
  permute(radius_i, old_h0_);
  permute(radius_j, old_h0_);
  permute(h0, old_h0_);
  permute(h1, old_h0_);
  permute(touching, old_touching_);
  mark_all_blocks();
}

bool VerletList::needs_rebuild(const Discs &d) const
{
  if (d.size() != x_ref.size() || d.size() != limit_sq.size()) return true;
  const double *x = d.x.data(), *y = d.y.data(), *xr = x_ref.data(), *yr = y_ref.data();
  const double *lim = limit_sq.data();
  const double half_skin_sq = 0.25 * skin * skin;
  int over = 0;
  double largest = 0.0; // largest squared displacement of a disc that is not alone
  const std::size_t n = d.size();
#pragma omp simd reduction(| : over) reduction(max : largest)
  for (std::size_t k = d.n_fixed; k < n; ++k) {
    const double dx = x[k] - xr[k], dy = y[k] - yr[k];
    const double d2 = dx * dx + dy * dy;
    const bool alone = lim[k] > half_skin_sq;
    over |= alone & (d2 > lim[k]);
    largest = std::max(largest, alone ? 0.0 : d2);
  }
  if (over) return true;
  if (largest <= half_skin_sq) return false;
  // One disc beyond skin/2: the list still holds every touching pair while the two largest
  // displacements add up to less than the skin (an unlisted pair was at least skin apart).
  std::size_t k_largest = n;
  double runner_up = 0.0;
  for (std::size_t k = d.n_fixed; k < n; ++k) {
    if (lim[k] > half_skin_sq) continue;
    const double dx = x[k] - xr[k], dy = y[k] - yr[k];
    const double d2 = dx * dx + dy * dy;
    if (d2 == largest && k_largest == n)
      k_largest = k;
    else
      runner_up = std::max(runner_up, d2);
  }
  // a margin of 1e-9 skin for the rounding of the squares and roots
  return std::sqrt(largest) + std::sqrt(runner_up) > skin * (1.0 - 1e-9);
}

} // namespace sandpile::dem
