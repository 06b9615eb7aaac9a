// The theorem checker (issue 6): each claim the paper or our code relies on,
// tested exactly on generated instances. `psp theorem NAME` prints the
// counts it verified, or a counterexample with a certificate the checker
// accepts. proofs-notes/ proves or refutes each one.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace psp {

struct TheoremOptions {
  int scenes = 10;          // scenes per n (seeds seed..seed+scenes-1)
  int max_n = 4;            // triangles per scene, 1..max_n
  std::uint64_t seed = 1;
  long trials = 50000;      // adversarial cones (skeleton-lemma)
  int lines = 400;          // sampled lines per scene
  std::string out = "theorem-output";  // where counterexamples go
  std::function<void(double, const std::string&)> progress;  // fraction done, what
};

struct TheoremResult {
  std::string name;
  bool holds = true;              // false: refuted (a counterexample is given)
  std::vector<std::string> lines;  // what was verified, or the counterexample
  std::string counterexample;     // a file the checker accepts, when refuted
  bool counterexample_verified = false;  // the independent checker accepted it
};

struct TheoremInfo {
  std::string name, claim, note;
  bool expected_to_hold = true;  // what the note proves; false: the note refutes it
  TheoremResult (*run)(const TheoremOptions&) = nullptr;
};

const std::vector<TheoremInfo>& theorems();
// The visible-polygon-per-cell counterexample files (a scene with its window
// comment, two JSON lines {"line": ["px", ..., "qz"]}), checked with side
// signs and exact 3-D ray shooting only: true when both lines cross the
// window, share one strict sign vector against all edge lines and see
// different polygons.
bool verify_cell_counterexample(const std::string& scene_file, const std::string& lines_file);

// Throws std::invalid_argument for an unknown name.
TheoremResult run_theorem(const std::string& name, const TheoremOptions& o);

}  // namespace psp
