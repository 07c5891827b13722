# bench/reference-dem/bench.sh runs the reference DEM against stock LAMMPS on the same pile
# (it needs only the built executables); sandpile-dem-floors times what the hardware allows for
# the DEM's hot loops, with the DEM's compile flags.
add_executable(sandpile-dem-floors floors.cpp)
target_compile_options(sandpile-dem-floors PRIVATE ${SANDPILE_DEM_FLAGS})
sandpile_set_warnings(sandpile-dem-floors)

# sandpile-dem-passes times each phase of a step alone on a saved pile (Google Benchmark), with
# the floor this CPU puts under each pass.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(sandpile-dem-passes passes.cpp)
  target_link_libraries(sandpile-dem-passes PRIVATE sandpile_dem benchmark::benchmark)
  target_compile_options(sandpile-dem-passes PRIVATE ${SANDPILE_DEM_FLAGS})
  sandpile_set_warnings(sandpile-dem-passes)
  set_target_properties(sandpile-dem-passes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
