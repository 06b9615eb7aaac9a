#!/bin/sh
# Cells with more than 128 facets (issue 10): one convex m-gon above the
# window gives a cell of m + 4 facets, and m >= 125 used to stop the build
# ("a cell has more than 128 facets"). Builds the 125-gon's tree with a
# certificate and checks it with the independent checker; builds the 200-
# and 300-gon's trees (their certify + check take about 1 and 3.5 minutes
# on two cores, so they run only with PSP_LONG_TESTS=1).
#
# usage: big_polygon_test.sh PSP SCENE_PARSE_PROBE
set -u
PSP=$1
PROBE=$2
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
failures=0
check() {  # NAME COMMAND...: run, report, count failures
  name=$1
  shift
  if "$@"; then echo "ok   $name"; else echo "FAIL $name"; failures=$((failures + 1)); fi
}

# A convex m-gon at z = 7, integer vertices on a circle of radius 100000
# (strictly convex for these m), above the window [0, 200020]^2 at z = 0.
gon() {
  awk -v m="$1" -v r=100000 'BEGIN {
    pi = atan2(0, -1)
    printf "OFF\n# psp-window: 0,0,%d,%d,0\n%d 1 0\n", 2 * r + 20, 2 * r + 20, m
    for (k = 0; k < m; k++) {
      a = 2 * pi * k / m
      printf "%d %d 7\n", int(r * cos(a) + r + 10.5), int(r * sin(a) + r + 10.5)
    }
    printf "%d", m
    for (k = 0; k < m; k++) printf " %d", k
    printf "\n"
  }' > "$TMP/gon$1.off"
}

certified() {  # M: build with a certificate, then the checker must say VERIFIED
  m=$1
  gon "$m"
  "$PSP" build "$TMP/gon$m.off" --quiet --certify "$TMP/cert$m" > "$TMP/build$m.out" 2>&1 &&
    "$PSP" check "$TMP/cert$m/scene.off" "$TMP/cert$m/tree.psptree" "$TMP/cert$m/certificate.pspcert" \
      > "$TMP/check$m.out" 2>&1 &&
    grep -q "^VERIFIED" "$TMP/check$m.out" ||
    { cat "$TMP/build$m.out" "$TMP/check$m.out" 2>/dev/null | tail -5; return 1; }
}

built() {  # M: the tree builds, with m^2/2 + 1 leaves (the measured count)
  m=$1
  gon "$m"
  "$PROBE" "$TMP/gon$m.off" | grep -q "^polygons 1 corners $m\$" || return 1
  "$PSP" build "$TMP/gon$m.off" --quiet --json > "$TMP/build$m.json" 2> "$TMP/build$m.err" ||
    { cat "$TMP/build$m.err"; return 1; }
  grep -q "\"leaves\": $((m * m / 2 + 1))[,}]" "$TMP/build$m.json" ||
    { echo "leaves: $(grep -o '"leaves": [0-9]*' "$TMP/build$m.json")"; return 1; }
}

check "125-gon (129 facets in a cell) certified and VERIFIED" certified 125
check "200-gon builds" built 200
check "300-gon builds" built 300
if [ "${PSP_LONG_TESTS:-0}" = 1 ]; then
  check "200-gon certified and VERIFIED" certified 200
  check "300-gon certified and VERIFIED" certified 300
fi
[ "$failures" = 0 ]
