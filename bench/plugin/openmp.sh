#!/usr/bin/env bash
# Does LAMMPS's OPENMP package make inputs/sandpile.in faster? On the ~1000-disc benchmark pile,
# one MPI rank, a LAMMPS built with the OPENMP package (and PLUGIN, for the sandpile plugin):
#
#   bash bench/plugin/openmp.sh OMP_LMP [BUILD_DIR] [REPEATS] [RUN_TIME] [THREADS]
#
# OMP_LMP: an lmp executable with the OPENMP and PLUGIN packages (Debian's lammps package and this
# project's build have no OPENMP; one way to get it is in docs/performance-log.md, "OPENMP").
# The sandpile plugin of BUILD_DIR is loaded into it. pair_style granular has no
# /omp variant in LAMMPS: with -sf omp it stays as it is, and only the neighbor list builds
# (npair .../omp), fix nve/sphere/omp and fix gravity/omp change. So the script also times
# pair_style gran/hooke/history, which has one (gran/hooke/history/omp): a copy of
# inputs/sandpile.in with that pair style (one k for all pairs, k_n m_r and k_t m_r of two mean
# discs: not the project's contact law, only the speed of what OPENMP offers).
# Every run: -var start pile from the benchmark pile of run-bench.sh (cached in
# BUILD_DIR/bench/plugin/bench-pile.restart), T = 2, H = 20, RUN_TIME time units (default 40);
# REPEATS rounds (default 5), each running every configuration once, in this order:
#   project       BUILD_DIR/bin/lmp (no OPENMP), pair granular
#   plain         OMP_LMP, pair granular, no suffix
#   omp-N         OMP_LMP, pair granular, -sf omp -pk omp N, for each N in THREADS (default "1")
#   hh-plain      OMP_LMP, gran/hooke/history, no suffix
#   hh-omp-N      OMP_LMP, gran/hooke/history/omp (-sf omp -pk omp N)
# Prints per configuration the median steps/s (wall clock), the median steps per CPU second, the
# ratio of the medians to plain (pair granular) or to hh-plain (gran/hooke/history), and the
# styles LAMMPS used (the pair style, the pair list build and the OpenMP threads of the last
# run's log).
# Work directory: BUILD_DIR/bench/plugin/openmp.
set -euo pipefail
# shellcheck source=bench/lib/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/common.sh"
[ $# -ge 1 ] || { sed -n '2,10p' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; exit 2; }
omp_lmp=$(readlink -f "$1")
bench_build "${2:-}"
repeats=${3:-5}
run_time=${4:-40}
threads=${5:-1}
bench_lmp openmp
[ -x "$omp_lmp" ] || { echo "openmp: $omp_lmp is not an executable" >&2; exit 1; }
"$omp_lmp" -h | sed -n '/^Installed packages:/,/^List of individual/p' | grep -qw OPENMP ||
  { echo "openmp: $omp_lmp has no OPENMP package (lmp -h: Installed packages)" >&2; exit 1; }
plugin=$(sed -n 's/^SANDPILE_PLUGIN="\(.*\)"$/\1/p' "$lmp")
[ -f "$plugin" ] || { echo "openmp: no sandpile plugin named in $lmp" >&2; exit 1; }
mkdir -p "$build/bench/plugin/openmp"
cd "$build/bench/plugin"
# shellcheck source=bench/plugin/bench-pile.sh
source "$repo/bench/plugin/bench-pile.sh"
cd openmp
ln -sf ../bench-pile.restart bench-pile.restart

cp "$repo/inputs/sandpile.in" granular.in
# gran/hooke/history: k_n = 1e4 m_r, k_t = 2e3 m_r with m_r of two discs of diameter 0.9
# (mass 0.81), normal damping 100 (times the pair's reduced mass), no tangential damping, mu = 0.5,
# dampflag 1: as bench/reference-dem/lammps-pile.in -var pair hooke/history
# shellcheck disable=SC2016  # ${I} ${J}: the input's own variables, literal here
sed -e 's|^pair_style      granular$|pair_style      gran/hooke/history 4050 810 100.0 0.0 0.5 1|' \
  -e 's|^    pair_coeff  ${I} ${J} hooke .*$|    pair_coeff  * *|' "$repo/inputs/sandpile.in" >hh.in
[ "$(grep -c 'gran/hooke/history\|pair_coeff  \* \*' hh.in)" = 2 ] ||
  { echo "openmp: inputs/sandpile.in no longer has the pair_style/pair_coeff lines this script edits" >&2; exit 1; }

# name | executable | input | extra arguments
configs=("project|$lmp|granular.in|" "plain|$omp_lmp|granular.in|")
for n in $threads; do configs+=("omp-$n|$omp_lmp|granular.in|-sf omp -pk omp $n"); done
configs+=("hh-plain|$omp_lmp|hh.in|")
for n in $threads; do configs+=("hh-omp-$n|$omp_lmp|hh.in|-sf omp -pk omp $n"); done

for c in "${configs[@]}"; do IFS='|' read -r name _ _ _ <<<"$c"; : >"$name.rates"; : >"$name.cpu"; done
for i in $(seq 1 "$repeats"); do
  for c in "${configs[@]}"; do
    IFS='|' read -r name exe input args <<<"$c"
    n=${args##* }
    # shellcheck disable=SC2086  # args: words
    OMP_NUM_THREADS=${n:-1} SANDPILE_PLUGIN=$plugin "$exe" -in "$input" $args -var plugin "$plugin" \
      -var start pile -var pile bench-pile.restart -var T 2 -var H 20 -var run "$run_time" \
      -var prefix "$name" -log "$name.$i.log" -screen none >"$name.out" 2>&1 ||
      { echo "openmp: $name failed:" >&2; tail -n 5 "$name.out" "$name.$i.log" >&2; exit 1; }
    steps_per_second "$name.$i.log" >>"$name.rates"
    steps_per_cpu_second "$name.$i.log" >>"$name.cpu"
  done
done

model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
echo "machine: $model, $(nproc) cores; 1 MPI rank; $repeats rounds of $run_time time units per run, T = 2, H = 20"
echo "OMP_LMP: $omp_lmp ($("$omp_lmp" -h | sed -n 's/^Large-scale Atomic\/Molecular Massively Parallel Simulator - \(.*\)$/\1/p' | head -n 1))"
printf '%-12s %10s %10s %8s %8s  %s\n' config "steps/s" "steps/CPUs" ratio "CPU rat." "styles (last run)"
for c in "${configs[@]}"; do
  IFS='|' read -r name _ _ _ <<<"$c"
  case $name in hh-*) base=hh-plain ;; *) base=plain ;; esac
  log=$name.$repeats.log
  styles="pair $(awk '/^  \(1\) pair/ {sub(",", "", $3); print $3; exit}' "$log"), list $(awk '/^      pair build:/ {print $3; exit}' "$log")"
  styles="$styles, $(sed -n 's/^.*% CPU use with [0-9]* MPI tasks x \([a-z0-9]*\) OpenMP threads$/\1/p' "$log" | tail -n 1) OpenMP threads"
  printf '%-12s %10s %10s %8s %8s  %s\n' "$name" "$(median <"$name.rates")" "$(median <"$name.cpu")" \
    "$(awk -v a="$(median <"$name.rates")" -v b="$(median <"$base.rates")" 'BEGIN {printf "%.3f", a / b}')" \
    "$(awk -v a="$(median <"$name.cpu")" -v b="$(median <"$base.cpu")" 'BEGIN {printf "%.3f", a / b}')" "$styles"
done
echo "ratio: of the medians to plain (pair granular) or hh-plain (gran/hooke/history); wall clock, and per CPU second"
echo "load average after the runs: $(cut -d' ' -f1-3 /proc/loadavg)"
