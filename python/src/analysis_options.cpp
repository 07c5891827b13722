// Python keywords to AnalysisOptions through the analysis library's option declarations
// (run/analysis_options.hpp), the ones sandpile-analyze reads its command line with: a keyword
// is an option's name with '_' for '-', and its value goes to that option's own setter as the
// command line's text would, so the checks and the messages are the command line's.
#include "analysis_options.hpp"

#include "run/analysis_options.hpp"

#include <sandpile/number.hpp>

#include <string>

namespace py = pybind11;

namespace sandpile::python {

namespace {

std::string text_of(py::handle v)
{
  return py::repr(v).cast<std::string>();
}

// A number as the command line would give it: an int in decimal, a float in the shortest text
// that reads back to the same double (sandpile/number.hpp), so the setter gets the very value.
std::string option_text(const std::string &keyword, py::handle value)
{
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
    throw py::type_error(keyword + " wants a number, got " + text_of(value));
  if (py::isinstance<py::int_>(value)) return py::str(value).cast<std::string>();
  return format_number(value.cast<double>());
}

} // namespace

AnalysisOptions analysis_options_from(const py::dict &options)
{
  AnalysisOptions o;
  for (const auto &[key, value] : options) {
    if (value.is_none()) continue;
    const std::string keyword = py::str(key).cast<std::string>();
    if (keyword == "column") { // the top-location column of all and switching, not an option
      if (!py::isinstance<py::str>(value))
        throw py::type_error("column wants a str, got " + text_of(value));
      o.x_column = value.cast<std::string>();
      continue;
    }
    std::string name = keyword;
    for (char &c : name)
      if (c == '_') c = '-';
    const OptionDecl *option = find_analysis_option(name);
    if (option == nullptr || keyword.find('-') != std::string::npos)
      throw py::type_error("unknown option '" + keyword +
                           "' (the options are sandpile-analyze's, with _ for -: see "
                           "help(sandpile.analyze))");
    if (option->value == nullptr) { // a switch: True sets it, False leaves the default (off)
      if (!py::isinstance<py::bool_>(value))
        throw py::type_error(keyword + " wants True or False, got " + text_of(value));
      if (value.cast<bool>()) option->set(o, "");
      continue;
    }
    option->set(o, option_text(keyword, value));
  }
  return o;
}

} // namespace sandpile::python
