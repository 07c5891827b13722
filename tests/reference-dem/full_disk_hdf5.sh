#!/usr/bin/env bash
# A disk that fills while an HDF5 file is written: sandpile-dem's series (--formats h5) and
# sandpile-analyze all's analysis.h5, on file systems of a range of sizes, from too small for
# the first file to just large enough. Every run must either exit 0 with outputs that read
# back, or exit 1 naming the file it could not write, leaving nothing (no output, no staging
# file) behind. Before HDF5's close was checked, sizes between about a third of the file and
# the whole of it gave exit 0 with a file cut short, or a crash at exit (signal 11: HDF5's
# cleanup of a dataset whose close had failed). The small file system is a tmpfs where
# mounting is allowed, else a file-size limit (tests/lib/full_disk.sh).
#   full_disk_hdf5.sh SANDPILE_DEM SANDPILE_ANALYZE WORKDIR
set -euo pipefail
dem=$1
analyze=$2
work=$3
fail() { echo "full_disk_hdf5: $*" >&2; exit 1; }
# shellcheck source=tests/lib/full_disk.sh
source "$(dirname "${BASH_SOURCE[0]}")/../lib/full_disk.sh"
rm -rf "$work" && mkdir -p "$work/small"
small_disk_probe "$work/small"
# run_small KB COMMAND...: COMMAND with a file system of KB kB at $work/small
run_small() {
  local kb=$1
  shift
  small_disk_run "$kb" "$work/small" "$@" > "$work/out.txt" 2>&1
}
# after_small KB STATUS WHAT CHECK...: the outcome of one run; CHECK reads the outputs back
after_small() {
  local kb=$1 status=$2 what=$3 left
  shift 3
  local msg
  msg=$(grep -v 'warning' "$work/out.txt" | head -c 400 || true)
  if [ "$status" -eq 0 ]; then
    "$@" || fail "$what, $kb kB: exit 0, but the outputs do not read back: $msg"
  else
    [ "$status" -eq 1 ] || fail "$what, $kb kB: exit status $status, expected 0 or 1: $msg"
    grep -q 'No space left on device\|File too large' "$work/out.txt" ||
      fail "$what, $kb kB: the message does not say the disk is full: $msg"
    grep -q "$work/small/[^ ]*\.\(h5\|json\):" "$work/out.txt" || fail "$what, $kb kB: the message names no output file: $msg"
    if grep -q '\.partial\|\.staged' "$work/out.txt"; then
      fail "$what, $kb kB: the message names a temporary file, not the output: $msg"
    fi
    left=$(ls -A "$work/small" | grep -v '^lost+found$' || true)
    [ -z "$left" ] || fail "$what, $kb kB: files left behind: $left"
  fi
  small_disk_release
  rm -rf "$work/small" && mkdir -p "$work/small"
  [ "$status" -eq 0 ] && n_ok=$((n_ok + 1)) || n_refused=$((n_refused + 1))
}
n_ok=0 n_refused=0
run_args=(--duration 200 -T 2 -H 5 --seed 4 --quiet)
dem_args=("${run_args[@]}" --formats h5)
"$dem" "${run_args[@]}" --formats txt -o "$work/run" 2> /dev/null
# whole: HDF5 reads every value (h5dump, hdf5-tools), as many rows as the run wrote
reads_back_dem() {
  local kind rows
  for kind in top energy; do
    h5dump "$work/small/run.$kind.h5" > "$work/dump.txt" 2>&1 || return 1
    rows=$(grep -m1 -o 'DATASPACE  SIMPLE { ( [0-9]*' "$work/dump.txt" | grep -o '[0-9]*$') || return 1
    [ "$rows" = "$(grep -vc '^#' "$work/run.$kind.txt")" ] || return 1
  done
}
# the series take 26 + 63 kB
for kb in 24 32 40 48 56 64 72 80 88 128; do
  status=0
  run_small "$kb" "$dem" "${dem_args[@]}" -o "$work/small/run" || status=$?
  after_small "$kb" "$status" "sandpile-dem --formats h5" reads_back_dem
done
# the analysis: summary.json (17 kB) and analysis.h5 (240 kB, its segment spectra included)
"$dem" --duration 400 -T 2 -H 5 --seed 4 --quiet -o "$work/series" 2> /dev/null
reads_back_analysis() {
  h5dump "$work/small/out/analysis.h5" > /dev/null 2>&1 &&
    python3 -c 'import json, sys; json.load(open(sys.argv[1]))' "$work/small/out/summary.json"
}
for kb in 40 88 136 184 232 256 400; do
  status=0
  run_small "$kb" "$analyze" all "$work/series" --no-plots --bootstrap 0 --out "$work/small/out" ||
    status=$?
  # a refused analysis may leave its (empty) output folder
  [ "$status" -eq 0 ] || rmdir "$work/small/out" 2> /dev/null || true
  after_small "$kb" "$status" "sandpile-analyze all" reads_back_analysis
done
[ "$n_refused" -gt 0 ] && [ "$n_ok" -ge 2 ] || fail "$n_refused refused, $n_ok whole: the sizes miss the window"
echo "full_disk_hdf5: $n_refused runs refused with a message naming the file, nothing left;" \
  "$n_ok whole (tmpfs: $can_mount)"
