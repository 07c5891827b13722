// The declarations of analysis_options.hpp and the --help listing made from them.
#include "run/analysis_options.hpp"

#include <sandpile/number.hpp>

#include <charconv>
#include <cmath>

namespace sandpile {

namespace {

double number(const char *name, const std::string &text)
{
  double x = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), x);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size() ||
      !std::isfinite(x))
    throw OptionError(std::string("option --") + name + ": '" + text + "' is not a number");
  return x;
}

// An end of a fit range: a frequency > 0 (leaving the option out chooses the default range;
// 0 or below is refused, not read as "the default").
double frequency(const char *name, const std::string &text)
{
  const double f = number(name, text);
  if (!(f > 0))
    throw OptionError(std::string("--") + name + " must be > 0 (a frequency; leave it out for " +
                      "the default), got " + text);
  return f;
}

std::size_t count(const char *name, const std::string &text)
{
  unsigned long long x = 0;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), x);
  if (text.empty() || res.ec != std::errc() || res.ptr != text.data() + text.size())
    throw OptionError(std::string("option --") + name + ": '" + text +
                      "' is not a non-negative integer");
  return static_cast<std::size_t>(x);
}

std::string shown(double v)
{
  return format_number(v);
}
std::string shown(std::size_t v)
{
  return std::to_string(v);
}

// The declarations. A default shown as text (not read from AnalysisOptions{}) is a rule, not
// a value: "rows / M", "5/T_s".
const std::vector<OptionGroup> &groups()
{
  static const std::vector<OptionGroup> all = {
      {"Input:",
       {{"skip", "TIME",
         "drop the samples with time < (first time + TIME) of every\nseries read, before "
         "segmenting: for series recorded without\ndiscarding the transient",
         [](const AnalysisOptions &o) { return shown(o.skip); },
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("skip", t);
           if (!(v >= 0)) throw OptionError("--skip must be >= 0 (time units to drop), got " + t);
           o.skip = v;
         }}}},
      {"Spectrum options (S(f) of SPEC section 4, eqs. Sm and S of the paper):",
       {{"segments", "M", "number of segments M",
         [](const AnalysisOptions &o) { return shown(o.spectrum.segments); },
         [](AnalysisOptions &o, const std::string &t) {
           const std::size_t v = count("segments", t);
           if (v == 0) throw OptionError("--segments must be >= 1");
           o.spectrum.segments = v;
         }},
        {"segment-samples", "N", "samples per segment N of x_top",
         [](const AnalysisOptions &) { return std::string("rows / M"); },
         [](AnalysisOptions &o, const std::string &t) {
           o.spectrum.samples_per_segment = count("segment-samples", t);
         }},
        {"energy-segment-samples", "N", "samples per segment of K_l, K_r, K",
         [](const AnalysisOptions &) { return std::string("rows / M"); },
         [](AnalysisOptions &o, const std::string &t) {
           o.energy_samples_per_segment = count("energy-segment-samples", t);
         }},
        {"hann", nullptr, "apply a Hann window (S rescaled by 1/mean(w^2))",
         [](const AnalysisOptions &o) {
           return std::string(o.spectrum.hann_window ? "on" : "off");
         },
         [](AnalysisOptions &o, const std::string &) { o.spectrum.hann_window = true; }},
        {"remove-mean", nullptr, "subtract each segment's mean",
         [](const AnalysisOptions &o) {
           return std::string(o.spectrum.remove_mean ? "on" : "off");
         },
         [](AnalysisOptions &o, const std::string &) { o.spectrum.remove_mean = true; }},
        {"T", "VALUE", "feed interval T (else the files' '# T:' parameter)", nullptr,
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("T", t);
           if (!(v > 0)) throw OptionError("--T must be > 0");
           o.feed_interval = v;
         }},
        {"H", "VALUE", "drop height H (else the files' '# H:' parameter)", nullptr,
         [](AnalysisOptions &o, const std::string &t) { o.drop_height = number("H", t); }},
        {"fmin", "F", "low end of the alpha fit range",
         [](const AnalysisOptions &) { return std::string("5/T_s"); },
         [](AnalysisOptions &o, const std::string &t) { o.f_min = frequency("fmin", t); }},
        {"fmax", "F", "high end of the alpha fit range",
         [](const AnalysisOptions &) { return std::string("1/(2T)"); },
         [](AnalysisOptions &o, const std::string &t) { o.f_max = frequency("fmax", t); }},
        {"log-bins", "B", "also fit on B log bins per decade (0 = off)",
         [](const AnalysisOptions &o) { return shown(o.log_bins_per_decade); },
         [](AnalysisOptions &o, const std::string &t) {
           o.log_bins_per_decade = count("log-bins", t);
         }},
        {"long-times-fmax", "F", "alpha also fitted over the long times, up to F",
         [](const AnalysisOptions &o) { return shown(o.long_times_f_max); },
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("long-times-fmax", t);
           if (!(v > 0)) throw OptionError("--long-times-fmax must be > 0");
           o.long_times_f_max = v;
         }},
        {"short-times-fmin", "F", "and over the short times, from F",
         [](const AnalysisOptions &o) { return shown(o.short_times_f_min); },
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("short-times-fmin", t);
           if (!(v > 0)) throw OptionError("--short-times-fmin must be > 0");
           o.short_times_f_min = v;
         }}}},
      {"Switching options:",
       {{"median-width", "W", "median filter width in time units",
         [](const AnalysisOptions &o) { return shown(o.median_width); },
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("median-width", t);
           if (!(v >= 0)) throw OptionError("--median-width must be >= 0");
           o.median_width = v;
         }},
        {"density-bins", "B", "log bins per decade of p(tau')",
         [](const AnalysisOptions &o) { return shown(o.density_bins_per_decade); },
         [](AnalysisOptions &o, const std::string &t) {
           const std::size_t v = count("density-bins", t);
           if (v == 0) throw OptionError("--density-bins must be >= 1");
           o.density_bins_per_decade = v;
         }},
        {"tau-fit-min", "TAU", "least-squares D on bins with tau' >= TAU",
         [](const AnalysisOptions &) { return std::string("median width"); },
         [](AnalysisOptions &o, const std::string &t) {
           o.d_lsq_tau_min = number("tau-fit-min", t);
         }},
        {"tau-min", "TAU", "fix x_min of the MLE instead of the KS scan", nullptr,
         [](AnalysisOptions &o, const std::string &t) {
           o.mle.fixed_x_min = number("tau-min", t);
         }},
        {"mle-min-tail", "N", "smallest tail the KS scan may choose",
         [](const AnalysisOptions &o) { return shown(o.mle.min_tail); },
         [](AnalysisOptions &o, const std::string &t) {
           o.mle.min_tail = count("mle-min-tail", t);
         }},
        {"bootstrap", "N",
         "synthetic sets for the KS p-value of the MLE power law\n(semi-parametric bootstrap, "
         "x_min rescanned per set;\np resolution 1/N, MC error <= 0.5/sqrt(N); 0 = off)",
         [](const AnalysisOptions &o) { return shown(o.mle_bootstrap.sets); },
         [](AnalysisOptions &o, const std::string &t) {
           o.mle_bootstrap.sets = count("bootstrap", t);
         }},
        {"bootstrap-seed", "S", "seed of the bootstrap (same seed, same p-value)",
         [](const AnalysisOptions &o) {
           return std::to_string(static_cast<unsigned long long>(o.mle_bootstrap.seed));
         },
         [](AnalysisOptions &o, const std::string &t) {
           o.mle_bootstrap.seed = count("bootstrap-seed", t);
         }},
        {"x-bins", "B", "bins of x_top for P(K=-1|x_top)",
         [](const AnalysisOptions &o) { return shown(o.x_top_bins); },
         [](AnalysisOptions &o, const std::string &t) {
           const std::size_t v = count("x-bins", t);
           if (v == 0) throw OptionError("--x-bins must be >= 1");
           o.x_top_bins = v;
         }},
        {"lorentz-fmin", "F", "low end of the Lorentzian fit range",
         [](const AnalysisOptions &) { return std::string("first f"); },
         [](AnalysisOptions &o, const std::string &t) {
           o.lorentz_f_min = frequency("lorentz-fmin", t);
         }},
        {"lorentz-fmax", "F", "high end of the Lorentzian fit range",
         [](const AnalysisOptions &) { return std::string("Nyquist"); },
         [](AnalysisOptions &o, const std::string &t) {
           o.lorentz_f_max = frequency("lorentz-fmax", t);
         }}}},
      {"Avalanche options (E = K_l + K_r; docs/analysis.md, \"Avalanches\"):",
       {{"avalanche-threshold", "E", "an avalanche starts when E rises above E",
         [](const AnalysisOptions &o) { return shown(o.avalanche.threshold); },
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("avalanche-threshold", t);
           if (!(v > 0)) throw OptionError("--avalanche-threshold must be > 0 (energy units)");
           o.avalanche.threshold = v;
         }},
        {"avalanche-end-fraction", "F", "and ends when E falls below F x E (hysteresis)",
         [](const AnalysisOptions &o) { return shown(o.avalanche.end_fraction); },
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("avalanche-end-fraction", t);
           if (!(v > 0 && v <= 1)) throw OptionError("--avalanche-end-fraction must be in (0, 1]");
           o.avalanche.end_fraction = v;
         }},
        {"avalanche-merge-gap", "G", "quiet spells shorter than G time units do not end one",
         [](const AnalysisOptions &o) { return shown(o.avalanche.merge_gap); },
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("avalanche-merge-gap", t);
           if (!(v >= 0)) throw OptionError("--avalanche-merge-gap must be >= 0 (time units)");
           o.avalanche.merge_gap = v;
         }}}},
      {"Outflow avalanche options (n_removed of the top series; docs/analysis.md, \"Avalanches "
       "of the outflow\"):",
       {{"outflow-merge-gap", "G", "quiet spells of the outflow shorter than G do not end one",
         [](const AnalysisOptions &o) { return shown(o.outflow.merge_gap); },
         [](AnalysisOptions &o, const std::string &t) {
           const double v = number("outflow-merge-gap", t);
           if (!(v >= 0)) throw OptionError("--outflow-merge-gap must be >= 0 (time units)");
           o.outflow.merge_gap = v;
         }}}},
  };
  return all;
}

} // namespace

const std::vector<OptionGroup> &analysis_option_groups()
{
  return groups();
}

const OptionDecl *find_analysis_option(const std::string &name)
{
  for (const auto &g : groups())
    for (const auto &d : g.options)
      if (name == d.name) return &d;
  return nullptr;
}

void set_analysis_option(AnalysisOptions &o, const std::string &name, const std::string &value)
{
  const OptionDecl *d = find_analysis_option(name);
  if (!d) throw OptionError("unknown option --" + name);
  d->set(o, value);
}

std::string analysis_options_help()
{
  constexpr std::size_t column = 31; // where the help text starts
  const AnalysisOptions defaults;
  std::string out;
  for (const auto &g : groups()) {
    out += std::string(g.title) + "\n";
    for (const auto &d : g.options) {
      std::string head = std::string("  --") + d.name + (d.value ? std::string(" ") + d.value : "");
      head += head.size() + 1 < column ? std::string(column - head.size(), ' ')
                                       : "\n" + std::string(column, ' ');
      std::string help = d.help;
      if (d.shown_default) { // right-aligned at `width` where the last line leaves room
        constexpr std::size_t width = 92;
        const std::string shown = "[" + d.shown_default(defaults) + "]";
        const std::size_t last = column + help.size() - (help.rfind('\n') + 1);
        help +=
            std::string(last + 3 + shown.size() <= width ? width - last - shown.size() : 3, ' ') +
            shown;
      }
      std::string indented;
      for (const char c : help)
        indented += c == '\n' ? "\n" + std::string(column, ' ') : std::string(1, c);
      out += head + indented + "\n";
    }
  }
  return out;
}

} // namespace sandpile
