# bench/plugin: plugin path vs stock LAMMPS (run by hand, never by ctest):
#   cmake --build build --target bench_plugin     or     bash bench/plugin/run-bench.sh build
if(NOT SANDPILE_WITH_LAMMPS)
  return()
endif()
add_custom_target(bench_plugin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run-bench.sh ${CMAKE_BINARY_DIR}
  DEPENDS ${SANDPILE_PLUGIN_TARGET}
  USES_TERMINAL
  COMMENT "Benchmark: sandpile plugin vs stock LAMMPS on a ~1000-disc pile")
