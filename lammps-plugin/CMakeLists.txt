# The LAMMPS part: a plugin-capable LAMMPS (cmake/Lammps.cmake), the sandpile plugin
# (fix sandpile/feed, compute sandpile/top) and the <build>/bin/lmp wrapper.
include(Lammps)

# --- the plugin ------------------------------------------------------------------------------
add_library(sandpileplugin MODULE
  src/sandpile_plugin.cpp
  src/fix_sandpile_feed.cpp
  src/fix_sandpile_continue.cpp
  src/compute_sandpile_top.cpp
  src/sandpile_number.cpp
  src/sandpile_utils.cpp)
# sandpile::rules is header-only (the pile rule per disc): an include directory, no library, so
# the plugin links neither libsandpile nor HDF5.
target_link_libraries(sandpileplugin PRIVATE sandpile_lammps_headers sandpile::rules)
add_dependencies(sandpileplugin sandpile_git_commit)
target_compile_definitions(sandpileplugin PRIVATE SANDPILE_VERSION="${SANDPILE_VERSION}")
# LAMMPS's plugin loader looks for lammpsplugin_init in <name>.so; no "lib" prefix, like
# LAMMPS's own examples/plugins. The LAMMPS symbols come from the host lmp at load time.
set_target_properties(sandpileplugin PROPERTIES
  PREFIX ""
  CXX_VISIBILITY_PRESET default
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/lammps-plugins)
add_dependencies(sandpileplugin sandpile_lammps_build)
sandpile_set_warnings(sandpileplugin)

# The lmp the tests, the demo and bin/lmp run; in a sanitizer tree (SANDPILE_SANITIZE) the same
# LAMMPS, not instrumented, with the sanitizer runtimes preloaded (cmake/Sanitizers.cmake). The
# plugin then stays loaded until exit (-z nodelete), so that a leak report can name its frames
# after LAMMPS has closed it.
set(SANDPILE_LMP_BINARY ${SANDPILE_LMP} CACHE INTERNAL
    "The lmp executable itself (SANDPILE_LMP may be a launcher)")
if(SANDPILE_SANITIZE)
  sandpile_sanitized_host(${SANDPILE_LMP_BINARY} ${CMAKE_BINARY_DIR}/bin/lmp-sanitized)
  set(SANDPILE_LMP ${CMAKE_BINARY_DIR}/bin/lmp-sanitized CACHE FILEPATH
      "The lmp the plugin tests and the demo run" FORCE)
  target_link_options(sandpileplugin PRIVATE LINKER:-z,nodelete)
endif()

set(SANDPILE_PLUGIN_TARGET sandpileplugin CACHE STRING "The sandpile LAMMPS plugin target" FORCE)
set(SANDPILE_PLUGIN_DIR ${CMAKE_BINARY_DIR}/lib/lammps-plugins CACHE PATH
    "Directory holding sandpileplugin.so" FORCE)
set(SANDPILE_PLUGIN ${SANDPILE_PLUGIN_DIR}/sandpileplugin.so CACHE FILEPATH
    "Path of the sandpile plugin shared object" FORCE)

# --- <build>/bin/lmp: the lmp with the plugin loaded ----------------------------------------
set(SANDPILE_LMP_WRAPPER ${CMAKE_BINARY_DIR}/bin/lmp CACHE FILEPATH
    "Wrapper that runs SANDPILE_LMP with the sandpile plugin" FORCE)
configure_file(lmp-wrapper.sh.in ${CMAKE_BINARY_DIR}/bin/lmp @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
