// Conversions from the libraries' C++ values to Python ones: numpy arrays that view or take
// over a std::vector's storage (no copy), and nlohmann::json (the summary the analysis writes)
// as nested dicts, lists, floats, ints, bools, str and None.
#pragma once

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace sandpile::python {

// A 1-D array over v's storage, kept alive by `owner` (the Python object that holds v).
template <class T> pybind11::array_t<T> array_view(const std::vector<T> &v, pybind11::handle owner)
{
  return pybind11::array_t<T>({v.size()}, {sizeof(T)}, v.data(), owner);
}

// A 1-D array that takes over v's storage (freed with the array).
template <class T> pybind11::array_t<T> array_from(std::vector<T> &&v)
{
  auto *owned = new std::vector<T>(std::move(v));
  pybind11::capsule free_with_array(owned,
                                    [](void *p) { delete static_cast<std::vector<T> *>(p); });
  return pybind11::array_t<T>({owned->size()}, {sizeof(T)}, owned->data(), free_with_array);
}

// A copy of v as a 1-D array (for values that live in a temporary result).
template <class T> pybind11::array_t<T> array_copy(const std::vector<T> &v)
{
  return array_from(std::vector<T>(v));
}

pybind11::object to_python(const nlohmann::json &j);

// `path` as a string: str, bytes or any os.PathLike (through os.fspath).
std::string path_string(pybind11::handle path);

// True for a str, bytes or os.PathLike: something path_string accepts.
bool is_path(pybind11::handle obj);

// Throws std::invalid_argument (ValueError) naming the first value of v[0..n) that is not
// finite, as NaN, inf or -inf, and its index: "<what> [10] is NaN (...)". The files refuse such
// values (read_series), and the analysis would report them as something else.
void require_finite(const double *v, std::size_t n, const std::string &what);

} // namespace sandpile::python
