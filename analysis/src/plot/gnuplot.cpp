#include "plot/gnuplot.hpp"

#include "io/atomic_output.hpp"
#include "io/read_file.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char **environ;

namespace sandpile {

std::string gnuplot_quote(const std::string &s)
{
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else
      out += c;
  }
  return out + "'";
}

namespace {

// Removes its files on destruction.
struct TemporaryFiles {
  std::vector<std::string> paths;
  ~TemporaryFiles()
  {
    for (const auto &p : paths) std::remove(p.c_str());
  }
};

void write_block(const std::string &path, const std::vector<std::vector<double>> &columns)
{
  std::string text;
  const std::size_t rows = columns.empty() ? 0 : columns.front().size();
  text.reserve(rows * columns.size() * 14);
  char buf[64];
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) text += ' ';
      const double v = columns[c][r];
      if (v != v) { // NaN: gnuplot skips the point
        text += "NaN";
        continue;
      }
      const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 8);
      text.append(buf, res.ptr);
    }
    text += '\n';
  }
  std::FILE *f = std::fopen(path.c_str(), "wb");
  if (!f) throw PlotError(path + ": cannot write plot data");
  const bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  if (std::fclose(f) != 0 || !ok) throw PlotError(path + ": cannot write plot data");
}

} // namespace

void render_plot(const PlotJob &job)
{
  AtomicOutput png(job.output_png);
  TemporaryFiles temps;
  const std::string base = png.temporary_path();
  std::string script = job.script;
  for (std::size_t k = 0; k < job.data.size(); ++k) {
    const std::string path = base + ".data" + std::to_string(k);
    temps.paths.push_back(path);
    write_block(path, job.data[k]);
    const std::string placeholder = "$DATA" + std::to_string(k);
    for (std::size_t pos; (pos = script.find(placeholder)) != std::string::npos;)
      script.replace(pos, placeholder.size(), gnuplot_quote(path));
  }
  const std::string script_path = base + ".gp";
  const std::string log_path = base + ".log";
  temps.paths.push_back(script_path);
  temps.paths.push_back(log_path);
  const std::string full = "set terminal pngcairo size " + std::to_string(job.width) + "," +
                           std::to_string(job.height) + " enhanced font 'sans,11'\nset output " +
                           gnuplot_quote(png.temporary_path()) + "\n" + script + "\nunset output\n";
  write_file_atomically(script_path, full);

  const char *env = std::getenv("SANDPILE_GNUPLOT");
  const std::string program = env && *env ? env : "gnuplot";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::vector<char *> argv = {const_cast<char *>(program.c_str()),
                              const_cast<char *>(script_path.c_str()), nullptr};
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    throw PlotError(job.output_png + ": cannot run '" + program +
                    "' (install gnuplot-nox, or pass --no-plots)");
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::string log;
    try {
      log = read_whole_file(log_path);
    } catch (...) {
    }
    throw PlotError(job.output_png + ": gnuplot failed: " + log);
  }
  if (access(png.temporary_path().c_str(), F_OK) != 0)
    throw PlotError(job.output_png + ": gnuplot produced no image");
  png.commit();
}

} // namespace sandpile
