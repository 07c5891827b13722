// Integrators against analytic solutions: free fall, a disc oscillating on a fixed disc
// (order of accuracy), energy conservation without damping.
#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

using namespace sandpile::dem;
using namespace sandpile::dem::test;

TEST(Integrators, FreeFallMatchesHalfGTSquared)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    Parameters p = bare_parameters(mode);
    p.gravity = 1.0;
    p.duration = 2.0;
    Simulation sim(p);
    sim.add_disc(0.0, 10.0, 0.0, 0.0, 0.0, 0.9);
    sim.run();
    const double t = 2.0, dt = p.dt;
    const long n = std::lround(t / dt);
    const double exact = 10.0 - 0.5 * t * t;
    // AB2 is exact for constant acceleration except for its Euler first step, which misses
    // g dt^2 / 2 once: y_n = y0 - g dt^2 (n^2 - 1) / 2. Velocity Verlet is exact.
    const double expected =
        mode == Mode::paper ? 10.0 - 0.5 * dt * dt * (double(n) * n - 1.0) : exact;
    EXPECT_NEAR(sim.discs().y[0], expected, 1e-11) << to_string(mode);
    EXPECT_NEAR(sim.discs().y[0], exact, 0.5 * dt * dt + 1e-11) << to_string(mode);
    EXPECT_NEAR(sim.discs().vy[0], -t, 1e-11) << to_string(mode);
  }
}

namespace {

// A disc of diameter 1 (mass 1) resting on one fixed floor disc (mass 1, m_r = 1/2), released
// 1e-4 above its equilibrium: s = y - y_eq obeys s'' = -(m_r/m)(k_n s + eta s'), an
// underdamped oscillation that never leaves the contact.
struct Oscillation {
  double y_eq, s0, gamma, omega;
  double s(double t) const
  {
    return s0 * std::exp(-gamma * t) * (std::cos(omega * t) + gamma / omega * std::sin(omega * t));
  }
};

Oscillation oscillation(double eta)
{
  const double k = 1.0e4, ratio = 0.5; // m_r / m
  Oscillation o{};
  o.y_eq = 1.0 - 1.0 / (k * ratio);
  o.s0 = 1e-4;
  o.gamma = 0.5 * ratio * eta;
  o.omega = std::sqrt(ratio * k - o.gamma * o.gamma);
  return o;
}

Parameters on_one_floor_disc(Mode mode, double dt, double eta, double duration)
{
  Parameters p = bare_parameters(mode);
  p.gravity = 1.0;
  p.floor_discs = 1;
  p.dt = dt;
  p.eta = eta;
  p.duration = duration;
  return p;
}

double oscillation_error(Mode mode, double dt, double eta = 1.0e2)
{
  const double t = 0.05;
  const Oscillation o = oscillation(eta);
  Simulation sim(on_one_floor_disc(mode, dt, eta, t));
  sim.add_disc(0.0, o.y_eq + o.s0, 0.0, 0.0, 0.0, 1.0);
  // largest error over the trajectory (a single instant can sit near a zero of the error)
  double worst = 0.0;
  while (sim.steps_done() < sim.total_steps()) {
    sim.step();
    worst = std::max(worst, std::fabs(sim.discs().y[1] - (o.y_eq + o.s(sim.time()))));
  }
  return worst;
}

} // namespace

TEST(Integrators, SecondOrderErrorRatioWhenDtHalves)
{
  // AB2 (paper mode) with damping, and velocity Verlet without damping: second order, each
  // halving of dt divides the error by 4 (3.5..4.5 leaves room for the next-order term at
  // dt = 1e-3, where omega dt = 0.066).
  for (auto [mode, eta] :
       {std::pair{Mode::paper, 1.0e2}, std::pair{Mode::paper, 0.0}, std::pair{Mode::lammps, 0.0}}) {
    const double e1 = oscillation_error(mode, 1e-3, eta);
    const double e2 = oscillation_error(mode, 5e-4, eta);
    const double e3 = oscillation_error(mode, 2.5e-4, eta);
    EXPECT_GT(std::fabs(e1 / e2), 3.5) << to_string(mode) << " e1=" << e1 << " e2=" << e2;
    EXPECT_LT(std::fabs(e1 / e2), 4.5) << to_string(mode);
    EXPECT_GT(std::fabs(e2 / e3), 3.5) << to_string(mode) << " e3=" << e3;
    EXPECT_LT(std::fabs(e2 / e3), 4.5) << to_string(mode);
    // and the solution itself is right: error well below the amplitude 1e-4
    EXPECT_LT(std::fabs(e1), 1e-6) << to_string(mode);
  }
}

TEST(Integrators, LammpsVerletIsFirstOrderWithVelocityDamping)
{
  // LAMMPS evaluates the damping force with the half-step velocity v(t + dt/2) at x(t + dt):
  // an O(dt) error in the force, so with eta > 0 velocity Verlet (fix nve/sphere +
  // pair granular) is first order: the error halves with dt (1.8..2.2).
  const double e1 = oscillation_error(Mode::lammps, 1e-3);
  const double e2 = oscillation_error(Mode::lammps, 5e-4);
  const double e3 = oscillation_error(Mode::lammps, 2.5e-4);
  EXPECT_GT(std::fabs(e1 / e2), 1.8) << "e1=" << e1 << " e2=" << e2;
  EXPECT_LT(std::fabs(e1 / e2), 2.2);
  EXPECT_GT(std::fabs(e2 / e3), 1.8) << "e3=" << e3;
  EXPECT_LT(std::fabs(e2 / e3), 2.2);
  EXPECT_LT(std::fabs(e1), 2e-6);
}

namespace {
double energy_drift(Mode mode, double dt)
{
  const double t = 1.0; // ~10 periods
  const Oscillation o = oscillation(0.0);
  Simulation sim(on_one_floor_disc(mode, dt, 0.0, t));
  sim.add_disc(0.0, o.y_eq + o.s0, 0.0, 0.0, 0.0, 1.0);
  auto energy = [&] {
    const Discs &d = sim.discs();
    const double delta = 1.0 - d.y[1];
    return sim.kinetic_energy() + sim.potential_energy() + 0.5 * 1.0e4 * 0.5 * delta * delta;
  };
  const double e0 = energy();
  double worst = 0.0;
  while (sim.steps_done() < sim.total_steps()) {
    sim.step();
    worst = std::max(worst, std::fabs(energy() - e0));
  }
  // relative to the oscillation energy (1/2) k m_r s0^2
  return worst / (0.5 * 1.0e4 * 0.5 * o.s0 * o.s0);
}
} // namespace

TEST(Integrators, EnergyConservedToSecondOrderWithoutDamping)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    const double d1 = energy_drift(mode, 1e-3);
    const double d2 = energy_drift(mode, 5e-4);
    // Velocity Verlet is symplectic: a bounded O(dt^2) energy error (ratio 4). AB2's
    // amplification factor for an oscillator is 1 + (omega dt)^4 / 4 per step, a secular drift
    // O(dt^3) over a fixed time, on top of the bounded O(dt^2) error of its Euler start: the
    // ratio lies between 4 and 8. Either way at least second order.
    EXPECT_LT(d1, 0.05) << to_string(mode);
    EXPECT_GT(d1 / d2, 3.5) << to_string(mode) << " d1=" << d1 << " d2=" << d2;
    EXPECT_LT(d1 / d2, mode == Mode::paper ? 8.5 : 4.5) << to_string(mode);
  }
}
