// PNG plots through gnuplot: one-shot plots and a session for many frames.
#include "plot/gnuplot.hpp"

#include "plot/external_program.hpp"
#include "plot/image_check.hpp"

#include <sandpile/io/atomic_output.hpp>
#include <sandpile/io/read_file.hpp>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <memory>
#include <spawn.h>
#include <sys/socket.h>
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

// Writes the job's data blocks to `base`.data<k> (registered in `temps`) and returns its script
// with the placeholders $DATA<k> replaced by their quoted names, highest k first so that
// $DATA1 does not match the start of $DATA10.
std::string script_with_data(const PlotJob &job, const std::string &base, TemporaryFiles &temps)
{
  std::string script = job.script;
  for (std::size_t k = job.data.size(); k-- > 0;) {
    const std::string path = base + ".data" + std::to_string(k);
    temps.paths.push_back(path);
    write_block(path, job.data[k]);
    const std::string placeholder = "$DATA" + std::to_string(k);
    for (std::size_t pos; (pos = script.find(placeholder)) != std::string::npos;)
      script.replace(pos, placeholder.size(), gnuplot_quote(path));
  }
  return script;
}

std::string terminal_commands(const PlotJob &job, const std::string &png)
{
  return "reset\nset terminal pngcairo size " + std::to_string(job.width) + "," +
         std::to_string(job.height) + " enhanced font 'sans,11'\nset output " + gnuplot_quote(png) +
         "\n";
}

std::string read_log(const std::string &path)
{
  try {
    return read_whole_file(path);
  } catch (...) {
    return "";
  }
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
    full += terminal_commands(job, base) + script_with_data(job, base, temps) + "\nunset output\n";
  }
  const std::string base = pngs.front()->temporary_path();
  const std::string script_path = base + ".gp";
  const std::string log_path = base + ".log";
  temps.paths.push_back(script_path);
  temps.paths.push_back(log_path);
  write_file_atomically(script_path, full);
  const std::string &first_png = jobs.front().output_png;

  const std::string program = program_for("gnuplot", "SANDPILE_GNUPLOT");
  int status = 0;
  try {
    status = run_program({program, script_path}, log_path);
  } catch (const std::runtime_error &) {
    throw PlotError(first_png + ": cannot run '" + program +
                    "' (install gnuplot-nox, or pass --no-plots)");
  }
  if (status != 0) {
    std::string reason = read_log(log_path);
    while (!reason.empty() && (reason.back() == '\n' || reason.back() == ' ')) reason.pop_back();
    throw PlotError(
        first_png + ": gnuplot failed (" +
        (status < 0 ? std::string("killed by a signal") : "exit status " + std::to_string(status)) +
        "): " + (reason.empty() ? "it printed nothing" : reason));
  }
  // gnuplot may exit 0 when it could not write an image whole (a full disk)
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (access(pngs[i]->temporary_path().c_str(), F_OK) != 0)
      throw PlotError(jobs[i].output_png + ": gnuplot produced no image");
    if (const std::string problem = png_problem(pngs[i]->temporary_path()); !problem.empty())
      throw PlotError(jobs[i].output_png + ": gnuplot's image is not whole: " + problem +
                      " (a full disk?)");
  }
  for (auto &png : pngs) png->commit();
}

// ---------------------------------------------------------------------------------------------

GnuplotSession::GnuplotSession(std::string scratch_prefix)
    : scratch_(std::move(scratch_prefix)), log_path_(scratch_ + ".log"),
      program_(program_for("gnuplot", "SANDPILE_GNUPLOT"))
{
  // One socket pair is gnuplot's stdin and stdout: commands go in, the acknowledgements come
  // back; send() with MSG_NOSIGNAL turns a gnuplot that died into an error, not a SIGPIPE.
  int ends[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw PlotError(scratch_ + ": cannot create a socket pair for gnuplot (" +
                    std::strerror(errno) + ")");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, ends[1], 0);
  posix_spawn_file_actions_adddup2(&actions, ends[1], 1);
  posix_spawn_file_actions_addopen(&actions, 2, log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<char *> argv = {const_cast<char *>(program_.c_str()), nullptr};
  const int rc = posix_spawnp(&pid_, program_.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(ends[1]);
  if (rc != 0) {
    ::close(ends[0]);
    pid_ = -1;
    std::remove(log_path_.c_str());
    throw PlotError("cannot run '" + program_ + "' (" + std::strerror(rc) +
                    "; install gnuplot-nox)");
  }
  socket_ = ends[0];
}

GnuplotSession::~GnuplotSession()
{
  if (socket_ >= 0) {
    const char quit[] = "quit\n";
    (void)::send(socket_, quit, sizeof quit - 1, MSG_NOSIGNAL);
    ::close(socket_);
  }
  if (pid_ > 0) {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  std::remove(log_path_.c_str());
}

void GnuplotSession::fail(const std::string &what)
{
  std::string log = read_log(log_path_);
  if (log.size() > 2000) log = "..." + log.substr(log.size() - 2000);
  throw PlotError(what + (log.empty() ? "" : ": " + log));
}

void GnuplotSession::render(const PlotJob &job)
{
  TemporaryFiles temps;
  const std::string script_path = scratch_ + ".gp";
  temps.paths.push_back(script_path);
  write_file_atomically(script_path, terminal_commands(job, job.output_png) +
                                         script_with_data(job, scratch_, temps) +
                                         "\nunset output\n");
  // `load` stops at the script's first error; the line printed after it reports GPVAL_ERRNO
  // and GPVAL_ERRMSG (then cleared for the next job).
  ++jobs_;
  const std::string tag = "sandpile-gnuplot-done " + std::to_string(jobs_);
  const std::string commands = "set print '-'\nload " + gnuplot_quote(script_path) +
                               "\nprint sprintf('" + tag +
                               " %d %s', GPVAL_ERRNO, GPVAL_ERRMSG)\nreset errors\n";
  for (std::size_t sent = 0; sent < commands.size();) {
    const ssize_t n = ::send(socket_, commands.data() + sent, commands.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      fail(job.output_png + ": gnuplot stopped (" + std::string(std::strerror(errno)) + ")");
    sent += static_cast<std::size_t>(n);
  }
  while (true) {
    const auto eol = pending_.find('\n');
    if (eol != std::string::npos) {
      const std::string line = pending_.substr(0, eol);
      pending_.erase(0, eol + 1);
      if (line.compare(0, tag.size() + 1, tag + " ") != 0) continue; // not our acknowledgement
      const std::string status = line.substr(tag.size() + 1);
      if (status.compare(0, 2, "0 ") != 0 && status != "0")
        fail(job.output_png + ": gnuplot failed: " + status.substr(status.find(' ') + 1));
      break;
    }
    char buf[4096];
    const ssize_t n = ::recv(socket_, buf, sizeof buf, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(job.output_png + ": gnuplot stopped before finishing the plot");
    pending_.append(buf, static_cast<std::size_t>(n));
  }
  if (access(job.output_png.c_str(), F_OK) != 0)
    throw PlotError(job.output_png + ": gnuplot produced no image");
  if (const std::string problem = png_problem(job.output_png); !problem.empty())
    throw PlotError(job.output_png + ": gnuplot's image is not whole: " + problem +
                    " (a full disk?)");
}

} // namespace sandpile
