// libFuzzer target: the differential comparison of one scene, as `psp fuzz`
// runs it (fuzz/differential.hpp): the exact build against the float build,
// the exact build against itself without filters, its certificate checked by
// the independent checker, and sampled lines against the oracle. A float
// tree that differs is a finding, not a crash; a failure of the exact build
// aborts (a bug).
//
// The input chooses the scene. Byte 0 even: a family of psp fuzz's table
// (byte 1), its seed (bytes 2..9, little endian) and 1..3 triangles (byte 0
// / 2). Byte 0 odd: up to 3 triangles of the following bytes, 9 per
// triangle (x, y in 0..255, z in 1..64, above the default window); invalid
// triangles and triangles that touch an earlier one are left out. Scenes of
// more than 12 vertices are skipped (a fuzz target must be fast: three
// polygons of 24 vertices took 93 s and 2 GiB under ASan, libFuzzer's
// out-of-memory limit; psp fuzz runs the larger scenes).
#include "exact/core/random_scene.hpp"
#include "exact/core/window.hpp"
#include "fuzz/differential.hpp"
#include "fuzz/families.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace {

psp::fuzz::FuzzScene from_bytes(const std::uint8_t* data, std::size_t size) {
  psp::fuzz::FuzzScene s;
  s.family = "bytes";
  for (std::size_t at = 1; at + 9 <= size && s.scene.polygons.size() < 3; at += 9) {
    psp::Polygon t;
    for (int v = 0; v < 3; ++v) {
      const std::uint8_t* c = data + at + 3 * v;
      t.vertices.push_back(psp::Point3{psp::Rat(c[0]), psp::Rat(c[1]), psp::Rat(1 + c[2] % 64)});
    }
    if (psp::polygon_defect(t)) continue;
    bool touches = false;
    for (const auto& p : s.scene.polygons) touches = touches || psp::triangles_touch(p, t);
    if (!touches) s.scene.polygons.push_back(t);
  }
  if (s.scene.polygons.empty()) return s;
  try {
    s.window = psp::default_window(s.scene);
  } catch (const std::invalid_argument&) {
    s.scene.polygons.clear();  // a box flat in x or y has no default window (SPEC §2): nothing to build
  }
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  psp::fuzz::FuzzScene s;
  if (data[0] % 2 == 0) {
    const auto& names = psp::fuzz::family_names();
    std::uint64_t seed = 0;
    for (std::size_t k = 0; k < 8 && 2 + k < size; ++k) seed |= std::uint64_t{data[2 + k]} << (8 * k);
    s = psp::fuzz::make_scene(names[data[1] % names.size()], seed, 1 + data[0] / 2 % 3);
  } else {
    s = from_bytes(data, size);
  }
  if (s.scene.polygons.empty()) return 0;
  // Many inputs per second: scenes of at most 12 vertices (the polygon
  // families reach 200 per polygon; psp fuzz runs those).
  std::size_t vertices = 0;
  for (const auto& p : s.scene.polygons) vertices += p.vertices.size();
  if (vertices > 12) return 0;
  psp::fuzz::DiffOptions o;
  o.oracle_lines = 20;  // fewer than psp fuzz's 200: many inputs per second
  const psp::fuzz::Outcome r = psp::fuzz::run_scene(s, o);
  if (!r.exact_failure.empty()) {
    std::fprintf(stderr, "EXACT BUILD FAILURE (%s, seed %llu): %s\n", s.family.c_str(),
                 static_cast<unsigned long long>(s.seed), r.exact_failure.c_str());
    std::abort();
  }
  return 0;
}
