// The discs and their pair list kept consistent through insertions and removals.
#include "state/population.hpp"

#include <limits>
#include <string>

#include "model/parameters.hpp"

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

void Population::update_pairs()
{
  if (pairs_current()) return;
  list_.build(discs_, old_of_new_);
  old_of_new_.clear();
  rebuild_pending_ = false;
}

} // namespace sandpile::dem
