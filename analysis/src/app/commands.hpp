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

// A message with the staging folders of this process's outputs (<out>/.partial.<pid>) written
// as the output folders they stand for: an error names a file by its final name.
std::string final_names(std::string message);

} // namespace sandpile
