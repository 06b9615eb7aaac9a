#!/usr/bin/env bash
# OSS-Fuzz / ClusterFuzzLite style build of the libFuzzer targets: uses
# $CC/$CXX (clang) and puts the targets, their seed corpora (zipped) and
# dictionaries in $OUT (default ./build-fuzz/out).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd); root=$(dirname "$here")
OUT=${OUT:-$root/build-fuzz/out}; mkdir -p "$OUT"
# -O1 with line tables only, as OSS-Fuzz builds: the checker target links the
# solver (its oracle), and full debug info at -O2 triples the build time.
CC=${CC:-clang} CXX=${CXX:-clang++} cmake -S "$root" -B "$root/build-fuzz" -DPSP_BUILD_FUZZERS=ON -DPSP_BUILD_TESTS=OFF \
  -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1 -gline-tables-only" >/dev/null
cmake --build "$root/build-fuzz" -j "$(nproc)" --target fuzz_scene_parser fuzz_tree_reader fuzz_checker
for t in fuzz_scene_parser fuzz_tree_reader fuzz_checker; do
  cp "$root/build-fuzz/fuzz/$t" "$OUT/"
  [ -f "$here/$t.dict" ] && cp "$here/$t.dict" "$OUT/"
  (cd "$here/corpus/$t" && zip -q -r "$OUT/${t}_seed_corpus.zip" .) 2>/dev/null || true
done
echo "fuzz targets in $OUT"
