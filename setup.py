"""setuptools' build of the Python module `sandpile` (pyproject.toml; docs/python.md, "pip").

build_ext configures CMake with the module and the libraries it links only (no LAMMPS, no
tests, no benchmarks), builds the target sandpile_python and copies the extension
sandpile/_core*.so it makes into the wheel; the pure Python files come from python/sandpile.

Environment:
  SANDPILE_CMAKE_BUILD_DIR   an existing CMake build tree of this source tree to build the
                             target in (configured as it is, not reconfigured); without it a
                             tree of its own under setuptools' build directory
  SANDPILE_CMAKE_ARGS        more arguments for that configure step (split on white space)
  SANDPILE_BUILD_BASE        setuptools' build directory (default build-python)
  CMAKE_BUILD_PARALLEL_LEVEL the build's jobs (default: the number of processors)
"""

import glob
import os
import re
import shutil
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))
BUILD_BASE = os.environ.get("SANDPILE_BUILD_BASE", "build-python")


def project_version():
    with open(os.path.join(HERE, "CMakeLists.txt"), encoding="utf-8") as f:
        match = re.search(r"project\(\s*sandpile\s+VERSION\s+([0-9][0-9.]*)", f.read())
    if not match:
        raise RuntimeError("CMakeLists.txt: no 'project(sandpile VERSION x.y.z' found")
    return match.group(1)


def cmake_home(cache):
    """The source directory of a CMake build tree, from its CMakeCache.txt."""
    with open(cache, encoding="utf-8") as f:
        for line in f:
            if line.startswith("CMAKE_HOME_DIRECTORY:"):
                return line.split("=", 1)[1].strip()
    raise RuntimeError(f"{cache}: no CMAKE_HOME_DIRECTORY")


class CMakeBuildExt(build_ext):
    """Builds the extension sandpile._core with CMake, not with setuptools' compiler."""

    def run(self):
        cmake = shutil.which("cmake")
        if cmake is None:
            raise RuntimeError("cmake not found on PATH: the module sandpile is built with CMake "
                               "(Debian cmake; scripts/install-deps.sh installs it)")
        build_dir = os.environ.get("SANDPILE_CMAKE_BUILD_DIR")
        if build_dir:
            build_dir = os.path.abspath(build_dir)
            if not os.path.isfile(os.path.join(build_dir, "CMakeCache.txt")):
                raise RuntimeError(f"SANDPILE_CMAKE_BUILD_DIR={build_dir} is not a CMake build "
                                   "tree (no CMakeCache.txt)")
            source = cmake_home(os.path.join(build_dir, "CMakeCache.txt"))
            if os.path.realpath(source) != os.path.realpath(HERE):
                raise RuntimeError(f"SANDPILE_CMAKE_BUILD_DIR={build_dir} is the build tree of "
                                   f"{source}, not of {HERE}: its module is not this source's")
        else:
            build_dir = os.path.abspath(os.path.join(self.build_temp, "cmake"))
            os.makedirs(build_dir, exist_ok=True)
            args = [cmake, "-S", HERE, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release",
                    "-DSANDPILE_WITH_LAMMPS=OFF", "-DSANDPILE_BUILD_TESTS=OFF",
                    "-DSANDPILE_BUILD_BENCH=OFF", "-DSANDPILE_PYTHON=ON",
                    f"-DPython3_EXECUTABLE={sys.executable}"]
            args += os.environ.get("SANDPILE_CMAKE_ARGS", "").split()
            self.spawn(args)
        jobs = os.environ.get("CMAKE_BUILD_PARALLEL_LEVEL", str(os.cpu_count() or 1))
        self.spawn([cmake, "--build", build_dir, "--target", "sandpile_python", "-j", jobs])

        built = glob.glob(os.path.join(build_dir, "python", "sandpile", "_core.*"))
        if len(built) != 1:
            raise RuntimeError(f"{build_dir}/python/sandpile: expected one extension _core.*, "
                               f"found {built or 'none'} (was the module configured? CMake says "
                               "why not when pybind11 or Python's development files are missing)")
        for ext in self.extensions:
            target = self.get_ext_fullpath(ext.name)
            os.makedirs(os.path.dirname(target), exist_ok=True)
            shutil.copyfile(built[0], target)


os.makedirs(BUILD_BASE, exist_ok=True)
setup(
    version=project_version(),
    packages=["sandpile"],
    package_dir={"sandpile": "python/sandpile"},
    package_data={"sandpile": ["__init__.pyi", "py.typed"]},
    ext_modules=[Extension("sandpile._core", sources=[])],
    cmdclass={"build_ext": CMakeBuildExt},
    options={"build": {"build_base": BUILD_BASE}, "egg_info": {"egg_base": BUILD_BASE}},
    zip_safe=False,
)
