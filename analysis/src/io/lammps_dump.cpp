// The dump reader: the snapshots of one `dump custom` file, plain or gzipped, columns by name,
// each snapshot checked as it is read (docs/analysis.md, "Dumps"). The sequence of several
// files is dump_sequence.cpp, the recomputation of the series from them dump_recompute.cpp.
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
#include <vector>

namespace sandpile {

namespace {

// Largest |x| or |y| of an atom: the span of the positions stays a finite double.
constexpr double max_coordinate = 1e300;

enum Field { F_ID, F_TYPE, F_X, F_Y, F_VX, F_VY, F_OMEGA, F_RADIUS, F_MASS, F_SKIP };

// The columns of a snapshot's ITEM: ATOMS line.
struct AtomColumns {
  std::vector<Field> fields; // per column, F_SKIP for the ones not read
  bool have[F_SKIP] = {};    // which fields are there
  bool scaled_x = false, scaled_y = false, diameter = false;
  std::size_t needed = 0; // columns the line parser reads (up to the last needed one)
};

inline bool is_blank(char c)
{
  return c == ' ' || c == '\t' || c == '\r';
}

// The line is the item `item` and nothing else but trailing blanks ("ITEM: TIME" is not
// "ITEM: TIMESTEP").
bool is_item(std::string_view line, std::string_view item)
{
  if (line.substr(0, item.size()) != item) return false;
  for (const char c : line.substr(item.size()))
    if (!is_blank(c)) return false;
  return true;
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

  // The lines of a snapshot's header after ITEM: TIMESTEP, up to ITEM: ATOMS (left in `line`):
  // the box bounds into box; returns NUMBER OF ATOMS.
  long read_header(std::string_view &line, double box[3][2])
  {
    auto starts = [](std::string_view s, std::string_view p) { return s.substr(0, p.size()) == p; };
    long natoms = -1;
    while (true) {
      require_line(line, "an ITEM: line");
      if (is_item(line, "ITEM: TIME") || is_item(line, "ITEM: UNITS")) {
        fail("'" + quoted_input(line) +
             "' after ITEM: TIMESTEP: LAMMPS writes ITEM: UNITS and ITEM: TIME before it");
      } else if (starts(line, "ITEM: NUMBER OF ATOMS")) {
        require_line(line, "the number of atoms");
        natoms = parse_long(line, "number of atoms");
        if (natoms < 0) fail("negative number of atoms");
      } else if (starts(line, "ITEM: BOX BOUNDS")) {
        for (int k = 0; k < 3; ++k) {
          require_line(line, "a box bounds line");
          const char *p = line.data(), *e = p + line.size();
          for (int m = 0; m < 2; ++m) {
            while (p < e && is_blank(*p)) ++p;
            const char *s = p;
            while (p < e && !is_blank(*p)) ++p;
            if (s == p) fail("box bounds line needs at least 2 numbers");
            box[k][m] = parse_double(s, p, "BOX BOUNDS");
          }
        }
      } else if (starts(line, "ITEM: ATOMS")) {
        break;
      } else {
        fail("unexpected line '" + quoted_input(line) + "' in a snapshot header");
      }
    }
    if (natoms < 0) fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS");
    return natoms;
  }

  // The column map of an ITEM: ATOMS line: which field each column is, and which the line
  // parser needs (trailing skipped columns dropped).
  AtomColumns atom_columns(std::string_view line) const
  {
    AtomColumns c;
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
          f = F_X, c.scaled_x = true;
        else if (name == "y" || name == "yu")
          f = F_Y;
        else if (name == "ys" || name == "ysu")
          f = F_Y, c.scaled_y = true;
        else if (name == "vx")
          f = F_VX;
        else if (name == "vy")
          f = F_VY;
        else if (name == "omegaz")
          f = F_OMEGA;
        else if (name == "radius")
          f = F_RADIUS;
        else if (name == "diameter")
          f = F_RADIUS, c.diameter = true;
        else if (name == "mass")
          f = F_MASS;
        if (f != F_SKIP) {
          if (c.have[f]) fail("column '" + std::string(name) + "' duplicates another column");
          c.have[f] = true;
        }
        c.fields.push_back(f);
      }
      const char *names[] = {"id", "type", "x", "y", "vx", "vy", "omegaz", "radius or diameter"};
      for (int f = F_ID; f <= F_RADIUS; ++f)
        if (!c.have[f]) fail(std::string("ITEM: ATOMS header lacks the column ") + names[f]);
    }
    // Drop trailing skipped columns: the line parser stops after the last needed field.
    c.needed = c.fields.size();
    while (c.needed > 0 && c.fields[c.needed - 1] == F_SKIP) --c.needed;
    return c;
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

  // LAMMPS's order (header_item of dump_custom.cpp and dump_atom.cpp): ITEM: UNITS (dump_modify
  // units yes: the first snapshot of a file only), ITEM: TIME (dump_modify time yes: every
  // snapshot), then ITEM: TIMESTEP.
  snap.has_time = false;
  if (is_item(line, "ITEM: UNITS")) {
    d.require_line(line, "the units");
    d.require_line(line, "ITEM: TIME or ITEM: TIMESTEP");
  }
  if (is_item(line, "ITEM: TIME")) {
    d.require_line(line, "the time");
    std::string_view t = line;
    while (!t.empty() && is_blank(t.back())) t.remove_suffix(1);
    while (!t.empty() && is_blank(t.front())) t.remove_prefix(1);
    snap.time = d.parse_double(t.data(), t.data() + t.size(), "TIME");
    snap.has_time = true;
    d.require_line(line, "ITEM: TIMESTEP");
  }
  if (!is_item(line, "ITEM: TIMESTEP")) {
    std::string problem =
        "expected 'ITEM: TIMESTEP' at the start of a snapshot, found '" + quoted_input(line) + "'";
    if (!line.empty() && line.front() >= '0' && line.front() <= '9')
      problem += " (an atom line? a dump written with dump_modify header no has no ITEM: lines "
                 "and cannot be read)";
    d.fail(problem);
  }
  d.require_line(line, "the timestep");
  snap.timestep = d.parse_long(line, "timestep");

  double box[3][2] = {{0, 0}, {0, 0}, {0, 0}};
  const long natoms = d.read_header(line, box);
  if (natoms < 0) d.fail("ITEM: ATOMS before ITEM: NUMBER OF ATOMS");

  const AtomColumns columns = d.atom_columns(line);
  const std::vector<Field> &fields = columns.fields;
  const bool *have = columns.have;
  const bool scaled_x = columns.scaled_x, scaled_y = columns.scaled_y, diameter = columns.diameter;
  const std::size_t needed_fields = columns.needed;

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
  // Each atom once: a duplicated id (a merged or corrupted dump) would count a disc twice in
  // the pile and in K_l / K_r.
  if (n > 1) {
    std::vector<std::size_t> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&s](std::size_t a, std::size_t b) { return s.id[a] < s.id[b]; });
    for (std::size_t k = 1; k < n; ++k)
      if (s.id[order[k]] == s.id[order[k - 1]]) {
        const std::size_t last_line = d.lines->line_number(); // the snapshot's last atom line
        throw DumpError(d.path + ":" + std::to_string(last_line - (n - 1 - order[k])) +
                        ": atom id " + std::to_string(s.id[order[k]]) +
                        " appears twice in the snapshot at timestep " +
                        std::to_string(snap.timestep) + " (first on line " +
                        std::to_string(last_line - (n - 1 - order[k - 1])) + ")");
      }
  }
  if (!d.precision_judged && snapshot_mobile >= low_precision_min_atoms) {
    d.precision_judged = true;
    d.coordinate_digits = snapshot_digits;
  }
  return true;
}

} // namespace sandpile
