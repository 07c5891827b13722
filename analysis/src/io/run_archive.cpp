// archive_run: the two series of a run written as an archive, checked, then renamed together.
#include "io/run_archive.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <unistd.h>

namespace sandpile {

namespace {

// The largest relative error of each column of `back` against `s` (and, below 2^B F, the largest
// absolute one), checked against the
// column's bound (an exact column must come back bit for bit). A floored energy may be off by
// the raised bound in at most the rows its storage says were raised.
void check_read_back(const Series &s, const Series &back, ArchivedSeries &a)
{
  const std::vector<ColumnStorage> &storage = a.storage;
  if (back.names != s.names || back.rows() != s.rows())
    throw SeriesError(back.source + ": read back with other columns or rows than " + s.source);
  a.largest_relative_error.assign(s.names.size(), 0.0);
  a.largest_error_below_floor.assign(s.names.size(), 0.0);
  for (std::size_t c = 0; c < s.names.size(); ++c) {
    const ColumnStorage &st = storage[c];
    std::size_t raised = 0;
    for (std::size_t i = 0; i < s.rows(); ++i) {
      const double v = s.columns[c][i], w = back.columns[c][i];
      const double off = std::fabs(w - v);
      const bool within = v == w || off <= st.bound(v);
      if (!within && (st.raised_rows == 0 || off > st.bound(v, true) || ++raised > st.raised_rows))
        throw SeriesError(back.source + ": column '" + s.names[c] + "' row " + std::to_string(i) +
                          " reads back as " + std::to_string(w) + " for " + std::to_string(v) +
                          ", beyond its storage's bound (" + st.describe() + ")");
      // relative where the rule is relative: above 2^B F for a floored column
      auto &rel = a.largest_relative_error[c], &below = a.largest_error_below_floor[c];
      if (std::fabs(v) < std::ldexp(st.floor_step, st.mantissa_bits))
        below = std::max(below, off);
      else if (v != 0.0)
        rel = std::max(rel, off / std::fabs(v));
    }
  }
}

} // namespace

std::vector<ArchivedSeries> archive_run(const std::string &top, const std::string &energy,
                                        const std::string &out_prefix,
                                        const ArchiveOptions &options)
{
  namespace fs = std::filesystem;
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {top, out_prefix + ".top.h5"}, {energy, out_prefix + ".energy.h5"}};
  std::vector<ArchivedSeries> done;
  std::vector<std::string> staged;
  const auto remove_staged = [&staged] {
    std::error_code ec;
    for (const auto &p : staged) fs::remove(p, ec);
  };
  const fs::path parent = fs::path(out_prefix).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec || !fs::is_directory(parent))
      throw SeriesError(parent.string() + ": cannot create the archive's directory" +
                        (ec ? ": " + ec.message() : ""));
  }
  try {
    for (const auto &[source, path] : pairs) {
      const Series s = read_series(source);
      ArchivedSeries a;
      a.source = source;
      a.path = path;
      a.rows = s.rows();
      // staged beside the final name (hidden, this process's: two archives to one prefix do
      // not share it), renamed with the other once both are whole and checked
      const fs::path final_path(path);
      const std::string stage =
          (final_path.parent_path() /
           ("." + final_path.filename().string() + ".staged." + std::to_string(::getpid()) + ".h5"))
              .string();
      staged.push_back(stage);
      try {
        a.storage = write_series_archive(stage, s, options);
        // against what was written: K in place of K_l and K_r for a switching archive
        const bool switching = options.energy_columns == ArchiveOptions::EnergyColumns::switching;
        const Series converted = switching ? kept_series(s, options) : Series{};
        check_read_back(switching ? converted : s, read_series(stage), a);
      } catch (const SeriesError &e) {
        std::string what = e.what(); // named by the archive's own name
        for (auto at = what.find(stage); at != std::string::npos;
             at = what.find(stage, at + path.size()))
          what.replace(at, stage.size(), path);
        throw SeriesError(what);
      }
      a.source_bytes = fs::file_size(source);
      a.archive_bytes = fs::file_size(stage);
      done.push_back(std::move(a));
    }
    for (std::size_t k = 0; k < done.size(); ++k) {
      std::error_code ec;
      fs::rename(staged[k], done[k].path, ec);
      if (ec) {
        for (std::size_t j = 0; j < k; ++j) fs::remove(done[j].path, ec); // both or neither
        throw SeriesError(done[k].path + ": cannot rename the archive into place: " + ec.message());
      }
    }
  } catch (...) {
    remove_staged();
    throw;
  }
  return done;
}

} // namespace sandpile
