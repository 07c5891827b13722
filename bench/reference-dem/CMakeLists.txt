# bench/reference-dem/bench.sh runs the reference DEM against stock LAMMPS on the same pile
# (it needs only the built executables); sandpile-dem-floors times what the hardware allows for
# the DEM's hot loops, with the DEM's compile flags.
add_executable(sandpile-dem-floors floors.cpp)
target_compile_options(sandpile-dem-floors PRIVATE ${SANDPILE_DEM_FLAGS})
sandpile_set_warnings(sandpile-dem-floors)
