#!/usr/bin/env bash
# Optional: psp mesh-info on real meshes from libcgal-demo's data archive
# (apt-get install libcgal-demo). Skipped (exit 77) when the archive is not
# installed; the meshes are extracted to a temporary folder, never kept.
set -u
PSP="$1"
ARCHIVE="${2:-/usr/share/doc/libcgal-dev/data.tar.gz}"
if [ ! -r "$ARCHIVE" ]; then
  echo "SKIPPED: $ARCHIVE not found (apt-get install libcgal-demo provides it)"
  exit 77
fi
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
# Closed triangle meshes (one component, no boundary), and small PLY files.
closed="elephant.off cow.off sphere.ply"
others="colored_tetra.ply cube_quad.off"
wanted=""
for m in $closed $others; do wanted="$wanted data/meshes/$m"; done
tar -xzf "$ARCHIVE" -C "$TMP" $wanted 2>/dev/null
fails=0
tried=0
for m in $closed $others; do
  f="$TMP/data/meshes/$m"
  [ -f "$f" ] || { echo "(not in the archive: $m)"; continue; }
  tried=$((tried + 1))
  out=$("$PSP" mesh-info "$f" --objects components --json)
  rc=$?
  faces=$(grep -oE '"faces": [0-9]+' <<<"$out" | head -1 | grep -oE '[0-9]+$')
  vertices=$(grep -oE '"vertices": [0-9]+' <<<"$out" | grep -oE '[0-9]+$')
  boundary=$(grep -oE '"boundary_edges": [0-9]+' <<<"$out" | grep -oE '[0-9]+$')
  objects=$(grep -oE '"objects": [0-9]+' <<<"$out" | grep -oE '[0-9]+$')
  seconds=$(grep -oE '"read_seconds": [0-9.e-]+' <<<"$out" | grep -oE '[0-9.e-]+$')
  echo "$m: exit $rc, $faces faces, $vertices vertices, $boundary boundary edges, $objects components, read in $seconds s"
  if [ $rc -ne 0 ] || [ "${faces:-0}" -lt 4 ]; then echo "FAIL: $m"; fails=$((fails + 1)); continue; fi
  case " $closed " in
    *" $m "*) if [ "$boundary" != 0 ] || [ "$objects" != 1 ]; then echo "FAIL: $m is not one closed surface"; fails=$((fails + 1)); fi ;;
  esac
done
if [ $tried -eq 0 ]; then
  echo "SKIPPED: none of the meshes are in $ARCHIVE"
  exit 77
fi
test $fails -eq 0
