// The contact-law evaluators alone (no lists, no time stepping).
#include <cmath>

#include <gtest/gtest.h>

#include "contact/lammps_law.hpp"
#include "contact/paper_law.hpp"

using namespace sandpile::dem;

namespace {
PaperContactLaw paper(CoulombRule rule)
{
  return {1.0e4, 2.0e3, 1.0e2, 0.5, rule};
}
LammpsContactLaw lammps()
{
  return {1.0e4, 2.0e3, 1.0e2, 0.5};
}
} // namespace

TEST(ContactLaw, PaperNormalForceIsTheMrScaledSpringDashpot)
{
  // f_n = m_r (k_n delta - eta v_n) while positive
  const double m_r = 0.3, delta = 1e-3, v_n = -0.2;
  PaperContactForce c = paper(CoulombRule::freeze).evaluate(delta, v_n, 0.0, m_r, 0.0);
  EXPECT_DOUBLE_EQ(c.f_n, m_r * (1.0e4 * delta - 1.0e2 * v_n));
  EXPECT_EQ(c.f_t, 0.0);
}

TEST(ContactLaw, NoAttractiveNormalForceWhileSeparating)
{
  // Separating fast with a small overlap: the spring-dashpot sum is negative (attractive);
  // Theta cuts it to zero in both laws.
  const double delta = 1e-4, v_n = 1.0, m_r = 0.5;
  ASSERT_LT(1.0e4 * delta - 1.0e2 * v_n, 0.0);
  EXPECT_EQ(paper(CoulombRule::freeze).evaluate(delta, v_n, 0.0, m_r, 0.0).f_n, 0.0);
  double hx = 0, hy = 0;
  LammpsContactForce l =
      lammps().evaluate(delta, 1.0, 0.0, v_n, 0.0, 0.0, 0.5, 0.5, m_r, 1e-3, true, hx, hy);
  EXPECT_EQ(l.f_n, 0.0);
  EXPECT_EQ(l.fx, 0.0);
  EXPECT_EQ(l.fy, 0.0);
}

TEST(ContactLaw, LiteralRuleFreezesTheSpringAtTheCoulombLimit)
{
  const double m_r = 0.5, delta = 1e-3;
  const double f_n = m_r * 1.0e4 * delta;           // 5
  const double u_limit = 0.5 * f_n / (2.0e3 * m_r); // |f_t| = mu f_n
  PaperContactLaw law = paper(CoulombRule::freeze);
  // below the limit: u_t integrates, du_t/dt = -slip
  EXPECT_DOUBLE_EQ(law.evaluate(delta, 0.0, 0.3, m_r, 0.5 * u_limit).u_t_rate, -0.3);
  // at and above the limit: frozen, and f_t is NOT cut back (literal reading)
  PaperContactForce above = law.evaluate(delta, 0.0, 0.3, m_r, 2.0 * u_limit);
  EXPECT_EQ(above.u_t_rate, 0.0);
  EXPECT_DOUBLE_EQ(above.f_t, 2.0 * 0.5 * f_n);
  EXPECT_EQ(law.evaluate(delta, 0.0, 0.3, m_r, u_limit).u_t_rate, 0.0);
}

TEST(ContactLaw, TruncationRuleCutsTheSpringBackToTheLimit)
{
  const double m_r = 0.5, delta = 1e-3;
  const double f_n = m_r * 1.0e4 * delta;
  const double u_limit = 0.5 * f_n / (2.0e3 * m_r);
  PaperContactForce c = paper(CoulombRule::truncate).evaluate(delta, 0.0, 0.3, m_r, -3.0 * u_limit);
  EXPECT_DOUBLE_EQ(c.f_t, -0.5 * f_n);
  EXPECT_DOUBLE_EQ(c.u_t, -u_limit);
  EXPECT_DOUBLE_EQ(c.u_t_rate, -0.3);
}

TEST(ContactLaw, LammpsHistoryIsRotatedIntoTheTangentAndTruncated)
{
  // A history with a normal component is projected onto the tangent keeping its magnitude
  // (pair_granular's "rotate and update"), then grows by vtr dt.
  const double m_eff = 0.5, delta = 1e-3, dt = 1e-3;
  double hx = 3e-5, hy = 4e-5; // |h| = 5e-5, n = (1, 0): normal part 3e-5
  lammps().evaluate(delta, 1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, m_eff, dt, true, hx, hy);
  EXPECT_NEAR(hx, 0.0, 1e-20);
  EXPECT_NEAR(hy, 5e-5, 1e-18);
  // Too large a history: cut back so that |fs| = mu Fn, history = -fs/kt.
  double gx = 0.0, gy = 1.0;
  LammpsContactForce c =
      lammps().evaluate(delta, 1.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, m_eff, dt, false, gx, gy);
  const double Fn = 1.0e4 * m_eff * delta;
  EXPECT_DOUBLE_EQ(c.f_n, Fn);
  EXPECT_NEAR(c.fy, -0.5 * Fn, 1e-12);
  EXPECT_NEAR(gy, 0.5 * Fn / (2.0e3 * m_eff), 1e-15);
  // torque arm r - delta/2 (dist_to_contact)
  EXPECT_NEAR(c.torque_i, -(0.5 - 0.5 * delta) * (1.0 * c.fy), 1e-12);
}

TEST(ContactLaw, TangentialForceOpposesTheSlipInBothLaws)
{
  // Disc i above j (n = +y), i sliding in +x: the friction on i must point to -x.
  // paper: t = (n_y, -n_x) = (1, 0), slip > 0, u_t grows negative, f_t < 0.
  PaperContactLaw law = paper(CoulombRule::truncate);
  PaperContactForce c = law.evaluate(1e-3, 0.0, 1.0, 0.5, 0.0);
  double u = c.u_t + 1e-3 * c.u_t_rate;
  EXPECT_LT(law.evaluate(1e-3, 0.0, 1.0, 0.5, u).f_t, 0.0);
  double hx = 0, hy = 0;
  LammpsContactForce l =
      lammps().evaluate(1e-3, 0.0, 1.0, 1.0, 0.0, 0.0, 0.5, 0.5, 0.5, 1e-3, true, hx, hy);
  EXPECT_LT(l.fx, 0.0);
  // The contact point of i (its bottom) moves at v_x + w r: the torque on i must be negative
  // (in the paper law the torque on i is r_i f_t).
  EXPECT_LT(l.torque_i, 0.0);
}
