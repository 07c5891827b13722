// What the dump reader makes of one file, for the dump fuzz targets: every snapshot read with
// DumpReader (checked against the reader's promises), then the series recompute_from_dumps
// derives from the same file, or the DumpError message (without the file's path) if either
// rejects the file. Two files holding the same dump text, plain and gzip-compressed, must give
// the same outcome.
#pragma once

#include "io/dump_recompute.hpp"
#include "io/dump_sequence.hpp"
#include "io/lammps_dump.hpp"

#include "fuzz_input.hpp"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

namespace sandpile::fuzz {

struct DumpOutcome {
  std::string error; // the DumpError's message after the path; empty if the file was read
  std::vector<std::vector<double>> top, energy;
  std::vector<std::string> warnings; // likewise without the path
  std::size_t snapshots = 0;

  // Bit for bit (a NaN kinetic energy from a zero mass and an overflowing v^2 equals itself).
  bool operator==(const DumpOutcome &o) const
  {
    return error == o.error && same_bits(top, o.top) && same_bits(energy, o.energy) &&
           warnings == o.warnings && snapshots == o.snapshots;
  }

  static bool same_bits(const std::vector<std::vector<double>> &a,
                        const std::vector<std::vector<double>> &b)
  {
    if (a.size() != b.size()) return false;
    for (std::size_t c = 0; c < a.size(); ++c)
      if (a[c].size() != b[c].size() ||
          (!a[c].empty() &&
           std::memcmp(a[c].data(), b[c].data(), a[c].size() * sizeof(double)) != 0))
        return false;
    return true;
  }
};

inline void check_snapshot(const DumpSnapshot &snap)
{
  const DiscState &d = snap.discs;
  const std::size_t n = d.x.size();
  for (std::size_t size : {d.y.size(), d.vx.size(), d.vy.size(), d.omega.size(), d.radius.size(),
                           d.mass.size(), d.id.size(), d.fixed.size(), snap.type.size()})
    if (size != n) contract_broken("a snapshot's arrays differ in length");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(d.x[i]) || !std::isfinite(d.y[i]))
      contract_broken("a non-finite position was accepted");
    if (!(d.radius[i] > 0) || !std::isfinite(d.radius[i]))
      contract_broken("a radius that is not positive and finite was accepted");
    if (!std::isfinite(d.vx[i]) || !std::isfinite(d.vy[i]) || !std::isfinite(d.omega[i]) ||
        !std::isfinite(d.mass[i]))
      contract_broken("a non-finite velocity or mass was accepted");
  }
  if (snap.has_time && !std::isfinite(snap.time)) contract_broken("a non-finite time");
}

inline std::string after_path(const std::string &message, const std::string &path)
{
  return message.compare(0, path.size(), path) == 0 ? message.substr(path.size())
                                                    : "(path missing) " + message;
}

inline DumpOutcome read_dump(const std::string &path)
{
  DumpOutcome out;
  try {
    DumpReader reader(path);
    DumpSnapshot snap;
    while (reader.next(snap)) check_snapshot(snap);
    RecomputeOptions options;
    const RecomputedSeries series = recompute_from_dumps({path}, options);
    out.top = series.top.columns;
    out.energy = series.energy.columns;
    out.snapshots = series.snapshots;
    for (const auto &w : series.warnings) out.warnings.push_back(after_path(w, path));
    for (const auto *s : {&series.top, &series.energy})
      for (const auto &column : s->columns)
        if (column.size() != series.snapshots)
          contract_broken("a recomputed column does not have one row per snapshot");
  } catch (const DumpError &e) {
    out.error = after_path(e.what(), path);
    if (out.error.rfind("(path missing)", 0) == 0)
      contract_broken("a DumpError does not start with the file's path: " + std::string(e.what()));
  }
  return out;
}

} // namespace sandpile::fuzz
