// The declarations of result_fields.hpp, summary.json's rendering of them and the
// documentation's tables made from them.
#include "report/result_fields.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace sandpile {

const char *kind_name(FieldKind k)
{
  switch (k) {
  case FieldKind::scalar:
    return "scalar";
  case FieldKind::array:
    return "array";
  case FieldKind::part:
    return "part";
  case FieldKind::rows:
    return "rows";
  case FieldKind::list:
    return "list";
  }
  return "?";
}

namespace field {

FieldValue finite(double v)
{
  return value(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
}

FieldValue finite(const std::optional<double> &v)
{
  return v ? finite(*v) : value(nullptr);
}

FieldValue value(nlohmann::json v)
{
  FieldValue out;
  out.scalar = std::move(v);
  return out;
}

FieldValue array(std::vector<double> &&made)
{
  FieldValue out;
  out.array = std::move(made);
  return out;
}

} // namespace field

namespace {

using namespace field;

// Units: t.u. is the time unit sqrt(d/g) (d the diameter of a disc of diameter 1, g gravity),
// f is in 1/t.u.; [x] is the unit of the series a spectrum is of (x_top in d, K_l in m g d).
constexpr std::string_view none = "";
constexpr std::string_view time_unit = "t.u.";
constexpr std::string_view frequency_unit = "1/t.u.";
constexpr std::string_view power_unit = "[x]^2 t.u.";

// --- spectra ---------------------------------------------------------------------------------

// A fit over a part of the range (long_times, ..., to_feed_frequency).
const FieldTable<SpectrumFit> &fit_part_fields()
{
  static const FieldTable<SpectrumFit> t = {
      {{"alpha", FieldKind::scalar, none, "fitted exponent of S ~ f^alpha"},
       [](const SpectrumFit &f, const FieldContext &) { return finite(f.alpha); }},
      {{"alpha_stderr", FieldKind::scalar, none, "least-squares standard error of alpha"},
       [](const SpectrumFit &f, const FieldContext &) { return finite(f.alpha_stderr); }},
      {{"alpha_segment_sd", FieldKind::scalar, none, "SD of alpha over the single-segment spectra"},
       [](const SpectrumFit &f, const FieldContext &) { return finite(f.alpha_segment_sd); }},
      {{"segments_fitted", FieldKind::scalar, none, "segments with a finite single-segment alpha"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.segments_fitted); }},
      {{"fit_fmin", FieldKind::scalar, frequency_unit, "low end of the fit range"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.f_min); }},
      {{"fit_fmax", FieldKind::scalar, frequency_unit, "high end of the fit range"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.f_max); }},
      {{"n_fit_points", FieldKind::scalar, none, "frequencies in the fit"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.points); }},
      {{"segment_alpha", FieldKind::array, none,
        "alpha of each single-segment spectrum (NaN: "
        "no fit)"},
       [](const SpectrumFit &f, const FieldContext &) { return array(f.segment_alpha); }},
      {{"fit_frequency", FieldKind::array, frequency_unit, "the frequencies fitted"},
       [](const SpectrumFit &f, const FieldContext &) { return array(f.fit_frequency); }},
      {{"fit_power", FieldKind::array, power_unit, "S at the frequencies fitted"},
       [](const SpectrumFit &f, const FieldContext &) { return array(f.fit_power); }},
  };
  return t;
}

const FieldTable<SpectrumFit> &log_binned_fields()
{
  static const FieldTable<SpectrumFit> t = {
      {{"alpha", FieldKind::scalar, none, "exponent fitted to the log-bin means"},
       [](const SpectrumFit &f, const FieldContext &) { return finite(f.alpha); }},
      {{"alpha_stderr", FieldKind::scalar, none, "least-squares standard error of alpha"},
       [](const SpectrumFit &f, const FieldContext &) { return finite(f.alpha_stderr); }},
      {{"alpha_segment_sd", FieldKind::scalar, none, "SD of alpha over the single-segment spectra"},
       [](const SpectrumFit &f, const FieldContext &) { return finite(f.alpha_segment_sd); }},
      {{"n_fit_points", FieldKind::scalar, none, "bins in the fit"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.points); }},
      {{"bins_per_decade", FieldKind::scalar, none, "B of --log-bins"},
       [](const SpectrumFit &, const FieldContext &c) {
         return value(c.options.log_bins_per_decade);
       }},
      {{"fit_frequency", FieldKind::array, frequency_unit, "the bins' geometric mean f"},
       [](const SpectrumFit &f, const FieldContext &) { return array(f.fit_frequency); }},
      {{"fit_power", FieldKind::array, power_unit, "the bins' mean S"},
       [](const SpectrumFit &f, const FieldContext &) { return array(f.fit_power); }},
  };
  return t;
}

const FieldTable<LorentzianFit> &lorentzian_fields()
{
  static const FieldTable<LorentzianFit> t = {
      {{"A", FieldKind::scalar, power_unit, "amplitude of A/(1+(f/f_c)^2)"},
       [](const LorentzianFit &l, const FieldContext &) { return value(l.amplitude); }},
      {{"f_c", FieldKind::scalar, frequency_unit, "corner frequency"},
       [](const LorentzianFit &l, const FieldContext &) { return value(l.corner_frequency); }},
      {{"log_residual_rms", FieldKind::scalar, none, "rms of log10 S - log10 model"},
       [](const LorentzianFit &l, const FieldContext &) { return value(l.log_residual_rms); }},
      {{"fit_fmin", FieldKind::scalar, frequency_unit, "low end of the fit range"},
       [](const LorentzianFit &l, const FieldContext &) { return value(l.f_min); }},
      {{"fit_fmax", FieldKind::scalar, frequency_unit, "high end of the fit range"},
       [](const LorentzianFit &l, const FieldContext &) { return value(l.f_max); }},
      {{"n_fit_points", FieldKind::scalar, none, "log bins fitted"},
       [](const LorentzianFit &l, const FieldContext &) { return value(l.points); }},
      {{"f_c_at_search_edge", FieldKind::scalar, none,
        "true if f_c ended at the edge of its search (no corner in range)"},
       [](const LorentzianFit &l, const FieldContext &) { return value(l.corner_at_range_edge); }},
  };
  return t;
}

template <const FieldTable<SpectrumFit> &(*T)()> const std::vector<FieldInfo> &fit_infos()
{
  static const std::vector<FieldInfo> v = infos_of(T());
  return v;
}

const std::vector<FieldInfo> &lorentzian_infos()
{
  static const std::vector<FieldInfo> v = infos_of(lorentzian_fields());
  return v;
}

constexpr auto fit_part_infos = &fit_infos<&fit_part_fields>;
constexpr auto log_binned_infos = &fit_infos<&log_binned_fields>;

FieldValue fit_part(const std::optional<SpectrumFit> &f, const FieldContext &c)
{
  return part(fit_part_fields(), f, c);
}

} // namespace

const FieldTable<SpectrumResult> &spectrum_fields()
{
  static const FieldTable<SpectrumResult> t = {
      {{"alpha", FieldKind::scalar, none, "fitted exponent of S ~ f^alpha"},
       [](const SpectrumResult &r, const FieldContext &) { return finite(r.fit.alpha); }},
      {{"alpha_stderr", FieldKind::scalar, none, "least-squares standard error of alpha"},
       [](const SpectrumResult &r, const FieldContext &) { return finite(r.fit.alpha_stderr); }},
      {{"alpha_segment_sd", FieldKind::scalar, none, "SD of alpha over the single-segment spectra"},
       [](const SpectrumResult &r, const FieldContext &) {
         return finite(r.fit.alpha_segment_sd);
       }},
      {{"segments_fitted", FieldKind::scalar, none, "segments with a finite single-segment alpha"},
       [](const SpectrumResult &r, const FieldContext &) { return value(r.fit.segments_fitted); }},
      {{"fit_fmin", FieldKind::scalar, frequency_unit, "low end of the fit range (f_min)"},
       [](const SpectrumResult &r, const FieldContext &) { return value(r.fit.f_min); }},
      {{"fit_fmax", FieldKind::scalar, frequency_unit, "high end of the fit range (f_max)"},
       [](const SpectrumResult &r, const FieldContext &) { return value(r.fit.f_max); }},
      {{"n_fit_points", FieldKind::scalar, none, "frequencies in the fit"},
       [](const SpectrumResult &r, const FieldContext &) { return value(r.fit.points); }},
      {{"segments", FieldKind::scalar, none, "M"},
       [](const SpectrumResult &r, const FieldContext &) { return value(r.spectrum.segments); }},
      {{"samples_per_segment", FieldKind::scalar, none, "N"},
       [](const SpectrumResult &r, const FieldContext &) {
         return value(r.spectrum.samples_per_segment);
       }},
      {{"segment_length", FieldKind::scalar, time_unit, "T_s = N dt"},
       [](const SpectrumResult &r, const FieldContext &) {
         return value(r.spectrum.segment_length);
       }},
      {{"sample_interval", FieldKind::scalar, time_unit, "dt"},
       [](const SpectrumResult &r, const FieldContext &) {
         return value(r.spectrum.sample_interval);
       }},
      {{"samples_used", FieldKind::scalar, none, "M N"},
       [](const SpectrumResult &r, const FieldContext &) {
         return value(r.spectrum.samples_used);
       }},
      {{"hann_window", FieldKind::scalar, none, "--hann used (a flag)"},
       [](const SpectrumResult &, const FieldContext &c) {
         return value(c.options.spectrum.hann_window);
       }},
      {{"remove_mean", FieldKind::scalar, none, "--remove-mean used (a flag)"},
       [](const SpectrumResult &, const FieldContext &c) {
         return value(c.options.spectrum.remove_mean);
       }},
      {{"frequency", FieldKind::array, frequency_unit, "f_j = j/T_s, j = 0 .. N/2"},
       [](const SpectrumResult &r, const FieldContext &) { return array(r.spectrum.frequency); }},
      {{"power", FieldKind::array, power_unit, "S(f_j), the mean of the segments' S_m"},
       [](const SpectrumResult &r, const FieldContext &) { return array(r.spectrum.power); }},
      {{"segment_power", FieldKind::array, power_unit, "S_m(f_j) of each segment (M x (N/2+1))"},
       [](const SpectrumResult &r, const FieldContext &) {
         return array(r.spectrum.segment_power);
       }},
      {{"segment_alpha", FieldKind::array, none,
        "alpha of each single-segment spectrum (NaN: "
        "no fit)"},
       [](const SpectrumResult &r, const FieldContext &) { return array(r.fit.segment_alpha); }},
      {{"fit_frequency", FieldKind::array, frequency_unit, "the frequencies fitted"},
       [](const SpectrumResult &r, const FieldContext &) { return array(r.fit.fit_frequency); }},
      {{"fit_power", FieldKind::array, power_unit, "S at the frequencies fitted"},
       [](const SpectrumResult &r, const FieldContext &) { return array(r.fit.fit_power); }},
      {{"long_times", FieldKind::part, none,
        "alpha over f_min..--long-times-fmax (null: fewer than 3 frequencies)", fit_part_infos},
       [](const SpectrumResult &r, const FieldContext &c) {
         return fit_part(r.long_times_fit, c);
       }},
      {{"middle_times", FieldKind::part, none, "alpha over --long-times-fmax..--short-times-fmin",
        fit_part_infos},
       [](const SpectrumResult &r, const FieldContext &c) {
         return fit_part(r.middle_times_fit, c);
       }},
      {{"short_times", FieldKind::part, none, "alpha over --short-times-fmin..f_max",
        fit_part_infos},
       [](const SpectrumResult &r, const FieldContext &c) {
         return fit_part(r.short_times_fit, c);
       }},
      {{"above_corner", FieldKind::part, none,
        "alpha from the Lorentzian's f_c up to f_max (x_top, K_l, K_r: with a Lorentzian whose "
        "f_c is inside its search range)",
        fit_part_infos},
       [](const SpectrumResult &r, const FieldContext &c) {
         return fit_part(r.above_corner_fit, c);
       }},
      {{"to_feed_frequency", FieldKind::part, none,
        "alpha from f_min up to 1/T, the feed's line at 1/T left out (with T and the default "
        "f_max)",
        fit_part_infos},
       [](const SpectrumResult &r, const FieldContext &c) {
         return fit_part(r.to_feed_frequency_fit, c);
       }},
      {{"log_binned", FieldKind::part, none,
        "alpha fitted on --log-bins bins per decade (null with --log-bins 0)", log_binned_infos},
       [](const SpectrumResult &r, const FieldContext &c) {
         return part(log_binned_fields(), r.log_binned_fit, c);
       }},
      {{"lorentzian", FieldKind::part, none,
        "the Lorentzian fit (x_top, K_l, K_r under all and switching, or spectrum --lorentzian; "
        "left out otherwise)",
        lorentzian_infos},
       [](const SpectrumResult &r, const FieldContext &c) {
         return part_or_omitted(lorentzian_fields(), r.lorentzian, c);
       }},
  };
  return t;
}

const PrintedLine &spectrum_printed()
{
  static const PrintedLine line = {
      {"", "{name:-11s} alpha = {alpha:+.4f} +- {alpha_stderr:.4f} (segment SD "
           "{alpha_segment_sd:.4f}, {n_fit_points:zu} points in [{fit_fmin:g}, {fit_fmax:g}])"},
      {"lorentzian", "  f_c = {lorentzian.f_c:.4g}"},
  };
  return line;
}

// --- switching -------------------------------------------------------------------------------

namespace {

const FieldTable<WaitingTimeDensity> &density_fields()
{
  static const FieldTable<WaitingTimeDensity> t = {
      {{"bin_lower", FieldKind::array, time_unit, "lower edge of each bin of tau'"},
       [](const WaitingTimeDensity &d, const FieldContext &) { return array(d.bin_lower); }},
      {{"bin_upper", FieldKind::array, time_unit, "upper edge"},
       [](const WaitingTimeDensity &d, const FieldContext &) { return array(d.bin_upper); }},
      {{"bin_centre", FieldKind::array, time_unit, "geometric mean of the edges"},
       [](const WaitingTimeDensity &d, const FieldContext &) { return array(d.bin_centre); }},
      {{"density", FieldKind::array, "1/t.u.", "p(tau') = count / (n width)"},
       [](const WaitingTimeDensity &d, const FieldContext &) { return array(d.density); }},
      {{"count", FieldKind::array, none, "waiting times in the bin"},
       [](const WaitingTimeDensity &d, const FieldContext &) { return array(d.count); }},
  };
  return t;
}

const std::vector<FieldInfo> &density_infos()
{
  static const std::vector<FieldInfo> v = infos_of(density_fields());
  return v;
}

// A number of the MLE power law, null without one.
template <class Get> FieldValue of_mle(const SwitchingResult &w, Get get)
{
  return w.mle ? value(get(*w.mle)) : value(nullptr);
}

// A number of the likelihood ratios, null without them (and where not finite).
template <class Get> FieldValue of_ratios(const SwitchingResult &w, Get get)
{
  return w.likelihood_ratios ? finite(get(*w.likelihood_ratios)) : value(nullptr);
}

// alpha (or its error) of one of the run's spectra, NaN-null where the run has no such spectrum.
double spectrum_alpha(const FieldContext &c, const char *name)
{
  const SpectrumResult *s = c.run ? c.run->find(name) : nullptr;
  return s ? s->fit.alpha : std::nan("");
}

FieldValue spectrum_alpha_stderr(const FieldContext &c, const char *name)
{
  const SpectrumResult *s = c.run ? c.run->find(name) : nullptr;
  return s ? finite(s->fit.alpha_stderr) : value(nullptr);
}

double D_mle(const SwitchingResult &w)
{
  return w.mle ? -w.mle->exponent : std::nan("");
}

} // namespace

const FieldTable<SwitchingResult> &switching_fields()
{
  using W = SwitchingResult;
  using C = FieldContext;
  static const FieldTable<W> t = {
      {{"median_filter_width", FieldKind::scalar, time_unit, "W, the median filter's width"},
       [](const W &w, const C &) { return value(w.median_width); }},
      {{"median_filter_samples", FieldKind::scalar, none, "w = round(W/dt), in samples"},
       [](const W &w, const C &) { return value(w.median_width_samples); }},
      {{"n_waiting_times", FieldKind::scalar, none, "complete waiting times of the filtered K"},
       [](const W &w, const C &) { return value(w.waiting_times.size()); }},
      {{"n_waiting_times_unfiltered", FieldKind::scalar, none, "complete waiting times of K"},
       [](const W &w, const C &) { return value(w.waiting_times_raw.size()); }},
      {{"fraction_K_minus", FieldKind::scalar, none, "fraction of samples with K = -1"},
       [](const W &w, const C &) { return value(w.fraction_K_minus); }},
      {{"D_lsq", FieldKind::scalar, none, "least-squares slope of log p(tau') on the log bins"},
       [](const W &w, const C &) { return finite(w.density.D_lsq); }},
      {{"D_lsq_stderr", FieldKind::scalar, none, "its standard error"},
       [](const W &w, const C &) { return finite(w.density.D_lsq_stderr); }},
      {{"D_lsq_bins", FieldKind::scalar, none, "bins fitted"},
       [](const W &w, const C &) { return value(w.density.fit_bins); }},
      {{"D_lsq_tau_min", FieldKind::scalar, time_unit, "bins with centre >= this are fitted"},
       [](const W &w, const C &) { return value(w.d_lsq_tau_min); }},
      {{"density_bins_per_decade", FieldKind::scalar, none, "B of p(tau')"},
       [](const W &, const C &c) { return value(c.options.density_bins_per_decade); }},
      {{"D_mle", FieldKind::scalar, none,
        "maximum-likelihood D = -a of p ~ tau^-a (null if < 10 waiting times)"},
       [](const W &w, const C &) {
         return of_mle(w, [](const PowerLawMle &m) { return -m.exponent; });
       }},
      {{"D_mle_stderr", FieldKind::scalar, none, "its error (a - 1)/sqrt(n_tail)"},
       [](const W &w, const C &) {
         return of_mle(w, [](const PowerLawMle &m) { return m.exponent_stderr; });
       }},
      {{"tau_min_mle", FieldKind::scalar, time_unit, "x_min chosen by the KS scan"},
       [](const W &w, const C &) {
         return of_mle(w, [](const PowerLawMle &m) { return m.x_min; });
       }},
      {{"ks_distance", FieldKind::scalar, none, "its Kolmogorov-Smirnov distance"},
       [](const W &w, const C &) {
         return of_mle(w, [](const PowerLawMle &m) { return m.ks_distance; });
       }},
      {{"n_tail_mle", FieldKind::scalar, none, "waiting times >= tau_min_mle"},
       [](const W &w, const C &) {
         return of_mle(w, [](const PowerLawMle &m) { return m.n_tail; });
       }},
      {{"D_mle_ks_p_value", FieldKind::scalar, none,
        "bootstrap p-value of ks_distance (null without an MLE or with --bootstrap 0)"},
       [](const W &w, const C &) {
         return w.mle_bootstrap ? finite(w.mle_bootstrap->p_value) : value(nullptr);
       }},
      {{"D_mle_bootstrap_sets", FieldKind::scalar, none, "synthetic sets fitted (0: no bootstrap)"},
       [](const W &w, const C &) {
         return value(w.mle_bootstrap ? w.mle_bootstrap->sets : std::size_t{0});
       }},
      {{"D_mle_bootstrap_seed", FieldKind::scalar, none, "--bootstrap-seed"},
       [](const W &, const C &c) { return value(c.options.mle_bootstrap.seed); }},
      {{"lr_exponential_R", FieldKind::scalar, none,
        "Vuong's normalised log-likelihood ratio, power law against an exponential tail (R > 0: "
        "power law better)"},
       [](const W &w, const C &) {
         return of_ratios(w, [](const TailLikelihoodRatios &l) { return l.vs_exponential.R; });
       }},
      {{"lr_exponential_p", FieldKind::scalar, none, "its two-sided p"},
       [](const W &w, const C &) {
         return of_ratios(w,
                          [](const TailLikelihoodRatios &l) { return l.vs_exponential.p_value; });
       }},
      {{"lr_exponential_rate", FieldKind::scalar, "1/t.u.",
        "lambda of the fitted exponential tail"},
       [](const W &w, const C &) {
         return of_ratios(w, [](const TailLikelihoodRatios &l) { return l.exponential.rate; });
       }},
      {{"lr_lognormal_R", FieldKind::scalar, none,
        "the same against a log-normal tail (R <= 0 always)"},
       [](const W &w, const C &) {
         return of_ratios(w, [](const TailLikelihoodRatios &l) { return l.vs_lognormal.R; });
       }},
      {{"lr_lognormal_p", FieldKind::scalar, none, "its two-sided p"},
       [](const W &w, const C &) {
         return of_ratios(w, [](const TailLikelihoodRatios &l) { return l.vs_lognormal.p_value; });
       }},
      {{"lr_lognormal_mu", FieldKind::scalar, none,
        "mu of the fitted log-normal of ln tau' (null in the power-law limit)"},
       [](const W &w, const C &) {
         return of_ratios(w, [](const TailLikelihoodRatios &l) { return l.lognormal.mu; });
       }},
      {{"lr_lognormal_sigma", FieldKind::scalar, none, "its sigma"},
       [](const W &w, const C &) {
         return of_ratios(w, [](const TailLikelihoodRatios &l) { return l.lognormal.sigma; });
       }},
      {{"lr_lognormal_power_law_limit", FieldKind::scalar, none,
        "true if the log-normal likelihood has no finite maximum (R = 0, p = 1)"},
       [](const W &w, const C &) {
         return w.likelihood_ratios ? value(w.likelihood_ratios->lognormal.power_law_limit)
                                    : value(nullptr);
       }},
      {{"alpha_K", FieldKind::scalar, none, "alpha of K(t) (spectrum.K.alpha)"},
       [](const W &, const C &c) { return finite(spectrum_alpha(c, "K")); }},
      {{"alpha_K_stderr", FieldKind::scalar, none, "its standard error"},
       [](const W &, const C &c) { return spectrum_alpha_stderr(c, "K"); }},
      {{"alpha_K_filtered", FieldKind::scalar, none, "alpha of the filtered K(t)"},
       [](const W &, const C &c) { return finite(spectrum_alpha(c, "K_filtered")); }},
      {{"alpha_K_filtered_stderr", FieldKind::scalar, none, "its standard error"},
       [](const W &, const C &c) { return spectrum_alpha_stderr(c, "K_filtered"); }},
      {{"alpha_plus_D", FieldKind::scalar, none, "alpha_K + D_mle (the paper's check: -3)"},
       [](const W &w, const C &c) { return finite(spectrum_alpha(c, "K") + D_mle(w)); }},
      {{"alpha_K_filtered_plus_D", FieldKind::scalar, none, "alpha_K_filtered + D_mle"},
       [](const W &w, const C &c) { return finite(spectrum_alpha(c, "K_filtered") + D_mle(w)); }},
      {{"alpha_plus_D_lsq", FieldKind::scalar, none, "alpha_K + D_lsq"},
       [](const W &w, const C &c) { return finite(spectrum_alpha(c, "K") + w.density.D_lsq); }},
      {{"time", FieldKind::array, time_unit, "the energy series' time"},
       [](const W &w, const C &) { return array(w.time); }},
      {{"K", FieldKind::array, none, "K(t) = +1 if K_l < K_r, else -1 (int8)"},
       [](const W &w, const C &) { return array(w.K); }},
      {{"K_filtered", FieldKind::array, none, "K(t) median-filtered (int8)"},
       [](const W &w, const C &) { return array(w.K_filtered); }},
      {{"waiting_times", FieldKind::array, time_unit, "the complete waiting times of K_filtered"},
       [](const W &w, const C &) { return array(w.waiting_times); }},
      {{"waiting_times_unfiltered", FieldKind::array, time_unit, "those of K"},
       [](const W &w, const C &) { return array(w.waiting_times_raw); }},
      {{"bootstrap_ks_distance", FieldKind::array, none,
        "the KS distances of the bootstrap's synthetic sets (left out without a bootstrap)"},
       [](const W &w, const C &) {
         FieldValue v =
             w.mle_bootstrap ? array(w.mle_bootstrap->ks_distances) : array(std::vector<double>());
         v.omitted = !w.mle_bootstrap;
         return v;
       }},
      {{"density", FieldKind::part, none,
        "p(tau') on log bins, of the filtered waiting times (arrays only: not in summary.json)",
        density_infos},
       [](const W &w, const C &c) { return part(density_fields(), &w.density, c); }},
  };
  return t;
}

const PrintedLine &switching_printed()
{
  static const PrintedLine line = {
      {"", "switching   {n_waiting_times:zu} waiting times, D_lsq = {D_lsq:.3f}"},
      {"D_mle", ", D_mle = {D_mle:.3f} +- {D_mle_stderr:.3f} (tau_min = {tau_min_mle:g}, "
                "{n_tail_mle:zu} in tail)"},
      {"D_mle_ks_p_value", ", KS p = {D_mle_ks_p_value:.3f} ({D_mle_bootstrap_sets:zu} sets)"},
      {"lr_exponential_R", "\n            LR power law vs exponential R = {lr_exponential_R:+.2f} "
                           "(p = {lr_exponential_p:.3g}), vs log-normal R = "
                           "{lr_lognormal_R:+.2f} (p = {lr_lognormal_p:.3g})"},
  };
  return line;
}

// --- P(K = -1 | x_top) -----------------------------------------------------------------------

namespace {

// One bin of the conditional probability (a row of its table).
struct ConditionalBin {
  const ConditionalProbability *c;
  std::size_t b;
};

const FieldTable<ConditionalBin> &conditional_bin_fields()
{
  using B = ConditionalBin;
  using C = FieldContext;
  static const FieldTable<B> t = {
      {{"x_top", FieldKind::scalar, "d", "the bin's centre"},
       [](const B &b, const C &) { return value(b.c->bin_centre[b.b]); }},
      {{"count", FieldKind::scalar, none, "x_top samples in the bin"},
       [](const B &b, const C &) { return value(b.c->count[b.b]); }},
      {{"P", FieldKind::scalar, none, "P(K = -1 | x_top) in the bin"},
       [](const B &b, const C &) { return finite(b.c->probability[b.b]); }},
      {{"stderr", FieldKind::scalar, none, "its binomial error sqrt(P(1-P)/count)"},
       [](const B &b, const C &) { return finite(b.c->stderr_[b.b]); }},
  };
  return t;
}

const std::vector<FieldInfo> &conditional_bin_infos()
{
  static const std::vector<FieldInfo> v = infos_of(conditional_bin_fields());
  return v;
}

} // namespace

const FieldTable<ConditionalProbability> &conditional_fields()
{
  using P = ConditionalProbability;
  using C = FieldContext;
  static const FieldTable<P> t = {
      {{"matched_samples", FieldKind::scalar, none, "x_top samples paired with a K sample"},
       [](const P &p, const C &) { return value(p.matched_samples); }},
      {{"bins", FieldKind::rows, none, "one row per bin of x_top (--x-bins)",
        conditional_bin_infos},
       [](const P &p, const C &c) {
         std::vector<ConditionalBin> bins;
         for (std::size_t b = 0; b < p.bin_centre.size(); ++b) bins.push_back({&p, b});
         return rows(conditional_bin_fields(), bins, c);
       }},
      {{"bin_lower", FieldKind::array, "d", "lower edge of each bin"},
       [](const P &p, const C &) { return array(p.bin_lower); }},
      {{"bin_upper", FieldKind::array, "d", "upper edge of each bin"},
       [](const P &p, const C &) { return array(p.bin_upper); }},
  };
  return t;
}

// --- avalanches ------------------------------------------------------------------------------

namespace {

// [v] is the unit of the values described: t.u. for T_a and T_c, discs for the outflow's size.
const FieldTable<DurationStatistics> &duration_fields()
{
  using D = DurationStatistics;
  using C = FieldContext;
  // a number of the MLE tail, null without one
  static const FieldTable<D> t = {
      {{"count", FieldKind::scalar, none, "values"},
       [](const D &d, const C &) { return value(d.count); }},
      {{"mean", FieldKind::scalar, "[v]", "their mean"},
       [](const D &d, const C &) { return finite(d.mean); }},
      {{"mean_stderr", FieldKind::scalar, "[v]", "SD / sqrt(count)"},
       [](const D &d, const C &) { return finite(d.mean_stderr); }},
      {{"mean_block_stderr", FieldKind::scalar, "[v]",
        "the mean's delete-one-block jackknife error (null without blocks)"},
       [](const D &d, const C &) { return finite(d.mean_block_stderr); }},
      {{"sd", FieldKind::scalar, "[v]", "standard deviation"},
       [](const D &d, const C &) { return finite(d.sd); }},
      {{"median", FieldKind::scalar, "[v]", "median"},
       [](const D &d, const C &) { return finite(d.median); }},
      {{"max", FieldKind::scalar, "[v]", "largest value"},
       [](const D &d, const C &) { return finite(d.max); }},
      {{"tail_exponent", FieldKind::scalar, none,
        "MLE power-law tail p ~ x^tail_exponent (null: too few values)"},
       [](const D &d, const C &) { return d.tail ? value(-d.tail->exponent) : value(nullptr); }},
      {{"tail_exponent_stderr", FieldKind::scalar, none, "its error"},
       [](const D &d, const C &) {
         return d.tail ? value(d.tail->exponent_stderr) : value(nullptr);
       }},
      {{"tail_x_min", FieldKind::scalar, "[v]", "the tail's x_min (KS scan)"},
       [](const D &d, const C &) { return d.tail ? value(d.tail->x_min) : value(nullptr); }},
      {{"tail_n", FieldKind::scalar, none, "values in the tail"},
       [](const D &d, const C &) { return d.tail ? value(d.tail->n_tail) : value(nullptr); }},
      {{"tail_ks_distance", FieldKind::scalar, none, "the tail's KS distance"},
       [](const D &d, const C &) { return d.tail ? value(d.tail->ks_distance) : value(nullptr); }},
  };
  return t;
}

const std::vector<FieldInfo> &duration_infos()
{
  static const std::vector<FieldInfo> v = infos_of(duration_fields());
  return v;
}

const FieldTable<FeedPhase> &feed_phase_fields()
{
  using F = FeedPhase;
  using C = FieldContext;
  static const FieldTable<F> t = {
      {{"events", FieldKind::scalar, none, "starts"},
       [](const F &f, const C &) { return value(f.events); }},
      {{"resultant", FieldKind::scalar, none,
        "R = |mean exp(2 pi i phi)| (0: spread over the cycle, 1: at one phase)"},
       [](const F &f, const C &) { return finite(f.resultant); }},
      {{"mean_phase", FieldKind::scalar, none,
        "the resultant's phase, a fraction of the cycle T in [0, 1)"},
       [](const F &f, const C &) { return finite(f.mean_phase); }},
      {{"rayleigh_p", FieldKind::scalar, none, "Rayleigh's p = exp(-n R^2)"},
       [](const F &f, const C &) { return finite(f.rayleigh_p); }},
      {{"histogram", FieldKind::list, none, "starts in 10 equal bins of the phase"},
       [](const F &f, const C &) { return value(f.histogram); }},
  };
  return t;
}

const std::vector<FieldInfo> &feed_phase_infos()
{
  static const std::vector<FieldInfo> v = infos_of(feed_phase_fields());
  return v;
}

template <class Get> std::vector<double> of_events(const std::vector<Avalanche> &events, Get get)
{
  std::vector<double> out;
  out.reserve(events.size());
  for (const auto &e : events) out.push_back(get(e));
  return out;
}

const FieldTable<AvalancheStatistics> &avalanche_event_fields()
{
  using A = AvalancheStatistics;
  using C = FieldContext;
  static const FieldTable<A> t = {
      {{"start", FieldKind::array, time_unit, "first sample above E_on"},
       [](const A &a, const C &) {
         return array(of_events(a.events, [](const Avalanche &e) { return e.start; }));
       }},
      {{"end", FieldKind::array, time_unit, "first later sample below E_off"},
       [](const A &a, const C &) {
         return array(of_events(a.events, [](const Avalanche &e) { return e.end; }));
       }},
      {{"peak", FieldKind::array, "m g d", "largest E during it"},
       [](const A &a, const C &) {
         return array(of_events(a.events, [](const Avalanche &e) { return e.peak; }));
       }},
      {{"work", FieldKind::array, "m g d t.u.", "E integrated over it"},
       [](const A &a, const C &) {
         return array(of_events(a.events, [](const Avalanche &e) { return e.work; }));
       }},
  };
  return t;
}

const std::vector<FieldInfo> &avalanche_event_infos()
{
  static const std::vector<FieldInfo> v = infos_of(avalanche_event_fields());
  return v;
}

} // namespace

const FieldTable<AvalancheStatistics> &avalanches_fields()
{
  using A = AvalancheStatistics;
  using C = FieldContext;
  static const FieldTable<A> t = {
      {{"threshold_on", FieldKind::scalar, "m g d", "E_on: an avalanche starts above it"},
       [](const A &a, const C &) { return value(a.threshold_on); }},
      {{"threshold_off", FieldKind::scalar, "m g d", "E_off: it ends below it"},
       [](const A &a, const C &) { return value(a.threshold_off); }},
      {{"merge_gap", FieldKind::scalar, time_unit, "quiet spells shorter than this do not end one"},
       [](const A &a, const C &) { return value(a.merge_gap); }},
      {{"observed_time", FieldKind::scalar, time_unit, "the series' length"},
       [](const A &a, const C &) { return value(a.observed_time); }},
      {{"n_avalanches", FieldKind::scalar, none, "avalanches counted"},
       [](const A &a, const C &) { return value(a.events.size()); }},
      {{"active_fraction", FieldKind::scalar, none, "fraction of the time inside them"},
       [](const A &a, const C &) { return value(a.active_fraction); }},
      {{"T_a", FieldKind::part, time_unit, "lifetimes T_a = end - start", duration_infos},
       [](const A &a, const C &c) { return part(duration_fields(), &a.T_a, c); }},
      {{"T_c", FieldKind::part, time_unit, "times to cause one, T_c = the next start - this end",
        duration_infos},
       [](const A &a, const C &c) { return part(duration_fields(), &a.T_c, c); }},
      {{"T_c_over_T_a", FieldKind::scalar, none, "mean T_c / mean T_a"},
       [](const A &a, const C &) { return finite(a.ratio); }},
      {{"T_c_over_T_a_stderr", FieldKind::scalar, none, "its error from the two standard errors"},
       [](const A &a, const C &) { return finite(a.ratio_stderr); }},
      {{"T_c_over_T_a_block_stderr", FieldKind::scalar, none, "its jackknife block error"},
       [](const A &a, const C &) { return finite(a.ratio_block_stderr); }},
      {{"blocks", FieldKind::scalar, none, "blocks of the jackknife (0: none)"},
       [](const A &a, const C &) { return value(a.blocks); }},
      {{"both_slopes_fraction", FieldKind::scalar, none,
        "of the samples inside avalanches, those with K_l and K_r both above E_off"},
       [](const A &a, const C &) { return finite(a.both_slopes); }},
      {{"both_slopes_fraction_independent", FieldKind::scalar, none,
        "the product of each slope's own fraction (independent slopes)"},
       [](const A &a, const C &) { return finite(a.both_slopes_independent); }},
      {{"start_phase", FieldKind::part, none, "feed phase of the starts (null without T)",
        feed_phase_infos},
       [](const A &a, const C &c) { return part(feed_phase_fields(), a.start_phase, c); }},
      {{"events", FieldKind::part, none, "one entry per avalanche (arrays only)",
        avalanche_event_infos},
       [](const A &a, const C &c) { return part(avalanche_event_fields(), &a, c); }},
      {{"lifetimes", FieldKind::array, time_unit, "T_a of each avalanche"},
       [](const A &a, const C &) { return array(a.lifetimes); }},
      {{"causing", FieldKind::array, time_unit, "T_c after each avalanche but the last"},
       [](const A &a, const C &) { return array(a.causing); }},
  };
  return t;
}

const PrintedLine &avalanches_printed()
{
  static const PrintedLine line = {
      {"", "avalanches  {n_avalanches:zu} with E = K_l + K_r > {threshold_on:g} (ending below "
           "{threshold_off:g}, gaps < {merge_gap:g} merged), {active_fraction:.1f%} % of the time\n"
           "            T_a = {T_a.mean:.3g} +- {T_a.mean_stderr:.2g} (median {T_a.median:.3g}), "
           "T_c = {T_c.mean:.3g} +- {T_c.mean_stderr:.2g} (median {T_c.median:.3g}), T_c/T_a = "
           "{T_c_over_T_a:.3g} +- {T_c_over_T_a_stderr:.2g}\n"
           "            errors over {blocks:zu} blocks (jackknife): T_a +- "
           "{T_a.mean_block_stderr:.2g}, T_c +- {T_c.mean_block_stderr:.2g}, T_c/T_a +- "
           "{T_c_over_T_a_block_stderr:.2g}"},
  };
  return line;
}

// --- avalanches of the outflow ---------------------------------------------------------------

namespace {

using Outflow = OutflowAvalancheStatistics;

const FieldTable<Outflow> &outflow_event_fields()
{
  using C = FieldContext;
  static const FieldTable<Outflow> t = {
      {{"start", FieldKind::array, time_unit, "first sample with discs leaving"},
       [](const Outflow &o, const C &) {
         return array(of_events(o.avalanches.events, [](const Avalanche &e) { return e.start; }));
       }},
      {{"end", FieldKind::array, time_unit, "first later sample without"},
       [](const Outflow &o, const C &) {
         return array(of_events(o.avalanches.events, [](const Avalanche &e) { return e.end; }));
       }},
      {{"size", FieldKind::array, "discs", "discs it carried off"},
       [](const Outflow &o, const C &) { return array(o.sizes); }},
  };
  return t;
}

const std::vector<FieldInfo> &outflow_event_infos()
{
  static const std::vector<FieldInfo> v = infos_of(outflow_event_fields());
  return v;
}

const FieldTable<OutflowScanRow> &outflow_scan_fields()
{
  using S = OutflowScanRow;
  using C = FieldContext;
  static const FieldTable<S> t = {
      {{"merge_gap", FieldKind::scalar, time_unit, "the merge gap"},
       [](const S &s, const C &) { return value(s.merge_gap); }},
      {{"n_avalanches", FieldKind::scalar, none, "avalanches with it"},
       [](const S &s, const C &) { return value(s.count); }},
      {{"T_a_mean", FieldKind::scalar, time_unit, "their mean T_a"},
       [](const S &s, const C &) { return finite(s.T_a); }},
      {{"T_c_mean", FieldKind::scalar, time_unit, "their mean T_c"},
       [](const S &s, const C &) { return finite(s.T_c); }},
      {{"T_c_over_T_a", FieldKind::scalar, none, "mean T_c / mean T_a"},
       [](const S &s, const C &) { return finite(s.ratio); }},
      {{"T_c_over_T_a_block_stderr", FieldKind::scalar, none, "its jackknife block error"},
       [](const S &s, const C &) { return finite(s.ratio_block_stderr); }},
      {{"size_mean", FieldKind::scalar, "discs", "their mean size"},
       [](const S &s, const C &) { return finite(s.mean_size); }},
  };
  return t;
}

const std::vector<FieldInfo> &outflow_scan_infos()
{
  static const std::vector<FieldInfo> v = infos_of(outflow_scan_fields());
  return v;
}

} // namespace

const FieldTable<OutflowAvalancheStatistics> &outflow_fields()
{
  using C = FieldContext;
  static const FieldTable<Outflow> t = {
      {{"merge_gap", FieldKind::scalar, time_unit, "--outflow-merge-gap"},
       [](const Outflow &o, const C &) { return value(o.avalanches.merge_gap); }},
      {{"observed_time", FieldKind::scalar, time_unit, "the series' length"},
       [](const Outflow &o, const C &) { return value(o.avalanches.observed_time); }},
      {{"sample_interval", FieldKind::scalar, time_unit, "dt of the top series"},
       [](const Outflow &o, const C &) { return value(o.sample_interval); }},
      {{"departures", FieldKind::scalar, "discs", "discs that left over the series"},
       [](const Outflow &o, const C &) { return value(o.departures); }},
      {{"departures_per_feed", FieldKind::scalar, "discs", "per feed interval T (null without T)"},
       [](const Outflow &o, const C &) { return finite(o.departures_per_feed); }},
      {{"n_avalanches", FieldKind::scalar, none, "avalanches counted"},
       [](const Outflow &o, const C &) { return value(o.avalanches.events.size()); }},
      {{"avalanches_per_feed", FieldKind::scalar, none, "per feed interval T (null without T)"},
       [](const Outflow &o, const C &) { return finite(o.avalanches_per_feed); }},
      {{"active_fraction", FieldKind::scalar, none, "fraction of the time inside them"},
       [](const Outflow &o, const C &) { return value(o.avalanches.active_fraction); }},
      {{"T_a", FieldKind::part, time_unit, "lifetimes T_a = end - start", duration_infos},
       [](const Outflow &o, const C &c) { return part(duration_fields(), &o.avalanches.T_a, c); }},
      {{"T_c", FieldKind::part, time_unit, "times to cause one", duration_infos},
       [](const Outflow &o, const C &c) { return part(duration_fields(), &o.avalanches.T_c, c); }},
      {{"size", FieldKind::part, "discs", "discs carried off per avalanche", duration_infos},
       [](const Outflow &o, const C &c) { return part(duration_fields(), &o.size, c); }},
      {{"T_c_over_T_a", FieldKind::scalar, none, "mean T_c / mean T_a"},
       [](const Outflow &o, const C &) { return finite(o.avalanches.ratio); }},
      {{"T_c_over_T_a_stderr", FieldKind::scalar, none, "its error from the two standard errors"},
       [](const Outflow &o, const C &) { return finite(o.avalanches.ratio_stderr); }},
      {{"T_c_over_T_a_block_stderr", FieldKind::scalar, none, "its jackknife block error"},
       [](const Outflow &o, const C &) { return finite(o.avalanches.ratio_block_stderr); }},
      {{"blocks", FieldKind::scalar, none, "blocks of the jackknife (0: none)"},
       [](const Outflow &o, const C &) { return value(o.avalanches.blocks); }},
      {{"start_phase", FieldKind::part, none, "feed phase of the starts (null without T)",
        feed_phase_infos},
       [](const Outflow &o, const C &c) { return part(feed_phase_fields(), o.start_phase, c); }},
      {{"merge_gap_scan", FieldKind::rows, none,
        "the detection repeated for merge gaps of 0, 2, 3, 5, 10, 20, 50", outflow_scan_infos},
       [](const Outflow &o, const C &c) { return rows(outflow_scan_fields(), o.scan, c); }},
      {{"events", FieldKind::part, none, "one entry per avalanche (arrays only)",
        outflow_event_infos},
       [](const Outflow &o, const C &c) { return part(outflow_event_fields(), &o, c); }},
      {{"lifetimes", FieldKind::array, time_unit, "T_a of each avalanche"},
       [](const Outflow &o, const C &) { return array(o.avalanches.lifetimes); }},
      {{"causing", FieldKind::array, time_unit, "T_c after each avalanche but the last"},
       [](const Outflow &o, const C &) { return array(o.avalanches.causing); }},
  };
  return t;
}

const PrintedLine &outflow_printed()
{
  static const PrintedLine line = {
      {"", "outflow     {departures:.0f} discs left in {n_avalanches:zu} avalanches (gaps < "
           "{merge_gap:g} merged), {active_fraction:.1f%} % of the time, size {size.mean:.3g} "
           "(max {size.max:.0f})\n"
           "            T_a = {T_a.mean:.3g}, T_c = {T_c.mean:.3g}, T_c/T_a = {T_c_over_T_a:.3g} "
           "+- {T_c_over_T_a_block_stderr:.2g} ({blocks:zu} blocks)"},
      {"start_phase", ", feed phase of the starts R = {start_phase.resultant:.3f} (Rayleigh p = "
                      "{start_phase.rayleigh_p:.2g})"},
  };
  return line;
}

// --- rendering -------------------------------------------------------------------------------

bool in_summary(const FieldInfo &f)
{
  if (f.kind == FieldKind::array) return false;
  if (!f.fields) return true;
  for (const auto &sub : f.fields())
    if (in_summary(sub)) return true;
  return false; // a part of arrays only
}

nlohmann::json field_json(const FieldValue &v)
{
  switch (v.info->kind) {
  case FieldKind::scalar:
  case FieldKind::list:
    return v.scalar;
  case FieldKind::array:
    return nullptr;
  case FieldKind::part:
    return v.part ? fields_json(*v.part) : nlohmann::json(nullptr);
  case FieldKind::rows: {
    nlohmann::json out = nlohmann::json::array();
    for (const auto &row : v.rows) out.push_back(fields_json(row));
    return out;
  }
  }
  return nullptr;
}

nlohmann::json fields_json(const std::vector<FieldValue> &values)
{
  nlohmann::json j = nlohmann::json::object();
  for (const auto &v : values)
    if (in_summary(*v.info) && !v.omitted) j[std::string(v.info->key)] = field_json(v);
  return j;
}

namespace {

// The value at a dotted key ("lorentzian.f_c"), nullptr if a part on the way is null; throws
// std::logic_error if the key is not there (unless `missing_is_null`: a part left out).
const nlohmann::json *at_key(const nlohmann::json &j, std::string_view key,
                             bool missing_is_null = false)
{
  const nlohmann::json *v = &j;
  while (!key.empty()) {
    const std::size_t dot = key.find('.');
    const std::string head(key.substr(0, dot));
    if (v->is_null()) return nullptr;
    if (!v->is_object() || !v->contains(head)) {
      if (missing_is_null) return nullptr;
      throw std::logic_error("printed summary: no field '" + head + "'");
    }
    v = &(*v)[head];
    key = dot == std::string_view::npos ? std::string_view() : key.substr(dot + 1);
  }
  return v;
}

std::string formatted(const nlohmann::json *v, std::string spec)
{
  double scale = 1;
  if (!spec.empty() && spec.back() == '%') {
    scale = 100;
    spec.pop_back();
  }
  char buffer[128];
  const char conversion = spec.empty() ? 'g' : spec.back();
  if (conversion == 's') {
    const std::string text = v && v->is_string() ? v->get<std::string>() : std::string("null");
    std::snprintf(buffer, sizeof buffer, ("%" + spec).c_str(), text.c_str());
  } else if (conversion == 'u' || conversion == 'd') {
    // a count (the "zu" of the conversion is printed as an unsigned long long)
    const unsigned long long n = v && v->is_number() ? v->get<unsigned long long>() : 0;
    std::string s = spec.substr(0, spec.find_first_of("zlud"));
    std::snprintf(buffer, sizeof buffer, ("%" + s + "llu").c_str(), n);
  } else {
    const double x = v && v->is_number() ? v->get<double>() : std::nan("");
    std::snprintf(buffer, sizeof buffer, ("%" + spec).c_str(), scale * x);
  }
  return buffer;
}

// Calls `piece(text)` and `key(name, spec)` over a piece's text.
template <class Text, class Key> void scan_piece(std::string_view t, Text text, Key key)
{
  while (!t.empty()) {
    const std::size_t open = t.find('{');
    text(t.substr(0, open));
    if (open == std::string_view::npos) return;
    const std::size_t close = t.find('}', open);
    const std::string_view field = t.substr(open + 1, close - open - 1);
    const std::size_t colon = field.find(':');
    key(field.substr(0, colon),
        colon == std::string_view::npos ? std::string_view() : field.substr(colon + 1));
    t = t.substr(close + 1);
  }
}

} // namespace

std::string printed_line(const PrintedLine &line, const nlohmann::json &fields)
{
  std::string out;
  for (const auto &piece : line) {
    if (!piece.when.empty()) {
      const nlohmann::json *w = at_key(fields, piece.when, true);
      if (!w || w->is_null()) continue;
    }
    scan_piece(
        piece.text, [&](std::string_view t) { out += t; },
        [&](std::string_view key, std::string_view spec) {
          out += formatted(at_key(fields, key), std::string(spec));
        });
  }
  return out + "\n";
}

std::vector<std::string> printed_keys(const PrintedLine &line)
{
  std::vector<std::string> keys;
  for (const auto &piece : line) {
    if (!piece.when.empty()) keys.emplace_back(piece.when);
    scan_piece(
        piece.text, [](std::string_view) {},
        [&](std::string_view key, std::string_view) { keys.emplace_back(key); });
  }
  return keys;
}

std::vector<ResultFields> result_field_tables()
{
  static const std::vector<FieldInfo> spectrum = infos_of(spectrum_fields());
  static const std::vector<FieldInfo> switching = infos_of(switching_fields());
  static const std::vector<FieldInfo> conditional = infos_of(conditional_fields());
  static const std::vector<FieldInfo> avalanches = infos_of(avalanches_fields());
  static const std::vector<FieldInfo> outflow = infos_of(outflow_fields());
  return {
      {"spectrum.<name>", "a spectrum (x_top or the --column, K_l, K_r, K, K_filtered)", spectrum},
      {"switching", "the switching statistics of K(t)", switching},
      {"conditional", "P(K = -1 | x_top) (with both series)", conditional},
      {"avalanches",
       "avalanches of E = K_l + K_r (also avalanches.json of the avalanches command, with its "
       "inputs)",
       avalanches},
      {"outflow_avalanches", "avalanches of the outflow (null without n_removed)", outflow}};
}

namespace {

std::string cell(std::string_view text)
{
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// One row per field, a part's or a row's fields under it as `part.key`; a part whose fields
// were listed under an earlier part of the same table says so instead of listing them again.
void markdown_rows(std::string &out, const std::vector<FieldInfo> &fields,
                   const std::string &prefix,
                   std::vector<std::pair<const std::vector<FieldInfo> *, std::string>> &listed)
{
  for (const auto &f : fields) {
    const std::string key = prefix + std::string(f.key);
    std::string meaning = cell(f.meaning);
    const std::vector<FieldInfo> *sub = f.fields ? &f.fields() : nullptr;
    std::string same_as;
    for (const auto &[l, name] : listed)
      if (l == sub) same_as = name;
    if (sub && !same_as.empty()) meaning += "; fields as `" + same_as + "`";
    out +=
        "| `" + key + "` | " + kind_name(f.kind) + " | " + cell(f.unit) + " | " + meaning + " |\n";
    if (sub && same_as.empty()) {
      listed.emplace_back(sub, key);
      markdown_rows(out, *sub, key + (f.kind == FieldKind::rows ? "[]." : "."), listed);
    }
  }
}

} // namespace

std::string result_fields_markdown()
{
  std::string out;
  for (const auto &r : result_field_tables()) {
    out += "`" + std::string(r.name) + "`, " + std::string(r.title) + ":\n\n";
    out += "| key | kind | unit | meaning |\n|---|---|---|---|\n";
    std::vector<std::pair<const std::vector<FieldInfo> *, std::string>> listed;
    markdown_rows(out, r.fields, "", listed);
    out += "\n";
  }
  return out;
}

} // namespace sandpile
