#!/usr/bin/env bash
#SBATCH --job-name=psp-pvs
#SBATCH --cpus-per-task=2
# One shard of a PVS bake per array task (scripts/slurm/submit.sh):
#   PSP_SHARDS=N sbatch --array=1-N pvs.sbatch OUT SCENE [pvs options: --cells, --csv, --certify DIR, ...]
# Task i answers every N-th object (of every view cell) and writes
# OUT/pvs.shard-i-of-N.csv|jsonl and its manifest at once; a rerun of a
# complete shard does nothing. With --certify DIR the proofs go to DIR
# (shards share it) for `psp check --pvs DIR`.
set -euo pipefail
out=${1:?usage: pvs.sbatch OUT SCENE [psp pvs options]}; shift
exec "${PSP:-psp}" pvs "$@" --out "$out" --quiet \
  --shard "${SLURM_ARRAY_TASK_ID:?not an array task}/${PSP_SHARDS:?set PSP_SHARDS, the number of shards}" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
