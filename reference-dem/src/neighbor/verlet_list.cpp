// The Verlet pair list, built with a cell list, with per-pair contact history: the build (the
// cells, the pairs within the cutoff + skin in a fixed order, the touching pairs first, the
// history carried over from the previous list). When to rebuild is rebuild_rule.cpp; the list's
// checkpoint state is list_state.cpp.
#include "neighbor/verlet_list.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

} // namespace sandpile::dem
