// The random scenes of the experiments (SPEC §7, the paper's Section 4.1).
//
// The generator is specified down to the bit so that any implementation can
// reproduce it from the seed (docs/random-scenes.md); it uses no standard
// library distribution, whose results are implementation-defined.
#pragma once

#include "exact/core/scene.hpp"

#include <cstdint>

namespace psp {

// SplitMix64 (Steele, Lea, Flood 2014): one 64-bit state, one output per step.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  // Uniform integer in [lo, hi] by rejection (no modulo bias).
  std::int64_t uniform(std::int64_t lo, std::int64_t hi);

 private:
  std::uint64_t state_;
};

struct RandomSceneOptions {
  int triangles = 1;
  std::uint64_t seed = 1;
  std::int64_t size = 65536;  // the box [0, size]^3
};

// n pairwise disjoint triangles with integer coordinates in [0, S]^3.
// Throws std::invalid_argument for n < 0, S < 2 or S > 2^40.
Scene random_scene(const RandomSceneOptions& options);

// The same, for the common case: n triangles, a seed, the box size.
Scene random_scene(int triangles, std::uint64_t seed, std::int64_t size = 65536);

// Exact test: do the two closed (non-degenerate) triangles share any point?
// By separating axes, in triangle_contact.cpp.
bool triangles_touch(const Polygon& a, const Polygon& b);

}  // namespace psp
