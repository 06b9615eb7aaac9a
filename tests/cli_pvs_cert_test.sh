#!/usr/bin/env bash
# A certified PVS end to end: `psp pvs --certify DIR` of a terrain and of a
# small city, `psp check --pvs DIR` verifies every object; a tampered object
# (its answer flipped, a leaf line deleted) is rejected by name; two shards
# written into one DIR verify together; DIR's scene is the one of every
# shard (docs/visible-certificate-format.md, "The PVS directory"); the same
# for view cells (--cells: per cell its corners and each object's face files);
# an object a wall crosses is certified with cuts (format 1.1).
set -u
PSP="$1"
. "$(dirname "$0")/cli_lib.sh"
# rc WANT NAME COMMAND...: exit code WANT, stdout in $TMP/out.
rc() {
  local want="$1" name="$2"; shift 2
  "$@" >"$TMP/out" 2>"$TMP/err" </dev/null; local got=$?
  check "$name: exit $want (got $got)" test "$got" -eq "$want"
}

"$PSP" gen --terrain 3 -o "$TMP/terrain.off"
"$PSP" gen --city 4 -o "$TMP/city.off"

for scene in terrain city; do
  D="$TMP/$scene"
  rc 0 "$scene: pvs --certify" "$PSP" pvs "$TMP/$scene.off" --certify "$D" --json --quiet
  n=$(wc -l <"$TMP/out")
  visible=$(grep -c '"answer": "VISIBLE"' "$TMP/out")
  check "$scene: a query and a certificate per object" \
    test "$(ls "$D/objects" | grep -c '\.pspquery$')" -eq "$n" -a "$(ls "$D/objects" | grep -c '\.pspvcert$')" -eq "$n"
  check "$scene: no temporaries left" test -z "$(ls "$D" "$D/objects" | grep '\.tmp\.')"
  check "$scene: scene.off without query comments" sh -c '! grep -q "^# psp-" "$0"' "$D/scene.off"
  rc 0 "$scene: check --pvs" "$PSP" check --pvs "$D"
  check "$scene: the counts" grep -q "^VERIFIED: $n objects ($visible VISIBLE, $((n - visible)) HIDDEN, 0 rejected)" "$TMP/out"
  # The same texts as psp visible writes for the object's faces.
  rc 0 "$scene: visible --certify of object 0" "$PSP" visible "$TMP/$scene.off" \
    --target-face "$(sed -n 's/^target [0-9]* //p' "$D/objects/0.pspquery" | tr ' ' ,)" --certify "$TMP/v0"
  check "$scene: object 0 as psp visible writes it" sh -c 'cmp -s "$0/query.pspquery" "$1/objects/0.pspquery" &&
    cmp -s "$0/certificate.pspvcert" "$1/objects/0.pspvcert" && cmp -s "$0/scene.off" "$1/scene.off"' "$TMP/v0" "$D"
  rm -rf "$TMP/v0"
done

# Tampering (the terrain: HIDDEN objects with partition trees, VISIBLE ones with witnesses).
D="$TMP/terrain"
hidden=$(grep -l '^answer HIDDEN' "$D"/objects/*.pspvcert | xargs grep -l '^empty\|^blocked\|^infeasible' | head -1)
visible=$(grep -l '^answer VISIBLE' "$D"/objects/*.pspvcert | head -1)
hk=$(basename "$hidden" .pspvcert) vk=$(basename "$visible" .pspvcert)
tamper() {  # tamper NAME OBJECT SED-SCRIPT FILES...: edit a copy of DIR, expect exit 1 naming the object
  local name="$1" k="$2" script="$3"; shift 3
  rm -rf "$TMP/t" && cp -r "$D" "$TMP/t"
  for f in "$@"; do sed -i "$script" "$TMP/t/objects/$k.$f"; done
  rc 1 "tamper: $name" "$PSP" check --pvs "$TMP/t"
  check "tamper: $name: names objects/$k" grep -q "^objects/$k\.psp[a-z]*: REJECTED" "$TMP/out"
  check "tamper: $name: one rejected" grep -q "^REJECTED: 1 of .*, 1 rejected)" "$TMP/out"
}
tamper "HIDDEN flipped in the certificate" "$hk" 's/^answer HIDDEN/answer VISIBLE/' pspvcert
tamper "HIDDEN flipped in both files" "$hk" 's/^answer HIDDEN/answer VISIBLE/' pspvcert pspquery
tamper "VISIBLE flipped in both files" "$vk" 's/^answer VISIBLE/answer HIDDEN/' pspvcert pspquery
tamper "a leaf line deleted" "$hk" '0,/^\(empty\|blocked\|infeasible\) /{/^\(empty\|blocked\|infeasible\) /d}' pspvcert
tamper "the witness moved" "$vk" 's/^witness \([0-9]*\) .*/witness \1 0 0 0 0 0 0/' pspvcert
tamper "from another source" "$vk" 's/^source .*/source 0,0,0;1,0,0;1,1,0/' pspvcert pspquery
rm -rf "$TMP/t" && cp -r "$D" "$TMP/t" && rm "$TMP/t/objects/$hk.pspvcert"
rc 1 "a query without its certificate" "$PSP" check --pvs "$TMP/t"
check "a query without its certificate: named" grep -q "^objects/$hk\.pspquery: REJECTED" "$TMP/out"
rm -rf "$TMP/t" && cp -r "$D" "$TMP/t" && rm "$TMP/t/objects/$hk.pspquery"
rc 1 "a certificate without its query" "$PSP" check --pvs "$TMP/t"
rc 1 "tampered, --json" "$PSP" check --pvs "$TMP/t" --json
check "tampered, --json: REJECTED" grep -q '"verdict": "REJECTED"' "$TMP/out"

# Shards 1/2 and 2/2 (one with two threads) into one DIR: the whole PVS.
S="$TMP/shards"
rc 0 "shard 1/2" "$PSP" pvs "$TMP/city.off" --certify "$S" --shard 1/2 --quiet
rc 0 "shard 2/2" "$PSP" pvs "$TMP/city.off" --certify "$S" --shard 2/2 --jobs 2 --quiet
check "shards: every object" test "$(ls "$S/objects" | grep -c '\.pspquery$')" -eq "$(ls "$TMP/city/objects" | grep -c '\.pspquery$')"
check "shards: the same files as one run" diff -r "$S" "$TMP/city"
rc 0 "shards: check --pvs" "$PSP" check --pvs "$S"
rc 2 "shards: another scene into the DIR" "$PSP" pvs "$TMP/terrain.off" --certify "$S" --quiet
check "another scene: said" grep -q "holds another scene" "$TMP/err"
check "another scene: nothing added" diff -r "$S" "$TMP/city"
rc 0 "a rerun over the DIR" "$PSP" pvs "$TMP/city.off" --certify "$S" --quiet
check "a rerun: the same files" diff -r "$S" "$TMP/city"

# An object an occluder crosses (the wall piercing face 0): its proof cuts
# the face into pieces (format 1.1), certified like any other; an earlier
# run's files for it are replaced, and check --pvs verifies the whole.
X="$TMP/crossing"
mkdir -p "$X/objects" && echo stale >"$X/objects/0.pspquery" && echo stale >"$X/objects/0.pspvcert"
cp "$(dirname "$0")/data/crossing_target.off" "$TMP/crossing.off"
rc 0 "crossing target: pvs --certify" "$PSP" pvs "$TMP/crossing.off" --window 20,0,30,10,0 --certify "$X" --quiet
check "crossing target: every object written" test -e "$X/objects/0.pspquery" -a -e "$X/objects/1.pspquery" -a -e "$X/objects/2.pspvcert"
check "crossing target: the stale files replaced" grep -q "^answer HIDDEN$" "$X/objects/0.pspquery"
check "crossing target: its certificate cuts the face (1.1)" grep -q "^PSPVCERT 1.1$" "$X/objects/0.pspvcert"
check "crossing target: by the wall's plane" grep -q "^cut 0 1 -1 0 0 -5$" "$X/objects/0.pspvcert"
check "crossing target: the others 1.0" grep -q "^PSPVCERT 1.0$" "$X/objects/1.pspvcert"
rc 0 "crossing target: check --pvs" "$PSP" check --pvs "$X"
check "crossing target: every object verified" grep -q "^VERIFIED: 3 objects (2 VISIBLE, 1 HIDDEN, 0 rejected)" "$TMP/out"
# The cut moved to another polygon's index, or a piece's trees dropped: rejected by name.
cp -r "$X" "$TMP/crossing-bad" && sed -i 's/^cut 0 1 /cut 0 2 /' "$TMP/crossing-bad/objects/0.pspvcert"
rc 1 "crossing target: the cut names the ledge" "$PSP" check --pvs "$TMP/crossing-bad"
check "crossing target: the ledge: named" grep -q "^objects/0.pspquery: REJECTED: .*cut by polygon 2: the plane is not the polygon's" "$TMP/out"
rm -rf "$TMP/crossing-bad" && cp -r "$X" "$TMP/crossing-bad"
awk '/^tree 0 \+$/ { n++ } n == 2 && !/^end$/ { next } { print }' "$X/objects/0.pspvcert" >"$TMP/crossing-bad/objects/0.pspvcert"
check "crossing target: the second piece dropped" sh -c '! diff -q "$0" "$1" >/dev/null' "$X/objects/0.pspvcert" "$TMP/crossing-bad/objects/0.pspvcert"
rc 1 "crossing target: a piece dropped" "$PSP" check --pvs "$TMP/crossing-bad"
check "crossing target: a piece dropped: named" grep -q "^objects/0.pspquery: REJECTED: .*expected 'tree 0 +'.*found 'end'" "$TMP/out"
# View cells: a box under the window; the square's HIDDEN answer from each
# face that sees the wall cross it is certified with cuts.
rc 0 "crossing target: pvs --cells --certify" "$PSP" pvs "$TMP/crossing.off" --cells "20,0,-2;30,10,0" --certify "$TMP/crossing-cells" --quiet
rc 0 "crossing target: cells: check --pvs" "$PSP" check --pvs "$TMP/crossing-cells"
check "crossing target: cells: verified" grep -q "^VERIFIED: 3 answers of 1 cells" "$TMP/out"
check "crossing target: cells: the square's +z face cuts it" grep -q "^PSPVCERT 1.1$" "$TMP/crossing-cells/cells/0/objects/0.face-5.pspvcert"

# A bigger PVS (every face of a 100-box city) verifies; --time-limit counts over all objects.
"$PSP" gen --city 100 -o "$TMP/city100.off"
rc 0 "city 100: pvs --certify" "$PSP" pvs "$TMP/city100.off" --objects faces --certify "$TMP/c100" --jobs 2 --quiet
rc 0 "city 100: check --pvs" "$PSP" check --pvs "$TMP/c100"
check "city 100: every face" grep -q '^VERIFIED: 501 objects' "$TMP/out"
rc 3 "city 100: --time-limit" "$PSP" check --pvs "$TMP/c100" --time-limit 0.000001
check "city 100: --time-limit: says so" grep -q '^STOPPED: the time limit of 0.000001 s was reached at objects/' "$TMP/out"

# View cells: the city's street-level cell cut in two, every face its own
# object (back faces HIDDEN), in two shards into one DIR.
cell=$(sed -n 's/^# psp-view-cell: //p' "$TMP/city.off")
V="$TMP/cells"
rc 0 "cells: shard 1/2" "$PSP" pvs "$TMP/city.off" --objects faces --cells "$cell;2,1,1" --certify "$V" --shard 1/2 --json --quiet
n1=$(wc -l <"$TMP/out")
rc 0 "cells: shard 2/2" "$PSP" pvs "$TMP/city.off" --objects faces --cells "$cell;2,1,1" --certify "$V" --shard 2/2 --jobs 2 --json --quiet
n=$((n1 + $(wc -l <"$TMP/out")))
check "cells: no temporaries left" test -z "$(find "$V" -name '*.tmp.*')"
rc 0 "cells: check --pvs" "$PSP" check --pvs "$V"
check "cells: the counts" grep -q "^VERIFIED: $n answers of 2 cells (" "$TMP/out"
# A HIDDEN object with a blocked leaf, a VISIBLE one seen from the same face index in both cells.
hf=$(grep -l '^answer HIDDEN' "$V"/cells/0/objects/*.pspvcert | xargs grep -l '^blocked' | head -1)
hk=$(basename "$hf" | cut -d. -f1)
vf=$(grep -l '^answer VISIBLE' "$V"/cells/0/objects/*.pspvcert | while read -r f; do
  [ -e "$V/cells/1/objects/$(basename "$f")" ] && echo "$f"; done | head -1)
vname=$(basename "$vf" .pspvcert)
cells_tamper() {  # cells_tamper NAME GREP COMMAND...: on a copy $TMP/t of the DIR, exit 1 and the line GREP
  local name="$1" want="$2"; shift 2
  rm -rf "$TMP/t" && cp -r "$V" "$TMP/t" && (cd "$TMP/t" && "$@")
  rc 1 "cells: $name" "$PSP" check --pvs "$TMP/t"
  check "cells: $name: named" grep -q "$want" "$TMP/out"
  check "cells: $name: one rejected" grep -q "^REJECTED: 1 of [0-9]* answers of 2 cells (.*, 1 rejected)" "$TMP/out"
}
cells_tamper "a HIDDEN face removed" "^cells/0/objects/$hk.face-2.pspquery: REJECTED: cell 0, object $hk, face 2 (-y): no files" \
  rm "cells/0/objects/$hk.face-2.pspquery" "cells/0/objects/$hk.face-2.pspvcert"
cells_tamper "a leaf line deleted" "^cells/0/objects/$(basename "$hf" .pspvcert).pspquery: REJECTED: cell 0, object $hk, face " \
  sed -i '0,/^blocked /{/^blocked /d}' "cells/0/objects/$(basename "$hf")"
cells_tamper "a witness of the other cell" "^cells/0/objects/$vname.pspquery: REJECTED: cell 0, .* is not the cell's face" \
  cp "cells/1/objects/$vname.pspquery" "cells/1/objects/$vname.pspvcert" cells/0/objects/
cells_tamper "a face's source shifted" "REJECTED: cell 0, object $hk, face 4 (-z): " \
  sed -i 's/^source \([-0-9/]*\),/source \1.5,/' "cells/0/objects/$hk.face-4.pspquery" "cells/0/objects/$hk.face-4.pspvcert"
cells_tamper "the cell's corners huge" "^cells/0/cell.pspcell: REJECTED: cells/0/cell.pspcell:3: lo: a number of more than 10000" \
  sh -c 'sed -i "s/^lo \([-0-9]*\)/lo \1$(printf "%010000d" 0)/" cells/0/cell.pspcell'
rc 2 "cells: another grid into the DIR" "$PSP" pvs "$TMP/city.off" --objects faces --cells "$cell;1,1,1" --certify "$V" --quiet
check "cells: another grid: the cell file kept" grep -q "^hi 74 " "$V/cells/0/cell.pspcell"
rc 0 "cells: still verified" "$PSP" check --pvs "$V"

# Usage and malformed directories.
rc 2 "pvs --cells --certify: a DIR of one source's PVS" "$PSP" pvs "$TMP/city.off" --cells "0,0,0;1,1,1" --certify "$D"
rc 2 "check --pvs: a missing DIR" "$PSP" check --pvs "$TMP/none"
mkdir -p "$TMP/empty/objects" && cp "$TMP/city.off" "$TMP/empty/scene.off"
rc 2 "check --pvs: no object" "$PSP" check --pvs "$TMP/empty"
rm -rf "$TMP/t" && cp -r "$D" "$TMP/t" && echo junk >"$TMP/t/scene.off"
rc 2 "check --pvs: a malformed scene" "$PSP" check --pvs "$TMP/t"
rc 2 "check --pvs: two DIRs" "$PSP" check --pvs "$D" "$S"
finish
