# cmake --install and the .deb, checked from the installed tree alone (label install):
#   install.PrefixRunsAlone   cmake --install into a temporary prefix: the DEM, the analysis,
#                             import sandpile, sandpile-lmp with the plugin, a find_package(sandpile)
#                             project of C++ alone
#   install.DebPackage        cpack -G DEB: the package's name, Maintainer and Depends (dpkg-deb
#                             -I), its copyright file, no /usr/bin/lmp, every linked library from
#                             a declared package; then dpkg -i into a scratch root beside Debian's
#                             lammps (dpkg --root: the host's /usr and dpkg database untouched),
#                             the same checks on the installed tree, dpkg --purge, and Debian's
#                             files unchanged (needs root: skipped otherwise, and says so)
# Both need the whole build (cmake --install builds nothing) and run in a temporary directory
# of their own (mktemp -d), deleted afterwards.
set(_lammps 0)
if(SANDPILE_WITH_LAMMPS AND TARGET sandpileplugin AND NOT SANDPILE_SANITIZE)
  set(_lammps 1)
endif()
set(_python 0)
if(TARGET sandpile_python)
  set(_python 1)
endif()
set(_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

add_test(NAME install.PrefixRunsAlone
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install-test.sh prefix ${CMAKE_BINARY_DIR}
                 "${SANDPILE_PYTHON_INSTALL_DIR}" ${_lammps} ${_python})
set_tests_properties(install.PrefixRunsAlone PROPERTIES LABELS install TIMEOUT 300
                     ENVIRONMENT "${_env}")

find_program(SANDPILE_DPKG_DEB dpkg-deb)
if(SANDPILE_DPKG_DEB)
  # what Depends must name, as patterns of Debian package names (the sonames in them differ
  # between releases); install-test.sh also checks each linked library's package is listed
  set(_names "libfftw3-*" "libhdf5-*" "libhdf5-dev" "pkg*" "zlib1g" "libstdc++6" "gnuplot*" "ffmpeg")
  if(_lammps)
    list(APPEND _names "libpng16-*" "libopenmpi*" "openmpi-bin")
  endif()
  if(_python)
    list(APPEND _names "python3" "python3-numpy")
  endif()
  add_test(NAME install.DebPackage
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install-test.sh deb ${CMAKE_BINARY_DIR}
                   lib/python3/dist-packages ${_lammps} ${_python} ${_names})
  set_tests_properties(install.DebPackage PROPERTIES LABELS install TIMEOUT 600
                       ENVIRONMENT "${_env}" SKIP_RETURN_CODE 77)
endif()
