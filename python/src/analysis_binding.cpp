// spectrum, switching, avalanches and analyze: the analysis library's functions as
// sandpile-analyze's subcommands call them (analysis/src/app/commands.cpp), their results as
// dicts of every declared field (report/result_fields.hpp: summary.json's numbers and the
// arrays of analysis.h5, under the same names); analyze gives summary.json itself. Series
// come from files (paths), from Series objects, or, for spectrum, from an array.
#include "analysis_options.hpp"
#include "bindings.hpp"
#include "to_python.hpp"

#include "report/result_fields.hpp"
#include "report/summary_json.hpp"
#include "run/analysis_options.hpp"
#include "run/run_analysis.hpp"
#include "run/sampling.hpp"
#include "switching/binary_series.hpp"

#include <sandpile/series_schema.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <type_traits>
#include <utility>
#include <variant>

namespace py = pybind11;

namespace sandpile::python {

namespace {

// The value of `compute`, a computation of the libraries alone (no Python object touched), run
// with the interpreter's lock released so that other Python threads run meanwhile (an analysis
// with its bootstrap takes seconds); exceptions pass through as they are.
template <class Compute> auto computed(Compute compute)
{
  py::gil_scoped_release unlocked;
  return compute();
}

// A series given as a path is read and checked by load_checked_series; a Series object is
// checked the same way (the time column and `columns` present, uniform sampling, then the
// first `skip` time units dropped).
CheckedSeries checked_series(py::handle data, const std::vector<std::string> &columns, double skip)
{
  if (is_path(data)) return load_checked_series(path_string(data), columns, skip);
  return check_series(data.cast<Series>(), columns, skip);
}

// How messages name a series: its file, or "series" for one made in memory.
std::string name_of(const Series &s)
{
  return s.source.empty() ? "series" : s.source;
}

// The series of a run, as load_run reads them from paths (either may be None): with paths only,
// load_run itself; with a Series object, the same steps on it.
RunInput run_input(py::handle top, py::handle energy, const AnalysisOptions &o)
{
  const auto path_or_empty = [](py::handle p) { return p.is_none() ? "" : path_string(p); };
  if ((top.is_none() || is_path(top)) && (energy.is_none() || is_path(energy)))
    return load_run(path_or_empty(top), path_or_empty(energy), o);
  std::optional<CheckedSeries> t, e;
  if (!top.is_none()) t = checked_series(top, {o.x_column}, o.skip);
  if (!energy.is_none()) {
    Series s = is_path(energy) ? read_series(path_string(energy)) : energy.cast<Series>();
    const auto columns = energy_columns_of(s); // K_l and K_r, or K(t) alone
    e = check_series(std::move(s), columns, o.skip);
  }
  const std::string name = t ? name_of(t->series) : e ? name_of(e->series) : std::string();
  return run_input_of(std::move(t), std::move(e), o, name);
}

py::array_t<double> matrix_copy(const std::vector<std::vector<double>> &rows)
{
  const std::size_t n = rows.size(), m = rows.empty() ? 0 : rows.front().size();
  py::array_t<double> out({n, m});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < m; ++k)
      a(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = rows[i][k];
  return out;
}

py::object array_of(const FieldArray &a)
{
  return std::visit(
      [](const auto &held) -> py::object {
        const auto &v = array_values(held);
        if constexpr (std::is_same_v<std::decay_t<decltype(v)>, std::vector<std::vector<double>>>)
          return matrix_copy(v);
        else
          return array_copy(v);
      },
      a);
}

// A result's fields (report/result_fields.hpp) as a dict: the summary's numbers, the arrays as
// numpy arrays, parts as dicts (None where null), rows as lists of dicts.
py::dict fields_dict(const std::vector<FieldValue> &values)
{
  py::dict d;
  for (const auto &v : values) {
    if (v.omitted) continue;
    const py::str key(std::string(v.info->key));
    switch (v.info->kind) {
    case FieldKind::scalar:
    case FieldKind::list:
      d[key] = to_python(v.scalar);
      break;
    case FieldKind::array:
      d[key] = array_of(v.array);
      break;
    case FieldKind::part:
      d[key] = v.part ? py::object(fields_dict(*v.part)) : py::object(py::none());
      break;
    case FieldKind::rows: {
      py::list rows;
      for (const auto &row : v.rows) rows.append(fields_dict(row));
      d[key] = rows;
      break;
    }
    }
  }
  return d;
}

// The spectrum's fields, with its name.
py::dict spectrum_dict(const SpectrumResult &r, const AnalysisOptions &o)
{
  py::dict d = fields_dict(field_values(spectrum_fields(), r, FieldContext{o}));
  d["name"] = r.name;
  return d;
}

// As command_spectrum: one column of a series, or an array sampled every dt.
py::dict spectrum(py::handle data, bool lorentzian, std::optional<double> dt,
                  const py::dict &options)
{
  const AnalysisOptions o = analysis_options_from(options);
  const std::string &column = o.x_column;
  const std::size_t n = samples_per_segment_for(column, o);
  SpectrumResult r;
  std::optional<double> T;
  if (!is_path(data) && !py::isinstance<Series>(data)) {
    if (!dt) throw py::type_error("spectrum of an array needs its sampling interval dt");
    if (!(*dt > 0)) throw std::invalid_argument("dt must be > 0");
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(data);
    if (!a || a.ndim() != 1)
      throw py::type_error("spectrum wants a series file, a Series or a 1-D array of numbers");
    require_finite(a.data(), static_cast<std::size_t>(a.size()), "spectrum: the array");
    T = o.feed_interval;
    SpectrumRequest request{column, "array", *dt, n, T};
    request.lorentzian = lorentzian;
    r = analyze_spectrum(std::vector<double>(a.data(), a.data() + a.size()), request, o);
  } else {
    if (dt) throw py::type_error("dt is for an array: a series has its own time column");
    const CheckedSeries c = checked_series(data, {column}, o.skip);
    SeriesSpectrum x = analyze_series_spectrum(c, name_of(c.series), lorentzian, o);
    T = x.feed_interval;
    r = std::move(x.spectrum);
  }
  py::dict d = spectrum_dict(r, o);
  d["T"] = T ? py::object(py::float_(*T)) : py::object(py::none());
  return d;
}

// The switching statistics' fields (and "conditional" with a top series).
py::dict switching(py::handle energy, py::handle top, const py::dict &options)
{
  const AnalysisOptions o = analysis_options_from(options);
  const RunInput in = run_input(top, energy, o);
  const RunResults r = computed([&] { return analyze_run(in, o); });
  py::dict d = fields_dict(field_values(switching_fields(), *r.switching, FieldContext{o, &r}));
  d["conditional"] = r.conditional
                         ? py::object(fields_dict(field_values(conditional_fields(), *r.conditional,
                                                               FieldContext{o, &r})))
                         : py::object(py::none());
  return d;
}

// As command_avalanches: the avalanches' fields (avalanches.json's and the arrays), its inputs.
py::dict avalanches(py::handle energy, const py::dict &options)
{
  const AnalysisOptions o = analysis_options_from(options);
  const RunInput in = run_input(py::none(), energy, o);
  const AvalancheStatistics a = computed([&] { return analyze_avalanches(in.energy, o); });
  py::dict d = fields_dict(field_values(avalanches_fields(), a, FieldContext{o}));
  d["inputs"] = to_python(inputs_json({{"energy", name_of(in.energy)}}, {in.energy_skipped}, o));
  return d;
}

// As command_all: the summary.json it writes for the same files and options.
py::object analyze(py::handle prefix, py::handle top, py::handle energy, const py::dict &options)
{
  if (prefix.is_none() && (top.is_none() || energy.is_none()))
    throw py::type_error("give a run prefix, or both top and energy");
  const AnalysisOptions o = analysis_options_from(options);
  const std::string p = prefix.is_none() ? "" : path_string(prefix);
  const std::string top_path = top.is_none() ? series_path_for(p, "top") : path_string(top);
  const std::string energy_path =
      energy.is_none() ? series_path_for(p, "energy") : path_string(energy);
  const RunInput in = computed([&] { return load_run(top_path, energy_path, o); });
  const RunResults r = computed([&] { return analyze_run(in, o); });
  return to_python(
      run_summary_json(r, o,
                       inputs_json({{"top", name_of(in.top)}, {"energy", name_of(in.energy)}},
                                   {in.top_skipped, in.energy_skipped}, o)));
}

} // namespace

void bind_analysis(py::module_ &m)
{
  m.def("analysis_options_help", &analysis_options_help);
  // [(group title, [keywords])]: the option groups of analysis_options_help, the keywords
  // spelled as Python takes them (_ for -)
  m.def("analysis_option_groups", [] {
    py::list groups;
    for (const auto &group : analysis_option_groups()) {
      py::list names;
      for (const auto &option : group.options) {
        std::string name = option.name;
        for (char &c : name)
          if (c == '-') c = '_';
        names.append(name);
      }
      groups.append(py::make_tuple(group.title, names));
    }
    return groups;
  });
  m.def("spectrum", &spectrum, py::arg("data"), py::arg("lorentzian"), py::arg("dt"),
        py::arg("options"));
  m.def("switching", &switching, py::arg("energy"), py::arg("top"), py::arg("options"));
  m.def("avalanches", &avalanches, py::arg("energy"), py::arg("options"));
  m.def("analyze", &analyze, py::arg("prefix"), py::arg("top"), py::arg("energy"),
        py::arg("options"));
}

} // namespace sandpile::python
