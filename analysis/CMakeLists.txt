# Analysis part: the LAMMPS dump reader (sandpile::dump), the analysis library the tests use
# (sandpile::analysis) and the `sandpile-analyze` executable. The series files and the pile
# observables come from libsandpile (sandpile::series, sandpile::pile). analysis/src holds
# internal headers only: no target exports it (the tests add it to their own include path).

# --- sandpile::analysis: spectra, fits, switching, dumps, reports, plots ------------------
find_package(FFTW3 REQUIRED)
set_target_properties(FFTW3::fftw3 PROPERTIES IMPORTED_GLOBAL TRUE)
find_package(nlohmann_json 3 REQUIRED)
# gzip-compressed dumps (LAMMPS's dump custom/gz) are read through zlib (Debian zlib1g-dev).
find_package(ZLIB REQUIRED)
set_target_properties(ZLIB::ZLIB PROPERTIES IMPORTED_GLOBAL TRUE) # also used by the tests

# --- sandpile::dump: LAMMPS dump reader (plain or gzipped) and the recomputation from dumps --
# A library of its own so that the fuzz targets (tests/fuzz) build only what they read with.
add_library(sandpile_dump
  src/io/gzip_file.cpp
  src/io/line_reader.cpp
  src/io/lammps_dump.cpp
  src/io/dump_sequence.cpp
  src/io/dump_recompute.cpp)
add_library(sandpile::dump ALIAS sandpile_dump)
target_include_directories(sandpile_dump PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sandpile_dump PUBLIC sandpile::series sandpile::pile PRIVATE ZLIB::ZLIB)
sandpile_set_warnings(sandpile_dump)

add_library(sandpile_analysis
  src/spectrum/fftw_plan.cpp
  src/spectrum/spectrum.cpp
  src/fit/line_fit.cpp
  src/fit/log_bins.cpp
  src/fit/spectrum_fit.cpp
  src/fit/lorentzian_fit.cpp
  src/fit/power_law_mle.cpp
  src/fit/power_law_bootstrap.cpp
  src/fit/tail_likelihood_ratio.cpp
  src/switching/binary_series.cpp
  src/switching/waiting_time_density.cpp
  src/switching/conditional_probability.cpp
  src/avalanche/avalanches.cpp
  src/avalanche/feed_phase.cpp
  src/avalanche/outflow.cpp
  src/io/run_archive.cpp
  src/run/sampling.cpp
  src/run/run_analysis.cpp
  src/run/analysis_options.cpp
  src/sweep/sweep.cpp
  src/report/result_fields.cpp
  src/report/summary_json.cpp
  src/report/results_hdf5.cpp
  src/report/sweep_outputs.cpp
  src/plot/external_program.cpp
  src/plot/gnuplot.cpp
  src/plot/image_check.cpp
  src/plot/pile_frame.cpp
  src/plot/pile_movie.cpp
  src/plot/run_plots.cpp)
add_library(sandpile::analysis ALIAS sandpile_analysis)
target_include_directories(sandpile_analysis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sandpile_analysis
  PUBLIC sandpile::series sandpile::pile sandpile::dump FFTW3::fftw3 HDF5::HDF5
         nlohmann_json::nlohmann_json
  PRIVATE sandpile_build_info ZLIB::ZLIB)
add_dependencies(sandpile_analysis sandpile_git_commit)
target_compile_definitions(sandpile_analysis PRIVATE SANDPILE_VERSION="${SANDPILE_VERSION}")
sandpile_set_warnings(sandpile_analysis)

# --- the executable ------------------------------------------------------------------------
add_executable(sandpile-analyze src/app/main.cpp src/app/cli.cpp src/app/commands.cpp
                                src/app/help.cpp)
target_link_libraries(sandpile-analyze PRIVATE sandpile::analysis CLI11::CLI11)
target_include_directories(sandpile-analyze PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(sandpile-analyze PRIVATE SANDPILE_VERSION="${SANDPILE_VERSION}")
set_target_properties(sandpile-analyze PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
sandpile_set_warnings(sandpile-analyze)
