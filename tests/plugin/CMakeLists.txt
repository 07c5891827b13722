# Plugin tests: each test writes a small LAMMPS input, runs the real lmp with the real
# sandpile plugin (1 or 2 MPI ranks) and checks its output against values computed here.
if(NOT SANDPILE_WITH_LAMMPS)
  return()
endif()
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PNG REQUIRED)

add_executable(test_plugin
  lmp_run.cpp
  test_feed.cpp
  test_top.cpp
  test_parallel_restart.cpp
  test_restart.cpp
  test_errors.cpp
  test_input.cpp
  test_image.cpp
  test_dump_header.cpp)
# sandpile::rules (header-only): the series' column schema the LAMMPS input's files must follow
target_link_libraries(test_plugin PRIVATE sandpile::series sandpile::dump sandpile::rules GTest::gtest_main
                                          PNG::PNG)
# the dump reader's header (lmp_run.hpp): analysis/src is the analysis' own, not exported
target_include_directories(test_plugin PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)
target_compile_definitions(test_plugin PRIVATE
  SANDPILE_TEST_LMP="${SANDPILE_LMP}"
  SANDPILE_TEST_PLUGIN="${SANDPILE_PLUGIN}"
  SANDPILE_TEST_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  SANDPILE_TEST_INPUTS="${PROJECT_SOURCE_DIR}/inputs"
  SANDPILE_TEST_RESULTS="${PROJECT_SOURCE_DIR}/results"
  SANDPILE_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SANDPILE_TEST_LAMMPS_VERSION_ID=${SANDPILE_LAMMPS_VERSION_ID}
  SANDPILE_TEST_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/work"
  # a pile for a LAMMPS that cannot read the campaign's restart files: the reference DEM's
  # LAMMPS data file of a committed pile, made a restart by bench/reference-dem/lammps-pile.in
  SANDPILE_TEST_DEM="$<TARGET_FILE:sandpile-dem>"
  SANDPILE_TEST_LAMMPS_PILE_INPUT="${PROJECT_SOURCE_DIR}/bench/reference-dem/lammps-pile.in")
add_dependencies(test_plugin ${SANDPILE_PLUGIN_TARGET} sandpile-dem)
sandpile_set_warnings(test_plugin)

# OpenMPI refuses to run as root without these (CI runs as root); --oversubscribe is
# passed by the tests themselves.
gtest_discover_tests(test_plugin
  TEST_PREFIX "plugin."
  DISCOVERY_TIMEOUT 60
  PROPERTIES ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;SANDPILE_VERSION=${SANDPILE_VERSION}"
             LABELS plugin TIMEOUT 300)

# inputs/sandpile.in on a disk that fills: whole series and restart, or none under its name.
add_test(NAME plugin.AFullDiskLeavesNoSeriesOrRestartUnderItsName
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_series.sh ${CMAKE_BINARY_DIR}/bin/lmp
                 ${PROJECT_SOURCE_DIR}/inputs/sandpile.in ${CMAKE_CURRENT_BINARY_DIR}/full_disk_series)
set_tests_properties(plugin.AFullDiskLeavesNoSeriesOrRestartUnderItsName PROPERTIES
  LABELS plugin TIMEOUT 300 ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# The lmp this build made must load its own liblammps.so.0, never Debian's
# (package liblammps0 has the same soname).
if(SANDPILE_LAMMPS_LIBRARY_DIR)
  add_test(NAME plugin.LmpLoadsItsOwnLiblammps
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_own_liblammps.sh ${SANDPILE_LMP_BINARY}
                   ${SANDPILE_LAMMPS_LIBRARY_DIR})
  set_tests_properties(plugin.LmpLoadsItsOwnLiblammps PROPERTIES LABELS plugin)
endif()
