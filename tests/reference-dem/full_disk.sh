#!/usr/bin/env bash
# A full disk: sandpile-dem's outputs on a file system too small for them. The run must exit 1
# with a message naming the file that could not be written and saying that none of the run's
# outputs was written, and leave no output (and no staging file) behind: a run's outputs are
# all or nothing. The small file system is a 64 kB tmpfs where mounting is allowed, else a 60 kB
# file-size limit (tests/lib/full_disk.sh).
#   full_disk.sh SANDPILE_DEM WORKDIR
set -euo pipefail
dem=$1
work=$2
fail() { echo "full_disk: $*" >&2; exit 1; }
# shellcheck source=tests/lib/full_disk.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/full_disk.sh"
rm -rf "$work" && mkdir -p "$work/small"
args=(--duration 200 -T 2 -H 5 --seed 4 --quiet --checkpoint "$work/run.ckpt" --checkpoint-interval 100)
small_disk_probe "$work/small"
status=0
if [ "$can_mount" -eq 1 ]; then
  how="a 64 kB tmpfs"
  small_disk_mount 64 "$work/small"
  "$dem" "${args[@]}" -o "$work/small/run" 2> "$work/err.txt" || status=$?
else
  how="a 60 kB file-size limit"
  small_disk_limited 60 "$dem" "${args[@]}" -o "$work/small/run" 2> "$work/err.txt" || status=$?
fi
msg=$(cat "$work/err.txt")
[ "$status" -eq 1 ] || fail "exit status $status with $how, expected 1: $msg"
grep -q "none of this run's outputs was written" "$work/err.txt" || fail "the message does not say what was written: $msg"
grep -q "run\.\(top\|energy\)\.\(txt\|h5\)" "$work/err.txt" || fail "the message names no output file: $msg"
grep -q -- "--restart $work/run.ckpt" "$work/err.txt" || fail "the message does not say how to resume: $msg"
left=$(ls -A "$work/small" | grep -v '^lost+found$' || true)
[ -z "$left" ] || fail "files left on the full file system: $left"
# the same run where there is room: every output whole
"$dem" "${args[@]}" -o "$work/run" 2> "$work/ok.txt" || fail "the run with room failed: $(cat "$work/ok.txt")"
for f in run.top.txt run.energy.txt run.top.h5 run.energy.h5; do
  [ -s "$work/$f" ] || fail "$f missing after a run with room"
done
echo "full_disk: with $how: exit 1, '$(head -c 160 "$work/err.txt")...', nothing left behind"
