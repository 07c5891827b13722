// The checkpoint payload: the parameters, then the blocks of the run's state, each component
// writing and reading its own part; the checks of a resumed run against its parameters.
#include "engine/checkpoint.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <utility>
#include <variant>
#include <vector>

#include <unistd.h>

#include <sandpile/series_archive.hpp>

#include "archive/binary.hpp"
#include "engine/simulation.hpp"
#include "io/checkpoint_file.hpp"

namespace sandpile::dem {

namespace {
constexpr std::uint64_t payload_tag_state = 0x5354415445ULL; // "STATE"
constexpr std::uint64_t payload_tag_run = 0x52554eULL;       // "RUN"
// the run block of a run resumed from a carried checkpoint: the series, then the time up to
// which their rows hold the archive's precision
constexpr std::uint64_t payload_tag_run_rounded = 0x52554e52ULL; // "RUNR"
// the run block of a carried checkpoint: each series' row count and last time, the series in
// archives beside the file
constexpr std::uint64_t payload_tag_run_archived = 0x52554e41ULL; // "RUNA"
// in place of the run block: a saved pile (--save-state), the state block alone
constexpr std::uint64_t payload_tag_pile = 0x50494c45ULL; // "PILE"
// after the run block of a run with a dump: the dump's size in bytes when the checkpoint was
// written
constexpr std::uint64_t payload_tag_dump = 0x44554d50ULL; // "DUMP"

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

// A carried checkpoint keeps, of each series, its row count and last time (0 if empty), which
// the archives read beside it must match.
void put_series_extent(BinaryWriter &w, const sandpile::Series &s)
{
  w.put<std::uint64_t>(s.rows());
  w.put<double>(s.rows() > 0 ? s.columns[0].back() : 0.0);
}
struct SeriesExtent {
  std::uint64_t rows = 0;
  double last_time = 0.0;
};
SeriesExtent get_series_extent(BinaryReader &r)
{
  SeriesExtent e;
  e.rows = r.get<std::uint64_t>();
  e.last_time = r.get<double>();
  return e;
}

// <prefix>.ckpt -> <prefix>: the carried checkpoint's archives are <prefix>.top.h5, .energy.h5
std::string carried_prefix_of(const std::string &checkpoint_path)
{
  const std::string ext = ".ckpt";
  if (checkpoint_path.size() > ext.size() &&
      checkpoint_path.compare(checkpoint_path.size() - ext.size(), ext.size(), ext) == 0)
    return checkpoint_path.substr(0, checkpoint_path.size() - ext.size());
  return checkpoint_path;
}

// Fills `into` (names set) from the archive at `path`, which must hold the same columns.
void read_archived_series(const std::string &checkpoint_path, const std::string &path,
                          sandpile::Series &into)
{
  sandpile::Series s;
  try {
    s = sandpile::read_series_hdf5(path);
  } catch (const std::exception &e) {
    throw CheckpointError(checkpoint_path + ": its carried series cannot be read: " + e.what());
  }
  if (s.names != into.names)
    throw CheckpointError(checkpoint_path + ": carried series " + path +
                          " has other columns than this run's series");
  into.columns = std::move(s.columns);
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
//   The run block's tag says where the series are:
//     "RUN"  the series, as above
//     "RUNR" the series, then the time up to which their rows hold the archive's precision (a
//            run resumed from a carried checkpoint)
//     "RUNA" a carried checkpoint: for the top and then the energy series, the row count and
//            the last time (0 if empty); the series are in <prefix>.top.h5 and
//            <prefix>.energy.h5 beside <prefix>.ckpt (series_archive.hpp's archives)
//   dump block (a run with --dump; checkpoints written before it was added have none): tag
//     "DUMP", the dump file's size in bytes, to which a resumed run cuts the file back
//   A saved pile (--save-state) ends after the state block with the tag "PILE": it starts
//   runs (--initial), it resumes none.
void Simulation::write_state(BinaryWriter &w) const
{
  w.put(payload_tag_state);
  population_.write_state(w);
  std::visit([&w](const auto &stepper) { stepper.write_state(w); }, stepper_);
}

void Simulation::write_checkpoint(BinaryWriter &w, SeriesPlace place) const
{
  write_state(w);
  const bool rounded = series_rounded_until_ >= 0.0;
  w.put(place == SeriesPlace::archives ? payload_tag_run_archived
        : rounded                      ? payload_tag_run_rounded
                                       : payload_tag_run);
  w.put<std::int64_t>(step_);
  population_.write_counters(w);
  feeder_.write_run(w);
  population_.write_queue(w);
  if (place == SeriesPlace::archives) {
    put_series_extent(w, top_);
    put_series_extent(w, energy_);
  } else {
    put_series(w, top_);
    put_series(w, energy_);
    if (rounded) w.put<double>(series_rounded_until_);
  }
  if (dump_.is_open()) {
    w.put(payload_tag_dump);
    w.put<std::int64_t>(dump_.bytes());
  }
}

void Simulation::read_dump_block(BinaryReader &r)
{
  dump_bytes_at_checkpoint_ = -1;
  if (r.at_end()) return;
  if (r.get<std::uint64_t>() != payload_tag_dump) r.fail("trailing data after the run block");
  dump_bytes_at_checkpoint_ = r.get<std::int64_t>();
  if (dump_bytes_at_checkpoint_ < 0)
    r.fail("negative dump size " + std::to_string(dump_bytes_at_checkpoint_));
  if (!r.at_end()) r.fail("trailing data after the dump block");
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

void Simulation::read_checkpoint(BinaryReader &r, const ArchivedSeriesReader &read_archived)
{
  read_state_block(r);
  const auto tag = r.get<std::uint64_t>();
  if (tag == payload_tag_pile)
    r.fail("a saved pile (--save-state), not the checkpoint of a run: start a run from it with "
           "--initial");
  if (tag != payload_tag_run && tag != payload_tag_run_rounded && tag != payload_tag_run_archived)
    r.fail("run block missing");
  step_ = r.get<std::int64_t>();
  if (step_ < 0) r.fail("negative step " + std::to_string(step_));
  population_.read_counters(r);
  feeder_.read_run(r);
  population_.read_queue(r);
  series_rounded_until_ = -1.0;
  if (tag == payload_tag_run_archived) {
    if (!read_archived) r.fail("a carried checkpoint, read where its archives are not known");
    const SeriesExtent top = get_series_extent(r), energy = get_series_extent(r);
    read_dump_block(r);
    read_archived(top_, energy_);
    for (const auto &[series, extent] : {std::pair{&top_, top}, std::pair{&energy_, energy}})
      if (series->rows() != extent.rows ||
          (extent.rows > 0 && series->columns[0].back() != extent.last_time))
        r.fail("its carried " + std::string(series == &top_ ? "top" : "energy") + " series holds " +
               std::to_string(series->rows()) + " rows, the checkpoint " +
               std::to_string(extent.rows) +
               ": they are not one copy (cut while being written, or files of two copies)");
    series_rounded_until_ = std::max(top.last_time, energy.last_time);
    return;
  }
  get_series(r, top_);
  get_series(r, energy_);
  if (tag == payload_tag_run_rounded) {
    series_rounded_until_ = r.get<double>();
    if (!(series_rounded_until_ >= 0.0)) r.fail("negative time of the rounded series rows");
  }
  read_dump_block(r);
}

void Simulation::read_saved_pile(BinaryReader &r)
{
  read_state_block(r);
  population_.start_from_saved(r);
}

namespace {
// Every payload starts with the parameters, "key=value\n" lines.
BinaryWriter payload_with_parameters(const Simulation &sim)
{
  BinaryWriter w;
  std::ostringstream params;
  for (const auto &[k, v] : sim.params().to_pairs()) params << k << '=' << v << '\n';
  w.put(params.str());
  return w;
}
} // namespace

std::string checkpoint_payload(const Simulation &sim)
{
  BinaryWriter w = payload_with_parameters(sim);
  sim.write_checkpoint(w);
  return w.bytes;
}

void save_checkpoint(const Simulation &sim, const std::string &path)
{
  write_checkpoint_file(path, checkpoint_payload(sim));
}

void save_pile(const Simulation &sim, const std::string &path)
{
  BinaryWriter w = payload_with_parameters(sim);
  sim.write_state(w);
  w.put(payload_tag_pile);
  write_checkpoint_file(path, w.bytes);
}

void save_carried_checkpoint(const Simulation &sim, const std::string &prefix)
{
  // Before the first rows of both series (in the transient) there is nothing to archive (an
  // archive holds at least one row): the copy is then a plain checkpoint, and archives an
  // earlier run left under the prefix are removed.
  if (sim.top_series().rows() == 0 || sim.energy_series().rows() == 0) {
    write_checkpoint_file(prefix + ".ckpt", checkpoint_payload(sim));
    std::remove((prefix + ".top.h5").c_str());
    std::remove((prefix + ".energy.h5").c_str());
    return;
  }
  BinaryWriter w = payload_with_parameters(sim);
  sim.write_checkpoint(w, Simulation::SeriesPlace::archives);
  // The three files are written under staging names, then renamed: the copy is whole unless
  // cut between the renames, which a restart finds (the extents disagree) and says.
  const std::string stage = ".staged." + std::to_string(::getpid());
  const std::vector<std::pair<std::string, std::string>> files = {
      {prefix + ".top.h5" + stage, prefix + ".top.h5"},
      {prefix + ".energy.h5" + stage, prefix + ".energy.h5"},
      {prefix + ".ckpt" + stage, prefix + ".ckpt"}};
  const auto discard = [&files] {
    for (const auto &f : files) std::remove(f.first.c_str());
  };
  try {
    for (const sandpile::Series *series : {&sim.top_series(), &sim.energy_series()}) {
      sandpile::Series s = *series;
      s.parameters = {{"carried_checkpoint", prefix + ".ckpt"},
                      {"step", std::to_string(sim.steps_done())}};
      sandpile::write_series_archive(files[series == &sim.top_series() ? 0 : 1].first, s);
    }
    write_checkpoint_file(files[2].first, w.bytes);
  } catch (...) {
    discard();
    throw;
  }
  for (const auto &[from, to] : files)
    if (std::rename(from.c_str(), to.c_str()) != 0) {
      const int err = errno;
      discard();
      throw std::runtime_error(to + ": cannot rename the carried copy into place (" +
                               std::strerror(err) + ")");
    }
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
  const std::string prefix = carried_prefix_of(path);
  sim.read_checkpoint(r, [&](sandpile::Series &top, sandpile::Series &energy) {
    read_archived_series(path, prefix + ".top.h5", top);
    read_archived_series(path, prefix + ".energy.h5", energy);
  });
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
