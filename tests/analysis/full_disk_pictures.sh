#!/usr/bin/env bash
# Pictures and movies on a disk too small for them: gnuplot and ffmpeg may exit 0 with a file
# cut short (a PNG without its IEND chunk, an MP4 without its moov box), and `snapshot`,
# `movie` and `all` printed "wrote ..." for it (all: exit 0 with six PNGs cut short). Each
# must exit 1 naming the file, and leave nothing under the final names; with room, each
# writes whole files. The small file system is a tmpfs where mounting is allowed, else a
# file-size limit (tests/lib/full_disk.sh).
#   full_disk_pictures.sh SANDPILE_DEM SANDPILE_ANALYZE WORKDIR
set -euo pipefail
dem=$1
analyze=$2
work=$3
fail() { echo "full_disk_pictures: $*" >&2; exit 1; }
# shellcheck source=tests/lib/full_disk.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/full_disk.sh"
rm -rf "$work" && mkdir -p "$work/small" && cd "$work"
small_disk_probe "$work/small"
"$dem" --duration 50 -T 2 -H 5 --seed 4 --quiet --dump p.dump --dump-interval 5 -o p 2> /dev/null
"$dem" --duration 400 -T 2 -H 5 --seed 4 --quiet -o s 2> /dev/null
# refused KB WHAT COMMAND...: COMMAND on a KB kB file system at small/ must exit 1 naming
# the file under small/ and leave no final output there
refused() {
  local kb=$1 what=$2 status=0 left
  shift 2
  small_disk_run "$kb" "$work/small" "$@" > out.txt 2>&1 || status=$?
  [ "$status" -eq 1 ] || fail "$what, $kb kB: exit $status, expected 1: $(cat out.txt)"
  grep -q "small/[^ ]*\.\(png\|mp4\|h5\|json\)" out.txt || fail "$what, $kb kB: no output named: $(cat out.txt)"
  ! grep -q '^wrote' out.txt || fail "$what, $kb kB: says it wrote: $(cat out.txt)"
  left=$(find small -name '*.png' -o -name '*.mp4' -o -name 'summary.json' | grep -v '/\.' || true)
  [ -z "$left" ] || fail "$what, $kb kB: left under final names: $left"
  small_disk_release
  rm -rf small && mkdir small
}
refused 32 "snapshot" "$analyze" snapshot p.dump --out small/snap.png
refused 48 "snapshot" "$analyze" snapshot p.dump --out small/snap.png
refused 40 "movie" "$analyze" movie p.dump --out small/movie.mp4
refused 240 "all" "$analyze" all s --bootstrap 0 --out small/out
"$analyze" snapshot p.dump --out snap.png > ok.txt 2>&1 || fail "snapshot with room: $(cat ok.txt)"
"$analyze" movie p.dump --out movie.mp4 > ok.txt 2>&1 || fail "movie with room: $(cat ok.txt)"
"$analyze" all s --bootstrap 0 --out out > ok.txt 2>&1 || fail "all with room: $(cat ok.txt)"
[ -s snap.png ] && [ -s movie.mp4 ] && [ -s out/summary.json ] || fail "outputs missing with room"
echo "full_disk_pictures: snapshot, movie and all refused on a small disk (tmpfs: $can_mount), whole with room"
