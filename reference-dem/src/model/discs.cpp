// The discs, structure of arrays: floor first, mobile discs in insertion order.
#include "model/discs.hpp"

#include "model/parameters.hpp"

#include <sandpile/disc.hpp>

namespace sandpile::dem {

namespace {
template <class F> void for_each_array(Discs &d, F &&f)
{
  f(d.x), f(d.y), f(d.vx), f(d.vy), f(d.omega), f(d.fx), f(d.fy), f(d.torque);
  f(d.vx_prev), f(d.vy_prev), f(d.ax_prev), f(d.ay_prev), f(d.alpha_prev);
  f(d.radius), f(d.mass), f(d.inv_mass), f(d.inv_inertia), f(d.id), f(d.type);
}
} // namespace

void Discs::reserve(std::size_t n)
{
  for_each_array(*this, [n](auto &v) { v.reserve(n); });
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

} // namespace sandpile::dem
