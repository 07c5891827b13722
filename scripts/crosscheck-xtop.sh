#!/usr/bin/env bash
# The mean of x_top over independent runs of both engines: LAMMPS (inputs/sandpile.in) and the
# reference DEM in LAMMPS-equivalent mode. x_top's spectrum is close to 1/f, so block errors
# within one run are far too small; here each of SEEDS seeds gives one independent run per
# engine (its own pile, grown by the DEM with feed seed 1000 + seed, and its own feed seed), and
# the error of the mean is the spread of the per-run means over sqrt(runs). By the symmetry of
# the set-up the mean is 0 for both engines. Also tabulated: the per-run standard deviations of
# x_top and y_top, the means of y_top and n_pile, each with its error over the runs; and the
# standard deviation of y_top without the samples more than H/2 above the run's median: a disc
# released onto the previous one (see docs/lammps.md, feeding) touches it and is the top for
# one sample in LAMMPS, which samples after its insertion, but not in the DEM, which samples
# before.
# Output: a markdown table on stdout (also written to OUT, default crosscheck-xtop.md).
#
#   bash scripts/crosscheck-xtop.sh [BUILD_DIR]
#   env: SEEDS ("1 2 3 4"), T (2), H (20), RUN (4000), TRANSIENT (500), GROW (3000),
#        WORK (keep the runs there: WORK/seed-<s>), STATS_ONLY=1 (tabulate the runs in WORK)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$repo/build}" && pwd)
SEEDS=${SEEDS:-"1 2 3 4"}
TRANSIENT=${TRANSIENT:-500}
OUT=${OUT:-$PWD/crosscheck-xtop.md}
work=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/sandpile-xtop.XXXXXX")}
mkdir -p "$work"
echo "crosscheck-xtop: working in $work" >&2
start=$(date +%s)
if [ "${STATS_ONLY:-0}" != 1 ]; then
  for s in $SEEDS; do
    echo "crosscheck-xtop: seed $s ..." >&2
    WORK="$work/seed-$s" SEED="$s" GROW_SEED=$((1000 + s)) ENGINES="lammps dem-lammps" \
      OUT="$work/seed-$s/crosscheck-long.md" TRANSIENT="$TRANSIENT" \
      bash "$repo/scripts/crosscheck-long.sh" "$build" >/dev/null
  done
fi

BLOCKS=${BLOCKS:-10}
. "$repo/scripts/series-stats.sh" # series_stats FILE COLUMN: mean sd block-error
# standard deviation of y_top over samples with time > TRANSIENT and y_top < median + H/2
y_sd_without_spikes() { # file
  local col med
  col=$(awk '/^#/ { header = $0; next } { n = split(substr(header, 2), names); for (k = 1; k <= n; ++k) if (names[k] == "y_top") print k; exit }' "$1")
  med=$(awk -v tmin="$TRANSIENT" -v c="$col" '!/^#/ && $1 > tmin { print $c }' "$1" | sort -g |
    awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
  awk -v tmin="$TRANSIENT" -v c="$col" -v cut="$(awk -v m="$med" -v h="${H:-20}" 'BEGIN { print m + h / 2 }')" '
    !/^#/ && $1 > tmin { m++; if ($c < cut) { q++; s += $c; ss += $c * $c } }
    END { mean = s / q; printf "%.4f %d\n", sqrt((ss - q * mean * mean) / (q - 1)), m - q }' "$1"
}
# mean and standard error of a list of numbers
over_runs() { awk '{ n++; s += $1; ss += $1 * $1 } END { m = s / n; printf "%.3f ± %.3f", m, (n > 1 ? sqrt((ss - n * m * m) / (n - 1) / n) : 0) }'; }

{
  echo "x_top over independent runs: T = ${T:-2}, H = ${H:-20}, ${RUN:-4000} time units recorded per run"
  echo "after a transient of $TRANSIENT; seeds $SEEDS (one run per seed and engine, each from its own pile)."
  echo "Columns: mean over the runs ± its standard error (spread of the runs / sqrt(runs))."
  echo
  echo "| engine | runs | per-run x_top means | x_top mean | x_top sd | y_top mean | y_top sd | y_top sd without release spikes (spikes) | n_pile mean |"
  echo "|---|---|---|---|---|---|---|---|---|"
  for e in lammps dem-lammps; do
    xm="" xs="" ym="" ys="" yc="" nm="" list="" spikes=0
    for s in $SEEDS; do
      f="$work/seed-$s/$e.top.txt"
      [ -f "$f" ] || { echo "crosscheck-xtop: $f is missing" >&2; exit 1; }
      read -r m sd _ < <(series_stats "$f" x_top)
      read -r y ysd _ < <(series_stats "$f" y_top)
      read -r np _ _ < <(series_stats "$f" n_pile)
      read -r ycut nspk < <(y_sd_without_spikes "$f")
      yc+="$ycut"$'\n' spikes=$((spikes + nspk))
      xm+="$m"$'\n' xs+="$sd"$'\n' ym+="$y"$'\n' ys+="$ysd"$'\n' nm+="$np"$'\n'
      list+="$(printf '%.2f' "$m") "
    done
    printf '| %s | %d | %s | %s | %s | %s | %s | %s (%d) | %s |\n' "$e" "$(wc -w <<<"$SEEDS")" "${list% }" \
      "$(printf '%s' "$xm" | over_runs)" "$(printf '%s' "$xs" | over_runs)" \
      "$(printf '%s' "$ym" | over_runs)" "$(printf '%s' "$ys" | over_runs)" \
      "$(printf '%s' "$yc" | over_runs)" "$spikes" "$(printf '%s' "$nm" | over_runs)"
  done
  echo
  echo "wall time $(( $(date +%s) - start )) s"
} | tee "$OUT"
