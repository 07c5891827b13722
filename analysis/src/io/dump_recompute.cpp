// The series recomputed from dumps: x_top, y_top, n_pile, top_id, K_l and K_r of every
// snapshot by the pile rule the engines use (sandpile::measure_pile).
#include "io/dump_recompute.hpp"

#include "io/dump_sequence.hpp"

#include <sandpile/number.hpp>
#include <sandpile/pile.hpp>
#include <sandpile/series_schema.hpp>

#include <cmath>

namespace sandpile {

RecomputedSeries recompute_from_dumps(const std::vector<std::string> &paths,
                                      const RecomputeOptions &options)
{
  if (paths.empty()) throw DumpError("recompute: no dump files given");
  RecomputedSeries out;
  // The LAMMPS path's columns: no n_removed (a dump does not tell which discs were removed).
  out.top = top_series(TopColumn::top_id);
  out.energy = energy_series();
  auto keep = [](double t, double interval) {
    if (interval <= 0) return true;
    const double r = t / interval;
    return std::abs(r - std::round(r)) < 1e-6;
  };
  DumpSequence sequence(paths, options.floor_type);
  DumpSnapshot snap;
  while (sequence.next(snap)) {
    const double t = snapshot_time(snap, options.timestep_size);
    const PileObservables obs = measure_pile(snap.discs, options.strip_half_width);
    if (keep(t, options.top_interval)) {
      column(out.top, TopColumn::time).push_back(t);
      column(out.top, TopColumn::x_top).push_back(obs.x_top);
      column(out.top, TopColumn::y_top).push_back(obs.y_top);
      column(out.top, TopColumn::n_pile).push_back(static_cast<double>(obs.n_pile));
      column(out.top, TopColumn::top_id).push_back(static_cast<double>(obs.top_id));
    }
    if (keep(t, options.energy_interval)) {
      column(out.energy, EnergyColumn::time).push_back(t);
      column(out.energy, EnergyColumn::K_l).push_back(obs.K_l);
      column(out.energy, EnergyColumn::K_r).push_back(obs.K_r);
    }
  }
  out.snapshots = sequence.snapshots();
  out.warnings = sequence.warnings();
  out.skipped_duplicates = sequence.skipped_duplicates();
  out.bytes = sequence.bytes();
  out.text_bytes = sequence.text_bytes();
  std::string sources;
  for (const auto &p : paths) sources += (sources.empty() ? "" : " ") + p;
  for (Series *s : {&out.top, &out.energy}) {
    s->parameters = options.parameters;
    s->parameters.emplace_back("source", "lammps-dump");
    s->parameters.emplace_back("dump_files", sources);
    s->parameters.emplace_back("floor_type", std::to_string(options.floor_type));
    s->parameters.emplace_back("strip_half_width", format_number(options.strip_half_width));
  }
  return out;
}

} // namespace sandpile
