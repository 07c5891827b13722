// The keyword options of the Python module's analysis functions (spectrum, switching,
// avalanches, analyze) as the analysis library's AnalysisOptions, through the option
// declarations sandpile-analyze reads its command line with (run/analysis_options.hpp): the
// names are its options' with '_' for '-' (segment_samples for --segment-samples), the checks
// and messages are its own, and an option not given keeps the library's default.
#pragma once

#include "run/run_analysis.hpp"

#include <pybind11/pybind11.h>

namespace sandpile::python {

// Throws ValueError (OptionError, a std::invalid_argument) for a bad value, TypeError for an
// unknown name or a value of the wrong type. None means "not given"; column=NAME sets the
// top-location column (sandpile-analyze's --column).
AnalysisOptions analysis_options_from(const pybind11::dict &options);

} // namespace sandpile::python
