#!/usr/bin/env bash
#SBATCH --job-name=psp-fuzz
#SBATCH --cpus-per-task=1
# One shard of a `psp fuzz` campaign per array task (scripts/slurm/submit.sh):
#   PSP_SHARDS=N sbatch --array=1-N fuzz.sbatch OUT --max-scenes M [fuzz options...]
# Task i runs scenes i-1, i-1+N, ... of the campaign (the same seeds and
# families as one process), its findings in OUT/findings.shard-i-of-N and its
# summary in OUT/summary.shard-i-of-N.json (written at once). An exact-build
# failure (psp fuzz exit 1) is recorded in that summary and reported by the
# merge job, which then exits 1; any other failure fails the task.
set -uo pipefail
out=${1:?usage: fuzz.sbatch OUT [psp fuzz options]}; shift
i=${SLURM_ARRAY_TASK_ID:?not an array task}; n=${PSP_SHARDS:?set PSP_SHARDS, the number of shards}
mkdir -p "$out"
"${PSP:-psp}" fuzz "$@" --shard "$i/$n" --quiet --out "$out/findings.shard-$i-of-$n" \
  --summary-json "$out/summary.shard-$i-of-$n.json" >/dev/null
rc=$?
[ "$rc" -eq 0 ] || [ "$rc" -eq 1 ] || exit "$rc"
exit 0
