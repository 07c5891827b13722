// The extension module sandpile._core (the package sandpile re-exports it with docstrings,
// python/sandpile/__init__.py). The library's error types become Python exceptions derived
// from ValueError whose message is the library's own, the one sandpile-analyze prints after
// "error: " (file, line, problem); std::invalid_argument is pybind11's ValueError already.
#include "bindings.hpp"

#include "io/lammps_dump.hpp"

#include <sandpile/io/hdf5_file.hpp>
#include <sandpile/series.hpp>

#ifndef SANDPILE_VERSION
#define SANDPILE_VERSION "unknown"
#endif

namespace py = pybind11;

PYBIND11_MODULE(_core, m)
{
  m.doc() = "The C++ core of the Python module sandpile (import sandpile instead).";
  m.attr("__version__") = SANDPILE_VERSION;
  py::register_exception<sandpile::SeriesError>(m, "SeriesError", PyExc_ValueError);
  py::register_exception<sandpile::DumpError>(m, "DumpError", PyExc_ValueError);
  py::register_exception<sandpile::hdf5::Hdf5Error>(m, "Hdf5Error", PyExc_ValueError);
  sandpile::python::bind_series(m);
  sandpile::python::bind_dump(m);
  sandpile::python::bind_analysis(m);
}
