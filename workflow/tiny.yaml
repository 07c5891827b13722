# A two-point smoke test of the workflow (tests/workflow): both engines, a few hundred
# time units each. Run it in a directory of its own, so that its outputs (relative paths
# below) and Snakemake's state stay out of the repository:
#   snakemake --cores 2 --configfile workflow/tiny.yaml --directory build/workflow-tiny \
#             --config build=$PWD/build
build: build
runs: runs
carry: carry
results: results
report: reproduction.md

transient: 50
segment_length: 150
checkpoint_interval: 100
rebuild_rule: global  # passed to the reference DEM (the test checks it arrives)
lammps_chunk: 200
lammps_ranks: 1

pile:
  dem: {T: 2, H: 20, seed: 11, duration: 300}
  lammps: {T: 2, H: 20, seed: 11, chunk: 100, balance: 0.9, grow_max: 300}

groups:
  - {name: dem, engine: dem, coulomb: truncate, diameters: continuous,
     T: [2], H: [20], seeds: [1], segments: 2}
  - {name: lammps, engine: lammps, coulomb: truncate, diameters: classes,
     T: [2], H: [20], seeds: [1], segments: 2}

figures:
  fig5: dem_truncate_continuous/T2_H20_s1_M2
  fig7: dem_truncate_continuous/T2_H20_s1_M2
