#include "io/config.hpp"

#include <fstream>

namespace sandpile::dem {

namespace {
std::string trim(const std::string &s)
{
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::string key_of(std::string option)
{
  for (char &c : option)
    if (c == '-') c = '_';
  return option;
}
} // namespace

void apply_config_file(Parameters &p, const std::string &path)
{
  std::ifstream in(path);
  if (!in) throw ConfigError("--config: cannot open '" + path + "'");
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    line = trim(line);
    if (line.empty()) continue;
    const auto eq = line.find('=');
    if (eq == std::string::npos)
      throw ConfigError(path + ":" + std::to_string(lineno) + ": expected 'key = value'");
    try {
      p.set(key_of(trim(line.substr(0, eq))), trim(line.substr(eq + 1)));
    } catch (const ConfigError &e) {
      throw ConfigError(path + ":" + std::to_string(lineno) + ": " + e.what());
    }
  }
}

CommandLine parse_command_line(const std::vector<std::string> &args)
{
  CommandLine cl;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string &a = args[k];
    if (a == "-h" || a == "--help") {
      cl.help = true;
      continue;
    }
    if (a == "--version") {
      cl.version = true;
      continue;
    }
    if (a == "--print-config") {
      cl.print_config = true;
      continue;
    }
    if (a == "--progress" || a == "--quiet") {
      cl.params.progress = a == "--progress" ? 1 : 0;
      continue;
    }
    if (a.size() < 2 || a[0] != '-')
      throw ConfigError("unexpected argument '" + a + "' (options start with --, see --help)");
    std::string name = a.substr(a[1] == '-' ? 2 : 1);
    std::string value;
    const auto eq = name.find('=');
    if (eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.erase(eq);
    } else {
      if (k + 1 >= args.size()) throw ConfigError(a + ": missing value");
      value = args[++k];
    }
    if (name == "config") {
      apply_config_file(cl.params, value);
      continue;
    }
    try {
      cl.params.set(key_of(name), value);
    } catch (const ConfigError &e) {
      throw ConfigError(std::string("--") + name + ": " + e.what());
    }
  }
  return cl;
}

std::string usage()
{
  return "Usage: sandpile-dem [options]\n"
         "\n"
         "Reference 2D DEM of the sandpile experiment (Urabe 2005). Grows or continues a pile\n"
         "on a floor of fixed discs, feeding one disc every T at y_top + H, and writes the\n"
         "series <output>.top.{txt,h5} (time x_top y_top n_pile top_id n_removed, every\n"
         "top_interval) and <output>.energy.{txt,h5} (time K_l K_r, every energy_interval).\n"
         "\n"
         "  -h, --help                    this text\n"
         "  --version                     print the version\n"
         "  --config FILE                 read 'key = value' lines (keys as below)\n"
         "  --print-config                print the resulting parameters and exit\n"
         "  --progress | --quiet          progress line on stderr (default: if a terminal)\n" +
         Parameters::describe_keys() +
         "\n"
         "Examples:\n"
         "  sandpile-dem --duration 20000 --T 2 --H 20 --save-state pile.ckpt -o grow\n"
         "  sandpile-dem --initial pile.ckpt --transient 2000 --duration 102000 \\\n"
         "      --checkpoint run.ckpt --checkpoint-interval 5000 -o run\n"
         "  (same command) --restart run.ckpt   resumes from the last checkpoint; the series\n"
         "      then equal those of an uninterrupted run bit for bit\n";
}

} // namespace sandpile::dem
