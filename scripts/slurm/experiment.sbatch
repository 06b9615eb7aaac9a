#!/usr/bin/env bash
#SBATCH --job-name=psp-experiment
#SBATCH --cpus-per-task=2
# One shard of `psp experiment` per array task (scripts/slurm/submit.sh):
#   PSP_SHARDS=N sbatch --array=1-N experiment.sbatch OUT [experiment options...]
# Task i runs --shard i/N into OUT (shards of one set share it); a rerun of a
# task resumes its shard. $PSP is the psp binary (default: psp on PATH).
set -euo pipefail
out=${1:?usage: experiment.sbatch OUT [psp experiment options]}; shift
exec "${PSP:-psp}" experiment "$@" --out "$out" --no-plots --quiet \
  --shard "${SLURM_ARRAY_TASK_ID:?not an array task}/${PSP_SHARDS:?set PSP_SHARDS, the number of shards}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
