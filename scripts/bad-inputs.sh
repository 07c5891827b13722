#!/usr/bin/env bash
# Tries bad inputs on every executable and command of the project, as a new user would get them
# wrong, and writes the table of what each one answers (docs/bad-inputs.md): the message and the
# exit status. Every case must end in a clean exit: no signal, no sanitizer report, no hang.
#
#   bash scripts/bad-inputs.sh [BUILD_DIR]            rewrite docs/bad-inputs.md (default ./build)
#   bash scripts/bad-inputs.sh --check [BUILD_DIR]    compare with docs/bad-inputs.md instead
#                                                     (the ctest docs.BadInputTableIsCurrent;
#                                                     exit 77, skipped, with another LAMMPS)
# A case whose program crashes, hangs (120 s) or prints a sanitizer report makes the script fail
# in both modes. Messages are shown as printed, with the scratch folder's path removed, the
# build and source folders written <build> and <repo>, and LAMMPS's "(file.cpp:line)" cut.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
check=0
if [ "${1:-}" = "--check" ]; then
  check=1
  shift
fi
build=$(cd "${1:-$repo/build}" && pwd)
dem=$build/bin/sandpile-dem
analyze=$build/bin/sandpile-analyze
lmp=$build/bin/lmp
for exe in "$dem" "$analyze" "$lmp"; do
  [ -x "$exe" ] || { echo "bad-inputs: $exe missing: build first" >&2; exit 1; }
done
# the lmp that bin/lmp runs, for the cases without the plugin made available
lmp_plain=$(sed -n 's/^exec "\(.*\)" "\$@"$/\1/p' "$lmp")
# LAMMPS's screen output line-buffered, as on a terminal: an error raised on one rank ends in
# MPI_Abort, which loses what a fully buffered (redirected) stdout still holds
lmp_tty=(stdbuf -oL "$lmp")
lammps_version=$("$lmp_plain" -h 2> /dev/null | grep -m1 -oE '[0-9]{1,2} [A-Z][a-z]{2} [0-9]{4}' || true)
table=$repo/docs/bad-inputs.md
if [ "$check" -eq 1 ] && ! grep -q "^LAMMPS version: $lammps_version " "$table"; then
  echo "bad-inputs: $table was made with $(grep -m1 '^LAMMPS version: ' "$table" || echo "no"), this" \
    "build runs LAMMPS $lammps_version, whose own messages differ: not compared (skipped)"
  exit 77
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/sandpile-bad-inputs.XXXXXX")
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# ---- files to get wrong ------------------------------------------------------------------------
cd "$work"
# pseudo-random bytes, the same on every run
awk 'BEGIN {srand(7); for (i = 0; i < 4096; i++) printf "%c", int(rand() * 255) + 1}' > random.bin
# a good run of the reference DEM (series, state, checkpoint, dump)
"$dem" --duration 20 -T 2 -H 5 --seed 3 -o good --checkpoint good.ckpt --checkpoint-interval 10 \
  --carry carried --save-state good-state.ckpt --write-final good-final.txt --dump good.dump \
  --dump-interval 5 --quiet 2> /dev/null
# a carried copy without its energy series
cp carried.ckpt half-carried.ckpt
cp carried.top.h5 half-carried.top.h5
head -c 100 good.ckpt > truncated.ckpt
# a long made-up run (x_top a slow sinusoid, K_l and K_r alternating), for analyses that get as
# far as writing their outputs
awk 'BEGIN {print "# T: 2\n# H: 20\n# time x_top y_top n_pile"
            for (i = 0; i < 2000; i++) printf "%d %.6f 10 500\n", i, 3 * sin(i / 40.0) + (i % 7) / 7.0}' \
  > long.top.txt
awk 'BEGIN {print "# T: 2\n# H: 20\n# time K_l K_r"
            for (i = 0; i < 20000; i++) printf "%.1f %.6f %.6f\n", i / 10.0, 1 + (int(i / 900) % 2), 1.5 + (i % 13) / 13.0}' \
  > long.energy.txt
printf 'dt = 0.001\nduration 10\n' > no-equals.cfg
printf 'dt = 0.001\ncolour = red\n' > unknown-key.cfg
printf 'duration = 10\ndt = abc\n' > bad-value.cfg
# series gone wrong, each from the good one
sed '0,/^[^#]/{/^[^#]/s/ [^ ]*$//}' good.top.txt > ragged.top.txt
sed '0,/^[^#]/{/^[^#]/s/^\([^ ]*\) [^ ]*/\1 nan/}' good.top.txt > nan.top.txt
sed '0,/^[^#]/{/^[^#]/s/^\([^ ]*\) [^ ]*/\1 1.5x/}' good.top.txt > garbage.top.txt
grep '^#' good.top.txt > header-only.top.txt
: > empty.top.txt
sed 's/x_top/x_pos/' good.top.txt > no-xtop.top.txt
sed 's/K_r/K_right/' good.energy.txt > no-kr.energy.txt
awk '/^#/ || n++ < 5' good.top.txt > short.top.txt
awk '/^#/ || n++ < 50' good.energy.txt > short.energy.txt
cp random.bin random.top.txt
cp random.bin random.h5
head -c 2000 good.top.h5 > truncated.top.h5
# dumps gone wrong
awk '/^ITEM: ATOMS/ {print; getline; print; exit} {print}' good.dump > cut.dump
sed 's/^ITEM: ATOMS id type x y vx vy omegaz radius mass$/ITEM: ATOMS id type x vx vy omegaz radius mass/' \
  good.dump > no-y.dump
awk '/^ITEM: ATOMS/ {a = 1; print; next} a == 1 {$3 = "nan"; a = 0} {print}' good.dump > nan.dump
head -c 3000 good.dump | gzip -c | head -c 1500 > truncated.dump.gz
cp random.bin random.dump
touch series-file
# files that do not say one thing (issue of outputs checked before they take their name)
printf 'dt = 0.001\nduration = 10\ndt = 0.002\n' > twice.cfg
head -c -6 good.energy.txt > cut.energy.txt
{ echo '# T: 5'; cat good.top.txt; } > twice-T.top.txt
awk '/^ITEM: ATOMS/ {a = 1; print; next} a == 1 {id = $1; a = 2; print; next}
     a == 2 {$1 = id; a = 0} {print}' good.dump > twice-id.dump
# another run (T = 3, seed 7), and a text series of it left beside the good run's HDF5 series
"$dem" --duration 20 -T 3 -H 5 --seed 7 -o other --quiet 2> /dev/null
cp good.top.h5 stale.top.h5
cp good.energy.h5 stale.energy.h5
cp other.top.txt stale.top.txt
cp other.energy.txt stale.energy.txt

# ---- running the cases -------------------------------------------------------------------------
rows=()
n_cases=0 n_rejected=0 n_accepted=0 n_crashed=0
crash_notes=()
# the message as printed, without machine-specific paths, and without the size of the whole file
# in HDF5's report of a truncated one (it depends on the run's recorded parameters, its commit)
clean() {
  sed -e "s#$work/##g" -e "s#$work#.#g" -e "s#$build#<build>#g" -e "s#$repo#<repo>#g" \
    -e 's/stored_eof = [0-9]*/stored_eof = <file size>/' \
    -e 's# ([^()]*\.\(cpp\|h\):[0-9]*)##g' -e 's/[[:space:]]*$//' -e 's/|/\\|/g'
}
# message OUTPUT STATUS: the line that says what is wrong (a warning, if the program ran)
message() {
  local m="" pattern
  if [ "$2" -eq 0 ]; then
    m=$(grep -a -m1 -E 'WARNING|warning' "$1" || true)
  else
    for pattern in '^ERROR' '[Ee]rror' 'invalid|cannot|must|not '; do
      [ -n "$m" ] || m=$(grep -a -m1 -E "$pattern" "$1" || true)
    done
    if [ -z "$m" ] && grep -q '^Usage:' "$1"; then m="(the usage text)"; fi
    [ -n "$m" ] || m=$(grep -a -m1 -v '^[[:space:]]*$' "$1" || true)
  fi
  printf '%s' "$m" | clean
}
# run_case GROUP WHAT COMMAND...: COMMAND runs in a fresh copy of the files, $repeat times
# (LAMMPS's cases: 3, each must answer the same, exit status and message; a case answered two
# ways is a failure of both modes)
repeat=1
n_unstable=0
unstable_notes=()
run_case() {
  local group=$1 what=$2 status=0 msg result shown try first_status first_msg
  shift 2
  for ((try = 1; try <= repeat; try++)); do
    status=0
    rm -rf case && mkdir case && cp ./*.* series-file case/
    (cd case && timeout 120 "$@" > ../out.txt 2>&1) || status=$?
    msg=$(message out.txt "$status")
    if [ "$try" -eq 1 ]; then
      first_status=$status first_msg=$msg
    elif [ "$status" != "$first_status" ] || [ "$msg" != "$first_msg" ]; then
      n_unstable=$((n_unstable + 1))
      unstable_notes+=("$group: $what: try 1: status $first_status, '$first_msg'; try $try: status $status, '$msg'")
      break
    fi
  done
  n_cases=$((n_cases + 1))
  if [ "$status" -ge 124 ] ||
      grep -aqE 'AddressSanitizer|LeakSanitizer|runtime error:|Segmentation fault|core dumped|terminate called' out.txt; then
    result="**crash** ($status)"
    n_crashed=$((n_crashed + 1))
    crash_notes+=("$group: $what: status $status: $(head -c 600 out.txt)")
  elif [ "$status" -eq 0 ]; then
    result="accepted"
    n_accepted=$((n_accepted + 1))
  else
    result="$status"
    n_rejected=$((n_rejected + 1))
  fi
  shown=${msg:-(nothing)}
  [[ "$shown" == *'`'* ]] || shown="\`$shown\`"
  rows+=("| $group | $what | $result | $shown |")
}
section() { rows+=("" "### $1" "" "| command | bad input | exit | message |" "| --- | --- | --- | --- |"); }

D() { run_case "sandpile-dem" "$@"; }
A() { local sub=$1; shift; run_case "sandpile-analyze $sub" "$@"; }

# ---- sandpile-dem ------------------------------------------------------------------------------
section "sandpile-dem"
D "unknown option \`--colour red\`" "$dem" --colour red
D "option without its value (\`--dt\` last)" "$dem" --dt
D "not a number (\`--dt abc\`)" "$dem" --dt abc
D "\`--dt 0\`" "$dem" --dt 0
D "\`--dt nan\`" "$dem" --dt nan
D "\`--dt inf\`" "$dem" --dt inf
D "time step too long for the contact (\`--dt 0.05\`)" "$dem" --dt 0.05
D "negative feed interval (\`-T -2\`)" "$dem" -T -2
D "negative drop height (\`-H -1\`)" "$dem" -H -1
D "negative friction (\`--mu -0.5\`)" "$dem" --mu -0.5
D "no normal spring (\`--k-n 0\`)" "$dem" --k-n 0
D "negative duration (\`--duration -5\`)" "$dem" --duration -5
D "no floor (\`--floor-discs 0\`)" "$dem" --floor-discs 0 --duration 1
D "no diameter classes (\`--classes 0\`)" "$dem" --classes 0
D "smallest diameter above the largest (\`--d-min 1.2\`)" "$dem" --d-min 1.2
D "unknown mode (\`--mode fast\`)" "$dem" --mode fast
D "unknown Coulomb rule (\`--coulomb stick\`)" "$dem" --coulomb stick
D "unknown rebuild rule (\`--rebuild-rule never\`)" "$dem" --rebuild-rule never
D "unknown disc order (\`--disc-order random\`)" "$dem" --disc-order random
D "unknown diameter distribution (\`--diameters gauss\`)" "$dem" --diameters gauss
D "unknown output format (\`--formats txt,xml\`)" "$dem" --formats txt,xml
D "empty output prefix (\`-o ''\`)" "$dem" -o ''
D "negative seed (\`--seed -1\`)" "$dem" --seed -1
D "fractional seed (\`--seed 1.5\`)" "$dem" --seed 1.5
D "top interval not a multiple of the energy interval (\`--top-interval 0.15\`)" "$dem" --top-interval 0.15
D "sampling interval not a whole number of steps (\`--energy-interval 0.00015\`)" "$dem" --energy-interval 0.00015
D "checkpoint interval without a checkpoint file" "$dem" --checkpoint-interval 10
D "dump interval without a dump file" "$dem" --dump-interval 10
D "missing config file" "$dem" --config missing.cfg
D "config line without \`=\`" "$dem" --config no-equals.cfg
D "config with an unknown key" "$dem" --config unknown-key.cfg
D "config value not a number" "$dem" --config bad-value.cfg
D "config with a key given twice" "$dem" --config twice.cfg
D "dump over the run's series (\`--dump run.top.txt\`)" "$dem" --duration 1 -o run --dump run.top.txt --dump-interval 1 --quiet
D "checkpoint over the run's series (\`--checkpoint run.energy.h5\`)" "$dem" --duration 1 -o run --checkpoint run.energy.h5 --checkpoint-interval 1 --quiet
D "saved pile over the run's series (\`--save-state run.top.txt\`)" "$dem" --duration 1 -o run --save-state run.top.txt --quiet
D "missing initial state (\`--initial missing.ckpt\`)" "$dem" --initial missing.ckpt
D "random bytes as initial state" "$dem" --initial random.bin
D "truncated checkpoint as initial state" "$dem" --initial truncated.ckpt
D "truncated checkpoint to resume (\`--restart\`)" "$dem" --restart truncated.ckpt
D "a text state file to resume (\`--restart\`)" "$dem" --restart good-final.txt
D "random bytes to resume (\`--restart\`)" "$dem" --restart random.bin
D "a saved pile to resume (\`--restart good-state.ckpt\`)" "$dem" --duration 20 -T 2 -H 5 --seed 3 -o good --restart good-state.ckpt --quiet
D "carried copy without its energy series (\`--restart half-carried.ckpt\`)" "$dem" --duration 20 -T 2 -H 5 --seed 3 -o good --restart half-carried.ckpt --quiet
D "carried copy without checkpoints (\`--carry c\` alone)" "$dem" --carry c
D "resume with other parameters (\`--restart\` with \`-T 3\`)" "$dem" --duration 20 -T 3 -H 5 --seed 3 -o good --restart good.ckpt --quiet
D "output in a missing folder (\`-o nodir/run\`)" "$dem" --duration 1 -o nodir/run --quiet
D "output where no file can be made (\`-o /proc/run\`)" "$dem" --duration 1 -o /proc/run --quiet
D "output prefix that is a file's folder (\`-o series-file/run\`)" "$dem" --duration 1 -o series-file/run --quiet
D "a folder as initial state (\`--initial .\`)" "$dem" --initial .
D "a folder to resume (\`--restart .\`)" "$dem" --restart .
D "a folder as output prefix (\`-o out/\`)" "$dem" --duration 1 -o out/ --quiet
D "a folder as saved pile (\`--save-state .\`)" "$dem" --duration 1 -o run --save-state . --quiet

# ---- sandpile-analyze --------------------------------------------------------------------------
section "sandpile-analyze"
A "" "no command" "$analyze"
A "" "unknown command (\`frobnicate\`)" "$analyze" frobnicate
A "help" "help of an unknown command" "$analyze" help frobnicate
A "all" "no PREFIX" "$analyze" all
A "all" "missing run (\`all nosuch\`)" "$analyze" all nosuch
A "all" "unknown option (\`--colour red\`)" "$analyze" all good --colour red
A "all" "option given twice" "$analyze" all good --segments 2 --segments 3
A "all" "\`--segments 0\`" "$analyze" all good --segments 0
A "all" "\`--segments abc\`" "$analyze" all good --segments abc
A "all" "negative \`--skip\`" "$analyze" all good --skip -5
A "all" "\`--T 0\`" "$analyze" all good --T 0
A "all" "top series whose row has a field too few" "$analyze" all --top ragged.top.txt --energy good.energy.txt --no-plots
A "all" "NaN in the top series" "$analyze" all --top nan.top.txt --energy good.energy.txt --no-plots
A "all" "a field that is not a number" "$analyze" all --top garbage.top.txt --energy good.energy.txt --no-plots
A "all" "header only, no rows" "$analyze" all --top header-only.top.txt --energy good.energy.txt --no-plots
A "all" "empty file" "$analyze" all --top empty.top.txt --energy good.energy.txt --no-plots
A "all" "random bytes as the top series" "$analyze" all --top random.top.txt --energy good.energy.txt --no-plots
A "all" "top series without \`x_top\`" "$analyze" all --top no-xtop.top.txt --energy good.energy.txt --no-plots
A "all" "energy series without \`K_r\`" "$analyze" all --top good.top.txt --energy no-kr.energy.txt --no-plots
A "all" "series too short for the spectrum (5 rows)" "$analyze" all --top short.top.txt --energy short.energy.txt --no-plots
A "all" "output folder where none can be made (\`--out /proc/out\`)" "$analyze" all long --no-plots --bootstrap 0 --out /proc/out
A "all" "energy series cut mid-row (no newline at its end)" "$analyze" all --top good.top.txt --energy cut.energy.txt --no-plots
A "all" "top series with two \`# T:\` lines" "$analyze" all --top twice-T.top.txt --energy good.energy.txt --no-plots
A "all" "top and energy series of two runs" "$analyze" all --top good.top.txt --energy other.energy.txt --no-plots
A "all" "a text series of another run beside the HDF5 series (\`all stale\`)" "$analyze" all stale --no-plots
A "all" "more x_top bins than samples (\`--x-bins 100000000\`)" "$analyze" all long --no-plots --bootstrap 0 --x-bins 100000000
A "all" "more waiting-time bins than values (\`--density-bins 100000000\`)" "$analyze" all long --no-plots --bootstrap 0 --density-bins 100000000
A "spectrum" "two files" "$analyze" spectrum good.top.txt good.energy.txt
A "spectrum" "column that is not there (\`--column x_pos\`)" "$analyze" spectrum good.top.txt --column x_pos --no-plots
A "spectrum" "random bytes as HDF5 (\`.h5\`)" "$analyze" spectrum random.h5 --no-plots
A "spectrum" "truncated HDF5 series" "$analyze" spectrum truncated.top.h5 --no-plots
A "spectrum" "\`--fmin\` above \`--fmax\`" "$analyze" spectrum good.top.txt --fmin 0.4 --fmax 0.1 --no-plots
A "spectrum" "\`--fmin 0\`" "$analyze" spectrum good.top.txt --fmin 0 --no-plots
A "spectrum" "\`--fmax -1\`" "$analyze" spectrum good.top.txt --fmax -1 --no-plots
A "switching" "missing energy file" "$analyze" switching nosuch.energy.txt
A "switching" "energy series without \`K_r\`" "$analyze" switching no-kr.energy.txt
A "switching" "negative \`--median-width\`" "$analyze" switching good.energy.txt --median-width -1
A "switching" "\`--density-bins 0\`" "$analyze" switching good.energy.txt --density-bins 0
A "recompute" "no dump" "$analyze" recompute --prefix out
A "recompute" "no \`--prefix\`" "$analyze" recompute good.dump
A "recompute" "missing dump" "$analyze" recompute nosuch.dump --prefix out
A "recompute" "dump cut inside a snapshot" "$analyze" recompute cut.dump --prefix out
A "recompute" "dump without the \`y\` column" "$analyze" recompute no-y.dump --prefix out
A "recompute" "NaN coordinate in a dump" "$analyze" recompute nan.dump --prefix out
A "recompute" "random bytes as a dump" "$analyze" recompute random.dump --prefix out
A "recompute" "truncated gzip dump" "$analyze" recompute truncated.dump.gz --prefix out
A "recompute" "\`--param\` without \`=\`" "$analyze" recompute good.dump --prefix out --param T
A "recompute" "\`--format csv\`" "$analyze" recompute good.dump --prefix out --format csv
A "recompute" "negative \`--strip-half-width\`" "$analyze" recompute good.dump --prefix out --strip-half-width -1
A "recompute" "\`--dt 0\`" "$analyze" recompute good.dump --prefix out --dt 0
A "recompute" "\`--prefix\` of the engine's series (\`--prefix good\`)" "$analyze" recompute good.dump --prefix good
A "recompute" "an atom id twice in a frame" "$analyze" recompute twice-id.dump --prefix out
A "sweep" "no \`--by\`" "$analyze" sweep good
A "sweep" "\`--by seed\`" "$analyze" sweep good --by seed
A "sweep" "missing run" "$analyze" sweep nosuch --by T --no-plots
A "sweep" "\`--T\` with \`--by T\`" "$analyze" sweep good --by T --T 2
A "snapshot" "no dump" "$analyze" snapshot
A "snapshot" "\`--step\` and \`--time\`" "$analyze" snapshot good.dump --step 0 --time 0
A "snapshot" "a step the dump does not have" "$analyze" snapshot good.dump --step 7
A "snapshot" "\`--colour red\`" "$analyze" snapshot good.dump --colour red
A "snapshot" "\`--size 10x10\`" "$analyze" snapshot good.dump --size 10x10
A "snapshot" "random bytes as a dump" "$analyze" snapshot random.dump
A "movie" "\`--every 0\`" "$analyze" movie good.dump --every 0
A "movie" "odd frame size (\`--size 801x600\`)" "$analyze" movie good.dump --size 801x600
A "movie" "\`--fps 0\`" "$analyze" movie good.dump --fps 0
A "movie" "missing energy series" "$analyze" movie good.dump --energy nosuch.energy.txt

# ---- the plugin's commands ---------------------------------------------------------------------
# A small valid system (the plugin tests' preamble), then the bad command, then "run 1".
preamble() {
  cat << 'EOF'
variable plugin_file getenv SANDPILE_PLUGIN
plugin load ${plugin_file}
units lj
dimension 2
atom_style sphere
atom_modify map array
comm_modify vel yes
boundary m m p
region box block -45 45 -3 30 -0.5 0.5
create_box 2 box
lattice custom 1.0 a1 1 0 0 a2 0 1 0 a3 0 0 1 basis 0.5 0.0 0.0
region floor_row block -40 40 -0.25 0.25 -0.5 0.5 units box
create_atoms 1 region floor_row
lattice none 1.0
set type 1 diameter 1.0
set type 1 mass 1.0
group floor type 1
group mobile empty
timestep 0.001
pair_style granular
pair_coeff * * hooke 5000.0 100.0 tangential linear_history 1000.0 0.0 0.5 damping mass_velocity limit_damping cutoff 1.0
neighbor 0.2 bin
fix integrate mobile nve/sphere disc
fix gravity mobile gravity 1.0 vector 0 -1 0
fix plane all enforce2d
EOF
}
L() { # L GROUP WHAT COMMANDS (after the preamble; "run 1" is appended)
  local group=$1 what=$2
  { preamble; printf '%b\nrun 1\n' "$3"; } > in.plugin
  cp in.plugin "in.$n_cases.plugin"
  repeat=3 run_case "$group" "$what" "${lmp_tty[@]}" -in "../in.$n_cases.plugin" -log none -echo none
}
F() { L "fix sandpile/feed" "$1" "compute top mobile sandpile/top\n$2"; }
C() { L "compute sandpile/top" "$1" "$2"; }
section "The plugin's commands (in a small valid system, then \`run 1\`)"
F "too few arguments" "fix feed mobile sandpile/feed 5 20"
F "negative feed interval" "fix feed mobile sandpile/feed -1 20 5 top top"
F "feed interval not a number" "fix feed mobile sandpile/feed five 20 5 top top"
F "feed interval not a whole number of steps" "fix feed mobile sandpile/feed 0.0105 20 5 top top"
F "zero drop height" "fix feed mobile sandpile/feed 5 0 5 top top"
F "zero seed" "fix feed mobile sandpile/feed 5 20 0 top top"
F "fractional seed" "fix feed mobile sandpile/feed 5 20 1.5 top top"
F "no \`top\` keyword" "fix feed mobile sandpile/feed 5 20 5"
F "\`top\` without its compute" "fix feed mobile sandpile/feed 5 20 5 top"
F "\`top\` names no compute" "fix feed mobile sandpile/feed 5 20 5 top nosuch"
F "\`top\` names a compute of another style" "compute ke mobile ke\nfix feed mobile sandpile/feed 5 20 5 top ke"
F "fix and compute on different groups" "compute top2 all sandpile/top\nfix feed mobile sandpile/feed 5 20 5 top top2"
F "unknown keyword" "fix feed mobile sandpile/feed 5 20 5 top top colour red"
F "\`diameter uniform\` with lo > hi" "fix feed mobile sandpile/feed 5 20 5 top top diameter uniform 1.0 0.8"
F "\`diameter classes 3\` with two diameters" "fix feed mobile sandpile/feed 5 20 5 top top diameter classes 3 0.8 0.9"
F "\`diameter classes 0\`" "fix feed mobile sandpile/feed 5 20 5 top top diameter classes 0"
F "negative class diameter" "fix feed mobile sandpile/feed 5 20 5 top top diameter classes 1 -0.9"
F "unknown diameter mode" "fix feed mobile sandpile/feed 5 20 5 top top diameter gauss 0.9 0.1"
F "fed type beyond the box's types" "fix feed mobile sandpile/feed 5 20 5 top top type 3"
F "negative density" "fix feed mobile sandpile/feed 5 20 5 top top density -1"
F "negative offset" "fix feed mobile sandpile/feed 5 20 5 top top offset -0.1"
F "\`drain\` with one value" "fix feed mobile sandpile/feed 5 20 5 top top drain -2"
F "\`drain\` every 0 steps" "fix feed mobile sandpile/feed 5 20 5 top top drain -2 0"
F "unknown \`overlap\` mode" "fix feed mobile sandpile/feed 5 20 5 top top overlap ignore"
F "pair cutoff shorter than the fed discs' contact" "pair_coeff * * hooke 5000.0 100.0 tangential linear_history 1000.0 0.0 0.5 damping mass_velocity limit_damping cutoff 0.9\nfix feed mobile sandpile/feed 5 20 5 top top"
F "no pair style" "pair_style none\nfix feed mobile sandpile/feed 5 20 5 top top"
C "unknown keyword" "compute top mobile sandpile/top width 2"
C "negative strip half-width" "compute top mobile sandpile/top strip -1"
C "\`strip\` without its value" "compute top mobile sandpile/top strip"
C "strip half-width not a number" "compute top mobile sandpile/top strip wide"
C "group that does not exist" "compute top nosuch sandpile/top"
{
  echo 'variable plugin_file getenv SANDPILE_PLUGIN'
  echo 'plugin load ${plugin_file}'
  printf 'units lj\ndimension 2\natom_style atomic\nregion box block -5 5 -5 5 -0.5 0.5\n'
  printf 'create_box 1 box\ncompute top all sandpile/top\n'
} > in.atomic
repeat=3 run_case "compute sandpile/top" "atom style without radii (\`atom_style atomic\`)" "${lmp_tty[@]}" -in ../in.atomic -log none -echo none
{
  echo 'variable plugin_file getenv SANDPILE_PLUGIN'
  echo 'plugin load ${plugin_file}'
  printf 'units lj\ndimension 3\natom_style sphere\nregion box block -5 5 -5 5 -5 5\n'
  printf 'create_box 1 box\ncompute top all sandpile/top\n'
} > in.3d
repeat=3 run_case "compute sandpile/top" "a 3d box (\`dimension 3\`)" "${lmp_tty[@]}" -in ../in.3d -log none -echo none

# ---- inputs/sandpile.in ------------------------------------------------------------------------
V() { # V WHAT -var ARGS...: with -var prefix run -var run 1 unless the case sets them
  local what=$1 defaults=()
  shift
  [[ " $* " == *" -var prefix "* ]] || defaults+=(-var prefix run)
  [[ " $* " == *" -var run "* ]] || defaults+=(-var run 1)
  repeat=3 run_case "inputs/sandpile.in" "$what" "${lmp_tty[@]}" -in "$repo/inputs/sandpile.in" -log none -echo none \
    "$@" "${defaults[@]}"
}
section "inputs/sandpile.in (\`bin/lmp -in inputs/sandpile.in -var ...\`)"
V "\`-var T 0\`" -var T 0
V "\`-var T -2\`" -var T -2
V "\`-var T two\`" -var T two
V "\`-var T 0.0005\` (not a whole number of steps)" -var T 0.0005
V "\`-var H -5\`" -var H -5
V "\`-var seed 0\`" -var seed 0
V "\`-var seed abc\`" -var seed abc
V "\`-var run -10\`" -var run -10
V "\`-var run abc\`" -var run abc
V "\`-var run 10x\`" -var run 10x
V "\`-var balance high\`" -var start grow -var balance high
V "\`-var transient -5\`" -var transient -5
V "\`-var prefix nodir/run\` (missing folder)" -var prefix nodir/run
V "\`-var start restart\`" -var start restart
V "\`-var start pile\` without the pile" -var start pile -var pile missing.restart
V "\`-var start pile\` with random bytes as the pile" -var start pile -var pile random.bin
V "\`-var start grow -var chunk 0\`" -var start grow -var chunk 0
V "\`-var start grow -var grow_max -1\`" -var start grow -var grow_max -1
V "\`-var thermo -1\`" -var thermo -1
V "\`-var dump -1\`" -var dump -1
V "\`-var walltime -5\`" -var walltime -5
V "\`-var dump_gz 2\`" -var dump 1 -var dump_gz 2
V "\`-var variant mixed\`" -var variant mixed
V "\`-var K 0\`" -var K 0
V "\`-var K 2.5\`" -var K 2.5
V "\`-var floor 41\` (odd)" -var floor 41
V "\`-var floor wide\`" -var floor wide
V "\`-var rebalance often\`" -var rebalance often
V "\`-var rebalance -1\`" -var rebalance -1
V "\`-var layout y\`" -var layout y
V "\`-var dlo 1.2\` (above \`dhi\`)" -var dlo 1.2
V "\`-var dlo 0\`" -var variant continuous -var dlo 0
V "\`-var offset -0.1\`" -var offset -0.1
V "\`-var dt 0.002\` (a constant of the input, not a variable)" -var dt 0.002
repeat=3 run_case "inputs/sandpile.in" "plain lmp, \`-var plugin\` a missing file" \
  env -u SANDPILE_PLUGIN -u LAMMPS_PLUGIN_PATH stdbuf -oL "$lmp_plain" -in "$repo/inputs/sandpile.in" \
  -log none -echo none -var plugin missing.so -var prefix run -var run 1

# ---- the table ---------------------------------------------------------------------------------
{
  echo "# Bad input: what each program answers"
  echo
  echo "Generated by \`scripts/bad-inputs.sh\` (do not edit; \`ctest -R BadInputTableIsCurrent\` checks"
  echo "that it is current). Each row is one bad input given to one program or command, the exit"
  echo "status it ends with and the message it prints (paths: \`<build>\`, \`<repo>\`; LAMMPS's source"
  echo "location cut; LAMMPS's screen output line-buffered, as on a terminal). *accepted*: the"
  echo "program runs. The notes on these cases, the fuzzing and the sanitizer runs beside this"
  echo "table: [hardening.md](hardening.md#bad-input)."
  echo
  echo "LAMMPS version: $lammps_version (LAMMPS's own messages, in the plugin's and the input's rows,"
  echo "are this version's; the ctest runs only with it)."
  echo
  echo "$n_cases bad inputs: $n_rejected rejected with a message, $n_accepted accepted, $n_crashed crashed."
  printf '%s\n' "${rows[@]}"
} > "$work/table.md"

status=0
if [ "$n_unstable" -gt 0 ]; then
  echo "bad-inputs: $n_unstable cases answered differently when run again:" >&2
  printf '  %s\n' "${unstable_notes[@]}" >&2
  status=1
fi
if [ "$n_crashed" -gt 0 ]; then
  echo "bad-inputs: $n_crashed cases crashed:" >&2
  printf '  %s\n' "${crash_notes[@]}" >&2
  status=1
fi
if [ "$check" -eq 1 ]; then
  if ! diff -u "$table" "$work/table.md"; then
    echo "bad-inputs: docs/bad-inputs.md is not what the programs answer now (diff above):" \
      "run bash scripts/bad-inputs.sh to regenerate it" >&2
    status=1
  fi
else
  cp "$work/table.md" "$table"
  echo "bad-inputs: $n_cases cases ($n_rejected rejected, $n_accepted accepted, $n_crashed crashed) -> $table"
fi
exit "$status"
