#!/usr/bin/env bash
# SIGTERM mid-run, then resume: sandpile-dem stopped by the signal (what SLURM sends at the time
# limit and on scancel) exits 128 + 15 with its checkpoint and the series so far under .partial
# names, writes no finished outputs, and the resumed run's series equal an uninterrupted run's,
# data row for data row; the finished run removes the .partial files. SIGNAL (default TERM):
# HUP (the terminal or the session closed) must do the same, exit 128 + 1.
#   sigterm_resume.sh SANDPILE_DEM WORKDIR [SIGNAL]
set -euo pipefail
dem=$1
work=$2
sig=${3:-TERM}
expected=$((128 + $(kill -l "$sig")))
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "sigterm_resume: $*" >&2; exit 1; }
args=(--duration 800 -T 2 -H 5 --seed 4 --quiet)

"$dem" "${args[@]}" -o whole 2> whole.log

"$dem" "${args[@]}" -o cut --checkpoint cut.ckpt --checkpoint-interval 20 2> cut.log &
pid=$!
# the signal once the first checkpoint (t = 20 of 800) is there
for _ in $(seq 1 600); do [ -f cut.ckpt ] && break; sleep 0.05; done
[ -f cut.ckpt ] || fail "no checkpoint after 30 s"
kill -"$sig" "$pid"
status=0
wait "$pid" || status=$?
[ "$status" -eq "$expected" ] || fail "exit status $status after SIG$sig, expected $expected: $(cat cut.log)"
grep -q "stopped by SIG$sig at t = " cut.log || fail "no stop message: $(cat cut.log)"
grep -q "resume with the same command and --restart cut.ckpt" cut.log || fail "no resume hint"
[ ! -e cut.top.txt ] && [ ! -e cut.energy.txt ] || fail "finished-run outputs written by a stopped run"
grep -q "^# incomplete: stopped by SIG$sig" cut.partial.top.txt || fail "partial series not marked"
grep -q "^# incomplete: stopped by SIG$sig" cut.partial.energy.txt || fail "partial series not marked"
partial_rows=$(grep -vc '^#' cut.partial.top.txt)
whole_rows=$(grep -vc '^#' whole.top.txt)
[ "$partial_rows" -lt "$whole_rows" ] || fail "the partial series is as long as the whole ($partial_rows rows)"

"$dem" "${args[@]}" -o cut --checkpoint cut.ckpt --checkpoint-interval 20 --restart cut.ckpt 2> resume.log ||
  fail "resume failed: $(cat resume.log)"
for k in top energy; do
  cmp -s <(grep -v '^#' whole.$k.txt) <(grep -v '^#' cut.$k.txt) ||
    fail "the resumed $k series differs from the uninterrupted one"
done
[ ! -e cut.partial.top.txt ] && [ ! -e cut.partial.energy.h5 ] || fail "stale .partial files left"
echo "sigterm_resume: SIG$sig: stopped at $(grep -o 't = [0-9.]*' cut.log | head -1), resumed: $whole_rows" \
  "top rows and the energy rows identical to the uninterrupted run"
