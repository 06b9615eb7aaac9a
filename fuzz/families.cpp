#include "fuzz/families.hpp"

#include "exact/core/query_scenes.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

namespace psp::fuzz {

namespace {

const Int S = 64;  // the box of the hand-made families: [0,64]^3, window at z = -16

Window box_window() { return Window{0, 0, Rat(S), Rat(S), -16}; }

Rat coord(SplitMix64& g, long lo = 0, long hi = 64) { return Rat(g.uniform(lo, hi)); }

// a / b in canonical form: gmpxx's two-argument constructor does not reduce,
// and GMP's rational arithmetic and comparisons assume reduced inputs (an
// unreduced 2/4 compares unequal to 1/2).
Rat frac(long a, long b) {
  Rat r(a, b);
  r.canonicalize();
  return r;
}
Point3 point(SplitMix64& g, long zlo = 1, long zhi = 64) {
  return Point3{coord(g), coord(g), coord(g, zlo, zhi)};
}

Polygon triangle(const Point3& a, const Point3& b, const Point3& c) {
  Polygon p;
  p.vertices = {a, b, c};
  return p;
}

bool valid(const Polygon& p) { return !polygon_defect(p).has_value(); }

// A random valid triangle in the box.
Polygon random_triangle(SplitMix64& g) {
  for (;;) {
    Polygon t = triangle(point(g), point(g), point(g));
    if (valid(t)) return t;
  }
}

Scene spec(std::uint64_t seed, int size, SplitMix64& g) {
  RandomSceneOptions o;
  o.triangles = static_cast<int>(g.uniform(1, size));
  o.seed = seed;
  o.size = 64;
  return random_scene(o);
}

// A height field over a k x k grid: triangles that share edges and vertices.
Scene mesh(SplitMix64& g, int size) {
  const int k = static_cast<int>(g.uniform(2, std::max(2, size / 2 + 1)));
  const long step = 64 / k;
  std::vector<std::vector<Point3>> v(static_cast<size_t>(k + 1));
  for (int i = 0; i <= k; ++i)
    for (int j = 0; j <= k; ++j)
      v[static_cast<size_t>(i)].push_back(Point3{Rat(i * step), Rat(j * step), coord(g, 8, 40)});
  Scene s;
  for (int i = 0; i < k; ++i)
    for (int j = 0; j < k; ++j) {
      const auto& a = v[static_cast<size_t>(i)][static_cast<size_t>(j)];
      const auto& b = v[static_cast<size_t>(i + 1)][static_cast<size_t>(j)];
      const auto& c = v[static_cast<size_t>(i + 1)][static_cast<size_t>(j + 1)];
      const auto& d = v[static_cast<size_t>(i)][static_cast<size_t>(j + 1)];
      for (const Polygon& t : {triangle(a, b, c), triangle(a, c, d)})
        if (valid(t) && static_cast<int>(s.polygons.size()) < size) s.polygons.push_back(t);
    }
  return s;
}

Scene duplicate(SplitMix64& g, int size) {
  Scene s;
  const int n = static_cast<int>(g.uniform(1, std::max(1, size / 2)));
  for (int i = 0; i < n; ++i) s.polygons.push_back(random_triangle(g));
  while (static_cast<int>(s.polygons.size()) < size) {
    Polygon p = s.polygons[static_cast<size_t>(g.uniform(0, n - 1))];
    if (g.uniform(0, 1)) std::swap(p.vertices[1], p.vertices[2]);  // reversed copy
    s.polygons.push_back(p);
  }
  return s;
}

// Triangles in one plane z = c (or a tilted plane), some sharing vertices.
Scene coplanar(SplitMix64& g, int size) {
  Scene s;
  const long c = g.uniform(4, 60);
  const bool tilted = g.uniform(0, 1);
  auto on_plane = [&](long x, long y) {
    return Point3{Rat(x), Rat(y), tilted ? Rat(c) + frac(x, 8) : Rat(c)};
  };
  std::vector<Point3> shared;
  while (static_cast<int>(s.polygons.size()) < size) {
    Point3 p[3];
    for (auto& q : p) {
      if (!shared.empty() && g.uniform(0, 2) == 0) q = shared[static_cast<size_t>(g.uniform(0, static_cast<long>(shared.size()) - 1))];
      else q = on_plane(g.uniform(0, 64), g.uniform(0, 64));
    }
    Polygon t = triangle(p[0], p[1], p[2]);
    if (!valid(t)) continue;
    s.polygons.push_back(t);
    shared.insert(shared.end(), t.vertices.begin(), t.vertices.end());
  }
  return s;
}

// Edges whose lines pass through corners of the window.
Scene corners(SplitMix64& g, int size, const Window& w) {
  const Point3 corner[4] = {{w.x0, w.y0, w.z}, {w.x1, w.y0, w.z}, {w.x1, w.y1, w.z}, {w.x0, w.y1, w.z}};
  Scene s;
  while (static_cast<int>(s.polygons.size()) < size) {
    const Point3& c = corner[g.uniform(0, 3)];
    const Point3 a = point(g, 8, 64);
    // Two points on the line from the corner through a, and a third anywhere.
    const Rat t1(g.uniform(1, 4)), t2 = t1 + Rat(g.uniform(1, 4));
    const Point3 p{c.x + t1 * (a.x - c.x), c.y + t1 * (a.y - c.y), c.z + t1 * (a.z - c.z)};
    const Point3 q{c.x + t2 * (a.x - c.x), c.y + t2 * (a.y - c.y), c.z + t2 * (a.z - c.z)};
    Polygon t = triangle(p, q, point(g));
    if (valid(t)) s.polygons.push_back(t);
  }
  return s;
}

Scene scaled(const Scene& in, const Rat& factor, Window& w) {
  Scene s = in;
  for (auto& p : s.polygons)
    for (auto& v : p.vertices) {
      v.x *= factor;
      v.y *= factor;
      v.z *= factor;
    }
  w = Window{w.x0 * factor, w.y0 * factor, w.x1 * factor, w.y1 * factor, w.z * factor};
  return s;
}

// Long thin triangles: two far vertices and one very close to their segment.
Scene thin(SplitMix64& g, int size) {
  Scene s;
  while (static_cast<int>(s.polygons.size()) < size) {
    const Point3 a = point(g), b = point(g);
    const Rat t = frac(g.uniform(1, 999), 1000);
    Point3 c{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.z + t * (b.z - a.z)};
    c.z += Rat(1, 1 << 20);  // off the segment by 2^-20
    Polygon p = triangle(a, b, c);
    if (valid(p)) s.polygons.push_back(p);
  }
  return s;
}

// A convex polygon of about `k` vertices in the plane z = z0 + tx x + ty y
// (|tx|, |ty| <= 1/16): the parabola chain (i, i^2), i = -m..m, closed by
// its top edge, scaled into the box; with `collinear`, midpoints are put
// on some edges and the vertex list may start at one, so the first three
// vertices are collinear (the corner whose cross product vanishes: issue 10).
Polygon convex_polygon(SplitMix64& g, int k, long z0, bool collinear) {
  const long m = std::max(1, (k - 1) / 2);
  const Rat tx = frac(g.uniform(-4, 4), 64), ty = frac(g.uniform(-4, 4), 64);
  const long x0 = g.uniform(0, 16), y0 = g.uniform(0, 16), w = g.uniform(16, 48 - x0 + 16);
  auto at = [&](const Rat& u, const Rat& v) {  // u in [-1, 1], v in [0, 1]
    const Rat x = Rat(x0) + frac(w, 2) * (u + 1), y = Rat(y0) + Rat(w) * v;
    return Point3{x, y, Rat(z0) + tx * x + ty * y};
  };
  std::vector<Point3> v;
  for (long i = -m; i <= m; ++i) {
    const Rat u = frac(i, m);
    v.push_back(at(u, u * u));
    if (collinear && i < m && g.uniform(0, 3) == 0) {
      // The midpoint of this edge of the chain: collinear with its ends.
      const Rat u2 = frac(i + 1, m);
      v.push_back(at((u + u2) / 2, (u * u + u2 * u2) / 2));
    }
  }
  if (collinear) v.push_back(at(0, 1));  // the top edge's midpoint
  Polygon p;
  p.vertices = v;
  if (g.uniform(0, 1)) std::reverse(p.vertices.begin(), p.vertices.end());
  if (collinear) {
    // Start at a vertex between two collinear edges when there is one.
    for (size_t i = 0; i < p.vertices.size(); ++i) {
      const size_t n = p.vertices.size();
      const Point3 &a = p.vertices[i], &b = p.vertices[(i + 1) % n], &c = p.vertices[(i + 2) % n];
      const Rat ux = b.x - a.x, uy = b.y - a.y, wx = c.x - a.x, wy = c.y - a.y;
      if (ux * wy - uy * wx == 0) {
        std::rotate(p.vertices.begin(), p.vertices.begin() + static_cast<long>(i), p.vertices.end());
        break;
      }
    }
  }
  return p;
}

// Convex polygons beyond triangles (issue 10), some with collinear
// vertices, sometimes a repeated copy of one: either up to three of 4..12
// vertices in separate height bands (so every pair has a separating plane),
// or, one scene in six, a single large one of 13..200 vertices -- alone,
// since the tree of one 200-gon already has some 40,000 nodes and a second
// polygon's lines would cut most of them.
Scene polygons(SplitMix64& g, int size, bool collinear) {
  Scene s;
  if (g.uniform(0, 5) == 0) {
    const Polygon p = convex_polygon(g, static_cast<int>(g.uniform(13, 200)), 12, collinear);
    if (valid(p)) s.polygons.push_back(p);
  } else {
    const int n = static_cast<int>(g.uniform(1, std::min(3, std::max(1, size))));
    for (int i = 0; i < n; ++i) {
      const Polygon p = convex_polygon(g, static_cast<int>(g.uniform(4, 12)), 12 + 20 * i, collinear);
      if (valid(p)) s.polygons.push_back(p);
    }
  }
  if (g.uniform(0, 3) == 0 && !s.polygons.empty()) s.polygons.push_back(s.polygons[0]);  // a duplicate
  return s;
}

// The smallest window below the whole scene: its bounding box in x and y,
// a quarter of its height below it (at least 1).
Window window_below(const Scene& s) {
  Point3 lo = s.polygons.front().vertices.front(), hi = lo;
  for (const auto& p : s.polygons)
    for (const auto& v : p.vertices) {
      lo = Point3{std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = Point3{std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
  // A scene flat in x or y (one wall of a box) would give a window of no
  // area, which is no source: widen that side by 1 each way.
  if (lo.x == hi.x) lo.x -= 1, hi.x += 1;
  if (lo.y == hi.y) lo.y -= 1, hi.y += 1;
  return Window{lo.x, lo.y, hi.x, hi.y, lo.z - std::max(Rat(1), Rat((hi.z - lo.z) / 4))};
}

// A from-region query scene (issue 12) as a window scene, at most `size`
// polygons kept (the first ones).
void from_query(FuzzScene& f, QueryScene q, int size) {
  if (static_cast<int>(q.scene.polygons.size()) > size) q.scene.polygons.resize(static_cast<size_t>(std::max(1, size)));
  const auto w = source_window(q);
  f.window = w ? *w : window_below(q.scene);
  f.scene = q.scene;
  f.note = q.name + ": " + to_string(q.expected) + (w ? " (the window is the source)" : " (a window below the scene)");
}

// One of the named apertures, upright, k in 1..30.
void aperture(FuzzScene& f, SplitMix64& g, int size, const std::vector<std::string>& names) {
  ApertureOptions o;
  o.name = names[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(names.size()) - 1))];
  o.k = static_cast<int>(g.uniform(1, 30));
  o.seed = g.next();
  o.upright = true;
  int grid = 1;  // mesh-crack: 2 grid^2 + 1 polygons within size
  while (2 * (grid + 1) * (grid + 1) + 1 <= size) ++grid;
  o.grid = grid;
  from_query(f, aperture_scene(o), std::max(size, 2 * grid * grid + 1));
}

}  // namespace

FuzzScene near_degenerate(std::uint64_t seed, int k, int size) {
  SplitMix64 g(seed * 0x9E3779B97F4A7C15ull + 7);
  FuzzScene f;
  f.family = "near";
  f.seed = seed;
  f.window = box_window();
  // Start from a degenerate scene (shared edges or coplanar), then move
  // every vertex by +-2^-k in one coordinate.
  Scene base = g.uniform(0, 1) ? mesh(g, size) : coplanar(g, size);
  const Rat eps = Rat(1) / Rat(Int(1) << static_cast<unsigned>(k));
  for (auto& p : base.polygons)
    for (auto& v : p.vertices) {
      Rat* c[3] = {&v.x, &v.y, &v.z};
      *c[g.uniform(0, 2)] += g.uniform(0, 1) ? eps : Rat(-eps);
    }
  for (auto& p : base.polygons)
    if (valid(p)) f.scene.polygons.push_back(p);
  f.note = "perturbation 2^-" + std::to_string(k);
  return f;
}

// FNV-1a: a string hash that is the same on every compiler (std::hash is not).
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001b3ull;
  return h;
}

namespace {

using Maker = void (*)(FuzzScene& f, SplitMix64& g, int size);

struct FamilyRow {
  FamilyInfo info;
  Maker make;
};

void huge_or_tiny(FuzzScene& f, SplitMix64& g, int size, bool huge) {
  Window w = f.window;
  const Rat factor = huge ? Rat(Int(1) << 40) : Rat(1) / Rat(Int(1) << 40);
  f.scene = scaled(spec(f.seed, size, g), factor, w);
  f.window = w;
  f.note = huge ? "coordinates times 2^40" : "coordinates times 2^-40";
}

// THE table of scene families: `psp fuzz`, `psp-attack`, the tests and
// docs/tables.md all read it. A new family is a row here.
const std::vector<FamilyRow>& rows() {
  static const std::vector<FamilyRow> table = {
      {{"spec", "SPEC §7's random triangles"},
       [](FuzzScene& f, SplitMix64& g, int size) { f.scene = spec(f.seed, size, g); }},
      {{"mesh", "triangles sharing edges and vertices"},
       [](FuzzScene& f, SplitMix64& g, int size) { f.scene = mesh(g, size); }},
      {{"duplicate", "repeated triangles and repeated edges"},
       [](FuzzScene& f, SplitMix64& g, int size) { f.scene = duplicate(g, size); }},
      {{"coplanar", "triangles in one plane"},
       [](FuzzScene& f, SplitMix64& g, int size) { f.scene = coplanar(g, size); }},
      {{"corners", "vertices on the window's corner lines"},
       [](FuzzScene& f, SplitMix64& g, int size) { f.scene = corners(g, size, f.window); }},
      {{"near", "a degenerate scene with vertices moved by 2^-k, k in 8..50"},
       [](FuzzScene& f, SplitMix64& g, int size) {
         f = near_degenerate(f.seed, static_cast<int>(g.uniform(8, 50)), size);
       }},
      {{"huge", "SPEC scenes times 2^40"},
       [](FuzzScene& f, SplitMix64& g, int size) { huge_or_tiny(f, g, size, true); }},
      {{"tiny", "SPEC scenes times 2^-40"},
       [](FuzzScene& f, SplitMix64& g, int size) { huge_or_tiny(f, g, size, false); }},
      {{"thin", "needle-like, ill-conditioned triangles"},
       [](FuzzScene& f, SplitMix64& g, int size) { f.scene = thin(g, size); }},
      {{"polygons", "convex 4- to 200-gons"},
       [](FuzzScene& f, SplitMix64& g, int size) { f.scene = polygons(g, size, false); }},
      {{"collinear", "convex polygons with collinear vertices and collinear first corners"},
       [](FuzzScene& f, SplitMix64& g, int size) { f.scene = polygons(g, size, true); }},
      // Issue 12's query scenes (exact/core/query_scenes.hpp), each kept whole
      // (an aperture's answer needs all of it): the window is the source when
      // the source is one, else a window below the scene.
      {{"slit", "two coplanar walls with a slit of width 16*2^-k (from-region: VISIBLE)"},
       [](FuzzScene& f, SplitMix64& g, int size) { aperture(f, g, size, {"slit"}); }},
      {{"crack", "two coplanar walls abutting exactly (from-region: HIDDEN)"},
       [](FuzzScene& f, SplitMix64& g, int size) { aperture(f, g, size, {"crack"}); }},
      {{"near-depth", "walls 16*2^-k apart in depth meeting, overlapping or gapping in view"},
       [](FuzzScene& f, SplitMix64& g, int size) {
         aperture(f, g, size, {"near-depth", "near-depth-overlap", "near-depth-gap"});
       }},
      {{"mesh-crack", "a triangulated wall with shared edges before a target (grid grows with --size)"},
       [](FuzzScene& f, SplitMix64& g, int size) { aperture(f, g, size, {"mesh-crack"}); }},
      {{"touching-target", "a target sharing an edge or a vertex with an occluder, hidden or in view"},
       [](FuzzScene& f, SplitMix64& g, int size) { aperture(f, g, size, {"touching-hidden", "touching-visible"}); }},
      {{"shared-edge", "a target on the source's edge (from-region only: the source is not in the scene)"},
       [](FuzzScene& f, SplitMix64& g, int size) { aperture(f, g, size, {"shared-edge", "shared-edge-hidden"}); }},
      {{"collinear-occluders", "the crack and the slit with collinear vertices on walls and target"},
       [](FuzzScene& f, SplitMix64& g, int size) { aperture(f, g, size, {"collinear-crack", "collinear-slit"}); }},
      {{"plane-crossing", "an occluder crossing the source's plane (window below the scene)"},
       [](FuzzScene& f, SplitMix64& g, int size) {
         aperture(f, g, size, {"plane-crossing", "plane-crossing-visible"});
       }},
      {{"city", "the first --size faces of a city of boxes with a ground (window below the ground)"},
       [](FuzzScene& f, SplitMix64& g, int size) {
         CityOptions o;
         o.boxes = std::max(1, size / 5);
         o.ground = size > 5 * o.boxes;
         o.seed = g.next();
         from_query(f, city_scene(o), size);
       }},
      {{"terrain", "a height field of 2 n^2 triangles, n^2 <= --size / 2 (window below it)"},
       [](FuzzScene& f, SplitMix64& g, int size) {
         TerrainOptions o;
         o.cells = 1;
         while (2 * (o.cells + 1) * (o.cells + 1) <= size) ++o.cells;
         o.seed = g.next();
         from_query(f, terrain_scene(o), size);
       }},
  };
  return table;
}

}  // namespace

const std::vector<FamilyInfo>& families() {
  static const std::vector<FamilyInfo> infos = [] {
    std::vector<FamilyInfo> v;
    for (const auto& r : rows()) v.push_back(r.info);
    return v;
  }();
  return infos;
}

const std::vector<std::string>& family_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const auto& r : rows()) v.push_back(r.info.name);
    return v;
  }();
  return names;
}

FuzzScene make_scene(const std::string& family, std::uint64_t seed, int size) {
  SplitMix64 g(seed ^ fnv1a(family));
  FuzzScene f;
  f.family = family;
  f.seed = seed;
  f.window = box_window();
  const FamilyRow* row = nullptr;
  for (const auto& r : rows())
    if (r.info.name == family) row = &r;
  if (!row) throw std::invalid_argument("unknown scene family '" + family + "'");
  row->make(f, g, size);
  if (family == "near") return f;  // near_degenerate names its own source
  f.scene.source = family + "/" + std::to_string(seed);
  return f;
}

}  // namespace psp::fuzz
