// The fixed scenes and trims of the checker's libFuzzer target, with the
// meaning of the solver's tree for each: the target's oracle is "VERIFIED
// implies the parsed tree means the solver's tree" (issue 10). Shared with
// psp-attack --write-corpus, which writes the seed inputs.
#pragma once

#include "fuzz/certified.hpp"

#include <string>
#include <vector>

namespace psp::fuzz {

struct OracleCase {
  Scene scene;
  Window window;
  Trim trim;
  CertifiedTree solver;     // the solver's tree and certificate
  std::string meaning;      // tree_meaning(solver.tree)
  std::string meaning_bare; // the same without recorded sides
};

// One case per scene and trim (built once, on first use).
const std::vector<OracleCase>& oracle_cases();

// A fuzz input: one byte choosing the case, the tree, a NUL, the certificate.
std::string oracle_input(size_t k);

}  // namespace psp::fuzz
