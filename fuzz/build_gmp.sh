#!/usr/bin/env bash
# A static GMP (with gmpxx) built with $CC $CXX $CFLAGS $CXXFLAGS, for the
# fuzz targets under MSan (which needs every library instrumented) or libc++:
#
#   fuzz/build_gmp.sh PREFIX
#
# The source: $GMP_SOURCE (an unpacked GMP tree; .clusterfuzzlite/Dockerfile
# fetches GNU's release there), else Debian's source package, fetched into
# PREFIX.src with `apt-get source gmp` (needs a deb-src entry in apt's
# sources, e.g. Types: deb deb-src in /etc/apt/sources.list.d/debian.sources).
# No assembly: the sanitizers instrument C only. Needs m4 (and, for Debian's
# source, autoconf, automake and libtool).
set -euo pipefail
prefix=${1:?usage: fuzz/build_gmp.sh PREFIX}
command -v m4 >/dev/null || { echo "fuzz/build_gmp.sh: GMP's configure needs m4 (Debian: apt-get install m4)" >&2; exit 1; }
mkdir -p "$prefix"; prefix=$(cd "$prefix" && pwd)
src=${GMP_SOURCE:-}
if [ -z "$src" ]; then
  mkdir -p "$prefix.src"
  if ! ls -d "$prefix.src"/gmp-*/ >/dev/null 2>&1; then
    (cd "$prefix.src" && apt-get source -qq gmp >&2) || {
      echo "fuzz/build_gmp.sh: 'apt-get source gmp' failed: add a deb-src line to apt's sources (then apt-get update)," \
           "or set GMP_SOURCE to an unpacked GMP source tree" >&2
      exit 1
    }
  fi
  src=$(ls -d "$prefix.src"/gmp-*/ | head -1)
fi
src=$(cd "$src" && pwd)
# Debian's source (+dfsg) has no doc/ and patches only configure.ac and
# Makefile.am: regenerate the build files, as its package build does
# (dh_autoreconf; needs autoconf, automake, libtool).
if [ ! -f "$src/doc/Makefile.in" ] && grep -q doc/Makefile "$src/configure"; then
  command -v autoreconf >/dev/null ||
    { echo "fuzz/build_gmp.sh: $src needs autoreconf (Debian: apt-get install autoconf automake libtool)" >&2; exit 1; }
  (cd "$src" && autoreconf -fi >&2)
fi
build=$prefix.build; rm -rf "$build"; mkdir -p "$build"
echo "fuzz/build_gmp.sh: GMP from $src with CFLAGS=$CFLAGS into $prefix" >&2
(cd "$build" && "$src/configure" --prefix="$prefix" --disable-shared --enable-static --enable-cxx \
   --disable-assembly CC="${CC:-clang}" CXX="${CXX:-clang++}" CFLAGS="${CFLAGS:-}" CXXFLAGS="${CXXFLAGS:-}" \
   >"$build/configure.log" 2>&1) || { tail -n 30 "$build/config.log" >&2; echo "fuzz/build_gmp.sh: configure failed ($build/config.log)" >&2; exit 1; }
make -C "$build" -j "$(nproc)" >"$build/make.log" 2>&1 || { tail -n 30 "$build/make.log" >&2; exit 1; }
make -C "$build" install >"$build/install.log" 2>&1 || { tail -n 30 "$build/install.log" >&2; exit 1; }
rm -rf "$build"
echo "fuzz/build_gmp.sh: $prefix/lib/libgmp.a" >&2
