# Reference DEM tests: physics against analytic results, the engine's bookkeeping, files.
add_executable(reference_dem_tests
  test_contact_law.cpp
  test_collision.cpp
  test_integrators.cpp
  test_incline.cpp
  test_neighbor_list.cpp
  test_force_loop.cpp
  test_run.cpp
  test_checkpoint.cpp
  test_checkpoint_state.cpp
  test_config.cpp)
target_link_libraries(reference_dem_tests PRIVATE sandpile::dem sandpile::series GTest::gtest_main)
target_compile_definitions(reference_dem_tests PRIVATE
  SANDPILE_DEM_EXE="$<TARGET_FILE:sandpile-dem>")
add_dependencies(reference_dem_tests sandpile-dem)
sandpile_set_warnings(reference_dem_tests)
gtest_discover_tests(reference_dem_tests TEST_PREFIX "reference-dem." DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS reference-dem)

# SIGTERM mid-run, then resume: byte-identical series (the real executable, a real signal).
add_test(NAME reference-dem.SigtermThenResumeGivesTheSameSeries
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sigterm_resume.sh $<TARGET_FILE:sandpile-dem>
                 ${CMAKE_CURRENT_BINARY_DIR}/sigterm)
set_tests_properties(reference-dem.SigtermThenResumeGivesTheSameSeries PROPERTIES
  LABELS reference-dem TIMEOUT 300)
# SIGHUP (the terminal or the session closed) stops a run as SIGTERM does.
add_test(NAME reference-dem.SighupThenResumeGivesTheSameSeries
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sigterm_resume.sh $<TARGET_FILE:sandpile-dem>
                 ${CMAKE_CURRENT_BINARY_DIR}/sighup HUP)
set_tests_properties(reference-dem.SighupThenResumeGivesTheSameSeries PROPERTIES
  LABELS reference-dem TIMEOUT 300)

# The same bits from another compiler: GCC (this build) against Clang (a tree of its own),
# when Clang is there (scripts/install-deps.sh installs it).
find_program(SANDPILE_CLANGXX clang++)
if(SANDPILE_CLANGXX AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME reference-dem.GccAndClangGiveTheSameSeries
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/compilers.sh $<TARGET_FILE:sandpile-dem>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/compilers)
  set_tests_properties(reference-dem.GccAndClangGiveTheSameSeries PROPERTIES
    LABELS reference-dem TIMEOUT 900)
endif()

# A full disk: a run's outputs are all or nothing, and the message says so.
add_test(NAME reference-dem.AFullDiskLeavesNoOutputAndSaysSo
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk.sh $<TARGET_FILE:sandpile-dem>
                 ${CMAKE_CURRENT_BINARY_DIR}/full_disk)
set_tests_properties(reference-dem.AFullDiskLeavesNoOutputAndSaysSo PROPERTIES
  LABELS reference-dem TIMEOUT 120)

# A disk that fills while an HDF5 file is written (the DEM's series, the analysis's
# analysis.h5): a refusal naming the file and nothing left, or outputs that read back.
add_test(NAME reference-dem.AFullDiskDuringAnHdf5WriteIsRefused
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_hdf5.sh $<TARGET_FILE:sandpile-dem>
                 $<TARGET_FILE:sandpile-analyze> ${CMAKE_CURRENT_BINARY_DIR}/full_disk_hdf5)
set_tests_properties(reference-dem.AFullDiskDuringAnHdf5WriteIsRefused PROPERTIES
  LABELS reference-dem TIMEOUT 120)

# Two real processes to one -o: the second is refused at its start, the first's series whole.
add_test(NAME reference-dem.ASecondRunToTheSamePrefixIsRefused
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/concurrent_prefix.sh $<TARGET_FILE:sandpile-dem>
                 ${CMAKE_CURRENT_BINARY_DIR}/concurrent_prefix)
set_tests_properties(reference-dem.ASecondRunToTheSamePrefixIsRefused PROPERTIES
  LABELS reference-dem TIMEOUT 120)

# SIGKILL after a checkpoint, the dump cut mid-frame, --restart: dump and series as uninterrupted.
add_test(NAME reference-dem.AKilledRunResumesItsDumpWithoutASeam
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_dump.sh $<TARGET_FILE:sandpile-dem>
                 $<TARGET_FILE:sandpile-analyze> ${CMAKE_CURRENT_BINARY_DIR}/kill_resume_dump)
set_tests_properties(reference-dem.AKilledRunResumesItsDumpWithoutASeam PROPERTIES
  LABELS reference-dem TIMEOUT 120)
