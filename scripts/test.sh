#!/usr/bin/env bash
# Build everything (including a plugin-capable LAMMPS, cached in the build tree)
# and run the whole test suite through ctest.
#   SANDPILE_BUILD_DIR   build tree (default: ./build)
#   SANDPILE_CMAKE_ARGS  extra arguments for the cmake configure step
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SANDPILE_BUILD_DIR:-$repo/build}
jobs=$(nproc)

bash "$repo/scripts/install-deps.sh"
# shellcheck disable=SC2086
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release ${SANDPILE_CMAKE_ARGS:-}
cmake --build "$build" -j"$jobs"
ctest --test-dir "$build" --output-on-failure -j"$jobs"
