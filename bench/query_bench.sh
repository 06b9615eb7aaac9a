#!/usr/bin/env bash
# psp_bench's from-region sections (visible, pvs: issue 12) on real meshes.
#
#   bench/query_bench.sh [PSP_BENCH] [psp_bench flags ...]
#
# Installs libcgal-demo when its data archive is missing (as build.sh's
# install_missing does: apt-get, sudo when not root), extracts only the
# meshes it needs into a temporary folder (removed afterwards: meshes are
# never kept or committed), and runs
#   PSP_BENCH --sections visible,pvs --meshes TMP [flags ...]
# PSP_BENCH defaults to build/bench/psp_bench. Without the archive (no
# apt-get, no network) it runs the procedural parts only and says so.
# The committed run (docs/results/query/README.md):
#   bench/query_bench.sh build/bench/psp_bench --out docs/results/query
set -euo pipefail
cd "$(dirname "$0")/.."

BENCH=build/bench/psp_bench
if [ $# -gt 0 ] && [ "${1#--}" = "$1" ]; then BENCH=$1; shift; fi
ARCHIVE=/usr/share/doc/libcgal-dev/data.tar.gz
MESHES="elephant cow ChineseDragon-10kv armadillo bunny00"

install_missing() {
  dpkg-query -W -f='${Status}' libcgal-demo 2>/dev/null | grep -q "install ok installed" && return 0
  echo "query_bench.sh: installing libcgal-demo (its data archive holds the meshes)" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq && DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends libcgal-demo >&2
}

[ -x "$BENCH" ] || { echo "query_bench.sh: $BENCH not built (cmake --build build --target psp_bench)" >&2; exit 2; }
[ -r "$ARCHIVE" ] || install_missing || true
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
mesh_flags=()
if [ -r "$ARCHIVE" ]; then
  wanted=()
  for m in $MESHES; do wanted+=("data/meshes/$m.off"); done
  # Only the wanted members; a member missing from the archive is said so by psp_bench.
  tar -xzf "$ARCHIVE" -C "$TMP" --strip-components=2 "${wanted[@]}" 2>/dev/null || true
  mesh_flags=(--meshes "$TMP")
else
  echo "query_bench.sh: $ARCHIVE not found (libcgal-demo): procedural scenes only" >&2
fi
"$BENCH" --sections visible,pvs "${mesh_flags[@]}" "$@"
