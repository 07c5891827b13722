# Sourced by the reference-DEM benchmarks: the pile they time, unless PILE names one.
#   bench_pile DEM_EXE   sets $pile: $PILE, or a pile grown here in the current folder
#                        (3000 time units, T = 2, H = 20, seed 7, LAMMPS-equivalent mode, ~1 min)
bench_pile() {
  pile=${PILE:-}
  if [ -z "$pile" ]; then
    echo "bench: growing a pile (3000 time units, T = 2, H = 20, LAMMPS-equivalent mode) ..."
    "$1" --mode lammps --duration 3000 --T 2 --H 20 --seed 7 --formats txt -o grow \
      --save-state pile.ckpt --quiet 2>grow.log
    pile=$PWD/pile.ckpt
  fi
}
