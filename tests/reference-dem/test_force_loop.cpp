// The force loop (pair differences, blocks of pairs skipped while none of their pairs touches,
// accumulation) against a brute-force sum over all touching pairs, along a fed run in which
// contacts open and close all the time.
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include <sandpile/pile.hpp>

#include "contact/force_loop.hpp"
#include "test_support.hpp"

using namespace sandpile::dem;
using sandpile::dem::test::small_fed_pile;

namespace {
struct Brute {
  std::vector<double> fx, fy, torque;
};

// LAMMPS-equivalent contact forces without history update, every pair of discs tested (no
// list, no blocks), the history of a touching pair taken from the list.
Brute brute_force(const Discs &d, const VerletList &list, const LammpsContactLaw &law)
{
  std::map<std::pair<std::uint32_t, std::uint32_t>, double> history;
  for (std::size_t p = 0; p < list.pairs(); ++p)
    history[{list.first()[p], list.second()[p]}] = list.h0()[p];
  Brute b{std::vector<double>(d.size()), std::vector<double>(d.size()),
          std::vector<double>(d.size())};
  for (std::uint32_t i = 0; i < d.size(); ++i)
    for (std::uint32_t j = i + 1; j < d.size(); ++j) {
      if (i < d.n_fixed && j < d.n_fixed) continue;
      const double dx = d.x[i] - d.x[j], dy = d.y[i] - d.y[j];
      const double r = std::sqrt(dx * dx + dy * dy), rsum = d.radius[i] + d.radius[j];
      if (!(r < rsum)) continue;
      const auto h = history.find({i, j});
      EXPECT_NE(h, history.end()) << "touching pair " << i << "," << j << " not listed";
      double u = h == history.end() ? 0.0 : h->second;
      const double nx = dx / r, ny = dy / r;
      const double dvx = d.vx[i] - d.vx[j], dvy = d.vy[i] - d.vy[j];
      const double slip = dvx * ny - dvy * nx + d.radius[i] * d.omega[i] + d.radius[j] * d.omega[j];
      const double m_eff = d.mass[i] * d.mass[j] / (d.mass[i] + d.mass[j]);
      const LammpsContactForce c = law.evaluate(rsum - r, dvx * nx + dvy * ny, slip, m_eff,
                                                d.radius[i], d.radius[j], 1e-3, false, u);
      const double fx = c.f_n * nx + c.f_t * ny, fy = c.f_n * ny - c.f_t * nx;
      b.fx[i] += fx, b.fy[i] += fy, b.torque[i] += c.torque_i;
      b.fx[j] -= fx, b.fy[j] -= fy, b.torque[j] += c.torque_j;
    }
  return b;
}
} // namespace

TEST(ForceLoop, MatchesABruteForceSumAlongAFedRun)
{
  Parameters p = small_fed_pile(Mode::lammps, "forces");
  p.coulomb = CoulombRule::truncate;
  p.duration = 60.0;
  p.seed = 5;
  Simulation sim(p);
  const LammpsContactLaw law = LammpsContactLaw::from(sim.params());
  int checked = 0, skipped_blocks = 0;
  while (sim.steps_done() < sim.total_steps()) {
    sim.step();
    if (sim.steps_done() % 97 != 0) continue;
    // After a step of this mode the positions are those of its force evaluation: every listed
    // pair that does not touch has zero history, also in the blocks that were skipped.
    const Discs &d = sim.discs();
    const VerletList &list = sim.pairs();
    if (list.discs_at_build() != d.size()) continue; // discs removed or added since the evaluation
    for (std::size_t q = 0; q < list.pairs(); ++q) {
      const std::uint32_t i = list.first()[q], j = list.second()[q];
      const double dx = d.x[i] - d.x[j], dy = d.y[i] - d.y[j];
      const double rsum = list.radius_i()[q] + list.radius_j()[q];
      if (!(dx * dx + dy * dy < rsum * rsum)) {
        ASSERT_EQ(list.h0()[q], 0.0)
            << "pair " << q << " apart with history, step " << sim.steps_done();
        ASSERT_EQ(list.touching()[q], 0u);
      }
    }
    for (unsigned char live : sim.forces().block_live()) skipped_blocks += live == 0;
    // the forces of the current state, loop against brute force (sums in another order:
    // a few ulps of the largest pair force, |f| ~ k_n m_r delta ~ 10)
    Discs dc = d;
    VerletList lc = list;
    ForceLoop loop;
    loop.lammps_forces(dc, lc, law, p.dt, LammpsEvaluation::setup);
    const Brute b = brute_force(d, list, law);
    for (std::size_t k = 0; k < d.size(); ++k) {
      ASSERT_NEAR(dc.fx[k], b.fx[k], 1e-12) << "disc " << k;
      ASSERT_NEAR(dc.fy[k], b.fy[k], 1e-12) << "disc " << k;
      ASSERT_NEAR(dc.torque[k], b.torque[k], 1e-12) << "disc " << k;
    }
    ++checked;
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(skipped_blocks, 0) << "the run must exercise skipped blocks";
}

// The engine's pile observables (membership from its pair list while the list is valid)
// against the pile library's own cell search, along fed runs of both modes.
TEST(ForceLoop, PileObservablesMatchThePileLibrary)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    Parameters p = small_fed_pile(mode, "observe");
    p.coulomb = CoulombRule::truncate;
    p.duration = 40.0;
    p.seed = 9;
    Simulation sim(p);
    int compared = 0, in_pile = 0;
    while (sim.steps_done() < sim.total_steps()) {
      sim.step();
      if (sim.steps_done() % 37 != 0) continue;
      const Discs &d = sim.discs();
      sandpile::DiscState s;
      s.x = d.x, s.y = d.y, s.vx = d.vx, s.vy = d.vy, s.omega = d.omega;
      s.radius = d.radius, s.mass = d.mass, s.id = d.id;
      s.fixed.assign(d.size(), 0);
      for (std::size_t k = 0; k < d.n_fixed; ++k) s.fixed[k] = 1;
      const sandpile::PileObservables want = sandpile::measure_pile(s, p.strip_half_width);
      const sandpile::PileObservables got = sim.observe();
      ASSERT_EQ(got.n_pile, want.n_pile) << to_string(mode) << " step " << sim.steps_done();
      ASSERT_EQ(got.top_id, want.top_id);
      ASSERT_EQ(got.x_top, want.x_top);
      ASSERT_EQ(got.y_top, want.y_top);
      ASSERT_EQ(got.K_l, want.K_l);
      ASSERT_EQ(got.K_r, want.K_r);
      ++compared;
      in_pile += got.n_pile > 0;
    }
    EXPECT_GT(compared, 1000) << to_string(mode);
    EXPECT_GT(in_pile, compared / 2) << to_string(mode) << ": the runs must build a pile";
  }
}

// accumulate() (with AVX2: each disc's sums as one 256-bit record) and accumulate_scalar() add the
// same doubles in the same order: fx, fy and torque agree bit for bit, along a fed run, with
// skipped blocks (the second evaluation of one list skips the blocks that touched in neither).
TEST(ForceLoop, VectorAndScalarAccumulationGiveTheSameBits)
{
  Parameters p = small_fed_pile(Mode::paper, "accumulate");
  p.coulomb = CoulombRule::truncate;
  p.duration = 40.0;
  p.seed = 11;
  Simulation sim(p);
  const PaperContactLaw law = PaperContactLaw::from(sim.params());
  int checked = 0, skipped_blocks = 0, nonzero = 0;
  while (sim.steps_done() < sim.total_steps()) {
    sim.step();
    if (sim.steps_done() % 89 != 0) continue;
    Discs d = sim.discs();
    VerletList list = sim.pairs();
    ForceLoop loop;
    for (int evaluation = 0; evaluation < 2; ++evaluation) {
      loop.prepare(d, list);
      loop.paper_pass(d, list, law, p.dt);
    }
    for (unsigned char live : loop.block_live()) skipped_blocks += live == 0;
    Discs vector_sums = d, scalar_sums = d;
    vector_sums.fx.assign(d.size(), 7.0); // both must overwrite what was there
    loop.accumulate(vector_sums, list);
    loop.accumulate_scalar(scalar_sums, list);
    ASSERT_EQ(vector_sums.fx, scalar_sums.fx) << "step " << sim.steps_done();
    ASSERT_EQ(vector_sums.fy, scalar_sums.fy) << "step " << sim.steps_done();
    ASSERT_EQ(vector_sums.torque, scalar_sums.torque) << "step " << sim.steps_done();
    for (std::size_t k = d.n_fixed; k < d.size(); ++k) nonzero += scalar_sums.torque[k] != 0.0;
    ++checked;
  }
  EXPECT_GT(checked, 400);
  EXPECT_GT(skipped_blocks, 0) << "the run must exercise skipped blocks";
  EXPECT_GT(nonzero, 500) << "the run must have contacts with torque";
#if defined(__AVX2__)
  RecordProperty("avx2", "yes");
#else
  RecordProperty("avx2", "no: both are the scalar form");
#endif
}
