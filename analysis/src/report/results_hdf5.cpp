// analysis.h5: every array of an analysis, the summary's numbers as attributes.
#include "report/results_hdf5.hpp"

#include "report/result_fields.hpp"
#include "switching/binary_series.hpp"

#include <sandpile/io/atomic_output.hpp>
#include <sandpile/io/hdf5_file.hpp>

#include <algorithm>
#include <cmath>
#include <variant>

namespace sandpile {

namespace {

void write_attribute(const hdf5::Location &loc, const std::string &key, const nlohmann::json &v)
{
  if (v.is_number())
    loc.write_attribute(key, v.get<double>());
  else if (v.is_string())
    loc.write_attribute(key, v.get<std::string>());
  else if (v.is_boolean())
    loc.write_attribute(key, std::string(v.get<bool>() ? "true" : "false"));
  else if (v.is_null())
    loc.write_attribute(key, std::string("null"));
}

// A result's fields (report/result_fields.hpp) into its group: scalars as attributes (numbers as
// float64, flags as "true"/"false", null as "null"), arrays as datasets, parts as subgroups (a
// part that is null as the attribute "null").
void write_fields(const hdf5::Location &loc, const std::vector<FieldValue> &values)
{
  for (const auto &v : values) {
    if (v.omitted) continue;
    const std::string key(v.info->key);
    switch (v.info->kind) {
    case FieldKind::scalar:
      write_attribute(loc, key, v.scalar);
      break;
    case FieldKind::list: // counts
      loc.write(key, v.scalar.get<std::vector<long>>());
      break;
    case FieldKind::array:
      std::visit([&](const auto &a) { loc.write(key, array_values(a)); }, v.array);
      break;
    case FieldKind::part:
      if (v.part)
        write_fields(loc.create_group(key), *v.part);
      else
        write_attribute(loc, key, nullptr);
      break;
    case FieldKind::rows: { // a subgroup of columns, one dataset per field of the rows
      const hdf5::Location g = loc.create_group(key);
      for (std::size_t i = 0; i < v.info->fields().size(); ++i) {
        const FieldInfo &column = v.info->fields()[i];
        bool integers = true;
        for (const auto &row : v.rows) integers = integers && row[i].scalar.is_number_integer();
        std::vector<double> reals;
        std::vector<long> counts;
        for (const auto &row : v.rows) {
          const nlohmann::json &x = row[i].scalar;
          if (integers)
            counts.push_back(x.get<long>());
          else
            reals.push_back(x.is_number() ? x.get<double>() : std::nan(""));
        }
        if (integers && !v.rows.empty())
          g.write(std::string(column.key), counts);
        else
          g.write(std::string(column.key), reals);
      }
      break;
    }
    }
  }
}

} // namespace

void write_results_hdf5(const std::string &path, const RunResults &r,
                        const AnalysisOptions &options, const nlohmann::json &summary)
{
  const FieldContext context{options, &r};
  AtomicOutput out(path);
  try {
    hdf5::Location file = hdf5::create_file(out.temporary_path());
    // Run parameters; a key repeated in the input keeps its first value (attribute names are
    // unique in HDF5), T and H are written as numbers below, and so is the analysis' --skip.
    std::vector<std::string> seen = {"T", "H", "sandpile_analyze_version", "skip"};
    for (const auto &[k, v] : r.parameters)
      if (std::find(seen.begin(), seen.end(), k) == seen.end()) {
        file.write_attribute(k, v);
        seen.push_back(k);
      }
    if (r.feed_interval) file.write_attribute("T", *r.feed_interval);
    if (r.drop_height) file.write_attribute("H", *r.drop_height);
    file.write_attribute("sandpile_analyze_version",
                         summary.value("sandpile_analyze_version", std::string("unknown")));
    if (summary.contains("inputs") && summary["inputs"].contains("skip"))
      file.write_attribute("skip", summary["inputs"]["skip"].get<double>());
    if (!r.spectra.empty()) {
      const auto group = file.create_group("spectrum");
      for (const auto &s : r.spectra)
        write_fields(group.create_group(s.name), field_values(spectrum_fields(), s, context));
    }
    if (r.switching)
      write_fields(file.create_group("switching"),
                   field_values(switching_fields(), *r.switching, context));
    if (r.avalanches)
      write_fields(file.create_group("avalanches"),
                   field_values(avalanches_fields(), *r.avalanches, context));
    if (r.outflow)
      write_fields(file.create_group("outflow_avalanches"),
                   field_values(outflow_fields(), *r.outflow, context));
    if (r.conditional)
      write_fields(file.create_group("conditional"),
                   field_values(conditional_fields(), *r.conditional, context));
    file.close(); // written here, checked (a full disk shows here)
  } catch (const hdf5::Hdf5Error &e) {
    throw std::runtime_error(out.named(e.what()));
  }
  out.commit();
}

} // namespace sandpile
