// Comparing a cone of ours with one another library computed, in a form
// independent of the generators either picked (see reference_dd.hpp).
#include "reference/reference_dd.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <sstream>
#include <stdexcept>

namespace psp::test {

namespace {

constexpr size_t kShown = 8;  // list at most this many items per difference

Rat dot_rat(const Vec6<Rat>& a, const Vec6<Rat>& b) {
  Rat s = 0;
  for (int k = 0; k < 6; ++k) s += a[k] * b[k];
  return s;
}

Vec6<Rat> to_rat(const Vec6<Int>& v) {
  Vec6<Rat> r;
  for (int k = 0; k < 6; ++k) r[k] = Rat(v[k]);
  return r;
}

bool all_zero(const Vec6<Int>& v) {
  return std::all_of(v.begin(), v.end(), [](const Int& c) { return c == 0; });
}

Vec6<Int> primitive_copy(Vec6<Int> v) {
  make_primitive(v);
  return v;
}

void list_vectors(std::ostringstream& out, const char* title, const std::vector<Vec6<Int>>& vs) {
  out << "  " << title << " (" << vs.size() << "):\n";
  for (size_t i = 0; i < vs.size(); ++i) out << "    [" << i << "] " << vec_string(vs[i]) << "\n";
}

// Lists at most kShown indices with their vectors.
void list_some(std::ostringstream& out, const char* title, const std::vector<int>& which,
               const std::vector<Vec6<Int>>& vs) {
  if (which.empty()) return;
  out << "  " << which.size() << " " << title << ":";
  for (size_t k = 0; k < which.size() && k < kShown; ++k)
    out << " [" << which[k] << "] " << vec_string(vs[static_cast<size_t>(which[k])]);
  if (which.size() > kShown) out << " ...";
  out << "\n";
}

}  // namespace

// Fraction-free (Bareiss) elimination: every division is exact.
int rank_of(const std::vector<Vec6<Int>>& vectors) {
  std::vector<Vec6<Int>> m = vectors;
  const size_t rows = m.size();
  Int previous = 1, t;
  size_t rank = 0;
  for (int col = 0; col < 6 && rank < rows; ++col) {
    size_t pivot = rank;
    while (pivot < rows && sgn(m[pivot][col]) == 0) ++pivot;
    if (pivot == rows) continue;
    std::swap(m[pivot], m[rank]);
    const Vec6<Int>& p = m[rank];
    for (size_t r = rank + 1; r < rows; ++r) {
      Vec6<Int>& row = m[r];
      for (int k = col + 1; k < 6; ++k) {
        mpz_mul(t.get_mpz_t(), row[k].get_mpz_t(), p[col].get_mpz_t());
        mpz_submul(t.get_mpz_t(), row[col].get_mpz_t(), p[k].get_mpz_t());
        mpz_divexact(row[k].get_mpz_t(), t.get_mpz_t(), previous.get_mpz_t());
      }
      row[col] = 0;
    }
    previous = p[col];
    ++rank;
  }
  return static_cast<int>(rank);
}

Vec6<Int> primitive_of(const Vec6<Rat>& v) { return primitive_integer_multiple(v); }

ComplementProjection::ComplementProjection(const std::vector<Vec6<Int>>& basis) {
  for (const auto& b : basis) {
    Vec6<Rat> w = to_rat(b);
    for (size_t k = 0; k < orthogonal_.size(); ++k) {
      const Rat c = dot_rat(w, orthogonal_[k]) / norm2_[k];
      for (int i = 0; i < 6; ++i) w[i] -= c * orthogonal_[k][i];
    }
    const Rat n2 = dot_rat(w, w);
    if (n2 == 0) continue;  // dependent: adds nothing to the span
    orthogonal_.push_back(w);
    norm2_.push_back(n2);
  }
}

Vec6<Int> ComplementProjection::canonical(const Vec6<Int>& v) const {
  Vec6<Rat> w = to_rat(v);
  for (size_t k = 0; k < orthogonal_.size(); ++k) {
    const Rat c = dot_rat(w, orthogonal_[k]) / norm2_[k];
    for (int i = 0; i < 6; ++i) w[i] -= c * orthogonal_[k][i];
  }
  return primitive_of(w);
}

std::string vec_string(const Vec6<Int>& v) {
  std::string s = "(";
  for (int k = 0; k < 6; ++k) {
    if (k) s += ", ";
    s += v[k].get_str();
  }
  return s + ")";
}

std::string describe_constraints(const std::vector<Vec6<Int>>& constraints) {
  std::ostringstream out;
  out << constraints.size() << " constraints a . x >= 0:\n";
  for (size_t i = 0; i < constraints.size(); ++i)
    out << "  a" << i << " = " << vec_string(constraints[i]) << "\n";
  return out.str();
}

OurCone view_of(const Cone<Int>& c) {
  OurCone v;
  v.facets = c.facets();
  v.lineality = c.lineality;
  v.rays = c.rays();
  v.tight = c.tight;
  v.edges = ray_edges(c);
  return v;
}

std::string compare_cones(const Cone<Int>& ours, const ReferenceCone& ref) {
  return compare_cones(view_of(ours), ref);
}

std::string compare_facets(const Cone<Int>& ours, const ReferenceCone& ref) {
  return compare_facets(view_of(ours), ref);
}

std::string compare_cones(const OurCone& ours, const ReferenceCone& ref) {
  std::ostringstream out;

  // The lineality space: same dimension, same span.
  const int ours_dim = static_cast<int>(ours.lineality.size());
  const int ref_dim = static_cast<int>(ref.lineality.size());
  const int ours_rank = rank_of(ours.lineality), ref_rank = rank_of(ref.lineality);
  std::vector<Vec6<Int>> both = ours.lineality;
  both.insert(both.end(), ref.lineality.begin(), ref.lineality.end());
  const int both_rank = rank_of(both);
  if (ours_dim != ref_dim)
    out << "lineality dimension differs: ours " << ours_dim << ", reference " << ref_dim << "\n";
  if (ours_rank != ours_dim)
    out << "our " << ours_dim << " lineality vectors are dependent (rank " << ours_rank << ")\n";
  if (ref_rank != ref_dim)
    out << "the reference's " << ref_dim << " lineality vectors are dependent (rank " << ref_rank
        << ")\n";
  if (ours_rank == ref_rank && both_rank != ours_rank)
    out << "lineality spans differ (rank " << ours_rank << " each, " << both_rank
        << " together)\n";
  if (!out.str().empty()) {
    list_vectors(out, "our lineality", ours.lineality);
    list_vectors(out, "reference lineality", ref.lineality);
    return out.str();
  }

  // The rays modulo the lineality space, as sets.
  if (ours.tight.size() != ours.rays.size())
    out << "our cone has " << ours.rays.size() << " rays but " << ours.tight.size()
        << " tight sets\n";
  const ComplementProjection project(ref.lineality);
  auto canonical_all = [&](const std::vector<Vec6<Int>>& rays, const char* who,
                           std::map<Vec6<Int>, int>& index) {
    std::vector<Vec6<Int>> c;
    for (size_t i = 0; i < rays.size(); ++i) {
      c.push_back(project.canonical(rays[i]));
      if (all_zero(c.back())) {
        out << who << " ray [" << i << "] " << vec_string(rays[i])
            << " lies in the lineality space\n";
        continue;
      }
      const auto ins = index.emplace(c.back(), static_cast<int>(i));
      if (!ins.second)
        out << who << " rays [" << ins.first->second << "] and [" << i
            << "] are the same modulo the lineality space: " << vec_string(c.back()) << "\n";
    }
    return c;
  };
  std::map<Vec6<Int>, int> ours_index, ref_index;
  const std::vector<Vec6<Int>> ours_c = canonical_all(ours.rays, "our", ours_index);
  const std::vector<Vec6<Int>> ref_c = canonical_all(ref.rays, "the reference's", ref_index);
  std::vector<int> match(ours_c.size(), -1), extra, missing;
  for (size_t i = 0; i < ours_c.size(); ++i) {
    const auto it = ref_index.find(ours_c[i]);
    if (it != ref_index.end()) match[i] = it->second;
    else extra.push_back(static_cast<int>(i));
  }
  for (size_t j = 0; j < ref_c.size(); ++j)
    if (ours_index.find(ref_c[j]) == ours_index.end()) missing.push_back(static_cast<int>(j));
  if (!extra.empty() || !missing.empty() || ours_c.size() != ref_c.size()) {
    out << "extreme rays modulo the lineality space differ: ours " << ours_c.size()
        << ", reference " << ref_c.size() << " (projected onto the complement of the "
        << "lineality space, primitive)\n";
    list_some(out, "of ours not in the reference", extra, ours_c);
    list_some(out, "of the reference missing from ours", missing, ref_c);
  }
  if (!out.str().empty() || !ref.has_edges) return out.str();

  // The edges, through the matching of the rays.
  std::set<std::pair<int, int>> ours_edges;
  for (const auto& e : ours.edges) {
    const int n = static_cast<int>(match.size());
    if (e.first < 0 || e.second < 0 || e.first >= n || e.second >= n || e.first == e.second) {
      out << "our edge (" << e.first << "," << e.second << ") is not a pair of our rays\n";
      continue;
    }
    int a = match[static_cast<size_t>(e.first)], b = match[static_cast<size_t>(e.second)];
    if (a > b) std::swap(a, b);
    ours_edges.emplace(a, b);
  }
  std::vector<std::pair<int, int>> only_ours, only_ref;
  std::set_difference(ours_edges.begin(), ours_edges.end(), ref.edges.begin(), ref.edges.end(),
                      std::back_inserter(only_ours));
  std::set_difference(ref.edges.begin(), ref.edges.end(), ours_edges.begin(), ours_edges.end(),
                      std::back_inserter(only_ref));
  if (!only_ours.empty() || !only_ref.empty() || !out.str().empty()) {
    std::vector<int> ref_of_ours(ref_c.size(), -1);
    for (size_t i = 0; i < match.size(); ++i)
      ref_of_ours[static_cast<size_t>(match[i])] = static_cast<int>(i);
    out << "edges differ: ours " << ours_edges.size() << ", reference " << ref.edges.size()
        << " (pairs of reference ray indices; ours in braces)\n";
    auto show = [&](const char* title, const std::vector<std::pair<int, int>>& es) {
      if (es.empty()) return;
      out << "  " << es.size() << " " << title << ":";
      for (size_t k = 0; k < es.size() && k < kShown; ++k)
        out << " (" << es[k].first << "," << es[k].second << "){"
            << ref_of_ours[static_cast<size_t>(es[k].first)] << ","
            << ref_of_ours[static_cast<size_t>(es[k].second)] << "}";
      if (es.size() > kShown) out << " ...";
      out << "\n";
    };
    show("only in ours", only_ours);
    show("only in the reference", only_ref);
    list_vectors(out, "reference rays (projected)", ref_c);
  }
  return out.str();
}

void set_facets_from_generators(ReferenceCone& ref, const std::vector<Vec6<Int>>& constraints) {
  ref.facets.clear();
  for (size_t k = 0; k < constraints.size(); ++k) {
    const Vec6<Int>& a = constraints[k];
    if (all_zero(a)) continue;
    std::vector<Vec6<Int>> span = ref.lineality;
    bool valid = true;
    for (const auto& l : ref.lineality) valid = valid && sgn(dot(a, l)) == 0;
    for (const auto& r : ref.rays) {
      const int s = sgn(dot(a, r));
      valid = valid && s >= 0;
      if (s == 0) span.push_back(r);
    }
    if (!valid)
      throw std::runtime_error("constraint a" + std::to_string(k) + " " + vec_string(a) +
                               " is violated by a generator of the reference cone");
    // A facet: the zero set spans a hyperplane together with the lineality space.
    if (span.size() >= 5 && rank_of(span) == 5)
      ref.facets.insert(primitive_copy(a));
  }
  ref.has_facets = true;
}

std::string compare_facets(const OurCone& ours, const ReferenceCone& ref) {
  if (!ref.has_facets) throw std::logic_error("compare_facets: the reference has no facets");
  std::ostringstream out;
  const std::set<Vec6<Int>>& ref_facets = ref.facets;
  std::set<Vec6<Int>> ours_facets;
  for (size_t f = 0; f < ours.facets.size(); ++f)
    if (!ours_facets.insert(primitive_copy(ours.facets[f])).second)
      out << "our facet [" << f << "] " << vec_string(ours.facets[f]) << " is listed twice\n";
  std::vector<Vec6<Int>> only_ours, only_ref;
  std::set_difference(ours_facets.begin(), ours_facets.end(), ref_facets.begin(),
                      ref_facets.end(), std::back_inserter(only_ours));
  std::set_difference(ref_facets.begin(), ref_facets.end(), ours_facets.begin(),
                      ours_facets.end(), std::back_inserter(only_ref));
  if (!only_ours.empty() || !only_ref.empty()) {
    out << "facets differ: ours " << ours_facets.size() << ", reference " << ref_facets.size()
        << "\n";
    if (!only_ours.empty())
      list_vectors(out, "ours only (not a facet by the reference)", only_ours);
    if (!only_ref.empty()) list_vectors(out, "the reference's only", only_ref);
  }
  // Our tight sets are what the facets say.
  for (size_t f = 0; f < ours.facets.size(); ++f)
    for (const auto& l : ours.lineality)
      if (sgn(dot(ours.facets[f], l)) != 0)
        out << "our facet [" << f << "] does not vanish on lineality vector " << vec_string(l)
            << "\n";
  for (size_t i = 0; i < ours.rays.size() && i < ours.tight.size(); ++i) {
    FacetSet expected;
    for (size_t f = 0; f < ours.facets.size(); ++f)
      if (sgn(dot(ours.facets[f], ours.rays[i])) == 0) expected.set(static_cast<int>(f));
    if (!(expected == ours.tight[i])) {
      out << "our tight set of ray [" << i << "] " << vec_string(ours.rays[i])
          << " is not the set of facets vanishing there:";
      for (size_t f = 0; f < ours.facets.size(); ++f) {
        const int fi = static_cast<int>(f);
        const bool e = expected.test(fi), t = ours.tight[i].test(fi);
        if (e != t) out << " facet " << f << (e ? " missing" : " extra");
      }
      out << "\n";
    }
  }
  return out.str();
}

}  // namespace psp::test
