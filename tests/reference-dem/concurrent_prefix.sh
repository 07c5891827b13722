#!/usr/bin/env bash
# Two sandpile-dem processes to one output prefix: the second is refused at its start (exit 1,
# naming the prefix and the first run's process), writes nothing, and the first run's series
# are whole and its own (its seed in both). Before the prefix was locked both exited 0 and the
# series of the one that finished last replaced the other's, each file on its own.
#   concurrent_prefix.sh SANDPILE_DEM WORKDIR
set -euo pipefail
dem=$1
work=$2
fail() { echo "concurrent_prefix: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work"
lock=$work/.run.lock
"$dem" --duration 1500 -T 2 -H 5 --seed 1 --quiet -o "$work/run" 2> "$work/first.txt" &
first=$!
# wait until the first run holds its lock (flock -n fails on a held lock)
for _ in $(seq 1 200); do
  if [ -e "$lock" ] && ! flock -n "$lock" true 2> /dev/null; then break; fi
  kill -0 "$first" 2> /dev/null || fail "the first run ended before it was seen holding $lock: $(cat "$work/first.txt")"
  sleep 0.05
done
[ -e "$lock" ] && ! flock -n "$lock" true 2> /dev/null || fail "the first run does not hold $lock"
status=0
"$dem" --duration 20 -T 2 -H 5 --seed 2 --quiet -o "$work/run" 2> "$work/second.txt" || status=$?
kill -0 "$first" 2> /dev/null || fail "the first run ended before the second was refused: the test proves nothing"
[ "$status" -eq 1 ] || fail "the second run to the same prefix: exit $status, expected 1: $(cat "$work/second.txt")"
grep -q -- "-o $work/run: another run (process $first) is writing to it" "$work/second.txt" ||
  fail "the message does not name the other run: $(cat "$work/second.txt")"
status=0
wait "$first" || status=$?
[ "$status" -eq 0 ] || fail "the first run: exit $status: $(cat "$work/first.txt")"
for f in run.top.txt run.energy.txt run.top.h5 run.energy.h5; do
  [ -s "$work/$f" ] || fail "$f missing"
done
grep -q '^# seed: 1$' "$work/run.top.txt" && grep -q '^# seed: 1$' "$work/run.energy.txt" ||
  fail "the series are not all the first run's"
[ ! -e "$lock" ] || fail "the lock file was left behind"
# the prefix is free again once the first run is done
"$dem" --duration 20 -T 2 -H 5 --seed 2 --quiet -o "$work/run" 2> "$work/third.txt" ||
  fail "a run after the first ended was refused: $(cat "$work/third.txt")"
echo "concurrent_prefix: second run refused ('$(head -c 120 "$work/second.txt")...'), first run whole"
