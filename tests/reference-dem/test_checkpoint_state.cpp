// Every component's state goes through a checkpoint: a run resumed from a checkpoint equals,
// component by component, the run it was saved from, at the checkpoint and after running on.
// The components are compared by what they show (the disc arrays, the pairs and their history,
// the counters, the random generator, the series) and by their own parts of the checkpoint; a
// state that shows nowhere (a stepper's flags, the index map of a removal, the build positions)
// is caught by running on: a field left out of a component's write/read makes the two runs part.
// The checkpoints are taken at the moments at which each part of the state differs from that
// of a fresh run: a disc queued for release, a removal the pair list has not seen, a disc added
// between steps, fed discs overlapping on release, a run started from a saved pile.
#include <cstdio>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <gtest/gtest.h>

#include "engine/checkpoint.hpp"
#include "test_support.hpp"

using namespace sandpile::dem;
using namespace sandpile::dem::test;

namespace {

// What a component writes of itself into the checkpoint.
template <class Write> std::string part(const Write &write)
{
  BinaryWriter w;
  write(w);
  return w.bytes;
}

void expect_same_discs(const Discs &a, const Discs &b, const std::string &when)
{
  EXPECT_EQ(a.n_fixed, b.n_fixed) << when;
  EXPECT_EQ(a.x, b.x) << when;
  EXPECT_EQ(a.y, b.y) << when;
  EXPECT_EQ(a.vx, b.vx) << when;
  EXPECT_EQ(a.vy, b.vy) << when;
  EXPECT_EQ(a.omega, b.omega) << when;
  EXPECT_EQ(a.fx, b.fx) << when;
  EXPECT_EQ(a.fy, b.fy) << when;
  EXPECT_EQ(a.torque, b.torque) << when;
  EXPECT_EQ(a.vx_prev, b.vx_prev) << when;
  EXPECT_EQ(a.vy_prev, b.vy_prev) << when;
  EXPECT_EQ(a.ax_prev, b.ax_prev) << when;
  EXPECT_EQ(a.ay_prev, b.ay_prev) << when;
  EXPECT_EQ(a.alpha_prev, b.alpha_prev) << when;
  EXPECT_EQ(a.radius, b.radius) << when;
  EXPECT_EQ(a.mass, b.mass) << when;
  EXPECT_EQ(a.inv_mass, b.inv_mass) << when;
  EXPECT_EQ(a.inv_inertia, b.inv_inertia) << when;
  EXPECT_EQ(a.id, b.id) << when;
  EXPECT_EQ(a.type, b.type) << when;
}

void expect_same_pairs(const VerletList &a, const VerletList &b, bool list_current,
                       const std::string &when)
{
  EXPECT_EQ(a.first(), b.first()) << when;
  EXPECT_EQ(a.second(), b.second()) << when;
  EXPECT_EQ(a.reduced_mass(), b.reduced_mass()) << when;
  if (list_current) {
    // the build's copy of the pair's radii, read only while the list is current (a list
    // waiting for its rebuild after a removal indexes discs that have moved or gone)
    EXPECT_EQ(a.radius_i(), b.radius_i()) << when;
    EXPECT_EQ(a.radius_j(), b.radius_j()) << when;
  }
  EXPECT_EQ(a.h0(), b.h0()) << when;
  EXPECT_EQ(a.h1(), b.h1()) << when;
  EXPECT_EQ(a.touching(), b.touching()) << when;
  EXPECT_EQ(a.limit_sq(), b.limit_sq()) << when;
  EXPECT_EQ(a.discs_at_build(), b.discs_at_build()) << when;
  EXPECT_EQ(a.builds(), b.builds()) << when;
}

void expect_same_counters(const RunCounters &a, const RunCounters &b, const std::string &when)
{
  EXPECT_EQ(a.initial, b.initial) << when;
  EXPECT_EQ(a.fed, b.fed) << when;
  EXPECT_EQ(a.removed, b.removed) << when;
  EXPECT_EQ(a.overlaps, b.overlaps) << when;
}

// The whole state of two runs, component by component.
void expect_same_run(const Simulation &a, const Simulation &b, const std::string &when)
{
  SCOPED_TRACE(when);
  expect_same_discs(a.discs(), b.discs(), "discs");
  const Population &pa = a.population(), &pb = b.population();
  expect_same_pairs(a.pairs(), b.pairs(), pa.pairs_current(), "pair list");
  expect_same_counters(pa.counters(), pb.counters(), "counters");
  EXPECT_EQ(pa.has_queued(), pb.has_queued()) << "queued disc";
  EXPECT_EQ(pa.pairs_current(), pb.pairs_current()) << "pair list current";
  EXPECT_EQ(a.feeder().random().state, b.feeder().random().state) << "random generator";
  EXPECT_EQ(a.steps_done(), b.steps_done());
  EXPECT_EQ(a.time(), b.time());
  EXPECT_EQ(a.top_series().columns, b.top_series().columns) << "top series";
  EXPECT_EQ(a.energy_series().columns, b.energy_series().columns) << "energy series";
  // each component's own part of the checkpoint
  auto stepper_part = [](const Simulation &s) {
    return part([&s](BinaryWriter &w) {
      std::visit([&w](const auto &stepper) { stepper.write_state(w); }, s.stepper());
    });
  };
  EXPECT_EQ(part([&](BinaryWriter &w) { a.discs().write_state(w); }),
            part([&](BinaryWriter &w) { b.discs().write_state(w); }))
      << "the discs' part";
  EXPECT_EQ(part([&](BinaryWriter &w) { a.pairs().write_state(w), a.pairs().write_run(w); }),
            part([&](BinaryWriter &w) { b.pairs().write_state(w), b.pairs().write_run(w); }))
      << "the pair list's part";
  EXPECT_EQ(
      part([&](BinaryWriter &w) { pa.write_state(w), pa.write_counters(w), pa.write_queue(w); }),
      part([&](BinaryWriter &w) { pb.write_state(w), pb.write_counters(w), pb.write_queue(w); }))
      << "the population's part";
  EXPECT_EQ(stepper_part(a), stepper_part(b)) << "the stepper's part";
  EXPECT_EQ(part([&](BinaryWriter &w) { a.feeder().write_run(w); }),
            part([&](BinaryWriter &w) { b.feeder().write_run(w); }))
      << "the feeder's part";
  EXPECT_EQ(part([&](BinaryWriter &w) { a.write_checkpoint(w); }),
            part([&](BinaryWriter &w) { b.write_checkpoint(w); }))
      << "the whole checkpoint";
}

// A small pile on the 6-disc floor, started from a pile saved after 20 time units of feeding:
// its mobile discs are counted as initial. T = 1 < sqrt(2): a fed disc is released inside the
// previous one, which has fallen only g T^2 / 2 = 1/2 (counted as overlaps).
Parameters crowded_feed_from_a_saved_pile(Mode mode, const std::string &name)
{
  Parameters grow = small_fed_pile(mode, name + "-grow");
  grow.coulomb = CoulombRule::truncate;
  grow.duration = 20.0;
  grow.seed = 4;
  const std::string pile = temp_path(name + "-pile.ckpt");
  {
    Simulation g(grow);
    g.run();
    save_checkpoint(g, pile);
  }
  Parameters p = grow;
  p.output = temp_path(name);
  p.initial = pile;
  p.feed_interval = 1.0;
  p.duration = 200.0;
  p.transient = 1.0;
  p.seed = 5;
  return p;
}

// One step of `a`; true if it removed a disc listed before a disc of a touching pair (the
// step leaves the list's index map pending).
bool removal_shifts_a_contact(Simulation &a)
{
  const std::vector<long> ids = a.discs().id;
  const long removed = a.counters().removed;
  a.step();
  if (a.counters().removed == removed) return false;
  std::size_t first_removed = 0;
  while (first_removed < a.discs().size() && a.discs().id[first_removed] == ids[first_removed])
    ++first_removed;
  const VerletList &list = a.pairs(); // built before the removal, in the old indices
  for (std::size_t q = 0; q < list.pairs(); ++q)
    if (list.touching()[q] && list.second()[q] > first_removed) return true;
  return false;
}

// Saves `a` to a checkpoint, resumes a second run from it and compares the two: at once, and
// after both ran on for 5 time units (5 fed discs, list rebuilds, removal checks).
void expect_resumed_run_equals(Simulation &a, const Parameters &p, const std::string &moment)
{
  const std::string path = temp_path("state.ckpt");
  std::remove(path.c_str());
  save_checkpoint(a, path);
  Parameters pr = p;
  pr.restart = path;
  Simulation b(pr);
  const std::string mode = to_string(p.mode);
  expect_same_run(a, b, mode + ", resumed at " + moment);
  for (int k = 0; k < 5000; ++k) a.step(), b.step();
  expect_same_run(a, b, mode + ", 5 time units after resuming at " + moment);
}

} // namespace

TEST(CheckpointState, AResumedRunEqualsTheUninterruptedRunComponentByComponent)
{
  struct Numerics {
    DiscOrder order;
    RebuildRule rule;
  };
  for (Mode mode : {Mode::paper, Mode::lammps})
    for (Numerics numerics : {Numerics{DiscOrder::insertion, RebuildRule::global},
                              Numerics{DiscOrder::insertion, RebuildRule::local},
                              Numerics{DiscOrder::spatial, RebuildRule::local}}) {
      SCOPED_TRACE(std::string(to_string(mode)) + ", disc order " + to_string(numerics.order) +
                   ", rebuild rule " + to_string(numerics.rule));
      Parameters p = crowded_feed_from_a_saved_pile(mode, "components");
      p.disc_order = numerics.order;
      p.rebuild_rule = numerics.rule;
      Simulation a(p);
      ASSERT_GT(a.counters().initial, 0) << "the saved pile should hold mobile discs";
      // the first step of a run from a saved pile: every disc to start, the list to rebuild
      expect_resumed_run_equals(a, p, "the start of the run");

      // a disc queued for release (inserted on the next step)
      while (!a.population().has_queued()) a.step();
      expect_resumed_run_equals(a, p, "t = " + std::to_string(a.time()) + ", a disc queued");
      ASSERT_GT(a.counters().overlaps, 0) << "the feed should release discs inside others";

      // a removal the pair list has not seen yet (its index map pending), of a disc before a
      // touching pair: the pair's indices shift, and its history must follow it
      bool shifted = false;
      while (!shifted && a.time() < 190.0) shifted = removal_shifts_a_contact(a);
      ASSERT_TRUE(shifted) << "the test needs a disc leaving from before a contact";
      expect_resumed_run_equals(a, p, "t = " + std::to_string(a.time()) + ", a removal");

      // a disc added between steps (paper mode: its Euler start; LAMMPS: the setup evaluation)
      a.add_disc(0.0, 12.0, 0.25, -0.5, 0.125, 0.9);
      expect_resumed_run_equals(a, p, "t = " + std::to_string(a.time()) + ", a disc added");

      // an ordinary step in between: the list current, no disc waiting
      a.step();
      expect_resumed_run_equals(a, p, "t = " + std::to_string(a.time()));
    }
}

// A saved pile (the state block only) starts a new run with the discs and the pairs, with
// their contact history, of the run that saved it; the run itself starts afresh.
TEST(CheckpointState, ASavedPileStartsWithTheDiscsAndContactHistoryItWasSavedWith)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    Parameters grow = small_fed_pile(mode, "saved-pile-grow");
    grow.coulomb = CoulombRule::truncate;
    grow.duration = 25.0;
    const std::string pile = temp_path("saved-pile.ckpt");
    Simulation g(grow);
    g.run();
    save_checkpoint(g, pile);
    Parameters p = grow;
    p.output = temp_path("saved-pile");
    p.initial = pile;
    p.seed = 77;
    Simulation s(p);
    SCOPED_TRACE(to_string(mode));
    expect_same_discs(g.discs(), s.discs(), "discs");
    EXPECT_EQ(g.pairs().first(), s.pairs().first());
    EXPECT_EQ(g.pairs().second(), s.pairs().second());
    EXPECT_EQ(g.pairs().h0(), s.pairs().h0());
    EXPECT_EQ(g.pairs().h1(), s.pairs().h1());
    EXPECT_EQ(g.pairs().touching(), s.pairs().touching());
    EXPECT_FALSE(s.population().pairs_current()) << "the list is rebuilt on the first step";
    EXPECT_EQ(s.counters().initial, static_cast<long>(g.discs().mobile()));
    EXPECT_EQ(s.counters().fed, 0);
    EXPECT_EQ(s.counters().removed, 0);
    EXPECT_EQ(s.steps_done(), 0);
    EXPECT_FALSE(s.population().has_queued());
    EXPECT_TRUE(s.top_series().columns[0].empty());
    EXPECT_EQ(s.feeder().random().state, Random(77).state) << "the random numbers start afresh";
  }
}

// A checkpoint written at the step of a removal, while the pair list built before it still
// indexes more discs than remain (a pair with the last of them), was refused on resuming
// ("pair index out of range": the pairs were checked against the discs of now, not those of
// the build). It resumes, and the resumed run is the uninterrupted one.
TEST(CheckpointState, ACheckpointAtARemovalWithTheListNotYetRebuiltResumes)
{
  for (Mode mode : {Mode::paper, Mode::lammps}) {
    const Parameters p = crowded_feed_from_a_saved_pile(mode, "removal");
    Simulation a(p);
    auto list_beyond_the_discs = [&a] {
      for (std::size_t q = 0; q < a.pairs().pairs(); ++q)
        if (a.pairs().second()[q] >= a.discs().size()) return true;
      return false;
    };
    bool found = false;
    while (!found && a.time() < 190.0) {
      const long removed = a.counters().removed;
      a.step();
      found = a.counters().removed > removed && list_beyond_the_discs();
    }
    ASSERT_TRUE(found) << "the test needs a removal with a listed pair of the last disc";
    expect_resumed_run_equals(a, p, "t = " + std::to_string(a.time()) + ", a removal");
  }
}
