// Running the external programs the plots and movies need (gnuplot, ffmpeg): found on PATH, or
// given by an environment variable (SANDPILE_GNUPLOT, SANDPILE_FFMPEG).
#pragma once

#include <string>
#include <vector>

namespace sandpile {

// The program to run for `name`: the value of the environment variable `env_override` if it
// is set and not empty, else `name` itself (posix_spawnp then searches PATH).
std::string program_for(const std::string &name, const char *env_override);

// True if `program` (a path, or a name looked up on PATH) is an executable file.
bool program_exists(const std::string &program);

// Runs argv (argv[0] is looked up on PATH) with standard input from /dev/null and standard
// output and error to `log_path`, and waits for it. Returns its exit status, or -1 if it was
// killed by a signal; throws std::runtime_error if it cannot be started.
int run_program(const std::vector<std::string> &argv, const std::string &log_path);

} // namespace sandpile
