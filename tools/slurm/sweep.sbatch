#!/usr/bin/env bash
# A sticky sweep as a Slurm job array: each array task runs its shard of the runs
# (sticky reads SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT), all tasks write
# into one results folder, and `sticky merge` gates on the whole sweep afterwards.
#
#   sbatch --array=0-3 tools/slurm/sweep.sbatch SEEDS RESULTS_DIR SCENARIO.yaml...
#   sbatch --dependency=afterany:JOBID --wrap "sticky merge RESULTS_DIR"   # or run it after --wait
#
# Environment: STICKY, the sticky binary (default: `sticky` on PATH); extra sweep
# options in STICKY_SWEEP_ARGS (e.g. "--resume"). A task exits 1 only when a run
# could not be done: task-level gating is off (--min-success 0), merge gates.
#SBATCH --job-name=sticky-sweep
#SBATCH --array=0-3
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
#SBATCH --output=sticky-sweep-%A_%a.log
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch [--array=0-N] $0 SEEDS RESULTS_DIR SCENARIO.yaml..." >&2
  exit 2
fi
seeds=$1
dir=$2
shift 2
# shellcheck disable=SC2086
exec "${STICKY:-sticky}" sweep "$@" --seeds "$seeds" --results-dir "$dir" --min-success 0 ${STICKY_SWEEP_ARGS:-}
