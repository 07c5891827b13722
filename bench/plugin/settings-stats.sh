#!/usr/bin/env bash
# Does a run setting of bench/plugin/settings.sh change the physics? Long runs of
# inputs/sandpile.in as it is and of the variant, the same seeds, and their statistics side by side.
#
#   bash bench/plugin/settings-stats.sh [BUILD_DIR] VARIANT [RUN_TIME] [SEEDS]
#
# VARIANT: a name from bench/plugin/settings-variants.sh (skin-0.3, every-5, ...). Every run: -var start
# pile from the benchmark pile (BUILD_DIR/bench/plugin/bench-pile.restart), T = 2, H = 20, a
# transient of TRANSIENT time units (env, default 500; not recorded), then RUN_TIME recorded time
# units (default 3000), one run per seed in SEEDS (default "1 2") and setting, on one rank. A
# setting that only changes when the neighbor lists are rebuilt (or the order of the discs) makes
# the trajectories diverge (the sums' order changes), so only the statistics can be compared.
# Prints, for each setting, over its runs: mean and SD of x_top, mean y_top, mean n_pile (the
# top series, every time unit) and mean K_l + K_r (the energy series, every 0.1 time unit), each
# with its standard error (block averages, BLOCKS blocks per run, env, default 10; the runs'
# errors combined), and in brackets the error from the spread of the runs' values (their SD /
# sqrt(runs): slow quantities such as n_pile are correlated beyond a block), the difference
# variant - current in units of the larger error of each side, and each run's value; and per run
# the discs inserted and removed (transient and run) and present at the end, the list builds per
# 1000 steps and the steps/s of its recorded part.
#   env STATS_ONLY=1: run only the seeds whose series are not there yet, then tabulate (so more
#   seeds can be added later: SEEDS "3 4" first, then "1 2 3 4" with STATS_ONLY=1)
# Work directory: BUILD_DIR/bench/plugin/settings-stats.
set -euo pipefail
# shellcheck source=bench/lib/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/common.sh"
bench_build "${1:-}"
variant=${2:?usage: settings-stats.sh [BUILD_DIR] VARIANT [RUN_TIME] [SEEDS]}
run_time=${3:-3000}
seeds=${4:-1 2}
transient=${TRANSIENT:-500}
blocks=${BLOCKS:-10}
bench_lmp settings-stats
# shellcheck source=bench/plugin/settings-variants.sh
source "$repo/bench/plugin/settings-variants.sh"
expr=
for v in "${all_variants[@]}"; do
  IFS='|' read -r name e what <<<"$v"
  if [ "$name" = "$variant" ]; then expr=$e; setting=$what; fi
done
[ -n "$expr" ] || { echo "settings-stats: no variant '$variant' (see bench/plugin/settings-variants.sh)" >&2; exit 1; }
mkdir -p "$build/bench/plugin/settings-stats"
cd "$build/bench/plugin"
# shellcheck source=bench/plugin/bench-pile.sh
source "$repo/bench/plugin/bench-pile.sh"
cd settings-stats
ln -sf ../bench-pile.restart bench-pile.restart
cp "$repo/inputs/sandpile.in" current.in
sed "$expr" "$repo/inputs/sandpile.in" >"$variant.in"
! cmp -s current.in "$variant.in" || { echo "settings-stats: $variant changes nothing in inputs/sandpile.in" >&2; exit 1; }

for seed in $seeds; do
  for s in current "$variant"; do
    [ -n "${STATS_ONLY:-}" ] && [ -f "$s.s$seed.top.txt" ] && continue
    "$lmp" -in "$s.in" -var start pile -var pile bench-pile.restart -var T 2 -var H 20 \
      -var seed "$seed" -var transient "$transient" -var run "$run_time" -var prefix "$s.s$seed" \
      -log "$s.s$seed.log" -screen none
  done
done

# per run: mean, its block standard error, and for SD the same from the blocks' second moments
# about the run's mean (SD = sqrt(mean of the blocks' m2), its error from theirs); columns by name
stats() { # file column [sum-with-column]
  awk -v col="$2" -v col2="${3:-}" -v nb="$blocks" '
    /^#/ { header = $0; next }
    !c { n = split(substr(header, 2), names)
         for (k = 1; k <= n; ++k) { if (names[k] == col) c = k; if (names[k] == col2) c2 = k }
         if (!c || (col2 != "" && !c2)) { print "no column " col " " col2 > "/dev/stderr"; exit 1 } }
    { v[++m] = $c + (c2 ? $c2 : 0) }
    END { for (k = 1; k <= m; ++k) s += v[k]; mean = s / m; b = int(m / nb)
          for (j = 0; j < nb; ++j) { bs = 0; b2 = 0
            for (k = j*b + 1; k <= (j+1)*b; ++k) { bs += v[k]; b2 += (v[k] - mean)^2 }
            bm[j] = bs / b; m2[j] = b2 / b; sm2 += m2[j] }
          sm2 /= nb
          for (j = 0; j < nb; ++j) { bss += (bm[j] - mean)^2; b2ss += (m2[j] - sm2)^2 }
          printf "%.6g %.6g %.6g %.6g\n", mean, sqrt(bss / (nb - 1) / nb), sqrt(sm2), sqrt(b2ss / (nb - 1) / nb) / (2 * sqrt(sm2)) }' "$1"
}
# over the runs of a setting: the mean of the runs' values, its error from the blocks
# (sqrt(sum e^2) / runs) and from the spread of the runs (their SD / sqrt(runs); 0 for one run),
# and the runs' values
combine() { # value-index error-index, stdin: one stats line per run
  awk -v i="$1" -v e="$2" '{ v[++n] = $i; s += $i; se += $e^2 }
    END { m = s / n; for (k = 1; k <= n; ++k) ss += (v[k] - m)^2
          printf "%.6g %.6g %.6g", m, sqrt(se) / n, (n > 1 ? sqrt(ss / (n - 1) / n) : 0)
          for (k = 1; k <= n; ++k) printf " %.4g", v[k]; printf "\n" }'
}
row() { # label file-suffix column [column2] [sd]
  local label=$1 suffix=$2 col=$3 col2=${4:-} vi=1 ei=2 a b
  [ "${5:-}" = sd ] && { vi=3; ei=4; }
  a=$(for seed in $seeds; do stats "current.s$seed.$suffix" "$col" "$col2"; done | combine $vi $ei)
  b=$(for seed in $seeds; do stats "$variant.s$seed.$suffix" "$col" "$col2"; done | combine $vi $ei)
  awk -v l="$label" -v a="$a" -v b="$b" 'BEGIN { nx = split(a, x, " "); ny = split(b, y, " ")
    ex = x[2] > x[3] ? x[2] : x[3]; ey = y[2] > y[3] ? y[2] : y[3]
    rx = x[4]; for (k = 5; k <= nx; ++k) rx = rx ", " x[k]
    ry = y[4]; for (k = 5; k <= ny; ++k) ry = ry ", " y[k]
    printf "| %s | %.4g +- %.2g (%.2g) | %.4g +- %.2g (%.2g) | %+.2f | %s | %s |\n", l, x[1], x[2], x[3], y[1], y[2], y[3],
           (y[1] - x[1]) / sqrt(ex^2 + ey^2), rx, ry }'
}
balance() { # setting: discs inserted and removed (transient and run) and present at the end, per run
  for seed in $seeds; do
    sed -n "s/^sandpile: inserted \([0-9]*\), removed \([0-9]*\), present \([0-9]*\).*/seed $seed: \1 inserted, \2 removed, \3 present; /p" "$1.s$seed.log"
  done | tr -d '\n'
}
builds() { # setting: neighbor list builds per 1000 steps and steps/s of each run
  for seed in $seeds; do
    awk '/^Loop time of/ {t = $4; n = $9} /^Neighbor list builds/ {b = $NF}
         END {printf "%.1f builds/1000 steps, %.0f steps/s; ", 1000 * b / n, n / t}' "$1.s$seed.log"
  done
}

model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
echo "machine: $model; seeds $seeds; per run a transient of $transient and $run_time recorded time units, T = 2, H = 20, 1 rank; errors from $blocks blocks per run"
echo "current: as inputs/sandpile.in; variant $variant: $setting"
echo
echo "| quantity | current | $variant | (variant - current) / error | current, per run | $variant, per run |"
echo "| --- | --- | --- | --- | --- | --- |"
row "mean x_top" top.txt x_top
row "SD of x_top" top.txt x_top "" sd
row "mean y_top" top.txt y_top
row "mean n_pile" top.txt n_pile
row "mean K_l + K_r" energy.txt K_l K_r
echo
echo "mean +- error from the blocks (from the spread of the runs); the difference in units of the larger"
echo "error of each side, combined"
echo
echo "discs, current: $(balance current)"
echo "discs, $variant: $(balance "$variant")"
echo "current: $(builds current)"
echo "$variant: $(builds "$variant")"
