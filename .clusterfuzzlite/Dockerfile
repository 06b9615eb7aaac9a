# ClusterFuzzLite's (and OSS-Fuzz's) build image for psp-exact's libFuzzer
# targets: the base builder's clang and sanitizer flags, CMake, zlib, and
# GNU's GMP source, which fuzz/build.sh builds with the same flags (MSan needs
# it instrumented; the builder's libc++ needs its own libgmpxx).
FROM gcr.io/oss-fuzz-base/base-builder
RUN apt-get update && apt-get install -y --no-install-recommends cmake make m4 xz-utils zip zlib1g-dev
RUN curl -fsSL https://ftp.gnu.org/gnu/gmp/gmp-6.3.0.tar.xz | tar -xJ -C $SRC && mv $SRC/gmp-6.3.0 $SRC/gmp
ENV GMP_SOURCE=$SRC/gmp
COPY . $SRC/psp-exact
WORKDIR $SRC/psp-exact
COPY .clusterfuzzlite/build.sh $SRC/
