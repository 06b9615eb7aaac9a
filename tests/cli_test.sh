#!/usr/bin/env bash
# End-to-end checks of the psp command line: exit codes, messages, the JSON
# contract, and that a failing command writes nothing.
set -u
PSP="$1"
DATA="$2"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
fails=0
pass=0
check() {  # check NAME CONDITION...
  local name="$1"; shift
  if "$@"; then pass=$((pass + 1)); else echo "FAIL: $name"; fails=$((fails + 1)); fi
}

# gen writes a scene that build reads back, and its window comment is used.
"$PSP" gen --triangles 3 --seed 4 -o "$TMP/s.off"
check "gen writes a file" test -s "$TMP/s.off"
out=$("$PSP" build "$TMP/s.off" --json --quiet)
rnd=$("$PSP" build --random 3 --seed 4 --json --quiet)
strip() { sed -E 's/"scene": "[^"]*", //; s/"build_seconds": [^,]*, //'; }
check "file and --random give the same tree" test "$(echo "$out" | strip)" = "$(echo "$rnd" | strip)"
for key in faces lines_inserted leaves transparent_leaves nodes height build_seconds; do
  check "json has $key" grep -q "\"$key\": " <<<"$out"
done

# --opt=value works as well as --opt value, negative rational windows too.
a=$("$PSP" build --random=2 --seed=3 --window=-3/2,1/3,70000,65536,-1/2 --json --quiet)
b=$("$PSP" build --random 2 --seed 3 --window -3/2,1/3,70000,65536,-1/2 --json --quiet)
check "--opt=value equals --opt value" test "$(echo "$a" | strip)" = "$(echo "$b" | strip)"
check "window echoed exactly" grep -q '"window": "-3/2,1/3,70000,65536,-1/2"' <<<"$a"

# The LP backend does not change the tree.
counts() { grep -oE '"(faces|lines_inserted|leaves|transparent_leaves|nodes|height)": [0-9]+' | tr '\n' ' '; }
c=$("$PSP" build --random 3 --seed 2 --lp cgal --json --quiet | counts)
d=$("$PSP" build --random 3 --seed 2 --lp simplex --json --quiet | counts)
check "backends agree" test "$c" = "$d"
check "counts extracted" grep -q '"nodes": ' <<<"$c"

# A malformed file: exit 2, the message names file and line, nothing on stdout.
printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n1 0 zz\n3 0 1 2\n' > "$TMP/bad.off"
"$PSP" build "$TMP/bad.off" --json >"$TMP/stdout" 2>"$TMP/stderr"
rc=$?
check "bad file exits 2" test "$rc" -eq 2
check "bad file names file:line" grep -q "bad.off:5: z coordinate" "$TMP/stderr"
check "bad file prints nothing on stdout" test ! -s "$TMP/stdout"

# gen into an impossible place fails and leaves nothing behind.
"$PSP" gen --triangles 2 -o "$TMP/nodir/x.off" 2>/dev/null
check "gen to a missing directory fails" test $? -ne 0
check "nothing half-written" test ! -e "$TMP/nodir"

# Usage errors are clear.
"$PSP" build --random 2 --bogus 2>"$TMP/err"; rc=$?
check "unknown option exits 2" test "$rc" -eq 2
check "unknown option named" grep -q "unknown option '--bogus'" "$TMP/err"
"$PSP" build --random 2 --window 1,2,3 2>"$TMP/err"; rc=$?
check "bad window exits 2" test "$rc" -eq 2
check "bad window explained" grep -q "five values" "$TMP/err"

# The shared vectors through the command line.
v=$("$PSP" build "$DATA/vectors/random3.off" --window 0,0,64,64,-16 --json --quiet)
check "random3 leaves via CLI" grep -q '"leaves": 217,' <<<"$v"

echo "$pass passed, $fails failed"
[ "$fails" -eq 0 ]
