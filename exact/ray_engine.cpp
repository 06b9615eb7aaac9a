#include "exact/ray_engine.hpp"

#include <algorithm>

namespace psp {

Cone<Int> header_cone(const Window& w) {
  Cone<Int> c = whole_space<Int>();
  for (const auto& h : header_normals(w)) add_halfspace(c, h);
  return c;
}

std::vector<Vec6<Int>> node_constraints(const PspTree& t, std::int32_t node) {
  std::vector<Vec6<Int>> out;
  for (const auto& h : header_normals(t.window)) out.push_back(h);
  std::vector<Vec6<Int>> path;
  for (std::int32_t v = node; t.nodes[static_cast<size_t>(v)].parent >= 0;) {
    const std::int32_t p = t.nodes[static_cast<size_t>(v)].parent;
    const Node& pn = t.nodes[static_cast<size_t>(p)];
    const Vec6<Int>& h = t.normals[static_cast<size_t>(pn.split)];
    path.push_back(pn.child[0] == v ? h : negated(h));
    v = p;
  }
  out.insert(out.end(), path.rbegin(), path.rend());
  return out;
}

Cone<Int> node_cone(const PspTree& t, std::int32_t node) {
  Cone<Int> c = whole_space<Int>();
  for (const auto& h : node_constraints(t, node)) add_halfspace(c, h);
  return c;
}

std::string node_path(const PspTree& t, std::int32_t node) {
  std::string s;
  for (std::int32_t v = node; t.nodes[static_cast<size_t>(v)].parent >= 0;) {
    const std::int32_t p = t.nodes[static_cast<size_t>(v)].parent;
    s += t.nodes[static_cast<size_t>(p)].child[0] == v ? '+' : '-';
    v = p;
  }
  std::reverse(s.begin(), s.end());
  return s;
}

RayEngine::Cell RayEngine::root(const PspTree& t) {
  tree_ = &t;
  store_ = std::make_shared<VectorStore<Int>>(filter);
  planes_.clear();
  for (const auto& n : t.normals) planes_.emplace_back(n);
  Cone<Int> c = whole_space<Int>(store_);
  for (const auto& h : header_normals(t.window)) add_halfspace(c, h);
  return c;
}

Side RayEngine::decide(Cell& cell, int line) {
  ++cut_tests;
  return classify(cell, planes_[static_cast<size_t>(line)]);
}

void RayEngine::split(const Cell& parent, int line, Cell& positive, Cell& negative) {
  ++dd_steps;
  split_cone(parent, planes_[static_cast<size_t>(line)], positive, negative);
}

}  // namespace psp
