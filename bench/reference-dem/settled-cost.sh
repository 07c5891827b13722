#!/usr/bin/env bash
# What grows with the width: the reference DEM's cost per disc-step on the campaign's own settled
# piles (results/<setup>/pile.ckpt, grown on their own floors and fed to a steady state), paper
# mode, the campaign's list rule, feeding T = 2, H = 20. For each pile, per disc-step:
#   - instructions, D1 and last-level (LL) data misses, from cachegrind's simulated caches
#     (counts, not seconds: the same on a loaded machine, so the rise can be told apart by cause);
#   - CPU nanoseconds, the median of RUNS native runs (seconds: only on an idle core).
# Each figure is the difference of a run of D2 and one of D1 time units divided by the
# difference of their disc-steps, so that reading the pile and building the first list drop out
# (the native runs' D2 is longer where the pile is small: 4e8 disc-steps at least, since the
# CPU time is printed to 0.01 s).
#
#   bash bench/reference-dem/settled-cost.sh [BUILD_DIR]
#   env: PILES ("W:FILE ..."; default: every results/dem_truncate_continuous*/pile.ckpt),
#        D1 (1), D2 (3) time units, RUNS (5), RULE (global), SANDPILE_DEM (the native runs),
#        SANDPILE_DEM_CACHEGRIND (the cachegrind runs; default SANDPILE_DEM). valgrind 3.19 does
#        not decode AVX-512: on a CPU that has it, give a DEM built for AVX2 at most, e.g.
#          cmake -S . -B build-avx2 -DSANDPILE_DEM_NATIVE=OFF -DCMAKE_CXX_FLAGS=-march=x86-64-v3
#        (the same vector path as an AVX2 host's native build; its series are the same bits).
#        COUNTS=no: the native CPU times alone, no cachegrind (its columns print 0).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=bench/lib/common.sh
source "$here/../lib/common.sh"
bench_build "${1:-}"
dem=${SANDPILE_DEM:-$build/bin/sandpile-dem}
dem_cg=${SANDPILE_DEM_CACHEGRIND:-$dem}
d1=${D1:-1}
d2=${D2:-3}
runs=${RUNS:-5}
rule=${RULE:-global}
[ -x "$dem" ] || { echo "settled-cost: $dem is not an executable (build first)" >&2; exit 1; }
command -v valgrind > /dev/null || { echo "settled-cost: valgrind is not installed" >&2; exit 1; }
if [ -z "${PILES:-}" ]; then
  PILES=""
  for f in "$repo"/results/dem_truncate_continuous*/pile.ckpt; do
    d=$(basename "$(dirname "$f")")
    w=${d##*_w}
    [ "$w" = "$d" ] && w=80
    PILES="$PILES $w:$f"
  done
fi
PILES=$(tr ' ' '\n' <<< "$PILES" | grep . | sort -t: -k1,1n | tr '\n' ' ')
bench_workdir settled

# run W FILE DURATION [valgrind args...]: prints "discs steps cpu_seconds" (the DEM is $exe)
exe=$dem
run() {
  local w=$1 file=$2 duration=$3
  shift 3
  local out
  out=$("$@" "$exe" --mode paper --diameters continuous --coulomb truncate --floor-discs "$w" \
    --rebuild-rule "$rule" --initial "$file" --duration "$duration" -T 2 -H 20 --seed 1 \
    --formats txt -o "$work/run" --quiet 2>&1 | grep '^sandpile-dem: .* steps in ')
  local steps discs cpu
  steps=$(sed -E 's/^sandpile-dem: ([0-9]+) steps.*/\1/' <<< "$out")
  discs=$(sed -E 's/.*discs: ([0-9]+) initial.*/\1/' <<< "$out")
  cpu=$(sed -E 's/.*CPU ([0-9.]+) s.*/\1/' <<< "$out")
  echo "$discs $steps $cpu"
}

# cachegrind W FILE DURATION: prints "instructions D1_misses LL_misses"
cachegrind() {
  local w=$1 file=$2 duration=$3
  rm -f "$work/cg.out"
  exe=$dem_cg
  run "$w" "$file" "$duration" valgrind --tool=cachegrind --cache-sim=yes \
    --cachegrind-out-file="$work/cg.out" > /dev/null ||
    { echo "settled-cost: cachegrind failed on $dem_cg (AVX-512? see the top)" >&2; exit 1; }
  exe=$dem
  # summary line: Ir I1mr ILmr Dr D1mr DLmr Dw D1mw DLmw
  awk '/^summary:/ { print $2, $6 + $9, $7 + $10 }' "$work/cg.out"
}

echo "# settled piles, paper mode, --rebuild-rule $rule, T = 2, H = 20; per disc-step, from runs of $d2 minus $d1 time units"
echo "# cpu: median of $runs native runs ($(nproc) cores, load $(cut -d' ' -f1 /proc/loadavg) at the start)"
printf '%-6s %8s %14s %12s %12s %10s %8s\n' w discs instructions D1_misses LL_misses cpu_ns ratio
first_ns=""
for pair in $PILES; do
  w=${pair%%:*}
  file=${pair#*:}
  read -r discs s1 _ <<< "$(run "$w" "$file" "$d1")"
  read -r _ s2 _ <<< "$(run "$w" "$file" "$d2")"
  if [ "${COUNTS:-yes}" = no ]; then
    i1=0 i2=0 m1=0 m2=0 l1=0 l2=0 # the native times alone (an idle window is short)
  else
    read -r i1 m1 l1 <<< "$(cachegrind "$w" "$file" "$d1")"
    read -r i2 m2 l2 <<< "$(cachegrind "$w" "$file" "$d2")"
    [ -n "${i1:-}" ] && [ -n "${i2:-}" ] || exit 1
  fi
  ds=$(( (s2 - s1) * discs ))
  # The native runs span at least NATIVE_DISC_STEPS disc-steps (4e8: about 5 CPU seconds):
  # sandpile-dem prints its CPU time to 0.01 s, which over the cachegrind span (2000 steps of
  # 382 discs at w = 40) is a step of 13 ns a disc-step, as large as the figure itself.
  d2n=$(awk -v d1="$d1" -v d2="$d2" -v n="$discs" -v m="${NATIVE_DISC_STEPS:-4e8}" \
    'BEGIN { x = d1 + m / (1000 * n); x = (x > d2) ? x : d2; printf "%d", x + 0.999 }')
  read -r _ s2n _ <<< "$(run "$w" "$file" "$d2n")"
  dsn=$(( (s2n - s1) * discs ))
  per=()
  for k in $(seq "$runs"); do
    read -r _ _ c1 <<< "$(run "$w" "$file" "$d1")"
    read -r _ _ c2 <<< "$(run "$w" "$file" "$d2n")"
    per+=("$(awk -v a="$c1" -v b="$c2" -v n="$dsn" 'BEGIN { printf "%.3f", (b - a) / n * 1e9 }')")
  done
  ns=$(printf '%s\n' "${per[@]}" | median)
  [ -z "$first_ns" ] && first_ns=$ns
  awk -v w="$w" -v d="$discs" -v n="$ds" -v i1="$i1" -v i2="$i2" -v m1="$m1" -v m2="$m2" \
    -v l1="$l1" -v l2="$l2" -v ns="$ns" -v f="$first_ns" 'BEGIN {
      printf "%-6s %8d %14.1f %12.3f %12.4f %10.2f %8.2f\n", w, d, (i2 - i1) / n, (m2 - m1) / n,
             (l2 - l1) / n, ns, ns / f }'
done
