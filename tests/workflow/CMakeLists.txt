# The sweep workflow (workflow/Snakefile) end to end on its two-point config: a ctest fixture
# runs it once from scratch, the Google Tests below check what it wrote. Needs the LAMMPS
# part (one of the two points runs inputs/sandpile.in) and Debian's snakemake.
if(NOT SANDPILE_WITH_LAMMPS)
  return()
endif()
find_program(SANDPILE_SNAKEMAKE snakemake)
set(_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
if(NOT SANDPILE_SNAKEMAKE)
  # a failing test, not a silent skip: the workflow is part of the package
  add_test(NAME workflow.SnakemakeIsInstalled
           COMMAND ${CMAKE_COMMAND} -E echo "snakemake not found: run scripts/install-deps.sh")
  set_tests_properties(workflow.SnakemakeIsInstalled PROPERTIES WILL_FAIL TRUE LABELS workflow)
  return()
endif()

set(_dir ${CMAKE_CURRENT_BINARY_DIR}/tiny)
add_test(NAME workflow.TinyCampaignRuns
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_tiny.sh ${SANDPILE_SNAKEMAKE}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${_dir})
set_tests_properties(workflow.TinyCampaignRuns PROPERTIES
  FIXTURES_SETUP workflow_tiny LABELS workflow TIMEOUT 900 ENVIRONMENT "${_env}"
  RESOURCE_LOCK workflow_tiny)

# The LAMMPS rules on broken inputs (a truncated pile, a series or restart file that cannot be
# opened; 1 and 2 ranks): the job's log holds LAMMPS's ERROR line. Its own directory, no fixture.
add_test(NAME workflow.LammpsErrorsReachTheJobLog
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/lammps_error_in_log.sh ${SANDPILE_SNAKEMAKE}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/lammps-error-in-log)
set_tests_properties(workflow.LammpsErrorsReachTheJobLog PROPERTIES
  LABELS "workflow;plugin" TIMEOUT 300 ENVIRONMENT "${_env}")

find_package(nlohmann_json 3 REQUIRED)
add_executable(test_workflow test_workflow.cpp)
target_link_libraries(test_workflow PRIVATE sandpile::series GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(test_workflow PRIVATE
  SANDPILE_TEST_SNAKEMAKE="${SANDPILE_SNAKEMAKE}"
  SANDPILE_TEST_REPO="${PROJECT_SOURCE_DIR}"
  SANDPILE_TEST_BUILD="${CMAKE_BINARY_DIR}"
  SANDPILE_TEST_DIR="${_dir}")
sandpile_set_warnings(test_workflow)
gtest_discover_tests(test_workflow
  TEST_PREFIX "workflow."
  DISCOVERY_TIMEOUT 60
  PROPERTIES FIXTURES_REQUIRED workflow_tiny LABELS workflow TIMEOUT 300
             ENVIRONMENT "${_env}")

# The reports' rules on made-up inputs with known answers: the error rule, the verdicts and the
# fits (workflow/scripts/stats.py), the points' names and numbers (points.py), the number
# formats and the tables (tables.py), the figures' data (figures.py): Debian's python3, nothing
# else.
find_program(SANDPILE_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SANDPILE_PYTHON3)
  find_program(SANDPILE_PYTHON3 python3)
endif()
add_test(NAME workflow.ReportStatisticsRules
         COMMAND ${SANDPILE_PYTHON3} ${PROJECT_SOURCE_DIR}/workflow/scripts/test_stats.py)
set_tests_properties(workflow.ReportStatisticsRules PROPERTIES LABELS workflow TIMEOUT 60)
