// sandpile::pile: hand-built configurations whose pile, top and energies are worked out in the
// test, and a large random configuration checked against a brute-force O(N^2) contact test;
// the per-disc rules of sandpile/pile_rule.hpp; views and pair lists as the engines pass them.
#include <sandpile/disc.hpp>
#include <sandpile/pile.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

using sandpile::DiscState;
using sandpile::measure_pile;

namespace {

void add_disc(DiscState &s, long id, double x, double y, double r, bool fixed, double vx = 0,
              double vy = 0, double omega = 0)
{
  s.id.push_back(id);
  s.x.push_back(x);
  s.y.push_back(y);
  s.vx.push_back(vx);
  s.vy.push_back(vy);
  s.omega.push_back(omega);
  s.radius.push_back(r);
  s.mass.push_back(fixed ? 1.0 : 4.0 * r * r); // m = D^2
  s.fixed.push_back(fixed ? 1 : 0);
}

DiscState floor_of(int n)
{
  DiscState s;
  for (int i = 0; i < n; ++i) add_disc(s, i + 1, -0.5 * (n - 1) + i, 0.0, 0.5, true);
  return s;
}

// A floor of 80 discs and n discs at random over x in [-40, 40], y in [0.5, y_max], ids from 1000.
DiscState scattered_discs(std::uint64_t seed, int n, double y_max)
{
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> ux(-40, 40), uy(0.5, y_max), ur(0.4, 0.5), uv(-1, 1);
  DiscState s = floor_of(80);
  for (int i = 0; i < n; ++i)
    add_disc(s, 1000 + i, ux(rng), uy(rng), ur(rng), false, uv(rng), uv(rng), uv(rng));
  return s;
}

double kinetic(double m, double r, double vx, double vy, double w)
{
  return 0.5 * m * (vx * vx + vy * vy) + 0.5 * (0.5 * m * r * r) * w * w;
}

} // namespace

TEST(Pile, SmallHandBuiltPile)
{
  DiscState s = floor_of(8); // floor centres x = -3.5 ... 3.5
  // Disc A rests on the floor disc at x = 0.5: distance 0.94 < 0.5 + 0.45.
  add_disc(s, 101, 0.5, 0.94, 0.45, false, 0.2, -0.1, 3.0);
  // Disc B on top of A: distance sqrt(0.1^2 + 0.88^2) = 0.8857 < 0.45 + 0.45.
  add_disc(s, 102, 0.6, 0.94 + 0.88, 0.45, false, -0.5, 0.0, 1.0);
  // Disc C on the floor far left (x = -2.5), inside K_l.
  add_disc(s, 103, -2.5, 0.9, 0.42, false, 1.0, 2.0, -4.0);
  // Disc D on the floor at x = 2.5, inside K_r.
  add_disc(s, 104, 2.5, 0.9, 0.42, false, 0.0, -3.0, 0.5);
  // Disc E falls high above B, touching nothing: not in the pile, although it is the highest.
  add_disc(s, 105, 0.6, 20.0, 0.45, false, 0.0, -5.0, 0.0);

  const auto obs = measure_pile(s);
  EXPECT_EQ(obs.n_pile, 4);
  EXPECT_EQ(obs.top_id, 102);
  EXPECT_EQ(obs.x_top, 0.6);
  EXPECT_EQ(obs.y_top, 0.94 + 0.88);
  // A (x = 0.5) and B (x = 0.6) are in the strip |x| <= 1 and count for neither side.
  const double mc = 4 * 0.42 * 0.42;
  EXPECT_DOUBLE_EQ(obs.K_l, kinetic(mc, 0.42, 1.0, 2.0, -4.0));
  EXPECT_DOUBLE_EQ(obs.K_r, kinetic(mc, 0.42, 0.0, -3.0, 0.5));
  // With w = 0.55 disc B (x = 0.6) joins K_r, disc A (x = 0.5) still does not.
  const auto narrow = measure_pile(s, 0.55);
  EXPECT_DOUBLE_EQ(narrow.K_r, kinetic(mc, 0.42, 0.0, -3.0, 0.5) +
                                   kinetic(4 * 0.45 * 0.45, 0.45, -0.5, 0.0, 1.0));
}

TEST(Pile, ContactIsStrictAndFloorDiscsAreNeverMembers)
{
  DiscState s = floor_of(2); // at x = -0.5 and 0.5, touching each other exactly
  // Exactly touching the floor disc at x = 0.5: distance 1.0 == 0.5 + 0.5 (all exact in binary).
  add_disc(s, 10, 0.5, 1.0, 0.5, false);
  auto obs = measure_pile(s);
  EXPECT_EQ(obs.n_pile, 0) << "touching at exactly r_i + r_j is not a contact";
  EXPECT_EQ(obs.top_id, 0);
  EXPECT_EQ(obs.x_top, 0.0);
  EXPECT_EQ(obs.y_top, 0.0);
  EXPECT_EQ(obs.K_l, 0.0);
  s.y.back() = std::nextafter(1.0, 0.0);
  obs = measure_pile(s);
  EXPECT_EQ(obs.n_pile, 1);
  EXPECT_EQ(obs.top_id, 10);
}

TEST(Pile, TwoMobileDiscsTouchingInMidAirFormAPile)
{
  DiscState s = floor_of(4);
  add_disc(s, 7, 3.0, 10.0, 0.45, false, 0, 0, 0);
  add_disc(s, 3, 3.8, 10.0, 0.45, false, 0, 0, 0); // distance 0.8 < 0.9, same height
  const auto obs = measure_pile(s);
  EXPECT_EQ(obs.n_pile, 2);
  EXPECT_EQ(obs.top_id, 3) << "equal heights: the smaller id is the top";
  EXPECT_EQ(obs.x_top, 3.8);
}

TEST(Pile, StripBoundaryIsStrict)
{
  DiscState s;
  // A horizontal chain of touching mobile discs (no floor): x = -1, -1 - 1e-9, 1, 1 + 1e-9.
  add_disc(s, 1, -1.0, 0.0, 0.5, false, 1, 0, 0);
  add_disc(s, 2, -1.0 - 1e-9, 0.5, 0.5, false, 2, 0, 0);
  add_disc(s, 3, 1.0, 0.0, 0.5, false, 3, 0, 0);
  add_disc(s, 4, 1.0 + 1e-9, 0.5, 0.5, false, 4, 0, 0);
  const auto obs = measure_pile(s);
  EXPECT_EQ(obs.n_pile, 4);
  EXPECT_DOUBLE_EQ(obs.K_l, kinetic(1.0, 0.5, 2, 0, 0));
  EXPECT_DOUBLE_EQ(obs.K_r, kinetic(1.0, 0.5, 4, 0, 0));
}

TEST(Pile, MissingIdsMeanIndexPlusOne)
{
  DiscState s = floor_of(2);
  add_disc(s, 0, 0.5, 0.9, 0.45, false);
  s.id.clear();
  EXPECT_EQ(measure_pile(s).top_id, 3);
}

TEST(Pile, RandomConfigurationMatchesBruteForce)
{
  // 3000 discs scattered over a region a few discs deep, plus one far away (the cell list must
  // not blow up): membership, top and energies must equal an O(N^2) computation exactly.
  DiscState s = scattered_discs(20260101, 3000, 12);
  add_disc(s, 99999, 1e6, -3e5, 0.45, false);
  const auto obs = measure_pile(s);

  const std::size_t n = s.x.size();
  long n_pile = 0, top_id = 0;
  double y_top = 0, x_top = 0, kl = 0, kr = 0;
  bool have = false;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.fixed[i]) continue;
    bool touches = false;
    for (std::size_t j = 0; j < n && !touches; ++j) {
      if (j == i) continue;
      const double d = std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]);
      touches = d < s.radius[i] + s.radius[j];
    }
    if (!touches) continue;
    ++n_pile;
    if (!have || s.y[i] > y_top || (s.y[i] == y_top && s.id[i] < top_id)) {
      have = true;
      y_top = s.y[i];
      x_top = s.x[i];
      top_id = s.id[i];
    }
    const double k = kinetic(s.mass[i], s.radius[i], s.vx[i], s.vy[i], s.omega[i]);
    if (s.x[i] < -1) kl += k;
    if (s.x[i] > 1) kr += k;
  }
  EXPECT_GT(n_pile, 2000);
  EXPECT_EQ(obs.n_pile, n_pile);
  EXPECT_EQ(obs.top_id, top_id);
  EXPECT_EQ(obs.x_top, x_top);
  EXPECT_EQ(obs.y_top, y_top);
  // Summation order differs (both in index order here, but allow rounding): relative 1e-12.
  EXPECT_NEAR(obs.K_l, kl, 1e-12 * kl);
  EXPECT_NEAR(obs.K_r, kr, 1e-12 * kr);
}

TEST(Pile, BadArraysAreRejected)
{
  DiscState s = floor_of(3);
  s.vx.pop_back();
  EXPECT_THROW(measure_pile(s), std::invalid_argument);
  s = floor_of(3);
  s.x[1] = std::nan("");
  EXPECT_THROW(measure_pile(s), std::invalid_argument);
  s = floor_of(3);
  s.radius[0] = 0;
  EXPECT_THROW(measure_pile(s), std::invalid_argument);
  EXPECT_EQ(measure_pile(DiscState{}).n_pile, 0);
}

TEST(Pile, AViewOfTheArraysGivesTheSameObservables)
{
  // The reference DEM's way: a view of its arrays (floor first, no fixed flags), and the
  // membership from a list of candidate pairs holding every touching pair.
  const DiscState s = scattered_discs(20261217, 800, 8);
  const auto want = measure_pile(s);

  sandpile::DiscView v = sandpile::view_of(s);
  v.fixed = nullptr;
  v.leading_fixed = 80;
  const auto cells = measure_pile(v);
  std::vector<std::uint32_t> first, second;
  for (std::uint32_t i = 0; i < s.x.size(); ++i)
    for (std::uint32_t j = i + 1; j < s.x.size(); ++j)
      if (std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]) < 1.5) { // contacts and near misses
        first.push_back(i);
        second.push_back(j);
      }
  std::vector<char> in_pile;
  sandpile::pile_membership_from_pairs(v, first.data(), second.data(), first.size(), in_pile);
  EXPECT_EQ(in_pile, sandpile::pile_membership(s));
  const auto pairs = sandpile::pile_observables(v, in_pile);
  // Same discs in the same order: the same observables, the sums bit for bit.
  for (const auto &o : {cells, pairs})
    EXPECT_EQ(std::tie(o.n_pile, o.top_id, o.x_top, o.y_top, o.K_l, o.K_r),
              std::tie(want.n_pile, want.top_id, want.x_top, want.y_top, want.K_l, want.K_r));
  const std::uint32_t beyond = static_cast<std::uint32_t>(s.x.size());
  EXPECT_THROW(sandpile::pile_membership_from_pairs(v, &beyond, first.data(), 1, in_pile),
               std::invalid_argument);
}

TEST(PileRule, ContactIsStrictAndTheTopTieGoesToTheSmallerId)
{
  EXPECT_TRUE(sandpile::touches(0.0, 0.0, 0.5, 0.0, 0.99, 0.5));
  EXPECT_FALSE(sandpile::touches(0.0, 0.0, 0.5, 0.0, 1.0, 0.5)); // exactly r_i + r_j apart
  EXPECT_TRUE(sandpile::is_higher_top(2.0, 7L, 1.0, 3L));
  EXPECT_TRUE(sandpile::is_higher_top(1.0, 2L, 1.0, 3L));
  EXPECT_FALSE(sandpile::is_higher_top(1.0, 4L, 1.0, 3L));
  EXPECT_TRUE(sandpile::left_of_strip(-1.5, 1.0));
  EXPECT_FALSE(sandpile::left_of_strip(-1.0, 1.0)); // the strip |x| <= w is left out
  EXPECT_FALSE(sandpile::right_of_strip(1.0, 1.0));
  EXPECT_TRUE(sandpile::right_of_strip(1.5, 1.0));
  // m = 1, r = 1/2: m v^2/2 + (m r^2/2) w^2/2 = 0.5 * 5 + 0.0625 * 4
  EXPECT_DOUBLE_EQ(sandpile::disc_kinetic_energy(1.0, 0.5, 1.0, 2.0, 2.0), 2.75);
}

// The mass rule (sandpile/disc.hpp, SPEC section 1): rho0 = 4/pi makes a disc of diameter D
// weigh D^2, exactly in doubles (the DEM, the dump reader and the plugin's default all give
// these masses, so a dump without masses is read with the masses the run had).
TEST(DiscMass, ADiscOfDiameterDWeighsDSquaredExactly)
{
  EXPECT_EQ(sandpile::disc_mass(0.5), 1.0);
  for (int k = 0; k <= 1000; ++k) {
    const double d = 0.8 + 0.2 * k / 1000.0;
    EXPECT_EQ(sandpile::disc_mass(0.5 * d), d * d) << d;
  }
  // another areal density scales the mass: m = rho pi r^2
  EXPECT_DOUBLE_EQ(sandpile::disc_mass(0.5, 2.0), 2.0 * 3.14159265358979323846 * 0.25);
  // a uniform disc: I = m r^2 / 2
  EXPECT_DOUBLE_EQ(sandpile::disc_inertia(0.64, 0.4), 0.5 * 0.64 * 0.16);
}
