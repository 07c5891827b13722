#!/usr/bin/env bash
# Soak test of both engines on a grown pile (docs/hardening.md#soak): the reference DEM for 1e7
# steps, then the LAMMPS path (inputs/sandpile.in through <build>/bin/lmp) for 1e6 steps on 2 MPI
# ranks. At every sample it checks that no disc is lost or made (initial + fed = present +
# removed, from the engine's own counters), that nothing is NaN (counters and top at every
# sample, every coordinate and velocity of the periodic dumps, every row of the series), and it
# samples the resident memory (VmRSS) of each engine process every SAMPLE_SECONDS, which must
# stay flat once the run has settled in.
#
#   bash scripts/soak.sh [BUILD_DIR]                      (default ./build)
#   env: SOAK_DIR        work and result folder (default ./out/soak; kept: logs, samples)
#        PARTS           dem, lammps or both (default "dem lammps")
#        DEM_STEPS       steps of the DEM run (1e7; dt = 1e-3)
#        LMP_STEPS       steps of the LAMMPS run (1e6)
#        RANKS           MPI ranks of the LAMMPS run (2)
#        SAMPLE_SECONDS  RSS sampling interval (5)
#        RSS_CHECK       0: sample and report the resident memory, but do not check it (a run
#                        too short to settle in; the ctest's short form)
#        RSS_SLACK_KB    allowed RSS growth after the settling-in tenth, besides the series the
#                        DEM holds in memory until it writes them (4096)
#        DEM_PILE, LMP_PILE   reuse a grown pile (DEM checkpoint, LAMMPS restart) instead of
#                        growing one here, kept in SOAK_DIR: GROW time units of the DEM, in paper
#                        mode for the DEM, in its LAMMPS-equivalent mode for LAMMPS (converted
#                        through bench/reference-dem/lammps-pile.in)
#        GROW            growth of the piles grown here, time units (3000: about 1100 discs)
#        SOAK_FRESH      1: empty SOAK_DIR first (piles grown before are otherwise reused)
# Prints one line per check and a summary (also in SOAK_DIR/summary-<parts>.txt); exits 1 if any
# check fails.
set -euo pipefail
# shellcheck source=bench/lib/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../bench/lib/common.sh"
bench_build "${1:-}"
out=${SOAK_DIR:-$repo/out/soak}
parts=${PARTS:-dem lammps}
dem_steps=${DEM_STEPS:-10000000}
lmp_steps=${LMP_STEPS:-1000000}
ranks=${RANKS:-2}
sample=${SAMPLE_SECONDS:-5}
slack_kb=${RSS_SLACK_KB:-4096}
rss_check=${RSS_CHECK:-1}
grow=${GROW:-3000}
dem=$build/bin/sandpile-dem
lmp=$build/bin/lmp
floor_discs=80
T=2
H=20
seed=7
[ "${SOAK_FRESH:-0}" != 1 ] || rm -rf "$out"
mkdir -p "$out"
out=$(cd "$out" && pwd)
cd "$out"
bench_mpi_as_root

failures=0
summary_file=summary-$(echo $parts | tr ' ' '-').txt
say() { echo "soak: $*" | tee -a "$summary_file"; }
check() { # check NAME CONDITION-STATUS DETAIL
  if [ "$2" -eq 0 ]; then say "PASS $1: $3"; else say "FAIL $1: $3"; failures=$((failures + 1)); fi
}
rss_kb() { awk '/^VmRSS:/ {print $2}' "/proc/$1/status" 2>/dev/null || true; }
# sample_rss FILE PID...: "seconds pid rss_kB" every $sample s while any PID lives
sample_rss() {
  local file=$1 t0 alive p r
  shift
  t0=$(date +%s)
  : > "$file"
  while :; do
    alive=0
    for p in "$@"; do
      r=$(rss_kb "$p")
      if [ -n "$r" ]; then
        alive=1
        echo "$(($(date +%s) - t0)) $p $r" >> "$file"
      fi
    done
    [ "$alive" -eq 1 ] || break
    sleep "$sample"
  done
}
# rss_report FILE ALLOWANCE_KB NAME: per process, RSS at start, after the first tenth of the run,
# at the end and the maximum; the growth from the tenth to the end must be <= allowance.
rss_report() {
  local file=$1 allow=$2 name=$3 growth text status=0
  while IFS='|' read -r growth text; do
    say "  $name RSS $text"
    [ "$growth" -le "$allow" ] || status=1
  done < <(awk '{n[$2]++; t[$2, n[$2]] = $1; r[$2, n[$2]] = $3}
    END {
      for (p in n) {
        k = n[p]; s = int(k / 10) + 1; max = 0
        for (i = 1; i <= k; i++) if (r[p, i] > max) max = r[p, i]
        printf "%d|pid %s: %d samples over %d s, start %d kB, after the first tenth %d kB, end %d kB, max %d kB\n",
               r[p, k] - r[p, s], p, k, t[p, k], r[p, 1], r[p, s], r[p, k], max
      }
    }' "$file")
  [ -s "$file" ] || status=1
  if [ "$rss_check" = 0 ]; then
    say "  $name resident memory: not checked (RSS_CHECK=0)"
    return
  fi
  check "$name resident memory flat" "$status" "growth from the first tenth to the end <= $allow kB (samples in $file)"
}
# finite_dump DUMP: every value of every atom row finite; prints "snapshots non-finite min max"
# (min and max of the atoms per snapshot)
finite_dump() {
  awk '/^ITEM: TIMESTEP/ {item = "step"; next}
       /^ITEM: NUMBER OF ATOMS/ {item = "n"; next}
       /^ITEM: ATOMS/ {item = "atoms"; snaps++; next}
       /^ITEM:/ {item = ""; next}
       item == "n" {if (min == "" || $1 < min) min = $1; if ($1 > max) max = $1; item = ""}
       item == "atoms" {for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) bad++}
       END {printf "%d %d %d %d\n", snaps, bad, min, max; exit (bad > 0 || snaps == 0)}' "$1"
}
# finite_series FILE: every row's every value finite; prints the row count
finite_series() {
  awk '/^#/ {next} NF {rows++; for (i = 1; i <= NF; i++) if ($i !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) bad++}
       END {print rows + 0; exit bad > 0}' "$1"
}
# check_finite_outputs NAME PREFIX: the checks of PREFIX.dump, PREFIX.top.txt, PREFIX.energy.txt
check_finite_outputs() {
  local name=$1 prefix=$2 status dumpinfo snaps bad dmin dmax s rows
  status=0
  dumpinfo=$(finite_dump "$prefix.dump") || status=$?
  read -r snaps bad dmin dmax <<< "$dumpinfo"
  check "$name dump finite" "$status" "$snaps snapshots, $bad non-finite values, $dmin to $dmax discs (floor included)"
  for s in "$prefix.top.txt" "$prefix.energy.txt"; do
    status=0
    rows=$(finite_series "$s") || status=$?
    check "$name series $s finite" "$status" "$rows rows"
  done
}

: > "$summary_file"
say "$(date -u +%FT%TZ) build $build, $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"

# ---- the reference DEM -----------------------------------------------------------------------
if [[ " $parts " == *" dem "* ]]; then
  [ -x "$dem" ] || { echo "soak: $dem missing: build first" >&2; exit 1; }
  pile=${DEM_PILE:-}
  if [ -z "$pile" ]; then
    pile=$out/dem-pile.ckpt
    if [ ! -f "$pile" ]; then
      say "DEM: growing the pile ($grow time units, T = $T, H = $H, paper mode)"
      "$dem" --duration "$grow" -T "$T" -H "$H" --seed "$seed" --formats txt -o dem-grow \
        --save-state dem-pile.tmp.ckpt --quiet 2> dem-grow.log
      mv dem-pile.tmp.ckpt "$pile"
      tail -n 1 dem-grow.log | tee -a "$summary_file"
    fi
  fi
  duration=$(awk -v s="$dem_steps" 'BEGIN {printf "%g", s * 1e-3}')
  dump_every=$(awk -v d="$duration" 'BEGIN {printf "%g", d / 100}')
  say "DEM: $dem_steps steps ($duration time units) from $pile, dump every $dump_every time units"
  rm -f dem.dump
  start=$(date +%s)
  "$dem" --initial "$pile" --duration "$duration" -T "$T" -H "$H" --seed $((seed + 1)) \
    --formats txt -o dem --dump dem.dump --dump-interval "$dump_every" --progress 2> dem.progress &
  pid=$!
  sample_rss dem.rss "$pid" &
  sampler=$!
  status=0
  wait "$pid" || status=$?
  wait "$sampler" || true
  seconds=$(($(date +%s) - start))
  check "DEM exit status" "$status" "$status after $seconds s wall"
  tr '\r' '\n' < dem.progress > dem.progress.txt
  # progress: "t = ... discs N = I + F fed - R removed  pile P"
  status=0
  summary=$(awk '/discs [0-9]+ = / {
      for (i = 1; i <= NF; i++) if ($i == "discs") {n = $(i+1); a = $(i+3); f = $(i+5); r = $(i+8); p = $(i+11)}
      samples++
      if (n != a + f - r) {bad++; if (bad < 5) print "  unbalanced: " $0 > "/dev/stderr"}
      if (p !~ /^[0-9]+$/) nan++
      last = "initial " a ", fed " f ", present " n ", removed " r ", pile " p
    }
    END {printf "%d samples, %d unbalanced, %d non-numeric; last: %s\n", samples, bad, nan, last
         exit (bad > 0 || nan > 0 || samples == 0)}' dem.progress.txt) || status=$?
  check "DEM initial + fed = present + removed at every progress sample" "$status" "$summary"
  final=$(grep -o 'discs: [0-9]* initial + [0-9]* fed = [0-9]* present + [0-9]* removed' dem.progress.txt || true)
  status=0
  awk -v l="$final" 'BEGIN {split(l, w, " "); exit !(l != "" && w[2] + w[5] == w[8] + w[11])}' ||
    status=1
  check "DEM final balance" "$status" "${final:-no final line}"
  check_finite_outputs DEM dem
  status=0
  # the last sample's cumulative removals in the series against the counter
  series_removed=$(awk '!/^#/ && NF {r = $6} END {print r + 0}' dem.top.txt)
  counter_removed=$(awk '/discs [0-9]+ = / {for (i = 2; i <= NF; i++) if ($i == "removed") r = $(i - 1)}
    END {print r + 0}' dem.progress.txt)
  [ "$series_removed" -eq "$counter_removed" ] || status=1
  check "DEM removals of the series' last row = the engine's counter" "$status" \
    "n_removed $series_removed in dem.top.txt, $counter_removed removed at the end"
  grep '^sandpile-dem: [0-9]* steps' dem.progress.txt | tee -a "$summary_file"
  # The DEM holds its series in memory until it writes them at the end: 6 columns of top (one
  # sample per time unit) and 3 of energy (ten), doubles, in vectors whose capacity doubles: at
  # the end of the run they hold this many kB more than after its first tenth.
  series_kb=$(awk -v d="$duration" 'function cap(n, c) {c = 1; while (c < n) c *= 2; return c}
    BEGIN {printf "%.0f", (6 * (cap(d) - cap(d / 10)) + 3 * (cap(10 * d) - cap(d))) * 8 / 1024}')
  say "  DEM series in memory: $series_kb kB more at the end than after the first tenth"
  rss_report dem.rss $((slack_kb + series_kb)) "DEM"
  say "DEM: $dem_steps steps in $seconds s wall ($(awk -v s="$dem_steps" -v t="$seconds" 'BEGIN {printf "%.0f", s / (t > 0 ? t : 1)}') steps/s)"
fi

# ---- the LAMMPS path -------------------------------------------------------------------------
if [[ " $parts " == *" lammps "* ]]; then
  for exe in "$lmp" "$dem"; do
    [ -x "$exe" ] || { echo "soak: $exe missing: build first" >&2; exit 1; }
  done
  mpirun=(mpirun --oversubscribe -np "$ranks")
  # LAMMPS reads its input while it runs: a private copy, so that an edit of the checkout during
  # the hours of the run cannot change what the rest of the run reads
  cp "$repo/inputs/sandpile.in" sandpile.in
  cp "$repo/bench/reference-dem/lammps-pile.in" lammps-pile.in
  pile=${LMP_PILE:-}
  if [ -z "$pile" ]; then
    pile=$out/lmp-pile.restart
    if [ ! -f "$pile" ]; then
      # grown by the reference DEM in its LAMMPS-equivalent mode (the same contact law and
      # integrator, many times faster), written as a LAMMPS data file and converted to a restart
      # file inputs/sandpile.in starts from, as scripts/crosscheck-long.sh does
      say "LAMMPS: growing the pile ($grow time units, T = $T, H = $H, the DEM in LAMMPS mode)"
      "$dem" --mode lammps --duration "$grow" -T "$T" -H "$H" --seed "$seed" --formats txt \
        -o lmp-grow --save-state lmp-grow.ckpt --write-lammps-data lmp-pile.data --quiet \
        2> lmp-grow.log
      tail -n 1 lmp-grow.log | tee -a "$summary_file"
      "$lmp" -in lammps-pile.in -var data lmp-pile.data -var steps 0 \
        -var feed no -var save yes -var restart lmp-pile.tmp.restart -log none -screen none
      mv lmp-pile.tmp.restart "$pile"
    fi
  fi
  run=$(awk -v s="$lmp_steps" 'BEGIN {printf "%g", s * 1e-3}')
  dump_every=$(awk -v d="$run" 'BEGIN {printf "%g", d / 100}')
  say "LAMMPS: $lmp_steps steps ($run time units) on $ranks ranks from $pile, thermo every 1, dump every $dump_every"
  rm -f lmp.dump
  start=$(date +%s)
  "${mpirun[@]}" "$lmp" -in sandpile.in -var start pile -var pile "$pile" \
    -var T "$T" -var H "$H" -var seed "$seed" -var run "$run" -var thermo 1 -var dump "$dump_every" \
    -var prefix lmp -log lmp.log -screen none > lmp.screen 2>&1 &
  pid=$!
  # the ranks: the lmp processes mpirun started (bin/lmp execs the real lmp)
  ranks_pids=()
  for _ in $(seq 1 60); do
    mapfile -t ranks_pids < <(pgrep -P "$pid" || true)
    [ "${#ranks_pids[@]}" -lt "$ranks" ] || break
    kill -0 "$pid" 2> /dev/null || break # the run is over already
    sleep 1
  done
  sample_rss lmp.rss "${ranks_pids[@]}" &
  sampler=$!
  status=0
  wait "$pid" || status=$?
  wait "$sampler" || true
  seconds=$(($(date +%s) - start))
  check "LAMMPS exit status" "$status" "$status after $seconds s wall (ranks ${ranks_pids[*]})"
  # thermo: step time atoms inserted removed x_top y_top n_pile cpu
  status=0
  summary=$(awk -v floor="$floor_discs" '
    $1 == "Step" {inthermo = 1; next}
    /^Loop time/ {inthermo = 0}
    inthermo && $1 ~ /^[0-9]+$/ && NF >= 9 {
      samples++
      for (i = 2; i <= NF; i++) if ($i !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) nan++
      if (samples == 1) {a0 = $3; i0 = $4; r0 = $5}
      present = $3 - floor
      if ($3 - a0 != ($4 - i0) - ($5 - r0)) {bad++; if (bad < 5) print "  unbalanced: " $0 > "/dev/stderr"}
      last = "initial " a0 - floor ", fed " $4 - i0 ", present " present ", removed " $5 - r0 " (step " $1 ")"
    }
    END {printf "%d samples, %d unbalanced, %d non-finite values; %s\n", samples, bad, nan, last
         exit (bad > 0 || nan > 0 || samples == 0)}' lmp.log) || status=$?
  check "LAMMPS initial + fed = present + removed at every thermo sample" "$status" "$summary"
  status=0
  grep -qE "^ERROR|Lost atoms" lmp.log lmp.screen && status=1
  check "LAMMPS no lost atoms, no error" "$status" \
    "$(grep -m1 -E "^ERROR|Lost atoms" lmp.log lmp.screen || echo "none in lmp.log and lmp.screen")"
  check_finite_outputs LAMMPS lmp
  grep "^sandpile: inserted" lmp.log | tee -a "$summary_file" || true
  rss_report lmp.rss "$slack_kb" "LAMMPS"
  say "LAMMPS: $lmp_steps steps in $seconds s wall on $ranks ranks ($(awk -v s="$lmp_steps" -v t="$seconds" 'BEGIN {printf "%.0f", s / (t > 0 ? t : 1)}') steps/s)"
fi

say "load average at the end $(cut -d' ' -f1-3 /proc/loadavg); $failures failed checks"
[ "$failures" -eq 0 ]
