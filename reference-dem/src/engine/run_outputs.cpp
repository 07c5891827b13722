// The files a run writes (all or nothing at its end, .partial when stopped) and their parameter
// lines.
#include "engine/run_outputs.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

#include <sandpile/number.hpp>
#include <sandpile/series.hpp>

#include "engine/checkpoint.hpp"
#include "engine/simulation.hpp"
#include "io/lammps_data.hpp"
#include "io/state_text.hpp"
#include "sandpile_git_commit.hpp"

#ifndef SANDPILE_VERSION
#define SANDPILE_VERSION "unknown"
#endif

namespace sandpile::dem {

std::vector<std::pair<std::string, std::string>> run_parameters(const Simulation &sim)
{
  const Parameters &p = sim.params();
  const auto fmt = sandpile::format_number;
  std::vector<std::pair<std::string, std::string>> out = {
      {"engine", "sandpile-dem"},
      {"version", SANDPILE_VERSION},
      {"engine_commit", SANDPILE_GIT_COMMIT},
      {"T", fmt(p.feed_interval)},
      {"H", fmt(p.drop_height)},
      {"seed", std::to_string(p.seed)},
      {"dt", fmt(p.dt)},
      {"contact_law", p.contact_law_name()},
      {"integrator", p.integrator_name()},
      {"floor_mass_rule", "literal (floor disc mass 1 in m_r)"},
  };
  for (const auto &kv : p.to_pairs()) {
    if (kv.first == "restart" || kv.first == "checkpoint" || kv.first == "carry" ||
        kv.first == "output")
      continue;
    bool present = false;
    for (const auto &o : out) present = present || o.first == kv.first;
    if (!present) out.push_back(kv);
  }
  const RunCounters &c = sim.counters();
  out.emplace_back("discs_initial", std::to_string(c.initial));
  out.emplace_back("discs_fed", std::to_string(c.fed));
  out.emplace_back("discs_removed", std::to_string(c.removed));
  out.emplace_back("discs_present", std::to_string(sim.discs().mobile()));
  out.emplace_back("overlaps_at_release", std::to_string(c.overlaps));
  out.emplace_back("end_time", fmt(sim.time()));
  // resumed from a carried checkpoint: the rows up to then hold the archive's precision
  if (sim.series_rounded_until() >= 0.0)
    out.emplace_back("series_archive_precision_until", fmt(sim.series_rounded_until()));
  return out;
}

namespace {

// Writes the run's two series with `parameters`, in every format the run asks for, to the
// names `path_of(prefix_kind, extension)` gives (prefix_kind: <output>[.partial].top|.energy);
// calls `written` with each path once its file is complete.
template <class PathOf, class Written>
void write_series_files(const Simulation &sim, const std::string &prefix,
                        const std::vector<std::pair<std::string, std::string>> &parameters,
                        PathOf path_of, Written written)
{
  std::stringstream fs(sim.params().formats);
  std::string f;
  while (std::getline(fs, f, ',')) {
    for (const sandpile::Series *series : {&sim.top_series(), &sim.energy_series()}) {
      sandpile::Series s = *series;
      s.parameters = parameters;
      const std::string name = prefix + (series == &sim.top_series() ? ".top" : ".energy");
      const std::string path = path_of(name, f == "txt" ? ".txt" : ".h5");
      if (f == "txt")
        sandpile::write_series_text(path, s);
      else
        sandpile::write_series_hdf5(path, s);
      written(path);
    }
  }
}

} // namespace

void check_outputs_distinct(const Parameters &p)
{
  // (path, the option that asks for it)
  std::vector<std::pair<std::string, std::string>> outputs;
  std::stringstream fs(p.formats);
  std::string f;
  while (std::getline(fs, f, ','))
    for (const char *kind : {".top", ".energy"})
      outputs.emplace_back(p.output + kind + (f == "txt" ? ".txt" : ".h5"),
                           std::string("the ") + (kind + 1) + " series of -o " + p.output);
  const std::pair<const std::string *, const char *> files[] = {
      {&p.checkpoint, "--checkpoint"},
      {&p.save_state, "--save-state"},
      {&p.write_final, "--write-final"},
      {&p.write_lammps_data, "--write-lammps-data"},
      {&p.dump, "--dump"}};
  for (const auto &[path, option] : files)
    if (!path->empty()) outputs.emplace_back(*path, std::string(option) + " " + *path);
  if (!p.carry.empty())
    for (const char *ext : {".ckpt", ".top.h5", ".energy.h5"})
      outputs.emplace_back(p.carry + ext, "the carried copy of --carry " + p.carry);
  // one file whatever the spelling: ./a and a, a symbolic link and its target
  const auto same_file = [](const std::string &path) {
    std::error_code ec;
    std::filesystem::path q =
        std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec);
    if (ec) q = std::filesystem::absolute(path, ec).lexically_normal();
    return q;
  };
  for (std::size_t i = 0; i < outputs.size(); ++i)
    for (std::size_t k = 0; k < i; ++k)
      if (same_file(outputs[i].first) == same_file(outputs[k].first))
        throw ConfigError(outputs[i].first + ": both " + outputs[k].second + " and " +
                          outputs[i].second +
                          " would be written to this file: give each output its own name");
}

void check_outputs_writable(const Parameters &p)
{
  if (!p.output.empty() && p.output.back() == '/')
    throw ConfigError("output: '" + p.output + "' names a folder; give a prefix in it (" +
                      p.output + "run): the series would be hidden files");
  check_outputs_distinct(p);
  std::vector<std::string> paths;
  std::stringstream fs(p.formats);
  std::string f;
  while (std::getline(fs, f, ','))
    for (const char *kind : {".top", ".energy"})
      paths.push_back(p.output + kind + (f == "txt" ? ".txt" : ".h5"));
  for (const std::string *q : {&p.checkpoint, &p.save_state, &p.write_final, &p.write_lammps_data})
    if (!q->empty()) paths.push_back(*q);
  if (!p.carry.empty())
    for (const char *ext : {".ckpt", ".top.h5", ".energy.h5"}) paths.push_back(p.carry + ext);
  for (const auto &path : paths) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
      throw std::runtime_error(path + ": is a directory, where an output file is to be written: "
                                      "checked before the run, nothing was computed");
    const std::string probe = path + ".probe." + std::to_string(::getpid());
    std::FILE *file = std::fopen(probe.c_str(), "wb");
    if (!file)
      throw std::runtime_error(path + ": cannot be written (" + std::strerror(errno) +
                               "): checked before the run, nothing was computed");
    std::fclose(file);
    std::remove(probe.c_str());
  }
}

void write_run_outputs(const Simulation &sim)
{
  const Parameters &p = sim.params();
  const auto parameters = run_parameters(sim);
  // All or nothing: every output is written under a staging name first (each of those atomically
  // itself), and only when all are written are they renamed to their names (a rename needs no
  // space). On a failure (a full disk) the staged files are removed and nothing of the run
  // carries a final name, so a series is never found beside a missing one.
  const std::string stage = ".staged." + std::to_string(::getpid());
  std::vector<std::pair<std::string, std::string>> staged; // staging name, final name
  const auto discard = [&staged] {
    for (const auto &f : staged) std::remove(f.first.c_str());
  };
  try {
    write_series_files(
        sim, p.output, parameters,
        [&staged, &stage](const std::string &name, const char *ext) {
          staged.emplace_back(name + ext + stage, name + ext);
          return staged.back().first;
        },
        [](const std::string &) {});
    if (!p.save_state.empty()) {
      staged.emplace_back(p.save_state + stage, p.save_state);
      save_pile(sim, staged.back().first);
    }
    if (!p.write_final.empty()) {
      staged.emplace_back(p.write_final + stage, p.write_final);
      write_state_text(sim, staged.back().first);
    }
    if (!p.write_lammps_data.empty()) {
      staged.emplace_back(p.write_lammps_data + stage, p.write_lammps_data);
      write_lammps_data(staged.back().first, sim.discs(),
                        p.diameters == DiameterDistribution::classes ? 1 + p.classes : 2,
                        sim.time());
    }
  } catch (const std::exception &e) {
    discard();
    std::string what = e.what();
    // name the output by its final name, not the staging one
    for (const auto &f : staged)
      for (auto at = what.find(f.first); at != std::string::npos; at = what.find(f.first))
        what.replace(at, f.first.size(), f.second);
    throw std::runtime_error(
        what + "; none of this run's outputs was written (they are written all or nothing)" +
        (p.checkpoint.empty() ? std::string()
                              : "; after freeing space, --restart " + p.checkpoint +
                                    " resumes from the last checkpoint"));
  }
  for (const auto &[from, to] : staged) {
    if (std::rename(from.c_str(), to.c_str()) != 0) {
      const int err = errno;
      discard();
      throw std::runtime_error(to + ": cannot rename the written file into place (" +
                               std::strerror(err) + ")");
    }
  }
  // a finished run supersedes the series an earlier, stopped, attempt left (.partial)
  for (const char *kind : {".top", ".energy"})
    for (const char *ext : {".txt", ".h5"})
      std::remove((p.output + ".partial" + kind + ext).c_str());
}

OutputLock lock_output_prefix(const std::string &output)
{
  const auto slash = output.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "" : output.substr(0, slash + 1);
  const std::string base = slash == std::string::npos ? output : output.substr(slash + 1);
  return OutputLock(dir + "." + (base.empty() ? "sandpile" : base) + ".lock",
                    "-o " + output + ": another run",
                    "two runs to one prefix would mix their series: wait for it, or choose "
                    "another -o");
}

std::vector<std::string> write_partial_series(const Simulation &sim, const std::string &reason)
{
  const Parameters &p = sim.params();
  auto parameters = run_parameters(sim);
  parameters.emplace_back("incomplete", reason);
  std::vector<std::string> written;
  write_series_files(
      sim, p.output + ".partial", parameters,
      [](const std::string &name, const char *ext) { return name + ext; },
      [&written](const std::string &path) { written.push_back(path); });
  return written;
}

void write_state_text(const Simulation &sim, const std::string &path)
{
  const Discs &d = sim.discs();
  std::vector<StateDisc> out;
  for (std::size_t k : d.in_id_order())
    if (k >= d.n_fixed)
      out.push_back(
          {d.id[k], d.type[k], d.x[k], d.y[k], d.vx[k], d.vy[k], d.omega[k], 2.0 * d.radius[k]});
  write_state_text_file(path, out, sim.time());
}

} // namespace sandpile::dem
