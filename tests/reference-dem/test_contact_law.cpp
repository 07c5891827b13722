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
  double u = 0.0;
  LammpsContactForce l = lammps().evaluate(delta, v_n, 0.0, m_r, 0.5, 0.5, 1e-3, true, u);
  EXPECT_EQ(l.f_n, 0.0);
  EXPECT_EQ(l.f_t, 0.0);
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

TEST(ContactLaw, FreezeGrowthHoldsTheSpringButLetsItRelax)
{
  const double m_r = 0.5, delta = 1e-3;
  const double f_n = m_r * 1.0e4 * delta;
  const double u_limit = 0.5 * f_n / (2.0e3 * m_r);
  PaperContactLaw law = paper(CoulombRule::freeze_growth);
  // below the limit: as the literal rule, du_t/dt = -slip either way
  EXPECT_DOUBLE_EQ(law.evaluate(delta, 0.0, 0.3, m_r, 0.5 * u_limit).u_t_rate, -0.3);
  EXPECT_DOUBLE_EQ(law.evaluate(delta, 0.0, -0.3, m_r, 0.5 * u_limit).u_t_rate, 0.3);
  // above the limit, slip still stretching the spring (-slip has the sign of u_t): held, f_t not
  // cut back
  PaperContactForce held = law.evaluate(delta, 0.0, -0.3, m_r, 2.0 * u_limit);
  EXPECT_EQ(held.u_t_rate, 0.0);
  EXPECT_DOUBLE_EQ(held.f_t, 2.0 * 0.5 * f_n);
  EXPECT_EQ(law.evaluate(delta, 0.0, 0.3, m_r, -2.0 * u_limit).u_t_rate, 0.0);
  // above the limit, slip reversed: the spring relaxes (the literal rule keeps it frozen)
  EXPECT_DOUBLE_EQ(law.evaluate(delta, 0.0, 0.3, m_r, 2.0 * u_limit).u_t_rate, -0.3);
  EXPECT_DOUBLE_EQ(law.evaluate(delta, 0.0, -0.3, m_r, -2.0 * u_limit).u_t_rate, 0.3);
  EXPECT_EQ(paper(CoulombRule::freeze).evaluate(delta, 0.0, 0.3, m_r, 2.0 * u_limit).u_t_rate, 0.0);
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

namespace {
// PairGranular::compute() of LAMMPS 29 Sep 2021 for hooke / mass_velocity / linear_history
// (x_gamma_t = 0) / limit_damping, transcribed literally with 3D vectors (z = 0): the
// independent computation the 2D scalar form of lammps_law.hpp must reproduce.
struct Literal {
  double fx, fy, torque_i, torque_j;
};
Literal lammps_literal(double x_i, double y_i, double x_j, double y_j, double vx_i, double vy_i,
                       double vx_j, double vy_j, double w_i, double w_j, double radi, double radj,
                       double meff, double dt, bool historyupdate, double history[3])
{
  const double kn = 1.0e4 * meff, eta = 1.0e2, kt = 2.0e3 * meff, mu = 0.5, EPSILON = 1e-10;
  double delx = x_i - x_j, dely = y_i - y_j, delz = 0.0;
  double rsq = delx * delx + dely * dely + delz * delz;
  double r = std::sqrt(rsq), rinv = 1.0 / r;
  double nx = delx * rinv, ny = dely * rinv, nz = delz * rinv;
  double vr1 = vx_i - vx_j, vr2 = vy_i - vy_j, vr3 = 0.0;
  double vnnr = vr1 * nx + vr2 * ny + vr3 * nz;
  double vn1 = nx * vnnr, vn2 = ny * vnnr, vn3 = nz * vnnr;
  double delta = radi + radj - r;
  double Fne = kn * delta;
  double damp_normal_prefactor = eta * meff;
  double Fdamp = -damp_normal_prefactor * vnnr;
  double Fntot = Fne + Fdamp;
  if (Fntot < 0.0) Fntot = 0.0;
  double vt1 = vr1 - vn1, vt2 = vr2 - vn2, vt3 = vr3 - vn3;
  double wr1 = 0.0, wr2 = 0.0, wr3 = radi * w_i + radj * w_j;
  double vtr1 = vt1 - (nz * wr2 - ny * wr3);
  double vtr2 = vt2 - (nx * wr3 - nz * wr1);
  double vtr3 = vt3 - (ny * wr1 - nx * wr2);
  double Fscrit = mu * std::fabs(Fntot);
  if (historyupdate) {
    double rsht = history[0] * nx + history[1] * ny + history[2] * nz;
    if (std::fabs(rsht) * kt > EPSILON * Fscrit) {
      double shrmag =
          std::sqrt(history[0] * history[0] + history[1] * history[1] + history[2] * history[2]);
      history[0] -= rsht * nx;
      history[1] -= rsht * ny;
      history[2] -= rsht * nz;
      double prjmag =
          std::sqrt(history[0] * history[0] + history[1] * history[1] + history[2] * history[2]);
      double scalefac = prjmag > 0 ? shrmag / prjmag : 0;
      history[0] *= scalefac;
      history[1] *= scalefac;
      history[2] *= scalefac;
    }
    history[0] += vtr1 * dt;
    history[1] += vtr2 * dt;
    history[2] += vtr3 * dt;
  }
  double fs1 = -kt * history[0], fs2 = -kt * history[1], fs3 = -kt * history[2];
  double fs = std::sqrt(fs1 * fs1 + fs2 * fs2 + fs3 * fs3);
  if (fs > Fscrit) {
    double shrmag =
        std::sqrt(history[0] * history[0] + history[1] * history[1] + history[2] * history[2]);
    if (shrmag != 0.0) {
      history[0] = -1.0 / kt * (Fscrit * fs1 / fs);
      history[1] = -1.0 / kt * (Fscrit * fs2 / fs);
      history[2] = -1.0 / kt * (Fscrit * fs3 / fs);
      fs1 *= Fscrit / fs;
      fs2 *= Fscrit / fs;
      fs3 *= Fscrit / fs;
    } else
      fs1 = fs2 = fs3 = 0.0;
  }
  double tor3 = nx * fs2 - ny * fs1;
  return {nx * Fntot + fs1, ny * Fntot + fs2, -(radi - 0.5 * delta) * tor3,
          -(radj - 0.5 * delta) * tor3};
}
} // namespace

TEST(ContactLaw, LammpsScalarFormReproducesTheLiteral3DTranscription)
{
  // A contact followed over 400 steps while the pair rolls around each other (the normal turns
  // by ~0.4 rad, so the history is rotated every step), slides (Coulomb truncation), is
  // compressed and released (limit_damping): the scalar 2D form must give the same forces to
  // rounding (1e-9 relative: the skipped sub-1e-10 rotations and different operation order).
  const double dt = 1e-3, radi = 0.45, radj = 0.5, meff = 0.81 * 1.0 / 1.81;
  double history[3] = {0.0, 0.0, 0.0};
  double u_t = 0.0;
  int slid = 0, cut = 0;
  for (int step = 0; step < 400; ++step) {
    const double phi = 1e-3 * step; // orientation of j -> i
    const double gap = 0.949 - 2e-3 * std::sin(0.03 * step);
    const double x_i = gap * std::cos(phi), y_i = gap * std::sin(phi);
    const double vx_i = 0.3 * std::cos(0.02 * step), vy_i = -0.2, vx_j = 0.1, vy_j = 0.05;
    const double w_i = 2.0 * std::sin(0.01 * step), w_j = -1.0;
    const Literal ref = lammps_literal(x_i, y_i, 0.0, 0.0, vx_i, vy_i, vx_j, vy_j, w_i, w_j, radi,
                                       radj, meff, dt, step > 0, history);
    // the same through the scalar law
    const double r = std::hypot(x_i, y_i), nx = x_i / r, ny = y_i / r;
    const double dvx = vx_i - vx_j, dvy = vy_i - vy_j;
    const double slip = dvx * ny - dvy * nx + radi * w_i + radj * w_j;
    const LammpsContactForce c = lammps().evaluate(radi + radj - r, dvx * nx + dvy * ny, slip, meff,
                                                   radi, radj, dt, step > 0, u_t);
    const double fx = c.f_n * nx + c.f_t * ny, fy = c.f_n * ny - c.f_t * nx;
    const double scale = 1e-9 * (std::fabs(ref.fx) + std::fabs(ref.fy) + 1e-12);
    ASSERT_NEAR(fx, ref.fx, scale) << "step " << step;
    ASSERT_NEAR(fy, ref.fy, scale) << "step " << step;
    ASSERT_NEAR(c.torque_i, ref.torque_i, scale) << "step " << step;
    ASSERT_NEAR(c.torque_j, ref.torque_j, scale) << "step " << step;
    // history: h = -u_t t
    ASSERT_NEAR(-u_t * ny, history[0], 1e-9 * std::fabs(u_t) + 1e-18) << "step " << step;
    if (std::fabs(c.f_t) > 0 && std::fabs(std::fabs(c.f_t) - 0.5 * c.f_n) < 1e-12 * c.f_n) ++slid;
    if (c.f_n == 0.0) ++cut;
  }
  EXPECT_GT(slid, 10) << "the case must exercise the Coulomb truncation";
  EXPECT_GT(cut, 0) << "the case must exercise limit_damping";
}

TEST(ContactLaw, TangentialForceOpposesTheSlipInBothLaws)
{
  // Disc i above j (n = +y), i sliding in +x: the friction on i must point to -x.
  // paper: t = (n_y, -n_x) = (1, 0), slip > 0, u_t grows negative, f_t < 0.
  PaperContactLaw law = paper(CoulombRule::truncate);
  PaperContactForce c = law.evaluate(1e-3, 0.0, 1.0, 0.5, 0.0);
  double u = c.u_t + 1e-3 * c.u_t_rate;
  EXPECT_LT(law.evaluate(1e-3, 0.0, 1.0, 0.5, u).f_t, 0.0);
  // lammps: same geometry, history updated before the force: f_t < 0 at once
  double u_lammps = 0.0;
  LammpsContactForce l = lammps().evaluate(1e-3, 0.0, 1.0, 0.5, 0.5, 0.5, 1e-3, true, u_lammps);
  EXPECT_LT(l.f_t, 0.0);
  // The contact point of i (its bottom) moves at v_x + w r: the torque on i must be negative
  // (in the paper law the torque on i is r_i f_t).
  EXPECT_LT(l.torque_i, 0.0);
}
