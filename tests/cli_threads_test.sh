#!/usr/bin/env bash
# Issue 13, item 4 on the command line: --threads N for build, check and
# experiment, "threads" in their JSON, the same files and counts for every N,
# the limits still stopping a parallel build (docs/parallel.md).
#   cli_threads_test.sh PSP
set -u
PSP="$1"
. "$(dirname "$0")/cli_lib.sh"
json() { /usr/bin/python3 -c "import json,sys; d=json.load(open(sys.argv[1])); print(d$2)" "$1"; }
# The JSON of a build without its times: what must not depend on --threads.
counts() { /usr/bin/python3 -c "
import json,sys
d=json.load(open(sys.argv[1]))
for k in ('build_seconds','trim_seconds','leaf_analysis_seconds','threads'): d.pop(k,None)
if 'certificate' in d: d['certificate'].pop('seconds',None)
print(json.dumps(d,sort_keys=True))" "$1"; }

# 1. build: "threads", the counts the same for 1..3 threads, the default.
for t in 1 2 3; do
  "$PSP" build --random 8 --seed 2 --trim cg --threads $t --json --quiet >"$TMP/b$t.json"
  check "build --threads $t: exit 0" [ $? -eq 0 ]
  check "build --threads $t: \"threads\": $t" [ "$(json "$TMP/b$t.json" "['threads']")" = "$t" ]
done
for t in 2 3; do check "build --threads $t: the counts of --threads 1" [ "$(counts "$TMP/b$t.json")" = "$(counts "$TMP/b1.json")" ]; done
"$PSP" build --random 4 --seed 1 --json --quiet >"$TMP/default.json"
check "build: --threads defaults to the CPUs ($(nproc))" [ "$(json "$TMP/default.json" "['threads']")" = "$(nproc)" ]
"$PSP" build --random 4 --threads 0 --quiet >/dev/null 2>&1
check "build --threads 0: exit 2" [ $? -eq 2 ]

# 2. --certify: the same three files, byte for byte; the checker verifies each.
for t in 1 3; do
  "$PSP" build --random 6 --seed 3 --trim cgv --threads $t --certify "$TMP/c$t" --json --quiet >"$TMP/c$t.json"
  check "build --certify --threads $t: exit 0" [ $? -eq 0 ]
done
for f in scene.off tree.psptree certificate.pspcert; do
  check "--certify: $f the same bytes for 1 and 3 threads" cmp -s "$TMP/c1/$f" "$TMP/c3/$f"
done
check "--certify: the build ran on one thread" [ "$(json "$TMP/c3.json" "['threads']")" = "1" ]
for t in 1 2; do
  "$PSP" check "$TMP/c1/scene.off" "$TMP/c1/tree.psptree" "$TMP/c1/certificate.pspcert" --threads $t --json >"$TMP/k$t.json"
  check "check --threads $t: VERIFIED" [ "$(json "$TMP/k$t.json" "['verdict']")" = "VERIFIED" ]
  check "check --threads $t: \"threads\": $t" [ "$(json "$TMP/k$t.json" "['threads']")" = "$t" ]
done
/usr/bin/python3 -c "
import json,sys
a,b=(json.load(open(f)) for f in sys.argv[1:])
for d in (a,b): d.pop('seconds'); d.pop('threads')
sys.exit(a!=b)" "$TMP/k1.json" "$TMP/k2.json"
check "check: the same report for 1 and 2 threads" [ $? -eq 0 ]
# A tampered certificate: the same REJECTED line for 1 and 2 threads.
sed -E '0,/^(side [0-9]+ [+-]) [0-9]+ /s//\1 7777777 /' "$TMP/c1/certificate.pspcert" >"$TMP/bad.pspcert"
for t in 1 2; do
  "$PSP" check "$TMP/c1/scene.off" "$TMP/c1/tree.psptree" "$TMP/bad.pspcert" --threads $t >"$TMP/bad$t.txt"
  check "check --threads $t of a tampered certificate: exit 1" [ $? -eq 1 ]
done
check "check: the same REJECTED line for 1 and 2 threads" cmp -s "$TMP/bad1.txt" "$TMP/bad2.txt"
check "check: the tampered side fact is named" grep -q "do not sum" "$TMP/bad1.txt"
"$PSP" check "$TMP/c1/scene.off" "$TMP/c1/tree.psptree" "$TMP/c1/certificate.pspcert" --threads x >/dev/null 2>&1
check "check --threads x: exit 2" [ $? -eq 2 ]

# 3. Limits stop a parallel build: exit 3, nothing written.
"$PSP" build --random 8 --seed 2 --threads 2 --max-nodes 100 --quiet >/dev/null 2>&1
check "build --threads 2 --max-nodes 100: exit 3" [ $? -eq 3 ]

# 4. experiment: "threads" and "jobs"; the rows (times aside) the same.
for c in "1 1" "2 2"; do
  set -- $c
  "$PSP" experiment --max-n 5 --scenes 2 --jobs $1 --threads $2 --out "$TMP/e$1$2" --no-plots --json --quiet \
    >"$TMP/e$1$2.json" 2>/dev/null
  check "experiment --jobs $1 --threads $2: exit 0" [ $? -eq 0 ]
  check "experiment: \"threads\": $2" [ "$(json "$TMP/e$1$2.json" "['threads']")" = "$2" ]
  check "experiment: \"jobs\": $1" [ "$(json "$TMP/e$1$2.json" "['jobs']")" = "$1" ]
done
rows() { /usr/bin/python3 -c "
import csv,sys
r=list(csv.DictReader(open(sys.argv[1])))
for x in sorted(r,key=lambda x:(int(x['n']),int(x['seed']))):
  print(','.join(v for k,v in x.items() if not k.endswith('seconds')))" "$1"; }
check "experiment: the same rows for jobs x threads 1x1 and 2x2" \
  [ "$(rows "$TMP/e11/scenes.csv")" = "$(rows "$TMP/e22/scenes.csv")" ]
"$PSP" experiment --max-n 2 --scenes 1 --threads 2 --out "$TMP/e-default" --no-plots --json --quiet \
  >"$TMP/ed.json" 2>"$TMP/ed.err"
want=$(( $(nproc) / 2 )); [ "$want" -lt 1 ] && want=1
check "experiment --threads 2 without --jobs: CPUs / 2 jobs" [ "$(json "$TMP/ed.json" "['jobs']")" = "$want" ]
"$PSP" experiment --max-n 2 --scenes 1 --jobs 1 --out "$TMP/e-jobs" --no-plots --json --quiet \
  >"$TMP/ej.json" 2>"$TMP/ej.err"
check "experiment --jobs 1 without --threads: threads default to the jobs" [ "$(json "$TMP/ej.json" "['threads']")" = "1" ]
check "experiment --jobs 1: one thread running at most" grep -q "up to 1 threads per scene, 1 running at most, 1 jobs$" "$TMP/ej.err"
"$PSP" experiment --max-n 2 --scenes 1 --jobs 2 --threads 3 --out "$TMP/e-both" --no-plots --quiet 2>"$TMP/eb.err" >/dev/null
check "experiment --jobs 2 --threads 3: 6 slots" grep -q "up to 3 threads per scene, 6 running at most, 2 jobs$" "$TMP/eb.err"
finish
