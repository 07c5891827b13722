// nlohmann::json to Python objects, paths from Python objects and the finiteness of arrays
// (to_python.hpp).
#include "to_python.hpp"

#include <cmath>
#include <stdexcept>

namespace py = pybind11;

namespace sandpile::python {

py::object to_python(const nlohmann::json &j)
{
  switch (j.type()) {
  case nlohmann::json::value_t::null:
    return py::none();
  case nlohmann::json::value_t::boolean:
    return py::bool_(j.get<bool>());
  case nlohmann::json::value_t::number_integer:
    return py::int_(j.get<std::int64_t>());
  case nlohmann::json::value_t::number_unsigned:
    return py::int_(j.get<std::uint64_t>());
  case nlohmann::json::value_t::number_float:
    return py::float_(j.get<double>());
  case nlohmann::json::value_t::string:
    return py::str(j.get<std::string>());
  case nlohmann::json::value_t::array: {
    py::list out;
    for (const auto &v : j) out.append(to_python(v));
    return std::move(out);
  }
  case nlohmann::json::value_t::object: {
    py::dict out;
    for (const auto &[k, v] : j.items()) out[py::str(k)] = to_python(v);
    return std::move(out);
  }
  default: // binary and discarded values: the summaries hold none
    throw std::invalid_argument("summary holds a value Python cannot represent");
  }
}

bool is_path(py::handle obj)
{
  return py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) ||
         py::hasattr(obj, "__fspath__");
}

std::string path_string(py::handle path)
{
  const py::object s = py::module_::import("os").attr("fsdecode")(path);
  return s.cast<std::string>();
}

void require_finite(const double *v, std::size_t n, const std::string &what)
{
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(v[i])) continue;
    const char *value = std::isnan(v[i]) ? "NaN" : v[i] > 0 ? "inf" : "-inf";
    throw std::invalid_argument(what + " [" + std::to_string(i) + "] is " + value +
                                " (the values must be finite numbers, as in a series file)");
  }
}

} // namespace sandpile::python
