// Command-line parsing for sandpile-analyze's subcommands, by CLI11: `--name value` (or
// `--name=value`) options, `--flag` switches and positional arguments, checked against the
// options a subcommand accepts. The subcommand is picked, and --help answered, by app/main.cpp.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sandpile::cli {

class UsageError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

struct Spec {
  std::vector<std::string> valued;   // options taking a value
  std::vector<std::string> flags;    // switches
  std::vector<std::string> repeated; // valued options that may repeat (collected in order)
};

class Args {
public:
  // Throws UsageError: an unknown option, an option without its value, a value given to a
  // switch, an option (not a repeated one) given twice.
  Args(const std::vector<std::string> &argv, const Spec &spec);
  const std::vector<std::string> &positional() const { return positional_; }
  bool flag(const std::string &name) const;
  std::optional<std::string> value(const std::string &name) const;
  std::vector<std::string> values(const std::string &name) const;
  std::optional<double> number(const std::string &name) const;     // throws UsageError
  std::optional<std::size_t> count(const std::string &name) const; // non-negative integer

private:
  std::vector<std::string> positional_;
  std::map<std::string, std::vector<std::string>> values_; // given options only
  std::map<std::string, bool> flags_;                      // given switches only
};

} // namespace sandpile::cli
