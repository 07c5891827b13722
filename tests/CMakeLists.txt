find_package(GTest REQUIRED)
include(GoogleTest)

# The fuzz targets, each run 20 s in a clang tree of their own (label fuzz; tests/fuzz/).
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz/smoke.cmake)

# One folder per part of the project; each adds its own test executables and
# registers them with gtest_discover_tests so every test shows up in ctest by name.
foreach(part analysis reference-dem plugin crosscheck workflow examples)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# docs/bad-inputs.md is what the programs answer to bad input: scripts/bad-inputs.sh tries every
# case again and compares its answers with the table (and fails on a crash, a hang or a sanitizer
# report). LAMMPS's own messages are those of the LAMMPS version named in the table: with another
# LAMMPS the test is skipped (exit status 77).
if(SANDPILE_WITH_LAMMPS)
  add_test(NAME docs.BadInputTableIsCurrent
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/bad-inputs.sh --check ${CMAKE_BINARY_DIR})
  set_tests_properties(docs.BadInputTableIsCurrent PROPERTIES LABELS docs TIMEOUT 900
    SKIP_RETURN_CODE 77 ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()

# The soak (scripts/soak.sh, docs/hardening.md#soak) in a short form: both engines a few
# thousand steps from a small pile, the disc balance and finiteness checked at every sample.
# (The resident-memory check needs the long run: here memory is sampled, not checked.)
if(SANDPILE_WITH_LAMMPS)
  add_test(NAME soak.ShortRunOfBothEngines
           COMMAND ${CMAKE_COMMAND} -E env SOAK_DIR=${CMAKE_CURRENT_BINARY_DIR}/soak SOAK_FRESH=1 GROW=50
                   DEM_STEPS=50000 LMP_STEPS=5000 SAMPLE_SECONDS=1 RSS_CHECK=0
                   bash ${PROJECT_SOURCE_DIR}/scripts/soak.sh ${CMAKE_BINARY_DIR})
  set_tests_properties(soak.ShortRunOfBothEngines PROPERTIES LABELS soak TIMEOUT 600
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
