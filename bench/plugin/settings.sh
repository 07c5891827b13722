#!/usr/bin/env bash
# inputs/sandpile.in's run settings (neighbor skin, neigh_modify every/delay, atom_modify sort,
# newton) against the ones it has, on the ~1000-disc benchmark pile: which is fastest here?
#
#   bash bench/plugin/settings.sh [BUILD_DIR] [REPEATS] [RUN_TIME] [RANKS]
#
# Each variant is a copy of inputs/sandpile.in with settings lines changed by sed (the variants
# are listed in bench/plugin/settings-variants.sh; the copies, logs and series go to
# BUILD_DIR/bench/plugin/settings, never into the source tree). Every run:
# -var start pile from the benchmark pile of run-bench.sh (grown once, cached in
# BUILD_DIR/bench/plugin/bench-pile.restart), feed every T = 2, H = 20, the paper's sampling,
# RUN_TIME time units (default 100). RANKS: "1" (default), "2" or "1 2": the MPI rank counts to
# measure. For each rank count, REPEATS rounds (default 5); in a round every variant runs right
# after a run of the current settings, so each variant has REPEATS pairs. Prints, per variant:
# the median steps/s (wall clock: what a campaign waits for), the median steps per CPU second
# (LAMMPS's loop time x its "% CPU use": fairer on a shared machine), the median of the pairs'
# ratios variant / current (wall) with their range, the same from CPU seconds, and the neighbor
# list builds and dangerous builds of its last run, and whether its series equal those of the
# current settings (the same seed: a setting that never acts leaves them equal). A variant that
# LAMMPS refuses is reported with LAMMPS's message.
#   env VARIANTS="skin-0.3 every-5 ..." runs only those (names as printed; default: all)
set -euo pipefail
# shellcheck source=bench/lib/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/common.sh"
bench_build "${1:-}"
repeats=${2:-5}
run_time=${3:-100}
ranks=${4:-1}
T=2
bench_lmp settings
mkdir -p "$build/bench/plugin/settings"
cd "$build/bench/plugin"
bench_mpi_as_root

# shellcheck source=bench/plugin/bench-pile.sh
source "$repo/bench/plugin/bench-pile.sh"
cd settings
ln -sf ../bench-pile.restart bench-pile.restart

# shellcheck source=bench/plugin/settings-variants.sh
source "$repo/bench/plugin/settings-variants.sh"
variants=()
for v in "${all_variants[@]}"; do
  name=${v%%|*}
  if [ -z "${VARIANTS:-}" ] || [[ " $VARIANTS " == *" $name "* ]]; then variants+=("$v"); fi
done
[ ${#variants[@]} -gt 0 ] || { echo "settings: VARIANTS='$VARIANTS' names none of the variants" >&2; exit 1; }

cp "$repo/inputs/sandpile.in" current.in
for v in "${variants[@]}"; do
  IFS='|' read -r name expr _ <<<"$v"
  sed "$expr" "$repo/inputs/sandpile.in" >"$name.in"
  if cmp -s current.in "$name.in"; then
    echo "settings: variant $name changes nothing: inputs/sandpile.in no longer has the line(s) '$expr' edits" >&2
    exit 1
  fi
done

# run NAME NP TAG: one run of NAME.in on NP ranks; appends its rates to NAME.NP.{rates,cpu}
# (nothing if LAMMPS stopped: its error is kept in NAME.NP.refused)
run() {
  local name=$1 np=$2 tag=$3 log
  log=$name.$np.$tag.log
  if mpirun --oversubscribe -np "$np" "$lmp" -in "$name.in" -var start pile \
    -var pile bench-pile.restart -var T "$T" -var H 20 -var run "$run_time" \
    -var prefix "$name.$np" -log "$log" -screen none >"$name.$np.out" 2>&1 &&
    grep -q "^Loop time of" "$log"; then
    steps_per_second "$log" >>"$name.$np.rates"
    steps_per_cpu_second "$log" >>"$name.$np.cpu"
    return 0
  fi
  grep -h -m 1 "ERROR" "$log" "$name.$np.out" 2>/dev/null | head -n 1 >"$name.$np.refused" || true
  [ -s "$name.$np.refused" ] || tail -n 3 "$name.$np.out" >"$name.$np.refused"
  return 1
}

model=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo | head -n 1)
echo "machine: $model, $(nproc) cores; load average before the runs: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "$repeats rounds of $run_time time units ($(awk -v t="$run_time" 'BEGIN {print t * 1000}') steps) per run, T = $T, H = 20; every variant paired with a run of the current settings"
for np in $ranks; do
  rm -f ./*."$np".rates ./*."$np".cpu ./*."$np".pairs ./*."$np".cpupairs ./*."$np".refused
  for i in $(seq 1 "$repeats"); do
    for v in "${variants[@]}"; do
      IFS='|' read -r name _ _ <<<"$v"
      [ -f "$name.$np.refused" ] && continue
      run current "$np" "$name.$i" || { echo "settings: the current settings failed:" >&2; cat current."$np".refused >&2; exit 1; }
      cur=$(tail -n 1 current."$np".rates)
      cur_cpu=$(tail -n 1 current."$np".cpu)
      if run "$name" "$np" "$i"; then
        awk -v a="$(tail -n 1 "$name.$np.rates")" -v b="$cur" 'BEGIN {printf "%.4f\n", a / b}' >>"$name.$np.pairs"
        awk -v a="$(tail -n 1 "$name.$np.cpu")" -v b="$cur_cpu" 'BEGIN {printf "%.4f\n", a / b}' >>"$name.$np.cpupairs"
      fi
    done
  done
  echo
  IFS='|' read -r lastname _ _ <<<"${variants[-1]}"
  last=current.$np.$lastname.$repeats.log
  echo "== $np MPI rank(s); pile: $(awk '/^Loop time of/ {print $(NF-1); exit}' "$last") atoms"
  printf '%-28s %-40s %10s %10s %7s %-15s %9s %6s %9s %s\n' variant setting "steps/s" "steps/CPUs" "ratio" "(range)" "CPU ratio" builds dangerous series
  printf '%-28s %-40s %10s %10s %7s %-15s %9s %6s %9s\n' current "as inputs/sandpile.in ($(wc -l <current."$np".rates) runs)" \
    "$(median <current."$np".rates)" "$(median <current."$np".cpu)" 1 "" 1 \
    "$(awk '/^Neighbor list builds/ {print $NF}' "$last")" "$(awk '/^Dangerous builds/ {print $NF}' "$last")"
  for v in "${variants[@]}"; do
    IFS='|' read -r name _ what <<<"$v"
    if [ -f "$name.$np.refused" ]; then
      printf '%-28s %-40s refused by LAMMPS: %s\n' "$name" "$what" "$(cat "$name.$np.refused")"
      continue
    fi
    last=$name.$np.$repeats.log
    if cmp -s <(grep -v '^#' "$name.$np.top.txt") <(grep -v '^#' current."$np".top.txt) &&
      cmp -s <(grep -v '^#' "$name.$np.energy.txt") <(grep -v '^#' current."$np".energy.txt); then
      series=same
    else
      series=differs
    fi
    printf '%-28s %-40s %10s %10s %7s %-15s %9s %6s %9s %s\n' "$name" "$what" \
      "$(median <"$name.$np.rates")" "$(median <"$name.$np.cpu")" "$(median <"$name.$np.pairs")" \
      "($(sort -g "$name.$np.pairs" | head -n 1)-$(sort -g "$name.$np.pairs" | tail -n 1))" \
      "$(median <"$name.$np.cpupairs")" \
      "$(awk '/^Neighbor list builds/ {print $NF}' "$last")" "$(awk '/^Dangerous builds/ {print $NF}' "$last")" "$series"
  done
done
echo
echo "steps/s: median wall-clock rate; steps/CPUs: median steps per CPU second; ratio: median of the"
echo "pairs variant / the current run just before it (wall clock), range over the pairs; CPU ratio: the"
echo "same from steps per CPU second; builds and dangerous: neighbor list builds and dangerous builds"
echo "of the variant's last run; series: its last run's series (the same seed) against the current"
echo "settings' last run: the same data rows, or not (the setting changed the trajectory)"
echo "load average after the runs: $(cut -d' ' -f1-3 /proc/loadavg)"
