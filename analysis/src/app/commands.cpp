// The seven subcommands of sandpile-analyze, each a function from its command line to the
// library calls (about 30-60 lines each), and the option readers they share (the analysis
// options, the strip width, the frame options). Over 400 lines on purpose: one file, so that
// every option is read, and checked, in one place.
#include "app/commands.hpp"

#include "app/cli.hpp"
#include "io/dump_recompute.hpp"
#include "io/dump_sequence.hpp"
#include "io/lammps_dump.hpp"
#include "io/run_archive.hpp"
#include "plot/pile_frame.hpp"
#include "plot/pile_movie.hpp"
#include "plot/run_plots.hpp"
#include "report/result_fields.hpp"
#include "report/results_hdf5.hpp"
#include "report/summary_json.hpp"
#include "report/sweep_outputs.hpp"
#include "run/analysis_options.hpp"
#include "run/run_analysis.hpp"
#include "run/sampling.hpp"
#include "sweep/sweep.hpp"

#include <sandpile/io/atomic_output.hpp>
#include <sandpile/io/hdf5_file.hpp>
#include <sandpile/io/output_lock.hpp>
#include <sandpile/number.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <unistd.h>
#include <utility>

#include <sandpile/series_schema.hpp>

namespace sandpile {

namespace {

// The output options of the analysing commands; their analysis options are declared in
// run/analysis_options.hpp.
const std::vector<std::string> output_valued = {"out"};
const std::vector<std::string> output_flags = {"no-plots"};

// --strip-half-width W of recompute, snapshot and movie: K_l is x < -W, K_r x > W.
std::optional<double> strip_half_width_from(const cli::Args &a)
{
  const auto v = a.number("strip-half-width");
  if (v && !(*v >= 0)) throw cli::UsageError("--strip-half-width must be >= 0");
  return v;
}

// The options of an analysing command: every declared analysis option, the output options,
// and the command's own.
cli::Spec spec_with(std::vector<std::string> valued, std::vector<std::string> flags = {})
{
  cli::Spec s;
  for (const auto &group : analysis_option_groups())
    for (const auto &d : group.options) (d.value ? s.valued : s.flags).push_back(d.name);
  s.valued.insert(s.valued.end(), output_valued.begin(), output_valued.end());
  s.valued.insert(s.valued.end(), valued.begin(), valued.end());
  s.flags.insert(s.flags.end(), output_flags.begin(), output_flags.end());
  s.flags.insert(s.flags.end(), flags.begin(), flags.end());
  return s;
}

// --param KEY=VALUE pairs, in order.
std::vector<std::pair<std::string, std::string>> parameters_from(const cli::Args &a)
{
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto &kv : a.values("param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw cli::UsageError("--param wants KEY=VALUE, got '" + kv + "'");
    const std::string key = kv.substr(0, eq);
    // a series holds each parameter once; recompute records these itself
    for (const char *own : {"dt", "source", "dump_files", "floor_type", "strip_half_width"})
      if (key == own)
        throw cli::UsageError("--param " + kv + ": '" + key +
                              "' is recorded by recompute itself (use its option, if any)");
    for (const auto &[k, v] : out)
      if (k == key) throw cli::UsageError("--param " + key + " given twice");
    out.emplace_back(key, kv.substr(eq + 1));
  }
  return out;
}

AnalysisOptions options_from(const cli::Args &a)
{
  AnalysisOptions o;
  for (const auto &group : analysis_option_groups())
    for (const auto &d : group.options) try {
        if (d.value) {
          if (auto v = a.value(d.name)) d.set(o, *v);
        } else if (a.flag(d.name)) {
          d.set(o, "");
        }
      } catch (const OptionError &e) {
        throw cli::UsageError(e.what());
      }
  if (auto v = a.value("column")) o.x_column = *v;
  return o;
}

// The staging folders of this process's output sets and their output folders, for messages
// (final_names): an error names the file by the name it was to have.
std::vector<std::pair<std::string, std::string>> &staging_folders()
{
  static std::vector<std::pair<std::string, std::string>> folders;
  return folders;
}

// Output files of one invocation, which appear together or not at all. They are written into a
// staging folder inside the output folder (<out>/.partial.<pid>), under a lock of the output
// folder (a second analysis into it is refused while one runs); on failure the staging folder
// is removed and the output folder is as it was. finish() then replaces the earlier set: the
// files its manifest (<out>/.outputs) lists are removed, its marker (summary.json, the last
// file of a set) first, and the new files renamed in, the marker last. An output folder so
// never holds a mixture that looks finished; killed during the swap, it holds no marker. The
// staging folder a killed analysis left is removed by the next one into the folder.
class OutputSet {
public:
  explicit OutputSet(std::string dir) : dir_(std::move(dir))
  {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec || !std::filesystem::is_directory(dir_))
      throw std::runtime_error(dir_ + ": cannot create the output directory (" + ec.message() +
                               ")");
    lock_.emplace(dir_ + "/.lock", "--out " + dir_ + ": another analysis",
                  "two analyses into one folder would mix their outputs: wait for it, or choose "
                  "another --out");
    // under the lock no other analysis writes here: a staging folder left is a killed one's
    for (const auto &e : std::filesystem::directory_iterator(dir_, ec))
      if (e.path().filename().string().rfind(".partial.", 0) == 0)
        std::filesystem::remove_all(e.path(), ec);
    stage_ = dir_ + "/.partial." + std::to_string(::getpid());
    if (!std::filesystem::create_directory(stage_, ec))
      throw std::runtime_error(stage_ + ": cannot create the staging folder (" + ec.message() +
                               ")");
    staging_folders().emplace_back(stage_, dir_);
  }
  ~OutputSet()
  {
    std::error_code ec;
    std::filesystem::remove_all(stage_, ec);
  }
  OutputSet(const OutputSet &) = delete;
  OutputSet &operator=(const OutputSet &) = delete;
  std::string path(const std::string &name) const { return stage_ + "/" + name; }
  void add(const std::string &f) { files_.push_back(f); }
  void add(const std::vector<std::string> &fs)
  {
    files_.insert(files_.end(), fs.begin(), fs.end());
  }
  void finish()
  {
    namespace fs = std::filesystem;
    const std::string manifest = dir_ + "/.outputs";
    std::vector<std::string> names; // the new set, relative to the folder, marker last
    for (const auto &f : files_) names.push_back(fs::path(f).lexically_relative(stage_).string());
    std::vector<std::string> old;
    {
      std::ifstream in(manifest);
      for (std::string line; std::getline(in, line);)
        if (!line.empty() && line.find("..") == std::string::npos) old.push_back(line);
    }
    std::error_code ec;
    bool replaced = !old.empty();
    for (const auto &n : names) replaced = replaced || fs::exists(dir_ + "/" + n, ec);
    fs::remove(manifest, ec);
    for (auto it = old.rbegin(); it != old.rend(); ++it) fs::remove(dir_ + "/" + *it, ec);
    for (const auto &n : names) {
      fs::create_directories(fs::path(dir_ + "/" + n).parent_path(), ec);
      fs::rename(stage_ + "/" + n, dir_ + "/" + n, ec);
      if (ec)
        throw std::runtime_error(dir_ + "/" + n + ": cannot move the written file into place (" +
                                 ec.message() + ")");
    }
    std::string list;
    for (const auto &n : names) list += n + "\n";
    write_file_atomically(manifest, list);
    if (replaced) std::cout << "replaced the earlier outputs in " << dir_ << "\n";
    for (const auto &n : names) std::cout << "wrote " << dir_ << "/" << n << "\n";
  }

private:
  std::string dir_;
  std::string stage_;
  std::optional<OutputLock> lock_;
  std::vector<std::string> files_;
};

// Which plots an analysis draws: none (--no-plots), every plot of a run (`run`), or the one
// spectrum it computed (`spectrum`).
enum class Plots { none, run, spectrum };

void write_run_outputs(OutputSet &out, const RunInput &in, const RunResults &r,
                       const AnalysisOptions &o, const nlohmann::json &inputs, Plots plots)
{
  const nlohmann::json summary = run_summary_json(r, o, inputs);
  write_results_hdf5(out.path("analysis.h5"), r, o, summary);
  out.add(out.path("analysis.h5"));
  if (plots == Plots::spectrum) {
    const std::string p = out.path("spectrum_" + r.spectra.front().name + ".png");
    plot_spectrum(r.spectra.front(), run_title(r), p);
    out.add(p);
  } else if (plots == Plots::run) {
    out.add(plot_run(in, r, out.path("").substr(0, out.path("").size() - 1)));
  }
  write_json(out.path("summary.json"), summary); // last: its presence marks a finished analysis
  out.add(out.path("summary.json"));
}

void print_avalanches(const AvalancheStatistics &a, const AnalysisOptions &o)
{
  std::fputs(printed_line(avalanches_printed(), avalanches_json(a, o)).c_str(), stdout);
}

void print_run_summary(const RunResults &r, const AnalysisOptions &o)
{
  for (const auto &s : r.spectra) {
    nlohmann::json j = spectrum_json(s, o);
    j["name"] = s.name;
    std::fputs(printed_line(spectrum_printed(), j).c_str(), stdout);
  }
  if (r.switching)
    std::fputs(printed_line(switching_printed(), switching_json(r, o)).c_str(), stdout);
  if (r.avalanches) print_avalanches(*r.avalanches, o);
  if (r.outflow)
    std::fputs(printed_line(outflow_printed(), outflow_json(*r.outflow, o)).c_str(), stdout);
  std::fflush(stdout);
}

} // namespace

int command_all(const std::vector<std::string> &argv)
{
  const cli::Args a(argv, spec_with({"top", "energy", "column"}));
  if (a.positional().size() > 1) throw cli::UsageError("all takes one PREFIX");
  const std::string prefix = a.positional().empty() ? "" : a.positional().front();
  if (prefix.empty() && (!a.value("top") || !a.value("energy")))
    throw cli::UsageError("give a run PREFIX, or both --top and --energy");
  const AnalysisOptions o = options_from(a);
  const std::string top = a.value("top") ? *a.value("top") : series_path_for(prefix, "top");
  const std::string energy =
      a.value("energy") ? *a.value("energy") : series_path_for(prefix, "energy");
  const RunInput in = load_run(top, energy, o);
  const RunResults r = analyze_run(in, o);
  OutputSet out(a.value("out").value_or((prefix.empty() ? top : prefix) + ".analysis"));
  write_run_outputs(
      out, in, r, o,
      inputs_json({{"top", top}, {"energy", energy}}, {in.top_skipped, in.energy_skipped}, o),
      a.flag("no-plots") ? Plots::none : Plots::run);
  print_run_summary(r, o);
  out.finish();
  return 0;
}

int command_spectrum(const std::vector<std::string> &argv)
{
  const cli::Args a(argv, spec_with({"column"}, {"lorentzian"}));
  if (a.positional().size() != 1) throw cli::UsageError("spectrum takes one series FILE");
  const std::string file = a.positional().front();
  const AnalysisOptions o = options_from(a);
  const std::string column = o.x_column;
  CheckedSeries c = load_checked_series(file, {column}, o.skip);
  const Series &s = c.series;
  RunInput in;
  in.top_dt = c.dt;
  in.top_skipped = c.skipped;
  in.top = s;
  RunResults r;
  r.parameters = s.parameters;
  r.drop_height = o.drop_height ? o.drop_height : numeric_parameter(s, "H");
  SeriesSpectrum x = analyze_series_spectrum(c, file, a.flag("lorentzian"), o);
  r.feed_interval = x.feed_interval;
  r.spectra.push_back(std::move(x.spectrum));
  OutputSet out(a.value("out").value_or(file + ".analysis"));
  write_run_outputs(out, in, r, o, inputs_json({{"series", file}}, {in.top_skipped}, o),
                    a.flag("no-plots") ? Plots::none : Plots::spectrum);
  print_run_summary(r, o);
  out.finish();
  return 0;
}

int command_switching(const std::vector<std::string> &argv)
{
  const cli::Args a(argv, spec_with({"top", "column"}));
  if (a.positional().size() != 1) throw cli::UsageError("switching takes one energy series FILE");
  const std::string energy = a.positional().front();
  const AnalysisOptions o = options_from(a);
  RunInput in = load_run(a.value("top").value_or(""), energy, o);
  RunResults r = analyze_run(in, o);
  // Without --top there is no x_top spectrum; with it, keep x_top for P(K=-1|x_top) only.
  OutputSet out(a.value("out").value_or(energy + ".analysis"));
  std::vector<std::pair<std::string, std::string>> files = {{"energy", energy}};
  std::vector<std::size_t> skipped = {in.energy_skipped};
  if (a.value("top")) {
    files.emplace_back("top", *a.value("top"));
    skipped.push_back(in.top_skipped);
  }
  write_run_outputs(out, in, r, o, inputs_json(files, skipped, o),
                    a.flag("no-plots") ? Plots::none : Plots::run);
  print_run_summary(r, o);
  out.finish();
  return 0;
}

int command_avalanches(const std::vector<std::string> &argv)
{
  const cli::Args a(argv, spec_with({}));
  if (a.positional().size() != 1) throw cli::UsageError("avalanches takes one energy series FILE");
  const std::string energy = a.positional().front();
  const AnalysisOptions o = options_from(a);
  const RunInput in = load_run("", energy, o);
  const AvalancheStatistics av = analyze_avalanches(in.energy, o);
  OutputSet out(a.value("out").value_or(energy + ".avalanches"));
  // the events, one row each, and the statistics (written last: a finished analysis)
  std::string table = "# avalanches of K_l + K_r in " + energy + "\n# start end T_a peak work\n";
  for (const auto &e : av.events)
    table += format_number(e.start) + " " + format_number(e.end) + " " +
             format_number(e.end - e.start) + " " + format_number(e.peak) + " " +
             format_number(e.work) + "\n";
  write_file_atomically(out.path("avalanches.txt"), table);
  out.add(out.path("avalanches.txt"));
  nlohmann::json j = avalanches_json(av, o);
  j["inputs"] = inputs_json({{"energy", energy}}, {in.energy_skipped}, o);
  write_json(out.path("avalanches.json"), j);
  out.add(out.path("avalanches.json"));
  print_avalanches(av, o);
  out.finish();
  return 0;
}

int command_archive(const std::vector<std::string> &argv)
{
  cli::Spec spec;
  spec.valued = {"top", "energy", "out", "energy-bits", "energy-floor", "energy-columns"};
  const cli::Args a(argv, spec);
  if (a.positional().size() > 1) throw cli::UsageError("archive takes one PREFIX");
  const std::string prefix = a.positional().empty() ? "" : a.positional().front();
  if (prefix.empty() && (!a.value("top") || !a.value("energy")))
    throw cli::UsageError("give a run PREFIX, or both --top and --energy");
  if (!a.value("out")) throw cli::UsageError("--out OUTPREFIX is required");
  ArchiveOptions o;
  if (auto v = a.count("energy-bits")) {
    if (*v < 1 || *v > 23) throw cli::UsageError("--energy-bits must be 1 to 23");
    o.energy_mantissa_bits = static_cast<int>(*v);
  }
  if (const auto f = a.value("energy-floor")) {
    if (*f == "none")
      o.energy_floor_exponent = ArchiveOptions::kNoEnergyFloor;
    else if (const double v = *a.number("energy-floor"); v == std::floor(v) && v >= -126 && v <= 0)
      o.energy_floor_exponent = static_cast<int>(v);
    else
      throw cli::UsageError("--energy-floor must be an exponent -126 to 0 (the floor step 2^N) "
                            "or 'none', got '" +
                            *f + "'");
  }
  if (const auto c = a.value("energy-columns")) {
    if (*c == "K")
      o.energy_columns = ArchiveOptions::EnergyColumns::switching;
    else if (*c != "K_l,K_r")
      throw cli::UsageError("--energy-columns must be K_l,K_r (the energies) or K (K(t) alone), "
                            "got '" +
                            *c + "'");
  }
  const std::string top = a.value("top") ? *a.value("top") : series_path_for(prefix, "top");
  const std::string energy =
      a.value("energy") ? *a.value("energy") : series_path_for(prefix, "energy");
  for (const ArchivedSeries &s : archive_run(top, energy, *a.value("out"), o)) {
    std::printf("wrote %s: %zu rows, %.2f MB (%s: %.2f MB)\n", s.path.c_str(), s.rows,
                static_cast<double>(s.archive_bytes) / 1e6, s.source.c_str(),
                static_cast<double>(s.source_bytes) / 1e6);
    for (std::size_t c = 0; c < s.storage.size(); ++c) {
      const ColumnStorage &st = s.storage[c];
      std::printf("  %-44s largest relative error %.2e", st.describe().c_str(),
                  s.largest_relative_error[c]);
      if (st.floor_step > 0.0)
        std::printf(" above %.3g, largest error %.2e below",
                    std::ldexp(st.floor_step, st.mantissa_bits), s.largest_error_below_floor[c]);
      std::printf("\n");
    }
  }
  return 0;
}

namespace {

// recompute's series may replace only a series recompute wrote before (source: lammps-dump),
// never an engine's series nor a dump it reads: checked before any dump is read.
void refuse_recompute_targets(const std::vector<std::string> &targets,
                              const std::vector<std::string> &dumps)
{
  namespace fs = std::filesystem;
  for (const std::string &target : targets) {
    std::error_code ec;
    for (const std::string &dump : dumps)
      if (fs::equivalent(target, dump, ec))
        throw cli::UsageError("--prefix would write " + target +
                              ", which is the dump it reads: choose another --prefix");
    if (!fs::exists(target, ec)) continue;
    std::string source;
    try {
      source = read_series(target).parameter("source").value_or("");
    } catch (const SeriesError &) {
      source = "";
    }
    if (source != "lammps-dump")
      throw cli::UsageError(target +
                            " exists and is not a series recompute wrote (no '# source: "
                            "lammps-dump'): --prefix would overwrite it (an engine's series?); "
                            "choose another --prefix, or remove it first");
  }
}

} // namespace

int command_recompute(const std::vector<std::string> &argv)
{
  cli::Spec spec;
  spec.valued = {"prefix",          "dt",    "floor-type", "strip-half-width", "top-interval",
                 "energy-interval", "format"};
  spec.repeated = {"param"};
  const cli::Args a(argv, spec);
  if (a.positional().empty()) throw cli::UsageError("recompute needs at least one DUMP file");
  if (!a.value("prefix")) throw cli::UsageError("recompute needs --prefix");
  RecomputeOptions o;
  if (auto v = a.number("dt")) {
    if (!(*v > 0)) throw cli::UsageError("--dt must be > 0");
    o.timestep_size = *v;
  }
  if (auto v = a.count("floor-type")) o.floor_type = static_cast<int>(*v);
  if (auto v = strip_half_width_from(a)) o.strip_half_width = *v;
  if (auto v = a.number("top-interval")) o.top_interval = *v;
  if (auto v = a.number("energy-interval")) o.energy_interval = *v;
  const std::string format = a.value("format").value_or("txt");
  if (format != "txt" && format != "h5") throw cli::UsageError("--format must be txt or h5");
  o.parameters = parameters_from(a);
  o.parameters.emplace_back("dt", format_number(o.timestep_size));
  const std::string prefix = *a.value("prefix");
  const std::string top = prefix + ".top." + format, energy = prefix + ".energy." + format;
  refuse_recompute_targets({top, energy}, a.positional());
  const RecomputedSeries rs = recompute_from_dumps(a.positional(), o);
  for (const auto &w : rs.warnings)
    std::fprintf(stderr, "sandpile-analyze: warning: %s\n", w.c_str());
  if (rs.top.rows() == 0 || rs.energy.rows() == 0)
    throw std::runtime_error("recompute: no snapshot time is a multiple of --top-interval or "
                             "--energy-interval");
  write_series(top, rs.top);
  try {
    write_series(energy, rs.energy);
  } catch (...) {
    std::remove(top.c_str());
    throw;
  }
  char mb[96];
  std::snprintf(mb, sizeof mb, "%.1f MB", static_cast<double>(rs.bytes) / 1e6);
  std::string size = mb;
  if (rs.text_bytes != rs.bytes) {
    std::snprintf(mb, sizeof mb, ", %.1f MB of dump text",
                  static_cast<double>(rs.text_bytes) / 1e6);
    size += mb;
  }
  std::printf("read %zu snapshots (%zu duplicate timesteps skipped, %s)\nwrote %s (%zu rows)\n"
              "wrote %s (%zu rows)\n",
              rs.snapshots, rs.skipped_duplicates, size.c_str(), top.c_str(), rs.top.rows(),
              energy.c_str(), rs.energy.rows());
  return 0;
}

int command_sweep(const std::vector<std::string> &argv)
{
  const cli::Args a(argv, spec_with({"by", "column"}));
  if (!a.value("by")) throw cli::UsageError("sweep needs --by T or --by H");
  const std::string by = *a.value("by");
  if (by != "T" && by != "H") throw cli::UsageError("--by must be T or H");
  if (a.positional().empty()) throw cli::UsageError("sweep needs at least one RUN");
  const AnalysisOptions o = options_from(a);
  if (by == "T" && o.feed_interval)
    throw cli::UsageError("--T cannot be combined with --by T (each run's T is read from it)");
  const auto runs = analyze_sweep_runs(a.positional(), by, o);
  const auto rows = sweep_table(runs);

  OutputSet out(a.value("out").value_or("sweep.analysis"));
  write_sweep_tsv(out.path("sweep.tsv"), by, o.x_column, rows);
  out.add(out.path("sweep.tsv"));
  write_sweep_hdf5(out.path("sweep.h5"), by, rows);
  out.add(out.path("sweep.h5"));
  if (!a.flag("no-plots"))
    out.add(plot_sweep(rows, by, out.path("").substr(0, out.path("").size() - 1)));
  write_json(out.path("sweep.json"), sweep_json(by, rows, runs, o)); // last: marks a finished sweep
  out.add(out.path("sweep.json"));
  for (const auto &r : rows) {
    std::printf("%s = %-8g runs = %zu  alpha = %+.4f  ", by.c_str(), r.value, r.runs, r.alpha_mean);
    if (r.runs > 1)
      std::printf("SD over runs = %.4f", r.alpha_run_sd);
    else
      std::printf("SD over runs: undefined (one run)");
    std::printf("  mean stderr = %.4f  segment SD = %.4f\n", r.alpha_stderr_mean,
                r.alpha_segment_sd);
  }
  if (!runs.empty())
    std::printf("each run split into M = %zu segments of %g time units (--segments)\n",
                runs.front().x_top.spectrum.segments, runs.front().x_top.spectrum.segment_length);
  out.finish();
  return 0;
}

namespace {

// The options of `snapshot` and `movie` that say what a frame looks like.
const std::vector<std::string> frame_valued = {
    "out", "dt", "floor-type", "strip-half-width", "colour", "colour-max", "size", "ymax"};

PileFrameOptions frame_options_from(const cli::Args &a)
{
  PileFrameOptions o;
  if (auto v = a.value("colour")) {
    const auto c = parse_disc_colouring(*v);
    if (!c) throw cli::UsageError("--colour must be none, speed or energy, got '" + *v + "'");
    o.colouring = *c;
  }
  if (auto v = a.number("colour-max")) {
    if (!(*v > 0)) throw cli::UsageError("--colour-max must be > 0");
    o.colour_max = *v;
  }
  if (auto v = strip_half_width_from(a)) o.strip_half_width = *v;
  if (auto v = a.number("ymax")) {
    if (!(*v > -1)) throw cli::UsageError("--ymax must be > -1 (the picture starts at y = -1)");
    o.y_max = *v;
  }
  return o;
}

double timestep_size_from(const cli::Args &a)
{
  const auto v = a.number("dt");
  if (v && !(*v > 0)) throw cli::UsageError("--dt must be > 0");
  return v ? *v : 1e-3;
}

int floor_type_from(const cli::Args &a)
{
  const auto v = a.count("floor-type");
  return v ? static_cast<int>(*v) : 1;
}

// --size WIDTHxHEIGHT in pixels.
std::pair<int, int> size_from(const cli::Args &a, std::pair<int, int> fallback)
{
  const auto v = a.value("size");
  if (!v) return fallback;
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(v->c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 64 || h < 64 || w > 10000 ||
      h > 10000)
    throw cli::UsageError("--size wants WIDTHxHEIGHT in pixels (64 to 10000 each), got '" + *v +
                          "'");
  return {w, h};
}

// T and H for the title: --param T=... / H=..., else the parameters of the series written
// beside the dump by the same run; absent if neither has them.
PileFrameLabel label_from(const cli::Args &a, const std::string &dump)
{
  PileFrameLabel label;
  Series params;
  params.parameters = parameters_from(a);
  std::string source = "--param";
  auto take = [&](const char *key, std::optional<double> &slot) {
    if (slot) return;
    try {
      slot = numeric_parameter(params, key);
    } catch (const SeriesError &) {
      throw cli::UsageError(std::string("--param ") + key + " must be a number");
    }
  };
  take("T", label.feed_interval);
  take("H", label.drop_height);
  if (label.feed_interval && label.drop_height) return label;
  const std::string neighbour = neighbour_series_path(dump);
  if (neighbour.empty()) return label;
  try {
    params = read_series(neighbour);
    if (!label.feed_interval) label.feed_interval = numeric_parameter(params, "T");
    if (!label.drop_height) label.drop_height = numeric_parameter(params, "H");
  } catch (const std::exception &e) {
    std::cerr << "sandpile-analyze: note: T and H not taken from " << neighbour << " (" << e.what()
              << ")\n";
  }
  return label;
}

// Creates the directory of an output file if it is missing, before the work that fills it.
void prepare_output_file(const std::string &path)
{
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw std::runtime_error(path + ": cannot create its directory " + dir.string() + " (" +
                             (ec ? ec.message() : "not a directory") + ")");
}

std::string default_output(const std::string &dump, const std::string &extension)
{
  std::string base = dump;
  if (base.size() > 3 && base.compare(base.size() - 3, 3, ".gz") == 0) base.erase(base.size() - 3);
  return base + extension;
}

} // namespace

int command_snapshot(const std::vector<std::string> &argv)
{
  cli::Spec spec;
  spec.valued = frame_valued;
  spec.valued.insert(spec.valued.end(), {"step", "time"});
  spec.repeated = {"param"};
  const cli::Args a(argv, spec);
  if (a.positional().empty()) throw cli::UsageError("snapshot needs a DUMP file");
  if (a.value("step") && a.value("time")) throw cli::UsageError("give --step or --time, not both");
  SnapshotChoice choice;
  if (auto v = a.count("step")) choice.timestep = static_cast<long>(*v);
  if (auto v = a.number("time")) choice.time = *v;
  choice.timestep_size = timestep_size_from(a);
  choice.floor_type = floor_type_from(a);
  const PileFrameOptions frame = frame_options_from(a);
  const auto [width, height] = size_from(a, {1600, 600});
  PileFrameLabel label = label_from(a, a.positional().front());
  const std::string out = a.value("out").value_or(default_output(a.positional().front(), ".png"));

  const ChosenSnapshot chosen = choose_snapshot(a.positional(), choice);
  for (const auto &w : chosen.warnings)
    std::fprintf(stderr, "sandpile-analyze: warning: %s\n", w.c_str());
  prepare_output_file(out);
  label.time = chosen.time;
  label.timestep = chosen.snapshot.timestep;
  const PileFrameDiscs d = classify_discs(chosen.snapshot.discs);
  PlotJob job;
  job.output_png = out;
  job.width = width;
  job.height = height;
  add_pile_plot(job, chosen.snapshot.discs, d, label, frame);
  render_plot(job);
  std::printf("snapshot %zu of %s: timestep %ld, t = %g; %zu floor, %zu pile, %zu in flight "
              "discs",
              chosen.index + 1, chosen.path.c_str(), chosen.snapshot.timestep, chosen.time,
              d.floor.size(), d.pile.size(), d.in_flight.size());
  if (d.top) std::printf("; top at x = %g, y = %g", d.x_top, d.y_top);
  std::printf("\nwrote %s (%dx%d)\n", out.c_str(), width, height);
  return 0;
}

int command_movie(const std::vector<std::string> &argv)
{
  cli::Spec spec;
  spec.valued = frame_valued;
  spec.valued.insert(spec.valued.end(), {"every", "fps", "energy", "median-width"});
  spec.flags = {"progress"};
  spec.repeated = {"param"};
  const cli::Args a(argv, spec);
  if (a.positional().empty()) throw cli::UsageError("movie needs at least one DUMP file");
  MovieOptions o;
  o.frame = frame_options_from(a);
  o.timestep_size = timestep_size_from(a);
  o.floor_type = floor_type_from(a);
  if (auto v = a.count("every")) {
    if (*v == 0) throw cli::UsageError("--every must be >= 1");
    o.every = *v;
  }
  if (auto v = a.number("fps")) {
    if (!(*v > 0 && *v <= 240)) throw cli::UsageError("--fps must be in (0, 240]");
    o.fps = *v;
  }
  std::tie(o.width, o.height) = size_from(a, {1600, 800});
  if (o.width % 2 || o.height % 2)
    throw cli::UsageError("--size: width and height must be even for the movie's yuv420p");
  if (auto v = a.value("energy")) o.energy_path = *v;
  if (auto v = a.number("median-width")) {
    if (!(*v >= 0)) throw cli::UsageError("--median-width must be >= 0");
    o.median_width = *v;
  }
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  o.progress = a.flag("progress") || terminal;
  o.progress_on_terminal = terminal;
  o.label = label_from(a, a.positional().front());
  const std::string out = a.value("out").value_or(default_output(a.positional().front(), ".mp4"));
  prepare_output_file(out);
  const MovieSummary m = make_pile_movie(a.positional(), out, o);
  std::printf("%zu snapshots (t = %g to %g), %zu frames at %g fps = %.1f s\nwrote %s (%dx%d, "
              "%.1f MB)\n",
              m.snapshots, m.first_time, m.last_time, m.frames, o.fps,
              static_cast<double>(m.frames) / o.fps, out.c_str(), o.width, o.height,
              static_cast<double>(m.bytes) / 1e6);
  return 0;
}

std::string final_names(std::string message)
{
  for (const auto &[stage, dir] : staging_folders())
    for (auto at = message.find(stage); at != std::string::npos;
         at = message.find(stage, at + dir.size()))
      message.replace(at, stage.size(), dir);
  return message;
}

} // namespace sandpile
