// Scene families for the differential fuzzer (issue 5): SPEC §7's random
// scenes and the degenerate and ill-conditioned inputs that trouble float
// implementations. Every scene is reproducible from (family, seed).
#pragma once

#include "exact/core/random_scene.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/window.hpp"

#include <string>
#include <vector>

namespace psp::fuzz {

struct FuzzScene {
  Scene scene;
  Window window;
  std::string family;
  std::uint64_t seed = 0;
  std::string note;  // what the generator did (e.g. the perturbation size)
};

// The families, from THE table in families.cpp (psp tables lists it).
struct FamilyInfo {
  std::string name, summary;
};
const std::vector<FamilyInfo>& families();
const std::vector<std::string>& family_names();  // the same, names only

// Throws std::invalid_argument for an unknown family. `size` bounds the
// number of triangles (small scenes keep a campaign fast).
FuzzScene make_scene(const std::string& family, std::uint64_t seed, int size = 4);

// near: a degenerate configuration with vertices moved by exactly 2^-k.
FuzzScene near_degenerate(std::uint64_t seed, int k, int size = 4);

}  // namespace psp::fuzz
