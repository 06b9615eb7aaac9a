#include "exact/tree/tree.hpp"

#include <algorithm>
#include <functional>
#include <string>

namespace psp {

PspTree empty_tree(const Scene& scene, const Window& window) { return empty_tree(scene, source_of(window)); }

PspTree empty_tree(const Scene& scene, const Source& source) {
  PspTree t;
  t.source = source;
  t.window = window_of(source);
  t.header = source_header_normals(source);
  t.lines = edge_lines(scene);
  for (const auto& l : t.lines) t.normals.push_back(hyperplane_normal(l.plucker));
  int at = 0;
  for (const auto& p : scene.polygons) {
    t.polygon_first_line.push_back(at);
    at += static_cast<int>(p.vertices.size());
  }
  t.polygon_first_line.push_back(at);
  t.nodes.emplace_back();
  t.first_leaf = t.last_leaf = 0;
  return t;
}

void PspTree::thread_leaves() {
  first_leaf = last_leaf = -1;
  if (nodes.empty()) return;
  std::vector<std::int32_t> stack{0};
  while (!stack.empty()) {
    std::int32_t v = stack.back();
    stack.pop_back();
    Node& n = nodes[static_cast<size_t>(v)];
    if (!n.is_leaf()) {
      stack.push_back(n.child[1]);
      stack.push_back(n.child[0]);
      continue;
    }
    n.prev_leaf = last_leaf;
    n.next_leaf = -1;
    if (last_leaf >= 0) nodes[static_cast<size_t>(last_leaf)].next_leaf = v;
    else first_leaf = v;
    last_leaf = v;
  }
}

TreeStats PspTree::stats() const {
  TreeStats s;
  s.nodes = static_cast<long>(nodes.size());
  for (const auto& n : nodes) {
    if (!n.is_leaf()) continue;
    ++s.leaves;
    if (n.stabs.empty()) ++s.transparent_leaves;
    s.height = std::max(s.height, static_cast<int>(n.depth));
  }
  return s;
}

std::vector<Stab> label_from_signs(const PspTree& tree, const std::vector<std::int8_t>& sign) {
  std::vector<Stab> out;
  for (int k = 0; k < tree.polygon_count(); ++k) {
    const int b = tree.polygon_first_line[static_cast<size_t>(k)];
    const int e = tree.polygon_first_line[static_cast<size_t>(k) + 1];
    const std::int8_t s = sign[static_cast<size_t>(b)];
    bool same = s != 0;
    for (int i = b + 1; same && i < e; ++i) same = sign[static_cast<size_t>(i)] == s;
    if (same) out.push_back(Stab{k, s});
  }
  return out;
}

std::string first_difference(const PspTree& a, const PspTree& b) {
  std::string where;
  std::function<bool(int, int, const std::string&)> walk = [&](int u, int v,
                                                               const std::string& path) {
    const Node& x = a.nodes[static_cast<size_t>(u)];
    const Node& y = b.nodes[static_cast<size_t>(v)];
    auto sorted = [](std::vector<SideRecord> r) {
      std::sort(r.begin(), r.end(), [](const SideRecord& p, const SideRecord& q) {
        return p.line < q.line;
      });
      return r;
    };
    const std::string at = path.empty() ? "root" : path;
    if (x.split != y.split) {
      where = at + ": split " + std::to_string(x.split) + " vs " + std::to_string(y.split);
      return false;
    }
    auto rx = sorted(x.records), ry = sorted(y.records);
    if (rx.size() != ry.size()) {
      where = at + ": " + std::to_string(rx.size()) + " vs " + std::to_string(ry.size()) +
              " recorded sides";
      return false;
    }
    for (size_t i = 0; i < rx.size(); ++i)
      if (rx[i].line != ry[i].line || rx[i].side != ry[i].side) {
        where = at + ": recorded side of line " + std::to_string(rx[i].line) + " differs";
        return false;
      }
    if (x.is_leaf()) {
      if (x.stabs != y.stabs) {
        where = at + ": leaf labels differ";
        return false;
      }
      return true;
    }
    return walk(x.child[0], y.child[0], path + "+") && walk(x.child[1], y.child[1], path + "-");
  };
  walk(0, 0, "");
  return where;
}

}  // namespace psp
