// One run of the experiment: the steps, feeding, removal, the series and the checkpoints.
#include "engine/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <type_traits>

#include "engine/checkpoint.hpp"
#include "io/checkpoint_file.hpp"
#include "io/state_text.hpp"
#include "timing/phase_clock.hpp"

#include <sandpile/series_schema.hpp>

namespace sandpile::dem {

namespace {
std::variant<PaperStepper, LammpsStepper> stepper_for(const Parameters &p)
{
  if (p.mode == Mode::paper) return PaperStepper(p);
  return LammpsStepper(p);
}
} // namespace

Simulation::Simulation(const Parameters &params)
    : params_(params), population_(params.skin, params.disc_order, params.rebuild_rule),
      stepper_(stepper_for(params)), feeder_(params)
{
  params_.validate();
  energy_steps_ = params_.steps_in(params_.energy_interval, "energy_interval");
  top_steps_ = params_.steps_in(params_.top_interval, "top_interval");
  feed_steps_ = params_.feed_interval > 0.0 ? params_.steps_in(params_.feed_interval, "T") : 0;
  checkpoint_steps_ = params_.checkpoint_interval > 0.0
                          ? params_.steps_in(params_.checkpoint_interval, "checkpoint_interval")
                          : 0;
  dump_steps_ =
      params_.dump_interval > 0.0 ? params_.steps_in(params_.dump_interval, "dump_interval") : 0;
  total_steps_ = params_.duration > 0.0 ? params_.steps_in(params_.duration, "duration") : 0;
  transient_steps_ = std::lround(params_.transient / params_.dt);
  const double inv = 1.0 / params_.dt;
  if (std::fabs(inv - std::round(inv)) < 1e-9 * inv) inv_dt_whole_ = std::round(inv);

  top_ = sandpile::top_series(sandpile::TopColumn::n_removed);
  energy_ = sandpile::energy_series();

  population_.discs().reserve(4096);
  if (!params_.restart.empty()) {
    restore_checkpoint(*this, params_.restart);
  } else {
    population_.build_floor(params_.floor_discs);
    if (!params_.initial.empty()) load_initial(params_.initial);
  }
  if (dump_steps_ > 0) {
    const long cut = dump_.open(params_.dump, !params_.restart.empty(), dump_bytes_at_checkpoint_);
    if (cut > 0)
      std::fprintf(stderr,
                   "sandpile-dem: note: %s: cut back by %ld bytes to its size at the checkpoint "
                   "(%ld bytes): the frames written after it are written again\n",
                   params_.dump.c_str(), cut, dump_bytes_at_checkpoint_);
  }
}

double Simulation::time() const
{
  return inv_dt_whole_ > 0.0 ? static_cast<double>(step_) / inv_dt_whole_
                             : static_cast<double>(step_) * params_.dt;
}

std::size_t Simulation::add_disc(double x, double y, double vx, double vy, double omega,
                                 double diameter, int type)
{
  const std::size_t k = population_.add(x, y, vx, vy, omega, diameter, type);
  std::visit([k](auto &stepper) { stepper.disc_added(k); }, stepper_);
  return k;
}

void Simulation::load_initial(const std::string &path)
{
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error(path + ": is a directory, not a state file (--initial takes a saved "
                                    "pile or a text state file)");
  if (is_checkpoint_file(path)) {
    // A saved pile: discs, pair list with its contact history and rates; the run itself
    // (time, series, counters, random numbers) starts afresh.
    load_saved_pile(*this, path);
    population_.counters() = RunCounters{};
    population_.counters().initial = static_cast<long>(discs().mobile());
    std::visit([](auto &stepper) { stepper.new_start(); }, stepper_);
    return;
  }
  for (const StateDisc &s : read_state_text(path))
    add_disc(s.x, s.y, s.vx, s.vy, s.omega, s.diameter, s.type);
  population_.counters().initial = static_cast<long>(discs().mobile());
}

void Simulation::step()
{
  advance(false);
}

void Simulation::advance(bool defer_final)
{
  const PhaseTimer timer(Phase::step);
  const double gx = params_.gravity * std::sin(params_.gravity_angle);
  const double gy = -params_.gravity * std::cos(params_.gravity_angle);
  std::visit(
      [&](auto &stepper) {
        if constexpr (std::is_same_v<std::decay_t<decltype(stepper)>, LammpsStepper>)
          stepper.step(population_, forces_, gx, gy, defer_final);
        else
          stepper.step(population_, forces_, gx, gy);
      },
      stepper_);
  ++step_;
  after_step();
}

bool Simulation::quiet_after(long s) const
{
  // every condition under which after_step() or run_until() does something at step s
  if (s >= total_steps_ || (s & 1023) == 0) return false;
  if (s % energy_steps_ == 0) return false;
  if (feed_steps_ > 0 && s % feed_steps_ == 0) return false;
  if (dump_steps_ > 0 && s % dump_steps_ == 0) return false;
  if (checkpoint_steps_ > 0 && s % checkpoint_steps_ == 0) return false;
  return true;
}

void Simulation::remove_fallen()
{
  const std::vector<std::size_t> old_of_new = population_.remove_below(params_.removal_y);
  if (old_of_new.empty()) return;
  std::visit([&old_of_new](auto &stepper) { stepper.discs_compacted(old_of_new); }, stepper_);
}

sandpile::PileObservables Simulation::observe()
{
  const Discs &d = population_.discs();
  const VerletList &list = population_.pairs();
  const std::size_t n = d.size();
  // A run that has diverged (a time step the contact law cannot take, or a damaged state)
  // stops at its next sample, before the pile rule is given positions it cannot take.
  for (std::size_t k = 0; k < n; ++k)
    if (!(std::fabs(d.x[k]) <= 1e300 && std::fabs(d.y[k]) <= 1e300)) {
      char what[160];
      std::snprintf(what, sizeof what, "the run diverged by t = %.10g: disc %ld is at (%g, %g)",
                    time(), d.id[k], d.x[k], d.y[k]);
      throw std::runtime_error(what);
    }
  // The pile library reads the disc arrays in place (the floor discs are the first n_fixed).
  sandpile::DiscView view = sandpile::view_of_arrays(d, n);
  view.id = d.id.data();
  view.leading_fixed = d.n_fixed;
  // While the pair list is valid for the current positions it holds every touching pair, and
  // the membership is the pile rule tested on the listed pairs only; otherwise the library
  // finds it with its own cell search.
  sandpile::PileObservables o;
  if (population_.pairs_current()) {
    sandpile::pile_membership_from_pairs(view, list.first().data(), list.second().data(),
                                         list.pairs(), in_pile_);
    o = sandpile::pile_observables(view, in_pile_, params_.strip_half_width);
  } else {
    o = sandpile::measure_pile(view, params_.strip_half_width);
  }
  last_n_pile_ = o.n_pile;
  return o;
}

void Simulation::after_step()
{
  const bool energy_tick = step_ % energy_steps_ == 0;
  const bool feed_tick = feed_steps_ > 0 && step_ % feed_steps_ == 0 && step_ < total_steps_;
  if (energy_tick || feed_tick) {
    const PhaseTimer timer(Phase::observe);
    if (energy_tick) remove_fallen();
    const sandpile::PileObservables o = observe();
    if (energy_tick && step_ > transient_steps_) {
      const double t = time();
      using sandpile::EnergyColumn;
      using sandpile::TopColumn;
      column(energy_, EnergyColumn::time).push_back(t);
      column(energy_, EnergyColumn::K_l).push_back(o.K_l);
      column(energy_, EnergyColumn::K_r).push_back(o.K_r);
      if (step_ % top_steps_ == 0) {
        column(top_, TopColumn::time).push_back(t);
        column(top_, TopColumn::x_top).push_back(o.x_top);
        column(top_, TopColumn::y_top).push_back(o.y_top);
        column(top_, TopColumn::n_pile).push_back(static_cast<double>(o.n_pile));
        column(top_, TopColumn::top_id).push_back(static_cast<double>(o.top_id));
        column(top_, TopColumn::n_removed).push_back(static_cast<double>(counters().removed));
      }
    }
    if (feed_tick) population_.queue(feeder_.next(o.y_top));
  }
  if (dump_steps_ > 0 && step_ % dump_steps_ == 0 && step_ > transient_steps_)
    dump_.write_frame(step_, discs());
  if (checkpoint_steps_ > 0 && step_ % checkpoint_steps_ == 0 && step_ < total_steps_) {
    save_checkpoint(*this, params_.checkpoint);
    if (!params_.carry.empty()) save_carried_checkpoint(*this, params_.carry);
  }
}

void Simulation::run(const std::function<void(const Simulation &)> &progress)
{
  run_until(nullptr, progress);
}

bool Simulation::run_until(const volatile std::sig_atomic_t *stop,
                           const std::function<void(const Simulation &)> &progress)
{
  if (progress) progress(*this);
  while (step_ < total_steps_) {
    advance(quiet_after(step_ + 1));
    if ((step_ & 1023) == 0) {
      if (progress) progress(*this);
      if (stop && *stop) return false;
    }
  }
  if (progress) progress(*this);
  return true;
}

double Simulation::kinetic_energy() const
{
  const Discs &d = population_.discs();
  double e = 0.0;
  for (std::size_t k = d.n_fixed; k < d.size(); ++k)
    e += sandpile::disc_kinetic_energy(d.mass[k], d.radius[k], d.vx[k], d.vy[k], d.omega[k]);
  return e;
}

double Simulation::potential_energy() const
{
  const Discs &d = population_.discs();
  double e = 0.0;
  for (std::size_t k = d.n_fixed; k < d.size(); ++k)
    e += d.mass[k] * params_.gravity *
         (std::cos(params_.gravity_angle) * d.y[k] - std::sin(params_.gravity_angle) * d.x[k]);
  return e;
}

} // namespace sandpile::dem
