// The potentially visible set (exact/query/pvs.hpp, issue 12): a terrain's
// PVS agrees with the full CGV visibility map of the same scene turned so
// that its source is SPEC §2's window; shards partition the objects;
// threads change no answer; a view cell sees out only through a hole.
#include "support.hpp"

#include "exact/core/query_scenes.hpp"
#include "exact/core/source.hpp"
#include "exact/query/pvs.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tools/ray_shoot.hpp"

#include <catch2/catch.hpp>

#include <set>

using namespace psp;

namespace {

Polygon poly(const std::vector<Point3>& v) { return test::polygon_of(v); }

// (x, y, z) -> (y, z, x): a rotation taking +x to +z.
Point3 turned(const Point3& p) { return {p.y, p.z, p.x}; }

std::set<int> cgv_visible(const Scene& scene, const Window& w) {
  const std::vector<int> v = test::cgv_visible_faces(scene, w);
  return {v.begin(), v.end()};
}

std::vector<bool> answers(const PvsResult& r) {
  std::vector<bool> out;
  for (const auto& e : r.entries) out.push_back(e.answer.visible);
  return out;
}

// Walls around the box [0,4]^3 facing in, one of them (z = 4) with a square
// hole over [1,3]^2 made of four quads; outside, one square above the hole
// and one beside the box.
using test::walled_box;

}  // namespace

TEST_CASE("pvs: a terrain's PVS is the CGV visibility map's, turned into the window's frame", "[pvs][oracle]") {
  long visible = 0, hidden = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    TerrainOptions o;
    o.cells = 2;
    o.seed = seed;
    const QueryScene q = terrain_scene(o);
    const PvsResult r = pvs(q.scene, make_source(q.source), scene_objects(q.scene));
    REQUIRE(r.entries.size() == q.scene.polygons.size());
    // The same scene turned: the source faces +z and every polygon is above it.
    Scene t;
    for (const auto& p : q.scene.polygons) {
      std::vector<Point3> v;
      for (const auto& x : p.vertices) v.push_back(turned(x));
      t.polygons.push_back(poly(v));
    }
    std::vector<Point3> src;
    for (const auto& x : q.source) src.push_back(turned(x));
    REQUIRE(make_source(src).normal.z > 0);
    Window w{src[0].x, src[0].y, src[0].x, src[0].y, src[0].z};
    for (const auto& x : src) {
      w.x0 = std::min(w.x0, x.x), w.x1 = std::max(w.x1, x.x);
      w.y0 = std::min(w.y0, x.y), w.y1 = std::max(w.y1, x.y);
    }
    const std::set<int> seen = cgv_visible(t, w);
    for (const auto& e : r.entries) {
      CAPTURE(seed, e.object);
      CHECK(e.answer.visible == (seen.count(e.object) > 0));
      if (e.answer.visible) {
        REQUIRE(e.answer.witness);
        const auto& [p, qq] = *e.answer.witness;
        const RayHit hit = first_closed_hit(q.scene, p, Point3{qq.x - p.x, qq.y - p.y, qq.z - p.z});
        CHECK(hit.polygon == e.object);
        CHECK_FALSE(hit.tie);
      }
      (e.answer.visible ? visible : hidden) += 1;
    }
    CHECK(r.visible + r.hidden == static_cast<long>(r.entries.size()));
  }
  CHECK(visible > 5);
  CHECK(hidden > 2);
}

TEST_CASE("pvs: shards partition the objects and threads change no answer", "[pvs]") {
  TerrainOptions o;
  o.cells = 5;
  const QueryScene q = terrain_scene(o);
  const Source s = make_source(q.source);
  const auto objects = scene_objects(q.scene);
  const PvsResult all = pvs(q.scene, s, objects);
  REQUIRE(all.entries.size() == 50);
  PvsOptions two;
  two.jobs = 2;
  CHECK(answers(pvs(q.scene, s, objects, two)) == answers(all));
  std::vector<int> seen(50, 0);
  for (int shard = 0; shard < 3; ++shard) {
    PvsOptions part;
    part.shard = shard;
    part.shards = 3;
    for (const auto& e : pvs(q.scene, s, objects, part).entries) {
      CHECK(e.object % 3 == shard);
      CHECK(e.answer.visible == all.entries[static_cast<size_t>(e.object)].answer.visible);
      ++seen[static_cast<size_t>(e.object)];
    }
  }
  CHECK(seen == std::vector<int>(50, 1));
  PvsOptions bad;
  bad.shard = 3;
  bad.shards = 3;
  CHECK_THROWS_AS(pvs(q.scene, s, objects, bad), std::invalid_argument);
  size_t calls = 0, last = 0;
  pvs(q.scene, s, objects, {}, [&](size_t done, size_t total) {
    ++calls;
    CHECK(done > last);
    last = done;
    CHECK(total == 50);
  });
  CHECK(calls == 50);
}

TEST_CASE("pvs: a view cell sees out only through the hole in its walls", "[pvs]") {
  const Scene s = walled_box();
  const ViewCell cell{{1, 1, 1}, {3, 3, 3}};
  const PvsResult r = pvs(s, cell, scene_objects(s));
  REQUIRE(r.entries.size() == s.polygons.size());
  for (const auto& e : r.entries) {
    CAPTURE(e.object);
    // Every wall is seen from inside; the square above the hole through it;
    // the square beside the box never.
    CHECK(e.answer.visible == (e.object != 10));
    if (e.answer.visible) {
      CHECK(e.source_face >= 0);
      CHECK(e.answer.witness);
    } else {
      CHECK(e.source_face == -1);
    }
  }
  // The square above the hole is seen through the cell's +z face.
  CHECK(r.entries[9].source_face == 5);
  // Closing the hole hides it.
  Scene closed = s;
  closed.polygons.push_back(poly({{1, 1, 4}, {3, 1, 4}, {3, 3, 4}, {1, 3, 4}}));
  const PvsResult c = pvs(closed, cell, scene_objects(closed));
  CHECK_FALSE(c.entries[9].answer.visible);
  CHECK(c.entries[11].answer.visible);
}
