// The options of the analysis functions of the Python module (spectrum, switching,
// avalanches, analyze) into the analysis library's AnalysisOptions. The names are
// sandpile-analyze's options with '_' for '-' (segment_samples for --segment-samples), the
// checks and messages are the command line's, and an option not given keeps the library's
// default (AnalysisOptions' own initialisers): no default is written twice.
#pragma once

#include "run/run_analysis.hpp"

#include <pybind11/pybind11.h>

namespace sandpile::python {

// Throws ValueError (std::invalid_argument) for a bad value, TypeError for an unknown name or
// a value of the wrong type. None means "not given".
AnalysisOptions analysis_options_from(const pybind11::dict &options);

} // namespace sandpile::python
