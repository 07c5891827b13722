// The model's disc (SPEC section 1): a uniform disc of areal density rho0 = 4/pi, so that a
// disc of diameter D has mass m = rho0 pi (D/2)^2 = D^2 and the largest disc (D = 1) mass 1;
// its moment of inertia about its centre is I = m r^2 / 2.
//
// The one home of the mass rule: the reference DEM gives its discs these masses, the dump
// reader takes them for a dump without a mass column, and the LAMMPS plugin's fix
// sandpile/feed gives them to the discs it inserts (its `density` keyword, default rho0,
// changes rho0). Header-only and free of any library, like pile_rule.hpp.
#pragma once

namespace sandpile {

// rho0 = 4/pi. In doubles (4/pi) * pi is exactly 4, so disc_mass(r) is exactly 4 r^2 = D^2.
inline constexpr double model_areal_density = 4.0 / 3.14159265358979323846;

// m = rho pi r^2, evaluated left to right (the order the plugin has always used).
inline double disc_mass(double radius, double areal_density = model_areal_density)
{
  return areal_density * 3.14159265358979323846 * radius * radius;
}

inline double disc_inertia(double mass, double radius)
{
  return 0.5 * mass * radius * radius;
}

} // namespace sandpile
