#include "exact/tools/pictures/export.hpp"

#include "exact/tools/pictures/palette.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

namespace psp {

namespace {

std::string split_label(const PspTree& t, std::int32_t split) {
  if (t.is_separator(split)) {
    const Separator& s = t.separators[static_cast<size_t>(split) - t.lines.size()];
    return "separator " + std::to_string(split) + "\\n" + std::to_string(s.first) + " before " +
           std::to_string(s.second) + " on +";
  }
  // The polygon owning edge line `split` (polygon_first_line is increasing).
  const auto& first = t.polygon_first_line;
  const auto k = std::upper_bound(first.begin(), first.end(), split) - first.begin() - 1;
  return "line " + std::to_string(split) + "\\npolygon " + std::to_string(k) + " edge " +
         std::to_string(split - first[static_cast<size_t>(k)]);
}

std::string leaf_label(const PspTree& t, const Node& n) {
  std::string s;
  if (t.visibility) {
    s = n.visible >= 0 ? "sees " + std::to_string(n.visible) : "sees none";
  } else {
    s = "{";
    for (size_t i = 0; i < n.stabs.size(); ++i)
      s += (i ? " " : "") + std::to_string(n.stabs[i].polygon) + (n.stabs[i].direction > 0 ? "+" : "-");
    s += "}";
  }
  if (n.emptiness == Emptiness::Empty) s += "\\nempty";
  return s;
}

long subtree_size(const PspTree& t, std::int32_t v) {
  long count = 0;
  std::vector<std::int32_t> todo{v};
  while (!todo.empty()) {
    const Node& n = t.nodes[static_cast<size_t>(todo.back())];
    todo.pop_back();
    ++count;
    if (!n.is_leaf()) todo.insert(todo.end(), {n.child[0], n.child[1]});
  }
  return count;
}

std::string number(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string vertex(const Point3& p) {
  return number(to_double(p.x)) + " " + number(to_double(p.y)) + " " + number(to_double(p.z));
}

std::string rgb(Rgb c) { return std::to_string(c.r) + " " + std::to_string(c.g) + " " + std::to_string(c.b); }

}  // namespace

std::string tree_dot(const PspTree& tree, int max_depth) {
  std::string out = "digraph psp_tree {\n  node [fontname=\"sans-serif\", fontsize=10];\n";
  out += "  // the top " + std::to_string(max_depth) + " levels of a " + std::to_string(tree.nodes.size()) +
         "-node tree, trim " + std::string(tree.visibility ? "V/CGV" : "none/C/G/CG") + "\n";
  struct At {
    std::int32_t node;
    int depth;
  };
  std::vector<At> todo{{0, 0}};
  while (!todo.empty()) {
    const At a = todo.back();
    todo.pop_back();
    const Node& n = tree.nodes[static_cast<size_t>(a.node)];
    const std::string id = "  n" + std::to_string(a.node);
    if (n.is_leaf()) {
      const int colour = tree.visibility ? n.visible : n.stabs.size() == 1 ? n.stabs[0].polygon : -1;
      out += id + " [shape=box, style=filled, fillcolor=\"" + hex(polygon_colour(colour)) + "\", label=\"leaf " +
             std::to_string(a.node) + "\\n" + leaf_label(tree, n) + "\"];\n";
    } else if (a.depth >= max_depth) {
      out += id + " [shape=note, label=\"" + std::to_string(subtree_size(tree, a.node)) + "-node subtree\"];\n";
    } else {
      out += id + " [shape=ellipse, label=\"" + split_label(tree, n.split) + "\"];\n";
      for (int c = 0; c < 2; ++c)
        out += id + " -> n" + std::to_string(n.child[c]) + " [label=\"" + (c == 0 ? "+" : "-") + "\"];\n";
      todo.push_back({n.child[1], a.depth + 1});  // the positive child comes out first
      todo.push_back({n.child[0], a.depth + 1});
    }
  }
  return out + "}\n";
}

std::string obj_text(const Scene& scene, const std::vector<int>& visible, const std::vector<Segment>& segments,
                     const std::string& comment) {
  const std::set<int> shown(visible.begin(), visible.end());
  std::string out = "# psp: " + std::to_string(scene.polygons.size()) + " polygons (" +
                    std::to_string(shown.size()) + " visible), " + std::to_string(segments.size()) + " segments\n";
  if (!comment.empty()) out += "# " + comment + "\n";
  std::vector<size_t> first;  // 1-based index of each polygon's first vertex
  size_t next = 1;
  for (const auto& p : scene.polygons) {
    first.push_back(next);
    for (const auto& v : p.vertices) out += "v " + vertex(v) + "\n";
    next += p.vertices.size();
  }
  const size_t segment_first = next;
  for (const auto& s : segments) out += "v " + vertex(s.p) + "\nv " + vertex(s.q) + "\n";
  for (const bool want : {true, false}) {
    out += want ? "g visible\n" : "g hidden\n";
    for (size_t k = 0; k < scene.polygons.size(); ++k) {
      if ((shown.count(static_cast<int>(k)) > 0) != want) continue;
      out += "# polygon " + std::to_string(k) + "\nf";
      for (size_t i = 0; i < scene.polygons[k].vertices.size(); ++i) out += " " + std::to_string(first[k] + i);
      out += "\n";
    }
  }
  if (!segments.empty()) {
    out += "g segments\n";
    for (size_t i = 0; i < segments.size(); ++i)
      out += "l " + std::to_string(segment_first + 2 * i) + " " + std::to_string(segment_first + 2 * i + 1) + "\n";
  }
  return out;
}

std::string ply_text(const Scene& scene, const std::vector<int>& visible, const std::vector<Segment>& segments,
                     const std::string& comment) {
  const std::set<int> shown(visible.begin(), visible.end());
  size_t vertices = 2 * segments.size(), largest = 0;
  for (const auto& p : scene.polygons) vertices += p.vertices.size(), largest = std::max(largest, p.vertices.size());
  std::string out = "ply\nformat ascii 1.0\ncomment psp: faces are the scene's polygons, coloured when visible\n";
  if (!comment.empty()) out += "comment " + comment + "\n";
  out += "element vertex " + std::to_string(vertices) +
         "\nproperty double x\nproperty double y\nproperty double z\n"
         "element face " + std::to_string(scene.polygons.size()) + "\nproperty list " +
         (largest <= 255 ? "uchar" : "uint") +
         " int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
         "property uchar visible\n"
         "element edge " + std::to_string(segments.size()) +
         "\nproperty int vertex1\nproperty int vertex2\nproperty uchar red\nproperty uchar green\n"
         "property uchar blue\nend_header\n";
  for (const auto& p : scene.polygons)
    for (const auto& v : p.vertices) out += vertex(v) + "\n";
  for (const auto& s : segments) out += vertex(s.p) + "\n" + vertex(s.q) + "\n";
  size_t at = 0;
  for (size_t k = 0; k < scene.polygons.size(); ++k) {
    const bool seen = shown.count(static_cast<int>(k)) > 0;
    const size_t m = scene.polygons[k].vertices.size();
    out += std::to_string(m);
    for (size_t i = 0; i < m; ++i) out += " " + std::to_string(at + i);
    out += " " + rgb(seen ? polygon_colour(static_cast<int>(k)) : kHiddenGrey) + (seen ? " 1\n" : " 0\n");
    at += m;
  }
  for (size_t i = 0; i < segments.size(); ++i)
    out += std::to_string(at + 2 * i) + " " + std::to_string(at + 2 * i + 1) + " 20 20 20\n";
  return out;
}

}  // namespace psp
