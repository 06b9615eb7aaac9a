#!/usr/bin/env bash
#SBATCH --job-name=psp-pvs-merge
#SBATCH --cpus-per-task=2
# After every shard: the merged PVS in OUT/pvs.csv|jsonl (exit 2 unless every
# shard is complete), and, given the shards' --certify DIR, every proof in it
# checked by the independent checker (`psp check --pvs DIR`: exit 1 if one is
# rejected).
set -euo pipefail
out=${1:?usage: pvs-merge.sbatch OUT [CERTIFY_DIR]}
"${PSP:-psp}" pvs --merge --out "$out"
if [ -n "${2:-}" ]; then
  exec "${PSP:-psp}" check --pvs "$2"
fi
