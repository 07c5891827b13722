#!/usr/bin/env bash
# inputs/sandpile.in on a disk that fills during the run: its two series and the restart it
# saves (-var save 1), on file systems of a range of sizes, from too small for the first series
# to large enough for everything. A series under its final name holds every row of the run (21
# top rows, 201 energy rows for 20 time units) and ends with its newline, and the two are there
# together or not at all; a run that exits 0 has them and its restart; one that fails has no
# restart under its name. Before the input
# checked its series, sizes that cut the energy series gave exit 0 with rows missing and the
# last row cut mid-number. The small file system is a tmpfs where mounting is allowed, else a
# file-size limit (tests/lib/full_disk.sh).
#   full_disk_series.sh LMP INPUT WORKDIR
set -euo pipefail
lmp=$1
input=$2
work=$3
fail() { echo "full_disk_series: $*" >&2; exit 1; }
# shellcheck source=tests/lib/full_disk.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/full_disk.sh"
rm -rf "$work" && mkdir -p "$work/small"
small_disk_probe "$work/small"
whole=0
refused=0
for kb in 4 8 12 16 24 32 64; do
  status=0
  # LAMMPS runs in $work (env -C), where it writes what it writes to its working directory
  small_disk_run "$kb" "$work/small" env -C "$work" "$lmp" -in "$input" -var start empty \
    -var run 20 -var T 2 -var H 20 -var prefix "$work/small/r" -var save 1 -log none \
    -screen none > "$work/out.txt" 2>&1 || status=$?
  s=$work/small/r
  # the series under their names: both or neither, and each whole
  if [ -e "$s.top.txt" ] || [ -e "$s.energy.txt" ]; then
    [ -f "$s.top.txt" ] && [ -f "$s.energy.txt" ] ||
      fail "$kb kB: exit $status with one series under its name: $(ls "$work/small")"
    [ "$(grep -vc '^#' "$s.top.txt")" = 21 ] ||
      fail "$kb kB: exit $status with $(grep -vc '^#' "$s.top.txt") top rows of 21"
    [ "$(grep -vc '^#' "$s.energy.txt")" = 201 ] ||
      fail "$kb kB: exit $status with $(grep -vc '^#' "$s.energy.txt") energy rows of 201"
    for f in "$s.top.txt" "$s.energy.txt"; do
      [ "$(tail -c 1 "$f" | wc -l)" = 1 ] || fail "$kb kB: exit $status with $f's last line cut"
    done
  fi
  if [ "$status" -eq 0 ]; then
    [ -f "$s.top.txt" ] && [ -f "$s.end.restart" ] ||
      fail "$kb kB: exit 0 without its outputs: $(ls "$work/small")"
    whole=$((whole + 1))
  else
    # the restart is written last: a failed run has none under its name
    [ ! -e "$s.end.restart" ] || fail "$kb kB: exit $status, but $s.end.restart is there"
    refused=$((refused + 1))
  fi
  small_disk_release
  rm -rf "$work/small"/* 2> /dev/null || true
done
# the range must hold both outcomes, or it tested nothing
[ "$whole" -ge 1 ] || fail "no size was large enough for a whole run"
[ "$refused" -ge 2 ] || fail "fewer than 2 sizes were too small: the check was not exercised"
echo "full_disk_series: $refused sizes refused (no restart, no series cut short under its name), $whole whole"
