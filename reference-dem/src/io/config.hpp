// Command line and config file of sandpile-dem, parsed by CLI11. Every parameter key of
// model/parameters.hpp is an option `--key value` or `--key=value` (written with dashes;
// underscores are accepted too), and a line `key = value` of the config file given with
// `--config FILE` ('#' starts a comment; one key = value per line, values taken verbatim).
// Options given on the command line win over the config file, wherever --config stands.
#pragma once

#include <istream>
#include <string>
#include <vector>

#include "model/parameters.hpp"

namespace sandpile::dem {

struct CommandLine {
  Parameters params;
  bool help = false;
  bool version = false;
  bool print_config = false;
};

// Throws ConfigError naming the option, or the config file and line, and the problem.
CommandLine parse_command_line(const std::vector<std::string> &args);

// One `key = value` line of a config file (key as written, value trimmed).
struct ConfigLine {
  int line = 0;
  std::string key, value;
};
// The config file format: blank lines and '#' comments skipped, every other line `key =
// value`. Throws ConfigError "<where>:<line>: expected 'key = value'".
std::vector<ConfigLine> read_config_lines(std::istream &in, const std::string &where);
// Sets every key of a config file; throws ConfigError "<path>:<line>: <problem>".
void apply_config_file(Parameters &p, const std::string &path);

std::string usage();

} // namespace sandpile::dem
