# cmake --install <build> --prefix P (docs/install.md, "Install"):
#   P/bin/sandpile-dem, P/bin/sandpile-analyze          the two programs (no run path)
#   P/bin/sandpile-lmp                                  with LAMMPS: the lmp with the plugin (a
#                                                       name of its own: Debian's lammps package
#                                                       owns /usr/bin/lmp)
#   P/lib/lammps-plugins/sandpileplugin.so              the plugin
#   P/lib/sandpile/lammps/{lmp,liblammps.so*}           the LAMMPS bin/sandpile-lmp runs (run path
#                                                       $ORIGIN)
#   P/share/sandpile/inputs/*.in                        the LAMMPS inputs
#   P/<SANDPILE_PYTHON_INSTALL_DIR>/sandpile            the Python module, where the interpreter's
#                                                       sysconfig says for the prefix
#                                                       (python/CMakeLists.txt: on Debian
#                                                       lib/python3.X/dist-packages for /usr/local,
#                                                       lib/python3/dist-packages for /usr)
#   P/include/sandpile/, P/lib/libsandpile_*.a          libsandpile
#   P/lib/cmake/sandpile/                               find_package(sandpile) -> sandpile::sandpile
#   P/share/doc/sandpile-top/copyright                  the copyright of what is installed
#
# sandpile::sandpile is libsandpile as a whole: sandpile::series (the series files, text and
# HDF5, and the file helpers of sandpile/io/), sandpile::pile (the pile observables of a
# snapshot) and sandpile::rules (the header-only pile rule, disc, number format and column
# schemas), with the public headers of libsandpile/include. The libraries are static and
# position independent; HDF5 is found again by the package (a link dependency of the series),
# through pkg-config, so that a consumer needs no C compiler (cmake/sandpileConfig.cmake.in).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SANDPILE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/sandpile)
set(SANDPILE_INSTALL_PLUGINDIR lib/lammps-plugins)
set(SANDPILE_INSTALL_LAMMPSDIR lib/sandpile/lammps)
set(SANDPILE_INSTALL_INPUTDIR ${CMAKE_INSTALL_DATADIR}/sandpile/inputs)

# --- the programs ---------------------------------------------------------------------------
# They link libsandpile statically; the run path CMake gives them in the build tree (HDF5's
# directory) is dropped on install: the loader finds Debian's libraries by itself.
set_target_properties(sandpile-dem sandpile-analyze PROPERTIES INSTALL_RPATH "")
install(TARGETS sandpile-dem sandpile-analyze RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        COMPONENT programs)
install(FILES ${PROJECT_SOURCE_DIR}/inputs/sandpile.in ${PROJECT_SOURCE_DIR}/inputs/ensemble.in
        DESTINATION ${SANDPILE_INSTALL_INPUTDIR} COMPONENT programs)
# The copyright file (Debian's place for it, the .deb's too): the project's files, and the
# LAMMPS that is copied in below with the plugin (GPL-2).
install(FILES ${PROJECT_SOURCE_DIR}/cmake/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sandpile-top
        COMPONENT programs)

# --- libsandpile and its CMake package ------------------------------------------------------
# The targets name their include directory as a source path; the exported targets name the
# installed one instead.
foreach(_t sandpile_rules sandpile_series sandpile_pile)
  get_target_property(_dirs ${_t} INTERFACE_INCLUDE_DIRECTORIES)
  set(_wrapped "")
  foreach(_d IN LISTS _dirs)
    list(APPEND _wrapped "$<BUILD_INTERFACE:${_d}>")
  endforeach()
  list(APPEND _wrapped "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  set_target_properties(${_t} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_wrapped}")
endforeach()
set_target_properties(sandpile_rules PROPERTIES EXPORT_NAME rules)
set_target_properties(sandpile_series PROPERTIES EXPORT_NAME series)
set_target_properties(sandpile_pile PROPERTIES EXPORT_NAME pile)

add_library(sandpile_sandpile INTERFACE)
add_library(sandpile::sandpile ALIAS sandpile_sandpile)
target_link_libraries(sandpile_sandpile INTERFACE sandpile_series sandpile_pile sandpile_rules)
set_target_properties(sandpile_sandpile PROPERTIES EXPORT_NAME sandpile)

install(TARGETS sandpile_rules sandpile_series sandpile_pile sandpile_sandpile
        EXPORT sandpileTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT library
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/libsandpile/include/sandpile
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT library)
install(EXPORT sandpileTargets NAMESPACE sandpile:: DESTINATION ${SANDPILE_INSTALL_CMAKEDIR}
        COMPONENT library)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/sandpileConfig.cmake.in
  ${CMAKE_BINARY_DIR}/install/sandpileConfig.cmake INSTALL_DESTINATION ${SANDPILE_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/install/sandpileConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/install/sandpileConfig.cmake
              ${CMAKE_BINARY_DIR}/install/sandpileConfigVersion.cmake
        DESTINATION ${SANDPILE_INSTALL_CMAKEDIR} COMPONENT library)

# --- the Python module under /usr -----------------------------------------------------------
# python/CMakeLists.txt installs it where the interpreter's sysconfig says for the prefix of the
# configure step (CMAKE_INSTALL_PREFIX); an install into /usr with another prefix configured (the
# .deb's: cpack installs into /usr) moves it to Debian's own /usr/lib/python3/dist-packages.
if(TARGET sandpile_python)
  install(CODE "
    set(_site \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${SANDPILE_PYTHON_INSTALL_DIR}\")
    set(_debian \"\$ENV{DESTDIR}/usr/lib/python3/dist-packages\")
    if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\" AND NOT \"${SANDPILE_PYTHON_INSTALL_DIR}\" STREQUAL \"lib/python3/dist-packages\"
       AND EXISTS \"\${_site}/sandpile\")
      file(MAKE_DIRECTORY \"\${_debian}\")
      file(REMOVE_RECURSE \"\${_debian}/sandpile\")
      file(RENAME \"\${_site}/sandpile\" \"\${_debian}/sandpile\")
      file(GLOB _left \"\${_site}/*\")
      if(NOT _left)
        file(REMOVE_RECURSE \"\${_site}\")
        get_filename_component(_up \"\${_site}\" DIRECTORY)
        file(GLOB _left \"\${_up}/*\")
        if(NOT _left)
          file(REMOVE_RECURSE \"\${_up}\")
        endif()
      endif()
      message(STATUS \"Moved the Python package sandpile to \${_debian}/sandpile (Debian's Python)\")
    endif()" COMPONENT python)
endif()

# --- LAMMPS: the plugin, the LAMMPS it runs in, bin/sandpile-lmp ----------------------------
if(NOT SANDPILE_WITH_LAMMPS OR NOT TARGET sandpileplugin)
  return()
endif()
if(SANDPILE_SANITIZE)
  message(STATUS "SANDPILE_SANITIZE: cmake --install leaves out lmp and the plugin")
  return()
endif()

set_target_properties(sandpileplugin PROPERTIES INSTALL_RPATH "")
install(TARGETS sandpileplugin LIBRARY DESTINATION ${SANDPILE_INSTALL_PLUGINDIR} COMPONENT lammps)
# LAMMPS's licence, beside the copyright file that names it
if(EXISTS ${SANDPILE_LAMMPS_HEADER_DIR}/../LICENSE)
  install(FILES ${SANDPILE_LAMMPS_HEADER_DIR}/../LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/sandpile-top
          RENAME LICENSE.lammps COMPONENT lammps)
endif()

# The LAMMPS the build uses is copied into the prefix (lmp and the liblammps.so* beside it:
# the one this build made, or an own LAMMPS's shared build tree), with lmp's run path set to
# its own directory, so that it loads this liblammps and never Debian's (same soname) nor the
# build tree's. OFF: bin/sandpile-lmp runs SANDPILE_LMP_BINARY where it is (an own, installed
# LAMMPS).
option(SANDPILE_INSTALL_LAMMPS "cmake --install copies the lmp the build uses (and its \
liblammps.so) into <prefix>/${SANDPILE_INSTALL_LAMMPSDIR}; OFF: the installed bin/sandpile-lmp runs \
SANDPILE_LMP_BINARY in place" ON)
if(SANDPILE_INSTALL_LAMMPS AND CMAKE_VERSION VERSION_LESS 3.21)
  message(WARNING "CMake ${CMAKE_VERSION}: setting the copied lmp's run path needs CMake 3.21; "
                  "the installed bin/sandpile-lmp runs ${SANDPILE_LMP_BINARY} in place")
  set(SANDPILE_INSTALL_LAMMPS OFF)
endif()
set(SANDPILE_INSTALLED_LMP ${SANDPILE_LMP_BINARY})
if(SANDPILE_INSTALL_LAMMPS)
  set(SANDPILE_INSTALLED_LMP "\${prefix}/${SANDPILE_INSTALL_LAMMPSDIR}/lmp")
endif()
# bin/sandpile-lmp: lammps-plugin/lmp-wrapper.sh.in's job for the prefix, its paths relative to the
# wrapper's own place and the commit that the build recorded written in at install time.
file(RELATIVE_PATH SANDPILE_BIN_TO_PREFIX /${CMAKE_INSTALL_BINDIR} /)
set(SANDPILE_GIT_COMMIT_AT_INSTALL "@SANDPILE_GIT_COMMIT@")
configure_file(${CMAKE_CURRENT_LIST_DIR}/lmp-installed.sh.in ${CMAKE_BINARY_DIR}/install/lmp.in
               @ONLY)
install(CODE "
  set(SANDPILE_INSTALL_LAMMPS ${SANDPILE_INSTALL_LAMMPS})
  set(SANDPILE_LMP_BINARY \"${SANDPILE_LMP_BINARY}\")
  set(SANDPILE_INSTALL_LAMMPSDIR \"${SANDPILE_INSTALL_LAMMPSDIR}\")
  set(SANDPILE_INSTALL_BINDIR \"${CMAKE_INSTALL_BINDIR}\")
  set(SANDPILE_WRAPPER_IN \"${CMAKE_BINARY_DIR}/install/lmp.in\")
  set(SANDPILE_COMMIT_HEADER \"${SANDPILE_GENERATED_DIR}/sandpile_git_commit.hpp\")
  include(\"${CMAKE_CURRENT_LIST_DIR}/InstallLammps.cmake\")" COMPONENT lammps)
