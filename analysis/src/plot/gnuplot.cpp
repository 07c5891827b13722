#include "plot/gnuplot.hpp"

#include "io/atomic_output.hpp"
#include "io/read_file.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <memory>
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
  render_plots({job});
}

void render_plots(const std::vector<PlotJob> &jobs)
{
  if (jobs.empty()) return;
  // One gnuplot process for all jobs (its start-up costs more than a plot); each job renders to
  // its own temporary PNG, renamed into place only after gnuplot succeeded for all of them.
  std::vector<std::unique_ptr<AtomicOutput>> pngs;
  TemporaryFiles temps;
  std::string full;
  for (const auto &job : jobs) {
    pngs.push_back(std::make_unique<AtomicOutput>(job.output_png));
    const std::string base = pngs.back()->temporary_path();
    std::string script = job.script;
    for (std::size_t k = 0; k < job.data.size(); ++k) {
      const std::string path = base + ".data" + std::to_string(k);
      temps.paths.push_back(path);
      write_block(path, job.data[k]);
      const std::string placeholder = "$DATA" + std::to_string(k);
      for (std::size_t pos; (pos = script.find(placeholder)) != std::string::npos;)
        script.replace(pos, placeholder.size(), gnuplot_quote(path));
    }
    full += "reset\nset terminal pngcairo size " + std::to_string(job.width) + "," +
            std::to_string(job.height) + " enhanced font 'sans,11'\nset output " +
            gnuplot_quote(base) + "\n" + script + "\nunset output\n";
  }
  const std::string base = pngs.front()->temporary_path();
  const std::string script_path = base + ".gp";
  const std::string log_path = base + ".log";
  temps.paths.push_back(script_path);
  temps.paths.push_back(log_path);
  write_file_atomically(script_path, full);
  const std::string &first_png = jobs.front().output_png;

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
    throw PlotError(first_png + ": cannot run '" + program +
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
    throw PlotError(first_png + ": gnuplot failed: " + log);
  }
  for (std::size_t i = 0; i < jobs.size(); ++i)
    if (access(pngs[i]->temporary_path().c_str(), F_OK) != 0)
      throw PlotError(jobs[i].output_png + ": gnuplot produced no image");
  for (auto &png : pngs) png->commit();
}

} // namespace sandpile
