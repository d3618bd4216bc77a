#!/bin/bash
# One shard of a study per task of a Slurm job array; submit it with
# scripts/slurm-study, which adds the reduce job after the array.
#   SPEC=study.json OUT=/shared/dir sbatch --array=0-15 scripts/slurm-array.sbatch
# Every task writes its finished cases into the shared OUT/cases (atomic
# files, one writer per case). A task that hits the time limit gets SIGTERM
# from Slurm, stops, and keeps its finished cases and, for patch cases, the
# checkpoint of the last finished impact: resubmitting the same array runs
# only what is missing, and a long case goes on from its last impact.
#SBATCH --job-name=erosion-shard
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --output=erosion-shard-%A_%a.log
set -euo pipefail
: "${SPEC:?set SPEC to the study spec}" "${OUT:?set OUT to the shared output folder}"
bin="${EROSION_BIN:-erosion}"
n=$(( SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1 ))
k=$(( SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN ))
export EROSION_CORES="${SLURM_CPUS_PER_TASK:-1}" OMP_PROC_BIND=close
exec "$bin" run "$SPEC" -o "$OUT" --shard "$k/$n" --no-plots -q
