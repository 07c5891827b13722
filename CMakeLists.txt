cmake_minimum_required(VERSION 3.16)
project(sandpile VERSION 0.1.0 DESCRIPTION "Fluctuations of the top of a sandpile: LAMMPS plugin, reference DEM, analysis"
        LANGUAGES C CXX)

option(SANDPILE_FUZZ "Build the libFuzzer targets of tests/fuzz, everything instrumented with \
ASan and UBSan (clang only; a tree of its own, see docs/hardening.md)" OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  if(SANDPILE_FUZZ)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  else()
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(SANDPILE_WITH_LAMMPS "Build the LAMMPS plugin, the inputs' demo and their tests" ON)
option(SANDPILE_BUILD_TESTS "Build the Google Test suite (run with ctest)" ON)
option(SANDPILE_BUILD_BENCH "Build the benchmarks under bench/" ON)
option(SANDPILE_WERROR "Treat compiler warnings as errors" OFF)
option(SANDPILE_PYTHON "Build the Python module sandpile (pybind11; skipped with a message if \
pybind11 or Python's development files are not found; docs/python.md)" ON)
set(SANDPILE_SANITIZE "" CACHE STRING "Build everything with these sanitizers, e.g. \
address,undefined (a tree of its own: scripts/sanitize.sh, docs/hardening.md#sanitizers)")

include(Warnings)
include(Sanitizers)
if(SANDPILE_FUZZ)
  include(Fuzzing)
endif()

# Version string written into every output file's parameters.
set(SANDPILE_VERSION ${PROJECT_VERSION})

# The git commit the programs are built from, written into every output file's parameters
# (engine_commit) so a result can be traced to its code. Regenerated at every build.
set(SANDPILE_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(sandpile_git_commit ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DOUT=${SANDPILE_GENERATED_DIR}/sandpile_git_commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${SANDPILE_GENERATED_DIR}/sandpile_git_commit.hpp
  COMMENT "Recording the git commit of the build")
add_library(sandpile_build_info INTERFACE)
target_include_directories(sandpile_build_info INTERFACE ${SANDPILE_GENERATED_DIR})

# Both executables parse their command lines with CLI11 (header-only, Debian libcli11-dev).
find_package(CLI11 2 REQUIRED)

add_subdirectory(libsandpile)
add_subdirectory(analysis)
add_subdirectory(reference-dem)
if(SANDPILE_WITH_LAMMPS)
  add_subdirectory(lammps-plugin)
endif()
if(SANDPILE_PYTHON)
  add_subdirectory(python)
endif()

if(SANDPILE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(TARGET sandpile_python)
    add_subdirectory(tests/python)
  endif()
endif()
if(SANDPILE_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(SANDPILE_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# cmake --install and cpack -G DEB (docs/install.md, "Install"), with their tests (tests/install).
include(Install)
include(Package)
