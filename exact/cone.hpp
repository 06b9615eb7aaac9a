// Polyhedral cones of R^6 in double description, refined one halfspace at
// a time (the cells of the tree, SPEC §4).
//
// A cone is kept as
//   H: its facets, the non-redundant inequalities a . x >= 0;
//   V: a basis of its lineality space L and its extreme rays modulo L, each
//      with the set of facets tight at it.
// Every facet vanishes on L, so "tight" is well defined modulo L.
//
// The step C -> C ∩ {a >= 0} (and the split into both sides) is the
// double-description step of Motzkin et al.; proofs-notes/double-description.md
// proves each case. Written once for any number type T with Arith<T>.
#pragma once

#include "exact/arith.hpp"
#include "exact/facet_set.hpp"
#include "exact/tree.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace psp {

template <class T>
struct Cone {
  std::vector<Vec6<T>> facets;
  std::vector<Vec6<T>> lineality;
  std::vector<Vec6<T>> rays;
  std::vector<FacetSet> tight;  // tight[i]: facets tight at rays[i]

  int pointed_dimension() const { return 6 - static_cast<int>(lineality.size()); }
  bool pointed() const { return lineality.empty(); }
};

// Sign of dot(a, x) in T's arithmetic (exact for Int).
template <class T>
int dot_sign(const Vec6<T>& a, const Vec6<T>& x, double tolerance = 0) {
  return Arith<T>::sign(dot(a, x), tolerance);
}

// All of R^6: lineality = the unit vectors, no rays, no facets.
template <class T>
Cone<T> whole_space() {
  Cone<T> c;
  for (int i = 0; i < 6; ++i) {
    Vec6<T> e{};
    for (auto& x : e) x = 0;
    e[i] = 1;
    c.lineality.push_back(e);
  }
  return c;
}

// Where the cone lies relative to the hyperplane h . x = 0, read off its
// generators: a lineality vector off the hyperplane, or rays on both strict
// sides, mean a cut (proofs-notes/cut-from-rays.md).
template <class T>
Side classify(const Cone<T>& c, const Vec6<T>& h, double tolerance = 0) {
  for (const auto& l : c.lineality)
    if (dot_sign(h, l, tolerance) != 0) return Side::Cut;
  bool pos = false, neg = false;
  for (const auto& r : c.rays) {
    const int s = dot_sign(h, r, tolerance);
    pos = pos || s > 0;
    neg = neg || s < 0;
    if (pos && neg) return Side::Cut;
  }
  if (pos) return Side::Positive;
  if (neg) return Side::Negative;
  throw std::logic_error("a full-dimensional cone lies inside a hyperplane");
}

namespace dd_detail {

// (x . a_u) v - (x . a_v) u style combination: s_u * v - s_v * u, normalised.
template <class T>
Vec6<T> combine(const T& cu, const Vec6<T>& v, const T& cv, const Vec6<T>& u) {
  Vec6<T> w;
  for (int k = 0; k < 6; ++k) w[k] = cu * v[k] - cv * u[k];
  Arith<T>::normalize(w);
  return w;
}

// The half of a cone with a lineality vector off the hyperplane (case 1):
// l0 (oriented into the halfspace) becomes a ray, every other generator is
// moved along l0 onto the hyperplane. orient = +1 keeps a . x >= 0, -1 keeps <= 0.
template <class T>
void lineality_half(const Cone<T>& c, const Vec6<T>& a, size_t l0, int orient, Cone<T>& out) {
  const Vec6<T>& l = c.lineality[l0];
  const T al = dot(a, l);
  const int al_sign = Arith<T>::sign(al);
  const T al_abs = al_sign < 0 ? T(-al) : al;
  // r - (a.r / a.l) l, scaled by |a.l| > 0 so that r keeps its direction.
  auto onto_hyperplane = [&](const Vec6<T>& r) {
    const T ar = dot(a, r);
    return combine(al_abs, r, al_sign < 0 ? T(-ar) : ar, l);
  };
  out.facets = c.facets;
  Vec6<T> facet = a;
  if (orient < 0) facet = negated(facet);
  out.facets.push_back(facet);
  const int fresh = static_cast<int>(out.facets.size()) - 1;
  FacetSet::check(fresh);
  out.lineality.clear();
  for (size_t i = 0; i < c.lineality.size(); ++i)
    if (i != l0) out.lineality.push_back(onto_hyperplane(c.lineality[i]));
  out.rays.clear();
  out.tight.clear();
  for (size_t i = 0; i < c.rays.size(); ++i) {
    out.rays.push_back(onto_hyperplane(c.rays[i]));
    FacetSet z = c.tight[i];
    z.set(fresh);
    out.tight.push_back(z);
  }
  // The new ray: l0 pointing into the kept side; tight at every old facet.
  Vec6<T> r = l;
  if (al_sign * orient < 0) r = negated(r);
  Arith<T>::normalize(r);
  FacetSet all;
  for (int f = 0; f < fresh; ++f) all.set(f);
  out.rays.push_back(r);
  out.tight.push_back(all);
}

// The data both halves of a pointed-direction split (case 2) share.
template <class T>
struct SplitPlan {
  std::vector<int> sign;          // sign(a . r) per ray
  std::vector<Vec6<T>> fresh;     // new rays on the hyperplane
  std::vector<FacetSet> fresh_z;  // their tight sets (old facet indices)
};

template <class T>
SplitPlan<T> plan_split(const Cone<T>& c, const Vec6<T>& a, double tolerance) {
  SplitPlan<T> p;
  const size_t n = c.rays.size();
  p.sign.resize(n);
  std::vector<T> value(n);
  for (size_t i = 0; i < n; ++i) {
    value[i] = dot(a, c.rays[i]);
    p.sign[i] = Arith<T>::sign(value[i], tolerance);
  }
  const int need = c.pointed_dimension() - 2;  // a 2-face needs this many tight facets
  for (size_t i = 0; i < n; ++i) {
    if (p.sign[i] <= 0) continue;
    for (size_t j = 0; j < n; ++j) {
      if (p.sign[j] >= 0) continue;
      const FacetSet z = c.tight[i] & c.tight[j];
      if (z.count() < need) continue;
      // Combinatorial adjacency: no third ray lies on every facet both lie on.
      bool adjacent = true;
      for (size_t t = 0; t < n && adjacent; ++t)
        if (t != i && t != j && z.subset_of(c.tight[t])) adjacent = false;
      if (!adjacent) continue;
      p.fresh.push_back(combine(value[i], c.rays[j], value[j], c.rays[i]));
      p.fresh_z.push_back(z);
    }
  }
  return p;
}

template <class T>
void pointed_half(const Cone<T>& c, const Vec6<T>& a, const SplitPlan<T>& p, int orient,
                  Cone<T>& out) {
  // An old facet stays a facet iff one of its rays lies strictly on the kept side.
  const int nf = static_cast<int>(c.facets.size());
  std::vector<int> remap(static_cast<size_t>(nf), -1);
  out.facets.clear();
  for (int f = 0; f < nf; ++f) {
    bool keep = false;
    for (size_t i = 0; i < c.rays.size() && !keep; ++i)
      keep = p.sign[i] * orient > 0 && c.tight[i].test(f);
    if (keep) {
      remap[static_cast<size_t>(f)] = static_cast<int>(out.facets.size());
      out.facets.push_back(c.facets[static_cast<size_t>(f)]);
    }
  }
  const int fresh_facet = static_cast<int>(out.facets.size());
  FacetSet::check(fresh_facet);
  out.facets.push_back(orient > 0 ? a : negated(a));
  auto translate = [&](const FacetSet& z) {
    FacetSet r;
    for (int f = 0; f < nf; ++f)
      if (remap[static_cast<size_t>(f)] >= 0 && z.test(f)) r.set(remap[static_cast<size_t>(f)]);
    return r;
  };
  out.lineality = c.lineality;
  out.rays.clear();
  out.tight.clear();
  for (size_t i = 0; i < c.rays.size(); ++i) {
    if (p.sign[i] * orient < 0) continue;
    out.rays.push_back(c.rays[i]);
    FacetSet z = translate(c.tight[i]);
    if (p.sign[i] == 0) z.set(fresh_facet);
    out.tight.push_back(z);
  }
  for (size_t k = 0; k < p.fresh.size(); ++k) {
    out.rays.push_back(p.fresh[k]);
    FacetSet z = translate(p.fresh_z[k]);
    z.set(fresh_facet);
    out.tight.push_back(z);
  }
}

template <class T>
int lineality_off(const Cone<T>& c, const Vec6<T>& a, double tolerance) {
  for (size_t i = 0; i < c.lineality.size(); ++i)
    if (dot_sign(a, c.lineality[i], tolerance) != 0) return static_cast<int>(i);
  return -1;
}

}  // namespace dd_detail

// Both halves of a cone that the hyperplane a . x = 0 cuts.
template <class T>
void split_cone(const Cone<T>& c, const Vec6<T>& a, Cone<T>& positive, Cone<T>& negative,
                double tolerance = 0) {
  using namespace dd_detail;
  const int l0 = lineality_off(c, a, tolerance);
  if (l0 >= 0) {
    lineality_half(c, a, static_cast<size_t>(l0), +1, positive);
    lineality_half(c, a, static_cast<size_t>(l0), -1, negative);
    return;
  }
  const SplitPlan<T> p = plan_split(c, a, tolerance);
  pointed_half(c, a, p, +1, positive);
  pointed_half(c, a, p, -1, negative);
}

// C ∩ {a . x >= 0} in place, for any a: a redundant halfspace changes
// nothing. Throws if the result would not be full-dimensional.
template <class T>
void add_halfspace(Cone<T>& c, const Vec6<T>& a, double tolerance = 0) {
  using namespace dd_detail;
  const int l0 = lineality_off(c, a, tolerance);
  Cone<T> out;
  if (l0 >= 0) {
    lineality_half(c, a, static_cast<size_t>(l0), +1, out);
  } else {
    const Side s = classify(c, a, tolerance);
    if (s == Side::Positive) return;  // redundant
    if (s == Side::Negative)
      throw std::invalid_argument("the halfspace leaves a lower-dimensional cone");
    const SplitPlan<T> p = plan_split(c, a, tolerance);
    pointed_half(c, a, p, +1, out);
  }
  c = std::move(out);
}

// Pairs of rays that span a 2-face (an edge of the projective polytope).
template <class T>
std::vector<std::pair<int, int>> ray_edges(const Cone<T>& c) {
  std::vector<std::pair<int, int>> out;
  const int n = static_cast<int>(c.rays.size());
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
