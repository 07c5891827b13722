#!/usr/bin/env bash
# Benchmarks of the analysis part (item 9 of its issue):
#  1. the full analysis (`sandpile-analyze all`) of one paper-length synthetic run:
#     1e5 samples of x_top and 1e6 samples of K_l, K_r; with and without the PNG plots;
#  2. the LAMMPS dump parser's throughput (`sandpile-analyze recompute`, which parses every
#     snapshot and recomputes the pile observables) on a synthetic dump of ~2000 discs, plain
#     and gzip-compressed (gzip -6, what LAMMPS's gzip pipe writes), beside the time gzip
#     itself takes to decompress it.
# Each is run REPEAT times (default 5); the median wall time and the median peak resident
# memory (from /usr/bin/time -v) are printed.
#   usage: bash bench/analysis/run_bench.sh [BUILD_DIR]   (default: build-analysis)
set -euo pipefail
# shellcheck source=bench/lib/common.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/common.sh"
build=${1:-$repo/build-analysis}
repeat=${REPEAT:-5}
analyze=$build/bin/sandpile-analyze
make_run=$build/bench/analysis/make_synthetic_run
make_dump=$build/bench/analysis/make_synthetic_dump
for exe in "$analyze" "$make_run" "$make_dump"; do
  [ -x "$exe" ] || { echo "missing $exe: build the tree first (cmake --build $build)" >&2; exit 1; }
done
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (Debian package 'time')" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Runs "$@" REPEAT times; prints "median_wall_s median_cpu_s median_maxrss_MB" (cpu = user +
# system time of the command and the children it waited for, e.g. gnuplot; on a shared
# machine it is less sensitive to other jobs than the wall time).
measure() {
  local times=() cpus=() rss=()
  for _ in $(seq "$repeat"); do
    /usr/bin/time -v -o "$work/time.log" "$@" > /dev/null
    times+=("$(awk -F': ' '/Elapsed \(wall clock\)/ {n=split($2,p,":"); s=0; for(i=1;i<=n;i++) s=s*60+p[i]; print s}' "$work/time.log")")
    cpus+=("$(awk -F': ' '/User time/ {u=$2} /System time/ {s=$2} END {print u+s}' "$work/time.log")")
    rss+=("$(awk -F': ' '/Maximum resident set size/ {printf "%.1f", $2/1024}' "$work/time.log")")
  done
  echo "$(printf '%s\n' "${times[@]}" | median) $(printf '%s\n' "${cpus[@]}" | median) $(printf '%s\n' "${rss[@]}" | median)"
}

echo "machine: $(lscpu | awk -F: '/Model name/ {gsub(/^ +/, "", $2); print $2; exit}'), $(nproc) cores"
echo "runs per figure: $repeat (medians); load average before: $(cut -d' ' -f1-3 /proc/loadavg)"

"$make_run" "$work/run" 100000 1000000 1 > /dev/null
echo "input: $(du -m "$work/run.top.txt" | cut -f1) MB top series, $(du -m "$work/run.energy.txt" | cut -f1) MB energy series"
read -r t c m < <(measure "$analyze" all "$work/run" --out "$work/out" --no-plots)
echo "full analysis, no plots:   ${t} s wall, ${c} s cpu, peak RSS ${m} MB"
read -r t c m < <(measure "$analyze" all "$work/run" --out "$work/out")
echo "full analysis with plots:  ${t} s wall, ${c} s cpu, peak RSS ${m} MB"

"$make_dump" "$work/pile.dump" 300 2000 1
echo "load average before the dump benchmark: $(cut -d' ' -f1-3 /proc/loadavg)"
bytes=$(stat -c %s "$work/pile.dump")
read -r t c m < <(measure "$analyze" recompute "$work/pile.dump" --prefix "$work/dumped")
echo "dump: $((bytes / 1000000)) MB, 300 snapshots of 2080 discs"
awk -v b="$bytes" -v t="$t" -v c="$c" -v m="$m" 'BEGIN {printf "dump recompute: %.3f s wall = %.0f MB/s, %.2f s cpu = %.0f MB/s, peak RSS %s MB\n", t, b / 1e6 / t, c, b / 1e6 / c, m}'

# The same dump gzip-compressed: parsed while zlib decompresses it (MB/s of dump text, as above).
gzip -6 -c "$work/pile.dump" > "$work/pile.dump.gz"
gz_bytes=$(stat -c %s "$work/pile.dump.gz")
read -r t c m < <(measure "$analyze" recompute "$work/pile.dump.gz" --prefix "$work/dumped_gz")
for s in top energy; do # the same series but for the dump_files parameter
  diff <(grep -v '^# dump_files' "$work/dumped.$s.txt") <(grep -v '^# dump_files' "$work/dumped_gz.$s.txt") > /dev/null ||
    { echo "the gzipped dump gave other $s series than the plain one" >&2; exit 1; }
done
awk -v b="$bytes" -v z="$gz_bytes" -v t="$t" -v c="$c" -v m="$m" 'BEGIN {printf "gzipped dump recompute (%.1f MB on disk, ratio %.2f): %.3f s wall = %.0f MB/s of dump text, %.2f s cpu = %.0f MB/s, peak RSS %s MB\n", z / 1e6, b / z, t, b / 1e6 / t, c, b / 1e6 / c, m}'
read -r t c m < <(measure gzip -dc "$work/pile.dump.gz")
awk -v b="$bytes" -v t="$t" -v c="$c" 'BEGIN {printf "gzip -dc alone (for reference): %.3f s wall = %.0f MB/s, %.2f s cpu = %.0f MB/s\n", t, b / 1e6 / t, c, b / 1e6 / c}'
