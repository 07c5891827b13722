# The Python module's tests (pytest, Debian python3-pytest), one ctest per test file, labelled
# python: the module against sandpile-analyze on the same files, series round trips through
# numpy, dumps and the pile rule, bad input, the module installed by cmake --install and by pip (pyproject.toml). Run with `ctest -L python` (or -R python).
execute_process(COMMAND ${SANDPILE_PYTHON_EXECUTABLE} -c "import h5py, numpy, pytest, scipy.signal"
                RESULT_VARIABLE _sandpile_pytest_missing OUTPUT_QUIET ERROR_QUIET)
if(_sandpile_pytest_missing)
  message(FATAL_ERROR "${SANDPILE_PYTHON_EXECUTABLE} cannot import h5py, numpy, pytest and scipy, "
                      "which the Python module's tests need: install them with "
                      "scripts/install-deps.sh "
                      "(Debian python3-h5py, python3-numpy, python3-pytest, python3-scipy), or configure with "
                      "-DSANDPILE_PYTHON=OFF")
endif()

# The lmp of the build (test_dump.py reads the dumps it writes), when the build has LAMMPS.
set(_lmp "")
if(SANDPILE_WITH_LAMMPS AND SANDPILE_LMP)
  set(_lmp ";SANDPILE_LMP=${SANDPILE_LMP};OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# pytest makes each file's --basetemp afresh (its parent must exist).
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)
foreach(name Series Dump Analysis Errors Install Stubs Pip)
  string(TOLOWER ${name} part)
  add_test(NAME python.${name}
           COMMAND ${SANDPILE_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${part}.py
                   --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp/${part})
  set_tests_properties(python.${name} PROPERTIES LABELS python TIMEOUT 600
    ENVIRONMENT "PYTHONPATH=${SANDPILE_PYTHON_PATH};PYTHONDONTWRITEBYTECODE=1;\
SANDPILE_ANALYZE=$<TARGET_FILE:sandpile-analyze>;SANDPILE_DEM=$<TARGET_FILE:sandpile-dem>;\
SANDPILE_CMAKE=${CMAKE_COMMAND};SANDPILE_BUILD_DIR=${CMAKE_BINARY_DIR};\
SANDPILE_PYTHON_INSTALL_DIR=${SANDPILE_PYTHON_INSTALL_DIR}${_lmp}")
endforeach()

# The tests compare the module with the programs of the same build, down to the commit in
# summary.json: building the module brings them up to date too.
add_dependencies(sandpile_python sandpile-analyze sandpile-dem)
