// One run of the sandpile experiment: floor, feeding, removal below the floor, the time
// series of SPEC section 5, checkpoints. Owns the discs and their pair list (Population), the
// force loop, the feeder and the stepper of the chosen mode (integrate/paper_step.hpp,
// integrate/lammps_step.hpp: the order of one step), and schedules what happens between steps.
//
// After each step: every energy_interval the discs below removal_y are removed (and counted)
// and the samples are recorded (t > transient); every T the top is measured and a disc is
// queued for release at y_top + H; every checkpoint_interval a checkpoint is written
// (engine/checkpoint.hpp). The files of the run are written by engine/run_outputs.hpp.
#pragma once

#include <csignal>
#include <cstdint>
#include <functional>
#include <string>
#include <variant>
#include <vector>

#include <sandpile/pile.hpp>
#include <sandpile/series.hpp>

#include "archive/binary.hpp"
#include "contact/force_loop.hpp"
#include "feed/feeder.hpp"
#include "integrate/lammps_step.hpp"
#include "integrate/paper_step.hpp"
#include "io/dump_file.hpp"
#include "model/discs.hpp"
#include "model/parameters.hpp"
#include "neighbor/verlet_list.hpp"
#include "state/population.hpp"

namespace sandpile::dem {

class Simulation {
public:
  // A fresh run: floor only, or the state of params.initial; params.restart resumes.
  explicit Simulation(const Parameters &params);

  // Advance to the end of the run (params.duration). `progress` is called now and then with
  // the current step (for the progress line).
  void run(const std::function<void(const Simulation &)> &progress = {});
  // The same, stopping early (after a whole step) once *stop is non-zero, checked every 1024
  // steps (a signal handler sets it: SIGTERM from a scheduler). True if the run finished.
  bool run_until(const volatile std::sig_atomic_t *stop,
                 const std::function<void(const Simulation &)> &progress = {});
  void step();

  // Add a mobile disc (tests, state files). Returns its index.
  std::size_t add_disc(double x, double y, double vx, double vy, double omega, double diameter,
                       int type = 2);

  sandpile::PileObservables observe();

  const Parameters &params() const { return params_; }
  // Change the direction of gravity during a run (quasi-static incline tests).
  void set_gravity_angle(double radians) { params_.gravity_angle = radians; }
  const Discs &discs() const { return population_.discs(); }
  Discs &discs() { return population_.discs(); }
  const VerletList &pairs() const { return population_.pairs(); }
  const ForceLoop &forces() const { return forces_; }
  const RunCounters &counters() const { return population_.counters(); }
  long steps_done() const { return step_; }
  long total_steps() const { return total_steps_; }
  double time() const;
  long last_pile_size() const { return last_n_pile_; }
  const sandpile::Series &top_series() const { return top_; }
  const sandpile::Series &energy_series() const { return energy_; }
  // Kinetic energy (translational + rotational) and potential energy m g y of mobile discs.
  double kinetic_energy() const;
  double potential_energy() const;

  // The components, read-only (tests compare them component by component).
  const Population &population() const { return population_; }
  const std::variant<PaperStepper, LammpsStepper> &stepper() const { return stepper_; }
  const Feeder &feeder() const { return feeder_; }

  // The checkpoint's blocks, each component writing and reading its own part (the format and
  // the file are in engine/checkpoint.{hpp,cpp}): the state block and the run block. The run
  // block holds the series (SeriesPlace::payload), or, in a carried checkpoint, only their row
  // counts and last times, the series being kept in archives beside it (SeriesPlace::archives).
  enum class SeriesPlace { payload, archives };
  // The state block alone (a saved pile's).
  void write_state(BinaryWriter &w) const;
  void write_checkpoint(BinaryWriter &w, SeriesPlace place = SeriesPlace::payload) const;
  // Resume: both blocks. For a carried checkpoint `read_archived` is called to fill the two
  // series (names set, columns empty) from their archives; it must be given for one.
  using ArchivedSeriesReader = std::function<void(sandpile::Series &top, sandpile::Series &energy)>;
  void read_checkpoint(BinaryReader &r, const ArchivedSeriesReader &read_archived = {});
  // For a run resumed from a carried checkpoint: the series rows up to this time hold the
  // archive's precision (series_archive.hpp), not the run's own (negative: none).
  double series_rounded_until() const { return series_rounded_until_; }
  // A saved pile: the state block only; the run (time, series, counters, random numbers) starts
  // afresh and the list is rebuilt on the first step.
  void read_saved_pile(BinaryReader &r);

private:
  // One step; with defer_final the LAMMPS-equivalent mode leaves its second half kick for the
  // next step (run_until, for a step after which nothing happens).
  void advance(bool defer_final);
  // after_step() at step s reads and changes nothing, and run_until() neither reports progress
  // nor checks its stop flag there (the state may be half a kick short at such a step)
  bool quiet_after(long s) const;
  void read_state_block(BinaryReader &r);
  // The optional dump block after the run block (dump_bytes_at_checkpoint_).
  void read_dump_block(BinaryReader &r);
  void load_initial(const std::string &path);
  void after_step();
  void remove_fallen();

  Parameters params_;
  Population population_;
  ForceLoop forces_;
  std::variant<PaperStepper, LammpsStepper> stepper_;
  Feeder feeder_;
  long step_ = 0;
  long total_steps_ = 0;
  long energy_steps_ = 0, top_steps_ = 0, feed_steps_ = 0, checkpoint_steps_ = 0;
  long dump_steps_ = 0;
  DumpFile dump_;
  long dump_bytes_at_checkpoint_ = -1; // read from the checkpoint resumed (-1: none recorded)
  long transient_steps_ = 0;
  double inv_dt_whole_ = 0.0; // 1/dt if that is a whole number (exact sample times), else 0
  long last_n_pile_ = 0;
  sandpile::Series top_, energy_;
  double series_rounded_until_ = -1.0;
  std::vector<char> in_pile_; // observe(): pile membership, kept to reuse its storage
};

} // namespace sandpile::dem
