// The query campaign (fuzz/query_fuzz.hpp) finds nothing on the library as
// it is, and its sampler has the power to contradict a wrong HIDDEN: it
// confirms nearly every VISIBLE answer by a clear sampled segment.
#include "fuzz/query_fuzz.hpp"

#include <catch2/catch.hpp>

using namespace psp::fuzz;

TEST_CASE("query fuzz: no findings, and the sampler confirms VISIBLE answers", "[fuzz][visible]") {
  QueryFuzzOptions o;
  o.seed = 7;
  o.max_cases = 48;
  o.seconds = 600;
  const QueryFuzzReport r = query_fuzz(o);
  for (const auto& f : r.findings) FAIL_CHECK(f.kind << ": " << f.what);
  CHECK(r.cases == 48);
  CHECK(r.visible > 20);
  CHECK(r.hidden > 10);
  CHECK(r.known >= 12);
  // The crossing walls' family: certificates that cut target faces, verified.
  CHECK(r.cut_certificates > 0);
  // The ties' family: lines blocked by polygons in the target's plane.
  CHECK(r.tie_certificates > 0);
  // A HIDDEN answer is contradicted when a sample is clear; on VISIBLE
  // answers the same sampler finds one nearly always.
  CHECK(r.visible_sampled * 10 >= r.visible * 8);
}
