#!/usr/bin/env bash
#SBATCH --job-name=psp-fuzz-merge
#SBATCH --cpus-per-task=1
# After every shard: OUT/summary.json from every OUT/summary.shard-i-of-N.json
# (exit 2 naming the missing shards, or shards of other versions or options);
# exit 1 when a shard found an exact-build failure.
set -euo pipefail
out=${1:?usage: fuzz-merge.sbatch OUT}
# $PSP_SCRIPTS: the scripts/ folder (sbatch runs a copy of this file, so not $0's).
exec /usr/bin/python3 "${PSP_SCRIPTS:?set PSP_SCRIPTS to the scripts folder of psp}/merge_fuzz.py" "$out" "${PSP_SHARDS:?set PSP_SHARDS}"
