// cddlib's exact (GMP rational) double description as a reference for ours.
//
// This translation unit alone is compiled with -DGMPRATIONAL (see
// tests/CMakeLists.txt): that makes cdd's number type mpq_t, matching
// libcddgmp. No cdd type leaks into reference_dd.hpp.
#include "reference/reference_dd.hpp"

#ifndef GMPRATIONAL
#error "reference_cdd.cpp needs -DGMPRATIONAL (cddlib's GMP rational build, libcddgmp)"
#endif

#include <setoper.h>
#include <cdd.h>

#include <algorithm>
#include <memory>
#include <stdexcept>
#include <string>

namespace psp::test {

namespace {

struct CddGlobals {
  CddGlobals() { dd_set_global_constants(); }
  ~CddGlobals() { dd_free_global_constants(); }
};

struct FreeMatrix {
  void operator()(dd_MatrixPtr m) const { dd_FreeMatrix(m); }
};
struct FreePolyhedra {
  void operator()(dd_PolyhedraPtr p) const { dd_FreePolyhedra(p); }
};
struct FreeSetFamily {
  void operator()(dd_SetFamilyPtr f) const { dd_FreeSetFamily(f); }
};
using Matrix = std::unique_ptr<dd_MatrixType, FreeMatrix>;
using Polyhedra = std::unique_ptr<dd_PolyhedraType, FreePolyhedra>;
using SetFamily = std::unique_ptr<dd_SetFamilyType, FreeSetFamily>;

struct CddOutput {
  Polyhedra poly;
  Matrix generators;
  SetFamily adjacency;
};

// The inequality matrix with rows [0, a] (a . x >= 0), constraints repeated
// cyclically up to `rows` rows (a repeated row changes nothing).
CddOutput run_cdd(const std::vector<Vec6<Int>>& constraints, size_t rows) {
  Matrix m(dd_CreateMatrix(static_cast<dd_rowrange>(rows), 7));
  for (size_t i = 0; i < rows; ++i) {
    const Vec6<Int>& a = constraints[i % constraints.size()];
    mpq_set_si(m->matrix[i][0], 0, 1);
    for (int j = 0; j < 6; ++j) mpq_set_z(m->matrix[i][j + 1], a[j].get_mpz_t());
  }
  m->representation = dd_Inequality;
  m->numbtype = dd_Rational;
  dd_ErrorType err = dd_NoError;
  CddOutput out;
  out.poly.reset(dd_DDMatrix2Poly(m.get(), &err));
  if (err != dd_NoError || !out.poly)
    throw std::runtime_error("cddlib: dd_DDMatrix2Poly failed with dd_ErrorType " +
                             std::to_string(static_cast<int>(err)));
  out.generators.reset(dd_CopyGenerators(out.poly.get()));
  out.adjacency.reset(dd_CopyAdjacency(out.poly.get()));
  if (!out.generators) throw std::runtime_error("cddlib: dd_CopyGenerators returned nothing");
  return out;
}

}  // namespace

void cdd_initialise() { static CddGlobals globals; }

ReferenceCone cdd_cone(const std::vector<Vec6<Int>>& constraints) {
  if (constraints.empty())
    throw std::invalid_argument("cdd_cone: no constraints (the cone is all of R^6)");
  cdd_initialise();
  CddOutput r = run_cdd(constraints, constraints.size());
  // cddlib 0.94m leaves the adjacency empty when the cone is complete right
  // after its initial basis (few rows, e.g. a simplicial cone): dd_DDMain,
  // which records the generator count, never runs. Repeating rows until
  // there are more than 7 (the columns) makes it run; the cone is the same.
  if (!r.adjacency || r.adjacency->famsize != r.generators->rowsize)
    r = run_cdd(constraints, std::max<size_t>(constraints.size(), 8));
  const dd_MatrixPtr g = r.generators.get();
  if (g->colsize != 7) throw std::runtime_error("cddlib: generator matrix is not 7 wide");
  if (!r.adjacency || r.adjacency->famsize != g->rowsize)
    throw std::runtime_error("cddlib: adjacency does not match the generators");

  ReferenceCone out;
  std::vector<int> ray_of_row(static_cast<size_t>(g->rowsize), -1);
  for (dd_rowrange i = 0; i < g->rowsize; ++i) {
    Vec6<Rat> v;
    for (int j = 0; j < 6; ++j) v[j] = Rat(g->matrix[i][j + 1]);
    const bool zero = std::all_of(v.begin(), v.end(), [](const Rat& c) { return c == 0; });
    if (set_member(i + 1, g->linset)) {
      if (zero) throw std::runtime_error("cddlib: a zero lineality generator");
      out.lineality.push_back(primitive_of(v));
    } else if (mpq_sgn(g->matrix[i][0]) != 0) {
      // A vertex: for a cone through the origin only the origin itself.
      if (!zero) throw std::runtime_error("cddlib: a vertex other than the origin");
    } else {
      if (zero) throw std::runtime_error("cddlib: a zero ray");
      ray_of_row[static_cast<size_t>(i)] = static_cast<int>(out.rays.size());
      out.rays.push_back(primitive_of(v));
    }
  }
  // Adjacency among the rays (cdd's sets are 1-based; lineality generators
  // are adjacent to everything and the origin vertex is not a ray).
  const dd_SetFamilyPtr adj = r.adjacency.get();
  for (dd_bigrange i = 0; i < adj->famsize; ++i) {
    const int a = ray_of_row[static_cast<size_t>(i)];
    if (a < 0) continue;
    for (dd_bigrange k = 1; k <= adj->setsize; ++k) {
      if (!set_member(k, adj->set[i])) continue;
      if (k > g->rowsize) break;
      const int b = ray_of_row[static_cast<size_t>(k - 1)];
      if (b < 0 || b == a) continue;
      out.edges.emplace(std::min(a, b), std::max(a, b));
    }
  }
  set_facets_from_generators(out, constraints);
  return out;
}

}  // namespace psp::test
