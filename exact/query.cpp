#include "exact/query.hpp"

#include <stdexcept>

namespace psp {

namespace {

// The parameter t where p + t d meets the plane of the polygon.
Rat hit_parameter(const Polygon& poly, const Point3& p, const Vec6<Rat>& line) {
  const auto& v = poly.vertices;
  // Newell normal (nonzero for a valid polygon).
  Rat nx = 0, ny = 0, nz = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const Point3& a = v[i];
    const Point3& b = v[(i + 1) % v.size()];
    nx += (a.y - b.y) * (a.z + b.z);
    ny += (a.z - b.z) * (a.x + b.x);
    nz += (a.x - b.x) * (a.y + b.y);
  }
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
  r.through_window = true;
  for (const auto& h : header_normals(tree.window)) r.through_window = r.through_window && sgn(dot(h, li)) > 0;
  int v = 0;
  while (!tree.nodes[static_cast<size_t>(v)].is_leaf()) {
    const Node& n = tree.nodes[static_cast<size_t>(v)];
    const int s = sgn(dot(tree.split_normal(n.split), li));
    if (s == 0) {
      r.on_boundary = true;
      break;
    }
    r.path += s > 0 ? '+' : '-';
    v = s > 0 ? n.child[0] : n.child[1];
  }
  std::vector<Stab> stabs;
  if (!r.on_boundary && tree.visibility) {
    // A V tree's leaf names the visible polygon; the stabbed set comes from
    // the line's own signs.
    r.leaf = v;
    r.leaf_visible = tree.nodes[static_cast<size_t>(v)].visible;
    std::vector<std::int8_t> sign(tree.lines.size());
    for (size_t e = 0; e < tree.lines.size(); ++e)
      sign[e] = static_cast<std::int8_t>(sgn(side(li, tree.lines[e].plucker)));
    stabs = label_from_signs(tree, sign);
  } else if (!r.on_boundary) {
    r.leaf = v;
    stabs = tree.nodes[static_cast<size_t>(v)].stabs;
  } else {
    std::vector<std::int8_t> sign(tree.lines.size());
    for (size_t e = 0; e < tree.lines.size(); ++e)
      sign[e] = static_cast<std::int8_t>(sgn(side(li, tree.lines[e].plucker)));
    stabs = label_from_signs(tree, sign);
  }
  // Hits count after the window, along the line's direction (d_z > 0 there).
  const Rat t_window = r.through_window ? Rat((tree.window.z - p.z) / line[2]) : Rat(0);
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
