// Text state files: the mobile discs of one instant.
#include "io/state_text.hpp"

#include <sandpile/number.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "io/checkpoint_file.hpp"

namespace sandpile::dem {

namespace {
std::string field_text(double value)
{
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}
} // namespace

std::vector<StateDisc> read_state_text(const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open state file");
  std::string line, header;
  std::vector<std::string> names;
  std::vector<StateDisc> out;
  long lineno = 0;
  const char *required[] = {"id", "type", "x", "y", "vx", "vy", "omega", "diameter"};
  std::map<std::string, std::size_t> column;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (line[0] == '#') {
      header = line.substr(1);
      continue;
    }
    if (column.empty()) {
      std::istringstream hs(header);
      std::string name;
      std::size_t k = 0;
      while (hs >> name) column[name] = k++, names.push_back(name);
      for (const char *r : required)
        if (!column.count(r))
          throw std::runtime_error(path + ":" + std::to_string(lineno) +
                                   ": the column header (last '#' line) has no column '" + r + "'");
    }
    std::istringstream ls(line);
    std::vector<double> v;
    std::string field;
    while (ls >> field) {
      char *end = nullptr;
      double value = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0' || !std::isfinite(value))
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": '" + field +
                                 "' is not a finite number");
      v.push_back(value);
    }
    if (v.size() != names.size())
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": expected " +
                               std::to_string(names.size()) + " fields, found " +
                               std::to_string(v.size()));
    // id and type are whole numbers of their types' range, positions within +-1e300 (a run
    // takes no larger span); anything else would be cut (undefined) or make the run diverge.
    auto whole = [&](const char *name, double low, double high) {
      const double value = v[column[name]];
      if (!(value >= low && value <= high && value == std::floor(value))) {
        char what[160];
        std::snprintf(what, sizeof what, ": column '%s': %g is not a whole number in [%g, %g]",
                      name, value, low, high);
        throw std::runtime_error(path + ":" + std::to_string(lineno) + what);
      }
      return value;
    };
    for (const char *name : {"x", "y"})
      if (!(std::fabs(v[column[name]]) <= 1e300))
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": column '" + name +
                                 "': " + field_text(v[column[name]]) + " is beyond +-1e300");
    StateDisc d{static_cast<long>(whole("id", 1, 9007199254740992.0)), // 2^53
                static_cast<int>(whole("type", 0, std::numeric_limits<int>::max())),
                v[column["x"]],
                v[column["y"]],
                v[column["vx"]],
                v[column["vy"]],
                v[column["omega"]],
                v[column["diameter"]]};
    if (d.type == 1)
      throw std::runtime_error(path + ":" + std::to_string(lineno) +
                               ": type 1 is the floor; the floor comes from floor_discs");
    if (!(d.diameter > 0.0) || d.diameter > 1.0)
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": diameter " +
                               std::to_string(d.diameter) + " is not in (0, 1]");
    out.push_back(d);
  }
  if (column.empty()) throw std::runtime_error(path + ": no disc rows");
  return out;
}

void write_state_text_file(const std::string &path, const std::vector<StateDisc> &discs,
                           double time)
{
  // numbers as the project writes them (sandpile/number.hpp: the shortest text that reads back
  // exactly)
  const auto num = sandpile::format_number;
  std::ostringstream os;
  os << "# sandpile-dem state\n# time: " << num(time) << "\n# id type x y vx vy omega diameter\n";
  for (const StateDisc &d : discs)
    os << d.id << ' ' << d.type << ' ' << num(d.x) << ' ' << num(d.y) << ' ' << num(d.vx) << ' '
       << num(d.vy) << ' ' << num(d.omega) << ' ' << num(d.diameter) << '\n';
  write_file_atomically(path, os.str());
}

} // namespace sandpile::dem
