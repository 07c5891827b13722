// Pile membership, top and left/right kinetic energies (SPEC section 2).
//
// Contacts are found with a cell list: cells of side >= 2 r_max (the largest possible contact
// distance), so every contact partner of a disc lies in its own or one of the 8 neighbouring
// cells. Discs are bucketed with a counting sort, which keeps the test O(N).
#include <sandpile/pile.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sandpile {

namespace {

// The arrays of a view must hold positions a cell list can take.
void check_discs(const DiscView &s, const char *caller)
{
  for (std::size_t i = 0; i < s.n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
      throw std::invalid_argument(std::string(caller) + ": disc " + std::to_string(i) +
                                  " has a non-finite position");
    if (!(s.radius[i] > 0) || !std::isfinite(s.radius[i]))
      throw std::invalid_argument(std::string(caller) + ": disc " + std::to_string(i) +
                                  " has a radius that is not a positive finite number");
  }
}

} // namespace

DiscView view_of(const DiscState &s)
{
  const std::size_t n = s.x.size();
  auto need = [&](std::size_t size, const char *name, bool may_be_empty) {
    if (size != n && !(may_be_empty && size == 0))
      throw std::invalid_argument(std::string("measure_pile: DiscState.") + name + " has " +
                                  std::to_string(size) + " entries, x has " + std::to_string(n));
  };
  need(s.y.size(), "y", false);
  need(s.vx.size(), "vx", false);
  need(s.vy.size(), "vy", false);
  need(s.omega.size(), "omega", false);
  need(s.radius.size(), "radius", false);
  need(s.mass.size(), "mass", false);
  need(s.id.size(), "id", true);
  need(s.fixed.size(), "fixed", true);
  DiscView v = view_of_arrays(s, n);
  v.id = s.id.empty() ? nullptr : s.id.data();
  v.fixed = s.fixed.empty() ? nullptr : s.fixed.data();
  return v;
}

std::vector<char> pile_membership(const DiscState &s)
{
  return pile_membership(view_of(s));
}

namespace {

// The cell-list membership of a view that check_discs accepted.
std::vector<char> membership_of_checked(const DiscView &s)
{
  const std::size_t n = s.n;
  std::vector<char> in_pile(n, 0);
  if (n < 2) return in_pile;

  double xmin = s.x[0], xmax = s.x[0], ymin = s.y[0], ymax = s.y[0], rmax = 0;
  for (std::size_t i = 0; i < n; ++i) {
    xmin = std::min(xmin, s.x[i]);
    xmax = std::max(xmax, s.x[i]);
    ymin = std::min(ymin, s.y[i]);
    ymax = std::max(ymax, s.y[i]);
    rmax = std::max(rmax, s.radius[i]);
  }
  // Cell side >= the largest contact distance; enlarged if the box is so sparse (a disc far
  // away) that the grid would have many more cells than discs.
  if (!std::isfinite(xmax - xmin) || !std::isfinite(ymax - ymin))
    throw std::invalid_argument("measure_pile: positions span more than the range of a double");
  double cell = 2.0 * rmax;
  const double max_cells = 4.0 * static_cast<double>(n) + 16.0;
  while (((xmax - xmin) / cell + 1.0) * ((ymax - ymin) / cell + 1.0) > max_cells) cell *= 2.0;
  const auto nx = static_cast<std::size_t>((xmax - xmin) / cell) + 1;
  const auto ny = static_cast<std::size_t>((ymax - ymin) / cell) + 1;

  std::vector<std::size_t> cell_of(n), start(nx * ny + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto cx = std::min(nx - 1, static_cast<std::size_t>((s.x[i] - xmin) / cell));
    const auto cy = std::min(ny - 1, static_cast<std::size_t>((s.y[i] - ymin) / cell));
    cell_of[i] = cy * nx + cx;
    ++start[cell_of[i] + 1];
  }
  for (std::size_t c = 0; c < nx * ny; ++c) start[c + 1] += start[c];
  // Discs copied in cell order (x, y, r, fixed, original index), so each cell is contiguous.
  struct Disc {
    double x, y, r;
    std::size_t index;
    bool fixed;
  };
  std::vector<Disc> sorted(n);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      sorted[fill[cell_of[i]]++] = Disc{s.x[i], s.y[i], s.radius[i], i, s.is_fixed(i)};
  }
  auto test_pair = [&](const Disc &a, const Disc &b) {
    if (a.fixed && b.fixed) return;
    if (touches(a.x, a.y, a.r, b.x, b.y, b.r)) {
      if (!a.fixed) in_pile[a.index] = 1;
      if (!b.fixed) in_pile[b.index] = 1;
    }
  };
  // Half stencil: each pair of cells once (same cell, right, and the three cells above).
  for (std::size_t cy = 0; cy < ny; ++cy)
    for (std::size_t cx = 0; cx < nx; ++cx) {
      const std::size_t c = cy * nx + cx;
      for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
        for (std::size_t l = k + 1; l < start[c + 1]; ++l) test_pair(sorted[k], sorted[l]);
        auto with_cell = [&](std::size_t other) {
          for (std::size_t l = start[other]; l < start[other + 1]; ++l)
            test_pair(sorted[k], sorted[l]);
        };
        if (cx + 1 < nx) with_cell(c + 1);
        if (cy + 1 < ny) {
          const std::size_t up = c + nx;
          if (cx > 0) with_cell(up - 1);
          with_cell(up);
          if (cx + 1 < nx) with_cell(up + 1);
        }
      }
    }
  return in_pile;
}

PileObservables observables_of_checked(const DiscView &s, const std::vector<char> &in_pile,
                                       double strip_half_width)
{
  if (in_pile.size() != s.n)
    throw std::invalid_argument("pile_observables: membership of " +
                                std::to_string(in_pile.size()) + " discs for " +
                                std::to_string(s.n) + " discs");
  PileObservables obs{0.0, 0.0, 0.0, 0.0, 0, 0};
  bool have_top = false;
  for (std::size_t i = 0; i < in_pile.size(); ++i) {
    if (!in_pile[i]) continue;
    ++obs.n_pile;
    const long id = s.disc_id(i);
    if (!have_top || is_higher_top(s.y[i], id, obs.y_top, obs.top_id)) {
      obs.x_top = s.x[i];
      obs.y_top = s.y[i];
      obs.top_id = id;
      have_top = true;
    }
    const double kinetic = s.kinetic_energy(i);
    if (left_of_strip(s.x[i], strip_half_width)) obs.K_l += kinetic;
    if (right_of_strip(s.x[i], strip_half_width)) obs.K_r += kinetic;
  }
  return obs;
}

} // namespace

std::vector<char> pile_membership(const DiscView &s)
{
  check_discs(s, "measure_pile");
  return membership_of_checked(s);
}

void pile_membership_from_pairs(const DiscView &s, const std::uint32_t *first,
                                const std::uint32_t *second, std::size_t n_pairs,
                                std::vector<char> &in_pile)
{
  in_pile.assign(s.n, 0);
  for (std::size_t p = 0; p < n_pairs; ++p) {
    const std::uint32_t i = first[p], j = second[p];
    if (i >= s.n || j >= s.n)
      throw std::invalid_argument("pile_membership_from_pairs: pair " + std::to_string(p) +
                                  " names a disc beyond the " + std::to_string(s.n) + " discs");
    if (touches(s.x[i], s.y[i], s.radius[i], s.x[j], s.y[j], s.radius[j])) {
      if (!s.is_fixed(i)) in_pile[i] = 1;
      if (!s.is_fixed(j)) in_pile[j] = 1;
    }
  }
}

PileObservables measure_pile(const DiscState &s, double strip_half_width)
{
  return measure_pile(view_of(s), strip_half_width);
}

PileObservables measure_pile(const DiscView &s, double strip_half_width)
{
  check_discs(s, "measure_pile"); // once, for the membership and the sums
  return observables_of_checked(s, membership_of_checked(s), strip_half_width);
}

PileObservables pile_observables(const DiscState &s, const std::vector<char> &in_pile,
                                 double strip_half_width)
{
  return pile_observables(view_of(s), in_pile, strip_half_width);
}

PileObservables pile_observables(const DiscView &s, const std::vector<char> &in_pile,
                                 double strip_half_width)
{
  check_discs(s, "measure_pile");
  return observables_of_checked(s, in_pile, strip_half_width);
}

} // namespace sandpile
