// Command line and config files. Every parameter key of core/parameters.hpp is an option
// `--key value` or `--key=value` (underscores may be written as dashes), and a line
// `key = value` of a config file given with `--config FILE` ('#' starts a comment).
// Later settings win: config files are applied where they appear on the command line.
#pragma once

#include <string>
#include <vector>

#include "core/parameters.hpp"

namespace sandpile::dem {

struct CommandLine {
  Parameters params;
  bool help = false;
  bool version = false;
  bool print_config = false;
};

// Throws ConfigError naming the option or file line and the problem.
CommandLine parse_command_line(const std::vector<std::string> &args);
void apply_config_file(Parameters &p, const std::string &path);
std::string usage();

} // namespace sandpile::dem
