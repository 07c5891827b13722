#!/usr/bin/env bash
# Reference DEM vs stock LAMMPS on the same pile: same discs (LAMMPS reads the DEM's pile as a
# data file), same contact law (pair_style granular hooke/mass_velocity/linear_history/
# limit_damping with k_IJ = k_n m_r(I,J), as inputs/sandpile.in; the DEM in its
# LAMMPS-equivalent mode), same dt = 1e-3, same feed (T = 2, H = 20) and removal, one core.
# The engines run alternately, RUNS times each, STEPS steps per run; the script prints the
# steps/s of every run, the medians and their ratio, from wall-clock time and from CPU time
# (steps per CPU second: on a machine shared with other work this is the fair figure; LAMMPS's
# is its loop time times its "% CPU use").
# A third engine, stock LAMMPS with pair_style gran/hooke/history (one k for all pairs, no
# limit_damping: not the project's contact law, but the fastest stock granular pair style), is
# timed alongside as the speed reference the contact law does not constrain.
#
#   bash bench/reference-dem/bench.sh [BUILD_DIR]
#   env: RUNS (5), STEPS (20000), PILE (a pile checkpoint; default: grown here, ~1 min),
#        SANDPILE_DEM (<build>/bin/sandpile-dem), SANDPILE_LMP_WRAPPER (<build>/bin/lmp),
#        MODE (lammps: the DEM's LAMMPS-equivalent mode; paper: its AB2 paper mode),
#        COULOMB (truncate; paper mode's rule: truncate, freeze-growth or freeze),
#        FEED (yes; no: the pile without feeding, both engines removing the discs that fall off
#        the floor, as issue 19 measured it; STEPS=30000 for its figures),
#        HH_SKIN (0.2; the neighbour skin of the gran/hooke/history runs: 0.5 is Debian's stock input's)
# Last, bench/reference-dem/floors.cpp (if built) times what the hardware allows for the DEM's
# hot loops at this pile's disc and pair counts.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=bench/lib/common.sh
source "$here/../lib/common.sh"
bench_build "${1:-}"
dem=${SANDPILE_DEM:-$build/bin/sandpile-dem}
lmp=${SANDPILE_LMP_WRAPPER:-$build/bin/lmp}
runs=${RUNS:-5}
steps=${STEPS:-20000}
mode=${MODE:-lammps}
coulomb=${COULOMB:-truncate}
feed=${FEED:-yes}
hh_skin=${HH_SKIN:-0.2}
case $feed in
  yes) dem_T=2 ;;
  no) dem_T=0 ;;
  *) echo "bench: FEED must be yes or no, not '$feed'" >&2; exit 2 ;;
esac
for exe in "$dem" "$lmp"; do
  [ -x "$exe" ] || { echo "bench: $exe is not an executable (build first)" >&2; exit 1; }
done
dem=$(realpath "$dem") lmp=$(realpath "$lmp") # the runs happen in a directory of their own
bench_workdir bench
cd "$work"

# shellcheck source=pile.sh
source "$here/pile.sh"
bench_pile "$dem"
"$dem" --mode lammps --initial "$pile" --duration 0 --formats txt -o zero \
  --write-lammps-data pile.data --quiet 2>/dev/null
discs=$(awk '/ atoms$/ {print $1 - 80; exit}' pile.data)
duration=$(awk -v s="$steps" 'BEGIN {printf "%g", s * 1e-3}')

dem_rates=() lmp_rates=() dem_cpus=() lmp_cpus=() hh_cpus=()
# steps per CPU second of a LAMMPS run: loop time and "% CPU use" of its screen output
lmp_cpu_rate() { # screen-file
  local loop cpu
  loop=$(awk '/^Loop time of/ {print $4}' "$1")
  [ -n "$loop" ] || { echo "bench: LAMMPS failed:" >&2; tail -20 "$1" >&2; exit 1; }
  cpu=$(awk '/% CPU use/ {sub("%", "", $1); print $1}' "$1")
  awk -v t="$loop" -v s="$steps" -v c="$cpu" 'BEGIN {printf "%.0f", s / t * 100 / c}'
}
for r in $(seq 1 "$runs"); do
  out=$("$dem" --mode "$mode" --coulomb "$coulomb" --initial "$pile" --duration "$duration" --T "$dem_T" \
    --H 20 --seed "$r" --formats txt -o dem --quiet 2>&1)
  dem_rate=$(sed -n 's/.*steps in [0-9.]* s (\([0-9.]*\) steps\/s;.*/\1/p' <<<"$out")
  dem_cpu=$(sed -n 's/.*; CPU [0-9.]* s, \([0-9.]*\) steps\/s).*/\1/p' <<<"$out")
  "$lmp" -in "$here/lammps-pile.in" -var data pile.data -var steps "$steps" -var seed "$r" \
    -var feed "$feed" -log none -screen lmp.out >/dev/null 2>&1 || true
  loop=$(awk '/^Loop time of/ {print $4}' lmp.out)
  [ -n "$loop" ] || { echo "bench: LAMMPS failed:" >&2; tail -20 lmp.out >&2; exit 1; }
  lmp_rate=$(awk -v t="$loop" -v s="$steps" 'BEGIN {printf "%.0f", s / t}')
  lmp_cpu=$(lmp_cpu_rate lmp.out)
  "$lmp" -in "$here/lammps-pile.in" -var data pile.data -var steps "$steps" -var seed "$r" \
    -var feed "$feed" -var pair hooke/history -var skin "$hh_skin" -log none -screen hh.out >/dev/null 2>&1 || true
  hh_cpu=$(lmp_cpu_rate hh.out)
  printf 'run %d: wall: sandpile-dem %7.0f  lammps %7.0f steps/s | CPU: sandpile-dem %7.0f  lammps %7.0f  lammps gran/hooke/history %7.0f steps/s\n' \
    "$r" "$dem_rate" "$lmp_rate" "$dem_cpu" "$lmp_cpu" "$hh_cpu"
  dem_rates+=("$dem_rate")
  lmp_rates+=("$lmp_rate")
  dem_cpus+=("$dem_cpu")
  lmp_cpus+=("$lmp_cpu")
  hh_cpus+=("$hh_cpu")
done
dem_med=$(median_of "${dem_rates[@]}")
lmp_med=$(median_of "${lmp_rates[@]}")
echo "pile: $discs discs on 80 floor discs; $steps steps per run, $runs runs each, alternating; feed: $feed"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
dem_cmed=$(median_of "${dem_cpus[@]}")
lmp_cmed=$(median_of "${lmp_cpus[@]}")
ratio() { awk -v a="$1" -v b="$2" 'BEGIN {printf "%.2f", a / b}'; }
printf 'median wall: sandpile-dem (%s mode) %.0f steps/s, stock LAMMPS %.0f steps/s, ratio %s\n' \
  "$mode" "$dem_med" "$lmp_med" "$(ratio "$dem_med" "$lmp_med")"
printf 'median CPU:  sandpile-dem (%s mode) %.0f steps/s, stock LAMMPS %.0f steps/s, ratio %s\n' \
  "$mode" "$dem_cmed" "$lmp_cmed" "$(ratio "$dem_cmed" "$lmp_cmed")"
hh_cmed=$(median_of "${hh_cpus[@]}")
printf 'median CPU:  sandpile-dem (%s mode) %.0f steps/s, stock LAMMPS gran/hooke/history (skin %s) %.0f steps/s, ratio %s\n' \
  "$mode" "$dem_cmed" "$hh_skin" "$hh_cmed" "$(ratio "$dem_cmed" "$hh_cmed")"
printf 'paper-length point (1.02e8 steps) at the median CPU rate: sandpile-dem %.0f min, LAMMPS %.0f min, gran/hooke/history %.0f min\n' \
  "$(awk -v r="$dem_cmed" 'BEGIN {print 1.02e8 / r / 60}')" "$(awk -v r="$lmp_cmed" 'BEGIN {print 1.02e8 / r / 60}')" \
  "$(awk -v r="$hh_cmed" 'BEGIN {print 1.02e8 / r / 60}')"
floors=$build/bench/reference-dem/sandpile-dem-floors
if [ -x "$floors" ]; then
  "$floors" "$((discs + 80))" "$(awk '/listed pairs/ {for (k = 1; k <= NF; ++k) if ($k == "listed") print $(k - 1)}' <<<"$out")"
fi
