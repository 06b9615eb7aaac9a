#include "exact/core/random_scene.hpp"

#include "exact/core/window.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace psp {

std::int64_t SplitMix64::uniform(std::int64_t lo, std::int64_t hi) {
  const std::uint64_t range = static_cast<std::uint64_t>(hi - lo) + 1;  // hi >= lo
  if (range == 0) return static_cast<std::int64_t>(next());             // full 2^64
  const std::uint64_t limit = UINT64_MAX - (UINT64_MAX % range + 1) % range;
  std::uint64_t x;
  do x = next();
  while (x > limit);
  return lo + static_cast<std::int64_t>(x % range);
}

namespace {

struct Box {
  std::array<std::int64_t, 3> lo, hi;
};

Point3 point(const std::array<std::int64_t, 3>& c) { return Point3{Rat(c[0]), Rat(c[1]), Rat(c[2])}; }

// A uniform wall of the box, then a uniform integer point on it.
std::array<std::int64_t, 3> wall_point(SplitMix64& rng, const Box& b) {
  const int wall = static_cast<int>(rng.uniform(0, 5));
  const int axis = wall / 2;
  std::array<std::int64_t, 3> p{};
  for (int a = 0; a < 3; ++a) {
    if (a == axis) p[a] = (wall % 2 == 0) ? b.lo[a] : b.hi[a];
    else p[a] = rng.uniform(b.lo[a], b.hi[a]);
  }
  return p;
}

bool collinear(const std::array<std::int64_t, 3>& p, const std::array<std::int64_t, 3>& q,
               const std::array<std::int64_t, 3>& r) {
  Int u[3], v[3];
  for (int a = 0; a < 3; ++a) {
    u[a] = Int(static_cast<long>(q[a] - p[a]));
    v[a] = Int(static_cast<long>(r[a] - p[a]));
  }
  return u[1] * v[2] - u[2] * v[1] == 0 && u[2] * v[0] - u[0] * v[2] == 0 &&
         u[0] * v[1] - u[1] * v[0] == 0;
}

Polygon wall_triangle(SplitMix64& rng, const Box& b) {
  for (;;) {
    auto p = wall_point(rng, b), q = wall_point(rng, b), r = wall_point(rng, b);
    if (collinear(p, q, r)) continue;
    Polygon t;
    t.vertices = {point(p), point(q), point(r)};
    return t;
  }
}

void distribute(SplitMix64& rng, const Box& b, int n, std::vector<Box>& boxes) {
  if (n <= 0) return;
  if (n == 1) {
    boxes.push_back(b);
    return;
  }
  bool splittable = false;
  for (int a = 0; a < 3; ++a) splittable = splittable || b.hi[a] - b.lo[a] >= 2;
  if (!splittable)
    throw std::invalid_argument("random scene: a box became too small to split; use a larger --size");
  int axis;
  do axis = static_cast<int>(rng.uniform(0, 2));
  while (b.hi[axis] - b.lo[axis] < 2);
  const std::int64_t cut = rng.uniform(b.lo[axis] + 1, b.hi[axis] - 1);
  // n' = round(n * (cut - lo) / (hi - lo)), halves rounded up, in exact integers.
  const Int width(static_cast<long>(b.hi[axis] - b.lo[axis]));
  const Int num = Int(2 * n) * Int(static_cast<long>(cut - b.lo[axis])) + width;
  const Int den = 2 * width;
  const int first = static_cast<int>(Int(num / den).get_si());
  Box lower = b, upper = b;
  lower.hi[axis] = cut;
  upper.lo[axis] = cut;
  distribute(rng, lower, first, boxes);
  distribute(rng, upper, n - first, boxes);
}

}  // namespace

Scene random_scene(const RandomSceneOptions& o) {
  if (o.triangles < 0) throw std::invalid_argument("the number of triangles must be >= 0");
  if (o.size < 2 || o.size > (std::int64_t{1} << 40))
    throw std::invalid_argument("the box size must be in [2, 2^40]");
  SplitMix64 rng(o.seed);
  std::vector<Box> boxes;
  distribute(rng, Box{{0, 0, 0}, {o.size, o.size, o.size}}, o.triangles, boxes);
  Scene scene;
  scene.source = "random(n=" + std::to_string(o.triangles) + ", seed=" +
                 std::to_string(o.seed) + ", S=" + std::to_string(o.size) + ")";
  for (const Box& b : boxes) scene.polygons.push_back(wall_triangle(rng, b));
  // Triangles of different boxes can only meet on a shared wall; a later
  // triangle that touches an earlier one is drawn again in its box.
  for (size_t j = 0; j < scene.polygons.size(); ++j)
    for (size_t i = 0; i < j; ++i)
      if (triangles_touch(scene.polygons[i], scene.polygons[j])) {
        scene.polygons[j] = wall_triangle(rng, boxes[j]);
        i = static_cast<size_t>(-1);  // recheck against all earlier ones
      }
  scene.window_hint = to_string(spec_window(Int(static_cast<long>(o.size))));
  return scene;
}

Scene random_scene(int triangles, std::uint64_t seed, std::int64_t size) {
  RandomSceneOptions o;
  o.triangles = triangles;
  o.seed = seed;
  o.size = size;
  return random_scene(o);
}

}  // namespace psp
