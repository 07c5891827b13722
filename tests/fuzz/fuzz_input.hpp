// Shared by the fuzz targets: the readers under test take a path, so each input is written to
// a file in a private temporary directory (created on first use, removed at exit), and a
// contract violation is reported as a crash libFuzzer records.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace sandpile::fuzz {

// The directory holding this process's input files: sandpile-fuzz.XXXXXX in
// $SANDPILE_FUZZ_TMPDIR, else in /dev/shm (memory: several times the executions per second of
// a disk), else in $TMPDIR or /tmp.
inline const std::string &input_dir()
{
  static const std::string dir = [] {
    const char *chosen = std::getenv("SANDPILE_FUZZ_TMPDIR");
    const char *tmp = std::getenv("TMPDIR");
    std::string base = chosen && *chosen                        ? chosen
                       : ::access("/dev/shm", W_OK | X_OK) == 0 ? "/dev/shm"
                       : tmp && *tmp                            ? tmp
                                                                : "/tmp";
    std::string pattern = base + "/sandpile-fuzz.XXXXXX";
    if (!::mkdtemp(pattern.data())) {
      std::perror("fuzz: mkdtemp");
      std::abort();
    }
    static const std::string removed_at_exit = pattern;
    std::atexit([] {
      std::error_code ignored;
      std::filesystem::remove_all(removed_at_exit, ignored);
    });
    return pattern;
  }();
  return dir;
}

// Writes `size` bytes to <input_dir>/<name> (replacing it) and returns the path.
inline std::string write_input(const std::string &name, const void *data, std::size_t size)
{
  const std::string path = input_dir() + "/" + name;
  std::FILE *f = std::fopen(path.c_str(), "wb");
  if (!f || (size > 0 && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
    std::perror(("fuzz: cannot write " + path).c_str());
    std::abort();
  }
  return path;
}

// A reader broke its contract (accepted something inconsistent, or threw what it must not):
// print why and abort, which libFuzzer reports as a crash and saves the input.
[[noreturn]] inline void contract_broken(const std::string &why)
{
  std::fprintf(stderr, "fuzz: contract broken: %s\n", why.c_str());
  std::fflush(stderr);
  std::abort();
}

} // namespace sandpile::fuzz
