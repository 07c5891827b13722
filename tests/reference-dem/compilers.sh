#!/usr/bin/env bash
# The same bits from another compiler: the reference DEM built with Clang in a tree of its own
# (the flags of reference-dem/CMakeLists.txt: -ffp-contract=off, no fast-math) runs the same
# 1000-time-unit experiment as the GCC build under test, and the two series must be identical,
# data row for data row (the parameter lines name each build's commit and may differ in
# nothing else that matters).
#   compilers.sh SANDPILE_DEM(gcc build) REPO WORKDIR
set -euo pipefail
dem_gcc=$1
repo=$2
work=$3
fail() { echo "compilers: $*" >&2; exit 1; }
command -v clang++ > /dev/null || fail "clang++ not found (scripts/install-deps.sh installs Debian's clang)"
mkdir -p "$work"
tree=$work/clang-build
if [ ! -x "$tree/bin/sandpile-dem" ]; then
  CC=clang CXX=clang++ cmake -S "$repo" -B "$tree" -DCMAKE_BUILD_TYPE=Release \
    -DSANDPILE_WITH_LAMMPS=OFF -DSANDPILE_BUILD_TESTS=OFF -DSANDPILE_BUILD_BENCH=OFF > "$work/configure.log" 2>&1 ||
    fail "configure failed: $(tail -20 "$work/configure.log")"
fi
cmake --build "$tree" --target sandpile-dem -j"$(nproc)" > "$work/build.log" 2>&1 ||
  fail "the Clang build failed: $(tail -30 "$work/build.log")"
dem_clang=$tree/bin/sandpile-dem
cd "$work"
args=(--mode paper --coulomb truncate --duration 1000 -T 2 -H 20 --seed 6 --quiet)
"$dem_gcc" "${args[@]}" -o gcc 2> gcc.log || fail "the GCC build's run failed: $(cat gcc.log)"
"$dem_clang" "${args[@]}" -o clang 2> clang.log || fail "the Clang build's run failed: $(cat clang.log)"
for k in top energy; do
  rows=$(grep -vc '^#' gcc.$k.txt)
  [ "$rows" -gt 100 ] || fail "gcc.$k.txt has only $rows rows"
  cmp -s <(grep -v '^#' gcc.$k.txt) <(grep -v '^#' clang.$k.txt) ||
    fail "the $k series differ between GCC and Clang: $(diff <(grep -v '^#' gcc.$k.txt) <(grep -v '^#' clang.$k.txt) | head -4)"
done
echo "compilers: $("$dem_gcc" --version) (GCC) and the Clang build ($(clang++ --version | head -1)):" \
  "$(grep -vc '^#' gcc.top.txt) top and $(grep -vc '^#' gcc.energy.txt) energy rows identical"
