// The dump reader (snapshots of `dump custom`, plain or gzipped, columns by name) and the
// recomputation of the series from dumps. Over 400 lines on purpose: the recomputation is the
// reader's only caller inside the library and shares its snapshot checks; one format, one file.
#include "io/lammps_dump.hpp"

#include "io/fast_number.hpp"
#include "io/line_reader.hpp"

#include <sandpile/disc.hpp>
#include <sandpile/io/quoted.hpp>
#include <sandpile/number.hpp>
#include <sandpile/series_schema.hpp>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string_view>

namespace sandpile {

namespace {

// Largest |x| or |y| of an atom: the span of the positions stays a finite double.
constexpr double max_coordinate = 1e300;

enum Field { F_ID, F_TYPE, F_X, F_Y, F_VX, F_VY, F_OMEGA, F_RADIUS, F_MASS, F_SKIP };

inline bool is_blank(char c)
{
  return c == ' ' || c == '\t' || c == '\r';
}

} // namespace

// Significant digits of a number as written ("17.1234" 6, "0.00125" 3, "1.5e-3" 2): the
// mantissa's digits from the first non-zero one on.
static int significant_digits(const char *b, const char *e)
{
  int n = 0;
  bool started = false;
  for (const char *c = b; c < e && *c != 'e' && *c != 'E'; ++c) {
    if (*c < '0' || *c > '9') continue;
    started = started || *c != '0';
    if (started) ++n;
  }
  return n;
}

struct DumpReader::Impl {
  std::string path;
  int floor_type = 1;
  std::optional<LineReader> lines;
  // Precision of the coordinates as written, judged on the file's first snapshot with at least
  // low_precision_min_atoms discs that are not floor discs: the floor (and a snapshot of it
  // alone) sits at exactly representable positions (x = -39.5, y = 0) whatever the format.
  bool precision_judged = false;
  int coordinate_digits = 0;

  [[noreturn]] void fail(const std::string &problem) const
  {
    throw DumpError(path + ":" + std::to_string(lines->line_number()) + ": " + problem);
  }

  // Next line without its newline; false at end of file.
  bool next_line(std::string_view &out) { return lines->next(out); }

  void require_line(std::string_view &out, const std::string &what)
  {
    if (!next_line(out)) fail("file ends where " + what + " was expected (truncated snapshot)");
  }

  long parse_long(std::string_view s, const std::string &what)
  {
    while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
    while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
    long v = 0;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
    if (res.ec != std::errc() || res.ptr != s.data() + s.size())
      fail(what + " '" + quoted_input(s) + "' is not an integer");
    return v;
  }

  double parse_double(const char *b, const char *e, const char *column)
  {
    double v = 0;
    if (!parse_decimal(b, e, v))
      fail(std::string("column '") + column + "': '" + quoted_input({b, std::size_t(e - b)}) +
           "' is not a number");
    if (!std::isfinite(v))
      fail(std::string("column '") + column + "': value '" + quoted_input({b, std::size_t(e - b)}) +
           "' is not finite");
    return v;
  }
};

DumpReader::DumpReader(const std::string &path, int floor_type) : impl_(std::make_unique<Impl>())
{
  impl_->path = path;
  impl_->floor_type = floor_type;
  try {
    impl_->lines.emplace(path);
    if (impl_->lines->empty()) throw DumpError(path + ": empty file (no snapshot)");
  } catch (const TextReadError &e) {
    throw DumpError(e.what());
  }
}

DumpReader::~DumpReader() = default;

std::size_t DumpReader::bytes() const
{
  return impl_->lines->file_bytes();
}

std::size_t DumpReader::text_bytes() const
{
  return impl_->lines->text_bytes();
}

bool DumpReader::compressed() const
{
  return impl_->lines->compressed();
}

int DumpReader::coordinate_digits() const
{
  return impl_->coordinate_digits;
}

bool DumpReader::low_precision() const
{
  return impl_->precision_judged && impl_->coordinate_digits <= low_precision_digits;
}

std::string low_precision_warning(const std::string &path, int digits)
{
  return path + ": the coordinates have at most " + std::to_string(digits) +
         " significant digits (LAMMPS's default dump format %g): a resting contact overlaps by "
         "about 1e-4, the size of that rounding, so contacts, the pile and its top computed "
         "from this dump can be wrong; write dumps with 'dump_modify <dump-ID> format float "
         "%.10g' (as inputs/sandpile.in does)";
}

bool DumpReader::next(DumpSnapshot &snap)
{
  try {
    return read_snapshot(snap);
  } catch (const TextReadError &e) {
    throw DumpError(e.what());
  }
}

bool DumpReader::read_snapshot(DumpSnapshot &snap)
{
  Impl &d = *impl_;
  std::string_view line;
  // Skip blank lines between snapshots.
  do {
    if (!d.next_line(line)) return false;
  } while (line.find_first_not_of(" \t\r") == std::string_view::npos);

  auto starts = [](std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; };
  if (!starts(line, "ITEM: TIMESTEP"))
    d.fail("expected 'ITEM: TIMESTEP' at the start of a snapshot, found '" + quoted_input(line) +
           "'");
  d.require_line(line, "the timestep");
  snap.timestep = d.parse_long(line, "timestep");
  snap.has_time = false;

  long natoms = -1;
  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  while (true) {
    d.require_line(line, "an ITEM: line");
    if (starts(line, "ITEM: TIME")) {
      d.require_line(line, "the time");
      std::string_view t = line;
      while (!t.empty() && is_blank(t.back())) t.remove_suffix(1);
      while (!t.empty() && is_blank(t.front())) t.remove_prefix(1);
      snap.time = d.parse_double(t.data(), t.data() + t.size(), "TIME");
      snap.has_time = true;
    } else if (starts(line, "ITEM: UNITS")) {
      d.require_line(line, "the units");
    } else if (starts(line, "ITEM: NUMBER OF ATOMS")) {
      d.require_line(line, "the number of atoms");
      natoms = d.parse_long(line, "number of atoms");
      if (natoms < 0) d.fail("negative number of atoms");
    } else if (starts(line, "ITEM: BOX BOUNDS")) {
      for (int k = 0; k < 3; ++k) {
        d.require_line(line, "a box bounds line");
        const char *p = line.data(), *e = p + line.size();
        for (int m = 0; m < 2; ++m) {
          while (p < e && is_blank(*p)) ++p;
          const char *s = p;
          while (p < e && !is_blank(*p)) ++p;
          if (s == p) d.fail("box bounds line needs at least 2 numbers");
          box[k][m] = d.parse_double(s, p, "BOX BOUNDS");
        }
      }
    } else if (starts(line, "ITEM: ATOMS")) {
      break;
    } else {
      d.fail("unexpected line '" + quoted_input(line) + "' in a snapshot header");
    }
  }
  if (natoms < 0) d.fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS");

  // Column map from the header.
  std::vector<Field> fields;
  bool have[F_SKIP] = {};
  bool scaled_x = false, scaled_y = false, diameter = false;
  {
    std::string_view cols = line.substr(std::string_view("ITEM: ATOMS").size());
    const char *p = cols.data(), *e = p + cols.size();
    while (p < e) {
      while (p < e && is_blank(*p)) ++p;
      const char *s = p;
      while (p < e && !is_blank(*p)) ++p;
      if (s == p) break;
      const std::string_view name(s, static_cast<std::size_t>(p - s));
      Field f = F_SKIP;
      if (name == "id")
        f = F_ID;
      else if (name == "type")
        f = F_TYPE;
      else if (name == "x" || name == "xu")
        f = F_X;
      else if (name == "xs" || name == "xsu")
        f = F_X, scaled_x = true;
      else if (name == "y" || name == "yu")
        f = F_Y;
      else if (name == "ys" || name == "ysu")
        f = F_Y, scaled_y = true;
      else if (name == "vx")
        f = F_VX;
      else if (name == "vy")
        f = F_VY;
      else if (name == "omegaz")
        f = F_OMEGA;
      else if (name == "radius")
        f = F_RADIUS;
      else if (name == "diameter")
        f = F_RADIUS, diameter = true;
      else if (name == "mass")
        f = F_MASS;
      if (f != F_SKIP) {
        if (have[f]) d.fail("column '" + std::string(name) + "' duplicates another column");
        have[f] = true;
      }
      fields.push_back(f);
    }
    const char *names[] = {"id", "type", "x", "y", "vx", "vy", "omegaz", "radius or diameter"};
    for (int f = F_ID; f <= F_RADIUS; ++f)
      if (!have[f]) d.fail(std::string("ITEM: ATOMS header lacks the column ") + names[f]);
  }
  // Drop trailing skipped columns: the line parser stops after the last needed field.
  std::size_t needed_fields = fields.size();
  while (needed_fields > 0 && fields[needed_fields - 1] == F_SKIP) --needed_fields;

  DiscState &s = snap.discs;
  const auto n = static_cast<std::size_t>(natoms);
  // The arrays grow with the atom lines read (doubling, from at most 64k atoms), not to the
  // announced count at once: a NUMBER OF ATOMS beyond what the file holds is then reported as
  // a truncated snapshot instead of an allocation of that size.
  auto size_arrays = [&s, &snap](std::size_t m) {
    for (auto *v : {&s.x, &s.y, &s.vx, &s.vy, &s.omega, &s.radius, &s.mass}) v->resize(m);
    s.id.resize(m);
    s.fixed.resize(m);
    snap.type.resize(m);
  };
  size_arrays(std::min<std::size_t>(n, 1 << 16));
  static const char *field_name[] = {"id", "type",   "x",      "y",   "vx",
                                     "vy", "omegaz", "radius", "mass"};
  int snapshot_digits = 0;         // most significant digits of a non-floor disc's x or y
  std::size_t snapshot_mobile = 0; // non-floor discs
  for (std::size_t i = 0; i < n; ++i) {
    if (i == s.x.size()) size_arrays(std::min(n, 2 * i));
    if (!d.next_line(line))
      d.fail("snapshot at timestep " + std::to_string(snap.timestep) + " is truncated: " +
             std::to_string(i) + " of " + std::to_string(n) + " atom lines before the end of file");
    if (line.substr(0, 5) == "ITEM:")
      d.fail("snapshot at timestep " + std::to_string(snap.timestep) + " is truncated: " +
             std::to_string(i) + " of " + std::to_string(n) + " atom lines before the next ITEM:");
    const char *p = line.data(), *e = p + line.size();
    double mass = -1;
    long type = 0;
    int atom_digits = 0;
    for (std::size_t k = 0; k < needed_fields; ++k) {
      while (p < e && is_blank(*p)) ++p;
      const char *b = p;
      while (p < e && !is_blank(*p)) ++p;
      if (b == p) {
        d.fail("atom line has " + std::to_string(k) + " fields, the header names " +
               std::to_string(fields.size()));
      }
      switch (fields[k]) {
      case F_ID:
        s.id[i] = d.parse_long(std::string_view(b, static_cast<std::size_t>(p - b)), "id");
        break;
      case F_TYPE:
        type = d.parse_long(std::string_view(b, static_cast<std::size_t>(p - b)), "type");
        break;
      case F_X:
        s.x[i] = d.parse_double(b, p, field_name[F_X]);
        if (!d.precision_judged) atom_digits = std::max(atom_digits, significant_digits(b, p));
        break;
      case F_Y:
        s.y[i] = d.parse_double(b, p, field_name[F_Y]);
        if (!d.precision_judged) atom_digits = std::max(atom_digits, significant_digits(b, p));
        break;
      case F_VX:
        s.vx[i] = d.parse_double(b, p, field_name[F_VX]);
        break;
      case F_VY:
        s.vy[i] = d.parse_double(b, p, field_name[F_VY]);
        break;
      case F_OMEGA:
        s.omega[i] = d.parse_double(b, p, field_name[F_OMEGA]);
        break;
      case F_RADIUS:
        s.radius[i] = d.parse_double(b, p, field_name[F_RADIUS]);
        break;
      case F_MASS:
        mass = d.parse_double(b, p, field_name[F_MASS]);
        break;
      case F_SKIP:
        break;
      }
    }
    if (diameter) s.radius[i] *= 0.5;
    if (!(s.radius[i] > 0)) d.fail("radius must be > 0");
    if (have[F_MASS] && mass < 0)
      d.fail("column 'mass': negative mass of atom " + std::to_string(s.id[i]));
    s.mass[i] = have[F_MASS] ? mass : sandpile::disc_mass(s.radius[i]);
    if (!std::isfinite(s.mass[i])) {
      char radius[32];
      std::snprintf(radius, sizeof radius, "%g", s.radius[i]);
      d.fail("atom " + std::to_string(s.id[i]) + ": radius " + radius +
             " gives a mass (2 r)^2 beyond the range of a double");
    }
    snap.type[i] = type;
    s.fixed[i] = type == d.floor_type ? 1 : 0;
    if (!s.fixed[i]) {
      snapshot_digits = std::max(snapshot_digits, atom_digits);
      ++snapshot_mobile;
    }
    if (scaled_x) s.x[i] = box[0][0] + s.x[i] * (box[0][1] - box[0][0]);
    if (scaled_y) s.y[i] = box[1][0] + s.y[i] * (box[1][1] - box[1][0]);
    // The pile rule needs the positions' span to be a finite double (measure_pile refuses it
    // otherwise, without naming the file); a scaled coordinate can overflow to infinity.
    if (!(std::fabs(s.x[i]) <= max_coordinate) || !(std::fabs(s.y[i]) <= max_coordinate)) {
      char position[96];
      std::snprintf(position, sizeof position, "(%g, %g)", s.x[i], s.y[i]);
      d.fail("atom " + std::to_string(s.id[i]) + " is at " + position + ", beyond +-1e300" +
             (scaled_x || scaled_y ? " (scaled coordinates times the box)" : ""));
    }
  }
  if (!d.precision_judged && snapshot_mobile >= low_precision_min_atoms) {
    d.precision_judged = true;
    d.coordinate_digits = snapshot_digits;
  }
  return true;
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
