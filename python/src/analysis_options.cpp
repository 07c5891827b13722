// Python keyword options to AnalysisOptions, as options_from() of sandpile-analyze reads its
// command line (analysis/src/app/commands.cpp), message for message.
#include "analysis_options.hpp"

#include <map>
#include <optional>
#include <string>

namespace py = pybind11;

namespace sandpile::python {

namespace {

// The options given, by name; each is taken once, and what is left is unknown.
class Given {
public:
  explicit Given(const py::dict &options)
  {
    for (const auto &[k, v] : options)
      if (!v.is_none())
        values_[py::str(k).cast<std::string>()] = py::reinterpret_borrow<py::object>(v);
  }
  py::object take(const std::string &name)
  {
    const auto it = values_.find(name);
    if (it == values_.end()) return py::none();
    py::object v = it->second;
    values_.erase(it);
    return v;
  }
  std::optional<double> number(const std::string &name)
  {
    const py::object v = take(name);
    if (v.is_none()) return std::nullopt;
    if (py::isinstance<py::bool_>(v) ||
        !(py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)))
      throw py::type_error(name + " wants a number, got " + py::repr(v).cast<std::string>());
    return v.cast<double>();
  }
  std::optional<std::size_t> count(const std::string &name)
  {
    const py::object v = take(name);
    if (v.is_none()) return std::nullopt;
    if (py::isinstance<py::bool_>(v) || !py::isinstance<py::int_>(v))
      throw py::type_error(name + " wants an integer, got " + py::repr(v).cast<std::string>());
    if (v.cast<long long>() < 0)
      throw std::invalid_argument(name + " must be a non-negative integer, got " +
                                  py::repr(v).cast<std::string>());
    return v.cast<std::size_t>();
  }
  bool flag(const std::string &name)
  {
    const py::object v = take(name);
    if (v.is_none()) return false;
    if (!py::isinstance<py::bool_>(v))
      throw py::type_error(name + " wants True or False, got " + py::repr(v).cast<std::string>());
    return v.cast<bool>();
  }
  std::optional<std::string> text(const std::string &name)
  {
    const py::object v = take(name);
    if (v.is_none()) return std::nullopt;
    if (!py::isinstance<py::str>(v))
      throw py::type_error(name + " wants a str, got " + py::repr(v).cast<std::string>());
    return v.cast<std::string>();
  }
  // Throws TypeError naming the options nobody took.
  void check_all_taken() const
  {
    if (values_.empty()) return;
    std::string names;
    for (const auto &[k, v] : values_) names += (names.empty() ? "'" : ", '") + k + "'";
    throw py::type_error("unknown option " + names +
                         " (the options are sandpile-analyze's, with _ for -: see "
                         "help(sandpile.analyze))");
  }

private:
  std::map<std::string, py::object> values_;
};

std::string text_of(double v)
{
  return py::repr(py::float_(v)).cast<std::string>();
}

} // namespace

AnalysisOptions analysis_options_from(const py::dict &options)
{
  Given a(options);
  AnalysisOptions o;
  if (auto v = a.number("skip")) {
    if (!(*v >= 0))
      throw std::invalid_argument("skip must be >= 0 (time units to drop), got " + text_of(*v));
    o.skip = *v;
  }
  if (auto v = a.count("segments")) {
    if (*v == 0) throw std::invalid_argument("segments must be >= 1");
    o.spectrum.segments = *v;
  }
  if (auto v = a.count("segment_samples")) o.spectrum.samples_per_segment = *v;
  if (auto v = a.count("energy_segment_samples")) o.energy_samples_per_segment = *v;
  o.spectrum.hann_window = a.flag("hann");
  o.spectrum.remove_mean = a.flag("remove_mean");
  if (auto v = a.number("T")) {
    if (!(*v > 0)) throw std::invalid_argument("T must be > 0");
    o.feed_interval = *v;
  }
  if (auto v = a.number("H")) o.drop_height = *v;
  if (auto v = a.number("fmin")) o.f_min = *v;
  if (auto v = a.number("fmax")) o.f_max = *v;
  if (auto v = a.count("log_bins")) o.log_bins_per_decade = *v;
  if (auto v = a.number("median_width")) {
    if (!(*v >= 0)) throw std::invalid_argument("median_width must be >= 0");
    o.median_width = *v;
  }
  if (auto v = a.count("density_bins")) {
    if (*v == 0) throw std::invalid_argument("density_bins must be >= 1");
    o.density_bins_per_decade = *v;
  }
  if (auto v = a.number("tau_fit_min")) o.d_lsq_tau_min = *v;
  if (auto v = a.number("tau_min")) o.mle.fixed_x_min = *v;
  if (auto v = a.count("mle_min_tail")) o.mle.min_tail = *v;
  if (auto v = a.count("bootstrap")) o.mle_bootstrap.sets = *v;
  if (auto v = a.count("bootstrap_seed")) o.mle_bootstrap.seed = *v;
  if (auto v = a.count("x_bins")) {
    if (*v == 0) throw std::invalid_argument("x_bins must be >= 1");
    o.x_top_bins = *v;
  }
  if (auto v = a.number("lorentz_fmin")) o.lorentz_f_min = *v;
  if (auto v = a.number("lorentz_fmax")) o.lorentz_f_max = *v;
  if (auto v = a.text("column")) o.x_column = *v;
  if (auto v = a.number("avalanche_threshold")) {
    if (!(*v > 0)) throw std::invalid_argument("avalanche_threshold must be > 0 (energy units)");
    o.avalanche.threshold = *v;
  }
  if (auto v = a.number("avalanche_end_fraction")) {
    if (!(*v > 0 && *v <= 1))
      throw std::invalid_argument("avalanche_end_fraction must be in (0, 1]");
    o.avalanche.end_fraction = *v;
  }
  if (auto v = a.number("avalanche_merge_gap")) {
    if (!(*v >= 0)) throw std::invalid_argument("avalanche_merge_gap must be >= 0 (time units)");
    o.avalanche.merge_gap = *v;
  }
  a.check_all_taken();
  return o;
}

} // namespace sandpile::python
