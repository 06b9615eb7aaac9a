# ClusterFuzzLite project (https://google.github.io/clusterfuzzlite/): the
# targets are fuzz/fuzz_*.cc, built by .clusterfuzzlite/build.sh.
language: c++
sanitizers:
  - address
  - undefined
  - memory
