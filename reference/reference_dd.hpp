// Cross-checks of our double description (exact/polyhedra/cone.hpp) against
// established exact libraries: cddlib's GMP rational double description
// (reference_cdd.cpp) and, in the benchmark, the Parma Polyhedra Library.
//
// A cone is compared in a form that does not depend on how a library picks
// its generators: the lineality space as a span (exact rank tests), and the
// extreme rays modulo it, each projected onto the orthogonal complement of
// the lineality space with exact rationals and made a primitive integer
// vector (reference_dd_compare.cpp).
#pragma once

#include "exact/polyhedra/cone.hpp"
#include "exact/core/numbers.hpp"
#include "exact/core/plucker.hpp"

#include <set>
#include <string>
#include <utility>
#include <vector>

namespace psp::test {

// A cone {x : a . x >= 0 for every constraint a} of R^6 as another library
// computed it.
struct ReferenceCone {
  std::vector<Vec6<Int>> lineality;  // a basis of the lineality space
  std::vector<Vec6<Int>> rays;       // extreme rays modulo it, primitive integer
  std::set<std::pair<int, int>> edges;  // (i, j), i < j: rays[i], rays[j] span a 2-face
  bool has_edges = true;             // false when the library gave no adjacency
  // The facets (primitive, each once): the constraints whose zero set on the
  // generators spans a hyperplane (set_facets_from_generators).
  std::set<Vec6<Int>> facets;
  bool has_facets = false;
};

// Fills ref.facets from the constraints and ref's generators. Throws
// std::runtime_error if a generator violates a constraint.
void set_facets_from_generators(ReferenceCone& ref, const std::vector<Vec6<Int>>& constraints);

// cddlib (GMP rationals): dd_DDMatrix2Poly on the rows [0, a], then
// dd_CopyGenerators and dd_CopyAdjacency; the facets follow from the
// generators (set_facets_from_generators). Throws std::runtime_error when cdd
// reports an error or its output is not what a full-dimensional cone gives.
ReferenceCone cdd_cone(const std::vector<Vec6<Int>>& constraints);

// Sets cddlib's global constants once per process (and frees them at exit).
// cdd_cone calls it; other code that calls cddlib directly must too.
void cdd_initialise();

// Our cone as plain vectors, read through Cone<Int>'s public interface in
// one place (view_of), so the comparisons do not depend on how Cone stores
// its vectors. The tests also alter views to check that a comparison fails.
struct OurCone {
  std::vector<Vec6<Int>> facets;
  std::vector<Vec6<Int>> lineality;
  std::vector<Vec6<Int>> rays;
  std::vector<FacetSet> tight;              // tight[i]: indices into facets
  std::vector<std::pair<int, int>> edges;   // psp::ray_edges, indices into rays
};
OurCone view_of(const Cone<Int>& c);

// "" when `ours` and `ref` are the same cone: the same lineality space, the
// same extreme rays modulo it and, when ref has them, the same edges.
// Otherwise a readable description of what differs.
std::string compare_cones(const OurCone& ours, const ReferenceCone& ref);
std::string compare_cones(const Cone<Int>& ours, const ReferenceCone& ref);

// "" when ours.facets are exactly ref.facets (duplicates and positive
// multiples would count once), each vanishes on our lineality space, and each
// ours.tight[i] is exactly the set of ours.facets vanishing at ours.rays[i].
// Needs ref.has_facets.
std::string compare_facets(const OurCone& ours, const ReferenceCone& ref);
std::string compare_facets(const Cone<Int>& ours, const ReferenceCone& ref);

// ---- Shared exact helpers (reference_dd_compare.cpp) ----

// Rank of a set of vectors (exact).
int rank_of(const std::vector<Vec6<Int>>& vectors);

// The primitive integer vector that is a positive multiple of v (v != 0).
Vec6<Int> primitive_of(const Vec6<Rat>& v);

// Orthogonal projection onto the orthogonal complement of span(basis).
class ComplementProjection {
 public:
  explicit ComplementProjection(const std::vector<Vec6<Int>>& basis);
  // The projection of v, as a primitive integer vector (zero if v lies in
  // the span).
  Vec6<Int> canonical(const Vec6<Int>& v) const;

 private:
  std::vector<Vec6<Rat>> orthogonal_;  // Gram-Schmidt basis of the span
  std::vector<Rat> norm2_;
};

std::string vec_string(const Vec6<Int>& v);  // "(a, b, c, d, e, f)"

// The constraints one per line, for failure messages a person can replay.
std::string describe_constraints(const std::vector<Vec6<Int>>& constraints);

}  // namespace psp::test
