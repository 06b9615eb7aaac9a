#!/usr/bin/env bash
#SBATCH --job-name=psp-experiment-merge
#SBATCH --cpus-per-task=1
# After every shard (--dependency=afterok:ARRAY): the merge refuses (exit 2,
# naming the missing shards) unless the set in OUT is complete; then the
# summary, fits and plots.
set -euo pipefail
out=${1:?usage: experiment-merge.sbatch OUT}
exec "${PSP:-psp}" experiment --merge --out "$out"
