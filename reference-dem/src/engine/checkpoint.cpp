// The checkpoint payload: the complete state of a run, written and restored.
#include "engine/checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

#include "engine/simulation.hpp"
#include "io/binary.hpp"
#include "io/checkpoint_file.hpp"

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
  for (std::size_t c = 0; c < s.columns.size(); ++c)
    for (double v : s.columns[c])
      if (!std::isfinite(v)) r.fail("series column '" + s.names[c] + "' holds a non-finite value");
}

std::string number(double v)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

// The values of a state block that a run computes with: finite; positions within +-1e300 (the
// cell lists bin the discs over the span of the positions, which must stay a finite double);
// radii in (0, 1/2] (diameters up to the unit d = 1); masses > 0. A checkpoint this program
// wrote always passes; one that does not is damaged in a way the checksum does not catch.
void check_values(const BinaryReader &r, const Discs &d, const VerletList::Saved &l)
{
  constexpr double max_coordinate = 1e300;
  auto check = [&r](const std::vector<double> &v, const char *entry, const char *name, double low,
                    double high) {
    for (std::size_t k = 0; k < v.size(); ++k)
      if (!(v[k] >= low && v[k] <= high))
        r.fail(std::string(entry) + " " + std::to_string(k) + ": " + name + " = " + number(v[k]) +
               " is not a finite number in [" + number(low) + ", " + number(high) + "]");
  };
  const double any = std::numeric_limits<double>::max();
  for (const auto *v : {&d.x, &d.y})
    check(*v, "disc", v == &d.x ? "x" : "y", -max_coordinate, max_coordinate);
  const std::pair<const std::vector<double> *, const char *> rates[] = {
      {&d.vx, "vx"},
      {&d.vy, "vy"},
      {&d.omega, "omega"},
      {&d.fx, "fx"},
      {&d.fy, "fy"},
      {&d.torque, "torque"},
      {&d.vx_prev, "vx_prev"},
      {&d.vy_prev, "vy_prev"},
      {&d.ax_prev, "ax_prev"},
      {&d.ay_prev, "ay_prev"},
      {&d.alpha_prev, "alpha_prev"}};
  for (const auto &[v, name] : rates) check(*v, "disc", name, -any, any);
  const double tiny = std::numeric_limits<double>::min();
  check(d.radius, "disc", "radius", tiny, 0.5);
  check(d.mass, "disc", "mass", tiny, any);
  check(d.inv_mass, "disc", "inv_mass", tiny, any);
  check(d.inv_inertia, "disc", "inv_inertia", tiny, any);
  check(l.reduced_mass, "pair", "reduced_mass", tiny, any);
  check(l.h0, "pair", "history h0", -any, any);
  check(l.h1, "pair", "history h1", -any, any);
  check(l.x_ref, "disc", "x at the list build", -max_coordinate, max_coordinate);
  check(l.y_ref, "disc", "y at the list build", -max_coordinate, max_coordinate);
  check(l.limit_sq, "disc", "displacement limit", 0.0, any);
}
} // namespace

// The payload format (version 2 of the container), field by field in this order:
//   parameters: "key=value\n" lines (Parameters::to_pairs)
//   state block: tag "STATE"; n_fixed; the disc arrays x y vx vy omega fx fy torque vx_prev
//     vy_prev ax_prev ay_prev alpha_prev radius mass inv_mass inv_inertia id type; the pair
//     list first second reduced_mass h0 h1 touching (bytes 0/1) x_ref y_ref limit_sq; next_id;
//     rebuild_pending; old_of_new; then the steppers' flags: fresh, all_fresh (paper mode's),
//     setup_done (LAMMPS-equivalent mode's). Each mode writes the other mode's flags as they
//     stand after any step of it (empty, 0, 0) and ignores them on reading.
//   run block: tag "RUN"; step; counters initial fed removed overlaps; list builds; the 4 words
//     of the random generator; insert_pending; the queued disc; the top and energy series.
struct CheckpointCodec {
  static void write_state(BinaryWriter &w, const Simulation &sim, bool with_run)
  {
    const Population &pop = sim.population_;
    w.put(payload_tag_state);
    const Discs &d = pop.discs_;
    w.put<std::uint64_t>(d.n_fixed);
    w.put(d.x), w.put(d.y), w.put(d.vx), w.put(d.vy), w.put(d.omega);
    w.put(d.fx), w.put(d.fy), w.put(d.torque);
    w.put(d.vx_prev), w.put(d.vy_prev), w.put(d.ax_prev), w.put(d.ay_prev), w.put(d.alpha_prev);
    w.put(d.radius), w.put(d.mass), w.put(d.inv_mass), w.put(d.inv_inertia);
    w.put(d.id), w.put(d.type);
    const VerletList::Saved l = pop.list_.saved();
    w.put(l.first), w.put(l.second), w.put(l.reduced_mass);
    w.put(l.h0), w.put(l.h1);
    w.put(std::vector<std::uint8_t>(l.touching.begin(), l.touching.end())); // 0 or 1
    w.put(l.x_ref), w.put(l.y_ref), w.put(l.limit_sq);
    w.put<std::int64_t>(pop.next_id_);
    w.put<std::uint8_t>(pop.rebuild_pending_);
    w.put(pop.old_of_new_);
    if (const auto *paper = std::get_if<PaperStepper>(&sim.stepper_)) {
      w.put(paper->fresh_);
      w.put<std::uint8_t>(paper->all_fresh_);
      w.put<std::uint8_t>(0);
    } else {
      w.put(std::vector<std::size_t>{});
      w.put<std::uint8_t>(0);
      w.put<std::uint8_t>(std::get<LammpsStepper>(sim.stepper_).setup_done_);
    }
    if (!with_run) return;
    w.put(payload_tag_run);
    w.put<std::int64_t>(sim.step_);
    w.put<std::int64_t>(pop.counters_.initial);
    w.put<std::int64_t>(pop.counters_.fed);
    w.put<std::int64_t>(pop.counters_.removed);
    w.put<std::int64_t>(pop.counters_.overlaps);
    w.put<std::int64_t>(pop.list_.builds());
    for (std::uint64_t s : sim.feeder_.random().state) w.put(s);
    w.put<std::uint8_t>(pop.insert_pending_);
    w.put(pop.pending_);
    put_series(w, sim.top_);
    put_series(w, sim.energy_);
  }

  static void read_state(BinaryReader &r, Simulation &sim, bool with_run)
  {
    Population &pop = sim.population_;
    if (r.get<std::uint64_t>() != payload_tag_state) r.fail("state block missing");
    Discs &d = pop.discs_;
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
    if (static_cast<long>(d.n_fixed) != sim.params_.floor_discs)
      r.fail("saved state has " + std::to_string(d.n_fixed) +
             " floor discs, floor_discs = " + std::to_string(sim.params_.floor_discs));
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
    check_values(r, d, l);
    if (!with_run) {
      // a saved pile used as a new start: its list is rebuilt on the first step
      if (l.x_ref.size() != n) l.x_ref.assign(d.x.begin(), d.x.end());
      if (l.y_ref.size() != n) l.y_ref.assign(d.y.begin(), d.y.end());
    }
    pop.list_.restore(std::move(l), d);
    pop.next_id_ = r.get<std::int64_t>();
    pop.rebuild_pending_ = r.get<std::uint8_t>() != 0;
    r.get(pop.old_of_new_);
    if (!pop.old_of_new_.empty() && pop.old_of_new_.size() != n)
      r.fail("the index map of the last removal has " + std::to_string(pop.old_of_new_.size()) +
             " entries for " + std::to_string(n) + " discs");
    std::vector<std::size_t> fresh;
    r.get(fresh);
    for (std::size_t f : fresh)
      if (f >= n) r.fail("fresh disc index out of range");
    const bool all_fresh = r.get<std::uint8_t>() != 0;
    const bool setup_done = r.get<std::uint8_t>() != 0;
    if (auto *paper = std::get_if<PaperStepper>(&sim.stepper_)) {
      paper->fresh_ = std::move(fresh);
      paper->all_fresh_ = all_fresh;
    } else {
      std::get<LammpsStepper>(sim.stepper_).setup_done_ = setup_done;
    }
    if (!with_run) {
      pop.rebuild_pending_ = true;
      return;
    }
    if (r.get<std::uint64_t>() != payload_tag_run) r.fail("run block missing");
    sim.step_ = r.get<std::int64_t>();
    if (sim.step_ < 0) r.fail("negative step " + std::to_string(sim.step_));
    pop.counters_.initial = r.get<std::int64_t>();
    pop.counters_.fed = r.get<std::int64_t>();
    pop.counters_.removed = r.get<std::int64_t>();
    pop.counters_.overlaps = r.get<std::int64_t>();
    pop.list_.set_builds(r.get<std::int64_t>());
    for (std::uint64_t &s : sim.feeder_.random().state) s = r.get<std::uint64_t>();
    pop.insert_pending_ = r.get<std::uint8_t>() != 0;
    pop.pending_ = r.get<FedDisc>();
    if (pop.insert_pending_ &&
        !(std::fabs(pop.pending_.x) <= 1e300 && std::fabs(pop.pending_.y) <= 1e300 &&
          pop.pending_.diameter > 0.0 && pop.pending_.diameter <= 1.0))
      r.fail("the queued disc (x " + number(pop.pending_.x) + ", y " + number(pop.pending_.y) +
             ", diameter " + number(pop.pending_.diameter) + ") is not a disc this run can insert");
    get_series(r, sim.top_);
    get_series(r, sim.energy_);
    if (!r.at_end()) r.fail("trailing data after the run block");
  }
};

std::string checkpoint_payload(const Simulation &sim)
{
  BinaryWriter w;
  std::ostringstream params;
  for (const auto &[k, v] : sim.params().to_pairs()) params << k << '=' << v << '\n';
  w.put(params.str());
  CheckpointCodec::write_state(w, sim, true);
  return w.bytes;
}

void save_checkpoint(const Simulation &sim, const std::string &path)
{
  write_checkpoint_file(path, checkpoint_payload(sim));
}

void restore_checkpoint(Simulation &sim, const std::string &path)
{
  const std::string payload = read_checkpoint_file(path);
  BinaryReader r(payload, path);
  // The trajectory-changing parameters must be those of the checkpoint.
  std::istringstream saved(r.get_string());
  std::string line;
  const std::vector<std::pair<std::string, std::string>> now = sim.params().to_pairs();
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
  CheckpointCodec::read_state(r, sim, true);
  if (sim.steps_done() > sim.total_steps())
    throw CheckpointError(path + ": checkpoint is at step " + std::to_string(sim.steps_done()) +
                          ", beyond the end of this run (" + std::to_string(sim.total_steps()) +
                          " steps)");
}

void load_saved_pile(Simulation &sim, const std::string &path)
{
  const std::string payload = read_checkpoint_file(path);
  BinaryReader r(payload, path);
  (void)r.get_string(); // the parameters it was grown with
  CheckpointCodec::read_state(r, sim, false);
}

} // namespace sandpile::dem
