// The subcommands of sandpile-analyze. Each returns the process exit status and throws
// cli::UsageError for a bad command line; other exceptions are bad input.
#pragma once

#include <string>
#include <vector>

namespace sandpile {

int command_all(const std::vector<std::string> &args);
int command_spectrum(const std::vector<std::string> &args);
int command_switching(const std::vector<std::string> &args);
int command_avalanches(const std::vector<std::string> &args);
int command_archive(const std::vector<std::string> &args);
int command_recompute(const std::vector<std::string> &args);
int command_sweep(const std::vector<std::string> &args);
int command_snapshot(const std::vector<std::string> &args);
int command_movie(const std::vector<std::string> &args);

} // namespace sandpile
