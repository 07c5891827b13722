// The full analysis of one run (SPEC section 4): spectra and exponents of x_top, K_l, K_r and
// the binarized K, the Lorentzian fits, the switching statistics and P(K = -1 | x_top).
// Pure computation: reading files is load_run(), writing results is in report/ and plot/.
#pragma once

#include "avalanche/avalanches.hpp"
#include "avalanche/outflow.hpp"
#include "fit/lorentzian_fit.hpp"
#include "fit/power_law_bootstrap.hpp"
#include "fit/power_law_mle.hpp"
#include "fit/spectrum_fit.hpp"
#include "fit/tail_likelihood_ratio.hpp"
#include "spectrum/spectrum.hpp"
#include "switching/conditional_probability.hpp"
#include "switching/waiting_time_density.hpp"

#include <sandpile/series.hpp>
#include <sandpile/series_schema.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sandpile {

// The avalanche rule's defaults (docs/analysis.md, "Avalanches"): E_on = 0.05 (energy unit
// m g d of a disc of diameter 1: a disc of diameter 0.9 rolling at 0.3 sqrt(g d); a pile at rest
// sums to about 0.003), E_off = 0.025, quiet spells shorter than 1 time unit (sqrt(d/g)) do not
// end one.
AvalancheOptions default_avalanche_options();

// The outflow rule's defaults (docs/analysis.md, "Avalanches of the outflow"): no merging (the
// primary rule has no parameter), and the sensitivity scan over merge gaps of 0, 2, 3, 5, 10,
// 20 and 50 time units.
OutflowOptions default_outflow_options();

struct AnalysisOptions {
  SpectrumOptions spectrum;                   // segments, samples per segment, window, mean removal
  std::size_t energy_samples_per_segment = 0; // N for K_l, K_r, K (0: rows / M)
  double f_min = 0, f_max = 0;                // alpha fit range (0: 5/T_s and 1/(2T))
  std::size_t log_bins_per_decade = 10;       // the additional log-binned alpha fit (0: none)
  // The fit range cut in three, each part fitted apart with its segment SD (the error rule of
  // alpha): long times f_min..long_times_f_max, middle times long_times_f_max..short_times_f_min,
  // short times short_times_f_min..f_max (time scales above 100 and below 20 time units).
  double long_times_f_max = 0.01, short_times_f_min = 0.05;
  std::optional<double> feed_interval; // T (else the files' parameter T)
  std::optional<double> drop_height;   // H (else the files' parameter H)
  double median_width = 60.0;          // median filter width in time units
  std::size_t density_bins_per_decade = 5;
  double d_lsq_tau_min = -1; // fit D_lsq on bins with tau >= this (< 0: median_width)
  PowerLawMleOptions mle;
  PowerLawBootstrapOptions mle_bootstrap; // KS p-value of the MLE fit (sets = 0: none)
  std::size_t x_top_bins = 20;            // P(K=-1|x_top)
  double lorentz_f_min = 0, lorentz_f_max = 0;
  std::string x_column = column_name(TopColumn::x_top);
  // Avalanches of E = K_l + K_r
  AvalancheOptions avalanche = default_avalanche_options();
  // Avalanches of the outflow (n_removed of the top series)
  OutflowOptions outflow = default_outflow_options();
  double skip = 0; // drop the samples with time < first time + skip of every series read
};

struct SpectrumResult {
  std::string name;
  Spectrum spectrum;
  SpectrumFit fit;
  std::optional<SpectrumFit> log_binned_fit;
  // the fit over the parts of the fit range (AnalysisOptions::long_times_f_max): absent where a
  // part holds fewer than 3 frequencies
  std::optional<SpectrumFit> long_times_fit, middle_times_fit, short_times_fit;
  // the fit from the Lorentzian's corner f_c up to f_max (with a Lorentzian whose corner is
  // inside its search range), and the fit from f_min up to the feed frequency 1/T, its line at
  // 1/T left out (with T and the default f_max)
  std::optional<SpectrumFit> above_corner_fit, to_feed_frequency_fit;
  std::optional<LorentzianFit> lorentzian;
};

struct SwitchingResult {
  double median_width = 0;
  std::size_t median_width_samples = 0;
  double d_lsq_tau_min = 0; // D_lsq fitted on bins with tau' >= this
  std::vector<double> time; // energy-series time
  std::vector<std::int8_t> K, K_filtered;
  std::vector<double> waiting_times, waiting_times_raw; // filtered / unfiltered K
  WaitingTimeDensity density;                           // of the filtered waiting times
  std::optional<PowerLawMle> mle;
  std::optional<PowerLawBootstrap> mle_bootstrap;        // KS p-value of the MLE fit
  std::optional<TailLikelihoodRatios> likelihood_ratios; // power law against alternatives
  double fraction_K_minus = 0;
};

struct RunInput {
  Series top, energy; // either may be empty (rows() == 0) for a partial analysis
  double top_dt = 0, energy_dt = 0;
  std::size_t top_skipped = 0, energy_skipped = 0; // leading samples dropped by options.skip
  std::optional<double> feed_interval, drop_height;
};

struct RunResults {
  std::vector<std::pair<std::string, std::string>> parameters; // of the run
  std::optional<double> feed_interval, drop_height;
  std::vector<SpectrumResult> spectra; // x_top, K_l, K_r, K, K_filtered (those available)
  std::optional<SwitchingResult> switching;
  std::optional<ConditionalProbability> conditional;
  std::optional<AvalancheStatistics> avalanches;     // of K_l + K_r
  std::optional<OutflowAvalancheStatistics> outflow; // of n_removed (a top series with it)
  const SpectrumResult *find(const std::string &name) const;
};

// One series read and checked for an analysis: the time column and `columns` present, the
// sampling uniform (checked on the whole file, so that errors name its lines), then the first
// `skip` time units dropped; dt is the interval of the samples kept. Throws SeriesError.
struct CheckedSeries {
  Series series;
  double dt = 0;
  std::size_t skipped = 0;
};
CheckedSeries load_checked_series(const std::string &path, const std::vector<std::string> &columns,
                                  double skip);
// The same checks on a series already in memory (the Python module's Series objects).
CheckedSeries check_series(Series s, const std::vector<std::string> &columns, double skip);

// The feed interval T of a run: `given` if set, else the series' parameter T (either series);
// throws SeriesError naming `what` if it is not > 0.
std::optional<double> feed_interval_of(std::optional<double> given, const Series &a,
                                       const Series &b, const std::string &what);

// A run's input from its two checked series (load_checked_series, check_series; either may be
// absent): the feed interval and the drop height from the options, else from the series'
// parameters. `name` names the run in messages. Throws SeriesError.
RunInput run_input_of(std::optional<CheckedSeries> top, std::optional<CheckedSeries> energy,
                      const AnalysisOptions &options, const std::string &name);

// Reads and checks `<prefix>.top.txt|.h5` and `<prefix>.energy.txt|.h5` (explicit paths win;
// an empty path skips that series), then drops each series' first options.skip time units.
// Throws SeriesError on any bad input.
RunInput load_run(const std::string &top_path, const std::string &energy_path,
                  const AnalysisOptions &options);
// The series file for a prefix and a kind ("top" / "energy"): .txt, .h5 or .hdf5, whichever
// exists (text first); throws SeriesError if none does, or if two exist whose parameters
// differ (the series of two runs: which one is meant is not known).
std::string series_path_for(const std::string &prefix, const std::string &kind);
// Throws SeriesError naming both files if the two series' parameters that name a run (engine,
// its commit, T, H, seed, dt, ...) differ where both give one: they are not of one run.
void check_same_run(const Series &top, const Series &energy);

// One spectrum to compute and fit (analyze_spectrum): which series it is, how it is sampled and
// what is fitted to it besides the power law.
struct SpectrumRequest {
  std::string name;                    // the column or derived series ("K", "K_filtered")
  std::string what;                    // how error messages name the data (file, column)
  double dt = 0;                       // sampling interval
  std::size_t samples_per_segment = 0; // 0: the whole series split into options' segments
  std::optional<double> feed_interval; // T: the fit range ends below 1/T
  bool lorentzian = false;             // also fit A/(1+(f/f_c)^2) (K_l, K_r)
  // false: a series without power at f > 0 (a K(t) that never switches) gets alpha = NaN
  // instead of an error
  bool fit_required = true;
};

SpectrumResult analyze_spectrum(const std::vector<double> &x, const SpectrumRequest &request,
                                const AnalysisOptions &options);

// The spectrum of one column (options.x_column) of a checked series, as the `spectrum` command
// and the Python module's spectrum() compute it: T from --feed-interval or the series' `# T:`
// (FILE names the series in messages), the column's samples per segment, the Lorentzian fit when
// asked for.
struct SeriesSpectrum {
  std::optional<double> feed_interval;
  SpectrumResult spectrum;
};
SeriesSpectrum analyze_series_spectrum(const CheckedSeries &series, const std::string &file,
                                       bool lorentzian, const AnalysisOptions &options);

// The samples per segment of a column's spectrum: the energy series' (K_l, K_r) take
// --energy-segment-samples when it is given, every other column --segment-samples.
std::size_t samples_per_segment_for(const std::string &column, const AnalysisOptions &options);

// Whether an energy series holds K_l and K_r (else K(t) alone: a switching archive).
bool has_energies(const Series &energy);
// K(t) of an energy series: from K_l and K_r (eq. K), or its column K, each value checked to be
// +1 or -1 (SeriesError naming the file and the row otherwise).
std::vector<std::int8_t> switching_series_of(const Series &energy);

SwitchingResult analyze_switching(const Series &energy, double dt, const AnalysisOptions &options);

// Avalanches of K_l + K_r of an energy series (columns time, K_l, K_r); with the feed phase of
// their starts when T is known (the options' or the series' parameter T).
AvalancheStatistics analyze_avalanches(const Series &energy, const AnalysisOptions &options);

// Avalanches of the outflow of a top series with the column n_removed (nullopt without it), with
// the jackknife's blocks the run's segments and the feed phase of the starts when T is given.
std::optional<OutflowAvalancheStatistics> analyze_outflow(const Series &top,
                                                          std::optional<double> feed_interval,
                                                          const AnalysisOptions &options);

RunResults analyze_run(const RunInput &in, const AnalysisOptions &options);

} // namespace sandpile
