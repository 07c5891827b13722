#!/usr/bin/env bash
# install-test.sh prefix|deb BUILD_DIR PYTHON_DIR LAMMPS(0|1) PYTHON(0|1) [PATTERN...]
#   prefix: cmake --install BUILD_DIR into a temporary prefix, then check-prefix.sh there.
#   deb:    cpack -G DEB of BUILD_DIR into a temporary directory; dpkg-deb -I's Depends must
#           name a package matching each PATTERN (e.g. libhdf5-*), and every library the
#           package's ELF files link must come from a package it depends on (or from the
#           package itself); then check-prefix.sh on the tree dpkg-deb -x unpacks
#           (PREFIX = <tree>/usr).
# Everything goes into one new temporary directory (mktemp -d under $TMPDIR or /tmp), deleted at
# the end (kept with SANDPILE_KEEP_TMP=1); nothing else is written or deleted.
set -euo pipefail
mode=$1
build=$(cd "$2" && pwd -P)
python_dir=$3
with_lammps=$4
with_python=$5
shift 5
here=$(cd "$(dirname "$0")" && pwd -P)
# outside the build tree, so that nothing there can be found by being beside the prefix
tmp=$(mktemp -d "${TMPDIR:-/tmp}/sandpile-install-$mode.XXXXXX")
if [ "${SANDPILE_KEEP_TMP:-0}" != 1 ]; then
  trap 'rm -rf -- "$tmp"' EXIT
fi
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

case "$mode" in
prefix)
  cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 ||
    fail "cmake --install: $(tail -20 "$tmp/install.log")"
  echo "OK: cmake --install $build --prefix $tmp/prefix ($(grep -c 'Installing' "$tmp/install.log") files)"
  bash "$here/check-prefix.sh" "$tmp/prefix" "$tmp/work" "$build" "$python_dir" "$with_lammps" "$with_python"
  ;;
deb)
  version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$build/CPackConfig.cmake")
  (cd "$tmp" && cpack -G DEB -B "$tmp/pkg" --config "$build/CPackConfig.cmake") >"$tmp/cpack.log" 2>&1 ||
    fail "cpack -G DEB: $(tail -20 "$tmp/cpack.log")"
  deb="$tmp/pkg/sandpile-top_${version}_amd64.deb"
  [ -f "$deb" ] || fail "no $(basename "$deb"): $(ls "$tmp/pkg")"
  info=$(dpkg-deb -I "$deb")
  printf '%s\n' "$info"
  depends=$(dpkg-deb -f "$deb" Depends)
  [ "$(dpkg-deb -f "$deb" Package)" = sandpile-top ] || fail "Package is not sandpile-top"
  [ "$(dpkg-deb -f "$deb" Architecture)" = amd64 ] || fail "Architecture is not amd64"
  # the names of the Depends field, alternatives and versions dropped
  names=" $(printf '%s\n' "$depends" | tr ',|' '\n' | sed 's/(.*)//; s/ //g' | sort -u | tr '\n' ' ') "
  for want in "$@"; do
    # shellcheck disable=SC2254 # $want is a pattern
    case "$names" in
    *\ $want\ *) ;;
    *) fail "Depends lacks $want: $depends" ;;
    esac
  done
  dpkg-deb -x "$deb" "$tmp/root"
  root=$(cd "$tmp/root" && pwd -P)
  # every library an ELF file of the package links: from the package itself, or from a
  # package in Depends
  while IFS= read -r -d '' f; do
    [ "$(head -c 4 "$f" | tail -c 3)" = ELF ] || continue
    for lib in $(readelf -d "$f" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'); do
      [ -n "$(find "$root" -name "$lib" -print -quit)" ] && continue
      path=$(ldconfig -p | awk -v l="$lib" '$1 == l && /x86-64/ && !p {print $NF; p = 1}')
      [ -n "$path" ] || fail "$f links $lib, which ldconfig does not know"
      owner=$(dpkg -S "$(readlink -f "$path")" 2>/dev/null || dpkg -S "$path" 2>/dev/null ||
        dpkg -S "*/$lib" 2>/dev/null | grep -v i386 || true)
      owner=$(printf '%s\n' "$owner" | sed -n '1s/:.*//p')
      case "$names" in
      *" $owner "*) ;;
      *) fail "$(basename "$f") links $lib of package '$owner', which Depends does not list: $depends" ;;
      esac
    done
  done < <(find "$root" -type f -print0)
  echo "OK: every library the package's ELF files link comes from a package in Depends"
  bash "$here/check-prefix.sh" "$root/usr" "$tmp/work" "$build" "$python_dir" "$with_lammps" "$with_python"
  ;;
*)
  fail "unknown mode $mode (prefix or deb)"
  ;;
esac
