#!/usr/bin/env bash
# inputs/sandpile.in on a disk that fills during the run: its two series and the restart it
# saves (-var save 1), on file systems of a range of sizes, from too small for the first series
# to large enough for everything. A series under its final name holds every row of the run (21
# top rows, 201 energy rows for 20 time units) and ends with its newline, and the two are there
# together or not at all; a run that exits 0 has them and its restart; one that fails has no
# restart under its name. A restart under its name is whole: the same bytes as the one the same
# run writes on a disk with room. Then the same for the pile that -var start grow saves
# (${pile}): whole under its name, or not there. Before the input
# checked its series, sizes that cut the energy series gave exit 0 with rows missing and the
# last row cut mid-number; before it checked its restarts, a disk that filled in fclose's flush
# of the restart's last buffer, which LAMMPS 29 Sep 2021's write_restart does not check (28 kB
# here, for a restart of 23591 bytes), gave exit 0 with the restart cut to 20480 bytes under its
# name, and a pile cut short stayed under its name. The small file system is a tmpfs where
# mounting is allowed, else a file-size limit (tests/lib/full_disk.sh).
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
# limited KB ARGS...: the input with -var ARGS... on a KB-kilobyte disk ($work/small), its exit
# status in $status (the screen to out.txt, which the small disk does not hold; LAMMPS runs in
# $work, env -C, where it writes what it writes to its working directory)
limited() {
  local kb=$1
  shift
  status=0
  small_disk_run "$kb" "$work/small" env -C "$work" "$lmp" -in "$input" "$@" -log none \
    > "$work/out.txt" 2>&1 || status=$?
}
unmount() {
  small_disk_release
  rm -rf "$work/small"/* 2> /dev/null || true
}
run_vars=(-var start empty -var run 20 -var T 2 -var H 20 -var save 1)
grow_vars=(-var start grow -var chunk 10 -var grow_max 20 -var T 2 -var H 20)
# the whole restart and pile, written where there is room
mkdir -p "$work/room"
(cd "$work" && "$lmp" -in "$input" "${run_vars[@]}" -var prefix "$work/room/r" -log none \
  -screen none && "$lmp" -in "$input" "${grow_vars[@]}" -var pile "$work/room/pile.restart" \
  -log none -screen none) > "$work/out.txt" 2>&1 || fail "the runs with room failed: $(cat "$work/out.txt")"
[ -s "$work/room/r.end.restart" ] && [ -s "$work/room/pile.restart" ] ||
  fail "the runs with room wrote no restart: $(ls "$work/room")"
# sizes in 4 kB steps from 4 kB to room for everything (the restart, the series, 8 kB to spare):
# one of them fills the disk in the restart's last buffer (LAMMPS writes 4 kB buffers)
restart_kb=$((($(wc -c < "$work/room/r.end.restart") + 1023) / 1024))
series_kb=$((($(cat "$work/room/r.top.txt" "$work/room/r.energy.txt" | wc -c) + 1023) / 1024))
run_sizes=$(seq 4 4 $((restart_kb + series_kb + 12)))
pile_sizes=$(seq 4 4 $((restart_kb + 8)))
cut=0
whole=0
refused=0
for kb in $run_sizes; do
  limited "$kb" "${run_vars[@]}" -var prefix "$work/small/r"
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
  # a restart under its name is the whole one
  if [ -e "$s.end.restart" ]; then
    cmp -s "$s.end.restart" "$work/room/r.end.restart" ||
      fail "$kb kB: exit $status with $s.end.restart cut ($(wc -c < "$s.end.restart") bytes of" \
        "$(wc -c < "$work/room/r.end.restart"))"
  fi
  if [ "$status" -eq 0 ]; then
    [ -f "$s.top.txt" ] && [ -f "$s.end.restart" ] ||
      fail "$kb kB: exit 0 without its outputs: $(ls "$work/small")"
    whole=$((whole + 1))
  else
    # the restart is written last: a failed run has none under its name
    [ ! -e "$s.end.restart" ] || fail "$kb kB: exit $status, but $s.end.restart is there"
    refused=$((refused + 1))
    # a restart that LAMMPS let through cut short (the input's own check said so)
    ! grep -q 'does not end with the magic string' "$work/out.txt" || cut=$((cut + 1))
  fi
  unmount
done
# the range must hold both outcomes, or it tested nothing
[ "$whole" -ge 1 ] || fail "no size was large enough for a whole run"
[ "$refused" -ge 2 ] || fail "fewer than 2 sizes were too small: the check was not exercised"
[ "$cut" -ge 1 ] || fail "no size cut the restart in its last buffer: the restart check was not exercised"
echo "full_disk_series: $refused sizes refused (no restart, no series cut short under its name," \
  "$cut of them a restart cut in its last buffer), $whole whole"

# the pile: whole under its name or not there
pile_whole=0
pile_refused=0
pile_cut=0
for kb in $pile_sizes; do
  limited "$kb" "${grow_vars[@]}" -var pile "$work/small/pile.restart"
  p=$work/small/pile.restart
  if [ -e "$p" ]; then
    cmp -s "$p" "$work/room/pile.restart" ||
      fail "$kb kB: grow exit $status with $p cut ($(wc -c < "$p") bytes of" \
        "$(wc -c < "$work/room/pile.restart"))"
  fi
  if [ "$status" -eq 0 ]; then
    [ -f "$p" ] || fail "$kb kB: grow exit 0 without its pile: $(ls "$work/small")"
    pile_whole=$((pile_whole + 1))
  else
    [ ! -e "$p" ] || fail "$kb kB: grow exit $status, but $p is there"
    pile_refused=$((pile_refused + 1))
    ! grep -q 'does not end with the magic string' "$work/out.txt" || pile_cut=$((pile_cut + 1))
  fi
  unmount
done
[ "$pile_whole" -ge 1 ] || fail "no size was large enough for a whole pile"
[ "$pile_refused" -ge 2 ] || fail "fewer than 2 sizes were too small for the pile"
[ "$pile_cut" -ge 1 ] || fail "no size cut the pile in its last buffer: the restart check was not exercised"
echo "full_disk_series: the pile: $pile_refused sizes refused (no pile under its name, $pile_cut of" \
  "them cut in its last buffer), $pile_whole whole"
