// Runs the sandpile-analyze executable of this build (SANDPILE_ANALYZE) through the shell, with
// its standard output and error captured in files of the test's directory.
#pragma once

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace sandpile::test {

struct ToolResult {
  int status = -1;
  std::string out, err;
};

inline std::string slurp_file(const std::string &path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `args` is pasted into a shell command (quote paths); `prefix` may set variables or `cd`
// ("cd DIR && VAR=value"), it is placed before the executable.
inline ToolResult run_analyze(const std::string &dir, const std::string &args,
                              const std::string &prefix = "")
{
  const std::string cmd = prefix + (prefix.empty() ? "" : " ") + "'" + SANDPILE_ANALYZE + "' " +
                          args + " > '" + dir + "/stdout.log' 2> '" + dir + "/stderr.log'";
  const int rc = std::system(cmd.c_str());
  ToolResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = slurp_file(dir + "/stdout.log");
  r.err = slurp_file(dir + "/stderr.log");
  return r;
}

} // namespace sandpile::test
