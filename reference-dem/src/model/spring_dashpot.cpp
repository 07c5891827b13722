// Physics of the linear spring-dashpot: restitution and damping, collision time and time step.
#include "model/spring_dashpot.hpp"

#include <cmath>

namespace sandpile::dem {

namespace {
constexpr double pi = 3.14159265358979323846;
} // namespace

double SpringDashpot::natural_frequency() const
{
  return std::sqrt(k_n);
}
double SpringDashpot::damping_ratio() const
{
  return eta / (2.0 * std::sqrt(k_n));
}
double SpringDashpot::damped_frequency() const
{
  double z = damping_ratio();
  return natural_frequency() * std::sqrt(1.0 - z * z);
}
double SpringDashpot::restitution_linear() const
{
  double z = damping_ratio();
  return std::exp(-pi * z / std::sqrt(1.0 - z * z));
}
double SpringDashpot::collision_time_linear() const
{
  return pi / damped_frequency();
}

double SpringDashpot::collision_time_with_cut() const
{
  // delta(t) = (v0/wd) e^{-z w0 t} sin(wd t); the force k delta + eta delta' vanishes where
  // tan(wd t) = -2 z sqrt(1-z^2) / (1 - 2 z^2), first root in (pi/2, pi) for z < 1/sqrt(2).
  double z = damping_ratio();
  double phase = pi - std::atan(2.0 * z * std::sqrt(1.0 - z * z) / (1.0 - 2.0 * z * z));
  return phase / damped_frequency();
}

double SpringDashpot::restitution_with_cut() const
{
  double z = damping_ratio();
  double w0 = natural_frequency();
  double wd = damped_frequency();
  double t = collision_time_with_cut();
  // delta'(t) / v0 = e^{-z w0 t} (cos wd t - z w0 / wd sin wd t)
  double rate = std::exp(-z * w0 * t) * (std::cos(wd * t) - z * w0 / wd * std::sin(wd * t));
  return std::fabs(rate);
}

double SpringDashpot::damping_for_restitution(double e, double k_n)
{
  double l = std::log(e);
  double z = -l / std::sqrt(pi * pi + l * l);
  return 2.0 * z * std::sqrt(k_n);
}

double SpringDashpot::time_step(double steps_per_collision) const
{
  return collision_time_with_cut() / steps_per_collision;
}

} // namespace sandpile::dem
