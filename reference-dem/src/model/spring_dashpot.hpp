// Physics helpers of the linear spring-dashpot of both contact laws: restitution <-> damping,
// collision time -> time step.
//
// Per unit reduced mass the normal relative motion obeys  delta'' = -k_n delta - eta delta',
// so everything below depends on k_n and eta only (the m_r scaling cancels).
#pragma once

namespace sandpile::dem {

struct SpringDashpot {
  double k_n, eta;

  double natural_frequency() const; // omega_0 = sqrt(k_n)
  double damping_ratio() const;     // zeta = eta / (2 sqrt(k_n))
  double damped_frequency() const;  // omega_d = omega_0 sqrt(1 - zeta^2)
  // Restitution of the full linear contact (force allowed to pull at the end):
  // e = exp(-pi zeta / sqrt(1 - zeta^2)); duration pi / omega_d.
  double restitution_linear() const;
  double collision_time_linear() const;
  // With the paper's Theta (no attractive force) the contact ends when the total force
  // k_n delta + eta delta' first vanishes, at omega_d t* = pi - atan(2 zeta sqrt(1-zeta^2) /
  // (1 - 2 zeta^2)) (zeta < 1/sqrt 2), and e = |delta'(t*)| / v0.
  double restitution_with_cut() const;
  double collision_time_with_cut() const;
  // Damping that gives restitution e for the full linear contact (inverse of
  // restitution_linear): zeta = -ln e / sqrt(pi^2 + ln^2 e), eta = 2 zeta sqrt(k_n).
  static double damping_for_restitution(double e, double k_n);
  // A time step resolving the collision with `steps_per_collision` steps.
  double time_step(double steps_per_collision) const;
};

} // namespace sandpile::dem
