#!/usr/bin/env bash
# One entry point for a fresh Debian machine: installs what is missing,
# builds, and runs the main job or the tests.
#
#   ./build.sh run     build, then run the main job on its embedded default
#   ./build.sh test    build, then run the whole test suite (what CI runs)
#   ./build.sh deps    only install the missing Debian packages
#   ./build.sh build   only configure and build (into ./build)
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake g++ make libgmp-dev libcgal-dev libboost-dev catch2 libcdd-dev libppl-dev zlib1g-dev
          python3 python3-matplotlib python3-jsonschema
          pybind11-dev python3-pybind11 python3-dev python3-numpy python3-pytest
          slurm-wlm munge parallel)  # the cluster recipes' tests (issue 14): Slurm, GNU parallel

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "build.sh: installing ${missing[*]}" >&2
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
}

build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j "$(nproc)"
}

case "${1:-run}" in
  deps) install_missing ;;
  build) install_missing; build ;;
  run)
    # The main job: a small run of the paper's experiment (about a minute on
    # two cores): CSV, fits and plots in ./results.
    install_missing; build
    ./build/cli/psp experiment --max-n 7 --scenes 10 --out results
    ;;
  test)
    # The Catch2 suite, the command-line checks, every `psp theorem` claim on
    # a small budget and a bounded differential fuzz campaign (all CTest),
    # then a short libFuzzer run of each target when clang is installed,
    # built by fuzz/build.sh as ClusterFuzzLite builds them (ASan + UBSan by
    # default; CFLAGS/CXXFLAGS from outside choose another sanitizer).
    install_missing; build
    (cd build && ctest --output-on-failure -j "$(nproc)")
    if command -v clang++ >/dev/null 2>&1 && [ "${PSP_SKIP_LIBFUZZER:-0}" != 1 ]; then
      fuzz_seconds=${PSP_LIBFUZZER_SECONDS:-20}
      # A clang without libFuzzer's runtime skips the smoke run; with it, a
      # fuzz build that fails is a failure (a target that no longer compiles).
      probe=$(mktemp -d)
      printf '#include <stddef.h>\n#include <stdint.h>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' >"$probe/p.cc"
      if ! clang++ -fsanitize=fuzzer,address "$probe/p.cc" -o "$probe/p" >/dev/null 2>&1; then
        rm -rf "$probe"
        echo "build.sh: clang++ has no libFuzzer runtime here: libFuzzer smoke run skipped" >&2
        exit 0
      fi
      rm -rf "$probe"
      if OUT="$PWD/build-fuzz/out" fuzz/build.sh >build-fuzz.log 2>&1; then
        for t in fuzz_scene_parser fuzz_tree_reader fuzz_checker fuzz_differential; do
          work=$(mktemp -d)
          cp fuzz/corpus/$t/* "$work"/
          dict=(); [ -f "fuzz/$t.dict" ] && dict=(-dict="../fuzz/$t.dict")
          echo "build.sh: libFuzzer $t for ${fuzz_seconds}s" >&2
          (cd build-fuzz && set -o pipefail && ./out/$t -max_total_time="$fuzz_seconds" "${dict[@]}" \
             -print_final_stats=1 "$work" 2>&1 | tail -3) || { echo "build.sh: libFuzzer $t FAILED" >&2; exit 1; }
          rm -rf "$work"
        done
      else
        tail -20 build-fuzz.log >&2
        echo "build.sh: the libFuzzer targets failed to build (build-fuzz.log)" >&2
        exit 1
      fi
    else
      echo "build.sh: no clang++: libFuzzer smoke run skipped" >&2
    fi
    ;;
  *) echo "usage: ./build.sh [run|test|deps|build]" >&2; exit 2 ;;
esac
