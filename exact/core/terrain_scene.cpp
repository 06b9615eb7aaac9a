// The terrain of issue 12: a height field of 2 n^2 triangles (10 x 10 cells:
// the 200-triangle terrain) seen from a source beside it.
#include "exact/core/query_scenes.hpp"

#include "exact/core/random_scene.hpp"

#include <stdexcept>

namespace psp {

namespace {

constexpr std::int64_t kCell = 16, kMaxHeight = 24;

Polygon tri(const Point3& a, const Point3& b, const Point3& c) {
  Polygon p;
  p.vertices = {a, b, c};
  return p;
}

}  // namespace

QueryScene terrain_scene(const TerrainOptions& o) {
  if (o.cells < 1 || o.cells > 1000)
    throw std::invalid_argument("a terrain needs 1..1000 cells per side, not " + std::to_string(o.cells));
  const int n = o.cells;
  SplitMix64 g(o.seed ^ 0x7E44A1Bull);
  // Vertex (i, j) at (16 i, 16 j, h), h an integer in [0, 24].
  std::vector<Point3> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) v.push_back(Point3{Rat(kCell * i), Rat(kCell * j), Rat(g.uniform(0, kMaxHeight))});
  auto at = [&](int i, int j) { return v[static_cast<size_t>(j * (n + 1) + i)]; };
  QueryScene q;
  q.name = "terrain n=" + std::to_string(n) + " seed=" + std::to_string(o.seed);
  q.scene.source = "terrain(" + q.name + ")";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      // Counter-clockwise from +z; the diagonal of each cell is drawn.
      const Point3 a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (g.uniform(0, 1)) {
        q.scene.polygons.push_back(tri(a, b, c));
        q.scene.polygons.push_back(tri(a, c, d));
      } else {
        q.scene.polygons.push_back(tri(a, b, d));
        q.scene.polygons.push_back(tri(b, c, d));
      }
    }
  for (int k = 0; k < static_cast<int>(q.scene.polygons.size()); ++k) q.object.push_back(k);
  // The source: a 16 x 8 rectangle in the plane x = -16, over the middle of
  // the side x = 0, from z = 32 to 40 (above every height), facing +x.
  const Rat y0(8 * n - 8), y1(8 * n + 8), x(-kCell), z0(kMaxHeight + 8), z1(kMaxHeight + 16);
  q.source = {Point3{x, y0, z0}, Point3{x, y1, z0}, Point3{x, y1, z1}, Point3{x, y0, z1}};
  q.target = kEveryObject;
  q.expected = Expected::Unknown;
  q.reason = "not known by construction: every face of the terrain is a target (its PVS)";
  return q;
}

}  // namespace psp
