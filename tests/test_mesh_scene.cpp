// From a mesh file to a scene (issue 12): objects (faces, groups,
// components, ranges), triangulation of non-convex and non-planar faces,
// degenerate faces skipped, and the distinct edges of a mesh.
#include "exact/core/face_check.hpp"
#include "exact/core/mesh_edges.hpp"
#include "exact/core/mesh_scene.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/core/triangulate.hpp"
#include "mesh_files.hpp"

#include <catch2/catch.hpp>

#include <cstdio>
#include <map>
#include <set>

using namespace psp;
using namespace psp::test;

namespace {

MeshOptions objects(const std::string& by) {
  MeshOptions o;
  o.objects = parse_objects_option(by);
  return o;
}

std::vector<std::string> names_of_polygons(const Scene& s) {
  std::vector<std::string> out;
  for (std::size_t k = 0; k < s.polygons.size(); ++k) out.push_back(object_name(s, object_of(s, k)));
  return out;
}

// Two separate triangles, a quad sharing a vertex index with the second,
// and a triangle that touches the first only through equal coordinates
// (its own copy of a vertex).
const char* kParts =
    "OFF\n10 4 0\n"
    "0 0 0\n1 0 0\n0 1 0\n"           // 0-2: triangle A
    "5 0 0\n6 0 0\n5 1 0\n6 1 0\n"    // 3-6: triangle B and the quad on it
    "1 0 0\n2 0 0\n1 0 1\n"           // 7-9: triangle C, its vertex 7 a copy of vertex 1
    "3 0 1 2\n3 3 4 5\n4 4 6 5 3\n3 7 8 9\n";

// The sum of twice the area vectors of the triangles of a face.
Area3 sum_of(const std::vector<Polygon>& ps) {
  Area3 sum{0, 0, 0};
  for (const Polygon& p : ps) {
    const Area3 a = twice_area(p.vertices[0], p.vertices[1], p.vertices[2]);
    sum.x += a.x;
    sum.y += a.y;
    sum.z += a.z;
  }
  return sum;
}

// The face as a polygon of its own, in the plane z = 0 or in a tilted
// plane with fractional coordinates.
Polygon face_of(const std::vector<std::pair<long, long>>& face2, bool tilted) {
  Polygon face;
  for (const auto& [x, y] : face2) {
    const Rat px = x, py = y;
    face.vertices.push_back(tilted ? Point3{px + py / 3, py * Rat(2, 7), px / 2 - py} : Point3{px, py, 0});
  }
  return face;
}

// Triangulates one face given as 2-D points, as a one-face OFF file.
Scene triangulated(const std::vector<std::pair<long, long>>& face2, bool tilted) {
  std::string off = "OFF\n" + std::to_string(face2.size()) + " 1 0\n";
  const Polygon face = face_of(face2, tilted);
  for (const Point3& v : static_cast<const PolygonVertices&>(face.vertices))
    off += to_string(v.x) + " " + to_string(v.y) + " " + to_string(v.z) + "\n";
  off += std::to_string(face2.size());
  for (std::size_t i = 0; i < face2.size(); ++i) off += " " + std::to_string(i);
  MeshOptions o;
  o.triangulate = true;
  return mesh_scene(parse_mesh(off + "\n", "t.off"), o);
}

// Each triangle is a valid convex polygon with the face's orientation and
// only the face's vertices as corners, and their areas add up to the
// face's exactly (twice the area vectors sum to its Newell normal).
void covers_exactly(const Scene& s, const std::vector<std::pair<long, long>>& face2, bool tilted,
                    std::size_t triangles) {
  REQUIRE(s.polygons.size() == triangles);
  const Polygon face = face_of(face2, tilted);
  const Normal3 n = newell_normal(face);
  const Area3 sum = sum_of(s.polygons);
  CHECK(sum.x == n.x);
  CHECK(sum.y == n.y);
  CHECK(sum.z == n.z);
  for (const Polygon& p : s.polygons) {
    CHECK_FALSE(polygon_defect(p));
    const Area3 a = twice_area(p.vertices[0], p.vertices[1], p.vertices[2]);
    CHECK(a.x * n.x + a.y * n.y + a.z * n.z > 0);
    for (const Point3& c : static_cast<const PolygonVertices&>(p.vertices))
      CHECK(std::find(face.vertices.cbegin(), face.vertices.cend(), c) != face.vertices.cend());
  }
}

}  // namespace

TEST_CASE("mesh objects: faces, components (by index and by equal coordinates), ranges", "[exact][mesh]") {
  const std::string path = temp_file(kParts, ".off");
  const Scene faces = read_scene(path);
  std::remove(path.c_str());
  CHECK(faces.object_of_polygon.empty());  // the default: each polygon its own object
  CHECK(object_count(faces) == 4);
  CHECK(object_name(faces, 2) == "face 2");
  const Scene c = mesh_scene(parse_mesh(kParts, "p.off"), objects("components"));
  CHECK(c.object_of_polygon == std::vector<int>{0, 1, 1, 0});
  CHECK(c.object_names == std::vector<std::string>{"component 0", "component 1"});
  const Scene r = mesh_scene(parse_mesh(kParts, "p.off"), objects("ranges:2-3,0"));
  CHECK(names_of_polygons(r) == std::vector<std::string>{"0", "rest", "2-3", "2-3"});
  CHECK(r.object_names == std::vector<std::string>{"2-3", "0", "rest"});
  const Scene all = mesh_scene(parse_mesh(kParts, "p.off"), objects("ranges:0-3"));
  CHECK(all.object_names == std::vector<std::string>{"0-3"});  // no faces left for "rest"
  const Scene g = mesh_scene(parse_mesh(kParts, "p.off"), objects("groups"));
  CHECK(g.object_names == std::vector<std::string>{"all"});
  CHECK(g.object_of_polygon == std::vector<int>{0, 0, 0, 0});
  // Bad ranges: the option, or the file.
  for (const char* bad : {"ranges:", "ranges:1-0", "ranges:0-2,2-3", "ranges:a-b", "ranges:1,", "sets"}) {
    CAPTURE(bad);
    CHECK_THROWS_AS(parse_objects_option(bad), std::invalid_argument);
  }
  CHECK_THROWS_WITH(mesh_scene(parse_mesh(kParts, "p.off"), objects("ranges:2-4")),
                    Catch::Contains("goes past the last face of p.off (4 faces: 0-3)"));
}

TEST_CASE("mesh objects: OBJ groups become objects, in order of their first face", "[exact][mesh]") {
  const char* obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 5 0 0\nv 6 0 0\nv 5 1 0\n"
      "g wheel\nf 1 2 3\ng body\nf 4 5 6\ng wheel\nf 3 2 1\n";
  const Scene s = mesh_scene(parse_mesh(obj, "car.obj"), objects("groups"));
  CHECK(s.object_names == std::vector<std::string>{"wheel", "body"});
  CHECK(s.object_of_polygon == std::vector<int>{0, 1, 0});
  // Skipping a group's only face drops the group.
  const char* skip = "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\ng line\nf 1 2 3\ng tri\nf 1 2 4\n";
  MeshOptions o = objects("groups");
  o.skip_degenerate = true;
  const Scene t = mesh_scene(parse_mesh(skip, "s.obj"), o);
  CHECK(t.object_names == std::vector<std::string>{"tri"});
  CHECK(t.object_of_polygon == std::vector<int>{0});
}

TEST_CASE("mesh triangulation: an L-shaped hexagon, exact, covering it", "[exact][mesh][triangulate]") {
  const std::vector<std::pair<long, long>> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  for (bool tilted : {false, true}) {
    CAPTURE(tilted);
    covers_exactly(triangulated(l, tilted), l, tilted, 4);
    // Reversed (clockwise seen from +z): the triangles follow it.
    auto r = l;
    std::reverse(r.begin(), r.end());
    covers_exactly(triangulated(r, tilted), r, tilted, 4);
  }
  // Without --triangulate it is an error naming the line, as before.
  CHECK_THAT(input_error([&] {
               parse_off("OFF\n6 1 0\n0 0 0\n2 0 0\n2 1 0\n1 1 0\n1 2 0\n0 2 0\n6 0 1 2 3 4 5\n", "l.off");
             }),
             Catch::StartsWith("l.off:9: the face is not convex"));
}

TEST_CASE("mesh triangulation: non-convex faces with collinear vertices, spirals, combs", "[exact][mesh][triangulate]") {
  // A U with collinear vertices along its bottom, sides and inner edges.
  using Face2 = std::vector<std::pair<long, long>>;
  const Face2 u = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}, {2, 3},
                                                {2, 2}, {2, 1}, {1, 1}, {1, 2}, {1, 3}, {0, 3}, {0, 2}, {0, 1}};
  // An arrow whose reflex vertex is collinear with two convex ones.
  const Face2 arrow = {{0, 0}, {4, 2}, {0, 4}, {2, 2}};
  const Face2 dent = {{0, 0}, {2, 0}, {4, 0}, {4, 4}, {2, 2}, {0, 4}};
  // A comb: many reflex vertices.
  Face2 comb = {{0, 0}, {20, 0}};
  for (long k = 9; k >= 0; --k) comb.insert(comb.end(), {{2 * k + 2, 5}, {2 * k + 1, 1}});
  comb.push_back({0, 5});
  for (bool tilted : {false, true})
    for (const Face2* f : std::initializer_list<const Face2*>{&u, &arrow, &dent, &comb}) {
      CAPTURE(tilted, f->size());
      covers_exactly(triangulated(*f, tilted), *f, tilted, f->size() - 2);
    }
}

TEST_CASE("mesh triangulation: non-planar faces by fans, and what cannot be triangulated", "[exact][mesh][triangulate]") {
  MeshOptions o;
  o.triangulate = true;
  MeshReport report;
  const Scene s = mesh_scene(parse_mesh("OFF\n5 1 0\n0 0 0\n2 0 0\n2 2 1\n1 3 0\n0 2 0\n5 0 1 2 3 4\n", "np.off"), o, &report);
  REQUIRE(s.polygons.size() == 3);
  CHECK(report.fanned == 1);
  CHECK(report.triangles == 3);
  CHECK(s.object_names == std::vector<std::string>{"face 0"});  // one face, one object
  CHECK(s.object_of_polygon == std::vector<int>{0, 0, 0});
  for (std::size_t k = 0; k < 3; ++k) {
    CHECK(s.polygons[k].vertices[0] == Point3{0, 0, 0});
    CHECK(s.polygons[k].source_line == 8);
  }
  CHECK(describe(report) == "triangulated 1 non-planar face (fan) into 3 triangles");
  struct Case {
    const char* off;
    const char* says;
  };
  for (const Case& c : std::vector<Case>{
           // A fan triangle through three collinear vertices.
           {"OFF\n5 1 0\n0 0 0\n1 0 0\n2 0 0\n2 2 1\n0 2 0\n5 0 1 2 3 4\n", "the fan triangle of vertices 0, 1, 2 is degenerate"},
           // A planar bow tie and a pentagram cross themselves.
           {"OFF\n4 1 0\n0 0 0\n2 2 0\n2 0 0\n0 2 0\n4 0 1 2 3\n", "not a simple polygon (zero signed area"},
           {"OFF\n5 1 0\n0 5 0\n-3 -4 0\n5 2 0\n-5 2 0\n3 -4 0\n5 0 1 2 3 4\n", "not a simple polygon: edges"},
           // A spike doubles back; a square listed twice touches itself.
           {"OFF\n5 1 0\n0 0 0\n3 0 0\n2 0 0\n2 2 0\n0 2 0\n5 0 1 2 3 4\n", "not a simple polygon: it doubles back at vertex 1"},
           {"OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n8 0 1 2 3 0 1 2 3\n", "not a simple polygon: vertices 0 and 4 coincide"},
       }) {
    CAPTURE(c.off);
    CHECK_THAT(input_error([&] { mesh_scene(parse_mesh(c.off, "bad.off"), o); }),
               Catch::StartsWith("bad.off:") && Catch::Contains("it cannot be triangulated") && Catch::Contains(c.says));
  }
  // Zero-length edges are errors either way (no line to insert).
  CHECK_THAT(input_error([&] { mesh_scene(parse_mesh("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n5 0 1 1 2 3\n", "z.off"), o); }),
             Catch::StartsWith("z.off:7: ") && Catch::Contains("zero-length edge"));
}

TEST_CASE("mesh input: degenerate faces are errors, or skipped and counted when asked", "[exact][mesh]") {
  const char* off =
      "OFF\n5 5 0\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n"
      "3 0 1 3\n3 0 1 2\n3 0 0 3\n4 0 1 2 1\n3 1 4 3\n";
  CHECK_THAT(input_error([&] { parse_off(off, "d.off"); }), Catch::StartsWith("d.off:9: the face is degenerate: its vertices are collinear"));
  MeshOptions o;
  o.skip_degenerate = true;
  MeshReport report;
  const Scene s = mesh_scene(parse_mesh(off, "d.off"), o, &report);
  CHECK(s.polygons.size() == 2);
  CHECK(report.skipped_degenerate == 3);
  CHECK(report.skipped_places == std::vector<std::string>{"d.off:9", "d.off:10", "d.off:11"});
  CHECK(describe(report) == "skipped 3 degenerate faces (d.off:9, d.off:10, d.off:11)");
  // Objects keep the file's face numbers.
  CHECK(s.object_names == std::vector<std::string>{"face 0", "face 4"});
  CHECK(check_face(s.polygons[1].vertices).problem == FaceProblem::None);
}

TEST_CASE("mesh edges: a closed tetrahedron has 6 edges, each used twice, once each way", "[exact][mesh][edges]") {
  const Scene s = parse_off("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 2 0 3\n", "tet.off");
  const MeshEdges e = mesh_edges(s);
  CHECK(e.edges.size() == 6);
  CHECK(e.lines == 6);
  CHECK(e.vertices == 4);
  CHECK(e.boundary() == 0);
  CHECK(e.non_manifold() == 0);
  std::set<std::pair<int, int>> seen;
  for (const MeshEdge& m : e.edges) {
    REQUIRE(m.uses == 2);
    const EdgeUse* u = e.begin_uses(m);
    CHECK(u[0].polygon == m.polygon);
    CHECK(u[0].edge == m.edge);
    CHECK(u[0].direction == 1);
    CHECK(u[1].direction == -1);  // consistently oriented: the other face runs it backwards
    CHECK(u[0].polygon < u[1].polygon);
    for (const EdgeUse* x = e.begin_uses(m); x != e.end_uses(m); ++x) CHECK(seen.insert({x->polygon, x->edge}).second);
    // The endpoints are the first use's edge.
    const auto& v = s.polygons[m.polygon].vertices;
    CHECK(edge_from(s, m) == v[m.edge]);
  }
  CHECK(seen.size() == 12);  // every polygon edge used exactly once
  // Order of first use: SPEC §3's order.
  CHECK(e.edges[0].polygon == 0);
  CHECK(e.edges[3].polygon == 1);
}

TEST_CASE("mesh edges: a cube of quads has 12 edges, shared or copied vertices alike", "[exact][mesh][edges]") {
  const char* cube =
      "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
  const Scene s = parse_off(cube, "cube.off");
  // to_off writes every polygon's own vertices: a soup with equal coordinates.
  const Scene soup = parse_off(to_off(s), "soup.off");
  for (const Scene* c : {&s, &soup}) {
    const MeshEdges e = mesh_edges(*c);
    CHECK(e.edges.size() == 12);
    CHECK(e.vertices == 8);
    CHECK(e.boundary() == 0);
    for (const MeshEdge& m : e.edges) CHECK(m.uses == 2);
  }
  const Scene comp = mesh_scene(parse_mesh(to_off(s), "soup.off"), objects("components"));
  CHECK(comp.object_names.size() == 1);
  // An open box (no top): 4 boundary edges; a fin on an edge: non-manifold.
  const Scene open = parse_off(
      "OFF\n9 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n2 0 2\n"
      "4 0 3 2 1\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n3 4 5 8\n",
      "open.off");
  const MeshEdges o = mesh_edges(open);
  CHECK(o.edges.size() == 14);
  CHECK(o.boundary() == 3 + 2);  // the top rim less the fin's edge, the fin's other two
  CHECK(o.non_manifold() == 0);
}

TEST_CASE("mesh edges: non-manifold edges, T-junctions on one line", "[exact][mesh][edges]") {
  // Three triangles on the edge (0,0,0)-(1,0,0).
  const Scene fan = parse_off("OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 -1 0\n3 0 1 2\n3 1 0 3\n3 0 1 4\n", "fan.off");
  const MeshEdges f = mesh_edges(fan);
  CHECK(f.edges.size() == 7);
  CHECK(f.non_manifold() == 1);
  CHECK(f.edges[0].uses == 3);
  const EdgeUse* u = f.begin_uses(f.edges[0]);
  CHECK((u[0].direction == 1 && u[1].direction == -1 && u[2].direction == 1));
  // A T-junction: the long edge (0,0)-(2,0) of one triangle, two short
  // ones (0,0)-(1,0), (1,0)-(2,0) of the others: three edges, one line.
  const Scene t = parse_off(
      "OFF\n5 3 0\n0 0 0\n2 0 0\n1 1 0\n1 0 0\n1 -1 0\n3 0 1 2\n3 3 0 4\n3 1 3 4\n", "t.off");
  const MeshEdges e = mesh_edges(t);
  CHECK(e.edges.size() == 8);
  CHECK(e.lines == 6);
  CHECK(e.edges[0].line == e.edges[3].line);  // (0,0)-(2,0) and (1,0)-(0,0)
}
