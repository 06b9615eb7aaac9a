#include "exact/tree/ray_engine.hpp"

#include <algorithm>

namespace psp {

Cone<Int> header_cone(const Source& s) {
  Cone<Int> c = whole_space<Int>();
  for (const auto& h : source_header_normals(s)) add_halfspace(c, h);
  return c;
}

Cone<Int> header_cone(const Window& w) { return header_cone(source_of(w)); }

std::vector<Vec6<Int>> node_constraints(const PspTree& t, std::int32_t node) {
  std::vector<Vec6<Int>> out = t.header;
  std::vector<Vec6<Int>> path;
  for (std::int32_t v = node; t.nodes[static_cast<size_t>(v)].parent >= 0;) {
    const std::int32_t p = t.nodes[static_cast<size_t>(v)].parent;
    const Node& pn = t.nodes[static_cast<size_t>(p)];
    const Vec6<Int>& h = t.split_normal(pn.split);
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

template <>
Vec6<Int> convert_normal<Int>(const Vec6<Int>& v) {
  return v;
}
template <>
Vec6<double> convert_normal<double>(const Vec6<Int>& v) {
  Vec6<double> d;
  for (int k = 0; k < 6; ++k) d[k] = v[k].get_d();
  Arith<double>::normalize(d);
  return d;
}

template <class T>
typename RayEngineT<T>::Cell RayEngineT<T>::root(const PspTree& t) {
  tree_ = &t;
  store_ = std::make_shared<VectorStore<T>>(arith_.filter && filter, arith_.tolerance);
  planes_.clear();
  for (const auto& n : t.normals) planes_.emplace_back(convert_normal<T>(n));
  Cone<T> c = whole_space<T>(store_);
  for (const auto& h : t.header) add_halfspace(c, convert_normal<T>(h));
  return c;
}

template <class T>
Side RayEngineT<T>::decide(Cell& cell, int line) {
  ++cut_tests;
  return classify(cell, planes_[static_cast<size_t>(line)]);
}

template <class T>
void RayEngineT<T>::split(const Cell& parent, int line, Cell& positive, Cell& negative) {
  ++dd_steps;
  split_cone(parent, planes_[static_cast<size_t>(line)], positive, negative);
}

template <class T>
RayEngineT<T> RayEngineT<T>::fork() const {
  RayEngineT<T> e(leaves.options, arith_);
  e.filter = filter;
  e.tree_ = tree_;
  e.store_ = std::make_shared<VectorStore<T>>(store_->filter(), store_->tolerance());
  e.planes_ = planes_;
  return e;
}

template <class T>
void RayEngineT<T>::absorb(const RayEngineT<T>& other) {
  cut_tests += other.cut_tests;
  dd_steps += other.dd_steps;
  leaves.absorb(other.leaves);
  store_->counters += other.store_->counters;
}

template class RayEngineT<Int>;
template class RayEngineT<double>;

}  // namespace psp
