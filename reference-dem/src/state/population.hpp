// The discs of a run and their pair list, kept consistent through insertions and removals:
// disc ids, the fed disc queued for insertion, the index map of a removal the list has not seen
// yet (so that the contact history follows its pairs), whether the list is current, and the
// counts of discs in and out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "archive/binary.hpp"
#include "feed/feeder.hpp"
#include "model/discs.hpp"
#include "neighbor/verlet_list.hpp"

namespace sandpile::dem {

struct RunCounters {
  long initial = 0;  // mobile discs at the start (from --initial)
  long fed = 0;      // discs inserted by the feeder
  long removed = 0;  // discs removed below removal_y
  long overlaps = 0; // fed discs released overlapping an existing disc (inserted anyway)
};

class Population {
public:
  static constexpr std::size_t none = static_cast<std::size_t>(-1);

  // The order of the mobile discs in their arrays: as inserted, or renumbered spatially at
  // every list build (--disc-order, model/parameters.hpp).
  using Order = DiscOrder;
  explicit Population(double skin, Order order = Order::insertion,
                      VerletList::RebuildRule rule = VerletList::RebuildRule::global)
      : list_(skin, rule), order_(order)
  {}

  // n fixed discs of diameter 1, touching, centres y = 0, symmetric about x = 0
  void build_floor(int n);
  // Add a mobile disc (tests, state files, the feed). Returns its index.
  std::size_t add(double x, double y, double vx, double vy, double omega, double diameter,
                  int type);

  // The feed's next disc, inserted at the next insert_queued().
  void queue(const FedDisc &disc)
  {
    pending_ = disc;
    insert_pending_ = true;
  }
  bool has_queued() const { return insert_pending_; }
  // Insert the queued disc at rest (counted as fed; a release inside another disc is counted as
  // an overlap and inserted anyway). Returns its index, or `none` if no disc was queued.
  std::size_t insert_queued();
  // Remove the mobile discs below y (counted), keeping the order of the others. Returns the old
  // index of each new index, or an empty map if none was removed.
  std::vector<std::size_t> remove_below(double y);

  // Renumber the mobile discs in the order of rows of unit cells over them, the bottom row first
  // and x within a row (a disc's partners then lie within about three rows of it in every
  // array, and a step's gathers stay in the caches however large the pile); the floor discs
  // keep their places, and discs in one cell their order. Returns the old index of each new
  // index, or an empty map if no disc moved. The pair list must then be rebuilt (it is marked
  // so), and carries the history over.
  std::vector<std::size_t> renumber_spatially();

  // The pair list holds every touching pair of the current positions and indices.
  bool pairs_current() const { return !rebuild_pending_ && !list_.needs_rebuild(discs_); }
  // Rebuild the list if it is not current, renumbering the discs first in spatial order.
  // Returns the renumbering (the old index of each new index), empty if none: whoever keeps
  // disc indices between steps must move them.
  std::vector<std::size_t> update_pairs();
  Order order() const { return order_; }

  Discs &discs() { return discs_; }
  const Discs &discs() const { return discs_; }
  VerletList &pairs() { return list_; }
  const VerletList &pairs() const { return list_; }
  RunCounters &counters() { return counters_; }
  const RunCounters &counters() const { return counters_; }

  // The checkpoint, in three parts at their places in the format (engine/checkpoint.cpp). The
  // state block's: the discs, the pair list, the next disc id, whether a rebuild is pending and
  // the index map of a removal the list has not seen yet. The run block's: the counters and
  // the list's count of builds; and the queued disc (whether one is queued, then the disc).
  // The readers check what they read against the discs read before.
  void write_state(BinaryWriter &w) const;
  void read_state(BinaryReader &r);
  void write_counters(BinaryWriter &w) const;
  void read_counters(BinaryReader &r);
  void write_queue(BinaryWriter &w) const;
  void read_queue(BinaryReader &r);
  // The state of a saved pile (read from r) as the start of a new run: the list is rebuilt on
  // the first step, carrying the saved history over.
  void start_from_saved(const BinaryReader &r);

private:
  Discs discs_;
  VerletList list_;
  Order order_;
  RunCounters counters_;
  long next_id_ = 1;
  bool rebuild_pending_ = true;                     // an insertion or removal since the last build
  std::vector<std::size_t> old_of_new_;             // pending index map of a removal or renumbering
  std::vector<std::uint32_t> cell_of_, cell_start_; // renumber_spatially's scratch
  bool insert_pending_ = false;
  FedDisc pending_{};
};

} // namespace sandpile::dem
