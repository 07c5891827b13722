# The LAMMPS the plugin is built against and the tests run.
#
# Default: a plugin-capable LAMMPS built from Debian's source package of lammps
# (fetched at configure time by cmake/lammps-debian-source.sh into
# <build>/lammps/source, built by ExternalProject into <build>/lammps/build with
# PLUGIN, GRANULAR, MPI, shared libraries and exceptions). Both steps are done
# once and cached in the build tree; delete <build>/lammps to redo them.
#
# Own LAMMPS instead: set SANDPILE_LAMMPS_SOURCE_DIR to a LAMMPS source tree (the
# directory holding src/ and cmake/) and SANDPILE_LAMMPS_EXECUTABLE to an lmp built
# from it with the PLUGIN and GRANULAR packages. Nothing is built then.
#
# Results (also used by tests/plugin and bench/plugin):
#   SANDPILE_LMP                 cache: the lmp the tests run
#   SANDPILE_LAMMPS_HEADER_DIR   LAMMPS's src/ (lammpsplugin.h, version.h, fmt/)
#   SANDPILE_LAMMPS_VERSION_ID   e.g. 20210929, from src/version.h
#   SANDPILE_LAMMPS_LIBRARY_DIR  where the built liblammps lives (empty for own LAMMPS)
#   target sandpile_lammps_headers  INTERFACE target for plugins
#   target sandpile_lammps_build    builds LAMMPS (a no-op target for own LAMMPS)

set(SANDPILE_LAMMPS_SOURCE_DIR "" CACHE PATH
    "Own LAMMPS source tree (holding src/ and cmake/); empty: build Debian's lammps source package")
set(SANDPILE_LAMMPS_EXECUTABLE "" CACHE FILEPATH
    "lmp built from SANDPILE_LAMMPS_SOURCE_DIR with PLUGIN and GRANULAR (only with SANDPILE_LAMMPS_SOURCE_DIR)")
set(SANDPILE_LAMMPS_DEBIAN_SPEC "lammps" CACHE STRING
    "apt-get source spec of the Debian LAMMPS package to build (default: the running release's)")
set(SANDPILE_LAMMPS_DEBIAN_SUITE "" CACHE STRING
    "Debian codename to fetch the LAMMPS source from (empty: the running release)")
option(SANDPILE_LAMMPS_EXCEPTIONS "LAMMPS is built with -DLAMMPS_EXCEPTIONS (plugins must match)" ON)
set(SANDPILE_LAMMPS_SIZES "smallbig" CACHE STRING "LAMMPS integer sizes of the LAMMPS used (smallbig, bigbig, smallsmall)")

set(SANDPILE_LAMMPS_ROOT ${CMAKE_BINARY_DIR}/lammps)

if(SANDPILE_LAMMPS_SOURCE_DIR)
  # ---- own LAMMPS ----------------------------------------------------------
  set(_lmp_src ${SANDPILE_LAMMPS_SOURCE_DIR})
  if(NOT EXISTS ${_lmp_src}/src/version.h OR NOT EXISTS ${_lmp_src}/src/lammpsplugin.h)
    message(FATAL_ERROR "SANDPILE_LAMMPS_SOURCE_DIR=${_lmp_src}: no LAMMPS source tree there "
                        "(src/version.h and src/lammpsplugin.h are needed)")
  endif()
  if(NOT SANDPILE_LAMMPS_EXECUTABLE OR NOT EXISTS ${SANDPILE_LAMMPS_EXECUTABLE})
    message(FATAL_ERROR "SANDPILE_LAMMPS_SOURCE_DIR is set: set SANDPILE_LAMMPS_EXECUTABLE to the "
                        "lmp built from it (got '${SANDPILE_LAMMPS_EXECUTABLE}')")
  endif()
  set(_lmp_exe ${SANDPILE_LAMMPS_EXECUTABLE})
  set(SANDPILE_LAMMPS_LIBRARY_DIR "" CACHE INTERNAL "Directory of the liblammps this build made (empty: own LAMMPS)" FORCE)
  add_custom_target(sandpile_lammps_build)
else()
  # ---- Debian's source package, built here --------------------------------
  set(_lmp_src ${SANDPILE_LAMMPS_ROOT}/source/lammps)
  if(NOT EXISTS ${_lmp_src}/src/version.h)
    message(STATUS "Fetching Debian's LAMMPS source (${SANDPILE_LAMMPS_DEBIAN_SPEC}) into ${SANDPILE_LAMMPS_ROOT}/source")
    execute_process(
      COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/lammps-debian-source.sh ${SANDPILE_LAMMPS_ROOT}/source
              ${SANDPILE_LAMMPS_DEBIAN_SPEC} ${SANDPILE_LAMMPS_DEBIAN_SUITE}
      RESULT_VARIABLE _fetch_rc)
    if(NOT _fetch_rc EQUAL 0 OR NOT EXISTS ${_lmp_src}/src/version.h)
      message(FATAL_ERROR "Could not fetch Debian's LAMMPS source package (see the messages above). "
                          "Install dpkg-dev (scripts/install-deps.sh), or point the build at your own "
                          "LAMMPS with -DSANDPILE_LAMMPS_SOURCE_DIR=... -DSANDPILE_LAMMPS_EXECUTABLE=...")
    endif()
  endif()

  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI REQUIRED COMPONENTS CXX)
  if(SANDPILE_LAMMPS_EXCEPTIONS)
    set(_lmp_exceptions ON)
  else()
    set(_lmp_exceptions OFF)
  endif()
  set(_lmp_bin ${SANDPILE_LAMMPS_ROOT}/build)
  set(_lmp_exe ${_lmp_bin}/lmp)
  set(SANDPILE_LAMMPS_LIBRARY_DIR ${_lmp_bin} CACHE INTERNAL "Directory of the liblammps this build made (empty: own LAMMPS)" FORCE)
  include(ExternalProject)
  # The build tree's lmp keeps CMake's build RPATH (RUNPATH = ${_lmp_bin}), so it
  # loads this liblammps.so.0 and never Debian's (same soname) from liblammps0.
  # It is never installed (installing would strip that RPATH).
  if(NOT EXISTS ${SANDPILE_LAMMPS_ROOT}/stamp/sandpile_lammps_build-build)
    message(STATUS "LAMMPS will be built by the first build (about 5 minutes on 2 cores, quiet "
                   "meanwhile; logs in ${SANDPILE_LAMMPS_ROOT}/stamp/sandpile_lammps_build-*.log)")
  endif()
  ExternalProject_Add(sandpile_lammps_build
    PREFIX ${SANDPILE_LAMMPS_ROOT}
    SOURCE_DIR ${_lmp_src}/cmake
    BINARY_DIR ${_lmp_bin}
    STAMP_DIR ${SANDPILE_LAMMPS_ROOT}/stamp
    TMP_DIR ${SANDPILE_LAMMPS_ROOT}/tmp
    DOWNLOAD_COMMAND ""
    UPDATE_COMMAND ""
    PATCH_COMMAND ""
    INSTALL_COMMAND ""
    CMAKE_ARGS
      -DCMAKE_BUILD_TYPE=Release
      -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER}
      -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DBUILD_SHARED_LIBS=ON
      -DBUILD_MPI=ON
      -DBUILD_OMP=OFF
      -DLAMMPS_EXCEPTIONS=${_lmp_exceptions}
      -DLAMMPS_SIZES=${SANDPILE_LAMMPS_SIZES}
      -DPKG_PLUGIN=ON
      -DPKG_GRANULAR=ON
      # dump image (PNG, JPEG) and dump movie (through the ffmpeg executable)
      -DWITH_JPEG=ON -DWITH_PNG=ON -DWITH_FFMPEG=ON -DWITH_GZIP=ON
      # dump custom/gz and dump atom/gz (zlib), which the analysis' dump reader reads
      -DPKG_COMPRESS=ON
      -DCMAKE_SKIP_BUILD_RPATH=OFF
    BUILD_BYPRODUCTS ${_lmp_exe}
    LOG_CONFIGURE ON
    LOG_BUILD ON
    LOG_OUTPUT_ON_FAILURE ON
    USES_TERMINAL_BUILD ON)
endif()

set(SANDPILE_LAMMPS_HEADER_DIR ${_lmp_src}/src)
set(SANDPILE_LMP ${_lmp_exe} CACHE FILEPATH "The lmp the plugin tests and the demo run" FORCE)

# LAMMPS's version from version.h ("29 Sep 2021" -> 20210929) for the plugin's
# compatibility branches (newer versions also define LAMMPS_VERSION_NUMBER).
file(STRINGS ${SANDPILE_LAMMPS_HEADER_DIR}/version.h _lmp_version_line REGEX "#define LAMMPS_VERSION ")
string(REGEX MATCH "\"([0-9]+) ([A-Za-z]+) ([0-9]+)\"" _m "${_lmp_version_line}")
set(_day ${CMAKE_MATCH_1})
set(_mon ${CMAKE_MATCH_2})
set(_year ${CMAKE_MATCH_3})
set(_months Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec)
list(FIND _months "${_mon}" _mi)
if(_mi LESS 0 OR NOT _day OR NOT _year)
  message(FATAL_ERROR "Cannot read the LAMMPS version from ${SANDPILE_LAMMPS_HEADER_DIR}/version.h: '${_lmp_version_line}'")
endif()
math(EXPR _mi "${_mi} + 1")
math(EXPR SANDPILE_LAMMPS_VERSION_ID "${_year} * 10000 + ${_mi} * 100 + ${_day}")
set(SANDPILE_LAMMPS_VERSION_STRING "${_day} ${_mon} ${_year}")
# visible to the other folders (the plugin tests tell the LAMMPS versions apart)
set(SANDPILE_LAMMPS_VERSION_ID ${SANDPILE_LAMMPS_VERSION_ID} CACHE INTERNAL
    "LAMMPS version of the plugin's build, e.g. 20210929")
message(STATUS "LAMMPS for the plugin: ${SANDPILE_LAMMPS_VERSION_STRING} (${SANDPILE_LAMMPS_VERSION_ID}), lmp: ${SANDPILE_LMP}")

# Headers and compile definitions a plugin needs (after examples/plugins/LAMMPSInterfaceCXX.cmake).
if(NOT TARGET sandpile_lammps_headers)
  set(MPI_CXX_SKIP_MPICXX TRUE)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_library(sandpile_lammps_headers INTERFACE)
  target_include_directories(sandpile_lammps_headers SYSTEM INTERFACE ${SANDPILE_LAMMPS_HEADER_DIR})
  string(TOUPPER ${SANDPILE_LAMMPS_SIZES} _sizes)
  target_compile_definitions(sandpile_lammps_headers INTERFACE LAMMPS_${_sizes}
                             SANDPILE_LAMMPS_VERSION_ID=${SANDPILE_LAMMPS_VERSION_ID})
  if(SANDPILE_LAMMPS_EXCEPTIONS)
    target_compile_definitions(sandpile_lammps_headers INTERFACE LAMMPS_EXCEPTIONS)
  endif()
  target_link_libraries(sandpile_lammps_headers INTERFACE MPI::MPI_CXX)
endif()
