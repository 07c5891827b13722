# Analysis tests: real files written and read back, real FFTW, analytic references.
function(sandpile_analysis_test name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS" ${ARGN})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 120)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${T_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/analysis/src)
  target_compile_definitions(${name} PRIVATE
    SANDPILE_TEST_TMPDIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    SANDPILE_ANALYZE="$<TARGET_FILE:sandpile-analyze>")
  sandpile_set_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES LABELS analysis TIMEOUT ${T_TIMEOUT})
endfunction()

sandpile_analysis_test(test_analysis_series SOURCES test_series.cpp LIBS sandpile::series HDF5::HDF5)
sandpile_analysis_test(test_analysis_archive SOURCES test_archive.cpp LIBS sandpile::series)
# results/ against its archives: the workflow's analysis rerun on each committed archive.
# (every archive analysed again: about a minute on two busy cores, more as results/ grows)
sandpile_analysis_test(test_analysis_results SOURCES test_results.cpp
                       LIBS sandpile::analysis TIMEOUT 600)
target_compile_definitions(test_analysis_results PRIVATE SANDPILE_TEST_REPO="${PROJECT_SOURCE_DIR}")
add_dependencies(test_analysis_results sandpile-analyze)
# docs/analysis.md's copy of the analysis options is what `sandpile-analyze all --help` prints.
add_test(NAME docs.AnalysisOptionsAreCurrent
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_options.sh $<TARGET_FILE:sandpile-analyze>
                 ${PROJECT_SOURCE_DIR}/docs/analysis.md)
set_tests_properties(docs.AnalysisOptionsAreCurrent PROPERTIES LABELS "analysis;docs" TIMEOUT 60)
# The result fields, declared once: docs/analysis.md's key tables are the declarations', and
# summary.json, analysis.h5 and the printed summary hold the declared keys.
sandpile_analysis_test(test_analysis_result_fields SOURCES test_result_fields.cpp
                       LIBS sandpile::analysis)
target_compile_definitions(test_analysis_result_fields PRIVATE
                           SANDPILE_TEST_REPO="${PROJECT_SOURCE_DIR}")

# docs/beyond.md is what its archives give: every archived point analysed again by the
# workflow's own step, the page built from that alone, compared with the committed page.
find_program(SANDPILE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SANDPILE_PYTHON3)
  add_test(NAME results.BeyondPageRebuildsFromArchives
           COMMAND ${CMAKE_COMMAND} -E chdir ${PROJECT_SOURCE_DIR} bash -c
                   "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/beyond' && '${SANDPILE_PYTHON3}' workflow/scripts/beyond.py --config workflow/beyond.yaml --from-archives --build '${CMAKE_BINARY_DIR}' --out '${CMAKE_CURRENT_BINARY_DIR}/beyond/beyond.md' > '${CMAKE_CURRENT_BINARY_DIR}/beyond.log' 2>&1 && diff docs/beyond.md '${CMAKE_CURRENT_BINARY_DIR}/beyond/beyond.md'")
  set_tests_properties(results.BeyondPageRebuildsFromArchives PROPERTIES LABELS analysis
                       TIMEOUT 300)
endif()
sandpile_analysis_test(test_analysis_pile SOURCES test_pile.cpp LIBS sandpile::pile)
sandpile_analysis_test(test_analysis_spectrum SOURCES test_spectrum.cpp LIBS sandpile::analysis)
sandpile_analysis_test(test_analysis_switching SOURCES test_switching.cpp LIBS sandpile::analysis)
sandpile_analysis_test(test_analysis_avalanches SOURCES test_avalanches.cpp LIBS sandpile::analysis)
sandpile_analysis_test(test_analysis_outflow SOURCES test_outflow.cpp LIBS sandpile::analysis)
sandpile_analysis_test(test_analysis_fit_parts SOURCES test_fit_parts.cpp LIBS sandpile::analysis)
sandpile_analysis_test(test_analysis_goodness_of_fit SOURCES test_goodness_of_fit.cpp
                       LIBS sandpile::analysis)
sandpile_analysis_test(test_analysis_sampling SOURCES test_sampling.cpp LIBS sandpile::analysis)
sandpile_analysis_test(test_analysis_dump SOURCES test_dump.cpp LIBS sandpile::analysis)
# the command line end to end, one file per command (cli_runs: their synthetic runs)
sandpile_analysis_test(test_analysis_cli
                       SOURCES cli_runs.cpp test_cli_all.cpp test_cli_spectrum.cpp
                               test_cli_recompute.cpp test_cli_archive.cpp test_cli_errors.cpp
                       LIBS sandpile::analysis)
add_dependencies(test_analysis_cli sandpile-analyze)
sandpile_analysis_test(test_analysis_cli_args
                       SOURCES test_cli_args.cpp ${PROJECT_SOURCE_DIR}/analysis/src/app/cli.cpp
                       LIBS CLI11::CLI11)
sandpile_analysis_test(test_analysis_dump_gzip SOURCES test_dump_gzip.cpp
                       LIBS sandpile::analysis ZLIB::ZLIB)
add_dependencies(test_analysis_dump_gzip sandpile-analyze)

# The snapshot pictures are decoded with libpng (Debian libpng-dev; only this test links it);
# the movie's frames are counted by ffprobe (Debian ffmpeg; the movie test is skipped without).
find_package(PNG REQUIRED)
find_program(SANDPILE_FFPROBE ffprobe)
if(NOT SANDPILE_FFPROBE)
  message(STATUS "ffprobe not found: the movie test will be skipped (install ffmpeg with "
                 "scripts/install-deps.sh)")
  set(SANDPILE_FFPROBE "")
endif()
sandpile_analysis_test(test_analysis_snapshot SOURCES test_snapshot.cpp
                       LIBS sandpile::analysis PNG::PNG)
target_compile_definitions(test_analysis_snapshot PRIVATE SANDPILE_FFPROBE="${SANDPILE_FFPROBE}")
add_dependencies(test_analysis_snapshot sandpile-analyze)

# The power-law fit and its bootstrap p-value against an independent implementation, plfit
# (Debian's libplfit-dev); only this test links it (docs/analysis.md: why it is not used by
# sandpile-analyze itself).
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLFIT QUIET IMPORTED_TARGET libplfit)
if(NOT PLFIT_FOUND)
  message(FATAL_ERROR "libplfit not found (pkg-config module 'libplfit'): the analysis tests "
                      "compare the power-law fit with plfit. Install it with "
                      "scripts/install-deps.sh (Debian package libplfit-dev), or configure "
                      "with -DSANDPILE_BUILD_TESTS=OFF")
endif()
sandpile_analysis_test(test_analysis_plfit SOURCES test_plfit.cpp
                       LIBS sandpile::analysis PkgConfig::PLFIT)

# analysis.h5 read by h5py (Debian's python3-h5py), checked against numpy's FFT of the
# same series and against summary.json.
find_program(SANDPILE_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(SANDPILE_SYSTEM_PYTHON)
  add_test(NAME analysis.OutputReadByH5py
           COMMAND ${SANDPILE_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/h5py_reads_outputs.py
                   $<TARGET_FILE:sandpile-analyze> ${CMAKE_CURRENT_BINARY_DIR}/tmp/h5py)
  set_tests_properties(analysis.OutputReadByH5py PROPERTIES LABELS analysis TIMEOUT 120)
else()
  message(FATAL_ERROR "/usr/bin/python3 not found: scripts/install-deps.sh installs python3-h5py")
endif()

# A rerun into an existing --out: killed, without plots, beside another analysis (two real
# processes): the outputs of one analysis appear together or not at all.
add_test(NAME analysis.ARerunIntoAnOutputFolderReplacesItsOutputsWhole
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/rerun_out.sh $<TARGET_FILE:sandpile-analyze>
                 ${CMAKE_CURRENT_BINARY_DIR}/tmp/rerun_out)
set_tests_properties(analysis.ARerunIntoAnOutputFolderReplacesItsOutputsWhole PROPERTIES
  LABELS analysis TIMEOUT 120)

# Pictures and movies cut short on a full disk are refused, not reported as written.
add_test(NAME analysis.PicturesAndMoviesCutShortOnAFullDiskAreRefused
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_pictures.sh $<TARGET_FILE:sandpile-dem>
                 $<TARGET_FILE:sandpile-analyze> ${CMAKE_CURRENT_BINARY_DIR}/tmp/full_disk_pictures)
set_tests_properties(analysis.PicturesAndMoviesCutShortOnAFullDiskAreRefused PROPERTIES
  LABELS analysis TIMEOUT 120)
