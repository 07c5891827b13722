#include "core/simulation.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "contact/force_loop.hpp"
#include "integrate/adams_bashforth.hpp"
#include "integrate/velocity_verlet.hpp"
#include "io/binary.hpp"
#include "io/checkpoint_file.hpp"
#include "io/lammps_data.hpp"
#include "io/state_text.hpp"
#include "sandpile_git_commit.hpp"

#ifndef SANDPILE_VERSION
#define SANDPILE_VERSION "unknown"
#endif

namespace sandpile::dem {

namespace {
constexpr std::uint64_t payload_tag_state = 0x5354415445ULL; // "STATE"
constexpr std::uint64_t payload_tag_run = 0x52554eULL;       // "RUN"

void put_series(BinaryWriter &w, const sandpile::Series &s)
{
  w.put<std::uint64_t>(s.columns.size());
  for (const auto &c : s.columns) w.put(c);
}
void get_series(BinaryReader &r, sandpile::Series &s)
{
  auto n = r.get<std::uint64_t>();
  if (n != s.names.size())
    r.fail("series has " + std::to_string(n) + " columns, expected " +
           std::to_string(s.names.size()));
  for (auto &c : s.columns) r.get(c);
  for (const auto &c : s.columns)
    if (c.size() != s.columns[0].size()) r.fail("series columns of unequal length");
}
} // namespace

Simulation::Simulation(const Parameters &params)
    : params_(params), list_(params.skin), feeder_(params)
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

  top_.names = {"time", "x_top", "y_top", "n_pile", "top_id", "n_removed"};
  top_.columns.assign(top_.names.size(), {});
  energy_.names = {"time", "K_l", "K_r"};
  energy_.columns.assign(energy_.names.size(), {});

  discs_.reserve(4096);
  if (!params_.restart.empty()) {
    restore(params_.restart);
  } else {
    build_floor();
    if (!params_.initial.empty()) load_initial(params_.initial);
  }
  if (dump_steps_ > 0) dump_.open(params_.dump, !params_.restart.empty());
}

double Simulation::time() const
{
  return inv_dt_whole_ > 0.0 ? static_cast<double>(step_) / inv_dt_whole_
                             : static_cast<double>(step_) * params_.dt;
}

void Simulation::build_floor()
{
  // 80 discs of diameter 1, touching, centres y = 0, symmetric about x = 0.
  const int n = params_.floor_discs;
  for (int k = 0; k < n; ++k) {
    const double x = -0.5 * (n - 1) + k;
    discs_.add(next_id_++, 1, x, 0.0, 1.0, disc_mass(1.0));
  }
  discs_.n_fixed = discs_.size();
}

std::size_t Simulation::add_disc(double x, double y, double vx, double vy, double omega,
                                 double diameter, int type)
{
  if (!(diameter > 0.0) || diameter > 1.0 + 1e-12)
    throw ConfigError("disc diameter " + std::to_string(diameter) + " is not in (0, 1]");
  std::size_t k = discs_.add(next_id_++, type, x, y, diameter, disc_mass(diameter));
  discs_.vx[k] = vx;
  discs_.vy[k] = vy;
  discs_.omega[k] = omega;
  if (!old_of_new_.empty()) old_of_new_.push_back(std::numeric_limits<std::size_t>::max());
  fresh_.push_back(k);
  rebuild_pending_ = true;
  setup_done_ = false; // lammps mode: forces on the new disc are computed before its kick
  return k;
}

void Simulation::load_initial(const std::string &path)
{
  if (is_checkpoint_file(path)) {
    // A saved pile: discs, pair list with its contact history and rates; the run itself
    // (time, series, counters, random numbers) starts afresh.
    const std::string payload = read_checkpoint_file(path);
    BinaryReader r(payload, path);
    std::string saved = r.get_string();
    (void)saved;
    deserialize_state(r, false);
    counters_ = RunCounters{};
    counters_.initial = static_cast<long>(discs_.mobile());
    all_fresh_ = true;
    setup_done_ = false;
    return;
  }
  for (const StateDisc &s : read_state_text(path))
    add_disc(s.x, s.y, s.vx, s.vy, s.omega, s.diameter, s.type);
  counters_.initial = static_cast<long>(discs_.mobile());
}

void Simulation::insert_pending()
{
  if (!insert_pending_) return;
  insert_pending_ = false;
  // A release position inside another disc (T too short for the free fall to clear the
  // previous disc, g T^2 / 2 < 1) is counted, as the LAMMPS feed fix warns about it.
  const double r = 0.5 * pending_.diameter;
  for (std::size_t k = 0; k < discs_.size(); ++k) {
    const double dx = discs_.x[k] - pending_.x, dy = discs_.y[k] - pending_.y;
    const double reach = discs_.radius[k] + r;
    if (dx * dx + dy * dy < reach * reach) {
      ++counters_.overlaps;
      break;
    }
  }
  add_disc(pending_.x, pending_.y, 0.0, 0.0, 0.0, pending_.diameter, pending_.type);
  ++counters_.fed;
}

bool Simulation::list_is_current() const
{
  // a removal or an insertion sets rebuild_pending_; needs_rebuild checks the displacements
  return !rebuild_pending_ && !list_.needs_rebuild(discs_);
}

void Simulation::rebuild_if_needed()
{
  if (!list_is_current()) {
    list_.build(discs_, old_of_new_);
    old_of_new_.clear();
    rebuild_pending_ = false;
  }
}

void Simulation::step()
{
  const double dt = params_.dt;
  const double gx = params_.gravity * std::sin(params_.gravity_angle);
  const double gy = -params_.gravity * std::cos(params_.gravity_angle);
  if (params_.mode == Mode::paper) {
    insert_pending();
    rebuild_if_needed();
    forces_.paper_forces(discs_, list_, PaperContactLaw::from(params_), dt);
    if (all_fresh_) {
      for (std::size_t k = discs_.n_fixed; k < discs_.size(); ++k) ab2_start(discs_, k, gx, gy);
      all_fresh_ = false;
    } else {
      for (std::size_t k : fresh_) ab2_start(discs_, k, gx, gy);
    }
    fresh_.clear();
    ab2_step(discs_, dt, gx, gy);
  } else {
    const LammpsContactLaw law = LammpsContactLaw::from(params_);
    if (!setup_done_) {
      // LAMMPS setup(): forces of the initial state without a history update
      rebuild_if_needed();
      forces_.lammps_forces(discs_, list_, law, dt, LammpsEvaluation::setup);
      setup_done_ = true;
    }
    verlet_initial(discs_, dt, gx, gy);
    if (insert_pending_) {
      insert_pending();
      setup_done_ = true; // the new disc is at rest: its first kick uses the forces below
    }
    rebuild_if_needed();
    forces_.lammps_forces(discs_, list_, law, dt, LammpsEvaluation::step);
    verlet_final(discs_, dt, gx, gy);
    fresh_.clear();
    all_fresh_ = false;
  }
  ++step_;
  after_step();
}

void Simulation::remove_fallen()
{
  std::vector<char> keep;
  bool any = false;
  for (std::size_t k = discs_.n_fixed; k < discs_.size(); ++k)
    if (discs_.y[k] < params_.removal_y) any = true;
  if (!any) return;
  keep.assign(discs_.size(), 1);
  for (std::size_t k = discs_.n_fixed; k < discs_.size(); ++k)
    if (discs_.y[k] < params_.removal_y) {
      keep[k] = 0;
      ++counters_.removed;
    }
  std::vector<std::size_t> old_of_new = discs_.compact(keep);
  // indices of discs still waiting for their Euler start move with the compaction
  std::vector<std::size_t> fresh;
  for (std::size_t k = 0; k < old_of_new.size(); ++k)
    for (std::size_t f : fresh_)
      if (old_of_new[k] == f) fresh.push_back(k);
  fresh_ = std::move(fresh);
  // compose with a pending map (if the list has not been rebuilt since the last removal)
  if (!old_of_new_.empty())
    for (auto &o : old_of_new) o = old_of_new_[o];
  old_of_new_ = std::move(old_of_new);
  rebuild_pending_ = true;
}

sandpile::PileObservables Simulation::observe()
{
  const std::size_t n = discs_.size();
  scratch_.x = discs_.x;
  scratch_.y = discs_.y;
  scratch_.vx = discs_.vx;
  scratch_.vy = discs_.vy;
  scratch_.omega = discs_.omega;
  scratch_.radius = discs_.radius;
  scratch_.mass = discs_.mass;
  scratch_.id = discs_.id;
  scratch_.fixed.assign(n, 0);
  for (std::size_t k = 0; k < discs_.n_fixed; ++k) scratch_.fixed[k] = 1;
  // While the pair list is valid for the current positions it holds every touching pair, and
  // the membership is the pile library's rule (a mobile disc overlapping any other disc,
  // dx^2 + dy^2 < (r_i + r_j)^2) tested on the listed pairs only; otherwise the library finds
  // it with its own cell search.
  sandpile::PileObservables o;
  if (list_is_current()) {
    std::vector<char> &in_pile = in_pile_;
    in_pile.assign(n, 0);
    for (std::size_t p = 0; p < list_.pairs(); ++p) {
      const std::uint32_t i = list_.first()[p], j = list_.second()[p];
      const double dx = discs_.x[i] - discs_.x[j], dy = discs_.y[i] - discs_.y[j];
      const double reach = discs_.radius[i] + discs_.radius[j];
      if (dx * dx + dy * dy < reach * reach) {
        if (i >= discs_.n_fixed) in_pile[i] = 1;
        if (j >= discs_.n_fixed) in_pile[j] = 1;
      }
    }
    o = sandpile::pile_observables(scratch_, in_pile, params_.strip_half_width);
  } else {
    o = sandpile::measure_pile(scratch_, params_.strip_half_width);
  }
  last_n_pile_ = o.n_pile;
  return o;
}

void Simulation::after_step()
{
  const bool energy_tick = step_ % energy_steps_ == 0;
  const bool feed_tick = feed_steps_ > 0 && step_ % feed_steps_ == 0 && step_ < total_steps_;
  if (energy_tick) remove_fallen();
  if (energy_tick || feed_tick) {
    const sandpile::PileObservables o = observe();
    if (energy_tick && step_ > transient_steps_) {
      const double t = time();
      energy_.columns[0].push_back(t);
      energy_.columns[1].push_back(o.K_l);
      energy_.columns[2].push_back(o.K_r);
      if (step_ % top_steps_ == 0) {
        top_.columns[0].push_back(t);
        top_.columns[1].push_back(o.x_top);
        top_.columns[2].push_back(o.y_top);
        top_.columns[3].push_back(static_cast<double>(o.n_pile));
        top_.columns[4].push_back(static_cast<double>(o.top_id));
        top_.columns[5].push_back(static_cast<double>(counters_.removed));
      }
    }
    if (feed_tick) {
      pending_ = feeder_.next(o.y_top);
      insert_pending_ = true;
    }
  }
  if (dump_steps_ > 0 && step_ % dump_steps_ == 0 && step_ > transient_steps_)
    dump_.write_frame(step_, discs_);
  if (checkpoint_steps_ > 0 && step_ % checkpoint_steps_ == 0 && step_ < total_steps_)
    save_checkpoint(params_.checkpoint);
}

void Simulation::run(const std::function<void(const Simulation &)> &progress)
{
  if (progress) progress(*this);
  while (step_ < total_steps_) {
    step();
    if (progress && (step_ & 1023) == 0) progress(*this);
  }
  if (progress) progress(*this);
}

double Simulation::kinetic_energy() const
{
  double e = 0.0;
  for (std::size_t k = discs_.n_fixed; k < discs_.size(); ++k) {
    const double m = discs_.mass[k], r = discs_.radius[k];
    e += 0.5 * m * (discs_.vx[k] * discs_.vx[k] + discs_.vy[k] * discs_.vy[k]) +
         0.5 * disc_inertia(m, r) * discs_.omega[k] * discs_.omega[k];
  }
  return e;
}

double Simulation::potential_energy() const
{
  double e = 0.0;
  for (std::size_t k = discs_.n_fixed; k < discs_.size(); ++k)
    e += discs_.mass[k] * params_.gravity *
         (std::cos(params_.gravity_angle) * discs_.y[k] -
          std::sin(params_.gravity_angle) * discs_.x[k]);
  return e;
}

// --- checkpoints ---------------------------------------------------------------------------

void Simulation::serialize_state(BinaryWriter &w, bool with_run) const
{
  w.put(payload_tag_state);
  const Discs &d = discs_;
  w.put<std::uint64_t>(d.n_fixed);
  w.put(d.x), w.put(d.y), w.put(d.vx), w.put(d.vy), w.put(d.omega);
  w.put(d.fx), w.put(d.fy), w.put(d.torque);
  w.put(d.vx_prev), w.put(d.vy_prev), w.put(d.ax_prev), w.put(d.ay_prev), w.put(d.alpha_prev);
  w.put(d.radius), w.put(d.mass), w.put(d.inv_mass), w.put(d.inv_inertia);
  w.put(d.id), w.put(d.type);
  const VerletList::Saved l = list_.saved();
  w.put(l.first), w.put(l.second), w.put(l.reduced_mass);
  w.put(l.h0), w.put(l.h1);
  w.put(std::vector<std::uint8_t>(l.touching.begin(), l.touching.end())); // 0 or 1
  w.put(l.x_ref), w.put(l.y_ref), w.put(l.limit_sq);
  w.put<std::int64_t>(next_id_);
  w.put<std::uint8_t>(rebuild_pending_);
  w.put(old_of_new_);
  w.put(fresh_);
  w.put<std::uint8_t>(all_fresh_);
  w.put<std::uint8_t>(setup_done_);
  if (!with_run) return;
  w.put(payload_tag_run);
  w.put<std::int64_t>(step_);
  w.put<std::int64_t>(counters_.initial);
  w.put<std::int64_t>(counters_.fed);
  w.put<std::int64_t>(counters_.removed);
  w.put<std::int64_t>(counters_.overlaps);
  w.put<std::int64_t>(list_.builds());
  for (std::uint64_t s : feeder_.random().state) w.put(s);
  w.put<std::uint8_t>(insert_pending_);
  w.put(pending_);
  put_series(w, top_);
  put_series(w, energy_);
}

void Simulation::deserialize_state(BinaryReader &r, bool with_run)
{
  if (r.get<std::uint64_t>() != payload_tag_state) r.fail("state block missing");
  Discs &d = discs_;
  d.n_fixed = r.get<std::uint64_t>();
  r.get(d.x), r.get(d.y), r.get(d.vx), r.get(d.vy), r.get(d.omega);
  r.get(d.fx), r.get(d.fy), r.get(d.torque);
  r.get(d.vx_prev), r.get(d.vy_prev), r.get(d.ax_prev), r.get(d.ay_prev), r.get(d.alpha_prev);
  r.get(d.radius), r.get(d.mass), r.get(d.inv_mass), r.get(d.inv_inertia);
  r.get(d.id), r.get(d.type);
  const std::size_t n = d.x.size();
  for (std::size_t s :
       {d.y.size(), d.vx.size(), d.vy.size(), d.omega.size(), d.fx.size(), d.fy.size(),
        d.torque.size(), d.vx_prev.size(), d.vy_prev.size(), d.ax_prev.size(), d.ay_prev.size(),
        d.alpha_prev.size(), d.radius.size(), d.mass.size(), d.inv_mass.size(),
        d.inv_inertia.size(), d.id.size(), d.type.size()})
    if (s != n) r.fail("disc arrays of unequal length");
  if (d.n_fixed > n) r.fail("more floor discs than discs");
  if (static_cast<long>(d.n_fixed) != params_.floor_discs)
    r.fail("saved state has " + std::to_string(d.n_fixed) +
           " floor discs, floor_discs = " + std::to_string(params_.floor_discs));
  VerletList::Saved l;
  r.get(l.first), r.get(l.second), r.get(l.reduced_mass);
  r.get(l.h0), r.get(l.h1);
  {
    std::vector<std::uint8_t> touching;
    r.get(touching);
    for (std::uint8_t t : touching)
      if (t > 1) r.fail("pair contact flag is not 0 or 1");
    l.touching.assign(touching.begin(), touching.end());
  }
  r.get(l.x_ref), r.get(l.y_ref), r.get(l.limit_sq);
  const std::size_t np = l.first.size();
  for (std::size_t s :
       {l.second.size(), l.reduced_mass.size(), l.h0.size(), l.h1.size(), l.touching.size()})
    if (s != np) r.fail("pair arrays of unequal length");
  for (std::size_t p = 0; p < np; ++p)
    if (l.first[p] >= n || l.second[p] >= n) r.fail("pair index out of range");
  if (l.x_ref.size() != l.y_ref.size() || l.limit_sq.size() != l.x_ref.size())
    r.fail("reference positions of unequal length");
  if (!with_run) {
    // a saved pile used as a new start: its list is rebuilt on the first step
    if (l.x_ref.size() != n) l.x_ref.assign(d.x.begin(), d.x.end());
    if (l.y_ref.size() != n) l.y_ref.assign(d.y.begin(), d.y.end());
  }
  list_.restore(std::move(l), d);
  next_id_ = r.get<std::int64_t>();
  rebuild_pending_ = r.get<std::uint8_t>() != 0;
  r.get(old_of_new_);
  r.get(fresh_);
  for (std::size_t f : fresh_)
    if (f >= n) r.fail("fresh disc index out of range");
  all_fresh_ = r.get<std::uint8_t>() != 0;
  setup_done_ = r.get<std::uint8_t>() != 0;
  if (!with_run) {
    rebuild_pending_ = true; // a saved pile used as a new start
    return;
  }
  if (r.get<std::uint64_t>() != payload_tag_run) r.fail("run block missing");
  step_ = r.get<std::int64_t>();
  counters_.initial = r.get<std::int64_t>();
  counters_.fed = r.get<std::int64_t>();
  counters_.removed = r.get<std::int64_t>();
  counters_.overlaps = r.get<std::int64_t>();
  list_.set_builds(r.get<std::int64_t>());
  for (std::uint64_t &s : feeder_.random().state) s = r.get<std::uint64_t>();
  insert_pending_ = r.get<std::uint8_t>() != 0;
  pending_ = r.get<FedDisc>();
  get_series(r, top_);
  get_series(r, energy_);
  if (!r.at_end()) r.fail("trailing data after the run block");
}

std::string Simulation::checkpoint_payload() const
{
  BinaryWriter w;
  std::ostringstream params;
  for (const auto &[k, v] : params_.to_pairs()) params << k << '=' << v << '\n';
  w.put(params.str());
  serialize_state(w, true);
  return w.bytes;
}

void Simulation::save_checkpoint(const std::string &path) const
{
  write_checkpoint_file(path, checkpoint_payload());
}

void Simulation::restore(const std::string &path)
{
  const std::string payload = read_checkpoint_file(path);
  BinaryReader r(payload, path);
  // The trajectory-changing parameters must be those of the checkpoint.
  std::istringstream saved(r.get_string());
  std::string line;
  std::vector<std::pair<std::string, std::string>> now = params_.to_pairs();
  while (std::getline(saved, line)) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) r.fail("bad parameter line '" + line + "'");
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    if (!Parameters::is_physics_key(key)) continue;
    for (const auto &[k, v] : now)
      if (k == key && v != value)
        throw CheckpointError(path + ": checkpoint was written with " + key + " = " + value +
                              ", this run has " + key + " = " + v);
  }
  deserialize_state(r, true);
  if (step_ > total_steps_)
    throw CheckpointError(path + ": checkpoint is at step " + std::to_string(step_) +
                          ", beyond the end of this run (" + std::to_string(total_steps_) +
                          " steps)");
}

// --- outputs -------------------------------------------------------------------------------

std::vector<std::pair<std::string, std::string>> Simulation::run_parameters() const
{
  auto fmt = [](double v) {
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
  };
  std::vector<std::pair<std::string, std::string>> out = {
      {"engine", "sandpile-dem"},
      {"version", SANDPILE_VERSION},
      {"engine_commit", SANDPILE_GIT_COMMIT},
      {"T", fmt(params_.feed_interval)},
      {"H", fmt(params_.drop_height)},
      {"seed", std::to_string(params_.seed)},
      {"dt", fmt(params_.dt)},
      {"contact_law", params_.contact_law_name()},
      {"integrator", params_.integrator_name()},
      {"floor_mass_rule", "literal (floor disc mass 1 in m_r)"},
  };
  for (const auto &kv : params_.to_pairs()) {
    if (kv.first == "restart" || kv.first == "checkpoint" || kv.first == "output") continue;
    bool present = false;
    for (const auto &o : out) present = present || o.first == kv.first;
    if (!present) out.push_back(kv);
  }
  out.emplace_back("discs_initial", std::to_string(counters_.initial));
  out.emplace_back("discs_fed", std::to_string(counters_.fed));
  out.emplace_back("discs_removed", std::to_string(counters_.removed));
  out.emplace_back("discs_present", std::to_string(discs_.mobile()));
  out.emplace_back("overlaps_at_release", std::to_string(counters_.overlaps));
  out.emplace_back("end_time", fmt(time()));
  return out;
}

void Simulation::write_outputs()
{
  const auto parameters = run_parameters();
  std::stringstream fs(params_.formats);
  std::string f;
  while (std::getline(fs, f, ',')) {
    for (sandpile::Series *s : {&top_, &energy_}) {
      s->parameters = parameters;
      const std::string name = params_.output + (s == &top_ ? ".top" : ".energy");
      if (f == "txt")
        sandpile::write_series_text(name + ".txt", *s);
      else
        sandpile::write_series_hdf5(name + ".h5", *s);
    }
  }
  if (!params_.save_state.empty()) save_checkpoint(params_.save_state);
  if (!params_.write_final.empty()) write_state_text(params_.write_final);
  if (!params_.write_lammps_data.empty())
    write_lammps_data(params_.write_lammps_data, discs_,
                      params_.diameters == DiameterDistribution::classes ? 1 + params_.classes : 2,
                      time());
}

void Simulation::write_state_text(const std::string &path) const
{
  std::vector<StateDisc> out;
  for (std::size_t k = discs_.n_fixed; k < discs_.size(); ++k)
    out.push_back({discs_.id[k], discs_.type[k], discs_.x[k], discs_.y[k], discs_.vx[k],
                   discs_.vy[k], discs_.omega[k], 2.0 * discs_.radius[k]});
  write_state_text_file(path, out, time());
}

} // namespace sandpile::dem
