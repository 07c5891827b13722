// The full analysis of one run: loading, spectra, fits, switching, avalanches, P(K = -1 | x_top).
#include "run/run_analysis.hpp"

#include <sandpile/number.hpp>

#include "run/sampling.hpp"
#include "switching/binary_series.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <sandpile/series_schema.hpp>

namespace sandpile {

AvalancheOptions default_avalanche_options()
{
  AvalancheOptions o;
  o.threshold = 0.05;
  o.end_fraction = 0.5;
  o.merge_gap = 1.0;
  return o;
}

OutflowOptions default_outflow_options()
{
  OutflowOptions o;
  o.merge_gap = 0;
  o.gap_scan = {0, 2, 3, 5, 10, 20, 50};
  return o;
}

AvalancheStatistics analyze_avalanches(const Series &energy, const AnalysisOptions &options)
{
  const auto &kl = read_column(energy, EnergyColumn::K_l);
  const auto &kr = read_column(energy, EnergyColumn::K_r);
  std::vector<double> e(kl.size());
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = kl[i] + kr[i];
  // the jackknife's blocks: the run's segments, as the spectra cut it
  AvalancheOptions o = options.avalanche;
  if (o.blocks == 0) {
    const std::size_t n = samples_per_segment_for(column_name(EnergyColumn::K_l), options);
    o.blocks = n > 0 ? e.size() / n : options.spectrum.segments;
  }
  AvalancheStatistics a = detect_avalanches(read_column(energy, EnergyColumn::time), e, o,
                                            energy.source + " (K_l + K_r)");
  measure_both_slopes(a, read_column(energy, EnergyColumn::time), kl, kr);
  if (const auto T = feed_interval_of(options.feed_interval, energy, Series{}, energy.source)) {
    const auto &t = read_column(energy, EnergyColumn::time);
    std::vector<double> starts;
    for (const auto &event : a.events) starts.push_back(event.start);
    a.start_phase = feed_phase(starts, *T, t.size() > 1 ? 0.5 * (t[1] - t[0]) : 0.0);
  }
  return a;
}

std::optional<OutflowAvalancheStatistics> analyze_outflow(const Series &top,
                                                          std::optional<double> feed_interval,
                                                          const AnalysisOptions &options)
{
  const std::string column = column_name(TopColumn::n_removed);
  if (!top.has(column)) return std::nullopt;
  OutflowOptions o = options.outflow;
  if (o.blocks == 0) {
    const std::size_t n = options.spectrum.samples_per_segment;
    o.blocks = n > 0 ? top.rows() / n : options.spectrum.segments;
  }
  return detect_outflow_avalanches(read_column(top, TopColumn::time), top.column(column),
                                   feed_interval, o, top.source);
}

const SpectrumResult *RunResults::find(const std::string &name) const
{
  for (const auto &s : spectra)
    if (s.name == name) return &s;
  return nullptr;
}

std::string series_path_for(const std::string &prefix, const std::string &kind)
{
  std::vector<std::string> found;
  for (const char *ext : {".txt", ".h5", ".hdf5"}) {
    const std::string p = prefix + "." + kind + ext;
    if (std::ifstream(p).good()) found.push_back(p);
  }
  if (found.empty())
    throw SeriesError(prefix + "." + kind + ".txt: does not exist (nor ." + kind + ".h5 / ." +
                      kind + ".hdf5)");
  // The engine writes one run's series in each format it is asked for, with the same
  // parameters: a file of the other format whose parameters differ is of another run (a stale
  // .txt beside a newer .h5), and which one is meant is not known.
  if (found.size() > 1) {
    const Series first = read_series(found.front());
    for (std::size_t k = 1; k < found.size(); ++k) {
      const Series other = read_series(found[k]);
      auto a = first.parameters, b = other.parameters;
      std::sort(a.begin(), a.end());
      std::sort(b.begin(), b.end());
      if (a != b) {
        std::string differ;
        for (const auto &[key, value] : a) {
          const auto v = other.parameter(key);
          if (!v || *v != value) {
            differ = key + ": '" + value + "' against " + (v ? "'" + *v + "'" : "none");
            break;
          }
        }
        if (differ.empty()) differ = "the second has parameters the first has not";
        throw SeriesError(found.front() + " and " + found[k] +
                          " are the series of different runs (" + differ +
                          "): which one to analyse is not known; give --top and --energy, or "
                          "remove the stale one");
      }
    }
  }
  return found.front();
}

void check_same_run(const Series &top, const Series &energy)
{
  // the parameters that say which run a series is of; a series without one says nothing
  for (const char *key : {"engine", "engine_commit", "T", "H", "seed", "dt", "contact_law",
                          "variant", "mode", "start", "pile", "end_time", "source", "dump_files"}) {
    const auto a = top.parameter(key), b = energy.parameter(key);
    if (a && b && *a != *b)
      throw SeriesError(top.source + " and " + energy.source +
                        " are not the two series of one run: " + key + " is '" + *a +
                        "' in the first, '" + *b + "' in the second");
  }
}

namespace {

std::optional<double> pick(std::optional<double> given, const Series &a, const Series &b,
                           const std::string &key)
{
  if (given) return given;
  if (a.rows() > 0)
    if (auto v = numeric_parameter(a, key)) return v;
  if (b.rows() > 0)
    if (auto v = numeric_parameter(b, key)) return v;
  return std::nullopt;
}

} // namespace

CheckedSeries load_checked_series(const std::string &path, const std::vector<std::string> &columns,
                                  double skip)
{
  return check_series(read_series(path), columns, skip);
}

CheckedSeries check_series(Series s, const std::vector<std::string> &columns, double skip)
{
  CheckedSeries c;
  c.series = std::move(s);
  read_column(c.series, TopColumn::time);
  for (const auto &name : columns) c.series.column(name);
  c.dt = uniform_sample_interval(c.series);
  c.skipped = skip_leading_time(c.series, skip);
  if (c.skipped > 0) c.dt = sample_interval(c.series);
  return c;
}

std::optional<double> feed_interval_of(std::optional<double> given, const Series &a,
                                       const Series &b, const std::string &what)
{
  const auto T = pick(given, a, b, "T");
  if (T && !(*T > 0))
    throw SeriesError(what + ": feed interval T must be > 0, got " + format_number(*T));
  return T;
}

RunInput run_input_of(std::optional<CheckedSeries> top, std::optional<CheckedSeries> energy,
                      const AnalysisOptions &options, const std::string &name)
{
  RunInput in;
  if (top) {
    in.top = std::move(top->series);
    in.top_dt = top->dt;
    in.top_skipped = top->skipped;
  }
  if (energy) {
    in.energy = std::move(energy->series);
    in.energy_dt = energy->dt;
    in.energy_skipped = energy->skipped;
  }
  if (top && energy) check_same_run(in.top, in.energy);
  in.feed_interval = feed_interval_of(options.feed_interval, in.top, in.energy, name);
  in.drop_height = pick(options.drop_height, in.top, in.energy, "H");
  return in;
}

RunInput load_run(const std::string &top_path, const std::string &energy_path,
                  const AnalysisOptions &options)
{
  std::optional<CheckedSeries> top, energy;
  if (!top_path.empty()) top = load_checked_series(top_path, {options.x_column}, options.skip);
  if (!energy_path.empty()) {
    Series e = read_series(energy_path);
    const auto columns = energy_columns_of(e); // K_l and K_r, or K(t) alone
    energy = check_series(std::move(e), columns, options.skip);
  }
  // A series a stopped run left (.partial, "# incomplete: stopped by ...") is analysed as what
  // it is, and said to be so.
  for (const auto *c : {&top, &energy})
    if (*c)
      if (const auto why = (*c)->series.parameter("incomplete"))
        std::fprintf(stderr,
                     "sandpile-analyze: warning: %s is marked incomplete (%s): the analysis "
                     "covers the part written\n",
                     (*c)->series.source.c_str(), why->c_str());
  return run_input_of(std::move(top), std::move(energy), options,
                      top_path.empty() ? energy_path : top_path);
}

SeriesSpectrum analyze_series_spectrum(const CheckedSeries &series, const std::string &file,
                                       bool lorentzian, const AnalysisOptions &options)
{
  const std::string &column = options.x_column;
  SeriesSpectrum out;
  out.feed_interval = feed_interval_of(options.feed_interval, series.series, Series{}, file);
  SpectrumRequest request{column, file + " column " + column, series.dt,
                          samples_per_segment_for(column, options), out.feed_interval};
  request.lorentzian = lorentzian;
  out.spectrum = analyze_spectrum(series.series.column(column), request, options);
  return out;
}

SpectrumResult analyze_spectrum(const std::vector<double> &x, const SpectrumRequest &request,
                                const AnalysisOptions &options)
{
  const std::string &what = request.what;
  SpectrumResult r;
  r.name = request.name;
  SpectrumOptions so = options.spectrum;
  so.samples_per_segment = request.samples_per_segment;
  r.spectrum = power_spectrum(x, request.dt, so, what);
  SpectrumFitOptions fo;
  fo.f_min = options.f_min;
  fo.f_max = options.f_max;
  fo.feed_interval = request.feed_interval.value_or(0.0);
  try {
    r.fit = fit_spectrum(r.spectrum, fo, what);
  } catch (const std::invalid_argument &) {
    // A binary K(t) that never switches has no power at f > 0: its alpha is undefined (NaN,
    // null in the summary) rather than a failed analysis.
    if (request.fit_required) throw;
    default_fit_range(r.spectrum, fo, r.fit.f_min, r.fit.f_max);
    r.fit.alpha = r.fit.alpha_stderr = r.fit.alpha_segment_sd = r.fit.intercept = std::nan("");
    r.fit.segment_alpha.assign(r.spectrum.segments, std::nan(""));
    return r;
  }
  // the parts of the range actually fitted, each fitted apart on the raw frequencies
  const auto part = [&](double lo, double hi) -> std::optional<SpectrumFit> {
    if (!(hi > lo)) return std::nullopt;
    SpectrumFitOptions po = fo;
    po.f_min = lo;
    po.f_max = hi;
    try {
      return fit_spectrum(r.spectrum, po, what);
    } catch (const std::invalid_argument &) {
      return std::nullopt; // fewer than 3 frequencies in the part
    }
  };
  const double lo = std::max(r.fit.f_min, std::min(r.fit.f_max, options.long_times_f_max));
  const double hi = std::min(r.fit.f_max, std::max(lo, options.short_times_f_min));
  r.long_times_fit = part(r.fit.f_min, lo);
  r.middle_times_fit = part(lo, hi);
  r.short_times_fit = part(hi, r.fit.f_max);
  if (options.log_bins_per_decade > 0) {
    fo.log_bins_per_decade = options.log_bins_per_decade;
    try {
      r.log_binned_fit = fit_spectrum(r.spectrum, fo, what + " (log-binned)");
    } catch (const std::invalid_argument &) {
      // Too few bins in a narrow range: the raw fit stands alone, the summary says so.
    }
  }
  if (request.lorentzian) {
    r.lorentzian = fit_lorentzian(r.spectrum, options.lorentz_f_min, options.lorentz_f_max, what);
    // where the paper's range holds the Lorentzian's corner: the power law above it alone
    if (!r.lorentzian->corner_at_range_edge)
      r.above_corner_fit = part(std::max(r.fit.f_min, r.lorentzian->corner_frequency), r.fit.f_max);
  }
  // the paper's range stretched up to the feed frequency 1/T, the feed's own line at 1/T left
  // out (the hold between landings, sinc^2(pi f T), bends S(f) between 1/(2T) and 1/T)
  if (request.feed_interval && !(options.f_max > 0)) {
    const double to = std::min((1 - 1e-9) / *request.feed_interval, r.spectrum.frequency.back());
    if (to > r.fit.f_max) r.to_feed_frequency_fit = part(r.fit.f_min, to);
  }
  return r;
}

bool has_energies(const Series &energy)
{
  return energy_columns_of(energy).size() == 2;
}

std::vector<std::int8_t> switching_series_of(const Series &energy)
{
  if (has_energies(energy))
    return binarize(read_column(energy, EnergyColumn::K_l), read_column(energy, EnergyColumn::K_r));
  const auto &column = energy.column(switching_column_name());
  std::vector<std::int8_t> K(column.size());
  for (std::size_t i = 0; i < K.size(); ++i) {
    if (!(column[i] == 1.0 || column[i] == -1.0))
      throw SeriesError((energy.source.empty() ? std::string("series") : energy.source) +
                        ": column K row " + std::to_string(i) + " is " + format_number(column[i]) +
                        ", not a K(t) of +1 or -1");
    K[i] = column[i] > 0 ? 1 : -1;
  }
  return K;
}

SwitchingResult analyze_switching(const Series &energy, double dt, const AnalysisOptions &options)
{
  SwitchingResult r;
  r.time = read_column(energy, EnergyColumn::time);
  r.K = switching_series_of(energy);
  r.median_width = options.median_width;
  r.median_width_samples = median_width_samples(options.median_width, dt);
  r.K_filtered = median_filter_binary(r.K, r.median_width_samples);
  r.waiting_times = waiting_times(r.K_filtered, dt);
  r.waiting_times_raw = waiting_times(r.K, dt);
  long minus = 0;
  for (auto k : r.K) minus += k < 0;
  r.fraction_K_minus = static_cast<double>(minus) / static_cast<double>(r.K.size());
  // Intervals shorter than the filter width are mostly the filter's flicker while the window
  // majority crosses over at a switching; by default D_lsq is fitted above the width.
  const double tau_fit_min =
      options.d_lsq_tau_min >= 0 ? options.d_lsq_tau_min : options.median_width;
  r.d_lsq_tau_min = tau_fit_min;
  if (r.waiting_times.empty()) {
    // Fewer than 2 switchings of the filtered K: no waiting-time statistics (D_lsq, D_mle are
    // reported as null); the spectra are still computed.
    r.density.D_lsq = r.density.D_lsq_stderr = std::nan("");
    return r;
  }
  r.density = waiting_time_density(r.waiting_times, options.density_bins_per_decade, tau_fit_min);
  try {
    r.mle = fit_power_law_mle(r.waiting_times, options.mle);
  } catch (const std::invalid_argument &) {
    // Too few waiting times for the MLE: reported as absent (null in the JSON summary), and so
    // are its goodness of fit and the likelihood ratios.
    return r;
  }
  if (options.mle_bootstrap.sets > 0)
    r.mle_bootstrap =
        power_law_ks_bootstrap(r.waiting_times, *r.mle, options.mle, options.mle_bootstrap);
  r.likelihood_ratios = power_law_likelihood_ratios(r.waiting_times, *r.mle);
  return r;
}

std::size_t samples_per_segment_for(const std::string &column, const AnalysisOptions &options)
{
  const bool energy =
      column == column_name(EnergyColumn::K_l) || column == column_name(EnergyColumn::K_r);
  return energy && options.energy_samples_per_segment > 0 ? options.energy_samples_per_segment
                                                          : options.spectrum.samples_per_segment;
}

RunResults analyze_run(const RunInput &in, const AnalysisOptions &options)
{
  RunResults out;
  out.feed_interval = in.feed_interval;
  out.drop_height = in.drop_height;
  out.parameters = in.top.rows() > 0 ? in.top.parameters : in.energy.parameters;
  if (in.top.rows() > 0) {
    // with the Lorentzian fit: the paper conjectures S(f) of x_top Lorentzian-like at large T
    SpectrumRequest x{options.x_column, in.top.source, in.top_dt,
                      options.spectrum.samples_per_segment, in.feed_interval};
    x.lorentzian = true;
    out.spectra.push_back(analyze_spectrum(in.top.column(options.x_column), x, options));
    out.outflow = analyze_outflow(in.top, in.feed_interval, options);
  }
  if (in.energy.rows() > 0) {
    const std::size_t n = options.energy_samples_per_segment;
    // K(t) alone (a switching archive): no spectra of K_l and K_r, no avalanches
    const bool energies = has_energies(in.energy);
    for (const char *name : {column_name(EnergyColumn::K_l), column_name(EnergyColumn::K_r)}) {
      if (!energies) break;
      SpectrumRequest request{name, in.energy.source + " column " + name, in.energy_dt, n,
                              in.feed_interval};
      request.lorentzian = true;
      out.spectra.push_back(analyze_spectrum(in.energy.column(name), request, options));
    }
    out.switching = analyze_switching(in.energy, in.energy_dt, options);
    SpectrumRequest K{"K", in.energy.source + " K(t)", in.energy_dt, n, in.feed_interval};
    K.fit_required = false;
    out.spectra.push_back(analyze_spectrum(to_double(out.switching->K), K, options));
    SpectrumRequest K_filtered = K;
    K_filtered.name = "K_filtered";
    K_filtered.what = in.energy.source + " filtered K(t)";
    out.spectra.push_back(
        analyze_spectrum(to_double(out.switching->K_filtered), K_filtered, options));
    if (energies) out.avalanches = analyze_avalanches(in.energy, options);
    if (in.top.rows() > 0)
      out.conditional = probability_K_minus_given_x_top(
          read_column(in.top, TopColumn::time), in.top.column(options.x_column),
          out.switching->time, out.switching->K, options.x_top_bins);
  }
  return out;
}

} // namespace sandpile
