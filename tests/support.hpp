// Helpers shared by the tests: test data, exact 3-D oracles, random lines.
#pragma once

#include "exact/polyhedra/gram.hpp"
#include "exact/core/random_scene.hpp"
#include "exact/core/scene.hpp"
#include "exact/tree/tree.hpp"
#include "exact/core/source.hpp"
#include "exact/core/window.hpp"

#include <optional>
#include <string>
#include <vector>

namespace psp::test {

std::string data_path(const std::string& name);  // tests/data/<name>
Scene scene_from_text(const std::string& off_text, const std::string& name = "inline.off");

// A test vector of ../shared/vectors (copied into tests/data/vectors).
struct Vector {
  std::string name;
  Scene scene;
  Window window;
  long leaves, transparent_leaves, nodes;
  int height;
  long c_leaves, c_nodes, g_leaves, g_nodes, cg_leaves, cg_nodes;
};
std::vector<Vector> load_vectors();

// A random rational directed line crossing the window's interior towards +z:
// p in the open window, q = p + (a, b, c) with c > 0.
struct TestLine {
  Point3 p, q;
};
TestLine random_window_line(SplitMix64& rng, const Window& w);

// Exact 3-D answer from CGAL's exact kernel: does the line pq meet the
// (convex, planar) polygon? Defined in cgal_oracle.cpp.
bool cgal_line_meets_polygon(const Point3& p, const Point3& q, const Polygon& polygon);
// CGAL's exact do_intersect of two closed triangles (the oracle of ours).
bool cgal_triangles_touch(const Polygon& a, const Polygon& b);

// Exact 3-D ray shooting with CGAL: the polygons the line pq meets, by
// increasing index, with the parameter t of the intersection p + t (q - p).
struct Hit {
  int polygon;
  Rat t;
};
std::vector<Hit> cgal_hits(const Point3& p, const Point3& q, const Scene& scene);

// Locates the line in the tree by the signs of its sides with the splits.
// Returns nullopt when the line lies on a split hyperplane (a boundary).
std::optional<int> locate_leaf(const PspTree& tree, const Vec6<Int>& line);

// The exact build's filtered Gram of the generators, with the enclosures and
// bit lengths the vector store would give it.
FilteredGram filtered_gram(const Generators<Int>& gens);

// A polygon of the given vertices (owned), for scenes built in a test.
Polygon polygon_of(const std::vector<Point3>& vertices);

// The faces some non-empty leaf of the CGV tree of the window sees: the
// full visibility map's answer to SPEC §8's question for that window.
// A new empty directory /tmp/STEM-XXXXXX (mkdtemp); throws when it cannot be made.
std::string temporary_directory(const std::string& stem);
// A file's bytes ("" when it cannot be read).
std::string file_text(const std::string& path);

// Walls around [0,4]^3 with a hole over [1,3]^2 in the roof (z = 4), as 9
// quads (objects 0..8); object 9 above the hole, object 10 beside the box.
Scene walled_box();

// The square [x0, x1] x [y0, y1] at height z, counter-clockwise from +z.
Polygon quad(Rat x0, Rat y0, Rat x1, Rat y1, Rat z);

// One of the 48 exact orthogonal maps of space: permute the axes, flip signs.
struct Frame {
  int axis[3];
  int sign[3];
  Point3 operator()(const Point3& p) const {
    const Rat* c[3] = {&p.x, &p.y, &p.z};
    return {*c[axis[0]] * sign[0], *c[axis[1]] * sign[1], *c[axis[2]] * sign[2]};
  }
  bool mirrors() const {
    const int parity = (axis[0] > axis[1]) + (axis[0] > axis[2]) + (axis[1] > axis[2]);
    return (parity % 2 == 1) != (sign[0] * sign[1] * sign[2] < 0);
  }
};
// All 48, the identity first.
std::vector<Frame> all_frames();
// A polygon's vertices mapped, their order reversed by a mirror so that the
// image of n_S is the image's normal.
std::vector<Point3> mapped(const Frame& f, const std::vector<Point3>& v);

std::vector<int> cgv_visible_faces(const Scene& scene, const Window& window);
// The same for any source polygon (the tree's header, SPEC §8).
std::vector<int> cgv_visible_faces(const Scene& scene, const Source& source);

}  // namespace psp::test
