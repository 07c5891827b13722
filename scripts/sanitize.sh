#!/usr/bin/env bash
# Build a second tree with AddressSanitizer (LeakSanitizer included) and UndefinedBehaviorSanitizer
# and run the whole test suite in it (docs/hardening.md#sanitizers). Not part of CI: it takes
# longer than the plain suite (figures in the docs).
#
#   bash scripts/sanitize.sh [CTEST_ARGS...]      e.g. -L analysis, or -R BadArguments
#
#   SANDPILE_SANITIZE_DIR   the tree (default ./build-asan)
#   SANDPILE_SANITIZE       the sanitizers (default address,undefined)
#   SANDPILE_LAMMPS_SOURCE_DIR, SANDPILE_LAMMPS_EXECUTABLE
#                           a plugin-capable LAMMPS to reuse (source tree and its lmp). Default:
#                           the main tree's (./build/lammps) when it has one, else the sanitizer
#                           tree builds its own from Debian's source package, as ./build does.
#                           Either way LAMMPS itself is not instrumented: the tests run it with
#                           the sanitizer runtimes preloaded (cmake/Sanitizers.cmake).
#   SANDPILE_JOBS           parallel build jobs and tests (default: nproc)
#   SANDPILE_CMAKE_ARGS     extra arguments for the cmake configure step
#
# Every sanitizer report of every process the tests start (also of a program a test expects to
# fail, whose exit status alone would hide it) is written to <tree>/sanitizer-reports/; the
# script fails if the suite fails or if any report is there, and prints them.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
tree=${SANDPILE_SANITIZE_DIR:-$repo/build-asan}
sanitizers=${SANDPILE_SANITIZE:-address,undefined}
jobs=${SANDPILE_JOBS:-$(nproc)}

bash "$repo/scripts/install-deps.sh"

lammps_args=()
lmp_src=${SANDPILE_LAMMPS_SOURCE_DIR:-}
lmp_exe=${SANDPILE_LAMMPS_EXECUTABLE:-}
if [ -z "$lmp_src" ] && [ -x "$repo/build/lammps/build/lmp" ] &&
  [ -f "$repo/build/lammps/source/lammps/src/lammpsplugin.h" ]; then
  lmp_src=$repo/build/lammps/source/lammps
  lmp_exe=$repo/build/lammps/build/lmp
fi
if [ -n "$lmp_src" ]; then
  echo "sanitize: reusing the LAMMPS in $lmp_src ($lmp_exe)"
  lammps_args=(-DSANDPILE_LAMMPS_SOURCE_DIR="$lmp_src" -DSANDPILE_LAMMPS_EXECUTABLE="$lmp_exe")
else
  echo "sanitize: no LAMMPS to reuse: $tree builds its own (about 5 minutes on 2 cores)"
fi

# (no fuzz smoke: the fuzz targets are built with ASan and UBSan in a clang tree of their own)
# shellcheck disable=SC2086
cmake -S "$repo" -B "$tree" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSANDPILE_SANITIZE="$sanitizers" \
  -DSANDPILE_BUILD_BENCH=OFF -DSANDPILE_FUZZ_SMOKE=OFF "${lammps_args[@]}" ${SANDPILE_CMAKE_ARGS:-}
cmake --build "$tree" -j"$jobs"

reports=$tree/sanitizer-reports
rm -rf "$reports"
mkdir -p "$reports"
# detect_leaks is ASan's default on Linux, written out; the stack checks cost some speed.
export ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1:strict_string_checks=1"
export UBSAN_OPTIONS="log_path=$reports/ubsan:print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$repo/cmake/sanitizers/lsan.supp:print_suppressions=0"

start=$(date +%s)
status=0
ctest --test-dir "$tree" --output-on-failure -j"$jobs" "$@" || status=$?
seconds=$(($(date +%s) - start))

mapfile -t found < <(find "$reports" -type f | sort)
if [ "${#found[@]}" -gt 0 ]; then
  echo "sanitize: ${#found[@]} sanitizer report(s) in $reports:"
  for f in "${found[@]}"; do
    echo "---- $f"
    head -n 60 "$f"
  done
  [ "$status" -ne 0 ] || status=1
fi
echo "sanitize: -fsanitize=$sanitizers, ctest exit status $status, ${#found[@]} sanitizer reports," \
  "tests ran in $seconds s"
exit "$status"
