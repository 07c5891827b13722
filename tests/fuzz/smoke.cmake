# The fuzz smoke in the main build (ctest -L fuzz): fuzz.BuildTargets builds the libFuzzer
# targets with clang in <build>/fuzz-smoke (a tree of its own: the main build may use g++,
# libFuzzer needs clang), then fuzz.<target> runs each target for 20 s on its seed corpus
# (tests/fuzz/smoke.sh). Included from tests/CMakeLists.txt.
option(SANDPILE_FUZZ_SMOKE "ctest label fuzz: build the fuzz targets with clang and run each 20 s"
       ON)
if(NOT SANDPILE_FUZZ_SMOKE OR SANDPILE_FUZZ)
  return()
endif()
find_program(SANDPILE_FUZZ_CLANG NAMES clang clang-14)
find_program(SANDPILE_FUZZ_CLANGXX NAMES clang++ clang++-14)
if(NOT SANDPILE_FUZZ_CLANG OR NOT SANDPILE_FUZZ_CLANGXX)
  message(FATAL_ERROR "clang not found: the fuzz smoke tests (ctest -L fuzz) build the fuzz "
                      "targets with clang and libFuzzer. Install them with "
                      "scripts/install-deps.sh (Debian packages clang, libclang-rt-dev), or "
                      "configure with -DSANDPILE_FUZZ_SMOKE=OFF")
endif()

set(_tree ${CMAKE_BINARY_DIR}/fuzz-smoke)
add_test(NAME fuzz.BuildTargets COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/smoke.sh build ${_tree})
set_tests_properties(fuzz.BuildTargets PROPERTIES
  LABELS fuzz TIMEOUT 1200 FIXTURES_SETUP sandpile_fuzz_tree
  ENVIRONMENT "CC=${SANDPILE_FUZZ_CLANG};CXX=${SANDPILE_FUZZ_CLANGXX}")
foreach(_target series_text series_hdf5 dump dump_gzip checkpoint config)
  add_test(NAME fuzz.${_target}
           COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/smoke.sh run ${_tree} ${_target} 20)
  set_tests_properties(fuzz.${_target} PROPERTIES
    LABELS fuzz TIMEOUT 180 FIXTURES_REQUIRED sandpile_fuzz_tree)
endforeach()
