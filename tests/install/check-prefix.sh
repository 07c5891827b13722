#!/usr/bin/env bash
# check-prefix.sh PREFIX WORK BUILD_DIR PYTHON_DIR LAMMPS(0|1) PYTHON(0|1): the installed tree
# PREFIX works on its own. Everything runs with a bare environment (PATH = PREFIX/bin and the
# system's directories, nothing of BUILD_DIR or the source tree) and writes only under WORK:
#   - no installed ELF file has a run path into BUILD_DIR (or the source tree);
#   - a short DEM run of PREFIX/bin/sandpile-dem writes its series;
#   - PREFIX/bin/sandpile-analyze all analyses it (summary.json with a finite alpha);
#   - python3 with only PREFIX/PYTHON_DIR on its path imports sandpile from there and its
#     analyze() gives summary.json's alpha;
#   - PREFIX/bin/sandpile-lmp runs PREFIX/share/sandpile/inputs/sandpile.in, the plugin found
#     through SANDPILE_PLUGIN / LAMMPS_PLUGIN_PATH in PREFIX (LAMMPS=1);
#   - tests/install/consumer, a project of C++ alone (no C compiler enabled) configured with only
#     PREFIX on CMAKE_PREFIX_PATH, find_package(sandpile), links sandpile::sandpile and reads the
#     DEM's HDF5 series.
set -euo pipefail
prefix=$(cd "$1" && pwd -P)
work=$2
build=$(cd "$3" && pwd -P)
python_dir=$4
with_lammps=$5
with_python=$6
source_dir=$(cd "$(dirname "$0")/../.." && pwd -P)
mkdir -p "$work"
work=$(cd "$work" && pwd -P)

fail() {
  echo "FAIL: $*" >&2
  exit 1
}
# A bare environment: the prefix's programs, the system's, nothing else.
run() {
  env -i PATH="$prefix/bin:/usr/bin:/bin" HOME="$work" LC_ALL=C.UTF-8 \
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "$@"
}
cd "$work"

# --- what is there, and no run path into the build ------------------------------------------
for f in bin/sandpile-dem bin/sandpile-analyze share/sandpile/inputs/sandpile.in \
  share/sandpile/inputs/ensemble.in include/sandpile/series.hpp include/sandpile/pile.hpp \
  share/doc/sandpile-top/copyright; do
  [ -f "$prefix/$f" ] || fail "$prefix/$f is not installed"
done
ls "$prefix"/lib*/cmake/sandpile/sandpileConfig.cmake >/dev/null 2>&1 ||
  ls "$prefix"/lib/*/cmake/sandpile/sandpileConfig.cmake >/dev/null 2>&1 ||
  fail "no lib/cmake/sandpile/sandpileConfig.cmake under $prefix"
elves=0
while IFS= read -r -d '' f; do
  [ "$(head -c 4 "$f" | tail -c 3)" = ELF ] || continue
  elves=$((elves + 1))
  dyn=$(readelf -d "$f" 2>/dev/null || true)
  paths=$(printf '%s\n' "$dyn" | sed -n 's/.*(R\(UN\)\?PATH).*\[\(.*\)\]/\2/p')
  # a run path may name the file's own place ($ORIGIN...) and the system's directories, no
  # build tree (this one's, or the one of an own LAMMPS the build used)
  IFS=: read -r -a entries <<<"$paths"
  for entry in "${entries[@]}"; do
    # shellcheck disable=SC2016 # a literal $ORIGIN
    case "$entry" in
    '' | '$ORIGIN' | '$ORIGIN/'* | /usr/lib/* | /lib/*) ;;
    *) fail "$f has the run path $paths ($entry is neither \$ORIGIN nor a system directory)" ;;
    esac
  done
  case ":$paths:" in
  *"$build"* | *"$source_dir"*) fail "$f has a run path into the build or source tree: $paths" ;;
  esac
done < <(find "$prefix" -type f -print0)
[ "$elves" -ge 2 ] || fail "only $elves ELF files under $prefix"
echo "OK: $elves ELF files, no run path into a build tree"

# --- a short DEM run and its analysis --------------------------------------------------------
run sandpile-dem -T 2 -H 20 --duration 300 --seed 3 -o "$work/dem" >dem.log 2>&1 ||
  fail "sandpile-dem: $(tail -5 dem.log)"
[ "$(run sh -c 'command -v sandpile-dem')" = "$prefix/bin/sandpile-dem" ] || fail "sandpile-dem is not the prefix's"
rows=$(grep -vc '^#' dem.top.txt)
[ "$rows" -ge 290 ] || fail "dem.top.txt has $rows rows, expected about 300"
grep -q '^# engine: ' dem.top.txt || fail "dem.top.txt has no engine parameter"
[ -f dem.top.h5 ] || fail "sandpile-dem wrote no dem.top.h5"
run sandpile-analyze all "$work/dem" --bootstrap 20 --out "$work/ana" >ana.log 2>&1 ||
  fail "sandpile-analyze all: $(tail -5 ana.log)"
alpha=$(run python3 -c "import json, math; a = json.load(open('ana/summary.json'))['spectrum']['x_top']['alpha']; assert math.isfinite(a); print(repr(a))") ||
  fail "ana/summary.json has no finite spectrum.x_top.alpha"
if [ ! -f ana/analysis.h5 ] || [ ! -f ana/spectrum_x_top.png ]; then
  fail "sandpile-analyze all wrote no analysis.h5 or spectrum_x_top.png"
fi
echo "OK: DEM run of $rows rows, sandpile-analyze all: alpha = $alpha"

# --- the Python module from the prefix alone -------------------------------------------------
if [ "$with_python" = 1 ]; then
  site="$prefix/$python_dir"
  [ -f "$site/sandpile/__init__.py" ] || fail "no Python package in $site/sandpile"
  out=$(run PYTHONPATH="$site" PYTHONDONTWRITEBYTECODE=1 python3 -s -c "
import json, sys, sandpile
assert not any(p.startswith('$build') or p.startswith('$source_dir') for p in sys.path), sys.path
s = sandpile.analyze('$work/dem', bootstrap=20)
print(sandpile.__file__)
print(repr(s['spectrum']['x_top']['alpha']))") || fail "import sandpile from $site: $out"
  file=$(printf '%s\n' "$out" | sed -n 1p)
  py_alpha=$(printf '%s\n' "$out" | sed -n 2p)
  [ "$file" = "$site/sandpile/__init__.py" ] || fail "sandpile imported from $file, not from $site"
  [ "$py_alpha" = "$alpha" ] || fail "sandpile.analyze alpha $py_alpha != sandpile-analyze's $alpha"
  echo "OK: import sandpile from $site, analyze() alpha = $py_alpha"
fi

# --- lmp with the plugin, from the prefix ----------------------------------------------------
if [ "$with_lammps" = 1 ]; then
  [ -x "$prefix/bin/sandpile-lmp" ] || fail "no $prefix/bin/sandpile-lmp"
  [ -f "$prefix/lib/lammps-plugins/sandpileplugin.so" ] || fail "no lib/lammps-plugins/sandpileplugin.so"
  if [ -x "$prefix/lib/sandpile/lammps/lmp" ]; then
    lib=$(run ldd "$prefix/lib/sandpile/lammps/lmp" | awk '$1 ~ /^liblammps\.so/ && !p {print $3; p = 1}')
    case "$lib" in
    "$prefix"/lib/sandpile/lammps/*) ;;
    *) fail "the installed lmp loads liblammps from '$lib', not from the prefix" ;;
    esac
  fi
  # shellcheck disable=SC2016 # LAMMPS's ${p}, not the shell's
  printf '%s\n' 'variable p getenv SANDPILE_PLUGIN' 'variable q getenv LAMMPS_PLUGIN_PATH' \
    'print "plugin=${p}"' 'print "path=${q}"' >env.in
  run sandpile-lmp -in env.in -log none -screen env.txt >/dev/null 2>&1 ||
    fail "sandpile-lmp -in env.in: $(cat env.txt)"
  grep -qx "plugin=$prefix/lib/lammps-plugins/sandpileplugin.so" env.txt ||
    fail "sandpile-lmp's SANDPILE_PLUGIN is not the prefix's: $(grep plugin= env.txt)"
  grep -qx "path=$prefix/lib/lammps-plugins" env.txt ||
    fail "sandpile-lmp's LAMMPS_PLUGIN_PATH is not the prefix's: $(grep path= env.txt)"
  run sandpile-lmp -in "$prefix/share/sandpile/inputs/sandpile.in" -log lmp.log -var T 2 -var H 20 \
    -var run 30 -var thermo 10 -var prefix "$work/lmp" >lmp.screen 2>&1 ||
    fail "sandpile-lmp -in share/sandpile/inputs/sandpile.in: $(tail -5 lmp.screen)"
  lrows=$(grep -vc '^#' lmp.top.txt)
  [ "$lrows" -ge 30 ] || fail "lmp.top.txt has $lrows rows, expected 31"
  grep -q '^# engine: lammps+sandpile-plugin' lmp.top.txt || fail "lmp.top.txt: no lammps engine line"
  grep -q '^# engine_commit: [0-9a-f]' lmp.top.txt || fail "lmp.top.txt: no engine_commit"
  echo "OK: sandpile-lmp ran share/sandpile/inputs/sandpile.in with the prefix's plugin ($lrows rows)"
fi

# --- a project of its own: find_package(sandpile) --------------------------------------------
run cmake -S "$source_dir/tests/install/consumer" -B "$work/consumer" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF >consumer.log 2>&1 ||
  fail "consumer configure: $(tail -20 consumer.log)"
grep -q "sandpile_DIR:PATH=$prefix/" consumer/CMakeCache.txt ||
  fail "find_package(sandpile) did not find the prefix's: $(grep sandpile_DIR consumer/CMakeCache.txt)"
if grep -q '^CMAKE_C_COMPILER:' consumer/CMakeCache.txt; then
  fail "the consumer, a project of C++ alone, has a C compiler configured: $(grep '^CMAKE_C_COMPILER:' consumer/CMakeCache.txt)"
fi
run cmake --build "$work/consumer" -j1 >>consumer.log 2>&1 || fail "consumer build: $(tail -20 consumer.log)"
out=$(run "$work/consumer/series-rows" "$work/dem.top.h5") || fail "series-rows: $out"
last=$(grep -v '^#' dem.top.txt | tail -1 | awk '{print $4}')
expected=$(printf 'rows %s\nlast_n_pile %s\ntwo_disc_pile 2' "$rows" "$last")
[ "$out" = "$expected" ] || fail "series-rows dem.top.h5 printed '$out', expected '$expected'"
echo "OK: consumer find_package(sandpile): $(echo "$out" | tr '\n' ' ')"
