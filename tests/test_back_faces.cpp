// Back faces of closed meshes (exact/query/back_faces.hpp): which faces
// drop, and that dropping them changes no answer.
#include "exact/core/query_scenes.hpp"
#include "exact/core/source.hpp"
#include "exact/query/back_faces.hpp"
#include "exact/query/scene_geometry.hpp"
#include "exact/query/visible.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>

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

namespace {

// The scene with every polygon's points copied out (no shared table).
Scene owned_copy(const Scene& s) {
  Scene out;
  for (const Polygon& p : s.polygons) {
    Polygon q;
    q.vertices = p.vertices.to_vector();
    out.polygons.push_back(q);
  }
  return out;
}

// Closed components as the polygons see them: per polygon its component's
// sign and exact box (or nothing), whatever the components' numbering.
std::vector<std::string> closed_view(const Scene& s) {
  const SceneGeometry g(s);
  const ClosedMeshes& c = g.closed_meshes();
  std::vector<std::string> out;
  for (const int k : c.component) {
    if (k < 0) {
      out.emplace_back("-");
      continue;
    }
    const auto& m = c.components[static_cast<size_t>(k)];
    std::ostringstream os;
    os << m.sign << " " << m.lo.x << "," << m.lo.y << "," << m.lo.z << " " << m.hi.x << "," << m.hi.y << "," << m.hi.z;
    out.push_back(os.str());
  }
  return out;
}

}  // namespace

TEST_CASE("back faces: closed meshes go by exact coordinates, not by table index", "[visible][back-faces]") {
  // A mesh's shared table that repeats coordinates under other indices
  // (an OFF written face by face): the cube is closed all the same, as when
  // every face has its own points (proofs-notes/back-faces.md: vertices are
  // identified by exact coordinates). Coordinates in thirds: no double holds them.
  Scene loose;
  add_cube(loose, Rat(1, 3), 0, Rat(-2, 3), Rat(4, 3));
  add_cube(loose, 5, 5, 5, 1, false);                         // inward: sign -1
  add_cube(loose, 9, 0, 0, 1);                                // then opened below
  loose.polygons.erase(loose.polygons.begin() + 16);
  // Every face's corners in one table, once per face corner; then a
  // second table holding the first cube's points once each, indexed.
  auto table = std::make_shared<PolygonVertices::Table>();
  Scene shared;
  for (size_t k = 0; k < loose.polygons.size(); ++k) {
    std::vector<std::uint32_t> index;
    for (const Point3& p : loose.polygons[k].vertices) {
      index.push_back(static_cast<std::uint32_t>(table->size()));
      table->push_back(p);
    }
    Polygon q;
    q.vertices = PolygonVertices(table, index);
    shared.polygons.push_back(q);
  }
  const std::vector<std::string> want = closed_view(loose);
  CHECK(closed_view(shared) == want);
  CHECK(closed_view(owned_copy(shared)) == want);
  REQUIRE(want.size() == 17);
  CHECK(want[0] == "1 1/3,0,-2/3 5/3,4/3,2/3");
  CHECK(want[6] == "-1 5,5,5 6,6,6");
  CHECK(want[12] == "-");  // the opened cube
  // Mixed: the first cube's faces from a table of its eight corners, the
  // rest with their own points: still one closed cube.
  Scene mixed = loose;
  auto corners = std::make_shared<PolygonVertices::Table>();
  for (size_t k = 0; k < 6; ++k) {
    std::vector<std::uint32_t> index;
    for (const Point3& p : loose.polygons[k].vertices) {
      const auto at = std::find(corners->begin(), corners->end(), p);
      index.push_back(static_cast<std::uint32_t>(at - corners->begin()));
      if (at == corners->end()) corners->push_back(p);
    }
    mixed.polygons[k].vertices = PolygonVertices(corners, index);
  }
  CHECK(corners->size() == 8);
  CHECK(closed_view(mixed) == want);
}

TEST_CASE("back faces: a closed surface of no volume is not a closed mesh", "[visible][back-faces]") {
  // A triangle and its reverse: every edge used twice, once each way, but
  // the signed volume is exactly 0 (the intervals cannot tell, thirds).
  Scene s;
  Polygon t;
  t.vertices = {{Rat(1, 3), 0, Rat(1, 7)}, {2, Rat(1, 3), 1}, {0, 2, Rat(5, 3)}};
  s.polygons.push_back(t);
  std::reverse(t.vertices.begin(), t.vertices.end());
  s.polygons.push_back(t);
  add_cube(s, 4, 4, 4, Rat(1, 3));
  const std::vector<std::string> v = closed_view(s);
  CHECK(v[0] == "-");
  CHECK(v[1] == "-");
  CHECK(v[2] == "1 4,4,4 13/3,13/3,13/3");
  const SceneGeometry g(s);
  CHECK(g.closed_meshes().connected == 2);
}
