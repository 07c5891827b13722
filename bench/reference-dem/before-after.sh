#!/usr/bin/env bash
# Two builds of the reference DEM side by side: the same pile, the same run, the two
# executables alternately, RUNS times each, in each mode; prints the steps per CPU second of
# every run, the medians and the ratio after/before. For a change that must not slow the engine
# (build the commit before it in another tree and pass both executables).
#
#   bash bench/reference-dem/before-after.sh BEFORE_EXE AFTER_EXE
#   env: RUNS (7), STEPS (20000), PILE (a pile checkpoint; default: grown here, ~1 min),
#        MODES ("paper lammps"), BEFORE_ARGS, AFTER_ARGS (more options for either side, e.g.
#        the same executable twice with BEFORE_ARGS="--skin 0.3" AFTER_ARGS="--skin 0.4")
# Steps per CPU second, not wall time: on a machine shared with other work this is the fair
# figure (the engine is single-threaded). Besides the medians, the median and the range of the
# ratios of the pairs (run r of after over run r of before, run one after the other) and the
# load average before and after.
set -euo pipefail
[ $# -eq 2 ] || { sed -n '2,15p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
before=$(realpath "$1") after=$(realpath "$2")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=bench/lib/common.sh
source "$here/../lib/common.sh"
for exe in "$before" "$after"; do
  [ -x "$exe" ] || { echo "before-after: $exe is not an executable" >&2; exit 1; }
done
runs=${RUNS:-7}
steps=${STEPS:-20000}
modes=${MODES:-paper lammps}
bench_workdir before-after
cd "$work"
# shellcheck source=pile.sh
source "$here/pile.sh"
bench_pile "$after"
duration=$(awk -v s="$steps" 'BEGIN {printf "%g", s * 1e-3}')
cpu_rate() { # exe mode seed [options]
  local out exe=$1 mode=$2 seed=$3
  shift 3
  out=$("$exe" --mode "$mode" --initial "$pile" --duration "$duration" --T 2 --H 20 --seed "$seed" \
    --formats txt -o run --quiet "$@" 2>&1) || { echo "before-after: $exe failed: $out" >&2; exit 1; }
  sed -n 's/.*; CPU [0-9.]* s, \([0-9.]*\) steps\/s).*/\1/p' <<<"$out"
}
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
for mode in $modes; do
  b=() a=() q=()
  for r in $(seq 1 "$runs"); do
    # shellcheck disable=SC2086
    b+=("$(cpu_rate "$before" "$mode" "$r" ${BEFORE_ARGS:-})")
    # shellcheck disable=SC2086
    a+=("$(cpu_rate "$after" "$mode" "$r" ${AFTER_ARGS:-})")
    q+=("$(awk -v a="${a[-1]}" -v b="${b[-1]}" 'BEGIN {printf "%.4f", a / b}')")
    printf '%s mode, run %d: before %7.0f  after %7.0f steps per CPU second, ratio %s\n' "$mode" "$r" \
      "${b[-1]}" "${a[-1]}" "${q[-1]}"
  done
  bm=$(median_of "${b[@]}") am=$(median_of "${a[@]}") qm=$(median_of "${q[@]}")
  qlo=$(printf '%s\n' "${q[@]}" | sort -g | head -1) qhi=$(printf '%s\n' "${q[@]}" | sort -g | tail -1)
  printf '%s mode: median before %.0f, after %.0f steps per CPU second, after/before %s; paired ratios: median %.3f, range %.3f-%.3f (%d runs each, %d steps)\n' \
    "$mode" "$bm" "$am" "$(awk -v a="$am" -v b="$bm" 'BEGIN {printf "%.3f", a / b}')" "$qm" "$qlo" "$qhi" "$runs" "$steps"
done
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
