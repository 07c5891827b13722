#!/usr/bin/env bash
# Strong scaling of the LAMMPS path on a wide pile: inputs/sandpile.in on 1 and more MPI ranks,
# with LAMMPS's own grid (-var layout auto), slabs across the floor (-var layout x) and slabs
# whose boundaries follow the discs (-var layout x -var rebalance R). For a floor of w >= 640
# discs (about 50,000), where one core is too slow for a paper-length point.
#
#   bash bench/plugin/strong-scaling.sh [BUILD_DIR]
#   env: PILE (a sandpile-dem checkpoint or saved state of the pile; default: grown here, see
#        below), W (its floor width, 640), RANKS ("1 2"), LAYOUTS ("auto x x+rebalance"),
#        RUN (time units per run, 2), REBALANCE (time units between rebalances, 0.5),
#        REPEATS (3), SANDPILE_DEM (<build>/bin/sandpile-dem)
# The pile grown here: sandpile-dem in LAMMPS-equivalent mode, fed fast (every 0.025 time units
# for 1700, released over x uniform in +-w/4 so that a disc does not start inside the one
# before it), as bench/reference-dem/scaling.sh grows its wide piles: a speed test needs the
# disc count and the shape, not the campaign's steady state. It is converted to a LAMMPS
# restart by bench/reference-dem/lammps-pile.in (-var feed no -var steps 0 -var save yes).
# Each run feeds (T = 2, H = 20) from the same restart; the figure is steps per wall second of
# LAMMPS's loop, the median of REPEATS rounds (each round runs every setting once, so that a
# drift of the machine falls on all alike). With fewer free cores than ranks the figures say
# nothing: run it on an otherwise idle machine (the script prints the load).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=bench/lib/common.sh
source "$here/../lib/common.sh"
bench_build "${1:-}"
bench_lmp strong-scaling
dem=${SANDPILE_DEM:-$build/bin/sandpile-dem}
w=${W:-640}
ranks=${RANKS:-1 2}
layouts=${LAYOUTS:-auto x x+rebalance}
run=${RUN:-2}
rebalance=${REBALANCE:-0.5}
repeats=${REPEATS:-3}
[ -x "$dem" ] || { echo "strong-scaling: $dem is not an executable (build first)" >&2; exit 1; }
pile=${PILE:-}
if [ -n "$pile" ]; then
  [ -f "$pile" ] || { echo "strong-scaling: PILE=$pile is not a file" >&2; exit 1; }
  pile=$(realpath "$pile") # the runs happen in a folder of their own
fi
bench_workdir strong
cd "$work"
bench_mpi_as_root

if [ -z "$pile" ]; then
  echo "strong-scaling: growing the w = $w pile (1700 time units at T = 0.025; tens of minutes)" >&2
  "$dem" --mode lammps --floor-discs "$w" --duration 1700 -T 0.025 -H 20 \
    --release-jitter "$(awk -v w="$w" 'BEGIN {print w / 4}')" --seed 7 --formats txt -o grow \
    --save-state pile.ckpt --quiet 2>grow.log
  pile=$PWD/pile.ckpt
fi
"$dem" --mode lammps --initial "$pile" --floor-discs "$w" --duration 0 --formats txt -o zero \
  --write-lammps-data pile.data --quiet 2> convert-dem.out ||
  { echo "strong-scaling: writing the pile's data file failed:" >&2; cat convert-dem.out >&2; exit 1; }
"$lmp" -in "$repo/bench/reference-dem/lammps-pile.in" -var data pile.data -var feed no \
  -var steps 0 -var save yes -var restart pile.restart -log none -screen convert.out ||
  { echo "strong-scaling: converting the pile failed:" >&2; tail -20 convert.out >&2; exit 1; }

# one run: prints "steps_per_wall_second atoms max_over_mean_Nlocal"
one_run() { # ranks layout
  local np=$1 layout=$2 launch=() vars=()
  [ "$np" -gt 1 ] && launch=(mpirun --oversubscribe -np "$np")
  case $layout in
    auto) vars=(-var layout auto) ;;
    x) vars=(-var layout x) ;;
    x+rebalance) vars=(-var layout x -var rebalance "$rebalance") ;;
    *) echo "strong-scaling: unknown layout $layout (auto, x, x+rebalance)" >&2; exit 1 ;;
  esac
  "${launch[@]}" "$lmp" -in "$repo/inputs/sandpile.in" -var start pile -var pile pile.restart \
    -var T 2 -var H 20 -var seed 3 -var run "$run" -var prefix run "${vars[@]}" \
    -log run.log -screen none ||
    { echo "strong-scaling: LAMMPS failed ($np ranks, $layout):" >&2; tail -20 run.log >&2; exit 1; }
  awk '/^Loop time of/ {t = $4; n = $9; a = $12}
       /^Nlocal:/ {mean = $2; max = $4}
       END {printf "%.1f %d %.3f\n", n / t, a, (mean > 0 ? max / mean : 1)}' run.log
}

echo "machine: $(lscpu | sed -n 's/^Model name: *//p'), $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "pile: w = $w; $run time units per run (T = 2, H = 20), $repeats rounds; medians"
declare -A rates=() imbalance=()
atoms=0
for r in $(seq 1 "$repeats"); do
  for np in $ranks; do
    for layout in $layouts; do
      [ "$np" -eq 1 ] && [ "$layout" != auto ] && continue # one rank has one grid
      read -r rate atoms imb <<<"$(one_run "$np" "$layout")"
      rates[$np.$layout]="${rates[$np.$layout]:-} $rate"
      imbalance[$np.$layout]=$imb
    done
  done
done
echo "atoms: $atoms"
# shellcheck disable=SC2086
base=$(median_of ${rates[1.auto]})
printf '%6s %-12s %14s %10s %11s %22s\n' ranks layout "steps/wall s" speed-up efficiency "max/mean discs a rank"
for np in $ranks; do
  for layout in $layouts; do
    [ -n "${rates[$np.$layout]:-}" ] || continue
    # shellcheck disable=SC2086
    m=$(median_of ${rates[$np.$layout]})
    awk -v np="$np" -v l="$layout" -v m="$m" -v b="$base" -v i="${imbalance[$np.$layout]}" \
      -v all="${rates[$np.$layout]}" -v n="$atoms" \
      'BEGIN {printf "%6d %-12s %14.1f %10.2f %11.2f %22.3f   (ns per disc-step per rank %.1f; runs:%s)\n",
              np, l, m, m / b, m / b / np, i, 1e9 * np / (m * n), all}'
  done
done
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
