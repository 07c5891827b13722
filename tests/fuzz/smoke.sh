#!/usr/bin/env bash
# The fuzz smoke (ctest label `fuzz`): the libFuzzer targets of tests/fuzz built with clang in
# a tree of their own, each run for a few seconds on its seed corpus, so that CI keeps them
# building and catches a reader that now crashes, leaks or hangs on the seeds or near them.
# The long runs and how to reproduce a finding: docs/hardening.md#fuzzing.
#
#   smoke.sh build <tree>                     configure <tree> (clang, SANDPILE_FUZZ=ON, no
#                                             LAMMPS, no tests) and build the smoke targets
#   smoke.sh run <tree> <target> [seconds]    fuzz one target (default 20 s); fails on a
#                                             crash, a sanitizer report, a leak or a timeout
#
#   CC, CXX            the compilers of the fuzz tree (default clang, clang++)
#   SANDPILE_FUZZ_JOBS build jobs (default: the number of cores)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
# The targets the smoke runs; fuzz_series_hdf5_raw (HDF5's own parser, which crashes on some
# corrupt files) is for the long runs only.
targets=(series_text series_hdf5 dump dump_gzip checkpoint config)

usage()
{
  sed -n '/^#   smoke.sh/,/^#$/p' "${BASH_SOURCE[0]}" >&2
  exit 2
}

[ $# -ge 2 ] || usage
command=$1
tree=$2

case $command in
build)
  cc=${CC:-clang}
  cxx=${CXX:-clang++}
  for c in "$cc" "$cxx"; do
    if ! command -v "$c" > /dev/null; then
      echo "smoke.sh: $c not found: the fuzz targets need clang and its libFuzzer runtime" \
           "(scripts/install-deps.sh installs Debian's clang and libclang-rt-dev)" >&2
      exit 1
    fi
  done
  mkdir -p "$tree"
  CC=$cc CXX=$cxx cmake -S "$repo" -B "$tree" -DSANDPILE_FUZZ=ON -DSANDPILE_WITH_LAMMPS=OFF \
    -DSANDPILE_BUILD_TESTS=OFF -DSANDPILE_BUILD_BENCH=OFF > "$tree/configure.log" 2>&1 || {
    cat "$tree/configure.log" >&2
    exit 1
  }
  cmake --build "$tree" -j"${SANDPILE_FUZZ_JOBS:-$(nproc)}" \
    --target "${targets[@]/#/fuzz_}"
  ;;
run)
  [ $# -ge 3 ] || usage
  target=$3
  seconds=${4:-20}
  exe=$tree/fuzz/fuzz_$target
  seeds=$repo/tests/fuzz/corpus/$target
  [ -x "$exe" ] || { echo "smoke.sh: $exe not built (smoke.sh build $tree)" >&2; exit 1; }
  [ -d "$seeds" ] || { echo "smoke.sh: no seed corpus $seeds" >&2; exit 1; }
  work=$tree/smoke/$target
  rm -rf "$work"
  mkdir -p "$work/corpus" "$work/artifacts"
  options=(-max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1
           -error_exitcode=1 -timeout_exitcode=1 -artifact_prefix="$work/artifacts/")
  dict=$repo/tests/fuzz/$target.dict
  [ -f "$dict" ] && options+=(-dict="$dict")
  # New inputs go to the scratch corpus; the committed seeds are read, never written.
  status=0
  "$exe" "${options[@]}" "$work/corpus" "$seeds" > "$work/log" 2>&1 || status=$?
  grep -E '^#[0-9]+ +DONE|^stat::(number_of_executed_units|peak_rss_mb)' "$work/log" || true
  if [ "$status" -ne 0 ]; then
    grep -v -E '^#[0-9]+ +(NEW|REDUCE|pulse)' "$work/log" | tail -60 >&2
    for a in "$work"/artifacts/*; do
      [ -e "$a" ] || continue
      echo "smoke.sh: fuzz_$target failed on $a; reproduce with: $exe $a" >&2
    done
    exit 1
  fi
  ;;
*)
  usage
  ;;
esac
