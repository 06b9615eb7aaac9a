#!/usr/bin/env bash
# End-to-end checks of the psp command line: exit codes, messages, the JSON
# contract, and that a failing command writes nothing.
set -u
PSP="$1"
DATA="$2"
. "$(dirname "$0")/cli_lib.sh"

# gen writes a scene that build reads back, and its window comment is used.
"$PSP" gen --triangles 3 --seed 4 -o "$TMP/s.off"
check "gen writes a file" test -s "$TMP/s.off"
out=$("$PSP" build "$TMP/s.off" --json --quiet)
rnd=$("$PSP" build --random 3 --seed 4 --json --quiet)
# The counts that define a tree (timings and names differ between runs).
counts() { grep -oE '"(faces|lines_inserted|leaves|transparent_leaves|nodes|height|empty_leaves|window)": ("[^"]*"|[0-9]+)' | tr '\n' ' '; }
check "file and --random give the same tree" test "$(echo "$out" | counts)" = "$(echo "$rnd" | counts)"
check "counts extracted" grep -q '"nodes": ' <<<"$(echo "$out" | counts)"
for key in faces lines_inserted leaves transparent_leaves nodes height build_seconds; do
  check "json has $key" grep -q "\"$key\": " <<<"$out"
done

# --opt=value works as well as --opt value, negative rational windows too.
a=$("$PSP" build --random=2 --seed=3 --window=-3/2,1/3,70000,65536,-1/2 --json --quiet)
b=$("$PSP" build --random 2 --seed 3 --window -3/2,1/3,70000,65536,-1/2 --json --quiet)
check "--opt=value equals --opt value" test "$(echo "$a" | counts)" = "$(echo "$b" | counts)"
check "window echoed exactly" grep -q '"window": "-3/2,1/3,70000,65536,-1/2"' <<<"$a"

# The cut test and LP backend do not change the tree.
c=$("$PSP" build --random 3 --seed 2 --cut lp --lp cgal --json --quiet | counts)
d=$("$PSP" build --random 3 --seed 2 --cut lp --lp simplex --json --quiet | counts)
r=$("$PSP" build --random 3 --seed 2 --cut rays --json --quiet | counts)
check "backends agree" test "$c" = "$d"
check "rays agree with LP" test "$r" = "$d"

# Trims: the JSON keeps the untrimmed counts and reports the trimmed ones.
t=$("$PSP" build "$DATA/vectors/tetra.off" --window 0,0,4,4,0 --trim cg --json --quiet)
check "trim named" grep -q '"trim": "CG"' <<<"$t"
check "CG nodes of tetra" grep -q '"nodes": 63,' <<<"$t"
check "untrimmed kept" grep -q '"untrimmed": {"leaves": 56, "transparent_leaves": 24, "nodes": 111, "height": 6}' <<<"$t"
check "no 1-skeleton census unless asked" grep -q '"skeleton_census": false, "skeleton_disagreements": null' <<<"$t"
t=$("$PSP" build "$DATA/vectors/tetra.off" --window 0,0,4,4,0 --trim cg --skeleton-census --json --quiet)
check "skeleton disagreements reported" grep -qE '"skeleton_census": true, "skeleton_disagreements": [0-9]+' <<<"$t"
"$PSP" build --random 2 --skeleton-census --no-skeleton --quiet >/dev/null 2>"$TMP/err"; rc=$?
check "census and no-skeleton together exit 2" test "$rc" -eq 2
"$PSP" build --random 2 --trim bogus 2>"$TMP/err"; rc=$?
check "bad trim exits 2" test "$rc" -eq 2
"$PSP" build "$DATA/vectors/mesh2.off" --window 0,0,4,4,0 --disagreements "$TMP/dis" --quiet >/dev/null
check "disagreements written" test -s "$TMP/dis/disagreements.jsonl" -a -s "$TMP/dis/scene.off"
check "disagreement has path and reason" grep -q '"path": "[+-]*", "reason": "boundary-only-incidence"' "$TMP/dis/disagreements.jsonl"

# The experiment: CSV, resume, shards and merge, summary and fits.
"$PSP" experiment --max-n 3 --scenes 2 --out "$TMP/exp" --no-plots --quiet >/dev/null 2>&1
check "experiment CSV has header and 6 rows" test "$(wc -l < "$TMP/exp/scenes.csv")" -eq 7
check "fits table written" grep -q "| none |" "$TMP/exp/fits.md"
before=$(cat "$TMP/exp/scenes.csv")
"$PSP" experiment --max-n 3 --scenes 2 --out "$TMP/exp" --no-plots --quiet 2>"$TMP/resume" >/dev/null
check "resume builds nothing new" grep -q "0 scenes to build (6 already" "$TMP/resume"
check "resume keeps rows" test "$before" = "$(cat "$TMP/exp/scenes.csv")"
head -c -20 "$TMP/exp/scenes.csv" > "$TMP/torn.csv" && mkdir -p "$TMP/exp2" && cp "$TMP/torn.csv" "$TMP/exp2/scenes.csv"
cp "$TMP/exp/params.txt" "$TMP/exp2/"  # the rows' parameters (a resume checks them)
"$PSP" experiment --max-n 3 --scenes 2 --out "$TMP/exp2" --no-plots --quiet 2>"$TMP/resume2" >/dev/null
check "a torn last row is rebuilt" grep -q "1 scenes to build (5 already" "$TMP/resume2"
for i in 1 2; do "$PSP" experiment --max-n 3 --scenes 2 --out "$TMP/sh" --shard $i/2 --no-plots --quiet >/dev/null 2>&1; done
"$PSP" experiment --merge --out "$TMP/sh" --no-plots >/dev/null 2>&1
check "shards merge to all scenes" test "$(wc -l < "$TMP/sh/merged-scenes.csv")" -eq 7
"$PSP" experiment --shard 3/2 --out "$TMP/x" 2>"$TMP/err"; rc=$?
check "bad shard exits 2" test "$rc" -eq 2

# A malformed file: exit 2, the message names file and line, nothing on stdout.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n1 0 zz\n3 0 1 2\n' > "$TMP/bad.off"
"$PSP" build "$TMP/bad.off" --json >"$TMP/stdout" 2>"$TMP/stderr"
rc=$?
check "bad file exits 2" test "$rc" -eq 2
check "bad file names file:line" grep -q "bad.off:5: z coordinate" "$TMP/stderr"
check "bad file prints nothing on stdout" test ! -s "$TMP/stdout"

# gen into an impossible place fails and leaves nothing behind.
"$PSP" gen --triangles 2 -o "$TMP/nodir/x.off" 2>/dev/null
check "gen to a missing directory exits 4 (a failed write)" test $? -eq 4
check "nothing half-written" test ! -e "$TMP/nodir"

# Usage errors are clear.
"$PSP" build --random 2 --bogus 2>"$TMP/err"; rc=$?
check "unknown option exits 2" test "$rc" -eq 2
check "unknown option named" grep -q "unknown option '--bogus'" "$TMP/err"
"$PSP" build --random 2 --window 1,2,3 2>"$TMP/err"; rc=$?
check "bad window exits 2" test "$rc" -eq 2
check "bad window explained" grep -q "five values" "$TMP/err"

# gen's query scenes (issue 12): the query in comments, read back by build.
"$PSP" gen --aperture crack --k 12 --seed 3 --upright -o "$TMP/crack.off"
check "aperture names its source" grep -q '^# psp-source: ' "$TMP/crack.off"
check "aperture names its target face" grep -qE '^# psp-target: face [0-9]+$' "$TMP/crack.off"
check "aperture says its answer" grep -q '^# psp-expected: hidden: ' "$TMP/crack.off"
check "an upright source is the window" grep -q '^# psp-window: ' "$TMP/crack.off"
"$PSP" build "$TMP/crack.off" --trim v --quiet --json >"$TMP/crack.json"
check "build reads a query scene" grep -q '"faces": 3' "$TMP/crack.json"
"$PSP" gen --aperture slit --k 30 -o "$TMP/slit.off"
check "a VISIBLE aperture has its witness" grep -q '^# psp-witness: ' "$TMP/slit.off"
check "same seed, same file" cmp -s "$TMP/slit.off" <("$PSP" gen --aperture slit --k 30)
"$PSP" gen --city 100 --seed 2 -o "$TMP/city.off"
check "city of 100 boxes: 501 faces" grep -qE '^[0-9]+ 501 0$' "$TMP/city.off"
check "city objects" grep -q '^# psp-objects: 5\*100 1$' "$TMP/city.off"
check "city target is a box" grep -qE '^# psp-target: object [0-9]+$' "$TMP/city.off"
check "terrain of 200 triangles" grep -qE '^[0-9]+ 200 0$' <("$PSP" gen --terrain 10)
"$PSP" gen --aperture door 2>"$TMP/err"; rc=$?
check "unknown aperture exits 2" test "$rc" -eq 2
check "unknown aperture lists the names" grep -q "one of slit, crack" "$TMP/err"
"$PSP" gen --city 5 --k 3 2>"$TMP/err"; rc=$?
check "--k without --aperture exits 2" test "$rc" -eq 2
"$PSP" gen --city 5 --terrain 3 2>"$TMP/err"; rc=$?
check "two kinds of scene exit 2" test "$rc" -eq 2
printf 'OFF\n# psp-target: face 9\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$TMP/badq.off"
"$PSP" build "$TMP/badq.off" 2>"$TMP/err"; rc=$?
check "a bad query comment exits 2" test "$rc" -eq 2
check "a bad query comment names its line" grep -q 'badq.off:2: psp query comment: target face 9 out of range' "$TMP/err"
check "gen --help lists the apertures" grep -q 'plane-crossing-visible' <("$PSP" gen --help)

# The shared vectors through the command line.
v=$("$PSP" build "$DATA/vectors/random3.off" --window 0,0,64,64,-16 --json --quiet)
check "random3 leaves via CLI" grep -q '"leaves": 217,' <<<"$v"

finish
