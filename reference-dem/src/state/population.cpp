// The discs and their pair list kept consistent through insertions and removals.
#include "state/population.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "model/parameters.hpp"
#include "timing/phase_clock.hpp"

#include <sandpile/disc.hpp>
#include <sandpile/pile_rule.hpp>

namespace sandpile::dem {

void Population::build_floor(int n)
{
  for (int k = 0; k < n; ++k) {
    const double x = -0.5 * (n - 1) + k;
    discs_.add(next_id_++, 1, x, 0.0, 1.0, sandpile::disc_mass(0.5));
  }
  discs_.n_fixed = discs_.size();
}

std::size_t Population::add(double x, double y, double vx, double vy, double omega, double diameter,
                            int type)
{
  if (!(diameter > 0.0) || diameter > 1.0 + 1e-12)
    throw ConfigError("disc diameter " + std::to_string(diameter) + " is not in (0, 1]");
  std::size_t k = discs_.add(next_id_++, type, x, y, diameter, sandpile::disc_mass(0.5 * diameter));
  discs_.vx[k] = vx;
  discs_.vy[k] = vy;
  discs_.omega[k] = omega;
  if (!old_of_new_.empty()) old_of_new_.push_back(std::numeric_limits<std::size_t>::max());
  rebuild_pending_ = true;
  return k;
}

std::size_t Population::insert_queued()
{
  if (!insert_pending_) return none;
  insert_pending_ = false;
  // A release position inside another disc (T too short for the free fall to clear the
  // previous disc, g T^2 / 2 < 1) is counted, as the LAMMPS feed fix warns about it.
  const double r = 0.5 * pending_.diameter;
  for (std::size_t k = 0; k < discs_.size(); ++k)
    if (sandpile::touches(discs_.x[k], discs_.y[k], discs_.radius[k], pending_.x, pending_.y, r)) {
      ++counters_.overlaps;
      break;
    }
  const std::size_t k =
      add(pending_.x, pending_.y, 0.0, 0.0, 0.0, pending_.diameter, pending_.type);
  ++counters_.fed;
  return k;
}

std::vector<std::size_t> Population::remove_below(double y)
{
  bool any = false;
  for (std::size_t k = discs_.n_fixed; k < discs_.size(); ++k)
    if (discs_.y[k] < y) any = true;
  if (!any) return {};
  std::vector<char> keep(discs_.size(), 1);
  for (std::size_t k = discs_.n_fixed; k < discs_.size(); ++k)
    if (discs_.y[k] < y) {
      keep[k] = 0;
      ++counters_.removed;
    }
  std::vector<std::size_t> old_of_new = discs_.compact(keep);
  // compose with a pending map (if the list has not been rebuilt since the last removal)
  std::vector<std::size_t> list_map = old_of_new;
  if (!old_of_new_.empty())
    for (auto &o : list_map) o = old_of_new_[o];
  old_of_new_ = std::move(list_map);
  rebuild_pending_ = true;
  return old_of_new;
}

std::vector<std::size_t> Population::renumber_spatially()
{
  const std::size_t n = discs_.size(), n_fixed = discs_.n_fixed;
  if (n - n_fixed < 2) return {};
  double xmin = discs_.x[n_fixed], xmax = xmin, ymin = discs_.y[n_fixed], ymax = ymin;
  bool in_range = true;
  for (std::size_t k = n_fixed; k < n; ++k) {
    xmin = std::min(xmin, discs_.x[k]), xmax = std::max(xmax, discs_.x[k]);
    ymin = std::min(ymin, discs_.y[k]), ymax = std::max(ymax, discs_.y[k]);
    in_range = in_range && std::fabs(discs_.x[k]) <= 1e300 && std::fabs(discs_.y[k]) <= 1e300;
  }
  // a diverged run keeps its order: the list build that follows stops it with a message
  if (!in_range) return {};
  // unit cells (the largest diameter); a few far-flung discs (one falling from H = 110 above a
  // narrow pile) must not blow up the grid: at most ~16 cells per disc
  double cell = 1.0;
  const double max_cells = std::max(16.0 * static_cast<double>(n - n_fixed), 4096.0);
  while (((xmax - xmin) / cell + 1.0) * ((ymax - ymin) / cell + 1.0) > max_cells) cell *= 2.0;
  const double inv_cell = 1.0 / cell;
  const auto ncx = static_cast<std::size_t>((xmax - xmin) * inv_cell) + 1;
  const auto ncy = static_cast<std::size_t>((ymax - ymin) * inv_cell) + 1;
  cell_of_.resize(n);
  cell_start_.assign(ncx * ncy + 1, 0);
  for (std::size_t k = n_fixed; k < n; ++k) {
    const std::size_t cx =
        std::min(ncx - 1, static_cast<std::size_t>((discs_.x[k] - xmin) * inv_cell));
    const std::size_t cy =
        std::min(ncy - 1, static_cast<std::size_t>((discs_.y[k] - ymin) * inv_cell));
    cell_of_[k] = static_cast<std::uint32_t>(cx + ncx * cy);
    ++cell_start_[cell_of_[k] + 1];
  }
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) cell_start_[c + 1] += cell_start_[c];
  std::vector<std::size_t> order(n);
  bool moved = false;
  for (std::size_t k = 0; k < n_fixed; ++k) order[k] = k;
  for (std::size_t k = n_fixed; k < n; ++k) {
    const std::size_t to = n_fixed + cell_start_[cell_of_[k]]++;
    order[to] = k;
    moved = moved || to != k;
  }
  if (!moved) return {};
  discs_.reorder(order);
  // the list's map: new index -> index at the last build (SIZE_MAX for a disc added since)
  const std::size_t none_since = std::numeric_limits<std::size_t>::max();
  const std::size_t n_build = list_.discs_at_build();
  std::vector<std::size_t> list_map(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t c = order[k];
    list_map[k] = !old_of_new_.empty() ? old_of_new_[c] : c < n_build ? c : none_since;
  }
  old_of_new_ = std::move(list_map);
  rebuild_pending_ = true;
  return order;
}

std::vector<std::size_t> Population::update_pairs()
{
  {
    const PhaseTimer timer(Phase::list_check);
    if (pairs_current()) return {};
  }
  const PhaseTimer timer(Phase::list_build);
  std::vector<std::size_t> renumbered;
  if (order_ == Order::spatial) renumbered = renumber_spatially();
  list_.build(discs_, old_of_new_);
  old_of_new_.clear();
  rebuild_pending_ = false;
  return renumbered;
}

void Population::write_state(BinaryWriter &w) const
{
  discs_.write_state(w);
  list_.write_state(w);
  w.put<std::int64_t>(next_id_);
  w.put<std::uint8_t>(rebuild_pending_);
  w.put(old_of_new_);
}

void Population::read_state(BinaryReader &r)
{
  discs_.read_state(r);
  list_.read_state(r, discs_);
  next_id_ = r.get<std::int64_t>();
  rebuild_pending_ = r.get<std::uint8_t>() != 0;
  r.get(old_of_new_);
  const std::size_t n = discs_.size();
  if (!old_of_new_.empty() && old_of_new_.size() != n)
    r.fail("the index map of the last removal has " + std::to_string(old_of_new_.size()) +
           " entries for " + std::to_string(n) + " discs");
}

void Population::write_counters(BinaryWriter &w) const
{
  w.put<std::int64_t>(counters_.initial);
  w.put<std::int64_t>(counters_.fed);
  w.put<std::int64_t>(counters_.removed);
  w.put<std::int64_t>(counters_.overlaps);
  list_.write_run(w);
}

void Population::read_counters(BinaryReader &r)
{
  counters_.initial = r.get<std::int64_t>();
  counters_.fed = r.get<std::int64_t>();
  counters_.removed = r.get<std::int64_t>();
  counters_.overlaps = r.get<std::int64_t>();
  list_.read_run(r);
}

void Population::write_queue(BinaryWriter &w) const
{
  w.put<std::uint8_t>(insert_pending_);
  w.put(pending_);
}

void Population::read_queue(BinaryReader &r)
{
  insert_pending_ = r.get<std::uint8_t>() != 0;
  pending_ = r.get<FedDisc>();
  if (insert_pending_ && !(std::fabs(pending_.x) <= 1e300 && std::fabs(pending_.y) <= 1e300 &&
                           pending_.diameter > 0.0 && pending_.diameter <= 1.0))
    r.fail("the queued disc (x " + number_text(pending_.x) + ", y " + number_text(pending_.y) +
           ", diameter " + number_text(pending_.diameter) + ") is not a disc this run can insert");
}

void Population::start_from_saved(const BinaryReader &r)
{
  list_.start_from(discs_, r);
  rebuild_pending_ = true;
}

} // namespace sandpile::dem
