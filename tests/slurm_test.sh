#!/usr/bin/env bash
# Slurm for real (issue 14): a single-node cluster on this machine
# (scripts/slurm/local_cluster.sh: munged, slurmctld, slurmd, 2 CPUs, all in
# a temporary folder), then scripts/slurm/submit.sh's campaigns as array jobs
# with their merge jobs after the array (--dependency=afterok): an experiment
# sweep, a PVS bake of view cells, a certified PVS checked by the merge job,
# a fuzz campaign, and a sweep whose shards fail (its merge never runs). The
# merged results must equal one process's (timing columns aside). The
# daemons are stopped on every exit. Exit 77 (SKIP) only when Slurm cannot
# start here, with the reason.
set -u
PSP="$1"
DATA="$2"
ROOT="$3"
for b in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$b" >/dev/null || { echo "SKIP: no $b (Debian's slurm-wlm and munge; ./build.sh deps installs them)"; exit 77; }
done
[ "$(id -u)" -eq 0 ] || { echo "SKIP: slurmd must run as root to start jobs (this test runs as $(id -un))"; exit 77; }
CLUSTER=$(mktemp -d)
CLI_LIB_ON_EXIT="'$ROOT/scripts/slurm/local_cluster.sh' stop '$CLUSTER'; rm -rf '$CLUSTER';"
. "$(dirname "$0")/cli_lib.sh"
if ! "$ROOT/scripts/slurm/local_cluster.sh" start "$CLUSTER" 2 >/dev/null 2>"$TMP/start.err"; then
  echo "SKIP: Slurm cannot start on this machine:"; cat "$TMP/start.err"; exit 77
fi
export SLURM_CONF="$CLUSTER/slurm.conf" PSP CPUS=1
SUBMIT="$ROOT/scripts/slurm/submit.sh"
notiming() { /usr/bin/python3 "$ROOT/scripts/csv_without_timing.py" "$1"; }
same_rows() { diff <(notiming "$1") <(notiming "$2") >/dev/null; }
W="$TMP/shared"  # the file system every node sees
mkdir -p "$W"
cd "$W" || exit 1
submit() {  # submit NAME ARGS...: the ids in $W/NAME.ids
  local name=$1; shift
  "$SUBMIT" "$@" >"$W/$name.log" 2>&1 || { echo "submit.sh $* failed:"; cat "$W/$name.log"; return 1; }
  cat "$3/slurm-jobs" >"$W/$name.ids"
}
state() { scontrol show job "$1" 2>/dev/null | grep -oE 'JobState=[A-Z_]+' | head -1 | cut -d= -f2; }
exitcode() { scontrol show job "$1" 2>/dev/null | grep -oE ' ExitCode=[0-9:]+' | head -1 | cut -d= -f2; }
merge_ok() {  # merge_ok NAME: its merge job COMPLETED with exit 0
  local m; m=$(cut -d' ' -f2 "$W/$1.ids")
  [ "$(state "$m")" = COMPLETED ] && [ "$(exitcode "$m")" = 0:0 ] ||
    { echo "$1: merge job $m $(state "$m") $(exitcode "$m")"; cat "$W/$1"/slurm-logs/* 2>/dev/null | tail -20; false; }
}

E=(--max-n 3 --scenes 2 --size 4096)
C="1,1,1;9,9,4;2,2,1"
"$PSP" gen --terrain 3 --seed 2 -o "$W/terrain.off" >/dev/null
submit exp experiment 3 "$W/exp" "${E[@]}"
submit pvs pvs 2 "$W/pvs" "$DATA/hidden_square.off" --cells "$C" --csv
submit cert pvs 2 "$W/cert" "$W/terrain.off" --json --certify "$W/cert-proofs"
submit fuzz fuzz 2 "$W/fuzz" --max-scenes 4 --size 2 --seed 5
submit bad experiment 2 "$W/bad" --max-n 0
check "five campaigns submitted" test "$(cat "$W"/*.ids | wc -w)" -eq 10

# The same work in one process each, meanwhile.
"$PSP" experiment "${E[@]}" --out "$W/one-exp" --no-plots --quiet >/dev/null 2>&1
"$PSP" pvs "$DATA/hidden_square.off" --cells "$C" --csv --quiet >"$W/one-pvs.csv"
"$PSP" fuzz --max-scenes 4 --size 2 --seed 5 --quiet --out "$W/one-fuzz" --summary-json "$W/one-fuzz.json" >/dev/null

ids=$(cat "$W"/*.ids | tr ' \n' ',,' | sed 's/,*$//')
for _ in $(seq 360); do [ -z "$(squeue -h -j "$ids" 2>/dev/null)" ] && break; sleep 0.25; done
check "every job left the queue within 90 s" test -z "$(squeue -h -j "$ids" 2>/dev/null)"

check "experiment: merge job completed" merge_ok exp
check "experiment: the array ran every shard" test "$(ls "$W"/exp/scenes.shard-*-of-3.done | wc -l)" -eq 3
check "experiment: merged = one process (timing aside)" same_rows "$W/exp/merged-scenes.csv" "$W/one-exp/scenes.csv"
check "experiment: --jobs from SLURM_CPUS_PER_TASK" grep -q ", 1 jobs$" "$W"/exp/slurm-logs/experiment-*_1.out
check "pvs: merge job completed" merge_ok pvs
check "pvs: merged = one process (timing aside)" same_rows "$W/pvs/pvs.csv" "$W/one-pvs.csv"
check "certified pvs: merged and checked" merge_ok cert
check "certified pvs: the checker's verdict in the log" grep -qE "^VERIFIED: 18 objects" "$W"/cert/slurm-logs/pvs-merge-*.out
check "fuzz: merge job completed" merge_ok fuzz
counts() { /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["scenes"], d["bugs"], [(f["family"], f["scenes"], f["decisions"]) for f in d["families"]])' "$1"; }
check "fuzz: merged = one process" test "$(counts "$W/fuzz/summary.json")" = "$(counts "$W/one-fuzz.json")"
bad_merge=$(cut -d' ' -f2 "$W/bad.ids")
check "failed shards: the merge job was cancelled, never ran" test "$(state "$bad_merge")" = CANCELLED -a ! -e "$W/bad/merged-scenes.csv"
finish
