// Every option of an analysis, declared once: its name, its value's name, what it does, the
// default --help shows (read from AnalysisOptions{}, never typed again) and how it sets
// AnalysisOptions. sandpile-analyze builds its option lists, its option parsing and the option
// part of its --help texts from these declarations; the Python module takes its keywords
// from them.
#pragma once

#include "run/run_analysis.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace sandpile {

// A value an option cannot take, or an option that does not exist; the message names the
// option as the command line spells it: "--segments must be >= 1".
class OptionError : public std::invalid_argument {
public:
  using invalid_argument::invalid_argument;
};

struct OptionDecl {
  const char *name;  // as on the command line, without "--": "segments"
  const char *value; // its value in --help ("M"); nullptr for a switch
  const char *help;  // what it does; '\n' separates the lines --help prints
  // The default as --help shows it, from AnalysisOptions{}; nullptr: none shown.
  std::string (*shown_default)(const AnalysisOptions &);
  // Sets the option from its command-line text ("" for a switch); throws OptionError.
  void (*set)(AnalysisOptions &, const std::string &);
};

struct OptionGroup {
  const char *title; // "Spectrum options (...)"
  std::vector<OptionDecl> options;
};

// The options of every analysing command (all, spectrum, switching, avalanches, sweep), in
// the order --help lists them.
const std::vector<OptionGroup> &analysis_option_groups();

// nullptr if there is no such option.
const OptionDecl *find_analysis_option(const std::string &name);

// Sets option `name` (command-line spelling) from its text; throws OptionError naming it.
void set_analysis_option(AnalysisOptions &o, const std::string &name, const std::string &value);

// The option part of --help: each group's title, then one entry per option, "--name VALUE",
// its help and [default], aligned in columns.
std::string analysis_options_help();

} // namespace sandpile
