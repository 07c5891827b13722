# The campaign that reproduces Urabe 2005 (issue: reproduce the paper figure by figure).
#   snakemake --cores 2 --configfile workflow/paper.yaml            (one machine)
#   snakemake --profile workflow/profiles/slurm --configfile workflow/paper.yaml   (SLURM)
# Every run is a point (engine, coulomb, diameters, T, H, seed, segments); the groups below
# are expanded to points and duplicates merged. Raw series go under `runs`, per-run
# summaries, plots and figure data under `results` (committed), the report to `report`.

build: build            # build tree holding bin/sandpile-dem, bin/sandpile-analyze, bin/lmp
runs: runs              # raw series, checkpoints, analysis.h5 (large; not committed)
carry: carry            # compact copies of unfinished DEM runs, to resume them elsewhere (commit them)
results: results        # summary.json, plots, figure data, tables (small; committed)
report: docs/reproduction.md

# The paper's protocol (SPEC section 3): transient, then M segments of T_s time units.
transient: 2000
segment_length: 10000
checkpoint_interval: 5000    # reference DEM: time units between checkpoints
rebuild_rule: global         # reference DEM: the list rule all runs here were made with (reruns reproduce them)
lammps_chunk: 5000           # LAMMPS: time units per restartable chunk of a run
lammps_ranks: 2              # MPI ranks of one LAMMPS run (docs/reproduction.md: faster than 1)

# Initial piles, one per (engine, coulomb, diameters): grown on the empty floor.
pile:
  dem: {T: 2, H: 20, seed: 11, duration: 5000}
  lammps: {T: 2, H: 20, seed: 11, chunk: 500, balance: 0.9, grow_max: 20000}

# What each point's archive keeps of its energy series (docs/archive.md): `archive_energies:
# false` keeps K(t) alone (time, K), a twentieth of K_l and K_r or less, and what every claim but
# the energies' own reads (switching, alpha_K, P(K = -1 | x_top)); K_l and K_r are kept where
# the report uses them: T = 2, H = 20 (Fig. 5, the Lorentzian claim, both seeds) and the LAMMPS
# T = 2 point. A point of several groups keeps the energies if any of them does. A point that
# is also in another config (beyond.yaml) must have the same choice there.
groups:
  # the points whose K_l and K_r the report reads
  - {name: energies, engine: dem, coulomb: truncate, diameters: continuous,
     T: [2], H: [20], seeds: [1, 2], segments: 10}
  # Fig. 4(b): alpha against T at H = 20 (reference DEM, paper mode)
  - {name: alpha_T, engine: dem, coulomb: truncate, diameters: continuous,
     T: [2, 3, 5, 10, 20, 40, 60, 80], H: [20], seeds: [1], segments: 10,
     archive_energies: false}
  # Fig. 4(a): alpha against H at T = 2; H = 40 is also Fig. 7 (waiting times)
  - {name: alpha_H, engine: dem, coulomb: truncate, diameters: continuous,
     T: [2], H: [20, 40, 60, 80, 110], seeds: [1], segments: 10, archive_energies: false}
  # Figs. 2-3: T = 2 and T = 80 at H = 110
  - {name: fig2, engine: dem, coulomb: truncate, diameters: continuous,
     T: [2, 80], H: [110], seeds: [1], segments: 10, archive_energies: false}
  # run-to-run spread of alpha
  - {name: seeds, engine: dem, coulomb: truncate, diameters: continuous,
     T: [2, 20], H: [20], seeds: [2], segments: 10, archive_energies: false}
  # the friction rule's effect
  - {name: friction, engine: dem, coulomb: freeze-growth, diameters: continuous,
     T: [2, 20], H: [20], seeds: [1], segments: 2, archive_energies: false}
  # the LAMMPS approximation of the model on the same curve (inputs/sandpile.in), at the
  # reference DEM's length, M = 10 on lammps_ranks ranks (runs from the pile; the shorter points
  # of M = 2 and 4 they replace ran on 1 rank)
  - {name: lammps_m10, engine: lammps, coulomb: truncate, diameters: classes,
     T: [2], H: [20], seeds: [1], segments: 10}
  - {name: lammps_plateau_m10, engine: lammps, coulomb: truncate, diameters: classes,
     T: [20], H: [20], seeds: [1], segments: 10, archive_energies: false}

# Points the report draws its figures from (name -> point id, see `point_id` in the Snakefile).
figures:
  fig2_T2: dem_truncate_continuous/T2_H110_s1_M10
  fig2_T80: dem_truncate_continuous/T80_H110_s1_M10
  fig5: dem_truncate_continuous/T2_H20_s1_M10
  fig7: dem_truncate_continuous/T2_H40_s1_M10
