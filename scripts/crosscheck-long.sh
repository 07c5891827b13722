#!/usr/bin/env bash
# Long-run cross-check of the reference DEM against the LAMMPS path (SPEC section 2 physics,
# same pile, same feed): the stationary statistics of x_top, y_top, the pile size n_pile, the
# slope angle and the outflow rate from
#   lammps       inputs/sandpile.in (pair_style granular + fix sandpile/feed), -var start pile
#   dem-lammps   sandpile-dem --mode lammps    (the same contact law and integrator)
#   dem-paper-t  sandpile-dem --mode paper --coulomb truncate   (AB2, m_r law, torque arm r)
#   dem-paper-f  sandpile-dem --mode paper --coulomb freeze     (the literal Coulomb rule)
#   dem-paper-g  sandpile-dem --mode paper --coulomb freeze-growth (literal, growth of |u_t| only)
# All start from one pile grown by the DEM (LAMMPS-equivalent mode) and converted to a LAMMPS
# restart file. Means carry standard errors from block averages (BLOCKS blocks; the series
# are strongly correlated, so these errors are what "agree within statistical errors" uses).
# Output: a markdown table on stdout (also written to OUT, default crosscheck-long.md).
#
#   bash scripts/crosscheck-long.sh [BUILD_DIR]
#   env: T (2), H (20), RUN (4000 time units recorded), TRANSIENT (500), GROW (3000),
#        GROW_SEED (1000: feed seed of the pile's growth),
#        BLOCKS (10), SEED (1), PILE (existing pile checkpoint), ENGINES (all five),
#        SANDPILE_DEM, SANDPILE_LMP_WRAPPER, OUT, WORK (keep the run files there),
#        STATS_ONLY=1 (no runs: tabulate the runs already in WORK, e.g. after running the
#        engines as separate invocations in parallel)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$(cd "${1:-$repo/build}" && pwd)
dem=${SANDPILE_DEM:-$build/bin/sandpile-dem}
lmp=${SANDPILE_LMP_WRAPPER:-$build/bin/lmp}
T=${T:-2} H=${H:-20} RUN=${RUN:-4000} TRANSIENT=${TRANSIENT:-500} GROW=${GROW:-3000}
BLOCKS=${BLOCKS:-10} SEED=${SEED:-1} GROW_SEED=${GROW_SEED:-1000}
ENGINES=${ENGINES:-"lammps dem-lammps dem-paper-t dem-paper-f dem-paper-g"}
OUT=${OUT:-$PWD/crosscheck-long.md}
for exe in "$dem" "$lmp"; do
  [ -x "$exe" ] || { echo "crosscheck-long: $exe is not an executable (build first)" >&2; exit 1; }
done
work=${WORK:-$(mktemp -d "${TMPDIR:-/tmp}/sandpile-crosscheck.XXXXXX")}
mkdir -p "$work"
cd "$work"
echo "crosscheck-long: working in $work" >&2

# ---- the common initial pile ---------------------------------------------------------------
pile=${PILE:-}
if [ -z "$pile" ] && [ -f pile.ckpt ]; then pile=$work/pile.ckpt; fi
if [ -z "$pile" ]; then
  echo "crosscheck-long: growing the pile ($GROW time units) ..." >&2
  "$dem" --mode lammps --duration "$GROW" --T "$T" --H "$H" --seed "$GROW_SEED" --formats txt -o grow \
    --save-state pile.ckpt --quiet 2>grow.log
  pile=$work/pile.ckpt
fi
"$dem" --mode lammps --initial "$pile" --duration 0 --formats txt -o zero \
  --write-lammps-data pile.data --quiet 2>/dev/null
"$lmp" -in "$repo/bench/reference-dem/lammps-pile.in" -var data pile.data -var steps 0 \
  -var feed no -var save yes -var restart pile.restart -log none -screen none

total=$(awk -v a="$TRANSIENT" -v b="$RUN" 'BEGIN {print a + b}')
run_engine() {
  local e=$1
  case $e in
    lammps)
      "$lmp" -in "$repo/inputs/sandpile.in" -var start pile -var pile pile.restart -var T "$T" \
        -var H "$H" -var seed "$SEED" -var transient "$TRANSIENT" -var run "$RUN" \
        -var prefix "$e" -var dump 10 -log "$e.log" -screen none ;;
    dem-*)
      local mode=lammps coulomb=truncate
      [ "$e" = dem-paper-t ] && mode=paper
      [ "$e" = dem-paper-f ] && mode=paper && coulomb=freeze
      [ "$e" = dem-paper-g ] && mode=paper && coulomb=freeze-growth
      "$dem" --mode "$mode" --coulomb "$coulomb" --initial "$pile" --T "$T" --H "$H" \
        --seed "$SEED" --transient "$TRANSIENT" --duration "$total" --formats txt -o "$e" \
        --dump "$e.dump" --dump-interval 10 --quiet 2>"$e.log" ;;
  esac
}
start=$(date +%s)
for e in $ENGINES; do
  [ "${STATS_ONLY:-0}" = 1 ] && break
  echo "crosscheck-long: running $e ($total time units) ..." >&2
  t0=$(date +%s)
  run_engine "$e"
  echo "crosscheck-long: $e done in $(( $(date +%s) - t0 )) s" >&2
done

# ---- statistics ----------------------------------------------------------------------------
. "$repo/scripts/series-stats.sh" # series_stats FILE COLUMN (TRANSIENT, BLOCKS)
# slope angle of each snapshot: surface height h = highest mobile disc centre in bins of width 1
# over 5 < |x| < 30, least-squares line on each side, angle = mean of atan(|slope|) (degrees);
# then mean, sd, block standard error over the snapshots with time > TRANSIENT
slope_stats() { # dump dt
  awk -v tmin="$TRANSIENT" -v dt="$2" -v nb="$BLOCKS" '
    function flush(   s, side, n, sx, sy, sxx, sxy, b, x, slope, ang, cnt) {
      if (!have) return
      ang = 0; cnt = 0
      for (side = -1; side <= 1; side += 2) {
        n = sx = sy = sxx = sxy = 0
        for (b = 5; b < 30; ++b) { key = side * (b + 0.5); if (key in h) { x = key; n++; sx += x; sy += h[key]; sxx += x*x; sxy += x*h[key] } }
        if (n > 5) { slope = (n*sxy - sx*sy) / (n*sxx - sx*sx); ang += atan2(side < 0 ? slope : -slope, 1) * 180 / 3.14159265358979; cnt++ }
      }
      if (cnt == 2 && step * dt > tmin) a[++m] = ang / 2
      delete h; have = 0
    }
    /^ITEM: TIMESTEP/ { flush(); getline; step = $1; next }
    /^ITEM: ATOMS/ { have = 1; for (k = 3; k <= NF; ++k) { if ($k == "x") cx = k - 2; if ($k == "y") cy = k - 2; if ($k == "type") ct = k - 2 }; next }
    /^ITEM/ { next }
    have && $ct != 1 { x = $cx; if (x < 0) { b = -int(-x) - 0.5 } else { b = int(x) + 0.5 }
                       if (!(b in h) || $cy > h[b]) h[b] = $cy }
    END { flush()
          for (k = 1; k <= m; ++k) s += a[k]; mean = s / m
          for (k = 1; k <= m; ++k) ss += (a[k] - mean)^2; sd = sqrt(ss / (m - 1))
          bl = int(m / nb); for (j = 0; j < nb; ++j) { bs = 0; for (k = j*bl + 1; k <= (j+1)*bl; ++k) bs += a[k]; bm[j] = bs / bl }
          for (j = 0; j < nb; ++j) bss += (bm[j] - mean)^2
          printf "%.3f %.3f %.3f\n", mean, sd, sqrt(bss / (nb - 1) / nb) }' "$1"
}
# outflow rate (discs per time unit) over the recorded window
outflow() { # engine
  if [ "$1" = lammps ]; then
    awk -v tmin="$TRANSIENT" '$1 == "Step" && $2 == "Time" { on = 1; next } /^Loop time/ { on = 0 }
      on && NF >= 5 && $2 >= tmin { if (t0 == "") { t0 = $2; r0 = $5 } t1 = $2; r1 = $5 }
      END { printf "%.4f\n", (r1 - r0) / (t1 - t0) }' "$1.log"
  else
    awk -v tmin="$TRANSIENT" '/^#/ { header = $0; next }
      !c { n = split(substr(header, 2), names); for (k = 1; k <= n; ++k) { if (names[k] == "n_removed") c = k; if (names[k] == "time") tc = k } }
      $tc > tmin { if (t0 == "") { t0 = $tc; r0 = $c } t1 = $tc; r1 = $c }
      END { printf "%.4f\n", (r1 - r0) / (t1 - t0) }' "$1.top.txt"
  fi
}

{
  echo "Long-run statistics, T = $T, H = $H, recorded $RUN time units after a transient of $TRANSIENT,"
  echo "all engines from the same pile ($(awk '/ atoms$/ {print $1 - 80; exit}' pile.data) discs), seed $SEED;"
  echo "mean ± block standard error ($BLOCKS blocks), sd = standard deviation of the samples."
  echo
  echo "| engine | x_top mean ± se (sd) | y_top mean ± se (sd) | n_pile mean ± se (sd) | slope angle [deg] mean ± se (sd) | outflow [discs/time] |"
  echo "|---|---|---|---|---|---|"
  for e in $ENGINES; do
    read -r xm xs xe < <(series_stats "$e.top.txt" x_top)
    read -r ym ys ye < <(series_stats "$e.top.txt" y_top)
    read -r nm ns ne < <(series_stats "$e.top.txt" n_pile)
    read -r am as ae < <(slope_stats "$e.dump" 0.001)
    printf '| %s | %s ± %s (%s) | %s ± %s (%s) | %s ± %s (%s) | %s ± %s (%s) | %s |\n' "$e" \
      "$xm" "$xe" "$xs" "$ym" "$ye" "$ys" "$nm" "$ne" "$ns" "$am" "$ae" "$as" "$(outflow "$e")"
  done
  echo
  echo "feed rate 1/T = $(awk -v t="$T" 'BEGIN {printf "%.4f", 1 / t}') discs per time unit; wall time $(( $(date +%s) - start )) s"
} | tee "$OUT"
