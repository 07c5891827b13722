# examples/analysis.ipynb executed headless (Debian's jupyter-nbconvert and the python3 kernel
# of Debian's python3): any cell that raises fails the test. Needs the Python module.
if(NOT TARGET sandpile_python)
  return()
endif()
find_program(SANDPILE_JUPYTER jupyter PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SANDPILE_JUPYTER)
  # a failing test, not a silent skip: the notebook is part of the package
  add_test(NAME examples.JupyterIsInstalled
           COMMAND ${CMAKE_COMMAND} -E echo "jupyter not found: run scripts/install-deps.sh")
  set_tests_properties(examples.JupyterIsInstalled PROPERTIES WILL_FAIL TRUE LABELS examples)
  return()
endif()
set(_out ${CMAKE_CURRENT_BINARY_DIR}/analysis.executed.ipynb)
add_test(NAME examples.AnalysisNotebookRuns
         COMMAND ${CMAKE_COMMAND} -E chdir ${PROJECT_SOURCE_DIR}/examples
                 ${SANDPILE_JUPYTER} nbconvert --to notebook --execute analysis.ipynb
                 --ExecutePreprocessor.timeout=300 --output ${_out})
# the kernel is Debian's python3 (the one with numpy and matplotlib): /usr/bin first on PATH
set_tests_properties(examples.AnalysisNotebookRuns PROPERTIES LABELS "examples;python" TIMEOUT 400
  ENVIRONMENT "PATH=/usr/bin:/bin;PYTHONPATH=${CMAKE_BINARY_DIR}/python;SANDPILE_DEM=$<TARGET_FILE:sandpile-dem>;PYDEVD_DISABLE_FILE_VALIDATION=1")
# outside the checkout: a copy of the notebook in the build tree finds the committed point
# through SANDPILE_RESULTS (docs/python.md); without it the first code cell says what to set
set(_outside ${CMAKE_CURRENT_BINARY_DIR}/outside)
file(MAKE_DIRECTORY ${_outside})
configure_file(${PROJECT_SOURCE_DIR}/examples/analysis.ipynb ${_outside}/analysis.ipynb COPYONLY)
add_test(NAME examples.AnalysisNotebookRunsOutsideTheCheckout
         COMMAND ${CMAKE_COMMAND} -E chdir ${_outside}
                 ${SANDPILE_JUPYTER} nbconvert --to notebook --execute analysis.ipynb
                 --ExecutePreprocessor.timeout=300 --output ${_outside}/analysis.executed.ipynb)
set_tests_properties(examples.AnalysisNotebookRunsOutsideTheCheckout PROPERTIES
  LABELS "examples;python" TIMEOUT 400
  ENVIRONMENT "PATH=/usr/bin:/bin;PYTHONPATH=${CMAKE_BINARY_DIR}/python;SANDPILE_DEM=$<TARGET_FILE:sandpile-dem>;SANDPILE_RESULTS=${PROJECT_SOURCE_DIR}/results;PYDEVD_DISABLE_FILE_VALIDATION=1")
add_test(NAME examples.AnalysisNotebookOutsideTheCheckoutSaysWhatToSet
         COMMAND ${CMAKE_COMMAND} -E chdir ${_outside}
                 ${SANDPILE_JUPYTER} nbconvert --to notebook --execute analysis.ipynb
                 --ExecutePreprocessor.timeout=300 --output ${_outside}/analysis.failed.ipynb)
set_tests_properties(examples.AnalysisNotebookOutsideTheCheckoutSaysWhatToSet PROPERTIES
  LABELS "examples;python" TIMEOUT 400 PASS_REGULAR_EXPRESSION "FileNotFoundError: dem_truncate[^\n]*not found under[^\n]*set SANDPILE_RESULTS"
  ENVIRONMENT "PATH=/usr/bin:/bin;PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYDEVD_DISABLE_FILE_VALIDATION=1")
# the committed notebook carries no outputs (they are made by running it)
add_test(NAME examples.AnalysisNotebookIsStoredWithoutOutputs
         COMMAND /usr/bin/python3 -c
                 "import nbformat, sys; nb = nbformat.read(sys.argv[1], 4); bad = [i for i, c in enumerate(nb.cells) if c.cell_type == 'code' and (c.outputs or c.execution_count)]; sys.exit('cells with outputs: %s' % bad if bad else 0)"
                 ${PROJECT_SOURCE_DIR}/examples/analysis.ipynb)
set_tests_properties(examples.AnalysisNotebookIsStoredWithoutOutputs PROPERTIES LABELS examples
                     TIMEOUT 60)
