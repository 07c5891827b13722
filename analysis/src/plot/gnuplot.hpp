// PNG plots through gnuplot (Debian gnuplot-nox, pngcairo terminal). Each plot writes its data
// and script to hidden temporary files next to the output, runs `gnuplot` (found on PATH, or
// the SANDPILE_GNUPLOT environment variable), renders to a temporary PNG and renames it into
// place; the temporaries are removed. A failure throws PlotError with gnuplot's own message.
#pragma once

#include <stdexcept>
#include <string>
#include <sys/types.h>
#include <vector>

namespace sandpile {

class PlotError : public std::runtime_error {
public:
  using runtime_error::runtime_error;
};

// One gnuplot job: `data` holds named blocks of whitespace-separated columns; `script` refers
// to block k as the file '$DATA<k>' (the placeholder is replaced by the temporary file name)
// and must not set the terminal or output.
struct PlotJob {
  std::string output_png;
  std::string script;
  std::vector<std::vector<std::vector<double>>> data; // data[k][column][row]
  int width = 900, height = 600;
};

void render_plot(const PlotJob &job);
// All jobs in one gnuplot process; nothing is renamed into place unless all succeed.
void render_plots(const std::vector<PlotJob> &jobs);

// One gnuplot process kept open for many plots in turn (a movie's frames). render() writes the
// job's data and script to temporary files (`scratch_prefix` + ".gp", ".data<k>"), has gnuplot
// `load` the script, and returns when gnuplot reports that it is done, so the caller knows
// each frame is finished while paying gnuplot's start-up once. The PNG is written straight to
// job.output_png (no rename: meant for a temporary directory). An error in a script throws
// PlotError with gnuplot's message; the process ends with the session.
class GnuplotSession {
public:
  explicit GnuplotSession(std::string scratch_prefix);
  ~GnuplotSession();
  GnuplotSession(const GnuplotSession &) = delete;
  GnuplotSession &operator=(const GnuplotSession &) = delete;
  void render(const PlotJob &job);

private:
  [[noreturn]] void fail(const std::string &what);
  std::string scratch_, log_path_, program_;
  pid_t pid_ = -1;
  int socket_ = -1;     // our end of the socket pair that is gnuplot's stdin and stdout
  std::string pending_; // text read from gnuplot beyond the last line handled
  unsigned long jobs_ = 0;
};

// Quote a string for a gnuplot script ('...' with ' doubled).
std::string gnuplot_quote(const std::string &s);

} // namespace sandpile
