# Analysis tests: real files written and read back, real FFTW, analytic references.
function(sandpile_analysis_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${SANDPILE_ANALYSIS_TEST_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)
  target_compile_definitions(${name} PRIVATE SANDPILE_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
  sandpile_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS analysis)
endfunction()

set(SANDPILE_ANALYSIS_TEST_LIBS sandpile::series HDF5::HDF5)
sandpile_analysis_test(test_analysis_series test_series.cpp)
set(SANDPILE_ANALYSIS_TEST_LIBS sandpile::pile)
sandpile_analysis_test(test_analysis_pile test_pile.cpp)
