// From-region visibility (exact/query/visible.hpp, issue 12): the answer
// agrees with the full CGV visibility map (a face is VISIBLE iff some
// non-empty leaf of the CGV tree sees it), every witness is a segment from
// the window's interior to the face that exact ray shooting confirms, and
// apertures of any positive width are VISIBLE while cracks are HIDDEN.
#include "support.hpp"

#include "exact/core/random_scene.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tools/ray_shoot.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/visible.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <set>

using namespace psp;
using psp::test::quad;

namespace {

std::set<int> cgv_visible(const Scene& scene, const Window& w) {
  const std::vector<int> v = test::cgv_visible_faces(scene, w);
  return {v.begin(), v.end()};
}

void check_witness(const Scene& scene, const Window& w, int face, const VisibleAnswer& a) {
  REQUIRE(a.witness);
  const auto& [p, q] = *a.witness;
  CHECK(p.z == w.z);
  CHECK((w.x0 < p.x && p.x < w.x1 && w.y0 < p.y && p.y < w.y1));
  // Exact ray shooting from p towards q: the first closed polygon is the
  // face, at q (t = 1), touching nothing else there.
  const RayHit hit = first_closed_hit(scene, p, Point3{q.x - p.x, q.y - p.y, q.z - p.z});
  CHECK(hit.polygon == face);
  CHECK(hit.t == 1);
  CHECK_FALSE(hit.tie);
}

}  // namespace

TEST_CASE("visible: agrees with the CGV visibility map on random scenes, with checked witnesses",
          "[visible][oracle]") {
  long visible = 0, hidden = 0;
  // SPEC's window sees nearly everything; a small window in the middle
  // hides faces behind others.
  // A square occluder between a small window and the triangles hides some
  // of them wholly, some partly (its umbra narrows with height).
  for (const char* window : {"0,0,64,64,-16", "28,28,36,36,-16"})
  for (int n = 2; n <= 6; ++n)
    for (std::uint64_t seed = 1; seed <= 6; ++seed) {
      Scene s = random_scene(n, seed, 64);
      const Window w = parse_window(window);
      if (w.x0 != 0) s.polygons.push_back(quad(26, 26, 38, 38, -12));
      const std::set<int> expected = cgv_visible(s, w);
      for (int f = 0; f < static_cast<int>(s.polygons.size()); ++f) {
        INFO("window " << window << " n " << n << " seed " << seed << " face " << f);
        const VisibleAnswer a = visible_from_window(s, w, {f});
        CHECK(a.visible == (expected.count(f) > 0));
        if (a.visible) {
          check_witness(s, w, f, a);
          ++visible;
        } else {
          CHECK_FALSE(a.witness);
          ++hidden;
        }
        // The skips are off-switches that change no answer: counting every
        // cell (no early exit), and no emptiness test on splits.
        VisibleOptions all;
        all.early_exit = false;
        CHECK(visible_from_window(s, w, {f}, all).visible == a.visible);
        VisibleOptions lazy;
        lazy.emptiness_on_split = false;
        CHECK(visible_from_window(s, w, {f}, lazy).visible == a.visible);
        VisibleOptions uncut;
        uncut.shaft_culling = false;
        CHECK(visible_from_window(s, w, {f}, uncut).visible == a.visible);
      }
    }
  // Both answers occur (else the comparison proves little).
  CHECK(visible > 10);
  CHECK(hidden > 3);
}

TEST_CASE("visible: a slit of any positive width shows the target, a crack does not", "[visible][degenerate]") {
  const Window w = parse_window("0,0,10,10,0");
  for (int k : {0, 1, 10, 30, 60, -1}) {  // gap 2^-k; -1: no gap (the walls share an edge)
    const Rat gap = k < 0 ? Rat(0) : Rat(1) / Rat(Int(1) << static_cast<unsigned>(k));
    Scene s;
    s.polygons = {quad(-100, -100, 5, 100, 5), quad(5 + gap, -100, 100, 100, 5), quad(1, 1, 9, 9, 10)};
    INFO("k " << k);
    const VisibleAnswer a = visible_from_window(s, w, {2});
    CHECK(a.visible == (k >= 0));
    if (a.visible) check_witness(s, w, 2, a);
    // The walls, seen from the window, are visible either way.
    CHECK(visible_from_window(s, w, {0}).visible);
    CHECK(visible_from_window(s, w, {1}).visible);
  }
}

// Walls at depths 5 and 5 + e: overlapping by e in x they hide the target;
// with edges that meet in the vertical projection they do NOT -- a line
// slanting towards -x passes right of the first edge and left of the second
// (a gap of width e/|slope| seen from the window, which is a region).
TEST_CASE("visible: walls at nearly equal depths: an overlap hides, edges meeting in projection do not",
          "[visible][degenerate]") {
  const Window w = parse_window("0,0,10,10,0");
  for (int k : {1, 20, 50}) {
    const Rat e = Rat(1) / Rat(Int(1) << static_cast<unsigned>(k));
    Scene s;
    // The left wall ends at x = 5, the right one starts at x = 5 (edges meeting
    // in projection) or at 5 - e (overlapping), one depth e higher.
    s.polygons = {quad(-100, -100, 5, 100, 5), quad(5 - e, -100, 100, 100, 5 + e), quad(1, 1, 9, 9, 10)};
    INFO("overlap, k " << k);
    CHECK_FALSE(visible_from_window(s, w, {2}).visible);
    s.polygons[1] = quad(5, -100, 100, 100, 5 + e);
    INFO("edges meet in projection, k " << k);
    const VisibleAnswer meet = visible_from_window(s, w, {2});
    CHECK(meet.visible);
    if (meet.visible) check_witness(s, w, 2, meet);
    s.polygons[1] = quad(5 + e, -100, 100, 100, 5 + e);
    INFO("gap e, k " << k);
    CHECK(visible_from_window(s, w, {2}).visible);
  }
}

TEST_CASE("visible: an object is visible when one of its faces is", "[visible]") {
  const Window w = parse_window("0,0,10,10,0");
  Scene s;
  s.polygons = {quad(-100, -100, 100, 100, 5), quad(1, 1, 9, 9, 10), quad(20, 20, 30, 30, 3)};
  CHECK_FALSE(visible_from_window(s, w, {1}).visible);  // behind the big wall
  CHECK(visible_from_window(s, w, {2}).visible);        // below the wall, beside the window
  const VisibleAnswer a = visible_from_window(s, w, {1, 2});
  CHECK(a.visible);
  CHECK(a.witness_face == 2);
  CHECK_THROWS_AS(visible_from_window(s, w, {}), std::invalid_argument);
  CHECK_THROWS_AS(visible_from_window(s, w, {3}), std::invalid_argument);
}

TEST_CASE("visible: a deadline or a cancel flag stops the search with VisibleStopped, not an answer",
          "[visible][limits]") {
  const Window w = parse_window("0,0,10,10,0");
  Scene s;
  s.polygons = {quad(-100, -100, 5, 100, 5), quad(5, -100, 100, 100, 5), quad(1, 1, 9, 9, 10)};
  VisibleOptions o;
  CHECK_FALSE(visible_from_window(s, w, {2}, o).visible);  // the crack: HIDDEN after a search of several cells
  o.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  CHECK_THROWS_AS(visible_from_window(s, w, {2}, o), VisibleStopped);
  o.deadline = std::chrono::steady_clock::now() + std::chrono::hours(1);  // a far deadline changes nothing
  const VisibleAnswer far = visible_from_window(s, w, {2}, o);
  CHECK_FALSE(far.visible);
  std::atomic<bool> cancel{true};
  o.cancel = &cancel;
  CHECK_THROWS_AS(visible_from_window(s, w, {2}, o), VisibleStopped);
  cancel = false;
  const VisibleAnswer again = visible_from_window(s, w, {2}, o);
  CHECK(again.stats.cells == far.stats.cells);
  // A PVS stops with its first stopped query.
  TerrainOptions t;
  t.cells = 3;
  const QueryScene q = terrain_scene(t);
  PvsOptions po;
  po.jobs = 2;
  po.visible.deadline = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  CHECK_THROWS_AS(pvs(q.scene, make_source(q.source), scene_objects(q.scene), po), VisibleStopped);
}
