// The parts of the Python module sandpile._core, each binding one library: the series files
// (libsandpile's sandpile::series), the LAMMPS dumps and the pile observables (sandpile::dump,
// sandpile::pile) and the analysis (sandpile::analysis). module.cpp calls them in this order.
#pragma once

#include <pybind11/pybind11.h>

namespace sandpile::python {

void bind_series(pybind11::module_ &m);
void bind_dump(pybind11::module_ &m);
void bind_analysis(pybind11::module_ &m);

} // namespace sandpile::python
