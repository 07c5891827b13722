# Snakemake 7.21 profile: every job of workflow/Snakefile is one SLURM batch job.
#
#   snakemake --profile workflow/profiles/slurm --configfile workflow/paper.yaml
#
# Run it on a login node, from the repository root (in tmux or screen: Snakemake keeps
# running while the jobs do). With --directory, give the profile as an absolute path,
# --profile "$PWD/workflow/profiles/slurm": Snakemake runs status.sh from the working
# directory. docs/workflow.md ("Running on a SLURM cluster") has the details.
#
# EDIT FOR YOUR CLUSTER (in default-resources below):
#   slurm_partition  the partition every job goes to (sinfo lists them). One rule can go
#                    elsewhere with set-resources, e.g. - dem_run:slurm_partition=long
#   slurm_extra      anything else your site's sbatch needs, e.g. the account to charge:
#                    "slurm_extra='--account myproject'" or "slurm_extra='-A myproject -q normal'"
# Keep the quotes around default-resources strings (Snakemake evaluates each value as
# Python) and write no '=' inside a value (7.21 splits default resources at every '='):
# --account myproject, not --account=myproject.
# Optionally: jobs (how many jobs may be queued or running at once).
#
# How a rule's resources become sbatch options (cluster: below):
#   runtime (minutes)   --time          wall-time limit of the job
#   mem_mb              --mem           memory of the job (MB, on its one node)
#   ranks               --ntasks        MPI ranks: the LAMMPS rules set ranks = threads =
#                                       lammps_ranks of the config; their command runs
#                                       mpirun -np <ranks> inside the job, one CPU per rank
#   cpus_per_task       --cpus-per-task the rule's threads, 1 for the MPI rules (set-resources)
# Rules without runtime or mem_mb get the defaults below. Every job stays on one node.
#
# Why --cluster and not Snakemake's own --slurm: in 7.21 --slurm asks for --ntasks only
# for rules with an `mpi` resource (used as {resources.mpi} in the command) and wraps every
# other job in `srun -n1`, so the LAMMPS rules, which run mpirun themselves, would get one
# task with several CPUs; it also stops with KeyError: 'USER' where USER is unset and no
# account is given. The generic executor below sends exactly the options listed above,
# asks SLURM for job states through status.sh and cancels with scancel on Ctrl-C.

cluster: >-
  mkdir -p .snakemake/slurm_logs/{rule} &&
  sbatch --parsable
  --partition={resources.slurm_partition}
  --job-name=smk-{rule}-{jobid}
  --output=.snakemake/slurm_logs/{rule}/%j.log
  --time={resources.runtime}
  --mem={resources.mem_mb}
  --nodes=1
  --ntasks={resources.ranks}
  --cpus-per-task={resources.cpus_per_task}
  {resources.slurm_extra}
cluster-status: status.sh
cluster-cancel: scancel

default-resources:
  - "slurm_partition='compute'"   # EDIT: your cluster's partition
  - "slurm_extra=''"              # EDIT: e.g. "slurm_extra='--account myproject'"
  - runtime=30                    # minutes, for rules that set none (join, table, report)
  - mem_mb=1000
  - ranks=1
  - cpus_per_task=threads

set-resources:
  # MPI rules: one task per rank (ranks above), one CPU per task
  - lammps_pile:cpus_per_task=1
  - lammps_chunk:cpus_per_task=1

jobs: 100                         # jobs queued or running at once
max-jobs-per-second: 5            # sbatch calls per second
max-status-checks-per-second: 2   # status.sh calls per second
latency-wait: 60                  # seconds to wait for outputs to appear on the shared file system
# A job killed at its time limit is submitted once more: the reference DEM resumes from its
# checkpoint, a LAMMPS run from its last finished chunk.
restart-times: 1
# LAMMPS chunks stop 3 minutes before their job's limit (-var walltime), writing their state
config:
  - lammps_timeout=true
rerun-incomplete: true
keep-going: true
printshellcmds: true
