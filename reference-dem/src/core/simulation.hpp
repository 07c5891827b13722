// One run of the sandpile experiment: floor, feeding, removal below the floor, the time
// series of SPEC section 5, checkpoints. Owns the discs, the pair list and the feeder, and
// calls the contact loop and the integrator of the chosen mode.
//
// Order of one step, paper mode (AB2):  insert a pending fed disc; rebuild the pair list if
// needed; contact forces at the state of time t (u_t advanced in the same loop); Euler start
// for discs without previous rates; AB2 update to t + dt.
// LAMMPS-equivalent mode (velocity Verlet, as LAMMPS orders a step): first half kick and
// drift; insert a pending fed disc (LAMMPS inserts in pre_exchange, after the drift, with
// v = 0); rebuild if needed; forces; second half kick.
// After each step: every energy_interval the discs below removal_y are removed (and counted)
// and the samples are recorded (t > transient); every T the top is measured and a disc is
// queued for release at y_top + H; every checkpoint_interval a checkpoint is written.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <sandpile/pile.hpp>
#include <sandpile/series.hpp>

#include "contact/force_loop.hpp"
#include "core/discs.hpp"
#include "core/parameters.hpp"
#include "feed/feeder.hpp"
#include "io/dump_file.hpp"
#include "neighbor/verlet_list.hpp"

namespace sandpile::dem {

struct RunCounters {
  long initial = 0;  // mobile discs at the start (from --initial)
  long fed = 0;      // discs inserted by the feeder
  long removed = 0;  // discs removed below removal_y
  long overlaps = 0; // fed discs released overlapping an existing disc (inserted anyway)
};

class Simulation {
public:
  // A fresh run: floor only, or the state of params.initial; params.restart resumes.
  explicit Simulation(const Parameters &params);

  // Advance to the end of the run (params.duration). `progress` is called now and then with
  // the current step (for the progress line).
  void run(const std::function<void(const Simulation &)> &progress = {});
  void step();

  // Add a mobile disc (tests, state files). Returns its index.
  std::size_t add_disc(double x, double y, double vx, double vy, double omega, double diameter,
                       int type = 2);

  sandpile::PileObservables observe();
  // Files of the run: series (text and/or HDF5), save_state, write_final.
  void write_outputs();
  void save_checkpoint(const std::string &path) const;
  void write_state_text(const std::string &path) const;
  // Physical state for a pile snapshot (discs, pair list, rates) as checkpoint payload.
  std::string checkpoint_payload() const;

  const Parameters &params() const { return params_; }
  // Change the direction of gravity during a run (quasi-static incline tests).
  void set_gravity_angle(double radians) { params_.gravity_angle = radians; }
  const Discs &discs() const { return discs_; }
  Discs &discs() { return discs_; }
  const VerletList &pairs() const { return list_; }
  const ForceLoop &forces() const { return forces_; }
  const RunCounters &counters() const { return counters_; }
  long steps_done() const { return step_; }
  long total_steps() const { return total_steps_; }
  double time() const;
  long last_pile_size() const { return last_n_pile_; }
  const sandpile::Series &top_series() const { return top_; }
  const sandpile::Series &energy_series() const { return energy_; }
  std::vector<std::pair<std::string, std::string>> run_parameters() const;
  // Kinetic energy (translational + rotational) and potential energy m g y of mobile discs.
  double kinetic_energy() const;
  double potential_energy() const;

private:
  void build_floor();
  void load_initial(const std::string &path);
  void restore(const std::string &path);
  void serialize_state(class BinaryWriter &w, bool with_run) const;
  void deserialize_state(class BinaryReader &r, bool with_run);
  void insert_pending();
  void after_step();
  void remove_fallen();
  // The pair list holds every touching pair of the current positions and indices.
  bool list_is_current() const;
  void rebuild_if_needed();

  Parameters params_;
  Discs discs_;
  VerletList list_;
  ForceLoop forces_;
  Feeder feeder_;
  RunCounters counters_;
  long step_ = 0;
  long total_steps_ = 0;
  long energy_steps_ = 0, top_steps_ = 0, feed_steps_ = 0, checkpoint_steps_ = 0;
  long dump_steps_ = 0;
  DumpFile dump_;
  long transient_steps_ = 0;
  long next_id_ = 1;
  double inv_dt_whole_ = 0.0; // 1/dt if that is a whole number (exact sample times), else 0
  bool rebuild_pending_ = true;
  std::vector<std::size_t> old_of_new_; // pending index map of a removal
  bool insert_pending_ = false;
  FedDisc pending_{};
  std::vector<std::size_t> fresh_; // discs whose next step is an Euler start (paper mode)
  bool all_fresh_ = true;          // first step of a run: every disc starts
  bool setup_done_ = false;        // lammps mode: the setup() force evaluation is done
  long last_n_pile_ = 0;
  sandpile::Series top_, energy_;
  sandpile::DiscState scratch_;
  std::vector<char> in_pile_;
};

} // namespace sandpile::dem
