// Head-on collisions of two free discs (no gravity, no floor).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "model/spring_dashpot.hpp"
#include "test_support.hpp"

using namespace sandpile::dem;
using namespace sandpile::dem::test;

namespace {

// Two discs approaching along x with relative speed v0; returns |v_rel after| / v0 once they
// have separated.
double head_on_restitution(Mode mode, double dt, double d1, double d2, double eta = 1.0e2)
{
  Parameters p = bare_parameters(mode);
  p.dt = dt;
  p.eta = eta;
  p.duration = 0.2;
  Simulation sim(p);
  const double v0 = 1.0;
  // start just apart: gap 1e-3 closes in a few steps
  const double gap = 1e-3;
  sim.add_disc(-0.5 * d1 - 0.5 * gap, 0.0, 0.5 * v0, 0.0, 0.0, d1);
  sim.add_disc(0.5 * d2 + 0.5 * gap, 0.0, -0.5 * v0, 0.0, 0.0, d2);
  sim.run();
  const Discs &d = sim.discs();
  EXPECT_GT(std::fabs(d.x[1] - d.x[0]), 0.5 * (d1 + d2)) << "discs still in contact";
  return (d.vx[1] - d.vx[0]) / v0;
}

} // namespace

TEST(Collision, AnalyticRestitutionOfTheseParameters)
{
  // zeta = eta / (2 sqrt(k_n)) = 0.5: full linear contact e = exp(-pi/sqrt 3) = 0.163; with the
  // paper's Theta the contact ends early, at wd t* = 2 pi / 3, where e = exp(-2 pi / (3 sqrt 3))
  // = 0.2984 (the paper quotes "about 0.2").
  SpringDashpot sd{1.0e4, 1.0e2};
  EXPECT_NEAR(sd.restitution_linear(), std::exp(-M_PI / std::sqrt(3.0)), 1e-14);
  EXPECT_NEAR(sd.restitution_with_cut(), std::exp(-2.0 * M_PI / (3.0 * std::sqrt(3.0))), 1e-14);
  EXPECT_NEAR(sd.collision_time_with_cut(), (2.0 * M_PI / 3.0) / (100.0 * std::sqrt(0.75)), 1e-14);
  // the inverse helper undoes restitution_linear
  EXPECT_NEAR(SpringDashpot::damping_for_restitution(sd.restitution_linear(), 1.0e4), 1.0e2, 1e-9);
}

TEST(Collision, HeadOnRestitutionMatchesTheAnalyticValueWithTheCut)
{
  const double e_exact = SpringDashpot{1.0e4, 1.0e2}.restitution_with_cut();
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    // Unequal discs: the m_r scaling makes e independent of the masses.
    // dt = 1e-3 resolves the 24-step collision; its start and its end (where the force is cut)
    // fall between steps, each an error of up to one step out of t_c / dt = 24, i.e.
    // O(dt / t_c) = 4% each: 6% bounds their sum with the integrator's own O(dt^2) error.
    double e = head_on_restitution(mode, 1e-3, 0.81, 0.99);
    EXPECT_NEAR(e, e_exact, 0.06 * e_exact) << to_string(mode);
    // dt = 1e-5 (2400 steps per collision): agreement to 0.1%.
    double e_fine = head_on_restitution(mode, 1e-5, 0.81, 0.99);
    std::printf("%s mode: e = %.4f (dt = 1e-3), %.5f (dt = 1e-5); analytic with the cut %.5f\n",
                to_string(mode), e, e_fine, e_exact);
    EXPECT_NEAR(e_fine, e_exact, 1e-3 * e_exact) << to_string(mode);
  }
}

TEST(Collision, WithoutDampingTheCollisionIsElastic)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    EXPECT_NEAR(head_on_restitution(mode, 1e-4, 0.9, 0.9, 0.0), 1.0, 1e-3) << to_string(mode);
  }
}

TEST(Collision, NoForceOnceTheDiscsSeparate)
{
  // After the collision the discs fly apart at constant velocity: any attractive or lingering
  // force would change it.
  Parameters p = bare_parameters(Mode::paper);
  p.duration = 0.1;
  Simulation sim(p);
  sim.add_disc(-0.4505, 0.0, 0.5, 0.0, 0.0, 0.9);
  sim.add_disc(0.4505, 0.0, -0.5, 0.0, 0.0, 0.9);
  sim.run();
  const double v_after = sim.discs().vx[1];
  for (int k = 0; k < 100; ++k) sim.step();
  EXPECT_EQ(sim.discs().vx[1], v_after);
  EXPECT_EQ(sim.discs().fx[1], 0.0);
}
