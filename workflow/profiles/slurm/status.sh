#!/usr/bin/env bash
# Snakemake's --cluster-status for SLURM: prints running, success or failed for the job id
# that `sbatch --parsable` printed ("id" or "id;cluster").
# Asks sacct (clusters with accounting), then scontrol (jobs the controller still holds,
# MinJobAge seconds after they end), a few times before giving up on a job.
set -euo pipefail

if [ $# -ne 1 ]; then
  echo "usage: status.sh JOBID" >&2
  exit 2
fi
jobid=${1%%;*}

state=""
for attempt in 1 2 3 4 5; do
  state=$(sacct -n -X -P -j "$jobid" -o State 2>/dev/null | head -n 1 | awk '{print $1}' || true)
  if [ -z "$state" ]; then
    state=$(scontrol -o show job "$jobid" 2>/dev/null |
      sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' || true)
  fi
  if [ -n "$state" ] || [ $attempt -eq 5 ]; then break; fi
  sleep $((attempt * 2))
done

case "$state" in
  COMPLETED)
    echo success ;;
  PENDING | CONFIGURING | RUNNING | COMPLETING | SUSPENDED | REQUEUED | REQUEUE_HOLD | \
    REQUEUE_FED | RESIZING | RESV_DEL_HOLD | SIGNALING | STAGE_OUT | STOPPED)
    echo running ;;
  "")
    echo "status.sh: neither sacct nor scontrol knows SLURM job $jobid; counting it as failed" >&2
    echo failed ;;
  *)
    # FAILED, CANCELLED, TIMEOUT, OUT_OF_MEMORY, NODE_FAIL, BOOT_FAIL, DEADLINE, PREEMPTED,
    # SPECIAL_EXIT
    echo failed ;;
esac
