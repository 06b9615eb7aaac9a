// Polyhedral cones of R^6 in double description, refined one halfspace at
// a time (the cells of the tree, SPEC §4).
//
// A cone is kept as
//   H: its facets, the non-redundant inequalities a . x >= 0;
//   V: a basis of its lineality space L and its extreme rays modulo L, each
//      with the set of facets tight at it.
// Every facet vanishes on L, so "tight" is well defined modulo L. Rays and
// facet normals live in a VectorStore shared by a cone and its descendants
// (cones hold their ids), so a split copies ids, not integers.
//
// The step C -> C ∩ {a >= 0} (and the split into both sides) is the
// double-description step of Motzkin et al.; proofs-notes/double-description.md
// proves each case. Written once for any number type T with Arith<T>.
#pragma once

#include "exact/core/arith.hpp"
#include "exact/core/side.hpp"
#include "exact/polyhedra/emptiness.hpp"
#include "exact/polyhedra/facet_set.hpp"
#include "exact/polyhedra/vector_store.hpp"

#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace psp {

template <class T>
struct Cone {
  std::shared_ptr<VectorStore<T>> store;
  std::vector<int> facet_ids;
  // facet_tags[f]: which of the defining halfspaces facet f is, counting in
  // the order they were added (for a tree node: the four header halfspaces,
  // then one per edge of its path). constraint_count: how many were added.
  std::vector<int> facet_tags;
  int constraint_count = 0;
  std::vector<Vec6<T>> lineality;
  std::vector<int> ray_ids;
  std::vector<FacetSet> tight;  // tight[i]: facets tight at ray i

  size_t ray_count() const { return ray_ids.size(); }
  const Vec6<T>& ray(size_t i) const { return store->vec(ray_ids[i]); }
  size_t facet_count() const { return facet_ids.size(); }
  const Vec6<T>& facet(size_t f) const { return store->vec(facet_ids[f]); }
  std::vector<Vec6<T>> rays() const {
    std::vector<Vec6<T>> out;
    for (size_t i = 0; i < ray_count(); ++i) out.push_back(ray(i));
    return out;
  }
  std::vector<Vec6<T>> facets() const {
    std::vector<Vec6<T>> out;
    for (size_t f = 0; f < facet_count(); ++f) out.push_back(facet(f));
    return out;
  }
  int pointed_dimension() const { return 6 - static_cast<int>(lineality.size()); }
  bool pointed() const { return lineality.empty(); }
};

// A hyperplane normal with its enclosure, to test against many cones.
template <class T>
struct Hyperplane {
  Vec6<T> normal;
  typename Filter<T>::Approx approx;
  explicit Hyperplane(const Vec6<T>& n) : normal(n), approx(Filter<T>::approx(n)) {}
  explicit Hyperplane(Vec6<T>&& n) : normal(std::move(n)), approx(Filter<T>::approx(normal)) {}
};

// All of R^6: lineality = the unit vectors, no rays, no facets.
template <class T>
Cone<T> whole_space(std::shared_ptr<VectorStore<T>> store = nullptr) {
  Cone<T> c;
  c.store = store ? std::move(store) : std::make_shared<VectorStore<T>>();
  for (int i = 0; i < 6; ++i) {
    Vec6<T> e;
    for (auto& x : e) x = 0;
    e[i] = 1;
    c.lineality.push_back(e);
  }
  return c;
}

// The same cone with its vectors copied into another store (a task of the
// parallel build owns one): the same generators and facets in the same
// order, each with the enclosure the store computes from it, so every later
// sign and step on the copy is the one on the original
// (proofs-notes/parallel-subtrees.md).
template <class T>
Cone<T> copy_into(const Cone<T>& c, std::shared_ptr<VectorStore<T>> store) {
  Cone<T> out;
  out.store = std::move(store);
  out.facet_ids.reserve(c.facet_ids.size());
  for (int id : c.facet_ids) out.facet_ids.push_back(out.store->add(c.store->vec(id)));
  out.ray_ids.reserve(c.ray_ids.size());
  for (int id : c.ray_ids) out.ray_ids.push_back(out.store->add(c.store->vec(id)));
  out.facet_tags = c.facet_tags;
  out.constraint_count = c.constraint_count;
  out.lineality = c.lineality;
  out.tight = c.tight;
  return out;
}

// Where the cone lies relative to the hyperplane h . x = 0, read off its
// generators: a lineality vector off the hyperplane, or rays on both strict
// sides, mean a cut (proofs-notes/cut-from-rays.md).
template <class T>
Side classify(const Cone<T>& c, const Hyperplane<T>& h) {
  for (const auto& l : c.lineality)
    if (Arith<T>::sign(dot(h.normal, l), c.store->tolerance()) != 0) return Side::Cut;
  bool pos = false, neg = false;
  for (int id : c.ray_ids) {
    const int s = c.store->dot_sign(id, h.normal, h.approx);
    pos = pos || s > 0;
    neg = neg || s < 0;
    if (pos && neg) return Side::Cut;
  }
  if (pos) return Side::Positive;
  if (neg) return Side::Negative;
  // Every generator on the hyperplane: impossible exactly (the cone is
  // full-dimensional); in the float build, a tolerance artefact.
  if (Arith<T>::exact) throw std::logic_error("a full-dimensional cone lies inside a hyperplane");
  return Side::Positive;
}

namespace dd_detail {

template <class T>
int lineality_off(const Cone<T>& c, const Vec6<T>& a) {
  for (size_t i = 0; i < c.lineality.size(); ++i)
    if (Arith<T>::sign(dot(a, c.lineality[i]), c.store->tolerance()) != 0)
      return static_cast<int>(i);
  return -1;
}

// Case 1: a lineality vector l0 lies off the hyperplane. Every other
// generator is moved along l0 onto the hyperplane (the same for both
// halves); l0, oriented into a half, becomes that half's new ray.
template <class T>
struct LinealityPlan {
  std::vector<Vec6<T>> lineality;  // the new lineality basis
  std::vector<int> projected;      // ids of the moved rays
  int along_plus = -1, along_minus = -1;  // ids of +-l0 oriented into a >= 0 / a <= 0
};

template <class T>
LinealityPlan<T> plan_lineality(const Cone<T>& c, const Vec6<T>& a, size_t l0) {
  LinealityPlan<T> p;
  VectorStore<T>& store = *c.store;
  const Vec6<T>& l = c.lineality[l0];
  const T al = dot(a, l);
  const int al_sign = Arith<T>::sign(al, store.tolerance());
  const T al_abs = al_sign < 0 ? T(-al) : al;
  // r - (a.r / a.l) l, scaled by |a.l| > 0 so that r keeps its direction.
  auto onto_hyperplane = [&](const Vec6<T>& r, Vec6<T>& out) {
    T ar = dot(a, r);
    if (al_sign < 0) ar = -ar;
    Arith<T>::combine(out, al_abs, r, ar, l);
  };
  for (size_t i = 0; i < c.lineality.size(); ++i)
    if (i != l0) {
      Vec6<T> v;
      onto_hyperplane(c.lineality[i], v);
      Arith<T>::normalize(v);
      p.lineality.push_back(v);
    }
  for (int id : c.ray_ids)
    p.projected.push_back(store.emplace([&](Vec6<T>& out) { onto_hyperplane(store.vec(id), out); }));
  Vec6<T> up = l;
  if (al_sign < 0) up = negated(up);
  Arith<T>::normalize(up);
  p.along_plus = store.add(up);
  p.along_minus = store.add(negated(up));
  return p;
}

template <class T>
void lineality_half(const Cone<T>& c, const LinealityPlan<T>& p, int facet_id, int along_id,
                    Cone<T>& out) {
  out.store = c.store;
  out.facet_ids = c.facet_ids;
  out.facet_ids.push_back(facet_id);
  out.facet_tags = c.facet_tags;
  out.facet_tags.push_back(c.constraint_count);
  out.constraint_count = c.constraint_count + 1;
  const int fresh = static_cast<int>(out.facet_ids.size()) - 1;
  FacetSet::check(fresh);
  out.lineality = p.lineality;
  out.ray_ids = p.projected;
  out.tight.clear();
  out.tight.reserve(c.ray_ids.size() + 1);
  for (size_t i = 0; i < c.ray_ids.size(); ++i) {
    FacetSet z = c.tight[i];
    z.set(fresh);
    out.tight.push_back(std::move(z));
  }
  out.ray_ids.push_back(along_id);
  out.tight.push_back(FacetSet::first(fresh));  // l0: tight at every old facet, not at the new one
}

// Case 2: the hyperplane contains L. The data both halves share.
template <class T>
struct SplitPlan {
  std::vector<int> sign;          // sign(a . r) per ray
  std::vector<int> fresh;         // ids of the new rays on the hyperplane
  std::vector<FacetSet> fresh_z;  // their tight sets (old facet indices)
};

template <class T>
SplitPlan<T> plan_split(const Cone<T>& c, const Hyperplane<T>& a) {
  SplitPlan<T> p;
  VectorStore<T>& store = *c.store;
  const size_t n = c.ray_ids.size();
  p.sign.resize(n);
  for (size_t i = 0; i < n; ++i) p.sign[i] = store.dot_sign(c.ray_ids[i], a.normal, a.approx);
  // The exact a . r_i, computed only for rays that make a new one. Scratch
  // reused across calls (no allocation per step once it has grown).
  using Dot = typename Arith<T>::Dot;
  thread_local std::vector<Dot> value;
  thread_local std::vector<char> have;
  if (value.size() < n) value.resize(n);
  have.assign(n, 0);
  auto exact_value = [&](size_t i) -> const Dot& {
    if (!have[i]) {
      Arith<T>::dot_into(value[i], a.normal, c.ray(i), store.fixed_width(),
                         store.counters.fixed_width_fallbacks);
      have[i] = 1;
    }
    return value[i];
  };
  const int need = c.pointed_dimension() - 2;  // a 2-face needs this many tight facets
  for (size_t i = 0; i < n; ++i) {
    if (p.sign[i] <= 0) continue;
    for (size_t j = 0; j < n; ++j) {
      if (p.sign[j] >= 0) continue;
      FacetSet z = c.tight[i] & c.tight[j];
      if (z.count() < need) continue;
      // Combinatorial adjacency: no third ray lies on every facet both lie on.
      bool adjacent = true;
      for (size_t t = 0; t < n && adjacent; ++t)
        if (t != i && t != j && z.subset_of(c.tight[t])) adjacent = false;
      if (!adjacent) continue;
      const Dot& vi = exact_value(i);
      const Dot& vj = exact_value(j);
      // (a.r_i) r_j - (a.r_j) r_i: both coefficients positive, on the
      // hyperplane; made canonical (primitive) by the fill itself.
      p.fresh.push_back(store.emplace_normalized([&](Vec6<T>& out) {
        Arith<T>::combine_primitive(out, vi, store.vec(c.ray_ids[j]), vj, store.vec(c.ray_ids[i]),
                                    store.fixed_width(), store.counters.fixed_width_fallbacks);
      }));
      p.fresh_z.push_back(std::move(z));
    }
  }
  return p;
}

template <class T>
void pointed_half(const Cone<T>& c, const SplitPlan<T>& p, int facet_id, int orient,
                  Cone<T>& out) {
  // An old facet stays a facet iff one of its rays lies strictly on the kept
  // side: the kept facets are the union of those rays' tight sets.
  const int nf = static_cast<int>(c.facet_ids.size());
  FacetSet kept;
  for (size_t i = 0; i < c.ray_ids.size(); ++i)
    if (p.sign[i] * orient > 0) kept |= c.tight[i];
  const bool all_kept = kept == FacetSet::first(nf);
  out.store = c.store;
  out.facet_ids.clear();
  out.facet_tags.clear();
  for (int f = 0; f < nf; ++f)
    if (kept.test(f)) {
      out.facet_ids.push_back(c.facet_ids[static_cast<size_t>(f)]);
      out.facet_tags.push_back(c.facet_tags[static_cast<size_t>(f)]);
    }
  const int fresh_facet = static_cast<int>(out.facet_ids.size());
  FacetSet::check(fresh_facet);
  out.facet_ids.push_back(facet_id);
  out.facet_tags.push_back(c.constraint_count);
  out.constraint_count = c.constraint_count + 1;
  auto translate = [&](const FacetSet& z) { return all_kept ? z : z.compacted(kept); };
  out.lineality = c.lineality;
  out.ray_ids.clear();
  out.tight.clear();
  out.ray_ids.reserve(c.ray_ids.size() + p.fresh.size());
  out.tight.reserve(c.ray_ids.size() + p.fresh.size());
  for (size_t i = 0; i < c.ray_ids.size(); ++i) {
    if (p.sign[i] * orient < 0) continue;
    out.ray_ids.push_back(c.ray_ids[i]);
    FacetSet z = translate(c.tight[i]);
    if (p.sign[i] == 0) z.set(fresh_facet);
    out.tight.push_back(std::move(z));
  }
  for (size_t k = 0; k < p.fresh.size(); ++k) {
    out.ray_ids.push_back(p.fresh[k]);
    FacetSet z = translate(p.fresh_z[k]);
    z.set(fresh_facet);
    out.tight.push_back(std::move(z));
  }
}

}  // namespace dd_detail

// Both halves of a cone that the hyperplane a . x = 0 cuts.
template <class T>
void split_cone(const Cone<T>& c, const Hyperplane<T>& a, Cone<T>& positive, Cone<T>& negative) {
  using namespace dd_detail;
  VectorStore<T>& store = *c.store;
  const int plus = store.add(a.normal);
  const int minus = store.add(negated(a.normal));
  const int l0 = lineality_off(c, a.normal);
  if (l0 >= 0) {
    const LinealityPlan<T> p = plan_lineality(c, a.normal, static_cast<size_t>(l0));
    lineality_half(c, p, plus, p.along_plus, positive);
    lineality_half(c, p, minus, p.along_minus, negative);
    return;
  }
  const SplitPlan<T> p = plan_split(c, a);
  pointed_half(c, p, plus, +1, positive);
  pointed_half(c, p, minus, -1, negative);
}

template <class T>
void split_cone(const Cone<T>& c, const Vec6<T>& a, Cone<T>& positive, Cone<T>& negative) {
  split_cone(c, Hyperplane<T>(a), positive, negative);
}

// C ∩ {a . x >= 0} in place, for any a: a redundant halfspace changes
// nothing. Throws if the result would not be full-dimensional.
template <class T>
void add_halfspace(Cone<T>& c, const Vec6<T>& a) {
  using namespace dd_detail;
  const Hyperplane<T> h(a);
  Cone<T> out;
  const int l0 = lineality_off(c, a);
  if (l0 >= 0) {
    const LinealityPlan<T> p = plan_lineality(c, a, static_cast<size_t>(l0));
    lineality_half(c, p, c.store->add(a), p.along_plus, out);
  } else {
    const Side s = classify(c, h);
    if (s == Side::Positive) {  // redundant: a constraint, not a facet
      ++c.constraint_count;
      return;
    }
    if (s == Side::Negative)
      throw std::invalid_argument("the halfspace leaves a lower-dimensional cone");
    const SplitPlan<T> p = plan_split(c, h);
    pointed_half(c, p, c.store->add(a), +1, out);
  }
  c = std::move(out);
}

// Pairs of rays that span a 2-face (an edge of the projective polytope).
template <class T>
std::vector<std::pair<int, int>> ray_edges(const Cone<T>& c) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(c.ray_count());
  const int need = c.pointed_dimension() - 2;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const FacetSet z = c.tight[static_cast<size_t>(i)] & c.tight[static_cast<size_t>(j)];
      if (z.count() < need) continue;
      bool adjacent = true;
      for (int t = 0; t < n && adjacent; ++t)
        if (t != i && t != j && z.subset_of(c.tight[static_cast<size_t>(t)])) adjacent = false;
      if (adjacent) out.emplace_back(i, j);
    }
  return out;
}

}  // namespace psp
