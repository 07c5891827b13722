# Run by cmake --install (cmake/Install.cmake, component lammps): copies the lmp the build uses
# and the liblammps.so* beside it into <prefix>/${SANDPILE_INSTALL_LAMMPSDIR} with run paths
# that name no build tree (lmp: $ORIGIN, so that it loads this liblammps, not Debian's of the
# same soname), then writes <prefix>/bin/sandpile-lmp with the commit the build recorded (never
# bin/lmp: that is Debian's lammps package's /usr/bin/lmp).
# file(INSTALL) adds DESTDIR itself; the other file commands need it spelled out.
set(_prefix "${CMAKE_INSTALL_PREFIX}")
set(_staged "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}")

if(SANDPILE_INSTALL_LAMMPS)
  set(_dest "${_prefix}/${SANDPILE_INSTALL_LAMMPSDIR}")
  get_filename_component(_lmp_dir "${SANDPILE_LMP_BINARY}" DIRECTORY)
  file(GLOB _libs LIST_DIRECTORIES false "${_lmp_dir}/liblammps.so.*")
  file(INSTALL "${SANDPILE_LMP_BINARY}" DESTINATION "${_dest}" USE_SOURCE_PERMISSIONS)
  if(_libs)
    file(INSTALL ${_libs} DESTINATION "${_dest}" USE_SOURCE_PERMISSIONS)
  endif()
  set(_staged_dest "${_staged}/${SANDPILE_INSTALL_LAMMPSDIR}")
  file(RPATH_SET FILE "${_staged_dest}/lmp" NEW_RPATH "$ORIGIN")
  foreach(_lib IN LISTS _libs)
    get_filename_component(_name "${_lib}" NAME)
    if(NOT IS_SYMLINK "${_staged_dest}/${_name}")
      file(RPATH_SET FILE "${_staged_dest}/${_name}" NEW_RPATH "")
    endif()
  endforeach()
endif()

set(SANDPILE_GIT_COMMIT unknown)
if(EXISTS "${SANDPILE_COMMIT_HEADER}")
  file(STRINGS "${SANDPILE_COMMIT_HEADER}" _line REGEX "^#define SANDPILE_GIT_COMMIT ")
  if(_line MATCHES "\"([^\"]+)\"")
    set(SANDPILE_GIT_COMMIT "${CMAKE_MATCH_1}")
  endif()
endif()
# Configured beside its destination (not in the build tree: installs may run side by side).
set(_configured "${_staged}/${SANDPILE_INSTALL_BINDIR}/.sandpile-lmp.configured")
configure_file("${SANDPILE_WRAPPER_IN}" "${_configured}" @ONLY)
file(INSTALL "${_configured}" DESTINATION "${_prefix}/${SANDPILE_INSTALL_BINDIR}" RENAME sandpile-lmp
     FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                      WORLD_READ WORLD_EXECUTE)
file(REMOVE "${_configured}")
