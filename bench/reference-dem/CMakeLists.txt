# bench/reference-dem/bench.sh runs the reference DEM against stock LAMMPS on the same pile;
# it needs only the built executables (nothing to compile here).
