#!/usr/bin/env bash
# install-test.sh prefix|deb BUILD_DIR PYTHON_DIR LAMMPS(0|1) PYTHON(0|1) [PATTERN...]
#   prefix: cmake --install BUILD_DIR into a temporary prefix (no bin/lmp in it), then
#           check-prefix.sh there.
#   deb:    cpack -G DEB of BUILD_DIR into a temporary directory; dpkg-deb -I's Depends must
#           name a package matching each PATTERN (e.g. libhdf5-*), its Maintainer a name and an
#           address, and every library the package's ELF files link must come from a package it
#           depends on (or from the package itself). Then the package is installed with dpkg
#           beside Debian's own lammps (which owns /usr/bin/lmp) into a scratch root
#           (install_beside_debian_lammps below), check-prefix.sh runs on <root>/usr, and the
#           package is purged: Debian's files must be what they were.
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

# dpkg -i of the package into a scratch root that holds Debian's lammps and liblammps0 (their
# .debs: SANDPILE_DEBIAN_LAMMPS_DEBS, else downloaded once with apt-get download into
# BUILD_DIR/debian-lammps). dpkg --root=R keeps its database in R/var/lib/dpkg and writes only
# under R: the host's /usr and dpkg database are not touched. That database starts as a copy of
# the host's status, so the package's Depends are checked against what this machine has
# installed; a file of the package that exists on the host and belongs to one of its packages
# is an error too (dpkg -S), the overwrite dpkg would refuse there. Debian's two packages are
# installed with --force-depends (their own
# dependencies, lammps-data, libkim-api2, libvoro++1, mpi-default-bin, are not what is tested:
# their files are); the project's package with no --force of any kind. Neither package has
# maintainer scripts, so dpkg runs nothing inside R.
install_beside_debian_lammps() {
  [ "$(id -u)" = 0 ] || {
    echo "SKIP: dpkg --root needs root (files owned by root in the scratch root)"
    exit 77
  }
  local debs=${SANDPILE_DEBIAN_LAMMPS_DEBS:-$build/debian-lammps}
  if ! ls "$debs"/lammps_*.deb "$debs"/liblammps0_*.deb >/dev/null 2>&1; then
    mkdir -p "$tmp/download"
    (cd "$tmp/download" && apt-get download lammps liblammps0) >"$tmp/download.log" 2>&1 ||
      fail "apt-get download lammps liblammps0 (Debian's lammps, to install beside): $(tail -5 "$tmp/download.log"); or set SANDPILE_DEBIAN_LAMMPS_DEBS to a directory holding their .debs"
    mkdir -p "$debs"
    mv "$tmp/download"/*.deb "$debs/"
  fi
  local droot=$tmp/root admin=$tmp/root/var/lib/dpkg
  mkdir -p "$admin/info" "$admin/updates"
  cp /var/lib/dpkg/status "$admin/status"
  droot=$(cd "$droot" && pwd -P)
  dpkg --root="$droot" --force-depends -i "$debs"/lammps_*.deb "$debs"/liblammps0_*.deb \
    >"$tmp/dpkg-lammps.log" 2>&1 || fail "dpkg -i of Debian's lammps: $(tail -5 "$tmp/dpkg-lammps.log")"
  [ -x "$droot/usr/bin/lmp" ] || fail "Debian's lammps installed no usr/bin/lmp"
  # Debian's regular files and their checksums, before
  (cd "$droot" && dpkg-query --root="$droot" -L lammps liblammps0 |
    while IFS= read -r f; do [ -f ".$f" ] && [ ! -L ".$f" ] && md5sum ".$f"; done) >"$tmp/debian.md5"
  [ "$(wc -l <"$tmp/debian.md5")" -ge 5 ] || fail "Debian's lammps left $(wc -l <"$tmp/debian.md5") files"
  echo "OK: Debian's lammps $(dpkg-query --root="$droot" -W -f='${Version}' lammps) in $droot ($(wc -l <"$tmp/debian.md5") files, usr/bin/lmp)"

  local path owner
  while IFS= read -r path; do
    [ -e "$path" ] || [ -L "$path" ] || continue
    [ -d "$path" ] && [ ! -L "$path" ] && continue
    owner=$(dpkg -S "$path" 2>/dev/null | sed -n '1s/: .*//p')
    [ -z "$owner" ] || fail "the package would overwrite $path, which is in the host's package $owner"
  done < <(awk '$1 !~ /^d/ {sub(/^\./, "", $6); print $6}' "$tmp/contents")
  dpkg --root="$droot" -i "$deb" >"$tmp/dpkg-install.log" 2>&1 ||
    fail "dpkg -i $(basename "$deb") beside Debian's lammps: $(grep -v '^(Reading database' "$tmp/dpkg-install.log" | tail -8)"
  [ "$(dpkg-query --root="$droot" -W -f='${Status}' sandpile-top)" = "install ok installed" ] ||
    fail "sandpile-top is not installed: $(dpkg-query --root="$droot" -W -f='${Status}' sandpile-top)"
  dpkg-query --root="$droot" -L sandpile-top >"$tmp/ours.list"
  [ "$(dpkg-query --root="$droot" -S /usr/bin/lmp | sed 's/:.*//')" = lammps ] ||
    fail "/usr/bin/lmp belongs to $(dpkg-query --root="$droot" -S /usr/bin/lmp), not to lammps"
  (cd "$droot" && md5sum --quiet -c "$tmp/debian.md5") || fail "installing sandpile-top changed Debian's files"
  dpkg --root="$droot" --verify lammps liblammps0 || fail "dpkg --verify lammps liblammps0 after the install"
  echo "OK: dpkg -i $(basename "$deb") beside Debian's lammps: $(grep -c . "$tmp/ours.list") paths, usr/bin/lmp still lammps's"
  if [ "$with_lammps" = 1 ]; then
    grep -qx /usr/bin/sandpile-lmp "$tmp/ours.list" || fail "the package has no /usr/bin/sandpile-lmp"
  fi
  bash "$here/check-prefix.sh" "$droot/usr" "$tmp/work" "$build" "$python_dir" "$with_lammps" "$with_python"

  dpkg --root="$droot" --purge sandpile-top >"$tmp/dpkg-purge.log" 2>&1 ||
    fail "dpkg --purge sandpile-top: $(tail -5 "$tmp/dpkg-purge.log")"
  local status
  status=$(dpkg-query --root="$droot" -W -f='${Status}' sandpile-top 2>/dev/null || true)
  case "$status" in
  '' | *' not-installed') ;;
  *) fail "sandpile-top is '$status' after the purge" ;;
  esac
  # what is left in the root (but dpkg's database) is Debian's lammps, to the directory
  dpkg-query --root="$droot" -L lammps liblammps0 | sort -u >"$tmp/debian.list"
  (cd "$droot" && find . -mindepth 1 -path ./var/lib/dpkg -prune -o -print | sed 's/^\.//') |
    sort >"$tmp/left.list"
  local left
  left=$(comm -23 "$tmp/left.list" "$tmp/debian.list" | grep -vx -e /var -e /var/lib || true)
  [ -z "$left" ] || fail "left in the root after the purge, not Debian's lammps: $(echo "$left" | head -5)"
  (cd "$droot" && md5sum --quiet -c "$tmp/debian.md5") || fail "purging sandpile-top changed Debian's files"
  dpkg --root="$droot" --verify lammps liblammps0 || fail "dpkg --verify lammps liblammps0 after the purge"
  [ -x "$droot/usr/bin/lmp" ] || fail "usr/bin/lmp is gone after the purge"
  echo "OK: dpkg --purge sandpile-top: none of its $(grep -c . "$tmp/ours.list") paths left, Debian's lammps files unchanged (md5sum, dpkg --verify)"
}

case "$mode" in
prefix)
  cmake --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" 2>&1 ||
    fail "cmake --install: $(tail -20 "$tmp/install.log")"
  echo "OK: cmake --install $build --prefix $tmp/prefix ($(grep -c 'Installing' "$tmp/install.log") files)"
  # the wrapper has a name of its own: bin/lmp is Debian's lammps package's /usr/bin/lmp
  [ ! -e "$tmp/prefix/bin/lmp" ] || fail "cmake --install put a bin/lmp into the prefix"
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
  maintainer=$(dpkg-deb -f "$deb" Maintainer)
  printf '%s\n' "$maintainer" | grep -Eq '^[^<>]*[^ <>] <[^<> @]+@[^<> @]+\.[^<> @]+>$' ||
    fail "Maintainer '$maintainer' is not 'Name <address>'"
  dpkg-deb -c "$deb" >"$tmp/contents"
  grep -q ' \./usr/share/doc/sandpile-top/copyright$' "$tmp/contents" ||
    fail "the package has no /usr/share/doc/sandpile-top/copyright"
  if grep -q ' \./usr/bin/lmp$' "$tmp/contents"; then
    fail "the package ships /usr/bin/lmp, which is Debian's lammps package's"
  fi
  dpkg-deb -x "$deb" "$tmp/unpacked"
  root=$(cd "$tmp/unpacked" && pwd -P)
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
  install_beside_debian_lammps
  ;;
*)
  fail "unknown mode $mode (prefix or deb)"
  ;;
esac
