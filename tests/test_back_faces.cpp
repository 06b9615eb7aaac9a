// Back faces of closed meshes (exact/query/back_faces.hpp): which faces
// drop, and that dropping them changes no answer.
#include "exact/core/query_scenes.hpp"
#include "exact/core/source.hpp"
#include "exact/query/back_faces.hpp"
#include "exact/query/visible.hpp"

#include <catch2/catch.hpp>

using namespace psp;

namespace {

// The cube [x, x+s]^3 as six quads, counter-clockwise seen from outside
// (outward = true) or from inside.
void add_cube(Scene& scene, Rat x, Rat y, Rat z, Rat s, bool outward = true) {
  const Rat X[2] = {x, x + s}, Y[2] = {y, y + s}, Z[2] = {z, z + s};
  auto p = [&](int i, int j, int k) { return Point3{X[i], Y[j], Z[k]}; };
  std::vector<std::vector<Point3>> faces = {
      {p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0)}, {p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1)},
      {p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1)}, {p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0)},
      {p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0)}, {p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1)}};
  for (auto& f : faces) {
    if (!outward) std::reverse(f.begin(), f.end());
    Polygon poly;
    poly.vertices = f;
    scene.polygons.push_back(poly);
  }
}

}  // namespace

TEST_CASE("back faces: a closed cube drops the faces that look away from the source", "[visible][back-faces]") {
  const Source below = make_source({{0, 0, -5}, {1, 0, -5}, {1, 1, -5}, {0, 1, -5}});  // facing +z, under the cube
  for (const bool outward : {true, false}) {
    Scene s;
    add_cube(s, 0, 0, 0, 1, outward);
    BackFaceStats st;
    const auto drop = droppable_back_faces(s, below, &st);
    CHECK(st.components == 1);
    CHECK(st.closed == 1);
    // Seen from below: the bottom (-z) face looks at the source; the top
    // looks away, and so do the sides, whose planes hold the source's edges
    // (weakly behind is behind: lines from the source cross them only
    // after entering the cube).
    CHECK_FALSE(drop[4]);  // -z
    CHECK(drop[5]);        // +z
    CHECK(drop[0]);        // -x: the source lies in x >= 0, behind (weakly)
    CHECK(drop[1]);
  }
  // An open box (no top) drops nothing; nor does a source inside the box's bounding box.
  Scene open;
  add_cube(open, 0, 0, 0, 1);
  open.polygons.pop_back();
  BackFaceStats st;
  const auto none = droppable_back_faces(open, below, &st);
  CHECK(st.closed == 0);
  CHECK(std::count(none.begin(), none.end(), true) == 0);
  Scene cube;
  add_cube(cube, 0, 0, 0, 4);
  const Source inside = make_source({{1, 1, 1}, {2, 1, 1}, {2, 2, 1}, {1, 2, 1}});
  const auto in = droppable_back_faces(cube, inside);
  CHECK(std::count(in.begin(), in.end(), true) == 0);
}

TEST_CASE("back faces: dropping them changes no answer", "[visible][back-faces]") {
  // Cubes in a row between a source and targets, and closed-box cities.
  long dropped = 0, checked = 0;
  Scene s;
  for (int i = 0; i < 4; ++i) add_cube(s, 3 * i, (i % 2) * 2, 4 + i, 2);
  Polygon far;
  far.vertices = {{-2, -2, 20}, {14, -2, 20}, {14, 6, 20}, {-2, 6, 20}};
  s.polygons.push_back(far);
  for (const auto& src : std::vector<std::vector<Point3>>{
           {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}},
           {{4, 1, -1}, {9, 1, -1}, {6, 4, -1}},
           {{-6, 0, 0}, {-6, 0, 8}, {-6, 4, 8}, {-6, 4, 0}}}) {  // facing -x: away from the cubes
    const Source source = make_source(src);
    VisibleOptions all;
    all.back_faces = false;
    for (int f = 0; f < static_cast<int>(s.polygons.size()); ++f) {
      CAPTURE(f);
      const VisibleAnswer a = visible_from(s, source, {f});
      CHECK(a.visible == visible_from(s, source, {f}, all).visible);
      dropped += a.stats.back_faces;
      ++checked;
    }
  }
  for (const int faces : {6, 12}) {
    CityOptions o;
    o.boxes = 12;
    o.box_faces = faces;
    const QueryScene q = city_scene(o);
    const Source source = make_source(q.source);
    VisibleOptions all;
    all.back_faces = false;
    for (int k = 0; k < object_count(q); ++k) {
      const auto target = object_faces(q, k);
      const VisibleAnswer a = visible_from(q.scene, source, target);
      CHECK(a.visible == visible_from(q.scene, source, target, all).visible);
      dropped += a.stats.back_faces;
      ++checked;
    }
  }
  CHECK(checked > 40);
  CHECK(dropped > 20);
}
