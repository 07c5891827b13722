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

FieldValue array(FieldArray a)
{
  FieldValue out;
  out.array = std::move(a);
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
      {{"alpha_segment_sd", FieldKind::scalar, none,
        "SD of alpha over the single-segment spectra"},
       [](const SpectrumFit &f, const FieldContext &) { return finite(f.alpha_segment_sd); }},
      {{"segments_fitted", FieldKind::scalar, none,
        "segments with a finite single-segment alpha"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.segments_fitted); }},
      {{"fit_fmin", FieldKind::scalar, frequency_unit, "low end of the fit range"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.f_min); }},
      {{"fit_fmax", FieldKind::scalar, frequency_unit, "high end of the fit range"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.f_max); }},
      {{"n_fit_points", FieldKind::scalar, none, "frequencies in the fit"},
       [](const SpectrumFit &f, const FieldContext &) { return value(f.points); }},
      {{"segment_alpha", FieldKind::array, none, "alpha of each single-segment spectrum (NaN: "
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
      {{"alpha_segment_sd", FieldKind::scalar, none,
        "SD of alpha over the single-segment spectra"},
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
       [](const LorentzianFit &l, const FieldContext &) {
         return value(l.corner_at_range_edge);
       }},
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
      {{"alpha_segment_sd", FieldKind::scalar, none,
        "SD of alpha over the single-segment spectra"},
       [](const SpectrumResult &r, const FieldContext &) {
         return finite(r.fit.alpha_segment_sd);
       }},
      {{"segments_fitted", FieldKind::scalar, none,
        "segments with a finite single-segment alpha"},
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
      {{"segment_alpha", FieldKind::array, none, "alpha of each single-segment spectrum (NaN: "
                                                 "no fit)"},
       [](const SpectrumResult &r, const FieldContext &) { return array(r.fit.segment_alpha); }},
      {{"fit_frequency", FieldKind::array, frequency_unit, "the frequencies fitted"},
       [](const SpectrumResult &r, const FieldContext &) { return array(r.fit.fit_frequency); }},
      {{"fit_power", FieldKind::array, power_unit, "S at the frequencies fitted"},
       [](const SpectrumResult &r, const FieldContext &) { return array(r.fit.fit_power); }},
      {{"long_times", FieldKind::part, none,
        "alpha over f_min..--long-times-fmax (null: fewer than 3 frequencies)", fit_part_infos},
       [](const SpectrumResult &r, const FieldContext &c) { return fit_part(r.long_times_fit, c); }},
      {{"middle_times", FieldKind::part, none,
        "alpha over --long-times-fmax..--short-times-fmin", fit_part_infos},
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

// --- rendering -------------------------------------------------------------------------------

nlohmann::json field_json(const FieldValue &v)
{
  switch (v.info->kind) {
  case FieldKind::scalar:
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
    if (v.info->kind != FieldKind::array && !v.omitted) j[std::string(v.info->key)] = field_json(v);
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
  return {{"spectrum.<name>", "a spectrum (x_top or the --column, K_l, K_r, K, K_filtered)",
           spectrum}};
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
    out += "| `" + key + "` | " + kind_name(f.kind) + " | " + cell(f.unit) + " | " + meaning +
           " |\n";
    if (sub && same_as.empty()) {
      listed.emplace_back(sub, key);
      markdown_rows(out, *sub, key + ".", listed);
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
