// Issue 12's query scenes (exact/core/query_scenes.hpp): reproducible, valid,
// and -- without any visibility code -- their answers by construction:
// HIDDEN ones by exact ray casting of many rational lines from the source,
// aimed at the cracks and edges too; VISIBLE ones by their own witness.
#include "exact/core/mesh_scene.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/core/query_hints.hpp"
#include "exact/core/query_scenes.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tools/ray_shoot.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <set>
#include <sstream>

using namespace psp;

namespace {

Point3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Point3 add(const Point3& a, const Point3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Point3 scale(const Point3& a, const Rat& s) { return {a.x * s, a.y * s, a.z * s}; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Rat dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

Polygon polygon(const std::vector<Point3>& v) {
  Polygon p;
  p.vertices = v;
  return p;
}
Point3 normal(const std::vector<Point3>& v) {
  const Normal3 n = newell_normal(polygon(v));
  return {n.x, n.y, n.z};
}

// Strictly inside the convex polygon: in its plane, strictly left of every
// edge about its normal (exact).
bool strictly_inside(const std::vector<Point3>& v, const Point3& x) {
  const Point3 n = normal(v);
  if (dot(n, sub(x, v[0])) != 0) return false;
  for (size_t i = 0; i < v.size(); ++i)
    if (!(dot(n, cross(sub(v[(i + 1) % v.size()], v[i]), sub(x, v[i]))) > 0)) return false;
  return true;
}

// A point with positive weights on every vertex: in the relative interior.
// The weights span many scales, so points close to edges and corners come
// up as well as central ones.
Point3 interior_point(const std::vector<Point3>& v, SplitMix64& g) {
  Point3 s{0, 0, 0};
  Rat total = 0;
  for (const Point3& p : v) {
    const Rat w(g.uniform(1, std::int64_t{1} << g.uniform(0, 40)));
    s = add(s, scale(p, w));
    total += w;
  }
  return scale(s, 1 / total);
}

Point3 edge_point(const std::vector<Point3>& v, SplitMix64& g) {
  const size_t i = static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(v.size()) - 1));
  const Rat t = Rat(g.uniform(0, 1 << 20)) / Rat(1 << 20);
  return add(v[i], scale(sub(v[(i + 1) % v.size()], v[i]), t));
}

// A point of an edge pushed out of the polygon, in its plane, by 2^-j
// (j in 1..60, in the max norm): inside a neighbour across a crack, or
// inside a gap however narrow.
Point3 pushed_edge_point(const std::vector<Point3>& v, SplitMix64& g) {
  const size_t i = static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(v.size()) - 1));
  const Point3 e = sub(v[(i + 1) % v.size()], v[i]);
  const Point3 out = cross(e, normal(v));  // points away from the polygon
  Rat m = abs(out.x);
  if (abs(out.y) > m) m = abs(out.y);
  if (abs(out.z) > m) m = abs(out.z);
  const Rat t = Rat(g.uniform(0, 1 << 20)) / Rat(1 << 20);
  const Rat eps = Rat(1) / Rat(Int(1) << static_cast<unsigned>(g.uniform(1, 60)));
  return add(add(v[i], scale(e, t)), scale(out, eps / m));
}

std::vector<Point3> vertices(const Polygon& p) { return p.vertices.to_vector(); }

// Exact ray casting from the source, polygon by polygon.
struct Caster {
  const QueryScene& q;
  std::vector<Scene> single;  // one scene per polygon: first_closed_hit on it alone
  std::set<int> target;
  explicit Caster(const QueryScene& qs) : q(qs) {
    for (const auto& p : q.scene.polygons) {
      Scene s;
      s.polygons.push_back(p);
      single.push_back(std::move(s));
    }
    for (int k : object_faces(q, q.target)) target.insert(k);
  }
  std::optional<Rat> t(int k, const Point3& p, const Point3& d) const {
    const RayHit h = first_closed_hit(single[static_cast<size_t>(k)], p, d);
    if (h.polygon < 0) return std::nullopt;
    return h.t;
  }
  // Does the ray p + t d (t > 0) meet the target first, strictly before
  // every other polygon (a tie with an occluder counts as blocked)?
  bool sees_target(const Point3& p, const Point3& d) const {
    std::optional<Rat> tt, to;
    for (int k = 0; k < static_cast<int>(single.size()); ++k) {
      const auto h = t(k, p, d);
      if (!h) continue;
      auto& best = target.count(k) ? tt : to;
      if (!best || *h < *best) best = h;
    }
    return tt && (!to || *tt < *to);
  }
};

struct Cast {
  long rays = 0, seeing = 0;
};

// Rays from the source's interior along n_S, from four kinds of lines:
// from a random point of the source to a random point of the target or to
// an anchor; the line through a target point and an anchor, or through two
// anchors
// (lines cut with the source's plane, kept when they cross its interior).
// Anchors: points on occluder edges, pushed just across them (into a crack
// or a gap), between the edges of two occluders, vertices, target points.
Cast cast_rays(const QueryScene& q, std::uint64_t seed, int samples) {
  const Caster c(q);
  SplitMix64 g(seed);
  const Point3 n = normal(q.source);
  std::vector<int> occluders, targets(c.target.begin(), c.target.end());
  for (int k = 0; k < static_cast<int>(q.scene.polygons.size()); ++k)
    if (!c.target.count(k)) occluders.push_back(k);
  auto poly_of = [&](const std::vector<int>& from) {
    return vertices(q.scene.polygons[static_cast<size_t>(from[static_cast<size_t>(g.uniform(0, static_cast<std::int64_t>(from.size()) - 1))])]);
  };
  auto target_point = [&] { return interior_point(poly_of(targets), g); };
  auto anchor = [&]() -> Point3 {
    const int kind = occluders.empty() ? 0 : static_cast<int>(g.uniform(0, 5));
    if (kind == 0) return target_point();
    if (kind == 1) return edge_point(poly_of(occluders), g);
    if (kind == 2) return poly_of(occluders)[0];
    if (kind == 3) return pushed_edge_point(poly_of(occluders), g);
    if (kind == 4) return edge_point(poly_of(targets), g);
    const Point3 a = edge_point(poly_of(occluders), g), b = edge_point(poly_of(occluders), g);
    const Rat u(g.uniform(1, 1000)), v(g.uniform(1, 1000));
    return scale(add(scale(a, u), scale(b, v)), 1 / (u + v));
  };
  Cast out;
  for (int i = 0; i < samples; ++i) {
    Point3 p, d;
    if (i % 4 < 2) {
      p = interior_point(q.source, g);
      d = sub(i % 4 == 0 ? target_point() : anchor(), p);
    } else {
      const Point3 a = i % 4 == 3 ? anchor() : target_point(), b = anchor();
      d = sub(b, a);
      const Rat nd = dot(n, d);
      if (nd == 0) continue;
      p = add(a, scale(d, dot(n, sub(q.source[0], a)) / nd));
      if (!strictly_inside(q.source, p)) continue;
    }
    const Rat nd = dot(n, d);
    if (nd == 0) continue;
    if (nd < 0) d = scale(d, -1);
    ++out.rays;
    out.seeing += c.sees_target(p, d);
  }
  return out;
}

// The witness: p inside the source, q inside a target face, going along
// n_S, and [p, q] meets that face at q and no other polygon at all.
std::string witness_problem(const QueryScene& q) {
  if (!q.witness) return "no witness";
  const Point3 &p = q.witness->p, &w = q.witness->q;
  if (!strictly_inside(q.source, p)) return "p is not inside the source";
  int face = -1;
  for (int k : object_faces(q, q.target))
    if (strictly_inside(vertices(q.scene.polygons[static_cast<size_t>(k)]), w)) face = k;
  if (face < 0) return "q is not inside a target face";
  const Point3 d = sub(w, p);
  if (!(dot(normal(q.source), d) > 0)) return "the witness does not leave the source along n_S";
  const Caster c(q);
  for (int k = 0; k < static_cast<int>(q.scene.polygons.size()); ++k) {
    const auto t = c.t(k, p, d);
    if (k == face && (!t || *t != 1)) return "the segment meets its target face before q";
    if (k != face && t && *t <= 1) return "the segment meets polygon " + std::to_string(k);
  }
  return "";
}

bool same(const QueryScene& a, const QueryScene& b) {
  if (a.scene.polygons.size() != b.scene.polygons.size()) return false;
  for (size_t k = 0; k < a.scene.polygons.size(); ++k)
    if (a.scene.polygons[k].vertices != b.scene.polygons[k].vertices) return false;
  auto seg = [](const std::optional<Segment3>& s) { return s ? std::vector<Point3>{s->p, s->q} : std::vector<Point3>{}; };
  auto cell = [](const std::optional<ViewCell>& s) { return s ? std::vector<Point3>{s->lo, s->hi} : std::vector<Point3>{}; };
  return a.name == b.name && a.object == b.object && a.source == b.source && a.target == b.target &&
         a.expected == b.expected && a.reason == b.reason && seg(a.witness) == seg(b.witness) &&
         cell(a.view_cell) == cell(b.view_cell);
}

// Valid for SPEC §8: polygons and source convex, planar, non-degenerate;
// objects numbered in face order; the target exists.
std::string invalid(const QueryScene& q) {
  for (size_t k = 0; k < q.scene.polygons.size(); ++k)
    if (auto d = polygon_defect(q.scene.polygons[k])) return "polygon " + std::to_string(k) + ": " + *d;
  if (auto d = polygon_defect(polygon(q.source))) return "source: " + *d;
  if (q.object.size() != q.scene.polygons.size()) return "one object id per polygon";
  try {
    objects_hint(q.object);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  if (q.target != kEveryObject && (q.target < 0 || q.target >= object_count(q))) return "target out of range";
  if (q.witness.has_value() != (q.expected == Expected::Visible)) return "a witness exactly when VISIBLE";
  return "";
}

ApertureOptions aperture(const std::string& name, int k, std::uint64_t seed, bool upright = false) {
  ApertureOptions o;
  o.name = name;
  o.k = k;
  o.seed = seed;
  o.upright = upright;
  o.grid = 3;
  return o;
}

}  // namespace

TEST_CASE("query scenes: the same parameters give the same exact scene", "[query-scenes]") {
  for (const auto& a : apertures())
    for (std::uint64_t seed : {1, 2}) {
      CAPTURE(a.name, seed);
      CHECK(same(aperture_scene(aperture(a.name, 13, seed)), aperture_scene(aperture(a.name, 13, seed))));
    }
  CityOptions c;
  c.boxes = 100;
  c.seed = 5;
  CHECK(same(city_scene(c), city_scene(c)));
  TerrainOptions t;
  t.seed = 3;
  CHECK(same(terrain_scene(t), terrain_scene(t)));
  // The seed matters (jitter, layout, heights).
  CHECK_FALSE(same(aperture_scene(aperture("slit", 13, 1)), aperture_scene(aperture("slit", 13, 2))));
  CityOptions c2 = c;
  c2.seed = 6;
  CHECK_FALSE(same(city_scene(c), city_scene(c2)));
}

TEST_CASE("query scenes: golden values pin the generators on every machine", "[query-scenes]") {
  // If these change, every stored scene and benchmark changes: bump on purpose.
  const QueryScene s = aperture_scene(aperture("slit", 8, 1));
  CHECK(source_hint(s.source) == "-21,0,-48;-5,0,-48;-5,-16,-48;-21,-16,-48");
  CHECK(source_hint(s.scene.polygons[0].vertices.to_vector()) == "-37,-113/16,-64;11,-113/16,-64;11,-32,-64;-37,-32,-64");
  CityOptions c;
  c.boxes = 100;
  const QueryScene city = city_scene(c);
  CHECK(source_hint(city.scene.polygons[4].vertices.to_vector()) == "8,8,15;26,8,15;26,24,15;8,24,15");
  CHECK(source_hint(city.source) == "10,310,1;14,310,1;14,310,5;10,310,5");
  CHECK(city.target == 22);
  TerrainOptions t;
  CHECK(source_hint(terrain_scene(t).scene.polygons[0].vertices.to_vector()) == "0,0,23;16,0,12;0,16,4");
}

TEST_CASE("query scenes: every aperture is valid and its VISIBLE witness is exact", "[query-scenes][exact]") {
  for (const auto& a : apertures())
    for (int k : {1, 9, 30, 60})
      for (std::uint64_t seed : {1, 2, 3})
        for (bool upright : {false, true}) {
          const QueryScene q = aperture_scene(aperture(a.name, k, seed, upright));
          CAPTURE(q.name);
          CHECK(invalid(q) == "");
          CHECK(q.expected == a.expected);
          CHECK(!q.reason.empty());
          if (q.expected == Expected::Visible) CHECK(witness_problem(q) == "");
        }
}

TEST_CASE("query scenes: HIDDEN apertures block every sampled line from the source", "[query-scenes][exact]") {
  for (const auto& a : apertures()) {
    if (a.expected != Expected::Hidden) continue;
    for (int k : {1, 9, 30})
      for (std::uint64_t seed : {1, 2}) {
        const QueryScene q = aperture_scene(aperture(a.name, k, seed, seed == 2));
        CAPTURE(q.name);
        const Cast r = cast_rays(q, 100 + seed, 800);
        CHECK(r.rays >= 50);
        CHECK(r.seeing == 0);
      }
  }
}

TEST_CASE("query scenes: the same sampling finds the lines of every VISIBLE aperture", "[query-scenes][exact]") {
  // The negative control: the check above can fail -- on a slit of width
  // 16*2^-30 it finds lines through the slit.
  for (const auto& a : apertures()) {
    if (a.expected != Expected::Visible) continue;
    for (int k : {1, 30}) {
      const QueryScene q = aperture_scene(aperture(a.name, k, 1));
      CAPTURE(q.name);
      CHECK(cast_rays(q, 7, 3000).seeing > 0);
    }
  }
}

TEST_CASE("query scenes: where the source is a window, the CGV tree sees the target iff VISIBLE", "[query-scenes][exact]") {
  // A second opinion from the code that exists: with every polygon above an
  // upright source, SPEC §2's tree of that window holds exactly the lines
  // leaving the source upwards, and a CGV leaf (real lines in its open
  // cell) sees the target iff an open set of lines does.
  int trees = 0;
  for (const auto& a : apertures())
    for (int k : {3, 20})
      for (std::uint64_t seed : {1, 2}) {
        ApertureOptions o = aperture(a.name, k, seed, true);
        o.grid = 1;
        const QueryScene q = aperture_scene(o);
        const auto w = source_window(q);
        if (!w) continue;
        CAPTURE(q.name);
        PipelineOptions po;
        po.leaves.skeleton = false;
        const PspTree t = timed_trim(build_tree(q.scene, *w, po).tree, Trim::CGV).tree;
        int seeing = 0;
        for (const Node& n : t.nodes)
          if (n.is_leaf() && n.emptiness != Emptiness::Empty && n.visible == q.target) ++seeing;
        CHECK((seeing > 0) == (q.expected == Expected::Visible));
        ++trees;
      }
  CHECK(trees >= 30);
}

TEST_CASE("query scenes: the witness check rejects a witness that is blocked or misplaced", "[query-scenes]") {
  const QueryScene q = aperture_scene(aperture("slit", 10, 1));
  REQUIRE(witness_problem(q) == "");
  const Segment3 w = *q.witness;
  // A third polygon with the witness segment as an edge closes the slit.
  QueryScene closed = q;
  closed.scene.polygons.push_back(polygon({w.p, add(w.p, Point3{1, 1, 1}), w.q}));
  closed.object.push_back(static_cast<int>(closed.object.size()));
  CHECK(witness_problem(closed) == "the segment meets polygon " + std::to_string(closed.object.size() - 1));
  QueryScene moved = q;
  moved.witness = Segment3{w.p, add(w.p, sub(w.q, w.p))};
  CHECK(witness_problem(moved) == "");
  moved.witness = Segment3{w.p, add(w.p, scale(sub(w.q, w.p), Rat(1, 2)))};
  CHECK(witness_problem(moved) == "q is not inside a target face");
  moved.witness = Segment3{w.q, w.p};
  CHECK(witness_problem(moved) == "p is not inside the source");
  moved.witness = Segment3{q.source[0], w.q};
  CHECK(witness_problem(moved) == "p is not inside the source");
}

TEST_CASE("query scenes: the city has the expected polygons and view cells on the streets", "[query-scenes]") {
  for (int n : {1, 7, 100, 1000})
    for (int faces : {5, 6, 10, 12})
      for (bool ground : {true, false}) {
        CityOptions o;
        o.boxes = n;
        o.box_faces = faces;
        o.ground = ground;
        o.seed = static_cast<std::uint64_t>(n + faces);
        o.view_cell = faces;
        const QueryScene q = city_scene(o);
        CAPTURE(q.name);
        REQUIRE(static_cast<long>(q.scene.polygons.size()) == city_polygon_count(o));
        CHECK(static_cast<long>(q.scene.polygons.size()) == static_cast<long>(n) * faces + ground);
        CHECK(object_count(q) == n + ground);
        CHECK(invalid(q) == "");
        CHECK(q.target >= 0);
        CHECK(q.target < n);
        REQUIRE(q.view_cell);
        const ViewCell& cell = *q.view_cell;
        CHECK(cell.lo.z > 0);  // above the ground
        // The source is an outward face of the cell.
        const Point3 mid = scale(add(cell.lo, cell.hi), Rat(1, 2));
        CHECK(dot(normal(q.source), sub(interior_point(q.source, *std::make_unique<SplitMix64>(3)), mid)) > 0);
        for (const Point3& v : q.source) {
          CHECK(((v.x == cell.lo.x || v.x == cell.hi.x) || (v.y == cell.lo.y || v.y == cell.hi.y) || v.z == cell.hi.z));
        }
        // Boxes are apart from each other and from the view cell.
        std::vector<std::pair<Point3, Point3>> boxes(static_cast<size_t>(n));
        for (int k = 0; k < static_cast<int>(q.scene.polygons.size()); ++k) {
          const int id = q.object[static_cast<size_t>(k)];
          if (id == n) continue;
          auto& b = boxes[static_cast<size_t>(id)];
          for (const Point3& v : q.scene.polygons[static_cast<size_t>(k)].vertices) {
            if (b.first == Point3{} && b.second == Point3{}) b = {v, v};
            b.first = {std::min(b.first.x, v.x), std::min(b.first.y, v.y), std::min(b.first.z, v.z)};
            b.second = {std::max(b.second.x, v.x), std::max(b.second.y, v.y), std::max(b.second.z, v.z)};
          }
        }
        auto apart = [](const Point3& alo, const Point3& ahi, const Point3& blo, const Point3& bhi) {
          return ahi.x < blo.x || bhi.x < alo.x || ahi.y < blo.y || bhi.y < alo.y;
        };
        for (const auto& b : boxes) CHECK(apart(b.first, b.second, cell.lo, cell.hi));
        if (n <= 100)
          for (size_t i = 0; i < boxes.size(); ++i)
            for (size_t j = 0; j < i; ++j)
              CHECK(apart(boxes[i].first, boxes[i].second, boxes[j].first, boxes[j].second));
      }
}

TEST_CASE("query scenes: a 10,000-box city is generated well under a second", "[query-scenes][timing]") {
  CityOptions o;
  o.boxes = 10000;
  const auto start = std::chrono::steady_clock::now();
  const QueryScene q = city_scene(o);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("city of 10,000 boxes: %zu polygons in %.3f s\n", q.scene.polygons.size(), seconds);
  CHECK(q.scene.polygons.size() == 50001);
  CHECK(seconds < 2.0);
}

TEST_CASE("query scenes: the terrain is a height field seen from above one side", "[query-scenes]") {
  TerrainOptions o;
  o.cells = 10;
  const QueryScene q = terrain_scene(o);
  REQUIRE(q.scene.polygons.size() == 200);
  CHECK(invalid(q) == "");
  CHECK(q.target == kEveryObject);
  CHECK(object_faces(q, q.target).size() == 200);
  Rat top = 0;
  for (const auto& p : q.scene.polygons) {
    CHECK(newell_normal(p).z > 0);  // faces up, listed counter-clockwise from +z
    for (const Point3& v : p.vertices) {
      top = std::max(top, v.z);
      CHECK(v.x >= 0);
    }
  }
  const Point3 n = normal(q.source);
  CHECK(n.x > 0);
  CHECK(n.y == 0);
  CHECK(n.z == 0);
  for (const Point3& v : q.source) {
    CHECK(v.z > top);
    CHECK(v.x < 0);
  }
}

TEST_CASE("query scenes: the query comments of a file read back to the same query", "[query-scenes][io]") {
  CityOptions c;
  c.boxes = 12;
  TerrainOptions t;
  t.cells = 3;
  for (const QueryScene& q : {aperture_scene(aperture("mesh-crack", 20, 4)), aperture_scene(aperture("touching-hidden", 3, 1)),
                              city_scene(c), terrain_scene(t)}) {
    CAPTURE(q.name);
    const std::string text = query_scene_off(q);
    const Scene s = parse_off(text, "q.off");
    const QueryScene r = query_scene_from_hints(s);
    CHECK(r.source == q.source);
    CHECK(r.object == q.object);
    CHECK(r.target == q.target);
    REQUIRE(r.scene.polygons.size() == q.scene.polygons.size());
    for (size_t k = 0; k < q.scene.polygons.size(); ++k) CHECK(r.scene.polygons[k].vertices == q.scene.polygons[k].vertices);
    // Written again, the hints are kept.
    const Scene again = parse_off(to_off(s), "again.off");
    CHECK(again.source_hint == s.source_hint);
    CHECK(again.target_hint == s.target_hint);
    CHECK(again.objects_hint == s.objects_hint);
  }
  CHECK(objects_hint({0, 0, 0, 1, 1, 1, 2, 3, 3}) == "3*2 1 2");
  CHECK(parse_objects_hint("3*2 1 2", 9) == std::vector<int>{0, 0, 0, 1, 1, 1, 2, 3, 3});
}

TEST_CASE("query scenes: a malformed query comment names its line", "[query-scenes][io]") {
  const std::string faces = "3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  auto error = [&](const std::string& comment) -> std::string {
    try {
      parse_off("OFF\n" + comment + "\n" + faces, "bad.off");
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(error("# psp-source: 0,0,0;1,1,1;2,2,2").find("bad.off:2: psp-source comment: the source polygon") == 0);
  CHECK(error("# psp-source: 0,0,0;1,0").find("bad.off:2: psp-source comment: source point 1") == 0);
  CHECK(error("# psp-source: 0,0,0;1,0,x;0,1,0").find("bad.off:2:") == 0);
  CHECK(error("# psp-target: face 1").find("bad.off:2: psp query comment: target face 1 out of range") == 0);
  CHECK(error("# psp-target: object 0").find("needs a '# psp-objects:' comment") != std::string::npos);
  CHECK(error("# psp-target: the red one").find("bad.off:2: psp-target comment:") == 0);
  CHECK(error("# psp-objects: 0").find("bad.off:2: psp query comment: an object of 0 faces") == 0);
  CHECK_THROWS_WITH(parse_objects_hint("1", 2), "the objects cover 1 of the 2 faces");
  CHECK(error("# psp-objects: 1*2").find("more faces than") != std::string::npos);
  CHECK(error("# psp-source: 0,0,0;1,0,0;0,1,0\n# psp-source: 0,0,0;1,0,0;0,1,0").find("bad.off:3: a second psp-source") == 0);
  CHECK(error("# psp-source: 0,0,1/2;1,0,1/2;0,1,1/2\n# psp-target: face 0\n# psp-objects: 1") == "");
  CHECK_THROWS_AS(query_scene_from_hints(parse_off("OFF\n" + faces, "none.off")), std::invalid_argument);
}

TEST_CASE("query scenes: bad options are clear errors", "[query-scenes]") {
  CHECK_THROWS_WITH(aperture_scene(aperture("door", 8, 1)), Catch::Contains("unknown aperture 'door'"));
  CHECK_THROWS_WITH(aperture_scene(aperture("slit", 0, 1)), Catch::Contains("k must be in 1..60"));
  CHECK_THROWS_WITH(aperture_scene(aperture("slit", 61, 1)), Catch::Contains("k must be in 1..60"));
  CityOptions c;
  c.box_faces = 7;
  CHECK_THROWS_WITH(city_scene(c), Catch::Contains("box faces must be"));
  c.box_faces = 5;
  c.boxes = 0;
  CHECK_THROWS_AS(city_scene(c), std::invalid_argument);
  TerrainOptions t;
  t.cells = 0;
  CHECK_THROWS_AS(terrain_scene(t), std::invalid_argument);
}

Scene mesh_scene_of(const std::string& text, const std::string& name) { return mesh_scene(parse_mesh(text, name)); }

TEST_CASE("query scenes: every mesh format reads the query comments, checked against the file's faces",
          "[query-scenes][io][mesh]") {
  const std::string hints = "psp-source: 0,0,-1;1,0,-1;0,1,-1\n";
  // OBJ: '#' comments, as in OFF; the target and objects name the faces.
  const std::string obj = "# " + hints + "# psp-target: object 1\n# psp-objects: 1 1\n"
                          "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\n";
  const Scene o = parse_obj(obj, "q.obj");
  CHECK(o.source_hint.value_or("") == "0,0,-1;1,0,-1;0,1,-1");
  CHECK(o.target_hint.value_or("") == "object 1");
  CHECK(o.objects_hint.value_or("") == "1 1");
  CHECK(query_scene_from_hints(o).target == 1);
  // PLY: "comment psp-...", ASCII and binary, with the window.
  const std::string head = "ply\nformat FORMAT 1.0\ncomment psp-window: 0,0,1,1,-2\ncomment " + hints +
                           "comment psp-target: face 0\nelement vertex 3\nproperty int x\nproperty int y\n"
                           "property int z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  auto with = [&](const std::string& format) {
    std::string h = head;
    h.replace(h.find("FORMAT"), 6, format);
    return h;
  };
  const Scene a = mesh_scene_of(with("ascii") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "q.ply");
  std::string bin = with("binary_little_endian");
  for (int v : {0, 0, 0, 1, 0, 0, 0, 1, 0}) bin += std::string(reinterpret_cast<const char*>(&v), 4);
  bin += '\3';
  for (int v : {0, 1, 2}) bin += std::string(reinterpret_cast<const char*>(&v), 4);
  const Scene b = mesh_scene_of(bin, "qb.ply");
  for (const Scene* s : {&a, &b}) {
    CHECK(s->window_hint.value_or("") == "0,0,1,1,-2");
    CHECK(s->source_hint.value_or("") == "0,0,-1;1,0,-1;0,1,-1");
    CHECK(s->target_hint.value_or("") == "face 0");
  }
  std::string bad = with("ascii") + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  bad.replace(bad.find("face 0"), 6, "face 1");
  CHECK_THROWS_WITH(mesh_scene_of(bad, "bad.ply"),
                    Catch::StartsWith("bad.ply:5: psp query comment: target face 1 out of range (1 faces)"));
  // From a stream, as '-' is read.
  std::istringstream in("OFF\n# " + hints + "# psp-target: every face\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const Scene st = read_scene(in, "stdin");
  CHECK(st.source_hint.value_or("") == "0,0,-1;1,0,-1;0,1,-1");
  CHECK(st.target_hint.value_or("") == "every face");

  // Face numbers are the file's: once --triangulate or --skip-degenerate
  // made other polygons of the faces, a comment naming faces is an error.
  const std::string l_shape = "6 2 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n"
                              "6 0 1 2 3 4 5\n3 0 1 2\n";
  MeshOptions tri;
  tri.triangulate = true;
  const std::string every = "OFF\n# " + hints + "# psp-target: every object\n" + l_shape;
  CHECK(mesh_scene(parse_mesh(every, "t.off"), tri).polygons.size() == 5);  // names no face: kept
  CHECK(mesh_scene(parse_mesh(every, "t.off"), tri).target_hint.value_or("") == "every object");
  CHECK_THROWS_WITH(mesh_scene(parse_mesh("OFF\n# psp-target: face 1\n" + l_shape, "t.off"), tri),
                    "t.off:2: psp query comment: the target names the file's 2 faces, but triangulating made 5 "
                    "polygons of them");
  CHECK_THROWS_WITH(mesh_scene(parse_mesh("OFF\n# psp-target: object 0\n# psp-objects: 2\n" + l_shape, "t.off"), tri),
                    Catch::StartsWith("t.off:3: psp query comment: the objects name the file's 2 faces"));
  MeshOptions skip;
  skip.skip_degenerate = true;
  const std::string with_degenerate = "OFF\n# psp-target: face 0\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n"
                                      "3 0 1 2\n3 0 1 3\n";
  CHECK_THROWS_WITH(mesh_scene(parse_mesh(with_degenerate, "d.off"), skip),
                    Catch::Contains("but skipping degenerate faces made 1 polygon of them"));
}
