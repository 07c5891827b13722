#!/usr/bin/env bash
# check_own_liblammps.sh LMP LIBDIR: LMP must resolve liblammps.so.0 to LIBDIR (its
# RUNPATH), not to a system copy such as Debian's liblammps0 (same soname).
set -euo pipefail
lmp=$1
libdir=$(cd "$2" && pwd -P)
resolved=$(ldd "$lmp" | awk '$1 ~ /^liblammps\.so/ {print $3; exit}')
if [ -z "$resolved" ]; then
  echo "FAIL: $lmp does not link liblammps.so (ldd: $(ldd "$lmp" | tr '\n' ' '))"
  exit 1
fi
resolved_dir=$(cd "$(dirname "$resolved")" && pwd -P)
if [ "$resolved_dir" != "$libdir" ]; then
  echo "FAIL: $lmp loads $resolved, expected the one in $libdir"
  exit 1
fi
runpath=$(readelf -d "$lmp" | grep -E 'RUNPATH|RPATH' || true)
echo "OK: $lmp loads $resolved ($runpath)"
