#!/usr/bin/env bash
# Submits a psp campaign to Slurm: an array job of N shards (one --shard i/N
# per task, from $SLURM_ARRAY_TASK_ID) and a merge job that runs only when
# every task succeeded (--dependency=afterok). Prints the two job ids.
#
#   scripts/slurm/submit.sh experiment N OUT [psp experiment options]
#   scripts/slurm/submit.sh pvs N OUT SCENE [psp pvs options]     (--certify DIR: the merge also checks it)
#   scripts/slurm/submit.sh fuzz N OUT [psp fuzz options]         (give --max-scenes: the campaign's size)
#
# Environment: PSP (the psp binary; default: psp on PATH, resolved here, so
# the nodes need the same path), CPUS (CPUs per task, default 2, passed to
# --jobs via $SLURM_CPUS_PER_TASK), SBATCH_OPTIONS (more sbatch options for
# both jobs, e.g. "--partition=long --time=04:00:00"), LOGS (the jobs' logs,
# default OUT/slurm-logs). OUT must be on a file system every node shares.
# A missing or failed shard: rerun it alone (it resumes), then the merge:
#   PSP_SHARDS=N sbatch --array=3 scripts/slurm/experiment.sbatch OUT [same options]
#   sbatch scripts/slurm/experiment-merge.sbatch OUT
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
usage() { sed -n '6,8p' "$0" | sed 's/^# *//' >&2; exit 2; }
[ $# -ge 3 ] || usage
kind=$1 shards=$2 out=$3; shift 3
[[ "$shards" =~ ^[1-9][0-9]*$ ]] || { echo "submit.sh: N must be a positive number, got '$shards'" >&2; exit 2; }
case "$kind" in experiment|pvs|fuzz) ;; *) usage ;; esac
command -v sbatch >/dev/null || { echo "submit.sh: no sbatch (not on a Slurm cluster?)" >&2; exit 2; }
PSP=$(command -v "${PSP:-psp}") || { echo "submit.sh: no psp binary (set PSP)" >&2; exit 2; }
mkdir -p "$out"; out=$(cd "$out" && pwd)
logs=${LOGS:-$out/slurm-logs}; mkdir -p "$logs"
merge_args=("$out")
if [ "$kind" = pvs ]; then
  [ $# -ge 1 ] || usage
  for ((k = 1; k <= $#; ++k)); do   # --certify DIR / --certify=DIR: the merge checks DIR
    a=${!k}
    case "$a" in
      --certify) n=$((k + 1)); merge_args+=("${!n}") ;;
      --certify=*) merge_args+=("${a#--certify=}") ;;
    esac
  done
fi
export PSP PSP_SHARDS=$shards PSP_SCRIPTS=$(dirname "$here")
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array="1-$shards" --cpus-per-task="${CPUS:-2}" \
  --output="$logs/$kind-%A_%a.out" "$here/$kind.sbatch" "$out" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$logs/$kind-merge-%j.out" "$here/$kind-merge.sbatch" "${merge_args[@]}")
merge=${merge%%;*}
echo "array job $array ($shards shards of psp $kind into $out), merge job $merge (after all of them succeed)"
echo "$array $merge" >"$out/slurm-jobs"
