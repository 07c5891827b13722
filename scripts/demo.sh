#!/usr/bin/env bash
# The main job on a fresh machine: install what is missing, build everything
# (a plugin-capable LAMMPS included, cached in the build tree), run the default
# sandpile demo through `lmp -in inputs/sandpile.in` with the plugin loaded
# (with a dump of the discs every 5 time units), analyse it, draw its last
# snapshot and make a short movie of it, and print where the outputs are.
#   SANDPILE_BUILD_DIR   build tree (default: ./build)
#   SANDPILE_DEMO_DIR    output folder (default: ./out/demo)
#   SANDPILE_CMAKE_ARGS  extra arguments for the cmake configure step
#   DEMO_T, DEMO_H, DEMO_RUN, DEMO_SEED   feed interval, drop height, recorded
#                        time units and seed of the demo (default 2, 20, 1500, 12345)
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${SANDPILE_BUILD_DIR:-$repo/build}
out=${SANDPILE_DEMO_DIR:-$repo/out/demo}
T=${DEMO_T:-2}
H=${DEMO_H:-20}
run=${DEMO_RUN:-1500}
seed=${DEMO_SEED:-12345}

bash "$repo/scripts/install-deps.sh"
# shellcheck disable=SC2086
cmake -S "$repo" -B "$build" -DCMAKE_BUILD_TYPE=Release ${SANDPILE_CMAKE_ARGS:-}
cmake --build "$build" -j"$(nproc)"

mkdir -p "$out"
echo "demo: LAMMPS run, T = $T, H = $H, $run time units on the empty floor (log: $out/log.lammps)"
(cd "$repo" && "$build/bin/lmp" -in inputs/sandpile.in -log "$out/log.lammps" \
  -var T "$T" -var H "$H" -var run "$run" -var seed "$seed" -var start empty \
  -var dump 5 -var prefix "$out/sandpile") || {
  echo "demo: the LAMMPS run failed; the end of $out/log.lammps:" >&2
  tail -n 20 "$out/log.lammps" >&2
  exit 1
}
tail -n 3 "$out/log.lammps"

echo "demo: analysis"
"$build/bin/sandpile-analyze" all "$out/sandpile" --out "$out/analysis"

echo "demo: the pile at the end of the run, and a movie of the run"
"$build/bin/sandpile-analyze" snapshot "$out/sandpile.dump" --out "$out/pile.png"
movie="  (no movie: ffmpeg is not installed; scripts/install-deps.sh installs it)"
if command -v "${SANDPILE_FFMPEG:-ffmpeg}" > /dev/null; then
  "$build/bin/sandpile-analyze" movie "$out/sandpile.dump" --every 2 --fps 25 \
    --energy "$out/sandpile.energy.txt" --out "$out/pile.mp4"
  movie="  pile.mp4                                every 2nd snapshot, x_top(t) and filtered K(t) below"
fi

cat <<MSG

demo: done. Outputs in $out:
  sandpile.top.txt, sandpile.energy.txt   time series (x_top, y_top, n_pile; K_l, K_r)
  sandpile.dump                           the discs every 5 time units (LAMMPS dump custom)
  pile.png                                the last snapshot: pile, discs in flight, top
$movie
  log.lammps                              the LAMMPS log
  analysis/summary.json                   alpha, D, f_c, ... (keys: docs/analysis.md)
  analysis/analysis.h5                    every array, parameters as attributes
  analysis/*.png                          spectra, time series, p(tau'), P(K=-1|x_top)
MSG
