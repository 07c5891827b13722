// The checkpoint payload: the parameters, then the blocks of the run's state, each component
// writing and reading its own part; the checks of a resumed run against its parameters.
#include "engine/checkpoint.hpp"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <utility>
#include <variant>
#include <vector>

#include "archive/binary.hpp"
#include "engine/simulation.hpp"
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
} // namespace

// The payload format (version 2 of the container), part by part in this order, each part
// written and read by the component that owns it (so a field added to a component is added to
// its write_* and read_*, next to it):
//   parameters: "key=value\n" lines (Parameters::to_pairs)
//   state block: tag "STATE"
//     Discs (model/discs.hpp): n_fixed; the disc arrays x y vx vy omega fx fy torque vx_prev
//       vy_prev ax_prev ay_prev alpha_prev radius mass inv_mass inv_inertia id type
//     VerletList (neighbor/verlet_list.hpp): first second reduced_mass h0 h1 touching (bytes
//       0/1) x_ref y_ref limit_sq
//     Population (state/population.hpp): next_id; rebuild_pending; old_of_new
//     the stepper (integrate/stepper_flags.hpp): fresh, all_fresh (paper mode's), setup_done
//       (LAMMPS-equivalent mode's)
//   run block: tag "RUN"
//     Simulation: step
//     Population: counters initial fed removed overlaps; VerletList: list builds
//     Feeder (feed/feeder.hpp): the 4 words of the random generator
//     Population: insert_pending; the queued disc
//     Simulation: the top and energy series
void Simulation::write_checkpoint(BinaryWriter &w) const
{
  w.put(payload_tag_state);
  population_.write_state(w);
  std::visit([&w](const auto &stepper) { stepper.write_state(w); }, stepper_);
  w.put(payload_tag_run);
  w.put<std::int64_t>(step_);
  population_.write_counters(w);
  feeder_.write_run(w);
  population_.write_queue(w);
  put_series(w, top_);
  put_series(w, energy_);
}

void Simulation::read_state_block(BinaryReader &r)
{
  if (r.get<std::uint64_t>() != payload_tag_state) r.fail("state block missing");
  population_.read_state(r);
  const std::size_t n_fixed = discs().n_fixed;
  if (static_cast<long>(n_fixed) != params_.floor_discs)
    r.fail("saved state has " + std::to_string(n_fixed) +
           " floor discs, floor_discs = " + std::to_string(params_.floor_discs));
  const std::size_t n = discs().size();
  std::visit([&r, n](auto &stepper) { stepper.read_state(r, n); }, stepper_);
}

void Simulation::read_checkpoint(BinaryReader &r)
{
  read_state_block(r);
  if (r.get<std::uint64_t>() != payload_tag_run) r.fail("run block missing");
  step_ = r.get<std::int64_t>();
  if (step_ < 0) r.fail("negative step " + std::to_string(step_));
  population_.read_counters(r);
  feeder_.read_run(r);
  population_.read_queue(r);
  get_series(r, top_);
  get_series(r, energy_);
  if (!r.at_end()) r.fail("trailing data after the run block");
}

void Simulation::read_saved_pile(BinaryReader &r)
{
  read_state_block(r);
  population_.start_from_saved(r);
}

std::string checkpoint_payload(const Simulation &sim)
{
  BinaryWriter w;
  std::ostringstream params;
  for (const auto &[k, v] : sim.params().to_pairs()) params << k << '=' << v << '\n';
  w.put(params.str());
  sim.write_checkpoint(w);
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
  sim.read_checkpoint(r);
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
  sim.read_saved_pile(r);
}

} // namespace sandpile::dem
