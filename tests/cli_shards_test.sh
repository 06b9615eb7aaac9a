#!/usr/bin/env bash
# Shards that merge safely (issue 14): psp experiment --merge and psp pvs
# --merge exit 2 unless every shard 1..N of one set is complete (naming the
# missing ones), refuse shards of other parameters or versions; a shard killed
# midway leaves no complete file and resumes; a merged set equals one process
# (timing columns aside); --jobs defaults to the CPUs the process may use;
# sharded psp fuzz campaigns merge (scripts/merge_fuzz.py); GNU parallel as
# the one-machine scheduler.
set -u
PSP="$1"
DATA="$2"
SCRIPTS="$3"
CLI_LIB_ON_EXIT='kill $(jobs -p) 2>/dev/null;'
. "$(dirname "$0")/cli_lib.sh"
notiming() { /usr/bin/python3 "$SCRIPTS/csv_without_timing.py" "$1"; }
same_rows() { diff <(notiming "$1") <(notiming "$2") >/dev/null; }
E=(--max-n 3 --scenes 2 --no-plots --quiet)

# 1. An incomplete set: exit 2, the missing shard named, nothing merged.
for i in 1 2; do "$PSP" experiment "${E[@]}" --out "$TMP/exp" --shard $i/3 >/dev/null 2>&1; done
"$PSP" experiment --merge --out "$TMP/exp" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "merge of 2 shards of 3 exits 2" test "$rc" -eq 2
check "merge names the missing shard" grep -q "missing shard 3/3" "$TMP/err"
check "nothing merged" test ! -e "$TMP/exp/merged-scenes.csv"
"$PSP" experiment "${E[@]}" --out "$TMP/exp" --shard 3/3 >/dev/null 2>&1
"$PSP" experiment "${E[@]}" --out "$TMP/one" >/dev/null 2>&1
"$PSP" experiment --merge --out "$TMP/exp" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "merge of the complete set exits 0" test "$rc" -eq 0
check "merged rows = one process (timing aside)" same_rows "$TMP/exp/merged-scenes.csv" "$TMP/one/scenes.csv"
check "an unsharded run has a manifest too" grep -q "^shard 1/1$" "$TMP/one/scenes.done"
"$PSP" experiment "${E[@]}" --out "$TMP/gap5" --shard 4/9 >/dev/null 2>&1
"$PSP" experiment --merge "$TMP/gap5" --out "$TMP/gap5m" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "missing ranges named" grep -q "missing shards 1-3,5-9 of 9" "$TMP/err"

# 2. Mixed sets: other parameters, another version, another N, a short file.
"$PSP" experiment "${E[@]}" --size 1000 --out "$TMP/small" --shard 3/3 >/dev/null 2>&1
mkdir -p "$TMP/two" && cp "$TMP/exp"/scenes.shard-[12]-of-3.* "$TMP/exp/params.txt" "$TMP/two/"
"$PSP" experiment --merge "$TMP/two" "$TMP/small" --out "$TMP/mixed" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "mixed --size exits 2" test "$rc" -eq 2
check "mixed --size named" grep -q "other parameters or versions (size 65536 in shard 1/3 in $TMP/two, 1000 in shard 3/3 in $TMP/small)" "$TMP/err"
mkdir -p "$TMP/old" && cp "$TMP/exp"/scenes.shard-3-of-3.* "$TMP/old/"
sed -i 's/^version .*/version 0.0.1/' "$TMP/old/scenes.shard-3-of-3.done"
"$PSP" experiment --merge "$TMP/two" "$TMP/old" --out "$TMP/mixed2" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "another version exits 2" test "$rc" -eq 2 -a -n "$(grep '(version [0-9.]* in shard 1/3 in .*, 0.0.1 in shard 3/3' "$TMP/err")"
"$PSP" experiment "${E[@]}" --out "$TMP/of2" --shard 2/2 >/dev/null 2>&1
"$PSP" experiment --merge "$TMP/two" "$TMP/of2" --out "$TMP/mixed3" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "shards of another N exit 2" test "$rc" -eq 2 -a -n "$(grep 'shards of different sets' "$TMP/err")"
"$PSP" experiment "${E[@]}" --min-n 2 --out "$TMP/minn" --shard 3/3 >/dev/null 2>&1
"$PSP" experiment --merge "$TMP/two" "$TMP/minn" --out "$TMP/mixed4" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "another --min-n exits 2" test "$rc" -eq 2 -a -n "$(grep '(min_n 1 in' "$TMP/err")"
mkdir -p "$TMP/short" && cp "$TMP/exp"/scenes.shard-* "$TMP/exp/params.txt" "$TMP/short/"
head -n 2 "$TMP/exp/scenes.shard-3-of-3.csv" >"$TMP/short/scenes.shard-3-of-3.csv"
"$PSP" experiment --merge --out "$TMP/short" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "a shard file short of a row exits 2" test "$rc" -eq 2 -a -n "$(grep 'shard 3/3 in .* is incomplete' "$TMP/err")"

# 3. A shard killed midway: no complete file, no manifest; the merge refuses;
# the rerun resumes from the rows it had; then the set equals one process.
K=(--min-n 4 --max-n 7 --scenes 2 --jobs 1 --no-plots --quiet)
"$PSP" experiment "${K[@]}" --out "$TMP/kill" --shard 2/2 >/dev/null 2>&1
"$PSP" experiment "${K[@]}" --out "$TMP/kill" --shard 1/2 >/dev/null 2>&1 & bg=$!
part="$TMP/kill/scenes.shard-1-of-2.csv.partial"
for _ in $(seq 300); do [ "$(wc -l <"$part" 2>/dev/null || echo 0)" -ge 3 ] && break; sleep 0.1; done
kill -9 "$bg"; wait "$bg" 2>/dev/null
check "killed: rows kept in the partial file" test "$(wc -l <"$part")" -ge 3
check "killed: no complete shard file" test ! -e "$TMP/kill/scenes.shard-1-of-2.csv"
check "killed: no manifest" test ! -e "$TMP/kill/scenes.shard-1-of-2.done"
"$PSP" experiment --merge --out "$TMP/kill" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "killed: merge exits 2 naming it" test "$rc" -eq 2 -a -n "$(grep 'missing shard 1/2' "$TMP/err")"
"$PSP" experiment "${K[@]}" --out "$TMP/kill" --shard 1/2 >/dev/null 2>"$TMP/err"
check "killed: the rerun resumes" grep -qE "^psp experiment: [0-9]+ scenes to build \([1-9][0-9]* already in" "$TMP/err"
check "resumed: complete, no partial file" test -e "$TMP/kill/scenes.shard-1-of-2.done" -a ! -e "$part"
"$PSP" experiment --merge --out "$TMP/kill" --no-plots >/dev/null 2>&1; rc=$?
"$PSP" experiment "${K[@]}" --jobs 2 --out "$TMP/kill1" >/dev/null 2>&1
check "resumed set merges" test "$rc" -eq 0
check "resumed set = one process (timing aside)" same_rows "$TMP/kill/merged-scenes.csv" "$TMP/kill1/scenes.csv"
"$PSP" experiment "${K[@]}" --out "$TMP/kill" --shard 1/2 >/dev/null 2>"$TMP/err"
check "a complete shard builds nothing" grep -q "^psp experiment: 0 scenes to build" "$TMP/err"
check "... and stays complete" test -e "$TMP/kill/scenes.shard-1-of-2.done"

# 4. --jobs: the CPUs the process may use.
if command -v taskset >/dev/null; then
  taskset -c 0 "$PSP" experiment --max-n 1 --scenes 1 --out "$TMP/cpu" --no-plots --quiet >/dev/null 2>"$TMP/err"
  check "taskset -c 0: 1 job" grep -q ", 1 jobs$" "$TMP/err"
fi
"$PSP" experiment --max-n 1 --scenes 1 --out "$TMP/cpu2" --no-plots --quiet >/dev/null 2>"$TMP/err"
check "default jobs = the affinity mask's CPUs" grep -q ", $(nproc) jobs$" "$TMP/err"

# 5. psp pvs: shards into --out, the same completeness rule, one process.
C="1,1,1;9,9,4;2,2,1"
H="$DATA/hidden_square.off"
"$PSP" pvs "$H" --cells "$C" --csv --quiet >"$TMP/pvs-one.csv"
"$PSP" pvs "$H" --cells "$C" --csv --shard 1/3 --out "$TMP/pvs" --quiet
"$PSP" pvs "$H" --cells "$C" --csv --shard 3/3 --out "$TMP/pvs" --quiet
"$PSP" pvs --merge --out "$TMP/pvs" 2>"$TMP/err"; rc=$?
check "pvs merge of 2 of 3 exits 2" test "$rc" -eq 2 -a -n "$(grep 'missing shard 2/3' "$TMP/err")"
check "pvs: nothing merged" test ! -e "$TMP/pvs/pvs.csv"
"$PSP" pvs "$H" --cells "$C" --csv --shard 2/3 --out "$TMP/pvs" --quiet
"$PSP" pvs --merge --out "$TMP/pvs" --quiet; rc=$?
check "pvs merge of the set exits 0" test "$rc" -eq 0
check "pvs merged = one process (timing aside)" same_rows "$TMP/pvs/pvs.csv" "$TMP/pvs-one.csv"
"$PSP" pvs "$H" --cells "$C" --csv --shard 2/3 --out "$TMP/pvs" 2>"$TMP/err"
check "pvs: a complete shard is not redone" grep -q "is complete (.*); nothing to do" "$TMP/err"
"$PSP" pvs "$H" --cells "1,1,1;9,9,5;2,2,1" --csv --shard 2/3 --out "$TMP/pvs2" --quiet
cp "$TMP/pvs"/pvs.shard-[13]-of-3.* "$TMP/pvs2/"
"$PSP" pvs --merge --out "$TMP/pvs2" 2>"$TMP/err"; rc=$?
check "pvs: other --cells exit 2" test "$rc" -eq 2 -a -n "$(grep 'other parameters or versions (option-cells' "$TMP/err")"
"$PSP" pvs "$H" --cells "$C" --out "$TMP/pvs3" 2>"$TMP/err"; rc=$?
check "pvs --out without --csv/--json exits 2" test "$rc" -eq 2
"$PSP" pvs "$H" --cells "$C" --json --shard 1/2 --out "$TMP/pj" --quiet
"$PSP" pvs "$H" --cells "$C" --json --shard 2/2 --out "$TMP/pj" --quiet
"$PSP" pvs --merge --out "$TMP/pj" --quiet
"$PSP" pvs "$H" --cells "$C" --json --quiet >"$TMP/pj-one.jsonl"
strip() { sed -E 's/, "seconds": [0-9.e+-]+//' "$1"; }
check "pvs JSON merged = one process (timing aside)" diff <(strip "$TMP/pj/pvs.jsonl") <(strip "$TMP/pj-one.jsonl")

# 6. psp fuzz --shard: the shards' summaries merge to the one-process campaign.
F=(--max-scenes 6 --size 2 --seed 3 --quiet)
"$PSP" fuzz "${F[@]}" --out "$TMP/f1" --summary-json "$TMP/fuzz-one.json" >/dev/null
mkdir -p "$TMP/fz"
for i in 1 2; do "$PSP" fuzz "${F[@]}" --shard $i/3 --out "$TMP/f" --summary-json "$TMP/fz/summary.shard-$i-of-3.json" >/dev/null; done
/usr/bin/python3 "$SCRIPTS/merge_fuzz.py" "$TMP/fz" 3 >/dev/null 2>"$TMP/err"; rc=$?
check "fuzz merge of 2 of 3 exits 2" test "$rc" -eq 2 -a -n "$(grep 'missing shard 3/3' "$TMP/err")"
"$PSP" fuzz "${F[@]}" --shard 3/3 --out "$TMP/f" --summary-json "$TMP/fz/summary.shard-3-of-3.json" >/dev/null
/usr/bin/python3 "$SCRIPTS/merge_fuzz.py" "$TMP/fz" 3 >/dev/null; rc=$?
check "fuzz merge exits 0" test "$rc" -eq 0
counts() { /usr/bin/python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); print(d["scenes"], d["bugs"], [(f["family"], f["scenes"], f["decisions"], f["wrong_decisions"]) for f in d["families"]])' "$1"; }
check "fuzz merged = one process" test "$(counts "$TMP/fz/summary.json")" = "$(counts "$TMP/fuzz-one.json")"

# 7. GNU parallel, the one-machine scheduler (README "Running on a cluster").
if command -v parallel >/dev/null; then
  parallel --will-cite --halt now,fail=1 -j 2 "$PSP" experiment "${E[@]}" --jobs 1 --out "$TMP/par" --shard {}/3 \
    ::: 1 2 3 >/dev/null 2>&1; rc=$?
  check "parallel: every shard exits 0" test "$rc" -eq 0
  "$PSP" experiment --merge --out "$TMP/par" --no-plots >/dev/null 2>&1
  check "parallel: merged = one process" same_rows "$TMP/par/merged-scenes.csv" "$TMP/one/scenes.csv"
fi
finish
