// The result fields, declared once (report/result_fields.hpp), and what is rendered from them:
// docs/analysis.md's key tables are the declarations' (as docs.AnalysisOptionsAreCurrent checks
// the options), the printed summary names declared keys only, and summary.json, analysis.h5
// and the key tables hold the same keys for a real analysis.
#include "report/result_fields.hpp"
#include "report/results_hdf5.hpp"
#include "report/summary_json.hpp"
#include "run/run_analysis.hpp"

#include <sandpile/io/hdf5_file.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

namespace sandpile {
namespace {

const std::string begin_marker = "<!-- begin: the result fields (report/result_fields.cpp) -->";
const std::string end_marker = "<!-- end: the result fields -->";

std::string read_text(const std::string &path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Docs, ResultFieldTablesAreTheDeclarations)
{
  const std::string doc_path = std::string(SANDPILE_TEST_REPO) + "/docs/analysis.md";
  const std::string doc = read_text(doc_path);
  const std::string declared = "\n" + result_fields_markdown();
  const auto begin = doc.find(begin_marker + "\n");
  const auto end = doc.find(end_marker);
  const std::string documented =
      begin == std::string::npos || end == std::string::npos || end < begin
          ? std::string()
          : doc.substr(begin + begin_marker.size() + 1, end - begin - begin_marker.size() - 1);
  if (documented != declared) {
    const std::string current = std::string(SANDPILE_TEST_TMPDIR) + "/result_fields.md";
    std::filesystem::create_directories(SANDPILE_TEST_TMPDIR);
    std::ofstream(current) << begin_marker << "\n" << declared << end_marker << "\n";
    FAIL() << doc_path << "'s result fields (between the lines " << begin_marker << " and "
           << end_marker << ") differ from the declarations in "
           << "analysis/src/report/result_fields.cpp; the declarations' tables are in " << current;
  }
  // a key that is declared is in the page (the comparison above, and so this, fails if the
  // page lacks a field or names one the declarations lack)
  for (const auto &r : result_field_tables())
    for (const auto &f : r.fields)
      EXPECT_NE(documented.find("| `" + std::string(f.key) + "` |"), std::string::npos) << f.key;
}

// The keys of a table, a part's as part.key.
void declared_keys(const std::vector<FieldInfo> &fields, const std::string &prefix,
                   std::set<std::string> &out)
{
  for (const auto &f : fields) {
    out.insert(prefix + std::string(f.key));
    if (f.fields) declared_keys(f.fields(), prefix + std::string(f.key) + ".", out);
  }
}

TEST(ResultFields, ThePrintedSummaryNamesDeclaredKeysOnly)
{
  std::set<std::string> keys;
  declared_keys(infos_of(spectrum_fields()), "", keys);
  keys.insert("name"); // the spectrum's name, the key of its summary object
  const auto printed = printed_keys(spectrum_printed());
  EXPECT_GE(printed.size(), 7u);
  for (const auto &k : printed) EXPECT_TRUE(keys.count(k)) << k;
  keys.clear();
  declared_keys(infos_of(switching_fields()), "", keys);
  for (const auto &k : printed_keys(switching_printed())) EXPECT_TRUE(keys.count(k)) << k;
  keys.clear();
  declared_keys(infos_of(avalanches_fields()), "", keys);
  for (const auto &k : printed_keys(avalanches_printed())) EXPECT_TRUE(keys.count(k)) << k;
  keys.clear();
  declared_keys(infos_of(outflow_fields()), "", keys);
  for (const auto &k : printed_keys(outflow_printed())) EXPECT_TRUE(keys.count(k)) << k;
  // and a key that is not declared is refused, not printed as a blank
  EXPECT_THROW(printed_line({{"", "{no_such_key:g}"}}, nlohmann::json::object()), std::logic_error);
}

TEST(ResultFields, KeysAreUniqueAndDescribed)
{
  for (const auto &r : result_field_tables()) {
    std::set<std::string> keys;
    declared_keys(r.fields, "", keys);
    std::vector<std::string> top;
    for (const auto &f : r.fields) {
      top.emplace_back(f.key);
      EXPECT_FALSE(f.meaning.empty()) << f.key;
      EXPECT_EQ(f.fields != nullptr, f.kind == FieldKind::part || f.kind == FieldKind::rows)
          << f.key;
    }
    std::sort(top.begin(), top.end());
    EXPECT_EQ(std::adjacent_find(top.begin(), top.end()), top.end()) << r.name;
  }
}

// A spectrum with every part: a random walk plus noise, with a Lorentzian and log bins.
SpectrumResult walk_spectrum(const AnalysisOptions &o)
{
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  std::vector<double> x(40000);
  double s = 0;
  for (auto &v : x) {
    s = 0.99 * s + g(rng);
    v = s + 0.3 * g(rng);
  }
  SpectrumRequest request{"x_top", "walk", 1.0, 0, 2.0};
  request.lorentzian = true;
  return analyze_spectrum(x, request, o);
}

// The keys a result's summary object and its analysis.h5 group must hold, from its values:
// summary.json the scalars, lists and parts (not arrays, nor parts of arrays only), the group
// the scalars and null parts as attributes, the arrays and lists as datasets, the other parts
// and the rows as subgroups
// (each checked the same way).
void expect_rendered(const std::vector<FieldValue> &values, const nlohmann::json &j,
                     const hdf5::Location &g, const std::string &where)
{
  std::set<std::string> json_keys, summary_keys, attributes, datasets, subgroups;
  for (const auto &[k, v] : j.items()) json_keys.insert(k);
  for (const auto &v : values) {
    if (v.omitted) continue;
    const std::string key(v.info->key);
    if (in_summary(*v.info)) summary_keys.insert(key);
    if (v.info->kind == FieldKind::array || v.info->kind == FieldKind::list)
      datasets.insert(key);
    else if (v.info->kind == FieldKind::scalar || (v.info->kind == FieldKind::part && !v.part))
      attributes.insert(key);
    else if (v.info->kind == FieldKind::rows)
      subgroups.insert(key);
    else if (v.info->kind == FieldKind::part)
      expect_rendered(*v.part, in_summary(*v.info) ? j.at(key) : nlohmann::json::object(),
                      g.open_group(key), where + "." + key);
  }
  EXPECT_EQ(json_keys, summary_keys) << where;
  const auto a = g.attribute_names();
  const auto d = g.dataset_names();
  EXPECT_EQ(std::set<std::string>(a.begin(), a.end()), attributes) << where;
  EXPECT_EQ(std::set<std::string>(d.begin(), d.end()), datasets) << where;
  for (const auto &key : subgroups) { // rows: a column per field of the rows
    const auto columns = g.open_group(key).dataset_names();
    std::set<std::string> expected;
    for (const auto &v : values)
      if (v.info->key == key)
        for (const auto &f : v.info->fields()) expected.insert(std::string(f.key));
    EXPECT_EQ(std::set<std::string>(columns.begin(), columns.end()), expected) << where << key;
  }
}

// Every renderer holds every declared field of a real spectrum: summary.json the numbers and
// parts, analysis.h5 the numbers as attributes, the arrays as datasets and the parts as groups,
// under the same keys.
TEST(ResultFields, SummaryAndHdf5HoldEveryDeclaredFieldOfASpectrum)
{
  AnalysisOptions o;
  o.spectrum.segments = 4;
  RunResults r;
  r.spectra.push_back(walk_spectrum(o));
  const SpectrumResult &s = r.spectra.front();
  ASSERT_TRUE(s.lorentzian && s.log_binned_fit && s.long_times_fit);

  const nlohmann::json j = spectrum_json(s, o);
  std::set<std::string> json_keys, scalar_keys, dataset_keys, group_keys;
  for (const auto &[k, v] : j.items()) json_keys.insert(k);
  for (const auto &f : spectrum_fields()) {
    const std::string key(f.info.key);
    if (f.info.kind == FieldKind::array)
      dataset_keys.insert(key);
    else if (f.info.kind == FieldKind::scalar)
      scalar_keys.insert(key);
    else if (j.at(key).is_null())
      scalar_keys.insert(key); // a null part: the attribute "null"
    else
      group_keys.insert(key);
  }
  std::set<std::string> not_arrays = scalar_keys;
  not_arrays.insert(group_keys.begin(), group_keys.end());
  EXPECT_EQ(json_keys, not_arrays);
  EXPECT_EQ(j.at("alpha").get<double>(), s.fit.alpha);
  EXPECT_EQ(j.at("lorentzian").at("f_c").get<double>(), s.lorentzian->corner_frequency);

  const std::string dir = std::string(SANDPILE_TEST_TMPDIR) + "/result_fields";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/analysis.h5";
  write_results_hdf5(path, r, o, nlohmann::json::object());
  const hdf5::Location file = hdf5::open_file(path);
  const hdf5::Location g = file.open_group("spectrum").open_group("x_top");
  const auto attributes = g.attribute_names();
  const auto datasets = g.dataset_names();
  EXPECT_EQ(std::set<std::string>(attributes.begin(), attributes.end()), scalar_keys);
  EXPECT_EQ(std::set<std::string>(datasets.begin(), datasets.end()), dataset_keys);
  for (const auto &key : group_keys) {
    const hdf5::Location part = g.open_group(key);
    const auto names = part.attribute_names();
    std::set<std::string> expected;
    for (const auto &[k, v] : j.at(key).items()) expected.insert(k);
    EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), expected) << key;
  }
  expect_rendered(field_values(spectrum_fields(), s, FieldContext{o, &r}), j, g, "x_top");
  EXPECT_EQ(g.read_doubles("power"), s.spectrum.power);
  EXPECT_EQ(g.open_group("log_binned").read_doubles("fit_power"), s.log_binned_fit->fit_power);
  EXPECT_DOUBLE_EQ(std::stod(g.read_attribute("alpha")), s.fit.alpha);
}

// The same for every result of a committed archive's analysis (the workflow's options).
TEST(ResultFields, SummaryAndHdf5HoldEveryDeclaredFieldOfAnArchivedRun)
{
  const std::string archive =
      std::string(SANDPILE_TEST_REPO) + "/results/dem_truncate_continuous/T20_H20_s1_M4/archive";
  AnalysisOptions o;
  o.spectrum.segments = 4;
  const RunInput in = load_run(archive + "/run.top.h5", archive + "/run.energy.h5", o);
  const RunResults r = analyze_run(in, o);
  ASSERT_TRUE(r.switching && r.switching->mle && r.switching->mle_bootstrap);
  const nlohmann::json summary = run_summary_json(r, o, nlohmann::json::object());
  const std::string dir = std::string(SANDPILE_TEST_TMPDIR) + "/result_fields";
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/archived.h5";
  write_results_hdf5(path, r, o, summary);
  const hdf5::Location file = hdf5::open_file(path);
  const FieldContext c{o, &r};
  for (const auto &s : r.spectra)
    expect_rendered(field_values(spectrum_fields(), s, c), summary.at("spectrum").at(s.name),
                    file.open_group("spectrum").open_group(s.name), s.name);
  expect_rendered(field_values(switching_fields(), *r.switching, c), summary.at("switching"),
                  file.open_group("switching"), "switching");
  ASSERT_TRUE(r.conditional);
  expect_rendered(field_values(conditional_fields(), *r.conditional, c), summary.at("conditional"),
                  file.open_group("conditional"), "conditional");
  ASSERT_TRUE(r.avalanches && r.outflow && r.outflow->start_phase);
  expect_rendered(field_values(avalanches_fields(), *r.avalanches, c), summary.at("avalanches"),
                  file.open_group("avalanches"), "avalanches");
  expect_rendered(field_values(outflow_fields(), *r.outflow, c), summary.at("outflow_avalanches"),
                  file.open_group("outflow_avalanches"), "outflow_avalanches");
  EXPECT_EQ(file.open_group("outflow_avalanches").open_group("events").read_doubles("size"),
            r.outflow->sizes);
  EXPECT_EQ(summary.at("outflow_avalanches").at("merge_gap_scan").size(), r.outflow->scan.size());
  EXPECT_EQ(
      file.open_group("outflow_avalanches").open_group("merge_gap_scan").read_doubles("size_mean"),
      [&] {
        std::vector<double> v;
        for (const auto &row : r.outflow->scan) v.push_back(row.mean_size);
        return v;
      }());
  EXPECT_EQ(summary.at("avalanches").at("T_a").at("mean").get<double>(), r.avalanches->T_a.mean);
  // the rows: a list of objects in summary.json, a group of columns in analysis.h5
  const hdf5::Location bins = file.open_group("conditional").open_group("bins");
  EXPECT_EQ(bins.read_doubles("P"), r.conditional->probability);
  EXPECT_EQ(bins.read_doubles("x_top"), r.conditional->bin_centre);
  ASSERT_EQ(summary.at("conditional").at("bins").size(), r.conditional->count.size());
  EXPECT_EQ(summary.at("conditional").at("bins").at(3).at("count").get<long>(),
            r.conditional->count[3]);
  EXPECT_EQ(summary.at("switching").at("D_mle").get<double>(), -r.switching->mle->exponent);
  EXPECT_EQ(summary.at("switching").at("alpha_K").get<double>(), r.find("K")->fit.alpha);
  // the printed lines are the summary's numbers
  const std::string line = printed_line(switching_printed(), summary.at("switching"));
  char expected[64];
  std::snprintf(expected, sizeof expected, "D_mle = %.3f", -r.switching->mle->exponent);
  EXPECT_NE(line.find(expected), std::string::npos) << line;
}

} // namespace
} // namespace sandpile
