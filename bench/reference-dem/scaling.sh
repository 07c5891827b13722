#!/usr/bin/env bash
# Cost as the pile grows: steps per CPU second and CPU nanoseconds per disc-step of the reference
# DEM (both modes) and of stock LAMMPS with the project's plugin (bench/reference-dem/
# lammps-pile.in: the same contact law and feed; 1 and 2 MPI ranks), on piles of floor widths 40,
# 80, 160 and 320 discs. Each of RUNS rounds runs every engine on every width, one after the
# other, from the same piles, feeding (T = 2, H = 20); medians over the rounds. A cost per
# disc-step that stays flat is O(N). (The DEM's disc count comes from its runs: with no DEM
# mode in MODES, the table has no disc counts.)
#
#   bash bench/reference-dem/scaling.sh [BUILD_DIR]
#   env: PILES ("W:FILE ..."; default: grown here, see below), WIDTHS ("40 80 160 320"),
#        STEPS (5000), RUNS (3), MODES ("paper lammps"), RULES (the DEM's --rebuild-rule, each
#        mode with each: "local"; "local global" sets them side by side),
#        SANDPILE_DEM (<build>/bin/sandpile-dem), SANDPILE_LMP_WRAPPER (<build>/bin/lmp; set it
#        to "" to leave LAMMPS out), RANKS ("1 2")
# Piles grown here (LAMMPS-equivalent mode, seed 7, H = 20; the wider floors fed faster so that
# they reach thousands of discs in affordable time, which is all a speed test needs, and over a
# wider release, x uniform in +-W/4, so that a fed disc does not start inside the one before it):
# w = 40, 1500 time units at T = 2; 80, 3000 at T = 2 (the pile of bench.sh); 160, 1500 at
# T = 0.25; 320, 1700 at T = 0.1. LAMMPS's CPU rate is its loop time times its "% CPU use"; with 2 ranks the
# figure is steps per wall second of the loop (both ranks), and on a machine whose second core
# is busy it says little.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=bench/lib/common.sh
source "$here/../lib/common.sh"
bench_build "${1:-}"
dem=${SANDPILE_DEM:-$build/bin/sandpile-dem}
lmp=${SANDPILE_LMP_WRAPPER-$build/bin/lmp}
widths=${WIDTHS:-40 80 160 320}
steps=${STEPS:-5000}
runs=${RUNS:-3}
modes=${MODES:-paper lammps}
rules=${RULES:-local}
ranks=${RANKS:-1 2}
[ -x "$dem" ] || { echo "scaling: $dem is not an executable (build first)" >&2; exit 1; }
if [ -n "$lmp" ] && ! [ -x "$lmp" ]; then
  echo "scaling: $lmp is not an executable; LAMMPS left out" >&2
  lmp=
fi
bench_workdir scaling
cd "$work"
bench_mpi_as_root

pile_of() { # width -> checkpoint (from PILES, or grown here)
  local w=$1 entry
  for entry in ${PILES:-}; do
    [ "${entry%%:*}" = "$w" ] && { echo "${entry#*:}"; return; }
  done
  local duration=3000 T=2 jitter=0.01
  case $w in
    40) duration=1500 ;;
    160) duration=1500 T=0.25 jitter=40 ;;
    320) duration=1700 T=0.1 jitter=80 ;;
  esac
  echo "scaling: growing the w = $w pile ($duration time units at T = $T) ..." >&2
  "$dem" --mode lammps --floor-discs "$w" --duration "$duration" -T "$T" -H 20 \
    --release-jitter "$jitter" --seed 7 --formats txt -o "grow$w" --save-state "pile$w.ckpt" \
    --quiet 2>"grow$w.log"
  echo "$PWD/pile$w.ckpt"
}
duration=$(awk -v s="$steps" 'BEGIN {printf "%g", s * 1e-3}')
dem_rate() { # mode-rule pile width seed -> "cpu_rate discs pairs"
  local out
  out=$("$dem" --mode "${1%-*}" --rebuild-rule "${1#*-}" --initial "$2" --floor-discs "$3" \
    --duration "$duration" -T 2 -H 20 --seed "$4" --formats txt -o run --quiet 2>&1) ||
    { echo "scaling: $dem failed: $out" >&2; exit 1; }
  sed -n 's/.*; CPU [0-9.]* s, \([0-9.]*\) steps\/s); discs: .* = \([0-9]*\) present.*; \([0-9]*\) listed pairs.*/\1 \2 \3/p' <<<"$out"
}
lmp_rate() { # ranks data seed -> steps per CPU second (1 rank) or per loop second (2 ranks)
  local launch=()
  [ "$1" -gt 1 ] && launch=(mpirun -np "$1")
  "${launch[@]}" "$lmp" -in "$here/lammps-pile.in" -var data "$2" -var steps "$steps" \
    -var seed "$3" -log none -screen lmp.out >/dev/null 2>&1 || true
  local loop cpu
  loop=$(awk '/^Loop time of/ {print $4}' lmp.out)
  [ -n "$loop" ] || { echo "scaling: LAMMPS failed:" >&2; tail -20 lmp.out >&2; exit 1; }
  cpu=$(awk '/% CPU use/ {sub("%", "", $1); print $1}' lmp.out)
  if [ "$1" -gt 1 ]; then
    awk -v t="$loop" -v s="$steps" 'BEGIN {printf "%.1f", s / t}'
  else
    awk -v t="$loop" -v s="$steps" -v c="$cpu" 'BEGIN {printf "%.1f", s / t * 100 / c}'
  fi
}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "$steps steps per run, $runs rounds of every engine on every width; medians"
printf '%6s %7s %7s | %-30s %12s %14s\n' width discs pairs engine "steps/CPU s" "ns/disc-step"
# the piles and engines of every width first, then the runs: each round runs every engine on every
# width, so that a drift of the machine's speed over minutes falls on all widths alike
declare -A pile_w=() rates=() discs_w=() pairs_w=()
engines=()
for mode in $modes; do
  for rule in $rules; do engines+=("dem-$mode-$rule"); done
done
if [ -n "$lmp" ]; then
  for r in $ranks; do engines+=("lammps-$r"); done
fi
for w in $widths; do
  pile_w[$w]=$(pile_of "$w")
  if [ -n "$lmp" ]; then
    "$dem" --mode lammps --initial "${pile_w[$w]}" --floor-discs "$w" --duration 0 --formats txt \
      -o zero --write-lammps-data "pile$w.data" --quiet 2>/dev/null
  fi
done
for r in $(seq 1 "$runs"); do
  for w in $widths; do
    for e in "${engines[@]}"; do
      case $e in
        dem-*)
          read -r rate discs pairs <<<"$(dem_rate "${e#dem-}" "${pile_w[$w]}" "$w" "$r")"
          discs_w[$w]=$discs pairs_w[$w]=$pairs
          ;;
        lammps-*) rate=$(lmp_rate "${e#lammps-}" "pile$w.data" "$r") ;;
      esac
      rates[$w.$e]="${rates[$w.$e]:-} $rate"
    done
  done
done
for w in $widths; do
  all=$((${discs_w[$w]:-0} + w))
  for e in "${engines[@]}"; do
    # shellcheck disable=SC2086
    m=$(median_of ${rates[$w.$e]})
    label=$e
    case $e in
      dem-*) e_=${e#dem-}; label="sandpile-dem ${e_%-*} (${e_#*-})" ;;
      lammps-1) label="LAMMPS, 1 rank" ;;
      lammps-*) label="LAMMPS, ${e#lammps-} ranks (wall)" ;;
    esac
    printf '%6d %7d %7d | %-30s %12.0f %14.1f   (runs:%s)\n' "$w" "$all" "${pairs_w[$w]:-0}" "$label" \
      "$m" "$(awk -v r="$m" -v n="$all" 'BEGIN {print 1e9 / (r * n)}')" "${rates[$w.$e]}"
  done
done
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
