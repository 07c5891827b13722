# Cross-check of the reference DEM (LAMMPS-equivalent mode) against stock LAMMPS on few-disc
# deterministic cases. Needs the LAMMPS part: SANDPILE_LMP and the plugin target.
if(NOT SANDPILE_WITH_LAMMPS OR NOT SANDPILE_LMP OR NOT SANDPILE_PLUGIN_TARGET
   OR NOT TARGET ${SANDPILE_PLUGIN_TARGET})
  message(STATUS "crosscheck: LAMMPS part not available, cross-check tests not built")
  return()
endif()
add_executable(crosscheck_tests test_crosscheck.cpp)
target_link_libraries(crosscheck_tests PRIVATE sandpile::dem sandpile::dump GTest::gtest_main)
# the dump reader's header: analysis/src is the analysis' own, not exported
target_include_directories(crosscheck_tests PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)
target_compile_definitions(crosscheck_tests PRIVATE
  SANDPILE_LMP_EXE="${SANDPILE_LMP}"
  SANDPILE_CROSSCHECK_INPUT="${CMAKE_CURRENT_SOURCE_DIR}/crosscheck.in")
add_dependencies(crosscheck_tests ${SANDPILE_PLUGIN_TARGET})
sandpile_set_warnings(crosscheck_tests)
gtest_discover_tests(crosscheck_tests TEST_PREFIX "crosscheck." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS crosscheck TIMEOUT 120)
