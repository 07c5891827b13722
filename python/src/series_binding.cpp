// sandpile.Series, read_series and write_series: libsandpile's time-series files (SPEC
// section 5, text or HDF5) as numpy columns. The columns of a Series are views of its own
// storage (no copy); a Series made from Python arrays copies them once.
#include "bindings.hpp"
#include "to_python.hpp"

#include <sandpile/number.hpp>
#include <sandpile/series.hpp>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace py = pybind11;

namespace sandpile::python {

namespace {

using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;

// A parameter value as the files hold it: a str as it is, a number in the project's one number
// format (sandpile/number.hpp: the shortest text that reads back to the same double).
std::string parameter_text(const std::string &key, py::handle value)
{
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::bool_>(value))
    throw py::type_error("parameter '" + key + "': a bool is not a parameter value (give a str)");
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  if (py::isinstance<py::float_>(value)) return format_number(value.cast<double>());
  throw py::type_error("parameter '" + key + "': give a str or a number, not " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

std::vector<std::pair<std::string, std::string>> parameters_from(py::handle parameters)
{
  std::vector<std::pair<std::string, std::string>> out;
  if (parameters.is_none()) return out;
  for (const auto &[key, value] : parameters.cast<py::dict>()) {
    const std::string k = py::str(key).cast<std::string>();
    out.emplace_back(k, parameter_text(k, value));
  }
  return out;
}

// A Series from a mapping name -> 1-D array-like (in the mapping's order) and parameters.
Series series_from(const py::dict &columns, py::handle parameters)
{
  Series s;
  for (const auto &[key, value] : columns) {
    const std::string name = py::str(key).cast<std::string>();
    const auto a = Doubles::ensure(value);
    if (!a) throw py::type_error("column '" + name + "' is not an array of numbers");
    if (a.ndim() != 1)
      throw std::invalid_argument("column '" + name + "' has " + std::to_string(a.ndim()) +
                                  " dimensions, not 1");
    require_finite(a.data(), static_cast<std::size_t>(a.size()), "column '" + name + "'");
    s.names.push_back(name);
    s.columns.emplace_back(a.data(), a.data() + a.size());
    if (s.columns.back().size() != s.columns.front().size())
      throw std::invalid_argument("column '" + name + "' has " + std::to_string(a.size()) +
                                  " values, column '" + s.names.front() + "' " +
                                  std::to_string(s.columns.front().size()));
  }
  s.parameters = parameters_from(parameters);
  return s;
}

py::dict parameters_dict(const Series &s)
{
  py::dict d;
  for (const auto &[k, v] : s.parameters) d[py::str(k)] = py::str(v);
  return d;
}

// What read_series would refuse in the file written (both formats): a series of no columns or
// no rows; a column name that is empty or holds whitespace (the text header splits there) or a
// '/' (an HDF5 group path). The values are finite already (series_from, read_series).
void require_writable(const Series &s, const std::string &path)
{
  if (s.names.empty()) throw SeriesError(path + ": no columns to write");
  if (s.rows() == 0)
    throw SeriesError(path + ": no rows to write (read_series refuses a series without data rows)");
  for (const auto &name : s.names)
    if (name.empty() || name.find_first_of(" \t\r\n\v\f/") != std::string::npos)
      throw SeriesError(path + ": column name '" + name +
                        "' is empty or holds whitespace or '/' (it would not read back)");
}

std::string describe(const Series &s)
{
  std::string names;
  for (const auto &n : s.names) names += (names.empty() ? "" : " ") + n;
  return "<sandpile.Series " + (s.source.empty() ? std::string("(in memory)") : s.source) + ": " +
         std::to_string(s.rows()) + " rows of " + names + ">";
}

} // namespace

void bind_series(py::module_ &m)
{
  py::class_<Series>(m, "Series",
                     R"(A time series: named columns of float64 of one length, and parameters.

Series(columns, parameters=None) makes one from a mapping name -> 1-D array (copied once);
read_series(path) reads one from a file. As a table of rows by columns (as pandas' DataFrame):
len(s) is the number of rows, iter(s) gives the column names in order, "x_top" in s asks for
a column, s["x_top"] is that column (a numpy view of the Series' own storage, no copy), and
numpy.asarray(s) is a new rows x columns float64 array, the columns in the order of s.names.
s.parameters is a dict of str (the '# key: value' lines or the HDF5 attributes).)")
      .def(py::init([](const py::dict &columns, py::object parameters) {
             return series_from(columns, parameters);
           }),
           py::arg("columns"), py::arg("parameters") = py::none())
      .def_property_readonly("names", [](const Series &s) { return s.names; })
      .def_property(
          "parameters", &parameters_dict,
          [](Series &s, py::object parameters) { s.parameters = parameters_from(parameters); })
      .def_property_readonly("columns",
                             [](py::object self) {
                               const Series &s = self.cast<const Series &>();
                               py::dict d;
                               for (std::size_t c = 0; c < s.names.size(); ++c)
                                 d[py::str(s.names[c])] = array_view(s.columns[c], self);
                               return d;
                             })
      .def_readonly("source", &Series::source)
      .def_property_readonly("rows", &Series::rows)
      .def("__len__", &Series::rows)
      .def("__contains__", &Series::has)
      .def("__iter__", [](const Series &s) { return py::iter(py::cast(s.names)); })
      .def(
          "__array__",
          [](const Series &s, py::object dtype, py::object /*copy*/) {
            const auto rows = static_cast<py::ssize_t>(s.rows());
            const auto cols = static_cast<py::ssize_t>(s.names.size());
            py::array_t<double> out({rows, cols});
            auto a = out.mutable_unchecked<2>();
            for (py::ssize_t c = 0; c < cols; ++c)
              for (py::ssize_t r = 0; r < rows; ++r)
                a(r, c) = s.columns[static_cast<std::size_t>(c)][static_cast<std::size_t>(r)];
            if (dtype.is_none()) return py::object(out);
            return out.attr("astype")(dtype);
          },
          py::arg("dtype") = py::none(), py::arg("copy") = py::none())
      .def("__getitem__",
           [](py::object self, const std::string &name) {
             return array_view(self.cast<const Series &>().column(name), self);
           })
      .def("__repr__", &describe);

  m.def(
      "read_series", [](py::handle path) { return read_series(path_string(path)); },
      py::arg("path"));
  m.def(
      "write_series",
      [](py::handle path, py::handle data, py::object parameters) {
        const std::string file = path_string(path);
        if (py::isinstance<Series>(data)) {
          const Series &given = data.cast<const Series &>();
          require_writable(given, file);
          if (parameters.is_none()) return write_series(file, given);
          Series s = given;
          s.parameters = parameters_from(parameters);
          return write_series(file, s);
        }
        const Series s = series_from(data.cast<py::dict>(), parameters);
        require_writable(s, file);
        write_series(file, s);
      },
      py::arg("path"), py::arg("data"), py::arg("parameters") = py::none());
}

} // namespace sandpile::python
