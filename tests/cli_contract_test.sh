#!/usr/bin/env bash
# The machine contract of every command (docs/exit-codes.md): each row of
# the one exit-code table, per command; `-` for standard input; the version.
set -u
PSP="$1"
PSP_CHECK="$2"
DATA="$3"
ROOT="$4"
. "$(dirname "$0")/cli_lib.sh"
# exits WANT NAME COMMAND...: the command's exit code is WANT (output to
# $STDOUT, default $TMP/out, and $TMP/err).
exits() {
  local want="$1" name="$2"; shift 2
  "$@" >"${STDOUT:-$TMP/out}" 2>"$TMP/err" </dev/null; local rc=$?
  check "$name: exit $want (got $rc)" test "$rc" -eq "$want"
}
# full NAME COMMAND...: a result written to a full disk is no result: exit 4.
full() {
  [ -w /dev/full ] || return 0
  local name="$1"; shift
  STDOUT=/dev/full exits $INTERNAL "$name: stdout full" "$@"
}
OK=0 REJECTED=1 USAGE=2 LIMIT=3 INTERNAL=4

# Fixtures: a certified CG tree, a wrong tree, a malformed one.
"$PSP" build --random 3 --seed 2 --trim cg --certify "$TMP/c" --quiet >/dev/null
S="$TMP/c/scene.off" T="$TMP/c/tree.psptree" C="$TMP/c/certificate.pspcert"
sed 's/^l \([0-9]*\) n /l \1 e /' "$T" >"$TMP/wrong.psptree"
printf 'PSPTREE 1.0\nwindow 0 0 1\n' >"$TMP/bad.psptree"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n1 0 zz\n3 0 1 2\n' >"$TMP/bad.off"
touch "$TMP/a-file"
CONE="$DATA/skeleton_counterexample.pspcone"
sed 's/^inside .*/inside 0 0 0 1 1 1/' "$CONE" >"$TMP/refuted.pspcone"
grep -v '^inside' "$CONE" >"$TMP/malformed.pspcone"

# build
exits $OK "build" "$PSP" build --random 2 --quiet
exits $REJECTED "build: facts not certified" "$PSP" build "$DATA/uncertified_huge.off" --certify "$TMP/h" --quiet
exits $USAGE "build: unknown option" "$PSP" build --random 2 --bogus
exits $USAGE "build: malformed scene" "$PSP" build "$TMP/bad.off"
exits $USAGE "build: missing scene" "$PSP" build "$TMP/none.off"
exits $USAGE "build: certificates need exact arithmetic" "$PSP" build --random 2 --arith double --certify "$TMP/d"
exits $LIMIT "build: --max-nodes" "$PSP" build --random 6 --max-nodes 100 --quiet
exits $INTERNAL "build: --certify into a file" "$PSP" build --random 2 --certify "$TMP/a-file" --quiet
full "build" "$PSP" build --random 2 --quiet --json
# render
exits $OK "render" "$PSP" render "$S" --size 16x16 --out "$TMP/v.png"
exits $OK "render: scene on stdin" sh -c '"$0" render - --size 16x16 --out "$1" <"$2"' "$PSP" "$TMP/v2.png" "$S"
exits $USAGE "render: eye outside the window" "$PSP" render "$S" --view 1e9,0,0 --out "$TMP/v3.png"
exits $USAGE "render: malformed scene" "$PSP" render "$TMP/bad.off" --out "$TMP/v4.png"
exits $USAGE "render: two stdin" "$PSP" render - --tree - --out "$TMP/v5.png"
check "render: nothing written on failure" test ! -e "$TMP/v3.png" -a ! -e "$TMP/v4.png" -a ! -e "$TMP/v5.png"
# visible
exits $OK "visible: VISIBLE" "$PSP" visible "$S" --target-face 0
exits $OK "visible: HIDDEN" "$PSP" visible "$DATA/hidden_square.off" --target-face 1 --window 0,0,10,10,0
exits $OK "visible: scene on stdin" sh -c '"$0" visible - --target-face 0 <"$1"' "$PSP" "$S"
exits $USAGE "visible: no target" "$PSP" visible "$S"
exits $USAGE "visible: face out of range" "$PSP" visible "$S" --target-face 99
exits $USAGE "visible: malformed scene" "$PSP" visible "$TMP/bad.off" --target-face 0
full "visible" "$PSP" visible "$S" --target-face 0 --json
# visible: the source as a polygon (inline, a file, a face), the target as a polygon or an object
H="$DATA/hidden_square.off" SQ="0,0,0;10,0,0;10,10,0;0,10,0"
exits $OK "visible: --source inline" "$PSP" visible "$H" --source "$SQ" --target-face 1
check "visible: --source inline: HIDDEN" grep -q '^HIDDEN' "$TMP/out"
exits $OK "visible: --source facing down" "$PSP" visible "$H" --source "0,10,0;10,10,0;10,0,0;0,0,0" --target-face 0
check "visible: facing down sees nothing above" grep -q '^HIDDEN' "$TMP/out"
exits $OK "visible: --source far beside the wall" "$PSP" visible "$H" --source "195,0,0;205,0,0;205,10,0;195,10,0" --target-face 1 --json
check "visible: beside the wall: VISIBLE" grep -q '"answer": "VISIBLE"' "$TMP/out"
printf 'OFF\n3 1 0\n0 0 0\n10 0 0\n0 10 0\n3 0 1 2\n' >"$TMP/tri.off"
exits $OK "visible: --source FILE" "$PSP" visible "$H" --source "$TMP/tri.off" --target-face 0
check "visible: --source FILE: the wall is VISIBLE" grep -q '^VISIBLE' "$TMP/out"
exits $OK "visible: --source-face" "$PSP" visible "$H" --source-face 0 --target-face 1
check "visible: from the wall, the square is VISIBLE" grep -q '^VISIBLE' "$TMP/out"
exits $OK "visible: --target POLY" "$PSP" visible "$H" --source "$SQ" --target "1,1,3;2,1,3;2,2,3" --json
check "visible: a target under the wall is VISIBLE" grep -q '"target": \[2\]' "$TMP/out"
exits $OK "visible: --target-object" "$PSP" visible "$H" --source "$SQ" --target-object 1
exits $USAGE "visible: non-convex source" "$PSP" visible "$H" --source "0,0,0;4,0,0;1,1,0;0,4,0" --target-face 1
exits $USAGE "visible: --source and --window" "$PSP" visible "$H" --source "$SQ" --window 0,0,10,10,0 --target-face 1
exits $USAGE "visible: a source file of two faces" "$PSP" visible "$H" --source "$H" --target-face 1
exits $USAGE "visible: unknown object" "$PSP" visible "$H" --source "$SQ" --target-object chair
exits $USAGE "visible: two targets" "$PSP" visible "$H" --target-face 1 --target-object 1
# pvs
exits $OK "pvs" "$PSP" pvs "$H" --source "$SQ" --quiet
check "pvs: the wall VISIBLE, the square HIDDEN" grep -qz 'face 0: VISIBLE.*face 1: HIDDEN' "$TMP/out"
exits $OK "pvs: scene on stdin" sh -c '"$0" pvs - --source "$1" --quiet <"$2"' "$PSP" "$SQ" "$H"
exits $OK "pvs --csv" "$PSP" pvs "$H" --source "$SQ" --csv --quiet
check "pvs --csv: a header and a row per face" test "$(wc -l <"$TMP/out")" -eq 3
exits $OK "pvs --shard 2/2" "$PSP" pvs "$H" --source "$SQ" --shard 2/2 --json --quiet
check "pvs --shard 2/2: face 1 only" grep -q '"object": 1,' "$TMP/out"
check "pvs --shard 2/2: one line" test "$(wc -l <"$TMP/out")" -eq 1
exits $OK "pvs --cells" "$PSP" pvs "$H" --cells "1,1,1;9,9,4" --quiet
# pvs --certify DIR and check --pvs DIR
exits $OK "pvs --certify" "$PSP" pvs "$H" --source "$SQ" --certify "$TMP/pc" --quiet
# pvs --cells --certify DIR: per cell its corners and each object's face files
exits $OK "pvs --cells --certify" "$PSP" pvs "$H" --cells "1,1,1;9,9,4;2,1,1" --certify "$TMP/pcc" --quiet
check "pvs --cells --certify: a HIDDEN object's six faces" test "$(ls "$TMP/pcc/cells/1/objects" | grep -c '^1\.face-[0-5]\.pspvcert$')" -eq 6
check "pvs --cells --certify: a VISIBLE object's one face" test "$(ls "$TMP/pcc/cells/1/objects" | grep -c '^0\.face-')" -eq 2
exits $OK "check --pvs: cells VERIFIED" "$PSP" check --pvs "$TMP/pcc"
check "check --pvs: cells counts" grep -q '^VERIFIED: 4 answers of 2 cells (2 VISIBLE, 2 HIDDEN, 0 rejected)' "$TMP/out"
exits $OK "pvs --cells --certify: shard 2/2 into the DIR again" "$PSP" pvs "$H" --cells "1,1,1;9,9,4;2,1,1" --shard 2/2 --certify "$TMP/pcc" --quiet
exits $OK "check --pvs: cells still VERIFIED" "$PSP" check --pvs "$TMP/pcc"
exits $USAGE "pvs --cells --certify: a DIR of another grid" "$PSP" pvs "$H" --cells "1,1,1;9,9,3;2,1,1" --certify "$TMP/pcc" --quiet
check "pvs --cells --certify: another grid: names the cell file" grep -q 'cells/0/cell.pspcell: holds another cell' "$TMP/err"
cp -r "$TMP/pcc" "$TMP/pcc-bad" && rm "$TMP/pcc-bad/cells/0/objects/1.face-3.pspquery" "$TMP/pcc-bad/cells/0/objects/1.face-3.pspvcert"
exits $REJECTED "check --pvs: cells: a HIDDEN face removed" "$PSP" check --pvs "$TMP/pcc-bad"
check "check --pvs: cells: names cell, object and face" grep -q '^cells/0/objects/1.face-3.pspquery: REJECTED: cell 0, object 1, face 3 (+y): no files' "$TMP/out"
rm -rf "$TMP/pcc-bad" && cp -r "$TMP/pcc" "$TMP/pcc-bad" && sed -i 's/^hi 5 9 4/hi 5 9 7/' "$TMP/pcc-bad/cells/0/cell.pspcell"
exits $REJECTED "check --pvs: cells: the cell moved" "$PSP" check --pvs "$TMP/pcc-bad"
check "check --pvs: cells: the faces not the cell's" grep -q "^cells/0/objects/1.face-0.pspquery: REJECTED: cell 0, object 1, face 0 (-x): the query's source .* is not the cell's face 0" "$TMP/out"
printf 'PSPCELL 1.0\nlo 1 1 1\nhi 5 9\nend\n' >"$TMP/pcc-bad/cells/0/cell.pspcell"
exits $REJECTED "check --pvs: cells: a malformed cell file" "$PSP" check --pvs "$TMP/pcc-bad"
check "check --pvs: cells: names the cell file" grep -q "^cells/0/cell.pspcell: REJECTED: cells/0/cell.pspcell:3: 'hi' needs 3 values" "$TMP/out"
mkdir "$TMP/pcc-bad/objects"
exits $USAGE "check --pvs: objects/ and cells/" "$PSP" check --pvs "$TMP/pcc-bad"
exits $USAGE "pvs --certify: a DIR of another scene" "$PSP" pvs "$S" --source "$SQ" --certify "$TMP/pc" --quiet
exits $INTERNAL "pvs --certify into a file" "$PSP" pvs "$H" --source "$SQ" --certify "$TMP/a-file" --quiet
exits $OK "check --pvs: VERIFIED" "$PSP" check --pvs "$TMP/pc"
check "check --pvs: the counts" grep -q '^VERIFIED: 2 objects (1 VISIBLE, 1 HIDDEN, 0 rejected)' "$TMP/out"
exits $OK "psp-check --pvs" "$PSP_CHECK" --pvs "$TMP/pc"
exits $OK "pvs --certify: a target an occluder crosses" "$PSP" pvs "$DATA/crossing_target.off" --window 20,0,30,10,0 --certify "$TMP/px" --quiet
check "pvs --certify: crossing: every object's files" test -e "$TMP/px/objects/0.pspquery" -a -e "$TMP/px/objects/0.pspvcert" -a -e "$TMP/px/objects/2.pspvcert"
exits $OK "check --pvs: crossing: VERIFIED" "$PSP" check --pvs "$TMP/px"
cp -r "$TMP/pc" "$TMP/pc-bad" && sed -i 's/^answer HIDDEN/answer VISIBLE/' "$TMP/pc-bad/objects/1.pspvcert"
exits $REJECTED "check --pvs: a tampered object" "$PSP" check --pvs "$TMP/pc-bad"
check "check --pvs: names it" grep -q '^objects/1.pspquery: REJECTED' "$TMP/out"
exits $USAGE "check --pvs: a missing DIR" "$PSP" check --pvs "$TMP/none"
exits $USAGE "check --pvs: not one DIR" "$PSP" check --pvs
exits $USAGE "check --pvs and --visible" "$PSP" check --pvs --visible "$TMP/pc"
mkdir -p "$TMP/pc-empty/objects" && cp "$H" "$TMP/pc-empty/scene.off"
exits $USAGE "check --pvs: no object" "$PSP" check --pvs "$TMP/pc-empty"
full "check --pvs" "$PSP" check --pvs "$TMP/pc" --json
"$PSP" gen --terrain 30 -o "$TMP/terrain30.off"
exits $LIMIT "pvs: --time-limit" "$PSP" pvs "$TMP/terrain30.off" --time-limit 0.2 --json --quiet
check "pvs: --time-limit: nothing on stdout" test ! -s "$TMP/out"
exits $USAGE "pvs: bad --time-limit" "$PSP" pvs "$H" --source "$SQ" --time-limit 0
exits $OK "visible: --time-limit not reached" "$PSP" visible "$H" --source "$SQ" --target-face 1 --time-limit 60
exits $USAGE "pvs: bad shard" "$PSP" pvs "$H" --source "$SQ" --shard 3/2
exits $USAGE "pvs: --cells and --source" "$PSP" pvs "$H" --source "$SQ" --cells "1,1,1;9,9,4"
exits $USAGE "pvs: flat --cells" "$PSP" pvs "$H" --cells "1,1,1;9,9,1"
exits $USAGE "pvs: --json and --csv" "$PSP" pvs "$H" --source "$SQ" --json --csv
exits $USAGE "pvs: malformed scene" "$PSP" pvs "$TMP/bad.off" --source "$SQ"
full "pvs" "$PSP" pvs "$H" --source "$SQ" --json --quiet
# visible --certify DIR, check --visible DIR (docs/visible-certificate-format.md)
exits $OK "visible --certify: HIDDEN" "$PSP" visible "$H" --source "$SQ" --target-face 1 --certify "$TMP/vh"
check "visible --certify: the three files" test -s "$TMP/vh/scene.off" -a -s "$TMP/vh/query.pspquery" -a -s "$TMP/vh/certificate.pspvcert"
exits $OK "visible --certify: VISIBLE" "$PSP" visible "$H" --source "$SQ" --target-face 0 --certify "$TMP/vv"
exits $INTERNAL "visible --certify into a file" "$PSP" visible "$H" --source "$SQ" --target-face 1 --certify "$TMP/a-file/x"
# A wall piercing the target: HIDDEN, certified with a cut (format 1.1), verified; JSON says written.
exits $OK "visible --certify: a crossing occluder" "$PSP" visible "$DATA/crossing_target.off" --window 20,0,30,10,0 --target-face 0 --certify "$TMP/vx" --json
check "visible --certify: crossing: written, nothing uncertified" grep -q '"certificate": {"dir": "[^"]*", "written": true, "uncertified": 0}' "$TMP/out"
check "visible --certify: crossing: format 1.1 with the cut" grep -q '^cut 0 1 -1 0 0 -5$' "$TMP/vx/certificate.pspvcert"
exits $OK "check --visible: crossing: VERIFIED" "$PSP" check --visible "$TMP/vx"
check "check --visible: crossing: says the cuts" grep -q '(1 cuts by occluders. planes, 2 pieces)' "$TMP/out"
exits $OK "psp-check --visible: crossing" "$PSP_CHECK" --visible "$TMP/vx"
mkdir -p "$TMP/vxbad" && cp "$TMP/vx/"* "$TMP/vxbad/" && sed -i 's/^cut 0 1 -1 0 0 -5$/cut 0 1 -1 0 0 -6/' "$TMP/vxbad/certificate.pspvcert"
exits $REJECTED "check --visible: crossing: the cut plane moved" "$PSP" check --visible "$TMP/vxbad"
check "check --visible: crossing: the cut plane moved: named" grep -q 'certificate.pspvcert:6: cut by polygon 1: the plane is not the polygon.s' "$TMP/out"
mkdir -p "$TMP/vbad" "$TMP/vtrunc" "$TMP/vhuge"
cp "$TMP/vh/"* "$TMP/vbad/"; cp "$TMP/vh/"* "$TMP/vtrunc/"; cp "$TMP/vh/"* "$TMP/vhuge/"
sed -i 's/^answer HIDDEN/answer VISIBLE/' "$TMP/vbad/query.pspquery"
head -n 8 "$TMP/vh/certificate.pspvcert" >"$TMP/vtrunc/certificate.pspvcert"
sed -i "s/^side 0 [0-9]*/side 0 $(printf '9%.0s' $(seq 1 20001))/" "$TMP/vhuge/certificate.pspvcert"
# tables
exits $OK "tables" "$PSP" tables
exits $OK "tables --json" "$PSP" tables --json
exits $USAGE "tables: both formats" "$PSP" tables --json --markdown
exits $USAGE "tables: an argument" "$PSP" tables trims
full "tables" "$PSP" tables --json
# check / psp-check
# run_checker NAME ARGS...: `psp check` or `psp-check`, which share one table.
run_checker() { if [ "$1" = check ]; then shift; "$PSP" check "$@"; else shift; "$PSP_CHECK" "$@"; fi; }
for n in check psp-check; do
  c="run_checker $n"
  exits $OK "$n: VERIFIED" $c "$S" "$T" "$C"
  exits $REJECTED "$n: REJECTED" $c "$S" "$TMP/wrong.psptree" "$C"
  exits $REJECTED "$n: no certificate, nothing verified" $c "$S" "$T"
  exits $USAGE "$n: malformed tree" $c "$S" "$TMP/bad.psptree" "$C"
  exits $USAGE "$n: malformed scene" $c "$TMP/bad.off" "$T" "$C"
  exits $USAGE "$n: unreadable certificate" $c "$S" "$T" "$TMP/none.pspcert"
  exits $USAGE "$n: unknown option" $c "$S" "$T" "$C" --bogus
  exits $USAGE "$n: bad --time-limit" $c "$S" "$T" "$C" --time-limit x
  exits $LIMIT "$n: --time-limit" $c "$S" "$T" "$C" --time-limit 0.000001
  exits $LIMIT "$n: --max-memory" $c "$S" "$T" "$C" --max-memory 5 --json
  check "$n: --max-memory --json: stdout empty, the reason on stderr" test ! -s "$TMP/out" -a -s "$TMP/err"
  full "$n" $c "$S" "$T" "$C"
  exits $OK "$n --cone: VERIFIED" $c --cone "$CONE"
  exits $REJECTED "$n --cone: REJECTED" $c --cone "$TMP/refuted.pspcone"
  exits $USAGE "$n --cone: malformed" $c --cone "$TMP/malformed.pspcone"
  exits $USAGE "$n --cone: two files" $c --cone "$CONE" "$CONE"
  exits $OK "$n --visible: HIDDEN VERIFIED" $c --visible "$TMP/vh"
  check "$n --visible: says HIDDEN" grep -q '^VERIFIED: HIDDEN' "$TMP/out"
  exits $OK "$n --visible: VISIBLE VERIFIED" $c --visible "$TMP/vv"
  exits $REJECTED "$n --visible: answer changed" $c --visible "$TMP/vbad"
  check "$n --visible: names the file, line and reason" grep -q 'certificate.pspvcert:5: the certificate proves HIDDEN, the query says VISIBLE' "$TMP/out"
  exits $USAGE "$n --visible: truncated" $c --visible "$TMP/vtrunc"
  exits $USAGE "$n --visible: a huge number" $c --visible "$TMP/vhuge"
  exits $USAGE "$n --visible: missing DIR" $c --visible "$TMP/none"
  exits $USAGE "$n --visible: two DIRs" $c --visible "$TMP/vh" "$TMP/vv"
  exits $USAGE "$n --visible: no DIR" $c --visible
  exits $LIMIT "$n --visible: --time-limit" $c --visible "$TMP/vh" --time-limit 0.000001
done
# audit
exits $OK "audit: CORRECT" "$PSP" audit "$S" "$T"
check "audit: says CORRECT" grep -q '^CORRECT' "$TMP/out"
exits $REJECTED "audit: WRONG" "$PSP" audit "$S" "$TMP/wrong.psptree"
exits $REJECTED "audit: a tree of another scene" "$PSP" audit "$DATA/vectors/one_above.off" "$T"
exits $USAGE "audit: malformed tree" "$PSP" audit "$S" "$TMP/bad.psptree"
exits $USAGE "audit: one file" "$PSP" audit "$S"
full "audit" "$PSP" audit "$S" "$T"
# query
Q=("$DATA/vectors/one_above.off" --window 0,0,4,4,0)
exits $OK "query" "$PSP" query "${Q[@]}" --line 2,5/3,0,2,5/3,10
exits $USAGE "query: a bad line" "$PSP" query "${Q[@]}" --line 1,2,3
exits $USAGE "query: --line and --batch" "$PSP" query "${Q[@]}" --line 2,5/3,0,2,5/3,10 --batch
printf 'nonsense\n' | "$PSP" query "${Q[@]}" --batch >/dev/null 2>&1
check "query --batch: a malformed line exits 2" test $? -eq $USAGE
full "query" "$PSP" query "${Q[@]}" --line 2,5/3,0,2,5/3,10
# experiment
exits $OK "experiment" "$PSP" experiment --max-n 1 --scenes 1 --out "$TMP/e" --no-plots --quiet
exits $USAGE "experiment: bad shard" "$PSP" experiment --shard 3/2 --out "$TMP/e2"
exits $INTERNAL "experiment: --out is a file" "$PSP" experiment --max-n 1 --scenes 1 --out "$TMP/a-file" --no-plots
# fuzz
exits $OK "fuzz" "$PSP" fuzz --max-scenes 2 --size 2 --quiet --out "$TMP/f"
exits $USAGE "fuzz: unknown family" "$PSP" fuzz --family nope
exits $USAGE "fuzz: --junit with --replay" "$PSP" fuzz --replay "$S" --junit "$TMP/j.xml"
exits $USAGE "fuzz: malformed replay scene" "$PSP" fuzz --replay "$TMP/bad.off"
exits $INTERNAL "fuzz: --junit into a missing directory" "$PSP" fuzz --max-scenes 1 --size 2 --quiet --out "$TMP/f" --junit "$TMP/no/j.xml"
check "fuzz: no half-written report" test ! -e "$TMP/no"
# theorem
exits $OK "theorem" "$PSP" theorem size-bound --scenes 1 --max-n 2 --quiet --out "$TMP/t"
exits $USAGE "theorem: unknown claim" "$PSP" theorem no-such-claim
exits $OK "theorem --list" "$PSP" theorem --list
# mesh-info
exits $OK "mesh-info" "$PSP" mesh-info "$S"
exits $OK "mesh-info: scene on stdin" sh -c '"$0" mesh-info - --json <"$1"' "$PSP" "$S"
check "mesh-info: stdin named stdin" grep -q '"file": "stdin"' "$TMP/out"
exits $USAGE "mesh-info: malformed scene" "$PSP" mesh-info "$TMP/bad.off"
exits $USAGE "mesh-info: missing scene" "$PSP" mesh-info "$TMP/none.off"
exits $USAGE "mesh-info: bad --objects" "$PSP" mesh-info "$S" --objects nope
exits $USAGE "mesh-info: a range past the end" "$PSP" mesh-info "$S" --objects ranges:0-99
full "mesh-info" "$PSP" mesh-info "$S" --json
# gen
exits $OK "gen" "$PSP" gen -n 2 -o "$TMP/g.off"
exits $USAGE "gen: no --triangles" "$PSP" gen
exits $USAGE "gen: a box too small" "$PSP" gen -n 500 --size 2
exits $INTERNAL "gen: into a missing directory" "$PSP" gen -n 2 -o "$TMP/no/g.off"
full "gen" "$PSP" gen -n 2
# psp itself
exits $USAGE "psp: unknown command" "$PSP" nonsense
exits $USAGE "psp: no command" "$PSP"
exits $OK "psp --help" "$PSP" --help

# `-` is standard input, once per run.
"$PSP" gen -n 3 --seed 4 | "$PSP" build - --json --quiet >"$TMP/piped.json"
"$PSP" build "$TMP/g.off" --json --quiet >/dev/null
"$PSP" gen -n 3 --seed 4 -o "$TMP/s4.off"
"$PSP" build "$TMP/s4.off" --json --quiet >"$TMP/file.json"
counts() { grep -oE '"(leaves|nodes|height|window)": ("[^"]*"|[0-9]+)' "$1" | tr '\n' ' '; }
check "gen | build - equals the file's build" test "$(counts "$TMP/piped.json")" = "$(counts "$TMP/file.json")"
check "a piped scene is named stdin" grep -q '"scene": "stdin"' "$TMP/piped.json"
printf 'v 0 0 1\nv 4 0 1\nv 0 4 1\nf 1 2 3\n' >"$TMP/tri.obj"
"$PSP" build - --window 0,0,4,4,0 --json --quiet <"$TMP/tri.obj" >"$TMP/obj.json"; rc=$?
check "an OBJ scene on stdin is read as OBJ" test "$rc" -eq 0 -a "$(counts "$TMP/obj.json")" = "$("$PSP" build "$TMP/tri.obj" --window 0,0,4,4,0 --json --quiet | counts /dev/stdin)"
"$PSP" build - <"$TMP/bad.off" 2>"$TMP/err" >/dev/null; rc=$?
check "a malformed scene on stdin: exit 2, stdin:LINE" test "$rc" -eq 2 && grep -q "stdin:5: z coordinate" "$TMP/err"
for n in check psp-check; do
  c="run_checker $n"
  $c - "$T" "$C" <"$S" >"$TMP/out"; check "$c: scene on stdin VERIFIED" grep -q VERIFIED "$TMP/out"
  $c "$S" - "$C" <"$T" >"$TMP/out"; check "$c: tree on stdin VERIFIED" grep -q VERIFIED "$TMP/out"
  $c "$S" "$T" - <"$C" >"$TMP/out"; check "$c: certificate on stdin VERIFIED" grep -q VERIFIED "$TMP/out"
  $c "$S" - "$C" <"$TMP/bad.psptree" >"$TMP/out"; rc=$?
  check "$c: a malformed tree on stdin: exit 2, stdin:LINE" test "$rc" -eq 2 && grep -q "stdin:2" "$TMP/out"
  $c --cone - <"$CONE" >"$TMP/out"; check "$c --cone: stdin VERIFIED" grep -q VERIFIED "$TMP/out"
  exits $USAGE "$c: two -" $c - - "$C"
  exits $USAGE "$c: three -" $c - - -
done
"$PSP" audit - "$T" <"$S" >"$TMP/out"; check "audit: scene on stdin" grep -q CORRECT "$TMP/out"
"$PSP" audit "$S" - <"$T" >"$TMP/out"; check "audit: tree on stdin" grep -q CORRECT "$TMP/out"
exits $USAGE "audit: two -" "$PSP" audit - -
check "audit: two - named" grep -q "the scene and the tree both name it" "$TMP/err"
"$PSP" query - --window 0,0,4,4,0 --line 2,5/3,0,2,5/3,10 <"$DATA/vectors/one_above.off" >"$TMP/out"
check "query: scene on stdin" grep -q '"visible": 0' "$TMP/out"
exits $USAGE "query: - with --batch" "$PSP" query - --batch
"$PSP" fuzz --replay - <"$TMP/g.off" >"$TMP/out"; check "fuzz --replay -" grep -q "exact build" "$TMP/out"

# build --source: a tree whose header is any convex source polygon (PSPTREE
# 1.2, PSPCERT 1.1), certified and checked; the window's corners give the
# window's files byte for byte; the header flags exclude each other.
TRI="0,0,-10;64,0,-30;0,64,-20"
exits $OK "build --source" "$PSP" build --random 3 --seed 1 --size 64 --source "$TRI" --trim cgv --certify "$TMP/sc" --quiet
check "build --source: a source line in the tree" grep -qx 'source 3 0,0,-10 64,0,-30 0,64,-20' "$TMP/sc/tree.psptree"
check "build --source: format 1.2" test "$(head -1 "$TMP/sc/tree.psptree")" = "PSPTREE 1.2"
check "build --source: certificate 1.1 with the same line" test "$(sed -n '1p;3p' "$TMP/sc/certificate.pspcert" | tr '\n' '|')" = "PSPCERT 1.1|source 3 0,0,-10 64,0,-30 0,64,-20|"
check "build --source: scene.off names the source" grep -qx "# psp-source: $TRI" "$TMP/sc/scene.off"
exits $OK "check: a source tree VERIFIED" "$PSP" check "$TMP/sc/scene.off" "$TMP/sc/tree.psptree" "$TMP/sc/certificate.pspcert"
exits $OK "psp-check: a source tree VERIFIED" "$PSP_CHECK" "$TMP/sc/scene.off" "$TMP/sc/tree.psptree" "$TMP/sc/certificate.pspcert"
sed 's/^source 3 0,0,-10 64,0,-30 0,64,-20$/source 3 0,0,-10 64,0,-30 0,0,-10/' "$TMP/sc/tree.psptree" >"$TMP/sc-bad.psptree"
exits $USAGE "check: a degenerate source line" "$PSP_CHECK" "$TMP/sc/scene.off" "$TMP/sc-bad.psptree" "$TMP/sc/certificate.pspcert"
check "check: the degenerate source line is named" grep -q "the source line: the source polygon" "$TMP/out"
exits $OK "build --json --source" "$PSP" build "$TMP/sc/scene.off" --json --quiet
check "build --json: the scene's psp-source comment is the default header" grep -q '"window": null, "source": "0,0,-10;64,0,-30;0,64,-20"' "$TMP/out"
exits $OK "build --source-face" "$PSP" build "$TMP/sc/scene.off" --source-face 0 --json --quiet
exits $OK "build --source a one-face file" "$PSP" build --random 3 --seed 1 --size 64 --source "$TMP/tri.off" --quiet
exits $USAGE "build --source and --window" "$PSP" build --random 3 --source "$TRI" --window 0,0,1,1,0
check "build --source and --window: the message says so" grep -q "give one of --source, --source-face and --window" "$TMP/err"
exits $USAGE "build: a non-convex --source" "$PSP" build --random 3 --source "0,0,0;4,0,0;1,1,0;0,4,0"
exits $USAGE "build --trim v: a polygon behind the source" "$PSP" build --random 3 --size 64 --source-face 1 --trim v
"$PSP" build --random 3 --seed 2 --trim cg --window 0,0,65536,65536,-16384 --certify "$TMP/wc" --quiet >/dev/null
"$PSP" build --random 3 --seed 2 --trim cg --source "0,0,-16384;65536,0,-16384;65536,65536,-16384;0,65536,-16384" --certify "$TMP/ws" --quiet >/dev/null
check "build: the window's corners as --source give the window's tree" cmp -s "$TMP/wc/tree.psptree" "$TMP/ws/tree.psptree"
check "build: ... and its certificate" cmp -s "$TMP/wc/certificate.pspcert" "$TMP/ws/certificate.pspcert"
exits $OK "query --source" "$PSP" query --random 3 --seed 1 --size 64 --source "$TRI" --line 10,10,-30,12,12,100
check "query --source: the line crosses the source" grep -q '"in_tree": true' "$TMP/out"
exits $OK "render --tree of a source tree" "$PSP" render "$TMP/sc/scene.off" --tree "$TMP/sc/tree.psptree" --size 16x16 --out "$TMP/sv.png"
exits $USAGE "render: another header than the tree file's" "$PSP" render "$TMP/sc/scene.off" --tree "$TMP/sc/tree.psptree" --window 0,0,64,64,-16 --out "$TMP/sv2.png"

# The version: psp --version, psp-check --version, the project's version,
# and line 2 of the files psp writes.
want=$(sed -n 's/^project(psp VERSION \([0-9.]*\).*/\1/p' "$ROOT/CMakeLists.txt")
check "psp --version is the project's" test "$("$PSP" --version)" = "psp $want"
check "psp-check --version is the project's" test "$("$PSP_CHECK" --version)" = "psp $want"
check "the tree file names its producer" test "$(sed -n 2p "$T")" = "# producer: psp $want"
check "the certificate names its producer" test "$(sed -n 2p "$C")" = "# producer: psp $want"
# Old files without the line still verify, unchanged.
for d in renamed_trim other_window; do
  "$PSP_CHECK" "$DATA/hostile/$d/scene.off" "$DATA/hostile/$d/tree.psptree" "$DATA/hostile/$d/certificate.pspcert" >"$TMP/out"
  check "an old file ($d) still verifies" grep -q VERIFIED "$TMP/out"
done

finish
