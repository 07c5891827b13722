#!/usr/bin/env bash
# A one-node SLURM cluster on this machine, and the two-point workflow (workflow/tiny.yaml)
# run on it through the SLURM profile (workflow/profiles/slurm): the check that the
# profile's sbatch options, status script and MPI mapping work.
#
#   bash scripts/slurm-local.sh [run]   install what is missing, start the daemons, run the
#                                       tiny workflow as SLURM jobs, print the job states and
#                                       check the outputs (the daemons stay up)
#   bash scripts/slurm-local.sh start   install what is missing, start the daemons
#   bash scripts/slurm-local.sh status  sinfo and squeue
#   bash scripts/slurm-local.sh stop    stop slurmd, slurmctld, and munged if this script
#                                       started it
#
# As root on Debian bookworm (apt-get installs slurm-wlm, slurm-client and munge when they
# are missing). No systemd, no cgroups: the daemons are started directly, with
# proctrack/linuxproc and task/none. Everything of SLURM's lives in SLURM_LOCAL_DIR; the
# clients find it through SLURM_CONF (printed by `start`).
#   BUILD            build tree with bin/sandpile-dem, bin/sandpile-analyze, bin/lmp
#                    (default: <repo>/build)
#   WORKDIR          the workflow's working directory, emptied by `run`
#                    (default: $BUILD/workflow-slurm)
#   SLURM_LOCAL_DIR  slurm.conf, daemon state, logs, job completion log
#                    (default: /var/tmp/sandpile-slurm)
#   RANKS            MPI ranks of the LAMMPS jobs (lammps_ranks; default 2, so that a job
#                    asks for --ntasks=2 and runs mpirun inside its allocation)
#   LMP_WAIT         seconds to wait for a LAMMPS build still in progress (default 3600)
set -euo pipefail

repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${BUILD:-$repo/build}
WORKDIR=${WORKDIR:-$BUILD/workflow-slurm}
SLURM_LOCAL_DIR=${SLURM_LOCAL_DIR:-/var/tmp/sandpile-slurm}
RANKS=${RANKS:-2}
LMP_WAIT=${LMP_WAIT:-3600}
profile=$repo/workflow/profiles/slurm
dir=$SLURM_LOCAL_DIR
conf=$dir/slurm.conf
export SLURM_CONF=$conf
export USER=${USER:-$(id -un)}
node=$(hostname -s)

say() { echo "slurm-local: $*"; }
die() {
  echo "slurm-local: error: $*" >&2
  exit 1
}
show_log() { # file [lines]
  if [ -f "$1" ]; then
    echo "--- last lines of $1:" >&2
    tail -n "${2:-20}" "$1" >&2
  fi
}
alive() { # pid file
  [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null
}

# The partition the profile sends jobs to (its slurm_partition default resource): the
# local cluster's only partition has that name, so the profile runs here unchanged.
partition=$(sed -n "s/.*\"slurm_partition='\([A-Za-z0-9_.-]*\)'\".*/\1/p" "$profile/config.yaml" | head -n 1)
[ -n "$partition" ] || die "no slurm_partition='...' default resource in $profile/config.yaml"

install_packages() {
  local missing=()
  command -v slurmctld > /dev/null || missing+=(slurmctld)
  command -v slurmd > /dev/null || missing+=(slurmd)
  command -v sbatch > /dev/null || missing+=(slurm-client)
  command -v munged > /dev/null || missing+=(munge)
  if [ ${#missing[@]} -eq 0 ]; then
    return
  fi
  [ "$(id -u)" -eq 0 ] || die "missing ${missing[*]}; run as root to install them"
  missing+=(slurm-wlm)
  say "installing ${missing[*]}"
  # The packages' scripts would start the daemons through init scripts: stop them from
  # doing so while installing (Docker-style policy-rc.d), this script starts them itself.
  local policy=/usr/sbin/policy-rc.d made_policy=0
  if [ ! -e $policy ]; then
    printf '#!/bin/sh\nexit 101\n' > $policy
    chmod 755 $policy
    made_policy=1
  fi
  local rc=0
  { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q \
    --no-install-recommends "${missing[@]}"; } > "/tmp/slurm-local-apt.log" 2>&1 || rc=$?
  [ $made_policy -eq 0 ] || rm -f $policy
  if [ $rc -ne 0 ]; then
    show_log /tmp/slurm-local-apt.log
    die "apt-get install ${missing[*]} failed (log: /tmp/slurm-local-apt.log)"
  fi
}

write_conf() {
  local cpus mem
  cpus=$(nproc)
  mem=$(awk '/^MemTotal:/ {print int($2 / 1024)}' /proc/meminfo)
  [ -n "$mem" ] || die "no MemTotal in /proc/meminfo"
  mkdir -p "$dir/state" "$dir/spool"
  cat > "$conf.new" <<CONF
# One-node SLURM cluster for checking workflow/profiles/slurm (scripts/slurm-local.sh).
ClusterName=sandpile-local
SlurmctldHost=$node(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
# no cgroups in a container
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
DefMemPerCPU=1000
ReturnToService=2
# no slurmdbd: finished jobs go to a job completion log (sacct -c reads it) and stay in
# the controller (scontrol show job) for an hour
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.log
MinJobAge=3600
NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=$partition Nodes=$node Default=YES MaxTime=INFINITE State=UP
CONF
  conf_changed=1
  if [ -f "$conf" ] && cmp -s "$conf" "$conf.new"; then
    conf_changed=0
    rm -f "$conf.new"
  else
    mv "$conf.new" "$conf"
  fi
}

start_munge() {
  if munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
    return
  fi
  local key=/etc/munge/munge.key
  if [ ! -f $key ]; then
    say "creating the munge key $key"
    mungekey --create --keyfile=$key || die "mungekey could not create $key"
  fi
  chown munge:munge $key
  chmod 400 $key
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge
  chmod 755 /run/munge
  say "starting munged"
  runuser -u munge -- /usr/sbin/munged || {
    show_log /var/log/munge/munged.log
    die "munged did not start"
  }
  touch "$dir/munged.started"
  local i
  for i in $(seq 20); do
    if munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
      return
    fi
    sleep 0.5
  done
  show_log /var/log/munge/munged.log
  die "munged runs but munge -n | unmunge fails"
}

stop_slurm_daemons() {
  if alive "$dir/slurmctld.pid"; then
    scontrol shutdown > /dev/null 2>&1 || true
  fi
  local f i
  for f in slurmd slurmctld; do
    for i in $(seq 30); do
      alive "$dir/$f.pid" || break
      [ "$i" -ne 15 ] || kill "$(cat "$dir/$f.pid")" 2> /dev/null || true
      sleep 1
    done
    if alive "$dir/$f.pid"; then
      die "$f (pid $(cat "$dir/$f.pid")) does not stop"
    fi
    rm -f "$dir/$f.pid"
  done
}

node_state() { sinfo -h -N -n "$node" -o '%T' 2> /dev/null | head -n 1; }

start() {
  install_packages
  mkdir -p "$dir"
  write_conf
  if [ "$conf_changed" -eq 1 ] && { alive "$dir/slurmctld.pid" || alive "$dir/slurmd.pid"; }; then
    say "slurm.conf changed: restarting the daemons"
    stop_slurm_daemons
  fi
  start_munge
  if ! alive "$dir/slurmctld.pid"; then
    say "starting slurmctld ($conf)"
    slurmctld -f "$conf" || {
      show_log "$dir/slurmctld.log"
      die "slurmctld did not start"
    }
  fi
  local i
  for i in $(seq 30); do
    scontrol ping 2> /dev/null | grep -q 'is UP' && break
    sleep 1
  done
  scontrol ping 2> /dev/null | grep -q 'is UP' || {
    show_log "$dir/slurmctld.log"
    die "slurmctld does not answer (scontrol ping)"
  }
  if ! alive "$dir/slurmd.pid"; then
    say "starting slurmd on $node"
    slurmd -f "$conf" -N "$node" || {
      show_log "$dir/slurmd.log"
      die "slurmd did not start"
    }
  fi
  local state="" resumed=0
  for i in $(seq 60); do
    state=$(node_state)
    case "$state" in
      idle | mixed | allocated) break ;;
      *drain* | down* | inval*)
        if [ $resumed -eq 0 ]; then
          scontrol update NodeName="$node" State=RESUME > /dev/null 2>&1 || true
          resumed=1
        fi
        ;;
    esac
    sleep 1
  done
  case "$state" in
    idle | mixed | allocated) ;;
    *)
      sinfo -R >&2 || true
      show_log "$dir/slurmctld.log"
      show_log "$dir/slurmd.log"
      die "node $node is '${state:-unknown}', not idle, after 60 s"
      ;;
  esac
  say "SLURM is up (clients: export SLURM_CONF=$conf)"
  sinfo
}

stop() {
  if [ ! -f "$conf" ]; then
    say "no $conf: nothing to stop"
    return
  fi
  stop_slurm_daemons
  say "slurmctld and slurmd stopped"
  if [ -f "$dir/munged.started" ]; then
    local pidfile=/run/munge/munged.pid i
    if alive $pidfile; then
      kill "$(cat $pidfile)"
      for i in $(seq 20); do
        alive $pidfile || break
        sleep 0.5
      done
      ! alive $pidfile || die "munged (pid $(cat $pidfile)) does not stop"
    fi
    rm -f "$dir/munged.started"
    say "munged stopped"
  fi
}

status() {
  if [ ! -f "$conf" ] || ! alive "$dir/slurmctld.pid"; then
    say "SLURM is not running (start it with: bash scripts/slurm-local.sh start)"
    return
  fi
  say "SLURM is up (clients: export SLURM_CONF=$conf)"
  sinfo
  squeue
}

wait_for_build() {
  local f
  for f in sandpile-dem sandpile-analyze; do
    [ -x "$BUILD/bin/$f" ] || die "$BUILD/bin/$f is missing: build the project first (cmake -S . -B build && cmake --build build)"
  done
  local plugin=$BUILD/lib/lammps-plugins/sandpileplugin.so waited=0
  until "$BUILD/bin/lmp" -h > /dev/null 2>&1 && [ -e "$plugin" ]; do
    [ -x "$BUILD/bin/lmp" ] || die "$BUILD/bin/lmp is missing: build the project first"
    [ "$waited" -lt "$LMP_WAIT" ] || die "no working $BUILD/bin/lmp and $plugin after $LMP_WAIT s"
    [ $((waited % 300)) -ne 0 ] || say "waiting for the LAMMPS build ($BUILD/bin/lmp -h, $plugin)"
    sleep 30
    waited=$((waited + 30))
  done
}

run() {
  start
  wait_for_build
  # only ever empty a directory this script made (its marker file is in it)
  if [ -e "$WORKDIR" ]; then
    [ -f "$WORKDIR/.slurm-local" ] || die "$WORKDIR exists and was not made by this script: set WORKDIR"
    rm -rf "$WORKDIR"
  fi
  mkdir -p "$WORKDIR"
  touch "$WORKDIR/.slurm-local"
  local log=$WORKDIR/snakemake.log rc=0
  say "running workflow/tiny.yaml through $profile in $WORKDIR (lammps_ranks=$RANKS)"
  (cd "$repo" && snakemake --profile "$profile" --configfile "$repo/workflow/tiny.yaml" \
    --directory "$WORKDIR" --config build="$BUILD" lammps_ranks="$RANKS") > "$log" 2>&1 || rc=$?
  grep -E "^(rule |localrule |Submitted job |Finished job |Error|.* of .* steps)" "$log" || true
  local ids
  ids=$(sed -n "s/^Submitted job .* with external jobid '\([0-9]*\).*/\1/p" "$log" | paste -sd, -)
  if [ -z "$ids" ]; then
    show_log "$log" 40
    die "snakemake submitted no job (log: $log)"
  fi
  echo
  say "the SLURM jobs (sacct -c, from the job completion log):"
  sacct -c -j "$ids" -o JobID,JobName%32,Partition,NCPUS,State,ExitCode,Elapsed,NodeList ||
    die "sacct -c failed"
  if [ $rc -ne 0 ]; then
    show_log "$log" 40
    die "snakemake failed (exit $rc; log: $log, job logs: $WORKDIR/.snakemake/slurm_logs)"
  fi
  local bad
  bad=$(sacct -c -n -P -j "$ids" -o JobID,State | awk -F'|' '$2 != "COMPLETED"')
  [ -z "$bad" ] || die "jobs not COMPLETED: $bad"
  echo
  say "outputs in $WORKDIR:"
  local f absent=0
  for f in results/dem_truncate_continuous/T2_H20_s1_M2/summary.json \
    results/lammps_truncate_classes/T2_H20_s1_M2/summary.json \
    results/tables/alpha_T.tsv results/tables/alpha_H.tsv reproduction.md; do
    if [ -s "$WORKDIR/$f" ]; then
      printf '  %-60s %8d bytes\n' "$f" "$(stat -c %s "$WORKDIR/$f")"
    else
      echo "  $f MISSING" >&2
      absent=1
    fi
  done
  [ $absent -eq 0 ] || die "outputs missing (log: $log)"
  say "$(echo "$ids" | tr ',' '\n' | wc -l) SLURM jobs COMPLETED, outputs present" \
    "(stop the daemons with: bash scripts/slurm-local.sh stop)"
}

case "${1:-run}" in
  run) run ;;
  start) start ;;
  stop) stop ;;
  status) status ;;
  -h | --help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//' ;;
  *) die "unknown command '$1' (run, start, status, stop)" ;;
esac
