# cpack -G DEB (in the build tree): sandpile-top_<version>_amd64.deb, everything
# cmake/Install.cmake installs, under /usr.
#
# Depends: the Debian packages of the libraries the installed ELF files link (readelf -d:
# NEEDED, resolved with ldconfig and dpkg -S on Debian 12 bookworm), and of the programs they
# run: gnuplot (sandpile-analyze's plots), ffmpeg (movies), mpirun (openmpi-bin), Python 3 with
# numpy (the module's ABI is the Python it was built for), and what find_package(sandpile) needs
# (SANDPILE_DEB_CMAKE_PACKAGE_DEPENDS): libhdf5-dev (HDF5's library to link) and pkg-config
# (cmake/sandpileConfig.cmake.in finds HDF5 through its hdf5-serial.pc). tests/install checks
# that every library the unpacked files load belongs to a package listed here; on another
# release set SANDPILE_DEB_DEPENDS (and SANDPILE_DEB_LAMMPS_DEPENDS).
set(SANDPILE_DEB_DEPENDS
    "libc6, libgcc-s1, libstdc++6, zlib1g, libhdf5-103-1, libfftw3-double3, gnuplot-nox | gnuplot, ffmpeg"
    CACHE STRING "Depends of the .deb (Debian package names)")
set(SANDPILE_DEB_CMAKE_PACKAGE_DEPENDS "libhdf5-dev, pkgconf | pkg-config"
    CACHE STRING "Depends the .deb adds for find_package(sandpile): HDF5 to link, pkg-config to find it")
set(SANDPILE_DEB_LAMMPS_DEPENDS "libopenmpi3, openmpi-bin, libpng16-16, libjpeg62-turbo"
    CACHE STRING "Depends the .deb adds when it holds lmp and the plugin (SANDPILE_WITH_LAMMPS)")

set(_depends "${SANDPILE_DEB_DEPENDS}")
if(SANDPILE_DEB_CMAKE_PACKAGE_DEPENDS)
  string(APPEND _depends ", ${SANDPILE_DEB_CMAKE_PACKAGE_DEPENDS}")
endif()
if(SANDPILE_WITH_LAMMPS AND TARGET sandpileplugin)
  string(APPEND _depends ", ${SANDPILE_DEB_LAMMPS_DEPENDS}")
endif()
if(TARGET sandpile_python)
  execute_process(COMMAND ${SANDPILE_PYTHON_EXECUTABLE} -c
                          "import sys; print(sys.version_info[0], sys.version_info[1], sys.version_info[1] + 1)"
                  OUTPUT_VARIABLE _py OUTPUT_STRIP_TRAILING_WHITESPACE)
  separate_arguments(_py)
  list(GET _py 0 _major)
  list(GET _py 1 _minor)
  list(GET _py 2 _next)
  string(APPEND _depends ", python3 (>= ${_major}.${_minor}), python3 (<< ${_major}.${_next}), "
                         "python3-numpy")
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME sandpile-top)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# Maintainer: a name and an address (Debian policy 5.6.2)
set(SANDPILE_DEB_MAINTAINER
    "Sandpiletop maintainers <maintainers@users.noreply.sandpiletop.example>"
    CACHE STRING "Maintainer of the .deb: Name <address>")
set(CPACK_PACKAGE_CONTACT "${SANDPILE_DEB_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${SANDPILE_DEB_MAINTAINER}")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE amd64)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${_depends}")
# For find_package(sandpile) in a consumer's build: CMake (HDF5 and pkg-config are in Depends).
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "cmake")
# (CPack puts the summary on the Description line and indents these lines under it.)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "sandpile-dem (the reference DEM), sandpile-analyze (spectra, \
exponents, switching statistics),
sandpile-lmp (LAMMPS with the sandpile plugin) and its inputs, the Python module sandpile, and
libsandpile with its CMake package (find_package(sandpile)). Installs beside Debian's lammps,
whose /usr/bin/lmp it leaves alone. After C. Urabe, J. Phys. Soc. Jpn. 74, 2475 (2005).")
include(CPack)

if(SANDPILE_BUILD_TESTS)
  add_subdirectory(tests/install)
endif()
