// Every field of an analysis' results, declared once: its key, its kind (a number, an array, a
// part with fields of its own, or rows), its unit, what it means and how it is read from the
// result. summary.json, analysis.h5, the Python module's dicts, the summary sandpile-analyze
// prints and docs/analysis.md's key tables are all rendered from these tables, so a key has
// one name everywhere (docs/analysis.md, "Results"):
//   summary.json   the numbers (scalars, parts, rows); arrays are left out
//   analysis.h5    a group per result: scalars as attributes, arrays as datasets, parts as
//                  subgroups (rows as a subgroup of columns)
//   Python         a dict per result: every field, arrays as numpy arrays
#pragma once

#include "run/run_analysis.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace sandpile {

enum class FieldKind {
  scalar, // a number, a flag or null
  array,  // an array of numbers (analysis.h5 and Python; not in summary.json)
  part,   // an object with fields of its own, or null where the result has none
  rows,   // a list of objects with the same fields (a table)
  list,   // a short list of counts, in summary.json too (a histogram)
};

const char *kind_name(FieldKind k);

struct FieldInfo {
  std::string_view key; // the name in every output
  FieldKind kind;
  std::string_view unit;    // "" for a pure number (an exponent, a count, a flag)
  std::string_view meaning; // one line
  // The fields of a part or of a row; nullptr for scalars and arrays.
  const std::vector<FieldInfo> &(*fields)() = nullptr;
};

// An array of a result: doubles, counts, K(t) (+-1), or a matrix (rows of equal length); a
// pointer into the result (which outlives the values made of it), or an array made from it
// (the events' starts).
using FieldArray = std::variant<const std::vector<double> *, const std::vector<long> *,
                                const std::vector<std::int8_t> *,
                                const std::vector<std::vector<double>> *, std::vector<double>>;

// The array a FieldArray holds.
template <class T> const T &array_values(const T *a)
{
  return *a;
}
inline const std::vector<double> &array_values(const std::vector<double> &a)
{
  return a;
}

// The value of one field of one result.
struct FieldValue {
  const FieldInfo *info = nullptr;
  nlohmann::json scalar;                       // scalar: a number, a bool or null; list: an array
  FieldArray array;                            // array
  std::optional<std::vector<FieldValue>> part; // part: its fields' values; nullopt: null
  std::vector<std::vector<FieldValue>> rows;   // rows: each row's fields' values
  bool omitted = false; // left out of the summary (not null): a part that was not asked for
};

// What a field may read besides its result: the options of the analysis, and the run's other
// results (switching's alpha_K is the spectrum of K's alpha).
struct FieldContext {
  const AnalysisOptions &options;
  const RunResults *run = nullptr;
};

template <class R> struct Field {
  FieldInfo info;
  FieldValue (*get)(const R &, const FieldContext &);
};

template <class R> using FieldTable = std::vector<Field<R>>;

// The declarations (result_fields.cpp).
const FieldTable<SpectrumResult> &spectrum_fields();
// The switching statistics; alpha_K and the sums with it read the run's spectra (context.run).
const FieldTable<SwitchingResult> &switching_fields();
const FieldTable<ConditionalProbability> &conditional_fields();
const FieldTable<AvalancheStatistics> &avalanches_fields();
const FieldTable<OutflowAvalancheStatistics> &outflow_fields();

// The declarations without their accessors, for the documentation: the top-level results in the
// order docs/analysis.md lists them, each with the title of its table.
struct ResultFields {
  std::string_view name;  // the result's key in summary.json ("spectrum.<name>", "switching")
  std::string_view title; // what docs/analysis.md's table is of
  const std::vector<FieldInfo> &fields;
};
std::vector<ResultFields> result_field_tables();

// docs/analysis.md's key tables, rendered from the declarations: one Markdown table per result
// (key, kind, unit, meaning), the fields of parts and rows as `part.key`.
std::string result_fields_markdown();

// The summary sandpile-analyze prints, rendered from the same fields: each line a list of pieces,
// a piece printed where `when` is empty or names a field that is not null. A piece's text names
// fields as {key:printf-conversion}, e.g. "{alpha:+.4f}", "{n_fit_points:zu}", a part's field as
// "{lorentzian.f_c:.4g}"; a conversion ending in '%' prints the value times 100 ("{x:.1f%}").
struct PrintedPiece {
  std::string_view when;
  std::string_view text;
};
using PrintedLine = std::vector<PrintedPiece>;
// A spectrum's line; the key "name" is the spectrum's name.
const PrintedLine &spectrum_printed();
const PrintedLine &switching_printed();
const PrintedLine &avalanches_printed();
const PrintedLine &outflow_printed();
// The line rendered from a result's summary object (fields_json), with a newline; throws
// std::logic_error if the line names a key the object lacks.
std::string printed_line(const PrintedLine &line, const nlohmann::json &fields);
// The keys a line names (for the tests: each must be declared).
std::vector<std::string> printed_keys(const PrintedLine &line);

// The values of every field of `r`, in the table's order.
template <class R>
std::vector<FieldValue> field_values(const FieldTable<R> &t, const R &r, const FieldContext &c)
{
  std::vector<FieldValue> out;
  out.reserve(t.size());
  for (const auto &f : t) {
    out.push_back(f.get(r, c));
    out.back().info = &f.info;
  }
  return out;
}

// The infos of a table, made once.
template <class R> std::vector<FieldInfo> infos_of(const FieldTable<R> &t)
{
  std::vector<FieldInfo> out;
  for (const auto &f : t) out.push_back(f.info);
  return out;
}

// The renderers (result_fields.cpp): summary.json's object of a result. Arrays are left out.
nlohmann::json fields_json(const std::vector<FieldValue> &values);
// Whether summary.json holds a field: not an array, nor a part of arrays only.
bool in_summary(const FieldInfo &f);
// One value: the summary's value of a scalar, part or rows field (null for an array).
nlohmann::json field_json(const FieldValue &v);

// The helpers the declarations' accessors are written with.
namespace field {
// A number as the summary gives it: NaN and infinities are null.
FieldValue finite(double v);
FieldValue finite(const std::optional<double> &v);
// A value as it is (a double NaN stays a number: summary.json writes it as null, analysis.h5
// and Python keep the NaN).
FieldValue value(nlohmann::json v);
// An array of the result itself (not copied), or one made from it.
template <class T> FieldValue array(const std::vector<T> &of_result)
{
  FieldValue out;
  out.array = &of_result;
  return out;
}
FieldValue array(std::vector<double> &&made);
// A part from another table: null where `sub` is null.
template <class S> FieldValue part(const FieldTable<S> &t, const S *sub, const FieldContext &c)
{
  FieldValue v;
  if (sub) v.part = field_values(t, *sub, c);
  return v;
}
template <class S>
FieldValue part(const FieldTable<S> &t, const std::optional<S> &sub, const FieldContext &c)
{
  return part(t, sub ? &*sub : nullptr, c);
}
// A part that is left out, key and all, where `sub` is null (not asked for).
template <class S>
FieldValue part_or_omitted(const FieldTable<S> &t, const std::optional<S> &sub,
                           const FieldContext &c)
{
  FieldValue v = part(t, sub, c);
  v.omitted = !sub;
  return v;
}
template <class S>
FieldValue rows(const FieldTable<S> &t, const std::vector<S> &all, const FieldContext &c)
{
  FieldValue v;
  for (const auto &s : all) v.rows.push_back(field_values(t, s, c));
  return v;
}
} // namespace field

} // namespace sandpile
