// Several dump files as one sequence of snapshots (repeated timesteps skipped, the precision
// warning per file), the snapshot that `snapshot` and `movie` draw, and the series written
// beside a dump.
#include "io/dump_sequence.hpp"

#include <sandpile/number.hpp>

#include <cmath>
#include <cstdio>

namespace sandpile {

std::string low_precision_warning(const std::string &path, int digits)
{
  return path + ": the coordinates have at most " + std::to_string(digits) +
         " significant digits (LAMMPS's default dump format %g): a resting contact overlaps by "
         "about 1e-4, the size of that rounding, so contacts, the pile and its top computed "
         "from this dump can be wrong; write dumps with 'dump_modify <dump-ID> format float "
         "%.10g' (as inputs/sandpile.in does)";
}

double snapshot_time(const DumpSnapshot &snap, double timestep_size)
{
  return snap.has_time ? snap.time : static_cast<double>(snap.timestep) * timestep_size;
}

DumpSequence::DumpSequence(std::vector<std::string> paths, int floor_type)
    : paths_(std::move(paths)), floor_type_(floor_type)
{
  if (paths_.empty()) throw DumpError("no dump files given");
}

bool DumpSequence::next(DumpSnapshot &snap)
{
  while (file_ < paths_.size()) {
    if (!reader_) {
      reader_ = std::make_unique<DumpReader>(paths_[file_], floor_type_);
      in_file_ = 0;
      precision_warned_ = false;
    }
    if (!reader_->next(snap)) {
      if (in_file_ == 0) throw DumpError(paths_[file_] + ": no snapshot in the file");
      bytes_done_ += reader_->bytes();
      text_bytes_done_ += reader_->text_bytes();
      reader_.reset();
      ++file_;
      continue;
    }
    ++in_file_;
    if (!precision_warned_ && reader_->low_precision()) {
      warnings_.push_back(low_precision_warning(paths_[file_], reader_->coordinate_digits()));
      precision_warned_ = true;
    }
    if (have_previous_ && snap.timestep == previous_) {
      ++skipped_duplicates_;
      continue;
    }
    if (have_previous_ && snap.timestep < previous_)
      throw DumpError(paths_[file_] + ": snapshot " + std::to_string(in_file_) + " has timestep " +
                      std::to_string(snap.timestep) + ", smaller than the previous " +
                      std::to_string(previous_) + " (give the files in time order)");
    previous_ = snap.timestep;
    have_previous_ = true;
    ++snapshots_;
    return true;
  }
  return false;
}

const std::string &DumpSequence::path() const
{
  return paths_[std::min(file_, paths_.size() - 1)];
}

std::size_t DumpSequence::bytes() const
{
  return bytes_done_ + (reader_ ? reader_->bytes() : 0);
}

std::size_t DumpSequence::text_bytes() const
{
  return text_bytes_done_ + (reader_ ? reader_->text_bytes() : 0);
}

std::string DumpSequence::describe() const
{
  std::string s;
  for (const auto &p : paths_) s += (s.empty() ? "" : ", ") + p;
  return s;
}

ChosenSnapshot choose_snapshot(const std::vector<std::string> &paths, const SnapshotChoice &choice)
{
  DumpSequence sequence(paths, choice.floor_type);
  ChosenSnapshot out;
  DumpSnapshot snap;
  bool found = false;
  long first_step = 0, last_step = 0;
  double first_time = 0, last_time = 0;
  while (sequence.next(snap)) {
    const double t = snapshot_time(snap, choice.timestep_size);
    if (sequence.snapshots() == 1) first_step = snap.timestep, first_time = t;
    last_step = snap.timestep;
    last_time = t;
    const bool match =
        choice.timestep ? snap.timestep == *choice.timestep
        : choice.time   ? std::abs(t - *choice.time) <= 1e-6 * std::max(1.0, std::abs(*choice.time))
                        : true;
    if (!match) continue;
    std::swap(out.snapshot, snap); // keeps the arrays of both for the next read
    out.time = t;
    out.path = sequence.path();
    out.index = sequence.snapshots() - 1;
    found = true;
    if (choice.timestep || choice.time) break;
  }
  out.snapshots = sequence.snapshots();
  out.warnings = sequence.warnings();
  if (!found) {
    char range[160];
    std::snprintf(range, sizeof range, "%zu snapshots: timesteps %ld to %ld, times %g to %g",
                  sequence.snapshots(), first_step, last_step, first_time, last_time);
    char wanted[64];
    if (choice.timestep)
      std::snprintf(wanted, sizeof wanted, "at timestep %ld", *choice.timestep);
    else
      std::snprintf(wanted, sizeof wanted, "at time %.10g", *choice.time);
    throw DumpError(sequence.describe() + ": no snapshot " + wanted + " (" + range + ")");
  }
  return out;
}

std::string neighbour_series_path(const std::string &dump_path)
{
  std::string prefix = dump_path;
  auto strip_suffix = [&prefix](const std::string &suffix) {
    if (prefix.size() > suffix.size() &&
        prefix.compare(prefix.size() - suffix.size(), suffix.size(), suffix) == 0)
      prefix.erase(prefix.size() - suffix.size());
  };
  strip_suffix(".gz");
  const auto slash = prefix.find_last_of('/');
  const auto dot = prefix.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot == 0 ||
      dot == slash + 1)
    return "";
  prefix.erase(dot);
  for (const char *suffix : {".top.txt", ".top.h5", ".energy.txt", ".energy.h5"}) {
    std::FILE *f = std::fopen((prefix + suffix).c_str(), "rb");
    if (f) {
      std::fclose(f);
      return prefix + suffix;
    }
  }
  return "";
}

} // namespace sandpile
