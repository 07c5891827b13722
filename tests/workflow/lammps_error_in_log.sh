#!/usr/bin/env bash
# The LAMMPS rules of the workflow (workflow/Snakefile, run through Snakemake on a copy of
# workflow/tiny.yaml) on broken inputs: the job fails and its log holds what LAMMPS said. Each
# case is an error that stops one rank (LAMMPS's Error::one, "ERROR on proc 0: ...", which ends
# in MPI_Abort), on 1 and on 2 ranks:
#   - chunk 0 from a truncated pile restart (lammps_chunk: read_restart's "Unexpected end of
#     file"; LAMMPS 4 Feb 2025 checks the file first, "Incomplete or corrupted LAMMPS restart
#     file", an error of every rank),
#   - chunk 0 whose series file cannot be opened (lammps_chunk: print's "Cannot open print
#     file"; the file's name is taken by a directory),
#   - a pile whose restart cannot be opened (lammps_pile: write_restart's "Cannot open restart
#     file").
# With the screen sent to the log file (-screen <log>), the log held nothing of it: rank 0's
# screen, a buffered file, is never flushed before MPI_Abort.
#   lammps_error_in_log.sh SNAKEMAKE REPO BUILD DIR
set -euo pipefail
snakemake=$1 repo=$2 build=$3 dir=$4
fail() { echo "lammps_error_in_log: $*" >&2; exit 1; }
rm -rf "$dir"
mkdir -p "$dir"
# the tiny config's LAMMPS point alone, with a pile grown for 1 time unit
config=$dir/config.yaml
sed -e '/^  - {name: dem,/,/^     T: \[2\]/d' -e '/^figures:/,$d' \
  -e 's/^  lammps: {T: 2, H: 20, seed: 11, chunk: 100, balance: 0.9, grow_max: 300}/  lammps: {T: 2, H: 20, seed: 11, chunk: 1, balance: 0.9, grow_max: 1}/' \
  "$repo/workflow/tiny.yaml" > "$config"
grep -q 'grow_max: 1}' "$config" || fail "workflow/tiny.yaml's LAMMPS pile line changed: $config"
! grep -q 'engine: dem' "$config" || fail "workflow/tiny.yaml's DEM group was not dropped: $config"
point=lammps_truncate_classes/T2_H20_s1_M2
# a real restart, cut short
(cd "$dir" && "$build/bin/lmp" -in "$repo/inputs/sandpile.in" -var start empty -var run 2 \
  -var floor 10 -var save 1 -var prefix "$dir/whole" -log none -screen none > /dev/null 2>&1) ||
  fail "could not write a restart to cut"
size=$(wc -c < "$dir/whole.end.restart")
[ "$size" -gt 1000 ] || fail "the restart to cut is $size bytes"
head -c $((size / 2)) "$dir/whole.end.restart" > "$dir/cut.restart"

cases=0
# run_case NAME RANKS TARGET MESSAGE LOG [SETUP...]: SETUP (a command) prepares the directory;
# MESSAGE is an extended regular expression (the words differ between LAMMPS versions)
run_case() {
  local name=$1 ranks=$2 target=$3 message=$4 log=$5
  shift 5
  local work=$dir/$name-np$ranks
  mkdir -p "$work"
  (cd "$work" && "$@")
  local status=0
  (cd "$repo" && "$snakemake" --cores 2 "$target" --configfile "$config" --directory "$work" \
    --config build="$build" lammps_ranks="$ranks") > "$work/snakemake.out" 2>&1 || status=$?
  [ "$status" -ne 0 ] || fail "$name, $ranks ranks: snakemake succeeded; $work/snakemake.out"
  [ -f "$work/$log" ] || fail "$name, $ranks ranks: no log $work/$log; $work/snakemake.out"
  grep -qE "$message" "$work/$log" || {
    echo "--- $work/$log:" >&2
    cat "$work/$log" >&2
    fail "$name, $ranks ranks: the log lacks LAMMPS's \"$message\""
  }
  cases=$((cases + 1))
}
cut_pile() {
  mkdir -p results/lammps_truncate_classes
  cp "$dir/cut.restart" results/lammps_truncate_classes/pile.restart
}
taken_series() {
  mkdir -p results/lammps_truncate_classes "runs/$point/chunk0.top.txt.tmp"
  cp "$dir/whole.end.restart" results/lammps_truncate_classes/pile.restart
}
# the pile's restart under either name the input may give it (the workflow's pile.restart.tmp,
# or the input's staged name for it)
taken_pile() {
  mkdir -p results/lammps_truncate_classes/pile.restart.tmp \
    results/lammps_truncate_classes/pile.restart.tmp.tmp
}
for ranks in 1 2; do
  run_case truncated "$ranks" "runs/$point/chunk0.top.txt" \
    "ERROR on proc 0: Unexpected end of file while reading file|ERROR: Incomplete or corrupted LAMMPS restart file" \
    "runs/$point/chunk0.log" cut_pile
  run_case print_file "$ranks" "runs/$point/chunk0.top.txt" \
    "ERROR( on proc 0)?: Cannot open print file" "runs/$point/chunk0.log" taken_series
  run_case pile_file "$ranks" "results/lammps_truncate_classes/pile.restart" \
    "ERROR( on proc 0)?: Cannot open restart file" "runs/lammps_truncate_classes/grow.log" taken_pile
done
echo "lammps_error_in_log: $cases cases, each job's log holds LAMMPS's ERROR line"
