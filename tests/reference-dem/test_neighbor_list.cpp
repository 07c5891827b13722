// The Verlet list holds every touching pair as long as it claims to be valid, and carries
// the contact history over rebuilds and index changes; its arrays keep their lanes.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "archive/binary.hpp"
#include "contact/pair_differences.hpp"
#include "feed/random.hpp"
#include "model/staggered_array.hpp"
#include "neighbor/verlet_list.hpp"
#include "state/population.hpp"
#include "test_support.hpp"

using namespace sandpile::dem;

namespace {
Discs random_discs(std::size_t n, std::uint64_t seed)
{
  Discs d;
  Random rng(seed);
  for (int k = 0; k < 10; ++k) d.add(k + 1, 1, k - 4.5, 0.0, 1.0, 1.0); // a floor
  d.n_fixed = 10;
  for (std::size_t k = 0; k < n; ++k) {
    double diameter = 0.8 + 0.2 * rng.uniform();
    d.add(static_cast<long>(k + 11), 2, -6.0 + 12.0 * rng.uniform(), 8.0 * rng.uniform(), diameter,
          diameter * diameter);
  }
  return d;
}

std::set<std::pair<std::uint32_t, std::uint32_t>> brute_force_pairs(const Discs &d, double extra)
{
  std::set<std::pair<std::uint32_t, std::uint32_t>> out;
  for (std::uint32_t i = 0; i < d.size(); ++i)
    for (std::uint32_t j = i + 1; j < d.size(); ++j) {
      if (i < d.n_fixed && j < d.n_fixed) continue;
      const double dx = d.x[i] - d.x[j], dy = d.y[i] - d.y[j];
      const double cut = d.radius[i] + d.radius[j] + extra;
      if (dx * dx + dy * dy < cut * cut) out.insert({i, j});
    }
  return out;
}
} // namespace

TEST(NeighborList, ListsExactlyThePairsWithinCutoffPlusSkin)
{
  Discs d = random_discs(400, 7);
  VerletList list(0.3);
  list.build(d);
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  const auto touching = brute_force_pairs(d, 0.0);
  std::size_t touching_part = 0;
  for (std::size_t p = 0; p < list.pairs(); ++p) {
    const std::pair<std::uint32_t, std::uint32_t> pair{list.first()[p], list.second()[p]};
    listed.insert(pair);
    // the touching pairs first, then the others; each part sorted by (first, second)
    const bool touches = touching.count(pair) != 0;
    if (touches) {
      EXPECT_EQ(touching_part++, p) << "touching pair after a non-touching one";
    }
    if (p > 0 && (p != touching.size())) {
      EXPECT_TRUE(
          list.first()[p - 1] < list.first()[p] ||
          (list.first()[p - 1] == list.first()[p] && list.second()[p - 1] < list.second()[p]));
    }
  }
  EXPECT_EQ(touching_part, touching.size());
  EXPECT_GT(touching.size(), 100u);
  EXPECT_LT(touching.size(), list.pairs());
  EXPECT_EQ(listed, brute_force_pairs(d, 0.3));
}

TEST(NeighborList, StaysCompleteUntilItAsksForARebuild)
{
  Discs d = random_discs(300, 11);
  VerletList list(0.2);
  list.build(d);
  Random rng(3);
  int checks = 0;
  for (int move = 0; move < 200 && !list.needs_rebuild(d); ++move) {
    for (std::size_t k = d.n_fixed; k < d.size(); ++k) {
      d.x[k] += 0.004 * (rng.uniform() - 0.5);
      d.y[k] += 0.004 * (rng.uniform() - 0.5);
    }
    if (list.needs_rebuild(d)) break;
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (std::size_t p = 0; p < list.pairs(); ++p)
      listed.insert({list.first()[p], list.second()[p]});
    for (const auto &pair : brute_force_pairs(d, 0.0)) EXPECT_TRUE(listed.count(pair));
    ++checks;
  }
  EXPECT_GT(checks, 5);
}

// The local rule: two discs far apart roll fast (straight, 0.01 per move, through the others)
// while every disc jitters. While the list says it is valid it holds every touching pair
// (against a brute-force search), and it stays valid longer than under the global rule, which
// adds the two fast discs' displacements although they can never meet.
TEST(NeighborList, UnderTheLocalRuleTwoFastDiscsFarApartDoNotAddUp)
{
  const auto moves_until_rebuild = [](VerletList::RebuildRule rule) {
    Discs d = random_discs(300, 12);
    VerletList list(0.3, rule);
    list.build(d);
    std::size_t fast[2] = {0, 0};
    for (std::size_t k = d.n_fixed; k < d.size(); ++k) {
      if (d.x[k] < -4.0 && d.y[k] > 2.0 && d.y[k] < 6.0) fast[0] = k;
      if (d.x[k] > 4.0 && d.y[k] > 2.0 && d.y[k] < 6.0) fast[1] = k;
    }
    EXPECT_TRUE(fast[0] && fast[1]);
    Random rng(3);
    int moves = 0;
    for (; moves < 400; ++moves) {
      for (std::size_t k = d.n_fixed; k < d.size(); ++k) {
        d.x[k] += 0.002 * (rng.uniform() - 0.5);
        d.y[k] += 0.002 * (rng.uniform() - 0.5);
      }
      d.x[fast[0]] += 0.01, d.y[fast[0]] += 0.004;
      d.x[fast[1]] -= 0.01, d.y[fast[1]] -= 0.003;
      if (list.needs_rebuild(d)) break;
      std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
      for (std::size_t p = 0; p < list.pairs(); ++p)
        listed.insert({list.first()[p], list.second()[p]});
      for (const auto &pair : brute_force_pairs(d, 0.0))
        EXPECT_TRUE(listed.count(pair)) << "move " << moves << ": discs " << d.id[pair.first]
                                        << ", " << d.id[pair.second] << " touch unlisted";
    }
    return moves;
  };
  const int global = moves_until_rebuild(VerletList::RebuildRule::global);
  const int local = moves_until_rebuild(VerletList::RebuildRule::local);
  EXPECT_GE(global, 10); // (0.3 - jitter) / (2 x 0.0108)
  EXPECT_GT(local, global + 3);
  EXPECT_LT(local, 400) << "the fast discs should reach a disc they are not listed with";
}

// The two largest displacements together must stay below the skin: one disc alone may move
// almost a whole skin, and the list still holds every touching pair.
TEST(NeighborList, OneFastDiscMayMoveAlmostTheWholeSkin)
{
  Discs d = random_discs(300, 21);
  VerletList list(0.3);
  list.build(d);
  const std::size_t fast = d.n_fixed + 7, slow = d.n_fixed + 8;
  const auto complete = [&] {
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    for (std::size_t p = 0; p < list.pairs(); ++p)
      listed.insert({list.first()[p], list.second()[p]});
    for (const auto &pair : brute_force_pairs(d, 0.0))
      if (!listed.count(pair)) return false;
    return true;
  };
  d.x[fast] += 0.2; // beyond skin/2
  d.y[slow] += 0.05;
  EXPECT_FALSE(list.needs_rebuild(d));
  EXPECT_TRUE(complete());
  d.x[fast] += 0.04; // 0.24 + 0.05 < 0.3
  EXPECT_FALSE(list.needs_rebuild(d));
  d.y[slow] += 0.02; // 0.24 + 0.07 > 0.3
  EXPECT_TRUE(list.needs_rebuild(d));
  // the same displacement of every disc: each within the old skin/2 rule is still fine
  Discs e = random_discs(300, 21);
  list.build(e);
  for (std::size_t k = e.n_fixed; k < e.size(); ++k) e.x[k] += 0.149;
  EXPECT_FALSE(list.needs_rebuild(e));
  for (std::size_t k = e.n_fixed; k < e.size(); ++k) e.x[k] += 0.002;
  EXPECT_TRUE(list.needs_rebuild(e));
}

TEST(NeighborList, HistorySurvivesRebuildAndCompaction)
{
  Discs d = random_discs(200, 5);
  VerletList list;
  list.build(d);
  const VerletList::History history = list.history();
  for (std::size_t p = 0; p < list.pairs(); ++p) {
    history.h0[p] = 1000.0 * d.id[list.first()[p]] + d.id[list.second()[p]];
    history.touching[p] = 1;
  }
  // remove every third mobile disc, keep order
  std::vector<char> keep(d.size(), 1);
  for (std::size_t k = d.n_fixed; k < d.size(); k += 3) keep[k] = 0;
  std::vector<std::size_t> old_of_new = d.compact(keep);
  list.build(d, old_of_new);
  for (std::size_t p = 0; p < list.pairs(); ++p) {
    EXPECT_EQ(list.h0()[p], 1000.0 * d.id[list.first()[p]] + d.id[list.second()[p]]);
    EXPECT_EQ(list.touching()[p], 1);
  }
  // an appended disc starts without history
  d.add(9999, 2, 0.0, 0.9, 0.9, 0.81);
  list.build(d);
  for (std::size_t p = 0; p < list.pairs(); ++p)
    if (list.second()[p] == d.size() - 1) {
      EXPECT_EQ(list.h0()[p], 0.0);
    }
}

// A renumbering reorders the discs arbitrarily, so a pair (i, j) may be (j, i) in the new
// indices: its history (symmetric in i and j) must still follow it. The discs are reversed,
// which swaps every pair of two mobile discs.
TEST(NeighborList, HistoryFollowsItsPairsThroughARenumbering)
{
  Discs d = random_discs(200, 6);
  VerletList list;
  list.build(d);
  const auto key = [&d](std::uint32_t i, std::uint32_t j) {
    return 1000.0 * std::min(d.id[i], d.id[j]) + std::max(d.id[i], d.id[j]);
  };
  const VerletList::History history = list.history();
  for (std::size_t p = 0; p < list.pairs(); ++p) {
    history.h0[p] = key(list.first()[p], list.second()[p]);
    history.h1[p] = -history.h0[p];
    history.touching[p] = 1;
  }
  std::vector<std::size_t> old_of_new(d.size());
  for (std::size_t k = 0; k < d.size(); ++k)
    old_of_new[k] = k < d.n_fixed ? k : d.size() - 1 - (k - d.n_fixed);
  d.reorder(old_of_new);
  list.build(d, old_of_new);
  std::size_t swapped = 0;
  for (std::size_t p = 0; p < list.pairs(); ++p) {
    const std::uint32_t i = list.first()[p], j = list.second()[p];
    EXPECT_EQ(list.h0()[p], key(i, j)) << "pair of discs " << d.id[i] << ", " << d.id[j];
    EXPECT_EQ(list.h1()[p], -key(i, j));
    EXPECT_EQ(list.touching()[p], 1);
    swapped += d.id[i] > d.id[j];
  }
  EXPECT_GT(swapped, 100u) << "the reversal should swap most pairs";
}

// Spatial order: the mobile discs in rows of unit cells from the lowest and leftmost disc, the
// bottom row first and x within a row (computed here from the rule, independently), each disc
// with its own state; the floor in place; and the pairs' history carried through every
// renumbering, also of a disc inserted since the last build.
TEST(Population, ASpatialRenumberingSortsTheDiscsInRowsAndKeepsEveryDiscAndContact)
{
  Population pop(0.3, Population::Order::spatial);
  pop.build_floor(10);
  Random rng(11);
  for (int k = 0; k < 300; ++k) // inserted in random places, so not in row order
    pop.add(-6.0 + 12.0 * rng.uniform(), 0.5 + 12.0 * rng.uniform(), rng.uniform() - 0.5,
            rng.uniform() - 0.5, rng.uniform(), 0.8 + 0.2 * rng.uniform(), 2);
  const Discs before = pop.discs();
  const std::vector<std::size_t> moved = pop.update_pairs();
  ASSERT_EQ(moved.size(), before.size());
  const Discs &d = pop.discs();
  for (std::size_t k = 0; k < d.size(); ++k) {
    const std::size_t o = moved[k];
    ASSERT_EQ(d.id[k], before.id[o]);
    EXPECT_EQ(d.x[k], before.x[o]);
    EXPECT_EQ(d.vy[k], before.vy[o]);
    EXPECT_EQ(d.omega[k], before.omega[o]);
    EXPECT_EQ(d.radius[k], before.radius[o]);
    EXPECT_EQ(d.inv_inertia[k], before.inv_inertia[o]);
    if (k < d.n_fixed) {
      EXPECT_EQ(o, k) << "a floor disc moved";
    }
  }
  double xmin = d.x[d.n_fixed], ymin = d.y[d.n_fixed];
  for (std::size_t k = d.n_fixed; k < d.size(); ++k)
    xmin = std::min(xmin, d.x[k]), ymin = std::min(ymin, d.y[k]);
  for (std::size_t k = d.n_fixed + 1; k < d.size(); ++k) {
    const auto cell = [&](std::size_t m) {
      return std::make_pair(std::floor(d.y[m] - ymin), std::floor(d.x[m] - xmin));
    };
    EXPECT_LE(cell(k - 1), cell(k)) << "discs " << d.id[k - 1] << " and " << d.id[k];
  }

  const auto key = [&d](std::uint32_t i, std::uint32_t j) {
    return 1000.0 * std::min(d.id[i], d.id[j]) + std::max(d.id[i], d.id[j]);
  };
  VerletList::History history = pop.pairs().history();
  for (std::size_t p = 0; p < pop.pairs().pairs(); ++p)
    history.h0[p] = key(pop.pairs().first()[p], pop.pairs().second()[p]);
  // the mobile discs mirrored (x -> -x: their distances, so their pairs, stay; the order in
  // each row reverses, which swaps the pairs within a row) and one disc inserted
  for (std::size_t k = d.n_fixed; k < d.size(); ++k) pop.discs().x[k] = -d.x[k];
  const long inserted = pop.discs().id[pop.add(0.0, 0.6, 0.0, 0.0, 0.0, 0.9, 2)];
  ASSERT_FALSE(pop.update_pairs().empty()) << "the discs should move to their new rows";
  std::size_t carried = 0;
  for (std::size_t p = 0; p < pop.pairs().pairs(); ++p) {
    const std::uint32_t i = pop.pairs().first()[p], j = pop.pairs().second()[p];
    if (i < d.n_fixed) continue; // a floor disc's partners are not mirrored
    if (d.id[i] == inserted || d.id[j] == inserted) {
      EXPECT_EQ(pop.pairs().h0()[p], 0.0);
    } else {
      EXPECT_EQ(pop.pairs().h0()[p], key(i, j)) << "pair of discs " << d.id[i] << ", " << d.id[j];
      ++carried;
    }
  }
  EXPECT_GT(carried, 300u);
}

TEST(NeighborList, FreeDiscsMayMoveHalfTheWideMarginButNoFurther)
{
  // A disc with nobody within M = 2 r_max + 2 skin may move M/2 before a rebuild, a disc with
  // neighbours (the only one that moves) almost a skin. Two free discs M + 1e-3 apart
  // (surface to surface) moving straight at each other by just less than M/2 each end up 1e-3
  // apart: the list (which does not hold their pair) is still complete and says so; a little
  // more and it asks for a rebuild.
  const double skin = 0.3;
  Discs d;
  d.add(1, 1, -20.0, 0.0, 1.0, 1.0); // a floor disc far away
  d.n_fixed = 1;
  d.add(2, 2, -20.0, 1.0, 1.0, 1.0); // resting on it: has a neighbour
  const double margin = 2.0 * 0.5 + 2.0 * skin;
  d.add(3, 2, 0.0, 10.0, 1.0, 1.0);
  d.add(4, 2, 0.0, 10.0 + 1.0 + margin + 1e-3, 1.0, 1.0);
  VerletList list(skin);
  list.build(d);
  ASSERT_EQ(list.pairs(), 1u); // floor disc - disc 2 only
  EXPECT_DOUBLE_EQ(list.limit_sq()[1], 0.25 * skin * skin);
  EXPECT_DOUBLE_EQ(list.limit_sq()[2], 0.25 * margin * margin);
  EXPECT_DOUBLE_EQ(list.limit_sq()[3], 0.25 * margin * margin);
  d.y[2] += 0.5 * margin - 1e-6;
  d.y[3] -= 0.5 * margin - 1e-6;
  EXPECT_FALSE(list.needs_rebuild(d));
  EXPECT_EQ(brute_force_pairs(d, 0.0).count({2u, 3u}), 0u);
  EXPECT_NEAR(d.y[3] - d.y[2] - 1.0, 1e-3 + 2e-6, 1e-9);
  d.y[3] -= 2e-6;
  EXPECT_TRUE(list.needs_rebuild(d));
  // the disc with a neighbour may move only a skin
  d.y[3] += 2e-6;
  d.x[1] += skin - 1e-6;
  EXPECT_FALSE(list.needs_rebuild(d));
  d.x[1] += 2e-6;
  EXPECT_TRUE(list.needs_rebuild(d));
}

// The pair loop's inputs x_i - x_j, ... for every listed pair, against the plain definition:
// exactly equal (the same subtractions), with the AVX-512 transposes if the build has them, for
// pair counts with and without a remainder of the 8-pair blocks.
TEST(NeighborList, PairDifferencesAreTheStateDifferencesOfEveryPair)
{
  bool saw_remainder = false;
  for (std::size_t n : {300, 333, 400, 401}) {
    Discs d = random_discs(n, 17 + n);
    Random rng(n);
    for (std::size_t k = d.n_fixed; k < d.size(); ++k) {
      d.vx[k] = rng.uniform() - 0.5;
      d.vy[k] = 3.0 * (rng.uniform() - 0.5);
    }
    VerletList list;
    list.build(d);
    ASSERT_GT(list.pairs(), 16u);
    saw_remainder |= list.pairs() % 8 != 0;
    PairDifferences diff;
    pair_differences(d, list, diff);
    for (std::size_t p = 0; p < list.pairs(); ++p) {
      const std::uint32_t i = list.first()[p], j = list.second()[p];
      ASSERT_EQ(diff.dx[p], d.x[i] - d.x[j]) << "pair " << p;
      ASSERT_EQ(diff.dy[p], d.y[i] - d.y[j]) << "pair " << p;
      ASSERT_EQ(diff.dvx[p], d.vx[i] - d.vx[j]) << "pair " << p;
      ASSERT_EQ(diff.dvy[p], d.vy[i] - d.vy[j]) << "pair " << p;
    }
  }
  EXPECT_TRUE(saw_remainder);
  RecordProperty("avx512", pair_differences_use_avx512() ? "yes" : "no");
}

// Each per-pair array starts at its own lane past a 4 KiB boundary (staggered_array.hpp), also
// after growing, and the lane travels with the storage when arrays swap, move or are copied.
TEST(StaggeredArray, StartsAtItsLaneAndKeepsItThroughGrowthSwapAndCopy)
{
  const auto offset = [](const auto &v) {
    return reinterpret_cast<std::uintptr_t>(v.data()) % stagger_page;
  };
  for (std::size_t lane = 0; lane < stagger_lanes; ++lane) {
    StaggeredArray<double> v = staggered<double>(lane);
    for (int k = 0; k < 5000; ++k) {
      v.push_back(k);
      ASSERT_EQ(offset(v), lane * stagger_bytes) << "lane " << lane << ", " << v.size();
    }
    EXPECT_EQ(v[4999], 4999.0);
  }
  EXPECT_EQ(staggered<double>(stagger_lanes + 3).get_allocator().lane, 3u); // lanes wrap
  StaggeredArray<double> a = staggered<double>(2), b = staggered<double>(9);
  a.assign(100, 1.0);
  b.assign(300, 2.0);
  const double *a_data = a.data();
  a.swap(b);
  EXPECT_EQ(b.data(), a_data);
  EXPECT_EQ(offset(a), 9 * stagger_bytes);
  EXPECT_EQ(offset(b), 2 * stagger_bytes);
  a.resize(100000); // regrows on its own lane
  EXPECT_EQ(offset(a), 9 * stagger_bytes);
  const StaggeredArray<double> c = b;
  EXPECT_EQ(offset(c), 2 * stagger_bytes);
  EXPECT_EQ(c, b);
  StaggeredArray<double> m = std::move(a);
  EXPECT_EQ(offset(m), 9 * stagger_bytes);
  EXPECT_EQ(m.size(), 100000u);
}

// The list's per-pair arrays and the pair differences stay on distinct lanes through builds,
// the touching-first permutation and a checkpoint round trip: a run's speed depends on it
// (docs/performance-log.md), its results do not.
TEST(StaggeredArray, TheListsAndTheDifferencesArraysKeepDistinctLanes)
{
  Discs d = random_discs(400, 5);
  VerletList list;
  PairDifferences diff;
  const auto lanes = [&] {
    std::vector<std::uintptr_t> at;
    const auto add = [&at](const void *p) {
      at.push_back(reinterpret_cast<std::uintptr_t>(p) % stagger_page / stagger_bytes);
    };
    add(list.first().data()), add(list.second().data()), add(list.reduced_mass().data());
    add(list.radius_i().data()), add(list.radius_j().data()), add(list.h0().data());
    add(list.h1().data()), add(list.touching().data());
    add(diff.dx.data()), add(diff.dy.data()), add(diff.dvx.data()), add(diff.dvy.data());
    return at;
  };
  std::vector<std::uintptr_t> expected(12);
  for (std::size_t k = 0; k < expected.size(); ++k) expected[k] = k;
  for (int build = 0; build < 4; ++build) {
    for (std::size_t k = d.n_fixed; k < d.size(); ++k) d.y[k] -= 0.05 * static_cast<double>(build);
    list.build(d);
    pair_differences(d, list, diff);
    ASSERT_GT(list.pairs(), 100u);
    EXPECT_EQ(lanes(), expected) << "build " << build;
  }
  BinaryWriter w;
  list.write_state(w);
  VerletList restored;
  BinaryReader r(w.bytes, "list");
  restored.read_state(r, d);
  std::swap(list, restored);
  EXPECT_EQ(lanes(), expected) << "after a checkpoint's list";
}
