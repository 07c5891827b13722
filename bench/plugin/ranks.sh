#!/usr/bin/env bash
# One MPI rank against two on the same ~1000-disc pile: does a LAMMPS point of
# inputs/sandpile.in run faster on both cores?
#
#   bash bench/plugin/ranks.sh [BUILD_DIR] [REPEATS] [RUN_TIME] [T]
#
# Both: inputs/sandpile.in -var start pile from the benchmark pile of run-bench.sh
# (grown once, cached in BUILD_DIR/bench/plugin/bench-pile.restart), feed every T
# (default 2), H = 20, the paper's sampling, RUN_TIME time units (default 50) per run,
# REPEATS runs of each (default 5), alternating 1 rank / 2 ranks. Prints the median
# steps/s (wall clock: what a campaign waits for) of each and the ratio 2 ranks / 1 rank.
# Run it on an otherwise idle machine: the 2-rank run needs both cores.
set -euo pipefail
# shellcheck source=bench/lib/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/common.sh"
bench_build "${1:-}"
repeats=${2:-5}
run_time=${3:-50}
T=${4:-2}
bench_lmp ranks
work=$build/bench/plugin
mkdir -p "$work"
cd "$work"
bench_mpi_as_root

# shellcheck source=bench/plugin/bench-pile.sh
source "$repo/bench/plugin/bench-pile.sh"

: >ranks1.rates
: >ranks2.rates
for i in $(seq 1 "$repeats"); do
  for np in 1 2; do
    mpirun --oversubscribe -np "$np" "$lmp" -in "$repo/inputs/sandpile.in" -var start pile \
      -var pile bench-pile.restart -var T "$T" -var H 20 -var run "$run_time" \
      -var prefix "ranks$np" -log "ranks$np.$i.log" -screen none
    steps_per_second "ranks$np.$i.log" >>"ranks$np.rates"
  done
done
one=$(median <ranks1.rates)
two=$(median <ranks2.rates)
model=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
echo "machine: $model, $(nproc) cores; $repeats pairs of runs, $run_time time units each, T = $T, H = 20"
echo "pile: $(awk '/^Loop time of/ {print $(NF-1); exit}' ranks1.1.log) atoms"
echo "1 rank : $(tr '\n' ' ' <ranks1.rates)steps/s, median $one"
echo "2 ranks: $(tr '\n' ' ' <ranks2.rates)steps/s, median $two"
awk -v a="$one" -v b="$two" 'BEGIN {printf "ratio 2 ranks / 1 rank (wall): %.3f\n", b / a}'
echo "load average after the runs: $(cut -d' ' -f1-3 /proc/loadavg)"
