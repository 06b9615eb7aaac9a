#!/usr/bin/env bash
# The libFuzzer targets, built as OSS-Fuzz and ClusterFuzzLite build them
# (.clusterfuzzlite/build.sh calls this; so does `./build.sh test`). Taken
# from the environment, with defaults for a local run:
#
#   CC, CXX             clang, clang++
#   CFLAGS, CXXFLAGS    -O1 -gline-tables-only -fno-omit-frame-pointer
#                       -fsanitize=address,undefined -fsanitize=fuzzer-no-link
#                       (OSS-Fuzz: its sanitizer's flags, ASan, UBSan or MSan)
#   LIB_FUZZING_ENGINE  -fsanitize=fuzzer (linked into the targets only)
#   OUT                 the targets, their dictionaries and zipped seed
#                       corpora (default ./build-fuzz/out)
#   WORK                the build trees (default ./build-fuzz)
#   GMP_PREFIX          a static GMP built with these flags (include/,
#                       lib/libgmp.a, lib/libgmpxx.a). Default: Debian's
#                       libgmp.a when the flags allow it (libstdc++, no MSan),
#                       else fuzz/build_gmp.sh builds one, kept in
#                       ${PSP_GMP_CACHE:-~/.cache/psp-fuzz}/gmp-HASH.
#
# GMP, zlib and (but under MSan) libstdc++ are linked statically: the
# targets run on machines without libgmp (ClusterFuzz's runners).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd); root=$(dirname "$here")
TARGETS=(fuzz_scene_parser fuzz_tree_reader fuzz_checker fuzz_differential)
export CC=${CC:-clang} CXX=${CXX:-clang++}
local_flags="-O1 -gline-tables-only -fno-omit-frame-pointer -fsanitize=address,undefined -fsanitize=fuzzer-no-link"
export CFLAGS=${CFLAGS:-$local_flags} CXXFLAGS=${CXXFLAGS:-$local_flags}
LIB_FUZZING_ENGINE=${LIB_FUZZING_ENGINE:--fsanitize=fuzzer}
OUT=${OUT:-$root/build-fuzz/out}; WORK=${WORK:-$root/build-fuzz}
mkdir -p "$OUT" "$WORK"
jobs=$(nproc)

# GMP: instrumented when the sanitizer needs it (MSan: every byte written by
# uninstrumented code reads as uninitialised) or when the C++ library is not
# Debian's libstdc++ (libgmpxx.a is compiled against it).
if [ -z "${GMP_PREFIX:-}" ]; then
  case " $CXXFLAGS " in
    *-fsanitize=memory*|*-stdlib=libc++*)
      # Outside the source tree (CMake refuses include paths in it for the
      # installed targets), one per compiler and flags.
      cache=${PSP_GMP_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/psp-fuzz}
      GMP_PREFIX=$cache/gmp-$(printf '%s\n' "$CC" "$CXX" "$CFLAGS" "$CXXFLAGS" | sha256sum | cut -c1-12)
      [ -f "$GMP_PREFIX/lib/libgmp.a" ] || "$here/build_gmp.sh" "$GMP_PREFIX" ;;
  esac
fi
if [ -n "${GMP_PREFIX:-}" ]; then
  gmp_include=$GMP_PREFIX/include gmp=$GMP_PREFIX/lib/libgmp.a gmpxx=$GMP_PREFIX/lib/libgmpxx.a
else
  gmp=$($CXX -print-file-name=libgmp.a) gmpxx=$($CXX -print-file-name=libgmpxx.a)
  gmp_include=$(dirname "$(echo '#include <gmpxx.h>' | $CXX -x c++ -E -M - 2>/dev/null | tr ' \\' '\n\n' | grep '/gmpxx.h$' | head -1)")
fi
for f in "$gmp" "$gmpxx"; do
  [ -f "$f" ] || { echo "fuzz/build.sh: no static GMP ($f); Debian: apt-get install libgmp-dev" >&2; exit 1; }
done
cmake_args=(-DGMP_INCLUDE_DIR="$gmp_include" -DGMP_LIBRARY="$gmp" -DGMPXX_LIBRARY="$gmpxx")
zlib=$($CXX -print-file-name=libz.a)
[ -f "$zlib" ] && cmake_args+=(-DZLIB_LIBRARY="$zlib")
# libstdc++ statically too, except under MSan (its runtime defines operator
# new and delete, which libstdc++.a defines again: "multiple definition of
# operator delete[](void*)") and with libc++ (the builder's choice).
link_flags="" dynamic='libgmp|libz\.'
case " $CXXFLAGS " in
  *-stdlib=libc++*|*-fsanitize=memory*) ;;
  *) link_flags="-static-libstdc++ -static-libgcc" dynamic="$dynamic|libstdc\+\+" ;;
esac

cmake -S "$root" -B "$WORK/cmake" -DPSP_BUILD_FUZZERS=ON -DPSP_BUILD_TESTS=OFF -DPSP_WITH_PYTHON=OFF \
  -DPSP_WITH_CGAL=OFF -DPSP_WITH_CDD=OFF -DPSP_WITH_PPL=OFF -DCMAKE_BUILD_TYPE=None \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$CXXFLAGS" -DCMAKE_EXE_LINKER_FLAGS="$link_flags" \
  -DPSP_FUZZING_ENGINE="$LIB_FUZZING_ENGINE" "${cmake_args[@]}" >/dev/null
cmake --build "$WORK/cmake" -j "$jobs" --target "${TARGETS[@]}"
for t in "${TARGETS[@]}"; do
  cp "$WORK/cmake/fuzz/$t" "$OUT/"
  if ldd "$OUT/$t" 2>/dev/null | grep -E "$dynamic" >&2; then
    echo "fuzz/build.sh: $t links the libraries above dynamically" >&2; exit 1
  fi
  [ -f "$here/$t.dict" ] && cp "$here/$t.dict" "$OUT/"
  rm -f "$OUT/${t}_seed_corpus.zip"
  (cd "$here/corpus/$t" && zip -q -r "$OUT/${t}_seed_corpus.zip" .)
done
echo "fuzz targets in $OUT: ${TARGETS[*]} (CXXFLAGS: $CXXFLAGS; engine: $LIB_FUZZING_ENGINE; GMP: $gmp)"
