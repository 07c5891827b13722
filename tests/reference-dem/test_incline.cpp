// Coulomb threshold: a non-rotating disc (infinite moment of inertia: a block) resting on top
// of a fixed disc, gravity tilted slowly from vertical. Statics: the contact holds while
// k_t m_r |u_t| = m g sin(theta) <= mu m g cos(theta), i.e. until tan(theta) = mu.
#include <cmath>

#include <gtest/gtest.h>

#include "test_support.hpp"

using namespace sandpile::dem;
using namespace sandpile::dem::test;

namespace {
// Tilt gravity by `rate` radians per unit time; return tan(theta) when the block has slid
// 2e-3 along the surface (the elastic creep before sliding is m g sin(theta) / (k_t m_r) <= 5e-4).
double onset_tan(Mode mode, CoulombRule rule)
{
  Parameters p = bare_parameters(mode);
  p.coulomb = rule;
  p.gravity = 1.0;
  p.floor_discs = 1;
  p.duration = 100.0;
  Simulation sim(p);
  // settle on the top of the fixed disc (equilibrium overlap m g / (k_n m_r) = 2e-4)
  const std::size_t k = sim.add_disc(0.0, 1.0 - 2e-4, 0.0, 0.0, 0.0, 1.0);
  sim.discs().inv_inertia[k] = 0.0; // no rotation
  for (int s = 0; s < 500; ++s) sim.step();
  const double rate = 0.01; // quasi-static: the tangential period is ~0.1
  double theta = 0.0;
  while (sim.steps_done() < sim.total_steps()) {
    theta += rate * p.dt;
    sim.set_gravity_angle(theta);
    sim.step();
    if (std::fabs(sim.discs().x[k]) > 2e-3) return std::tan(theta);
  }
  return -1.0;
}
} // namespace

TEST(Incline, SlidingStartsAtTanThetaEqualsMu)
{
  // The onset angle is found to within the tilt per tangential relaxation (~1e-3 rad) plus the
  // time to slide 0.01 (accelerating from rest at ~(tan - mu) g: the margin 0.02 in tan covers
  // both).
  for (auto [mode, rule] :
       {std::pair{Mode::paper, CoulombRule::truncate}, std::pair{Mode::paper, CoulombRule::freeze},
        std::pair{Mode::lammps, CoulombRule::truncate}}) {
    const double t = onset_tan(mode, rule);
    EXPECT_NEAR(t, 0.5, 0.02) << to_string(mode) << " " << to_string(rule);
  }
}
