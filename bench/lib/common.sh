# shellcheck shell=bash
# Sourced by the benchmarks (bench/*/*.sh) and scripts/soak.sh: what each of them starts with.
#   repo                      the checkout (this file's ../..), an absolute path
#   bench_build [DIR]         build=DIR (default $repo/build) as an absolute path
#   bench_lmp NAME            lmp=$build/bin/lmp; "NAME: ... not found: build first" and exit 1
#                             when it is not there
#   bench_workdir NAME        work=a new folder $TMPDIR/sandpile-NAME.XXXXXX (TMPDIR: /tmp),
#                             removed at exit
#   bench_mpi_as_root         lets Open MPI's mpirun run as root (a container)
#   median                    the median of the numbers on stdin, one a line
#   median_of NUMBER...       the median of the arguments
#   steps_per_second LOG      LAMMPS's steps per second of wall clock in LOG ("Loop time of X on
#                             P procs for N steps")
#   steps_per_cpu_second LOG  its steps per CPU second: the loop time x its "P% CPU use"
#                             (robust to a shared machine)
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

bench_build() { build=$(cd "${1:-$repo/build}" && pwd); }

bench_lmp() {
  lmp=$build/bin/lmp
  [ -x "$lmp" ] || { echo "$1: $lmp not found: build first (cmake --build $build)" >&2; exit 1; }
}

bench_workdir() {
  work=$(mktemp -d "${TMPDIR:-/tmp}/sandpile-$1.XXXXXX")
  trap 'rm -rf "$work"' EXIT
}

bench_mpi_as_root() { export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; }

median() { sort -g | awk '{a[NR]=$1} END {if (NR % 2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }
median_of() { printf '%s\n' "$@" | median; }

steps_per_second() {
  awk '/^Loop time of/ {t=$4; n=$9} END {if (t > 0) printf "%.1f\n", n / t}' "$1"
}
steps_per_cpu_second() {
  awk '/^Loop time of/ {t=$4; n=$9} /% CPU use/ {c=$1; sub("%", "", c)} END {if (t > 0 && c > 0) printf "%.1f\n", n / (t * c / 100)}' "$1"
}
