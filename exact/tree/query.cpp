#include "exact/tree/query.hpp"

#include "exact/core/polygon_normal.hpp"
#include "exact/core/vec3.hpp"

#include <stdexcept>

namespace psp {

namespace {

// The parameter t where p + t d meets the plane of the polygon.
Rat hit_parameter(const Polygon& poly, const Point3& p, const Vec6<Rat>& line) {
  const auto& v = poly.vertices;
  const Normal3 n = newell_normal(poly);
  const Rat &nx = n.x, &ny = n.y, &nz = n.z;
  const Rat nd = nx * line[0] + ny * line[1] + nz * line[2];
  if (nd == 0) throw std::logic_error("a stabbing line is parallel to the polygon");
  return (nx * (v[0].x - p.x) + ny * (v[0].y - p.y) + nz * (v[0].z - p.z)) / nd;
}

}  // namespace

QueryResult query_line(const PspTree& tree, const Scene& scene, const Point3& p, const Point3& q) {
  if (p == q) throw std::invalid_argument("the two points of the line coincide");
  QueryResult r;
  const Vec6<Rat> line = plucker_rational(p, q);
  const Vec6<Int> li = primitive_integer_multiple(line);
  r.in_tree = true;
  for (const auto& h : tree.header) r.in_tree = r.in_tree && sgn(dot(h, li)) > 0;
  r.through_window = r.in_tree;
  // The line's own side with every edge line: its stabbed set wherever the
  // tree's label does not apply.
  std::vector<std::int8_t> sign(tree.lines.size());
  bool meets_edge_line = false;
  for (size_t e = 0; e < tree.lines.size(); ++e) {
    sign[e] = static_cast<std::int8_t>(sgn(side(li, tree.lines[e].plucker)));
    meets_edge_line = meets_edge_line || sign[e] == 0;
  }
  r.on_boundary = meets_edge_line;
  int v = -1;
  if (r.in_tree) {
    v = 0;
    while (!tree.nodes[static_cast<size_t>(v)].is_leaf()) {
      const Node& n = tree.nodes[static_cast<size_t>(v)];
      const int s = sgn(dot(tree.split_normal(n.split), li));
      if (s == 0) {  // on a split hyperplane (an edge line's or a separator's)
        r.on_boundary = true;
        v = -1;
        r.path.clear();
        break;
      }
      r.path += s > 0 ? '+' : '-';
      v = s > 0 ? n.child[0] : n.child[1];
    }
  }
  r.leaf = v;
  if (v >= 0 && tree.visibility) r.leaf_visible = tree.nodes[static_cast<size_t>(v)].visible;
  // A leaf's label holds for the lines of its open cell; a V leaf keeps only
  // its visible polygon, so its stabbed set comes from the signs too.
  const std::vector<Stab> stabs = v >= 0 && !r.on_boundary && !tree.visibility
                                      ? tree.nodes[static_cast<size_t>(v)].stabs
                                      : label_from_signs(tree, sign);
  // Hits count after the source, along the line's direction (d . n_S > 0
  // there): p + t d crosses the source's plane at t_window.
  const Vec3 d{line[0], line[1], line[2]};
  const Rat t_window =
      r.through_window ? Rat(height_above(tree.source, p) / -dot(tree.source.normal, d)) : Rat(0);
  int first = -1;  // index into r.stabbed
  for (const auto& s : stabs) {
    r.stabbed.push_back({s.polygon, s.direction,
                         hit_parameter(scene.polygons[static_cast<size_t>(s.polygon)], p, line)});
    const QueryHit& h = r.stabbed.back();
    if (!r.through_window || h.t <= t_window) continue;
    if (first < 0 || h.t < r.stabbed[static_cast<size_t>(first)].t) {
      first = static_cast<int>(r.stabbed.size()) - 1;
      r.visible_tie = false;
    } else if (h.t == r.stabbed[static_cast<size_t>(first)].t) {
      r.visible_tie = true;
    }
  }
  if (first >= 0) r.visible = r.stabbed[static_cast<size_t>(first)].polygon;
  return r;
}

}  // namespace psp
