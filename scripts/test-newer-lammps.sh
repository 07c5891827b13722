#!/usr/bin/env bash
# The plugin's tests against the newer LAMMPS most users have: LAMMPS 4 Feb 2025, built from
# Debian trixie's source package in a build tree of its own (cached there like the default
# tree's LAMMPS), then `ctest -L plugin` on it. CI runs it after scripts/test.sh.
#   SANDPILE_NEWER_BUILD_DIR   build tree (default: ./build-lammps2025)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SANDPILE_NEWER_BUILD_DIR:-$repo/build-lammps2025}
jobs=$(nproc)
bash "$repo/scripts/install-deps.sh"
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release \
  -DSANDPILE_LAMMPS_DEBIAN_SPEC=lammps=20250204+dfsg.1-2 -DSANDPILE_LAMMPS_DEBIAN_SUITE=trixie
cmake --build "$build" --target test_plugin -j"$jobs"
ctest --test-dir "$build" -L plugin --output-on-failure -j"$jobs"
