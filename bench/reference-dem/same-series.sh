#!/usr/bin/env bash
# Whether two builds of the reference DEM write the same series: the same run from the same pile
# (feeding, removals, list rebuilds) with each executable, in each mode, and the sha256 of the
# data rows (the lines not starting with '#') of <prefix>.top.txt and <prefix>.energy.txt.
# For a change that must keep the order of floating-point operations (and so every bit).
#
#   bash bench/reference-dem/same-series.sh BEFORE_EXE AFTER_EXE
#   env: PILE (a pile checkpoint; default: grown here, ~1 min), DURATION (200),
#        MODES ("paper lammps")
# Exits 1 if a series differs.
set -euo pipefail
[ $# -eq 2 ] || { sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
before=$(realpath "$1") after=$(realpath "$2")
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
# shellcheck source=bench/lib/common.sh
source "$here/../lib/common.sh"
duration=${DURATION:-200}
modes=${MODES:-paper lammps}
bench_workdir same-series
cd "$work"
# shellcheck source=pile.sh
source "$here/pile.sh"
bench_pile "$after"
rows() { grep -v '^#' "$1" | sha256sum | cut -d' ' -f1; }
status=0
for mode in $modes; do
  for side in before after; do
    exe=$before
    [ "$side" = after ] && exe=$after
    "$exe" --mode "$mode" --initial "$pile" --duration "$duration" --T 2 --H 20 --seed 3 \
      --formats txt -o "$side-$mode" --quiet 2>"$side-$mode.log"
  done
  for series in top energy; do
    b=$(rows "before-$mode.$series.txt") a=$(rows "after-$mode.$series.txt")
    verdict=identical
    [ "$a" = "$b" ] || { verdict=DIFFERENT; status=1; }
    printf '%s mode, %s series (%d rows): %s  before %.16s  after %.16s\n' "$mode" "$series" \
      "$(grep -vc '^#' "after-$mode.$series.txt")" "$verdict" "$b" "$a"
  done
done
exit $status
