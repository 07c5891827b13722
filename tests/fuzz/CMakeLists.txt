# libFuzzer targets (SANDPILE_FUZZ=ON, clang; cmake/Fuzzing.cmake instruments the whole tree).
# Each takes one file's bytes; seeds are in corpus/<target>/, dictionaries beside this file.
# tests/fuzz/smoke.sh builds this tree and runs every target for a few seconds (ctest label
# `fuzz`); docs/hardening.md#fuzzing has the long runs and how to reproduce them.
find_package(ZLIB REQUIRED)

function(sandpile_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${F_LIBS})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  sandpile_set_warnings(fuzz_${name})
endfunction()

sandpile_fuzz_target(series_text LIBS sandpile::series)
sandpile_fuzz_target(series_hdf5 LIBS sandpile::series HDF5::HDF5)
sandpile_fuzz_target(series_hdf5_raw LIBS sandpile::series HDF5::HDF5)
sandpile_fuzz_target(dump LIBS sandpile::dump)
sandpile_fuzz_target(dump_gzip LIBS sandpile::dump ZLIB::ZLIB)
sandpile_fuzz_target(checkpoint LIBS sandpile::dem)
sandpile_fuzz_target(config LIBS sandpile::dem)

add_custom_target(fuzz_targets DEPENDS fuzz_series_text fuzz_series_hdf5 fuzz_series_hdf5_raw
                                       fuzz_dump fuzz_dump_gzip fuzz_checkpoint fuzz_config)
