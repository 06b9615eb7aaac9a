#!/usr/bin/env bash
# psp render end to end: every output kind exists and starts as its format
# says, the summary line is printed, and each bad input exits 2 with a
# message naming the problem and leaves no file (nor temporary) behind.
set -u
PSP="$1"
. "$(dirname "$0")/cli_lib.sh"
magic() { head -c "${#2}" "$1" 2>/dev/null | cmp -s - <(printf '%s' "$2"); }  # magic FILE PREFIX
nothing_left() { [ -z "$(ls -A "$1")" ]; }

"$PSP" gen --triangles 4 --seed 2 --size 4096 -o "$TMP/s.off"
S="$TMP/s.off"

# The view as PNG, with the visible polygons as OBJ and the tree as DOT.
out=$("$PSP" render "$S" --size 48x32 --out "$TMP/v.png" --export-visible "$TMP/v.obj" --dot "$TMP/t.dot" --dot-depth 3)
check "view exits 0" test $? -eq 0
check "png magic" magic "$TMP/v.png" $'\x89PNG\r\n\x1a\n'
check "png IHDR 48x32" test "$(od -An -tx1 -j16 -N8 "$TMP/v.png" | tr -d ' \n')" = "0000003000000020"
check "summary line" grep -qE '^render: 1536 pixels, [0-9]+ polygons seen \([0-9,]+\), [0-9]+ boundary pixels, [0-9]+ leaves seen' <<<"$out"
check "obj groups" grep -q '^g visible$' "$TMP/v.obj"
check "obj hidden group" grep -q '^g hidden$' "$TMP/v.obj"
check "obj has 4 faces" test "$(grep -c '^f ' "$TMP/v.obj")" -eq 4
check "dot header" magic "$TMP/t.dot" "digraph psp_tree {"
check "dot closed" test "$(tail -n1 "$TMP/t.dot")" = "}"
# Polygons seen in the summary = faces of the visible group.
seen=$(sed -E 's/.*polygons seen \(([0-9,]+)\).*/\1/' <<<"$out" | tr ',' '\n' | wc -l)
faces=$(awk '/^g visible/{on=1; next} /^g /{on=0} on && /^f /{n++} END{print n+0}' "$TMP/v.obj")
check "visible group = polygons seen" test "$seen" -eq "$faces"

# SVG view and PLY; the SVG parses as XML when python3 is there.
"$PSP" render "$S" --size 40x40 --view 1000,3000,-1024 --fov 1/2 --out "$TMP/v.svg" --export-visible "$TMP/v.ply" >/dev/null
check "svg view exits 0" test $? -eq 0
check "svg starts as XML" magic "$TMP/v.svg" '<?xml'
check "svg has rects" test "$(grep -c '<rect ' "$TMP/v.svg")" -ge 40
check "ply header" magic "$TMP/v.ply" $'ply\nformat ascii 1.0\n'
check "ply faces" grep -q '^element face 4$' "$TMP/v.ply"
if command -v python3 >/dev/null; then
  check "svg is XML" python3 -c "import sys, xml.dom.minidom as m; m.parse(sys.argv[1])" "$TMP/v.svg"
fi

# The scene picture, PNG and SVG (display only), without building a tree.
"$PSP" render "$S" --what scene --out "$TMP/scene.png" >/dev/null
check "scene png" magic "$TMP/scene.png" $'\x89PNG\r\n\x1a\n'
"$PSP" render "$S" --what scene --size 300x200 --out "$TMP/scene.svg" >/dev/null
check "scene svg polygons" test "$(grep -c 'class="polygon poly-' "$TMP/scene.svg")" -eq 4
check "scene svg window" grep -q 'class="window"' "$TMP/scene.svg"

# A tree file gives the same view as the tree built on the spot.
"$PSP" build "$S" --trim v --certify "$TMP/cert" --quiet >/dev/null
a=$("$PSP" render "$S" --size 32x32 --out "$TMP/a.png")
b=$("$PSP" render "$S" --size 32x32 --tree "$TMP/cert/tree.psptree" --out "$TMP/b.png")
check "tree file renders the same summary" test "${a% -> *}" = "${b% -> *}"
check "tree file renders the same pixels" cmp -s "$TMP/a.png" "$TMP/b.png"
c=$("$PSP" render "$S" --size 32x32 --trim cg --out "$TMP/c.png")
check "a CG tree sees the same polygons" test "$(sed -E 's/, [0-9]+ leaves.*//' <<<"$a")" = "$(sed -E 's/, [0-9]+ leaves.*//' <<<"$c")"

# From-region answers: the PVS of a terrain's source, one query's witness.
"$PSP" gen --terrain 3 -o "$TMP/terrain.off"
out=$("$PSP" render "$TMP/terrain.off" --what pvs --out "$TMP/pvs.svg")
check "pvs picture: an SVG" grep -q "^<svg" "$TMP/pvs.svg"
nvis=$(sed -E 's/.*: ([0-9]+) VISIBLE.*/\1/' <<<"$out")
check "pvs picture: a witness line per VISIBLE face ($nvis)" test "$(grep -o 'class="witness"' "$TMP/pvs.svg" | wc -l)" -eq "$nvis"
check "pvs picture: the HIDDEN faces drawn pale" test "$(grep -o 'polygon poly-[0-9]* hidden' "$TMP/pvs.svg" | wc -l)" -eq $((18 - nvis))
check "pvs picture: the source drawn" grep -q 'class="source"' "$TMP/pvs.svg"
"$PSP" render "$TMP/terrain.off" --what visible --target-face 0 --out "$TMP/vis.png" --size 120x90 >/dev/null
check "visible picture: a PNG" magic "$TMP/vis.png" $'\x89PNG'
"$PSP" render "$TMP/terrain.off" --what pvs --no-witnesses --out "$TMP/pvs2.svg" >/dev/null
check "pvs picture --no-witnesses: no witness lines" test "$(grep -c 'class="witness"' "$TMP/pvs2.svg")" -eq 0

# Bad inputs: exit 2, a message naming the problem, nothing written.
mkdir "$TMP/bad"
fail_case() {  # fail_case NAME PATTERN ARGS...: exit 2, stderr matches, nothing in bad/
  local name="$1" pattern="$2"; shift 2
  "$PSP" render "$@" >"$TMP/out" 2>"$TMP/err"; local rc=$?
  check "$name: exit 2" test "$rc" -eq 2
  check "$name: message" grep -qE -e "$pattern" "$TMP/err"
  check "$name: nothing left" nothing_left "$TMP/bad"
}
B="$TMP/bad"
fail_case "view outside" "not strictly inside the window" "$S" --view 5000,10,-1024 --out "$B/x.png" --export-visible "$B/x.obj"
fail_case "view on the edge" "not strictly inside the window" "$S" --view 0,10,-1024 --out "$B/x.png"
fail_case "view off the plane" "not in the window's plane" "$S" --view 10,10,0 --out "$B/x.png"
fail_case "unknown extension" "unknown extension" "$S" --out "$B/x.bmp"
fail_case "unknown export extension" "unknown extension" "$S" --out "$B/x.png" --export-visible "$B/x.stl"
fail_case "unreadable scene" "no-such.off.*cannot open" "$TMP/no-such.off" --out "$B/x.png"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' >"$TMP/broken.off"
fail_case "malformed scene" "broken.off:[0-9]+" "$TMP/broken.off" --out "$B/x.png"
fail_case "bad size" "--size" "$S" --size 0x10 --out "$B/x.png"
fail_case "bad fov" "half-width" "$S" --fov -1 --out "$B/x.png"
fail_case "bad what" "--what" "$S" --what tree --out "$B/x.png"
fail_case "pvs with a tree" "no --tree" "$S" --what pvs --tree "$TMP/cert/tree.psptree" --out "$B/x.png"
fail_case "visible without a target" "give the target" "$S" --what visible --out "$B/x.png"
fail_case "pvs from a bad source" "not convex" "$S" --what pvs --source "0,0,0;4,0,0;1,1,0;0,4,0" --out "$B/x.png"
fail_case "missing out" "--out" "$S"
fail_case "unreadable tree" "cannot open the tree file" "$S" --tree "$TMP/no-tree" --out "$B/x.png"
printf 'PSPTREE 1.0\nwindow 0 0 1 1 0\n' >"$TMP/broken.psptree"
fail_case "malformed tree" "broken.psptree" "$S" --tree "$TMP/broken.psptree" --out "$B/x.png"
fail_case "tree of another window" "not the tree file's window" "$S" --tree "$TMP/cert/tree.psptree" --window 0,0,4096,4000,-1024 --out "$B/x.png"
printf 'OFF\n3 1 0\n0 0 -5000\n4096 0 -5000\n0 4096 -5000\n3 0 1 2\n' >"$TMP/low.off"
fail_case "V tree of a polygon below the window" "strictly above the window" "$TMP/low.off" --window 0,0,4096,4096,-1024 --out "$B/x.png"
"$PSP" render "$TMP/low.off" --window 0,0,4096,4096,-1024 --trim cg --size 8x8 --out "$B/low.png" >/dev/null
check "the CG tree renders a polygon below the window" test -s "$B/low.png"

finish
