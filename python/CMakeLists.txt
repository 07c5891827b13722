# The Python module `sandpile` (docs/python.md): a pybind11 layer over libsandpile and the
# analysis library, nothing computed here that they do not compute. The package is assembled
# in ${CMAKE_BINARY_DIR}/python/sandpile (__init__.py and the extension _core), so that
# PYTHONPATH=${CMAKE_BINARY_DIR}/python imports it from the build tree.
#
# Python is Debian's /usr/bin/python3 unless Python3_EXECUTABLE says otherwise: the one that
# scripts/install-deps.sh gives python3-numpy, python3-pytest and python3-pybind11 (a python3
# found first on PATH, e.g. a pyenv one, may have none of them).
# A sanitized or fuzzing tree instruments every object: an interpreter without the sanitizer
# runtimes cannot load such a module, so those trees go without it.
if(SANDPILE_SANITIZE OR SANDPILE_FUZZ)
  message(STATUS "SANDPILE_SANITIZE / SANDPILE_FUZZ: the Python module sandpile is not built")
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
      "Python interpreter of the module sandpile and its tests")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Python 3 development files or pybind11 not found: the Python module sandpile "
                 "is not built (scripts/install-deps.sh installs python3-dev and pybind11-dev; "
                 "-DSANDPILE_PYTHON=OFF skips it without this message)")
  return()
endif()
message(STATUS "Python module sandpile: Python ${Python3_VERSION} (${Python3_EXECUTABLE}), "
               "pybind11 ${pybind11_VERSION}")

# The module is a shared object: the static libraries it links must be position independent.
set_target_properties(sandpile_analysis sandpile_dump PROPERTIES POSITION_INDEPENDENT_CODE ON)

# NO_EXTRAS: no link-time optimisation (the libraries it links are not built for it) and no
# stripping.
set(SANDPILE_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/sandpile)
pybind11_add_module(sandpile_python MODULE NO_EXTRAS
  src/module.cpp
  src/to_python.cpp
  src/series_binding.cpp
  src/dump_binding.cpp
  src/analysis_options.cpp
  src/analysis_binding.cpp)
target_include_directories(sandpile_python PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src
                                                   ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(sandpile_python PRIVATE sandpile::analysis sandpile::dump sandpile::series
                                              sandpile::pile)
target_compile_definitions(sandpile_python PRIVATE SANDPILE_VERSION="${SANDPILE_VERSION}")
set_target_properties(sandpile_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${SANDPILE_PYTHON_PACKAGE_DIR})
sandpile_set_warnings(sandpile_python)
configure_file(sandpile/__init__.py ${SANDPILE_PYTHON_PACKAGE_DIR}/__init__.py COPYONLY)
# the type stubs (PEP 561: __init__.pyi, and py.typed to say the package has them)
configure_file(sandpile/__init__.pyi ${SANDPILE_PYTHON_PACKAGE_DIR}/__init__.pyi COPYONLY)
configure_file(sandpile/py.typed ${SANDPILE_PYTHON_PACKAGE_DIR}/py.typed COPYONLY)

# Where the tests find the package and the interpreter that runs them.
set(SANDPILE_PYTHON_PATH ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(SANDPILE_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

# cmake --install: the package where the interpreter looks for it in the install prefix, by
# its sysconfig at configure time, relative to CMAKE_INSTALL_PREFIX: the scheme pip uses for a
# prefix install (Debian's posix_local: /usr/local/lib/python3.X/dist-packages for /usr/local),
# Debian's deb_system for /usr (lib/python3/dist-packages, the .deb's), else posix_prefix
# (lib/python3.X/site-packages, where a Python installed in that prefix looks).
# SANDPILE_PYTHON_INSTALL_DIR overrides it; any other Python imports the package with that
# directory on PYTHONPATH.
set(_sandpile_site_code [=[
import os, sys, sysconfig
prefix = os.path.normpath(os.path.abspath(sys.argv[1]))
names = sysconfig.get_scheme_names()
own = {"base": prefix, "platbase": prefix}
if "deb_system" in names and prefix == sys.base_prefix:
    path = sysconfig.get_path("platlib", "deb_system", vars=own)
elif "posix_local" in names and prefix == os.path.join(sys.base_prefix, "local"):
    path = sysconfig.get_path("platlib", "posix_local")
else:
    path = sysconfig.get_path("platlib", "posix_prefix", vars=own)
print(os.path.relpath(path, prefix))
]=])
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c "${_sandpile_site_code}" "${CMAKE_INSTALL_PREFIX}"
  OUTPUT_VARIABLE _sandpile_site OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE _sandpile_site_status ERROR_VARIABLE _sandpile_site_error)
if(NOT _sandpile_site_status EQUAL 0 OR NOT _sandpile_site)
  message(WARNING "${Python3_EXECUTABLE}: its sysconfig gave no install directory for the prefix "
                  "${CMAKE_INSTALL_PREFIX} (${_sandpile_site_error}); the module goes to "
                  "lib/python3.X/site-packages")
  set(_sandpile_site lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages)
endif()
set(SANDPILE_PYTHON_INSTALL_DIR ${_sandpile_site} CACHE STRING
    "Where cmake --install puts the Python package sandpile, relative to the prefix (default: \
the interpreter's sysconfig for CMAKE_INSTALL_PREFIX)")
message(STATUS "Python module sandpile: cmake --install puts it in "
               "<prefix>/${SANDPILE_PYTHON_INSTALL_DIR}")
install(TARGETS sandpile_python LIBRARY DESTINATION ${SANDPILE_PYTHON_INSTALL_DIR}/sandpile
        COMPONENT python)
install(FILES sandpile/__init__.py sandpile/__init__.pyi sandpile/py.typed
        DESTINATION ${SANDPILE_PYTHON_INSTALL_DIR}/sandpile
        COMPONENT python)
set(SANDPILE_PYTHON_INSTALL_DIR ${SANDPILE_PYTHON_INSTALL_DIR} PARENT_SCOPE)
