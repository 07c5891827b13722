// The reference DEM in LAMMPS-equivalent mode against stock LAMMPS (pair_style granular +
// fix nve/sphere disc) on few-disc deterministic cases: both start from the same discs (LAMMPS
// reads a data file written by the DEM), run the same number of steps, and the final states
// are compared disc by disc.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/simulation.hpp"
#include "io/dump_recompute.hpp"
#include "io/dump_sequence.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_dump.hpp"

using namespace sandpile::dem;

namespace {

std::string temp_path(const std::string &name)
{
  return std::string(::testing::TempDir()) + "/crosscheck_" + name;
}

Parameters case_parameters(int floor_discs, double gravity, long steps)
{
  Parameters p;
  p.mode = Mode::lammps;
  p.floor_discs = floor_discs;
  p.feed_interval = 0.0;
  p.gravity = gravity;
  p.duration = steps * 1e-3;
  p.output = temp_path("unused");
  return p;
}

// Run the case in both engines; returns the largest position and velocity differences.
struct Difference {
  double position = 0.0, velocity = 0.0, omega = 0.0, moved = 0.0;
};

// The discs moved more than `moved` (the case did something) and both engines ended within
// `tolerance` in every position, velocity and spin.
void expect_agreement(const Difference &diff, double moved, double tolerance)
{
  EXPECT_GT(diff.moved, moved);
  EXPECT_LT(diff.position, tolerance);
  EXPECT_LT(diff.velocity, tolerance);
  EXPECT_LT(diff.omega, tolerance);
}

Difference run_both(Simulation &sim, const std::string &name, long steps, double gravity)
{
  const std::string data = temp_path(name + ".data"), dump = temp_path(name + ".dump");
  const Discs start = sim.discs();
  write_lammps_data(data, sim.discs(), 11, 0.0);
  std::remove(dump.c_str());
  std::ostringstream cmd;
  cmd << SANDPILE_LMP_EXE << " -in " << SANDPILE_CROSSCHECK_INPUT << " -var data " << data
      << " -var steps " << steps << " -var gravity " << gravity << " -var out " << dump
      << " -log none -screen none > /dev/null 2>&1";
  EXPECT_EQ(std::system(cmd.str().c_str()), 0) << cmd.str();
  // LAMMPS's final state, by atom ID
  sandpile::DumpReader reader(dump);
  sandpile::DumpSnapshot snap;
  EXPECT_TRUE(reader.next(snap)) << "LAMMPS dump " << dump;
  const sandpile::DiscState &l = snap.discs;
  std::map<long, std::size_t> lammps;
  for (std::size_t i = 0; i < l.id.size(); ++i) lammps[l.id[i]] = i;
  sim.run();
  const Discs &d = sim.discs();
  EXPECT_EQ(l.id.size(), d.size()) << "LAMMPS dump " << dump;
  EXPECT_EQ(lammps.size(), d.size()) << "LAMMPS dump " << dump;
  std::printf("%s: discs %zu\n", name.c_str(), d.mobile());
  Difference diff;
  for (std::size_t k = d.n_fixed; k < d.size(); ++k) {
    auto it = lammps.find(d.id[k]);
    if (it == lammps.end()) {
      ADD_FAILURE() << "disc " << d.id[k] << " missing in the LAMMPS dump";
      continue;
    }
    const std::size_t i = it->second;
    diff.position = std::max(diff.position, std::hypot(d.x[k] - l.x[i], d.y[k] - l.y[i]));
    diff.velocity = std::max(diff.velocity, std::hypot(d.vx[k] - l.vx[i], d.vy[k] - l.vy[i]));
    diff.omega = std::max(diff.omega, std::fabs(d.omega[k] - l.omega[i]));
    diff.moved = std::max(diff.moved, std::hypot(d.x[k] - start.x[k], d.y[k] - start.y[k]));
  }
  std::printf("  largest difference: position %.3g, velocity %.3g, omega %.3g (moved %.3g)\n",
              diff.position, diff.velocity, diff.omega, diff.moved);
  return diff;
}

double class_diameter(int c)
{
  return 0.8 + (c + 0.5) * 0.02;
}

} // namespace

// The two engines evaluate the same formulas in the same order per contact; they differ in the
// order of the force sums (LAMMPS's neighbour order), in LAMMPS's 3D history vector (our 2D
// scalar drops normal parts below 1e-10 relative) and in the mass LAMMPS recomputes from the
// data file's density (1 ulp). Without chaos these perturbations stay at the 1e-15 level
// (measured); 1e-9 in positions and velocities leaves a factor 1e6 for other compilers.

TEST(Crosscheck, ObliqueTwoDiscCollisionWithSpin)
{
  // head-on component 1, sideways 0.3, spins: normal impact, sliding and sticking
  const long steps = 300;
  Simulation sim(case_parameters(0, 0.0, steps));
  sim.add_disc(-0.45, 0.0, 0.5, 0.15, 3.0, class_diameter(3), 2 + 3);
  sim.add_disc(0.46, 0.2, -0.5, -0.15, -1.0, class_diameter(8), 2 + 8);
  const Difference diff = run_both(sim, "collision", steps, 0.0);
  expect_agreement(diff, 0.05, 1e-9);
}

TEST(Crosscheck, DiscComingToRestOnTheFloor)
{
  // dropped onto the top of the floor disc at x = 0, slightly off-centre: bounces, rolls off
  // into the groove at x = 0.5, rocks, comes to rest
  const long steps = 8000;
  Simulation sim(case_parameters(5, 1.0, steps));
  sim.add_disc(0.07, 1.1, 0.0, 0.0, 0.0, class_diameter(5), 2 + 5);
  const Difference diff = run_both(sim, "rest", steps, 1.0);
  expect_agreement(diff, 0.2, 1e-9);
  // it rolled off the floor disc at x = 0 into the groove at x = 0.5 and rests there
  EXPECT_NEAR(sim.discs().x.back(), 0.5, 1e-3);
  EXPECT_LT(std::fabs(sim.discs().vy.back()), 1e-6);
}

TEST(Crosscheck, SmallHeapSettling)
{
  // 12 discs in two staggered rows above a floor of 8, falling and settling into a heap, some
  // rolling off: many simultaneous contacts, sliding, rolling. Contacts amplify the
  // rounding-level differences (over these 4 time units from 1e-16 to ~2e-11 here); 1e-8
  // allows another factor 1000 of growth (other compilers, other rounding) and is still far
  // below any physical difference (a wrong formula moves discs by 1e-3 or more).
  const long steps = 4000;
  Simulation sim(case_parameters(8, 1.0, steps));
  int c = 0;
  for (int row = 0; row < 2; ++row)
    for (int k = 0; k < 6; ++k, ++c)
      sim.add_disc(-2.6 + k * 1.05 + 0.5 * row, 1.2 + 1.05 * row, 0.0, 0.0, 0.0,
                   class_diameter(c % 10), 2 + c % 10);
  const Difference diff = run_both(sim, "heap", steps, 1.0);
  expect_agreement(diff, 0.2, 1e-8);
}

TEST(Crosscheck, PaperModeIsMeasurablyDifferentOnTheSameCase)
{
  // The comparison can fail: the paper mode (AB2, torque arm r instead of r - delta/2,
  // literal Coulomb freeze) run on the collision case differs from LAMMPS far beyond the
  // tolerance of the tests above.
  const long steps = 300;
  Parameters p = case_parameters(0, 0.0, steps);
  p.mode = Mode::paper;
  Simulation sim(p);
  sim.add_disc(-0.45, 0.0, 0.5, 0.15, 3.0, class_diameter(3), 2 + 3);
  sim.add_disc(0.46, 0.2, -0.5, -0.15, -1.0, class_diameter(8), 2 + 8);
  const Difference diff = run_both(sim, "paper", steps, 0.0);
  EXPECT_GT(diff.velocity, 1e-4);
}
