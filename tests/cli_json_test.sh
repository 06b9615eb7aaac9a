#!/usr/bin/env bash
# The JSON contract (docs/json-output.md): with --json, stdout holds exactly
# one JSON document (JSON Lines for query --batch) that validates against its
# schema in docs/schemas/, and carries the version psp --version prints. The
# validator itself must reject wrong documents (else this test proves
# nothing), and the fuzz reports for CI must be well-formed and agree.
set -u
PSP="$1"
PSP_CHECK="$2"
DATA="$3"
SCHEMAS="$4"
HERE=$(cd "$(dirname "$0")" && pwd)
PY=/usr/bin/python3  # Debian's, with python3-jsonschema (build.sh installs it)
. "$(dirname "$0")/cli_lib.sh"
valid() { "$PY" "$HERE/validate_json.py" "$SCHEMAS/$1.schema.json" "$2"; }
valid_lines() { "$PY" "$HERE/validate_json.py" --lines "$SCHEMAS/$1.schema.json" "$2"; }
invalid() { ! "$PY" "$HERE/validate_json.py" "$SCHEMAS/$1.schema.json" "$2" 2>/dev/null; }
version=$("$PSP" --version | sed 's/^psp //')
has_version() { grep -q "\"version\": \"$version\"" "$1"; }

check "every schema is a valid draft 2020-12 schema" "$PY" "$HERE/validate_json.py" --check-schemas "$SCHEMAS"

# run NAME SCHEMA EXPECTED_RC ARGS...: stdout to $TMP/NAME.json, validated.
run() {
  local name="$1" schema="$2" want="$3"; shift 3
  "$PSP" "$@" >"$TMP/$name.json" 2>"$TMP/$name.err"; local rc=$?
  check "$name: exit $want (got $rc)" test "$rc" -eq "$want"
  check "$name: valid $schema" valid "$schema" "$TMP/$name.json"
  check "$name: carries version $version" has_version "$TMP/$name.json"
}

"$PSP" build --random 3 --seed 2 --trim cg --certify "$TMP/cert" --quiet >/dev/null
run tables tables 0 tables --json
run visible visible 0 visible --random 4 --seed 3 --size 64 --target-face 1 --json
run visible_hidden visible 0 visible "$DATA/hidden_square.off" --target-face 1 --window 0,0,10,10,0 --json
check "visible_hidden: says HIDDEN" grep -q '"answer": "HIDDEN"' "$TMP/visible_hidden.json"
run visible_source visible 0 visible "$DATA/hidden_square.off" --source "0,0,0;10,0,0;10,10,0;0,10,0" --target-face 1 --json
"$PSP" pvs "$DATA/hidden_square.off" --source "0,0,0;10,0,0;10,10,0;0,10,0" --json --quiet >"$TMP/pvs.jsonl"
check "pvs: every line valid" valid_lines pvs-line "$TMP/pvs.jsonl"
check "pvs: one line per face" test "$(wc -l <"$TMP/pvs.jsonl")" -eq 2
"$PSP" pvs "$DATA/hidden_square.off" --cells "1,1,1;9,9,4;2,1,1" --json --quiet >"$TMP/pvs_cells.jsonl"
check "pvs --cells: every line valid" valid_lines pvs-line "$TMP/pvs_cells.jsonl"
check "pvs --cells: a line per cell and face" test "$(wc -l <"$TMP/pvs_cells.jsonl")" -eq 4
run fuzz_query fuzz-query 0 fuzz --query --max-cases 16 --json
run visible_certify visible 0 visible "$DATA/hidden_square.off" --target-face 1 --window 0,0,10,10,0 --certify "$TMP/vc" --json
check "visible_certify: says written" grep -q '"written": true' "$TMP/visible_certify.json"
run check_visible check-visible 0 check --visible "$TMP/vc" --json
check "check_visible: proves HIDDEN" grep -q '"answer": "HIDDEN"' "$TMP/check_visible.json"
sed -i 's/^answer HIDDEN/answer VISIBLE/' "$TMP/vc/query.pspquery"
run check_visible_rejected check-visible 1 check --visible "$TMP/vc" --json
check "check_visible_rejected: verdict REJECTED" grep -q '"verdict": "REJECTED"' "$TMP/check_visible_rejected.json"
"$PSP" pvs "$DATA/hidden_square.off" --window 0,0,10,10,0 --certify "$TMP/pc" --quiet >/dev/null
run check_pvs check-pvs 0 check --pvs "$TMP/pc" --json
check "check_pvs: counts both objects" grep -q '"objects": 2' "$TMP/check_pvs.json"
sed -i 's/^answer HIDDEN/answer VISIBLE/' "$TMP/pc/objects/1.pspquery"
run check_pvs_rejected check-pvs 1 check --pvs "$TMP/pc" --json
check "check_pvs_rejected: names the object" grep -q '"file": "objects/1.pspquery"' "$TMP/check_pvs_rejected.json"
"$PSP" pvs "$DATA/hidden_square.off" --cells "1,1,1;9,9,4;2,1,1" --certify "$TMP/pcc" --quiet >/dev/null
run check_pvs_cells check-pvs 0 check --pvs "$TMP/pcc" --json
check "check_pvs_cells: per-cell counts" grep -q '"cells": \[{"cell": 0, "visible": 1, "hidden": 1, "rejected": 0}, {"cell": 1,' "$TMP/check_pvs_cells.json"
rm "$TMP/pcc/cells/1/objects/1.face-4.pspquery"
run check_pvs_cells_rejected check-pvs 1 check --pvs "$TMP/pcc" --json
check "check_pvs_cells_rejected: names cell, object and face" grep -q '"file": "cells/1/objects/1.face-4.pspquery", "message": "REJECTED: cell 1, object 1, face 4 (-z): ' "$TMP/check_pvs_cells_rejected.json"
"$PSP" build --random 3 --seed 2 --trim cgv --certify "$TMP/certv" --quiet >/dev/null
run build build 0 build --random 3 --seed 2 --json --quiet
run build_cgv_certify build 0 build --random 3 --seed 2 --trim cgv --certify "$TMP/c2" --json --quiet
run build_lp build 0 build --random 2 --cut lp --json --quiet
run build_source build 0 build --random 3 --seed 2 --size 64 --source "0,0,-10;64,0,-30;0,64,-20" --trim cgv --certify "$TMP/c3" --json --quiet
run build_uncertified build 1 build "$DATA/uncertified_huge.off" --certify "$TMP/huge" --json --quiet
check "build_uncertified: says written false" grep -q '"written": false' "$TMP/build_uncertified.json"
run check check 0 check "$TMP/cert/scene.off" "$TMP/cert/tree.psptree" "$TMP/cert/certificate.pspcert" --json
run check_v check 0 check "$TMP/certv/scene.off" "$TMP/certv/tree.psptree" "$TMP/certv/certificate.pspcert" --json
sed 's/^l \([0-9]*\) n /l \1 e /' "$TMP/cert/tree.psptree" >"$TMP/wrong.psptree"
run check_rejected check 1 check "$TMP/cert/scene.off" "$TMP/wrong.psptree" "$TMP/cert/certificate.pspcert" --json
check "check_rejected: verdict REJECTED" grep -q '"verdict": "REJECTED"' "$TMP/check_rejected.json"
run check_no_cert check 1 check "$TMP/cert/scene.off" "$TMP/cert/tree.psptree" --json
"$PSP_CHECK" "$TMP/cert/scene.off" "$TMP/cert/tree.psptree" "$TMP/cert/certificate.pspcert" --json >"$TMP/pspcheck.json"
check "psp-check --json: valid check" valid check "$TMP/pspcheck.json"
run cone check-cone 0 check --cone "$DATA/skeleton_counterexample.pspcone" --json
grep -v '^inside' "$DATA/skeleton_counterexample.pspcone" >"$TMP/bad.pspcone"
"$PSP" check --cone "$TMP/bad.pspcone" --json >"$TMP/cone_bad.json" 2>/dev/null; rc=$?
check "a malformed cone file: exit 2, nothing on stdout" test "$rc" -eq 2 -a ! -s "$TMP/cone_bad.json"
run audit audit 0 audit "$TMP/cert/scene.off" "$TMP/cert/tree.psptree" --json
"$PSP" build --random 3 --seed 3 --trim cg --certify "$TMP/other" --quiet >/dev/null
run audit_wrong audit 1 audit "$TMP/cert/scene.off" "$TMP/other/tree.psptree" --json
check "audit_wrong: issues listed" grep -q '"correct": false' "$TMP/audit_wrong.json"
run query query 0 query "$DATA/vectors/one_above.off" --window 0,0,4,4,0 --line 2,5/3,0,2,5/3,10
run query_outside query 0 query "$DATA/vectors/one_above.off" --window 0,0,4,4,0 --line 2,5/3,10,2,5/3,0 --json
printf '{"line": [2,1,0,2,2,9]}\n\n{"line": [1,1,0,3,3,1]}\nnot json\n' |
  "$PSP" query "$DATA/vectors/one_above.off" --window 0,0,4,4,0 --batch >"$TMP/batch.jsonl"; rc=$?
check "query --batch: exit 2 for the bad line" test "$rc" -eq 2
check "query --batch: one line per non-blank input line" test "$(wc -l <"$TMP/batch.jsonl")" -eq 3
check "query --batch: every line valid" valid_lines query-batch-line "$TMP/batch.jsonl"
run experiment experiment 0 experiment --max-n 2 --scenes 1 --out "$TMP/exp" --no-plots --quiet --json
run fuzz fuzz 0 fuzz --max-scenes 6 --seconds 120 --size 2 --quiet --out "$TMP/ff" --json \
  --summary-json "$TMP/summary.json" --junit "$TMP/junit.xml"
"$PSP" gen -n 2 --seed 5 -o "$TMP/g.off"
run fuzz_replay fuzz-replay 0 fuzz --replay "$TMP/g.off" --json
run theorem theorem 0 theorem stabbing-polyhedron size-bound --scenes 1 --max-n 2 --lines 20 --quiet --out "$TMP/th" --json
run theorem_list theorem-list 0 theorem --list --json
run mesh_info mesh-info 0 mesh-info "$DATA/vectors/mesh2.off" --json
run mesh_info_components mesh-info 0 mesh-info "$DATA/vectors/tetra.off" --objects components --json
check "mesh-info: one closed component" grep -q '"boundary_edges": 0, .*"objects": 1, ' "$TMP/mesh_info_components.json"
"$PSP" build "$DATA/vectors/mesh2.off" --window 0,0,4,4,0 --disagreements "$TMP/dis" --quiet >/dev/null
check "disagreements.jsonl: every line valid" valid_lines build-disagreement-line "$TMP/dis/disagreements.jsonl"
# A huge-coordinate scene the float build gets wrong: a finding, not a bug.
"$PSP" fuzz --max-scenes 1 --family huge --size 2 --quiet --out "$TMP/ff2" --junit "$TMP/junit2.xml" >/dev/null
check "a fuzz finding's JSON is valid" valid fuzz-finding "$TMP/ff2/float-differs-huge-1.json"
check "JUnit: a finding is system-out, not a failure" "$PY" -c '
import sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.get("failures") == "0" and "float build differs" in root.find(".//system-out").text
' "$TMP/junit2.xml"

# The fuzz reports: the summary file is the stdout document; the JUnit XML is
# well-formed and its counts agree with the summary.
check "--summary-json equals the --json document (but seconds)" "$PY" -c '
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:])
a.pop("seconds"); b.pop("seconds")
sys.exit(a != b)' "$TMP/summary.json" "$TMP/fuzz.json"
check "--summary-json valid" valid fuzz "$TMP/summary.json"
check "JUnit: well-formed, counts match the summary" "$PY" -c '
import json, sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
s = json.load(open(sys.argv[2]))
cases = root.findall("./testsuite/testcase")
assert root.tag == "testsuites", root.tag
assert int(root.get("tests")) == len(cases) == s["scenes"], (root.get("tests"), len(cases), s["scenes"])
assert int(root.get("failures")) == len(root.findall(".//failure")) == s["bugs"]
for suite in root.findall("testsuite"):
    fam = suite.get("name").removeprefix("psp.fuzz.")
    want = [f["scenes"] for f in s["families"] if f["family"] == fam]
    assert want and int(suite.get("tests")) == len(suite.findall("testcase")) == want[0], fam
' "$TMP/junit.xml" "$TMP/summary.json"

# The validator can fail: wrong documents are rejected.
sed 's/"nodes": [0-9]*/"nodes": "many"/' "$TMP/build.json" >"$TMP/w1.json"
check "a wrong type is rejected" invalid build "$TMP/w1.json"
sed 's/"version": "[^"]*", //' "$TMP/build.json" >"$TMP/w2.json"
check "a missing version is rejected" invalid build "$TMP/w2.json"
{ echo "VERIFIED: text before the JSON"; cat "$TMP/check.json"; } >"$TMP/w3.json"
check "text before the document is rejected" invalid check "$TMP/w3.json"
sed 's/"verdict": "VERIFIED"/"verdict": "MAYBE"/' "$TMP/check.json" >"$TMP/w4.json"
check "an unknown verdict is rejected" invalid check "$TMP/w4.json"
sed 's/}$/, "surprise": 1}/' "$TMP/audit.json" >"$TMP/w5.json"
check "an undocumented key is rejected" invalid audit "$TMP/w5.json"
cat "$TMP/build.json" "$TMP/build.json" >"$TMP/w6.json"
check "two documents are rejected" invalid build "$TMP/w6.json"

finish
