#!/bin/bash -eu
# ClusterFuzzLite / OSS-Fuzz build script: the builder sets $CC $CXX $CFLAGS
# $CXXFLAGS (its sanitizer's: address, undefined or memory) $LIB_FUZZING_ENGINE
# $OUT $WORK; fuzz/build.sh builds GMP from $GMP_SOURCE with them (static),
# then the targets, their dictionaries and seed corpora into $OUT.
cd "$SRC/psp-exact"
WORK="$WORK/psp-exact" PSP_GMP_CACHE="$WORK/gmp" fuzz/build.sh
