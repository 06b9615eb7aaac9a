#!/usr/bin/env bash
# The command line's failure paths (issue 10): a certification that is not
# complete, concurrent writers, signals, write errors, experiment parameters
# and lock, query input limits and resource limits. Each check names what a
# user relies on: a failing command exits non-zero and leaves nothing behind.
set -u
PSP="$1"
DATA="$2"
CLI_LIB_ON_EXIT='kill $(jobs -p) 2>/dev/null;'
. "$(dirname "$0")/cli_lib.sh"
no_temporaries() { test -z "$(find "$1" -name '*.tmp*' 2>/dev/null)"; }

# 1. Coordinates of 1,250 digits: some real line cannot be certified. The
# build reports how many facts, exits 1 and writes no certificate at all.
"$PSP" build "$DATA/uncertified_huge.off" --certify "$TMP/huge" --quiet >"$TMP/out" 2>"$TMP/err"; rc=$?
check "uncertified facts exit 1" test "$rc" -eq 1
check "uncertified facts counted on stderr" grep -qE '^psp build: [0-9]+ facts? could not be certified' "$TMP/err"
check "no certificate directory left" test ! -e "$TMP/huge"
mkdir -p "$TMP/huge2"
"$PSP" build "$DATA/uncertified_huge.off" --certify "$TMP/huge2" --json --quiet >"$TMP/out" 2>/dev/null
check "an existing directory stays empty" test -z "$(ls -A "$TMP/huge2")"
check "json says not written" grep -q '"written": false' "$TMP/out"

# 2. Two certifying builds into one folder at once: unique temporaries, and
# the folder ends with one complete set that the checker verifies.
"$PSP" build --random 6 --seed 3 --certify "$TMP/both" --quiet >/dev/null 2>"$TMP/e1" & p1=$!
"$PSP" build --random 6 --seed 3 --certify "$TMP/both" --quiet >/dev/null 2>"$TMP/e2" & p2=$!
wait $p1; r1=$?; wait $p2; r2=$?
check "concurrent certify runs succeed" test "$r1" -eq 0 -a "$r2" -eq 0
"$PSP" check "$TMP/both/scene.off" "$TMP/both/tree.psptree" "$TMP/both/certificate.pspcert" >"$TMP/check" 2>&1
check "their certificate verifies" grep -q VERIFIED "$TMP/check"
check "no temporaries after concurrent runs" no_temporaries "$TMP/both"

# SIGINT and SIGTERM during a certify remove the temporaries, and the process
# dies of the signal (128 + signal). Job control, so that background jobs
# do not start with SIGINT ignored (the handler keeps an inherited SIG_IGN).
set -m
for sig in INT TERM; do
  dir="$TMP/sig$sig"
  "$PSP" build --random 12 --seed 1 --trim cgv --certify "$dir" --quiet >/dev/null 2>&1 & pid=$!
  for _ in $(seq 100); do
    [ -n "$(find "$dir" -name 'certificate.pspcert.tmp.*' 2>/dev/null)" ] && break
    sleep 0.1
  done
  check "SIG$sig: the certificate was being streamed" test -n "$(find "$dir" -name 'certificate.pspcert.tmp.*' 2>/dev/null)"
  sleep 0.3
  kill -s "$sig" "$pid"; wait "$pid"; rc=$?
  want=$((128 + $(kill -l "$sig")))
  check "SIG$sig: exit status $want" test "$rc" -eq "$want"
  check "SIG$sig: no temporaries left" no_temporaries "$dir"
  check "SIG$sig: no certificate left" test ! -e "$dir/certificate.pspcert"
done
set +m

# 3. A failed write to stdout is an error (iostream and printf output): exit
# 4, never 1, which is an answer (docs/exit-codes.md).
if [ -w /dev/full ]; then
  "$PSP" build --random 2 --json --quiet >/dev/full 2>"$TMP/err"; rc=$?
  check "json to /dev/full exits 4" test "$rc" -eq 4
  check "json to /dev/full explained" grep -q "error writing to standard output" "$TMP/err"
  "$PSP" build --random 2 --quiet >/dev/full 2>"$TMP/err"; rc=$?
  check "printf summary to /dev/full exits 4" test "$rc" -eq 4
  check "printf summary to /dev/full explained" grep -q "error writing to standard output" "$TMP/err"
  "$PSP" gen --triangles 2 >/dev/full 2>/dev/null
  check "gen to /dev/full exits 4" test $? -eq 4
fi

# 4. The experiment records its parameters and refuses to resume, or merge,
# with others; a second experiment into a busy --out is refused.
"$PSP" experiment --max-n 2 --scenes 1 --size 1000 --out "$TMP/exp" --no-plots --quiet >/dev/null 2>&1
check "params recorded" grep -q '^size 1000$' "$TMP/exp/params.txt"
before=$(cat "$TMP/exp/scenes.csv")
"$PSP" experiment --max-n 2 --scenes 1 --size 2000 --out "$TMP/exp" --no-plots --quiet >/dev/null 2>"$TMP/err"; rc=$?
check "resume with another --size exits 2" test "$rc" -eq 2
check "resume mismatch named" grep -q "other parameters (size 1000, this run: 2000)" "$TMP/err"
check "rows untouched by the refused run" test "$before" = "$(cat "$TMP/exp/scenes.csv")"
"$PSP" experiment --max-n 2 --scenes 1 --size 1000 --out "$TMP/exp" --no-plots --quiet >/dev/null 2>"$TMP/err"
check "resume with the same --size works" grep -q "0 scenes to build (2 already" "$TMP/err"
"$PSP" experiment --max-n 2 --scenes 1 --size 2000 --out "$TMP/exp2k" --no-plots --quiet >/dev/null 2>&1
"$PSP" experiment --merge "$TMP/exp" "$TMP/exp2k" --out "$TMP/merged" --no-plots >/dev/null 2>"$TMP/err"; rc=$?
check "merge of other parameters exits 2" test "$rc" -eq 2
mkdir -p "$TMP/old" && cp "$TMP/exp/scenes.csv" "$TMP/old/"
"$PSP" experiment --max-n 2 --scenes 1 --out "$TMP/old" --no-plots --quiet >/dev/null 2>"$TMP/err"; rc=$?
check "rows without params.txt are refused" test "$rc" -eq 2 -a ! -e "$TMP/old/params.txt"
"$PSP" experiment --max-n 9 --scenes 50 --jobs 1 --out "$TMP/busy" --no-plots --quiet >/dev/null 2>&1 & bg=$!
for _ in $(seq 100); do grep -q "$bg" "$TMP/busy/experiment.lock" 2>/dev/null && break; sleep 0.1; done
"$PSP" experiment --max-n 2 --scenes 1 --out "$TMP/busy" --no-plots --quiet >/dev/null 2>"$TMP/err"; rc=$?
check "a busy --out exits 2" test "$rc" -eq 2
check "a busy --out names the pid" grep -q "$TMP/busy is in use by another psp experiment (pid $bg)" "$TMP/err"
kill "$bg"; wait "$bg" 2>/dev/null

# 5. query: a line that crosses the triangle downwards (not through the
# window) is in no leaf, still stabs the triangle, and sees nothing.
q=$("$PSP" query "$DATA/vectors/one_above.off" --window 0,0,4,4,0 --line 2,5/3,10,2,5/3,0)
check "query outside: in_tree false" grep -q '"in_tree": false' <<<"$q"
check "query outside: no leaf" grep -q '"leaf": null' <<<"$q"
check "query outside: stabs the triangle" grep -q '"stabbed": \[{"polygon": 0' <<<"$q"
check "query outside: visible null" grep -q '"visible": null' <<<"$q"
q=$("$PSP" query "$DATA/vectors/one_above.off" --window 0,0,4,4,0 --trim cg --line 2,5/3,0,2,5/3,10)
check "query inside: a leaf, visible 0" grep -qE '"in_tree": true.*"leaf": [0-9]+.*"visible": 0' <<<"$q"
# Endless input without newlines stops at 1 MiB, under a memory cap.
(ulimit -v 1000000; timeout 60 "$PSP" query "$DATA/vectors/one_above.off" --window 0,0,4,4,0 --batch </dev/zero >"$TMP/out" 2>"$TMP/err"); rc=$?
check "query --batch < /dev/zero exits 2 (malformed input)" test "$rc" -eq 2
check "the long line is reported" grep -q 'stdin:1: line longer than 1048576 bytes' "$TMP/out"
printf '{"line": [2,1,0,2,2,9]}\0\n{"line": [2,1,0,2,2,9]}\n' |
  "$PSP" query "$DATA/vectors/one_above.off" --window 0,0,4,4,0 --batch >"$TMP/out" 2>/dev/null; rc=$?
check "a NUL byte is an error" grep -q '"error": "stdin:1: a NUL byte in the line"' "$TMP/out"
check "the next line is still answered" grep -q '"through_window": true' "$TMP/out"
check "a NUL byte exits 2" test "$rc" -eq 2

# 6. Limits: exit 3, a clear message, nothing written.
"$PSP" build --random 6 --max-nodes 100 --certify "$TMP/lim" --quiet >/dev/null 2>"$TMP/err"; rc=$?
check "--max-nodes exits 3" test "$rc" -eq 3
check "--max-nodes explained" grep -q "more than the limit of 100 (--max-nodes 100); nothing written" "$TMP/err"
check "--max-nodes writes nothing" test ! -e "$TMP/lim"
start=$(date +%s)
"$PSP" build --random 14 --time-limit 1 --certify "$TMP/lim" --quiet >/dev/null 2>"$TMP/err"; rc=$?
check "--time-limit exits 3" test "$rc" -eq 3
check "--time-limit stops in time" test $(( $(date +%s) - start )) -le 10
check "--time-limit explained" grep -q "time limit" "$TMP/err"
check "--time-limit writes nothing" test ! -e "$TMP/lim"
# About 10 MB of address space at start; this build needs over 20.
"$PSP" build --random 10 --trim cgv --max-memory 14 --certify "$TMP/lim" --quiet >/dev/null 2>"$TMP/err"; rc=$?
check "--max-memory exits 3" test "$rc" -eq 3
check "--max-memory explained" grep -q "psp: out of memory (limit 14 MB)" "$TMP/err"
check "--max-memory leaves no temporaries" no_temporaries "$TMP/lim"
"$PSP" build --random 3 --max-nodes 100000 --time-limit 60 --max-memory 2000 --json --quiet >/dev/null
check "generous limits change nothing" test $? -eq 0
check "exit codes in --help" grep -q "3 a limit" <<<"$("$PSP" build --help)"

finish
