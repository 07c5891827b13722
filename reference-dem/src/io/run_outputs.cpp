#include "io/run_outputs.hpp"

#include <cstdio>
#include <sstream>

#include <sandpile/number.hpp>
#include <sandpile/series.hpp>

#include "core/simulation.hpp"
#include "io/checkpoint.hpp"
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
    if (kv.first == "restart" || kv.first == "checkpoint" || kv.first == "output") continue;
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
  return out;
}

void write_run_outputs(const Simulation &sim)
{
  const Parameters &p = sim.params();
  const auto parameters = run_parameters(sim);
  std::stringstream fs(p.formats);
  std::string f;
  while (std::getline(fs, f, ',')) {
    for (const sandpile::Series *series : {&sim.top_series(), &sim.energy_series()}) {
      sandpile::Series s = *series;
      s.parameters = parameters;
      const std::string name = p.output + (series == &sim.top_series() ? ".top" : ".energy");
      if (f == "txt")
        sandpile::write_series_text(name + ".txt", s);
      else
        sandpile::write_series_hdf5(name + ".h5", s);
    }
  }
  // a finished run supersedes the series an earlier, stopped, attempt left (.partial)
  for (const char *kind : {".top", ".energy"})
    for (const char *ext : {".txt", ".h5"})
      std::remove((p.output + ".partial" + kind + ext).c_str());
  if (!p.save_state.empty()) save_checkpoint(sim, p.save_state);
  if (!p.write_final.empty()) write_state_text(sim, p.write_final);
  if (!p.write_lammps_data.empty())
    write_lammps_data(p.write_lammps_data, sim.discs(),
                      p.diameters == DiameterDistribution::classes ? 1 + p.classes : 2, sim.time());
}

std::vector<std::string> write_partial_series(const Simulation &sim, const std::string &reason)
{
  const Parameters &p = sim.params();
  auto parameters = run_parameters(sim);
  parameters.emplace_back("incomplete", reason);
  std::vector<std::string> written;
  std::stringstream fs(p.formats);
  std::string f;
  while (std::getline(fs, f, ',')) {
    for (const sandpile::Series *series : {&sim.top_series(), &sim.energy_series()}) {
      sandpile::Series s = *series;
      s.parameters = parameters;
      const std::string name =
          p.output + ".partial" + (series == &sim.top_series() ? ".top" : ".energy");
      if (f == "txt") {
        sandpile::write_series_text(name + ".txt", s);
        written.push_back(name + ".txt");
      } else {
        sandpile::write_series_hdf5(name + ".h5", s);
        written.push_back(name + ".h5");
      }
    }
  }
  return written;
}

void write_state_text(const Simulation &sim, const std::string &path)
{
  const Discs &d = sim.discs();
  std::vector<StateDisc> out;
  for (std::size_t k = d.n_fixed; k < d.size(); ++k)
    out.push_back(
        {d.id[k], d.type[k], d.x[k], d.y[k], d.vx[k], d.vy[k], d.omega[k], 2.0 * d.radius[k]});
  write_state_text_file(path, out, sim.time());
}

} // namespace sandpile::dem
