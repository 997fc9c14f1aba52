#!/usr/bin/env bash
# A sweep as a Slurm job array: one array task per shard, each running its
# cells with the cores Slurm gives it, all writing into one directory on a
# shared filesystem (one file per cell, written atomically: a requeued or
# preempted task skips the cells it finished). Merge once the array is done.
#
#   sbatch --array=1-16 scripts/sweep_slurm.sh sweeps/fig_6_5_physics_40x40.yaml /shared/out/fig65
#   # after the array (or: sbatch --dependency=afterok:JOBID --wrap "build/wiper sweep merge ...")
#   build/wiper sweep merge sweeps/fig_6_5_physics_40x40.yaml --out /shared/out/fig65
#
#   WIPER=/path/to/wiper sbatch ...   the program (default: build/wiper under the submit directory)
#
#SBATCH --job-name=wiper-sweep
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=wiper-sweep-%A_%a.log
set -euo pipefail
sweep=${1:?usage: sbatch --array=1-N sweep_slurm.sh SWEEP.yaml OUT_DIR}
out=${2:?usage: sbatch --array=1-N sweep_slurm.sh SWEEP.yaml OUT_DIR}
: "${SLURM_ARRAY_TASK_ID:?run as a Slurm job array: sbatch --array=1-N}"
# The shard count is the array's size; Slurm numbers tasks from --array's first index.
shards=${SLURM_ARRAY_TASK_COUNT:?}
first=${SLURM_ARRAY_TASK_MIN:-1}
shard=$((SLURM_ARRAY_TASK_ID - first + 1))
wiper=${WIPER:-${SLURM_SUBMIT_DIR:-.}/build/wiper}
exec "$wiper" sweep "$sweep" --out "$out" --shard "$shard/$shards" --jobs "${SLURM_CPUS_PER_TASK:-1}" --no-plot
