// The discs, structure of arrays: floor first, then the mobile discs.
#include "model/discs.hpp"

#include <algorithm>
#include <limits>
#include <numeric>
#include <utility>

#include "model/parameters.hpp"

#include <sandpile/disc.hpp>

namespace sandpile::dem {

namespace {
// Every array of the discs, in the order of their declaration (and of the checkpoint).
template <class D, class F> void for_each_array(D &d, F &&f)
{
  f(d.x), f(d.y), f(d.vx), f(d.vy), f(d.omega), f(d.fx), f(d.fy), f(d.torque);
  f(d.vx_prev), f(d.vy_prev), f(d.ax_prev), f(d.ay_prev), f(d.alpha_prev);
  f(d.radius), f(d.mass), f(d.inv_mass), f(d.inv_inertia), f(d.id), f(d.type);
}
} // namespace

// Each array gets room for 16 elements more than asked: the arrays, allocated one after the other,
// then start 144 bytes apart modulo 4 KiB instead of 16 (malloc's header). With 16, a 64-byte
// vector load of one array in the integrator's loop overlaps, modulo 4 KiB, the stores of the
// iteration before to the neighbouring arrays, and the CPU holds the load back as if it read
// them (4K aliasing): paper mode's AB2 step took 20 % of a step on AMD Zen 4 instead of 5 %
// (docs/performance-log.md). Only the addresses change, not one result.
void Discs::reserve(std::size_t n)
{
  constexpr std::size_t stagger = 16;
  for_each_array(*this, [n](auto &v) { v.reserve(n + stagger); });
}

void Discs::resize(std::size_t n)
{
  for_each_array(*this, [n](auto &v) { v.resize(n); });
}

std::size_t Discs::add(long disc_id, int disc_type, double px, double py, double diameter,
                       double mass_value)
{
  std::size_t k = size();
  resize(k + 1);
  x[k] = px;
  y[k] = py;
  double r = 0.5 * diameter;
  radius[k] = r;
  mass[k] = mass_value;
  inv_mass[k] = 1.0 / mass_value;
  inv_inertia[k] = 1.0 / sandpile::disc_inertia(mass_value, r);
  id[k] = disc_id;
  type[k] = disc_type;
  return k;
}

std::vector<std::size_t> Discs::compact(const std::vector<char> &keep)
{
  std::vector<std::size_t> old_of_new;
  old_of_new.reserve(size());
  for (std::size_t k = 0; k < size(); ++k)
    if (keep[k]) old_of_new.push_back(k);
  for_each_array(*this, [&](auto &v) {
    for (std::size_t n = 0; n < old_of_new.size(); ++n) v[n] = v[old_of_new[n]];
    v.resize(old_of_new.size());
  });
  return old_of_new;
}

void Discs::reorder(const std::vector<std::size_t> &old_of_new)
{
  for_each_array(*this, [&old_of_new](auto &v) {
    auto scratch = v;
    for (std::size_t n = 0; n < old_of_new.size(); ++n) v[n] = scratch[old_of_new[n]];
  });
}

std::vector<std::size_t> Discs::in_id_order() const
{
  std::vector<std::size_t> order(size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (!std::is_sorted(id.begin(), id.end()))
    std::sort(order.begin(), order.end(),
              [this](std::size_t a, std::size_t b) { return id[a] < id[b]; });
  return order;
}

void Discs::write_state(BinaryWriter &w) const
{
  w.put<std::uint64_t>(n_fixed);
  for_each_array(*this, [&w](const auto &v) { w.put(v); });
}

void Discs::read_state(BinaryReader &r)
{
  n_fixed = r.get<std::uint64_t>();
  for_each_array(*this, [&r](auto &v) { r.get(v); });
  for_each_array(*this, [this, &r](const auto &v) {
    if (v.size() != x.size()) r.fail("disc arrays of unequal length");
  });
  if (n_fixed > size()) r.fail("more floor discs than discs");
  constexpr double max_coordinate = 1e300;
  const double any = std::numeric_limits<double>::max();
  const double tiny = std::numeric_limits<double>::min();
  r.check_range(x, "disc", "x", -max_coordinate, max_coordinate);
  r.check_range(y, "disc", "y", -max_coordinate, max_coordinate);
  const std::pair<const std::vector<double> *, const char *> rates[] = {
      {&vx, "vx"},
      {&vy, "vy"},
      {&omega, "omega"},
      {&fx, "fx"},
      {&fy, "fy"},
      {&torque, "torque"},
      {&vx_prev, "vx_prev"},
      {&vy_prev, "vy_prev"},
      {&ax_prev, "ax_prev"},
      {&ay_prev, "ay_prev"},
      {&alpha_prev, "alpha_prev"}};
  for (const auto &[v, name] : rates) r.check_range(*v, "disc", name, -any, any);
  r.check_range(radius, "disc", "radius", tiny, 0.5);
  r.check_range(mass, "disc", "mass", tiny, any);
  r.check_range(inv_mass, "disc", "inv_mass", tiny, any);
  r.check_range(inv_inertia, "disc", "inv_inertia", tiny, any);
}

} // namespace sandpile::dem
