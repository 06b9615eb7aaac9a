#!/usr/bin/env bash
# Mesh input on the command line (issue 12): psp mesh-info, PLY scenes read
# by build, query and render, --triangulate and --skip-degenerate, and each
# malformed input exiting 2 with FILE:LINE (or the byte of binary PLY).
set -u
PSP="$1"
. "$(dirname "$0")/cli_lib.sh"
counts() { grep -oE '"(faces|lines_inserted|leaves|transparent_leaves|nodes|height|window)": ("[^"]*"|[0-9]+)' | tr '\n' ' '; }

# A random scene as OFF and as ASCII PLY (its window as a PLY comment).
"$PSP" gen --triangles 3 --seed 2 --size 4096 -o "$TMP/s.off"
awk '
  /^# psp-window:/ { window = $0; sub(/^# /, "", window); next }
  /^#/ || /^OFF/ { next }
  !counts { nv = $1; nf = $2; counts = 1; next }
  nv > 0 { v[++i] = $0; nv--; next }
  { f[++j] = $0 }
  END {
    print "ply"; print "format ascii 1.0"; print "comment " window
    print "element vertex " i; print "property int x"; print "property int y"; print "property int z"
    print "element face " j; print "property list uchar int vertex_indices"; print "end_header"
    for (k = 1; k <= i; k++) print v[k]
    for (k = 1; k <= j; k++) print f[k]
  }' "$TMP/s.off" > "$TMP/s.ply"
off=$("$PSP" build "$TMP/s.off" --json --quiet | counts)
ply=$("$PSP" build "$TMP/s.ply" --json --quiet | counts)
check "build: PLY gives the OFF's tree" test "$off" = "$ply"
check "build: counts extracted" grep -q '"nodes": ' <<<"$ply"
"$PSP" query "$TMP/s.ply" --line 2048,2048,-1024,2000,2100,5000 > "$TMP/q.json"
check "query reads PLY" grep -q '"in_tree": true' "$TMP/q.json"
"$PSP" render "$TMP/s.ply" --size 8x8 --out "$TMP/v.png" > /dev/null
check "render reads PLY" test -s "$TMP/v.png"

# mesh-info: an open square of two triangles, as binary big-endian PLY.
{
  printf 'ply\nformat binary_big_endian 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n'
  printf 'element face 2\nproperty list uchar uint vertex_indices\nend_header\n'
  printf '\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00'   # 0 0 0
  printf '\x3f\x80\x00\x00\x00\x00\x00\x00\x00\x00\x00\x00'   # 1 0 0
  printf '\x3f\x80\x00\x00\x3f\x80\x00\x00\x00\x00\x00\x00'   # 1 1 0
  printf '\x00\x00\x00\x00\x3d\xcc\xcc\xcd\x00\x00\x00\x00'   # 0 0.1f 0
  printf '\x03\x00\x00\x00\x00\x00\x00\x00\x01\x00\x00\x00\x02'
  printf '\x03\x00\x00\x00\x00\x00\x00\x00\x02\x00\x00\x00\x03'
} > "$TMP/square.ply"
info=$("$PSP" mesh-info "$TMP/square.ply" --json)
check "mesh-info exits 0" test $? -eq 0
for kv in '"format": "PLY binary big endian"' '"faces": 2' '"vertices": 4' '"edges": 5' '"boundary_edges": 4' \
          '"non_manifold_edges": 0' '"objects": 2' '"bbox": \["0", "1", "0", "1", "0", "0"\]'; do
  check "mesh-info json: $kv" grep -q "$kv" <<<"$info"
done
text=$("$PSP" mesh-info "$TMP/square.ply" --objects components)
check "mesh-info text: edges line" grep -q '^edges: 5 distinct, 4 boundary (one face), 0 non-manifold' <<<"$text"
check "mesh-info text: one component" grep -q '^  component 0: 2 faces$' <<<"$text"

# OBJ groups as objects.
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\ng wheel\nf 1 2 3\ng body\nf 4/1 5/1 6/1\n' > "$TMP/car.obj"
groups=$("$PSP" mesh-info "$TMP/car.obj" --objects groups)
check "groups: wheel" grep -q '^  wheel: 1 face$' <<<"$groups"
check "groups: body" grep -q '^  body: 1 face$' <<<"$groups"

# --triangulate and --skip-degenerate, for build as for mesh-info.
printf 'OFF\n# psp-window: 0,0,2,2,-1\n6 1 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 0 1 2 3 4 5\n' > "$TMP/l.off"
"$PSP" build "$TMP/l.off" --quiet > /dev/null 2> "$TMP/err"
check "non-convex face: exit 2" test $? -eq 2
check "non-convex face: FILE:LINE" grep -q "l.off:10: the face is not convex" "$TMP/err"
"$PSP" build "$TMP/l.off" --triangulate --json > "$TMP/l.json" 2> "$TMP/err"
check "--triangulate: exit 0" test $? -eq 0
check "--triangulate: 4 triangles" grep -q '"faces": 4' "$TMP/l.json"
check "--triangulate: noted" grep -q "triangulated 1 non-convex face (ear clipping) into 4 triangles" "$TMP/err"
printf 'OFF\n4 2 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n3 0 1 2\n3 0 1 3\n' > "$TMP/d.off"
"$PSP" mesh-info "$TMP/d.off" > /dev/null 2> "$TMP/err"
check "degenerate face: exit 2" test $? -eq 2
check "degenerate face: FILE:LINE" grep -q "d.off:7: the face is degenerate" "$TMP/err"
"$PSP" mesh-info "$TMP/d.off" --skip-degenerate --json > "$TMP/d.json" 2> "$TMP/err"
check "--skip-degenerate: exit 0" test $? -eq 0
check "--skip-degenerate: counted" grep -q '"skipped_degenerate": 1' "$TMP/d.json"
check "--skip-degenerate: noted with its line" grep -q "skipped 1 degenerate face (.*d.off:7)" "$TMP/err"

# Malformed files and options: exit 2, the place, nothing else on stdout.
bad() {  # bad NAME EXPECTED-IN-STDERR ARGS...
  local name="$1" says="$2"; shift 2
  "$PSP" "$@" > "$TMP/out" 2> "$TMP/err"
  local rc=$?
  check "$name: exit 2" test $rc -eq 2
  check "$name: says '$says'" grep -q -- "$says" "$TMP/err"
  check "$name: no output" test ! -s "$TMP/out"
}
head -c 236 "$TMP/square.ply" > "$TMP/cut.ply"
bad "truncated binary" "cut.ply: byte " mesh-info "$TMP/cut.ply"
sed 's/^3 0 1 2$/3 0 1 9/' "$TMP/s.ply" > "$TMP/index.ply"
bad "index out of range" "index.ply:20: face 0: vertex index 9 out of range" build "$TMP/index.ply"
printf 'ply\nformat ascii 1.0\nelement vertex 1000000000\nproperty float x\nproperty float y\nproperty float z\nend_header\n0 0 0\n' > "$TMP/big.ply"
bad "claimed count" "big.ply:3: element vertex claims 1000000000 records" mesh-info "$TMP/big.ply"
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' > "$TMP/notply.ply"
bad "magic" "notply.ply:1: not a PLY file" mesh-info "$TMP/notply.ply"
bad "bad --objects" "--objects must be" mesh-info "$TMP/square.ply" --objects parts
bad "range past the end" "goes past the last face" mesh-info "$TMP/square.ply" --objects ranges:0-5

# PLY and OBJ on standard input, told by their first line or statement.
"$PSP" mesh-info - --json < "$TMP/square.ply" > "$TMP/stdin.json"
check "stdin: binary PLY" grep -q '"file": "stdin", "format": "PLY binary big endian"' "$TMP/stdin.json"
"$PSP" mesh-info - --json < "$TMP/car.obj" > "$TMP/stdin.json"
check "stdin: OBJ" grep -q '"format": "OBJ"' "$TMP/stdin.json"
"$PSP" build - --quiet --json < "$TMP/s.ply" > "$TMP/stdin.json"
check "build: PLY on stdin gives the file's tree" test "$(counts < "$TMP/stdin.json")" = "$ply"

finish
