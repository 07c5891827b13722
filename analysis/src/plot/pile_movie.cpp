// The movie of the pile from dumps, with x_top(t) and K(t) under it.
#include "plot/pile_movie.hpp"

#include "io/dump_sequence.hpp"
#include "io/lammps_dump.hpp"
#include "plot/external_program.hpp"
#include "plot/image_check.hpp"
#include "run/run_analysis.hpp"
#include "run/sampling.hpp"
#include "switching/binary_series.hpp"

#include <sandpile/io/atomic_output.hpp>
#include <sandpile/io/read_file.hpp>
#include <sandpile/series.hpp>
#include <sandpile/series_schema.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sys/stat.h>

namespace sandpile {

namespace {

// A fresh directory under the system's temporary directory ($TMPDIR or /tmp), removed with
// everything in it on destruction.
class TemporaryDirectory {
public:
  TemporaryDirectory()
  {
    std::string pattern =
        (std::filesystem::temp_directory_path() / "sandpile-movie.XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw MovieError(pattern + ": cannot create a temporary directory for the frames (" +
                       std::strerror(errno) + ")");
    path_ = pattern;
  }
  ~TemporaryDirectory()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TemporaryDirectory(const TemporaryDirectory &) = delete;
  TemporaryDirectory &operator=(const TemporaryDirectory &) = delete;
  const std::string &path() const { return path_; }

private:
  std::string path_;
};

// While a movie is made, SIGINT and SIGTERM only note the signal: the frame loop stops at the
// next frame (gnuplot and ffmpeg, in the same process group, get a Ctrl-C too) and the error
// thrown then removes the frames and the partial movie on its way out. The previous handlers
// are restored when the guard ends.
volatile std::sig_atomic_t received_signal = 0;

extern "C" void note_signal(int signal_number)
{
  received_signal = signal_number;
}

class InterruptGuard {
public:
  InterruptGuard()
  {
    received_signal = 0;
    struct sigaction action {};
    action.sa_handler = note_signal;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &previous_int_);
    ::sigaction(SIGTERM, &action, &previous_term_);
  }
  ~InterruptGuard()
  {
    ::sigaction(SIGINT, &previous_int_, nullptr);
    ::sigaction(SIGTERM, &previous_term_, nullptr);
  }
  InterruptGuard(const InterruptGuard &) = delete;
  InterruptGuard &operator=(const InterruptGuard &) = delete;
  // Throws if a signal came.
  void check(const std::string &output) const
  {
    if (received_signal)
      throw MovieError(output + ": interrupted (signal " + std::to_string(received_signal) +
                       "); no movie written, the frames removed");
  }

private:
  struct sigaction previous_int_ {
  }, previous_term_{};
};

std::string num(double v)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// A tic step of 1, 2 or 5 times a power of ten giving about two tics each side of 0.
double tic_step(double range)
{
  const double raw = range / 2.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10.0 * p;
}

// What the strip shows, for the whole dump.
struct Timeline {
  std::vector<double> time, x_top;
  double y_max = 4;   // the largest frame_y_max over all snapshots: one picture height
  double x_range = 1; // the strip's x_top axis is [-x_range, x_range]
  std::vector<double> k_time, k_value; // filtered K(t) at its switchings (and its start)
};

// Pass 1: x_top of every snapshot, recomputed like `recompute` does, and the picture height.
void read_timeline(const std::vector<std::string> &dumps, const MovieOptions &o, Timeline &tl)
{
  DumpSequence sequence(dumps, o.floor_type);
  DumpSnapshot snap;
  while (sequence.next(snap)) {
    const PileFrameDiscs d = classify_discs(snap.discs);
    tl.time.push_back(snapshot_time(snap, o.timestep_size));
    tl.x_top.push_back(d.x_top); // the x_top of measure_pile, as `recompute` writes it
    tl.y_max = std::max(tl.y_max, frame_y_max(d, o.frame, o.label.drop_height));
  }
  for (const auto &w : sequence.warnings())
    std::fprintf(stderr, "sandpile-analyze: warning: %s\n", w.c_str());
  // The x_top axis: 1.1 times the 99th percentile of |x_top| (at least 1), so that the top's
  // jumps while the pile is still small do not flatten the rest; larger values leave the strip.
  std::vector<double> magnitude(tl.x_top.size());
  std::transform(tl.x_top.begin(), tl.x_top.end(), magnitude.begin(),
                 [](double v) { return std::abs(v); });
  const auto q = magnitude.begin() +
                 static_cast<std::ptrdiff_t>(0.99 * static_cast<double>(magnitude.size() - 1));
  std::nth_element(magnitude.begin(), q, magnitude.end());
  tl.x_range = std::max(1.0, 1.1 * *q);
}

// The filtered K(t) of the switching analysis (binarize, median filter of median_width time
// units), reduced to the samples where it changes.
void read_filtered_K(const std::string &path, double median_width, Timeline &tl)
{
  // checked as the analysis checks an energy series (columns, uniform sampling)
  const CheckedSeries c = load_checked_series(
      path, {column_name(EnergyColumn::K_l), column_name(EnergyColumn::K_r)}, 0.0);
  const Series &s = c.series;
  const double dt = c.dt;
  const auto &t = read_column(s, EnergyColumn::time);
  const std::vector<std::int8_t> K = median_filter_binary(
      binarize(read_column(s, EnergyColumn::K_l), read_column(s, EnergyColumn::K_r)),
      median_width_samples(median_width, dt));
  for (std::size_t i = 0; i < K.size(); ++i)
    if (i == 0 || K[i] != K[i - 1]) {
      tl.k_time.push_back(t[i]);
      tl.k_value.push_back(K[i]);
    }
}

// The strip under the pile: x_top(t) up to `now` (at most ~2000 points for the whole run),
// the filtered K(t) up to `now`, the current time as a vertical line.
void add_strip(PlotJob &job, const Timeline &tl, std::size_t now, CanvasArea area)
{
  const double t0 = tl.time.front(), t1 = tl.time.back();
  const double t_now = tl.time[now];
  const std::size_t stride = std::max<std::size_t>(1, tl.time.size() / 2000);
  std::vector<std::vector<double>> x(2);
  for (std::size_t i = 0; i <= now; i += stride) {
    x[0].push_back(tl.time[i]);
    x[1].push_back(tl.x_top[i]);
  }
  if (x[0].back() != t_now) {
    x[0].push_back(t_now);
    x[1].push_back(tl.x_top[now]);
  }
  const double range = tl.x_range;
  job.data.push_back(std::move(x));
  const std::string xdata = "$DATA" + std::to_string(job.data.size() - 1);
  job.data.push_back({{t_now}, {tl.x_top[now]}});
  const std::string current = "$DATA" + std::to_string(job.data.size() - 1);

  std::string s =
      "set origin 0," + num(area.origin_y) + "\nset size noratio 1," + num(area.height) + "\n";
  s += "set xrange [" + num(t0) + ":" + num(t1 > t0 ? t1 : t0 + 1) + "]\nset yrange [" +
       num(-range) + ":" + num(range) +
       "]\nset xtics autofreq nomirror\nset mxtics default\n"
       "set ytics " +
       num(tic_step(range)) +
       " nomirror\nset xlabel 't'\nset ylabel 'x_{top}'\n"
       "set key above horizontal samplen 2\nset grid xtics ytics lc rgb '#dddddd'\n"
       "set arrow 1 from " +
       num(t_now) + ", graph 0 to " + num(t_now) + ", graph 1 nohead lw 2 lc rgb " +
       gnuplot_colour(frame_colours::top_marker) + "\n";
  std::string plot = "plot " + xdata +
                     " using 1:2 with lines lw 1.5 lc rgb '#1f4e79' title 'x_{top}(t), from the "
                     "dump', " +
                     current + " using 1:2 with points pt 7 ps 1.2 lc rgb '#1f4e79' notitle";
  if (!tl.k_time.empty()) {
    std::vector<std::vector<double>> k(2);
    for (std::size_t i = 0; i < tl.k_time.size() && tl.k_time[i] <= t_now; ++i) {
      k[0].push_back(tl.k_time[i]);
      k[1].push_back(tl.k_value[i]);
    }
    if (!k[0].empty()) {
      k[0].push_back(t_now);
      k[1].push_back(k[1].back());
      job.data.push_back(std::move(k));
      s += "set y2range [-1.6:1.6]\nset y2tics ('-1' -1, '+1' 1)\nset y2label 'filtered K'\n";
      plot += ", $DATA" + std::to_string(job.data.size() - 1) +
              " using 1:2 axes x1y2 with steps lw 2 lc rgb '#2ca02c' title 'filtered K(t): +1 if "
              "K_l < K_r'";
    }
  }
  job.script += s + plot + "\nunset arrow 1\n";
}

void print_progress(const MovieOptions &o, std::size_t frame, std::size_t frames, double t)
{
  if (!o.progress) return;
  if (o.progress_on_terminal) {
    std::fprintf(stderr, "\rmovie: frame %zu of %zu (t = %s)%s", frame, frames, num(t).c_str(),
                 frame == frames ? "\n" : "");
  } else if (frame == 1 || frame == frames || frame % std::max<std::size_t>(1, frames / 20) == 0) {
    std::fprintf(stderr, "movie: frame %zu of %zu (t = %s)\n", frame, frames, num(t).c_str());
  }
  std::fflush(stderr);
}

} // namespace

std::string ffmpeg_program()
{
  return program_for("ffmpeg", "SANDPILE_FFMPEG");
}

MovieSummary make_pile_movie(const std::vector<std::string> &dumps, const std::string &output,
                             const MovieOptions &o)
{
  const std::string ffmpeg = ffmpeg_program();
  if (!program_exists(ffmpeg))
    throw MovieError(output + ": '" + ffmpeg +
                     "' not found: the movie is encoded by ffmpeg (Debian package ffmpeg, "
                     "installed by scripts/install-deps.sh; or set SANDPILE_FFMPEG)");
  if (o.every == 0) throw MovieError("the frame stride must be >= 1");
  if (!(o.fps > 0)) throw MovieError("the frame rate must be > 0");
  if (o.width % 2 || o.height % 2)
    throw MovieError("frame size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                     ": width and height must be even (yuv420p)");

  Timeline tl;
  read_timeline(dumps, o, tl);
  if (!o.energy_path.empty()) read_filtered_K(o.energy_path, o.median_width, tl);
  PileFrameOptions frame = o.frame;
  frame.y_max = tl.y_max; // one picture height for the whole movie
  const std::size_t frames = (tl.time.size() + o.every - 1) / o.every;

  AtomicOutput movie(output);
  TemporaryDirectory tmp;
  const InterruptGuard interrupts;
  std::size_t frame_number = 0;
  try {
    GnuplotSession gnuplot(tmp.path() + "/gnuplot");
    DumpSequence sequence(dumps, o.floor_type);
    DumpSnapshot snap;
    std::size_t index = 0;
    // The pile over the upper part of the canvas, the strip under it (at least 200 pixels).
    const double strip = std::min(0.4, std::max(0.28, 200.0 / o.height));
    // Pass 2 stops at the snapshots pass 1 saw (a dump still being written may have more).
    while (index < tl.time.size() && sequence.next(snap)) {
      interrupts.check(output);
      const std::size_t i = index++;
      if (i % o.every != 0) continue;
      PileFrameLabel label = o.label;
      label.time = tl.time[i];
      label.timestep = snap.timestep;
      PlotJob job;
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%06zu.png", frame_number);
      job.output_png = tmp.path() + name;
      job.width = o.width;
      job.height = o.height;
      job.script = "set multiplot\n";
      add_pile_plot(job, snap.discs, classify_discs(snap.discs), label, frame,
                    CanvasArea{strip, 1.0 - strip});
      add_strip(job, tl, i, CanvasArea{0.0, strip});
      job.script += "unset multiplot\n";
      gnuplot.render(job);
      ++frame_number;
      print_progress(o, frame_number, frames, tl.time[i]);
    }
  } catch (const PlotError &) {
    interrupts.check(output); // a Ctrl-C that stopped gnuplot is reported as what it is
    throw;
  }
  interrupts.check(output);

  const std::string log = tmp.path() + "/ffmpeg.log";
  const int status = run_program({ffmpeg,
                                  "-nostdin",
                                  "-y",
                                  "-loglevel",
                                  "error",
                                  "-framerate",
                                  num(o.fps),
                                  "-i",
                                  tmp.path() + "/frame_%06d.png",
                                  "-c:v",
                                  "libx264",
                                  "-pix_fmt",
                                  "yuv420p",
                                  "-crf",
                                  "20",
                                  "-movflags",
                                  "+faststart",
                                  "-f",
                                  "mp4",
                                  movie.temporary_path()},
                                 log);
  interrupts.check(output);
  if (status != 0) {
    std::string text;
    try {
      text = read_whole_file(log);
    } catch (...) {
    }
    if (text.size() > 2000) text = "..." + text.substr(text.size() - 2000);
    throw MovieError(output + ": ffmpeg failed (exit status " + std::to_string(status) +
                     "): " + text);
  }
  // ffmpeg may exit 0 with a movie cut short (a full disk): without its moov box no player
  // can show it
  if (const std::string problem = mp4_problem(movie.temporary_path()); !problem.empty())
    throw MovieError(output + ": ffmpeg's movie is not whole: " + problem + " (a full disk?)");
  movie.commit();
  MovieSummary summary;
  summary.snapshots = tl.time.size();
  summary.frames = frame_number;
  summary.first_time = tl.time.front();
  summary.last_time = tl.time.back();
  struct stat st {};
  if (::stat(output.c_str(), &st) == 0) summary.bytes = static_cast<std::size_t>(st.st_size);
  return summary;
}

} // namespace sandpile
