# Beyond the paper: what the paper and its follow-up (C. Urabe, arXiv:0706.3432) leave open.
#   snakemake --cores 1 --configfile workflow/beyond.yaml --notemp   (one machine, one core;
#                                             --notemp keeps the series for later analyses)
#   snakemake --profile workflow/profiles/slurm --configfile workflow/beyond.yaml   (SLURM)
# The protocol, the piles and the names are those of workflow/paper.yaml; two keys are new
# per group: `floor` (a list of floor widths in discs; a setup with a floor other than the
# paper's 80 is named <setup>_w<floor> and has a pile of its own) and `segment_length` (T_s of
# that group; a point with T_s other than the config's is named <point>_Ts<T_s>).

build: build
runs: runs
carry: carry  # compact copies of unfinished DEM runs (committed, so another machine resumes them)
results: results
report: docs/beyond.md
report_script: beyond.py  # workflow/scripts/beyond.py writes the report of this campaign

transient: 2000
segment_length: 10000
checkpoint_interval: 5000
rebuild_rule: global         # reference DEM: the list rule all runs here were made with (reruns reproduce them)
lammps_chunk: 5000
lammps_ranks: 2

# The DEM pile of a floor of w discs grows for 5000 (w/80)^2 time units (the disc count of a
# 2D pile grows as its width squared).
pile:
  dem: {T: 2, H: 20, seed: 11, duration: 5000}
  lammps: {T: 2, H: 20, seed: 11, chunk: 500, balance: 0.9, grow_max: 20000}

groups:
  # What sets alpha (the follow-up): the floor width w against the feed interval T, M = 4
  # segments of 10,000 each, T = 2, 5 and 20 at H = 20.
  - {name: width, engine: dem, coulomb: truncate, diameters: continuous,
     floor: [40, 80, 160, 240, 320], T: [2, 5, 20], H: [20], seeds: [1], segments: 4}
  # The width effect in the other engine: the LAMMPS path at w = 40, T = 2, M = 4 (on
  # lammps_ranks ranks), beside the reference DEM's w = 40 point, so that the steepening with
  # the width is not a property of one engine.
  - {name: width_lammps, engine: lammps, coulomb: truncate, diameters: classes,
     floor: [40], T: [2], H: [20], seeds: [1], segments: 4}
  # The paper's conjecture, alpha -> -2 as T grows: T = 160 and 320 at H = 20 with segments of
  # T_s = 40,000, so that the fit range 5/T_s .. 1/(2T) spans 1.25e-4 .. 1.56e-3 at T = 320 (a
  # decade and more), 10 segments each. (They were first run to M = 4, whose 95 % intervals
  # held both -2 and the plateau, then continued to M = 10 from the M = 4 runs' checkpoints: the
  # first 4 segments of each M = 10 archive are the M = 4 run, whose own point was then
  # dropped from results/ and from this list.)
  - {name: large_T, engine: dem, coulomb: truncate, diameters: continuous,
     T: [160, 320], H: [20], seeds: [1], segments: 10, segment_length: 40000}

figures: {}
