#!/usr/bin/env bash
# Fetch Debian's source package of LAMMPS with apt-get, without touching the
# system's apt state.
#
#   lammps-debian-source.sh DEST [SPEC] [SUITE]
#
#   DEST   directory to fill; the unpacked tree ends up in DEST/lammps
#          (DEST/lammps/src/version.h exists when this script succeeds)
#   SPEC   package spec for apt-get source (default: lammps, i.e. the version of
#          the running Debian release; e.g. lammps=20250204+dfsg.1-2)
#   SUITE  Debian codename to fetch from instead of the running one (e.g. trixie)
#
# A private deb-src list is derived at run time from the system's own apt
# configuration (/etc/apt/sources.list.d/*.sources and the one-line
# sources.list files, "deb" -> "deb-src"), with private lists and cache
# directories. No mirror is named here.
set -euo pipefail

dest=${1:?usage: lammps-debian-source.sh DEST [SPEC] [SUITE]}
spec=${2:-lammps}
suite=${3:-}

mkdir -p "$dest"
dest=$(cd "$dest" && pwd)
apt_dir=$dest/apt
rm -rf "$apt_dir" "$dest/download"
mkdir -p "$apt_dir/etc/sources.list.d" "$apt_dir/lists/partial" \
  "$apt_dir/cache/archives/partial" "$dest/download"

codename=
if [ -r /etc/os-release ]; then
  codename=$(. /etc/os-release && echo "${VERSION_CODENAME:-}")
fi
rename_suite() {
  # bookworm, bookworm-updates, bookworm-security -> $suite, $suite-updates, ...
  if [ -n "$suite" ] && [ -n "$codename" ]; then
    sed -E "s/(^|[[:space:]/])${codename}([-[:space:]]|\$)/\\1${suite}\\2/g"
  else
    cat
  fi
}

: >"$apt_dir/etc/sources.list"
found=0
for f in /etc/apt/sources.list.d/*.sources; do
  [ -e "$f" ] || continue
  sed -E '/^[[:space:]]*Types:/ s/.*/Types: deb-src/' "$f" |
    sed -E '/^[[:space:]]*Suites:/ { s/^[[:space:]]*Suites://; '"$( [ -n "$suite" ] && [ -n "$codename" ] && echo "s/(^|[[:space:]])${codename}/\\1${suite}/g;" )"' s/^/Suites:/ }' \
      >"$apt_dir/etc/sources.list.d/$(basename "$f")"
  found=1
done
for f in /etc/apt/sources.list /etc/apt/sources.list.d/*.list; do
  [ -e "$f" ] || continue
  sed -nE 's/^[[:space:]]*deb([[:space:]])/deb-src\1/p' "$f" | rename_suite >>"$apt_dir/etc/sources.list"
  [ -s "$apt_dir/etc/sources.list" ] && found=1
done
if [ "$found" -eq 0 ]; then
  echo "lammps-debian-source: no apt source found in /etc/apt (sources.list, sources.list.d/*.sources)" >&2
  exit 1
fi

apt_opts=(
  -o "Dir::Etc::SourceList=$apt_dir/etc/sources.list"
  -o "Dir::Etc::SourceParts=$apt_dir/etc/sources.list.d"
  -o "Dir::State::Lists=$apt_dir/lists"
  -o "Dir::Cache=$apt_dir/cache"
  -o "APT::Sandbox::User=root"
)

command -v dpkg-source >/dev/null || {
  echo "lammps-debian-source: dpkg-source not found (install dpkg-dev: scripts/install-deps.sh)" >&2
  exit 1
}

echo "lammps-debian-source: updating a private deb-src index in $apt_dir"
apt-get -q "${apt_opts[@]}" update >"$apt_dir/update.log" 2>&1 || {
  cat "$apt_dir/update.log" >&2
  echo "lammps-debian-source: apt-get update of the private deb-src list failed" >&2
  exit 1
}

cd "$dest/download"
echo "lammps-debian-source: apt-get source $spec"
if [ -z "$suite" ]; then
  # The whole source package: upstream tarball plus Debian's patches applied.
  apt-get -q "${apt_opts[@]}" source "$spec" >"$apt_dir/source.log" 2>&1 || {
    cat "$apt_dir/source.log" >&2
    echo "lammps-debian-source: apt-get source $spec failed" >&2
    exit 1
  }
else
  # Another release: download only (its .dsc may be gone while the upstream
  # tarball is still there) and unpack the upstream tarball.
  apt-get -q "${apt_opts[@]}" source --download-only "$spec" >"$apt_dir/source.log" 2>&1 || true
  orig=$(ls ./*.orig.tar.* 2>/dev/null | head -n 1 || true)
  if [ -z "$orig" ]; then
    cat "$apt_dir/source.log" >&2
    echo "lammps-debian-source: no upstream tarball of $spec downloaded" >&2
    exit 1
  fi
  tar -xf "$orig"
fi

tree=
for d in ./*/; do
  if [ -f "$d/src/version.h" ] && [ -f "$d/cmake/CMakeLists.txt" ]; then tree=$d; break; fi
done
if [ -z "$tree" ]; then
  echo "lammps-debian-source: no LAMMPS source tree (src/version.h, cmake/) in $dest/download" >&2
  exit 1
fi
rm -rf "$dest/lammps"
mv "$tree" "$dest/lammps"
rm -rf "$dest/download" "$apt_dir/lists" "$apt_dir/cache"
echo "lammps-debian-source: LAMMPS source in $dest/lammps ($(grep -h '#define LAMMPS_VERSION ' "$dest/lammps/src/version.h"))"
