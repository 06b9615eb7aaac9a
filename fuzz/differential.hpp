// The differential fuzzer (issue 5): build a scene exactly and in floating
// point and compare decision by decision; check the exact build against
// itself (filtered = unfiltered), its certificates and an oracle; count the
// degenerate incidences of the exact build.
//
// What counts (STYLE.md's rule for differential fuzzers):
//  * a float decision or tree that differs from the exact one is a FINDING;
//  * a failure of the exact build (filtered != exact, a certificate the
//    checker rejects, an oracle mismatch, an exception) is a BUG: exit 1.
#pragma once

#include "fuzz/families.hpp"

#include <functional>
#include <map>
#include <string>

namespace psp::fuzz {

struct DiffOptions {
  double tolerance = 1e-9;  // the float build's sign tolerance
  bool unfiltered = true;   // also build with GMP only and compare
  bool certify = true;      // certify the exact build and check it
  int oracle_lines = 200;   // random lines located and checked
};

struct Outcome {
  // The float build.
  bool float_error = false;        // it threw
  bool float_tree_differs = false;
  bool float_trim_differs = false;
  std::string first_difference;    // where (node path) and what
  long decisions = 0, differing_decisions = 0;
  // The exact build.
  std::string exact_failure;       // empty when none
  bool visibility_checked = false; // its CGV tree was certified and verified
  std::map<std::string, long> degenerate;  // kind -> count
  long nodes = 0;
  double exact_seconds = 0, float_seconds = 0;
};

Outcome run_scene(const FuzzScene& s, const DiffOptions& o);

// Removes polygons while `still(scene)` holds (greedy delta debugging).
Scene minimise(const Scene& s, const Window& w, const std::function<bool(const Scene&)>& still);

}  // namespace psp::fuzz
