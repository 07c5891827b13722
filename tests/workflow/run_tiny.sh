#!/usr/bin/env bash
# Runs the two-point workflow (workflow/tiny.yaml: one reference-DEM point, one LAMMPS point)
# from scratch in DIR; the tests in test_workflow.cpp then check what it wrote.
#   run_tiny.sh SNAKEMAKE REPO BUILD DIR
set -euo pipefail
snakemake=$1 repo=$2 build=$3 dir=$4
rm -rf "$dir"
mkdir -p "$dir"
cd "$repo"
"$snakemake" --cores 2 --configfile workflow/tiny.yaml --directory "$dir" \
  --config build="$build" >"$dir/snakemake.out" 2>&1 || {
  tail -n 40 "$dir/snakemake.out" >&2
  echo "run_tiny: snakemake failed; the log is $dir/snakemake.out" >&2
  exit 1
}
echo "run_tiny: workflow finished in $dir"
