#!/usr/bin/env bash
# An analysis into an --out that holds an earlier one: its outputs appear together or not at
# all. (1) A rerun killed (SIGKILL) at any point leaves analysis.h5 and summary.json of one
# analysis, both the earlier's or both the new one's; before, analysis.h5 was replaced first and
# a rerun killed while it drew its plots left the new analysis.h5 beside the old summary.json.
# (2) A rerun without plots leaves no plot of the earlier analysis. (3) A second analysis into
# the folder while one runs (two real processes) is refused at its start, naming the other.
#   rerun_out.sh SANDPILE_ANALYZE WORKDIR
set -euo pipefail
analyze=$1
work=$2
fail() { echo "rerun_out: $*" >&2; exit 1; }
rm -rf "$work" && mkdir -p "$work" && cd "$work"
# a made-up run long enough for every analysis (as scripts/bad-inputs.sh's long run)
awk 'BEGIN {print "# T: 2\n# H: 20\n# time x_top y_top n_pile"
            for (i = 0; i < 4000; i++) printf "%d %.6f 10 500\n", i, 3 * sin(i / 40.0) + (i % 7) / 7.0}' \
  > long.top.txt
awk 'BEGIN {print "# T: 2\n# H: 20\n# time K_l K_r"
            for (i = 0; i < 40000; i++) printf "%.1f %.6f %.6f\n", i / 10.0, 1 + (int(i / 900) % 2), 1.5 + (i % 13) / 13.0}' \
  > long.energy.txt
"$analyze" all long --segments 4 --bootstrap 0 --out out > first.txt 2>&1 ||
  fail "the first analysis failed: $(cat first.txt)"
ls out/*.png > /dev/null 2>&1 || fail "the first analysis drew no plot"
cp out/analysis.h5 old.h5
cp out/summary.json old.json
same() { cmp -s "$1" "$2"; }
# (1) reruns killed at several points: after the new analysis.h5 is written somewhere, and later
kills=0
for delay in 0 0.05 0.2 0.5; do
  "$analyze" all long --segments 10 --bootstrap 20 --out out > rerun.txt 2>&1 &
  pid=$!
  for _ in $(seq 1 400); do
    if ls out/.partial.*/analysis.h5 > /dev/null 2>&1 || ! same out/analysis.h5 old.h5; then break; fi
    kill -0 "$pid" 2> /dev/null || break
    sleep 0.01
  done
  sleep "$delay"
  if kill -KILL "$pid" 2> /dev/null; then kills=$((kills + 1)); fi
  wait "$pid" 2> /dev/null || true
  if same out/analysis.h5 old.h5; then h5=old; else h5=new; fi
  if [ -e out/summary.json ] && same out/summary.json old.json; then json=old
  elif [ -e out/summary.json ]; then json=new
  else json=none; fi
  [ "$json" != none ] || [ "$h5" = old ] || fail "killed after $delay s: analysis.h5 without summary.json"
  if [ "$json" != none ] && [ "$h5" != "$json" ]; then
    fail "killed after $delay s: the $h5 analysis.h5 beside the $json summary.json"
  fi
  # back to the earlier analysis for the next try
  "$analyze" all long --segments 4 --bootstrap 0 --out out > first.txt 2>&1 || fail "$(cat first.txt)"
  same out/analysis.h5 old.h5 || fail "the same analysis again gave another analysis.h5"
done
[ "$kills" -gt 0 ] || fail "no rerun was still running when killed: the test checked nothing"
# (2) a rerun without plots replaces the whole earlier set, plots included
"$analyze" all long --segments 4 --bootstrap 0 --no-plots --out out > noplots.txt 2>&1 ||
  fail "$(cat noplots.txt)"
left=$(ls out/*.png 2> /dev/null || true)
[ -z "$left" ] || fail "plots of the earlier analysis left beside one without plots: $left"
grep -q "replaced the earlier outputs in out" noplots.txt || fail "the rerun does not say it replaced: $(cat noplots.txt)"
# (3) two analyses into one folder at once
"$analyze" all long --segments 10 --bootstrap 200 --out out > slow.txt 2>&1 &
pid=$!
for _ in $(seq 1 400); do
  if [ -e out/.lock ] && ! flock -n out/.lock true 2> /dev/null; then break; fi
  sleep 0.01
done
status=0
"$analyze" all long --segments 4 --bootstrap 0 --no-plots --out out > second.txt 2>&1 || status=$?
kill -0 "$pid" 2> /dev/null || fail "the first analysis ended before the second started: the test checked nothing"
[ "$status" -eq 1 ] || fail "the second analysis into one folder: exit $status, expected 1: $(cat second.txt)"
grep -q "\-\-out out: another analysis (process $pid) is writing to it" second.txt ||
  fail "the message does not name the other analysis: $(cat second.txt)"
wait "$pid" || fail "the first analysis failed: $(cat slow.txt)"
[ -s out/summary.json ] && [ -s out/analysis.h5 ] || fail "the first analysis's outputs are missing"
hidden=$(ls -A out | grep '^\.' | grep -v '^\.outputs$' || true)
[ -z "$hidden" ] || fail "left in out: $hidden"
echo "rerun_out: $kills killed reruns left one whole analysis; no stale plot; the second analysis refused"
