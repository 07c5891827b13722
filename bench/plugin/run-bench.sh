#!/usr/bin/env bash
# Plugin path vs stock LAMMPS on the same ~1000-disc pile, one core each.
#
#   bash bench/plugin/run-bench.sh [BUILD_DIR] [REPEATS] [RUN_TIME]
#
# plugin: inputs/sandpile.in from the saved pile: fix sandpile/feed (T = 5, H = 20),
#         compute sandpile/top, the paper's sampling (x_top every 1, K_l K_r every 0.1
#         time unit) written to the two series files.
# stock:  bench/plugin/stock.in from the same pile: fix deposit (T = 5) at the fixed
#         height y_top + 20 of the pile's start, fix evaporate below y = -2, no compute,
#         no series.
# Both: the same contact law, integrator, dt = 1e-3, RUN_TIME time units (default 50),
# REPEATS runs each (default 5), alternating. Prints the median steps/s of each and the
# ratio plugin/stock. The pile is grown once with inputs/sandpile.in (-var start grow,
# T = 3) and cached in BUILD_DIR/bench/plugin/bench-pile.restart.
set -euo pipefail
# shellcheck source=bench/lib/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/common.sh"
bench_build "${1:-}"
repeats=${2:-5}
run_time=${3:-50}
bench_lmp run-bench
work=$build/bench/plugin
mkdir -p "$work"
cd "$work"

# shellcheck source=bench/plugin/bench-pile.sh
source "$repo/bench/plugin/bench-pile.sh"

: >plugin.rates
: >stock.rates
: >plugin.cpu.rates
: >stock.cpu.rates
for i in $(seq 1 "$repeats"); do
  "$lmp" -in "$repo/inputs/sandpile.in" -var start pile -var pile bench-pile.restart -var T 5 \
    -var H 20 -var run "$run_time" -var prefix plugin -log "plugin.$i.log" -screen none
  steps_per_second "plugin.$i.log" >>plugin.rates
  steps_per_cpu_second "plugin.$i.log" >>plugin.cpu.rates
  # stock releases at the height the plugin used first: y_top of the pile + H
  release_y=$(awk '/^#/ {n = split(substr($0, 2), names); next}
                   NF {for (k = 1; k <= n; k++) if (names[k] == "y_top") {print $k + 20; exit}}' plugin.top.txt)
  "$lmp" -in "$repo/bench/plugin/stock.in" -var pile bench-pile.restart -var T 5 \
    -var run "$run_time" -var release_y "$release_y" -log "stock.$i.log" -screen none
  steps_per_second "stock.$i.log" >>stock.rates
  steps_per_cpu_second "stock.$i.log" >>stock.cpu.rates
done

plugin=$(median <plugin.rates)
stock=$(median <stock.rates)
plugin_cpu=$(median <plugin.cpu.rates)
stock_cpu=$(median <stock.cpu.rates)
model=$(lscpu | sed -n 's/^Model name:[[:space:]]*//p' | head -n 1)
echo "machine: $model, $(nproc) cores; 1 MPI rank each; $repeats runs of $run_time time units ($(awk -v t="$run_time" 'BEGIN{print t*1000}') steps) each"
echo "pile: $(awk '/^Loop time of/ {print $NF == "atoms" ? $(NF-1) : $0; exit}' plugin.1.log) atoms at the end of the timed run (80 floor discs included)"
echo "plugin (sandpile/feed + sandpile/top + series): $(tr '\n' ' ' <plugin.rates)steps/s, median $plugin"
echo "stock  (fix deposit, no compute):               $(tr '\n' ' ' <stock.rates)steps/s, median $stock"
awk -v p="$plugin" -v s="$stock" 'BEGIN {printf "ratio plugin/stock (wall): %.4f (plugin overhead %+.1f%%)\n", p / s, (s / p - 1) * 100}'
echo "plugin steps per CPU second: $(tr '\n' ' ' <plugin.cpu.rates)median $plugin_cpu"
echo "stock  steps per CPU second: $(tr '\n' ' ' <stock.cpu.rates)median $stock_cpu"
awk -v p="$plugin_cpu" -v s="$stock_cpu" 'BEGIN {printf "ratio plugin/stock (CPU): %.4f (plugin overhead %+.1f%%)\n", p / s, (s / p - 1) * 100}'
echo "load average during the runs: $(cut -d' ' -f1-3 /proc/loadavg)"
