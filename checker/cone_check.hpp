// Checking a cone file (PSPCONE 1.0, docs/cone-format.md): a cone of R^6 cut
// out by halfspaces of real lines, a real line claimed inside it, and the
// claim that its 1-skeleton misses the Grassmann quadric -- a counterexample
// to the paper's 1-skeleton lemma when both hold. Independent of the solver.
#pragma once

#include "checker/checker.hpp"

#include <istream>
#include <string>

namespace psp::check {

Verdict check_cone(std::istream& in, const std::string& name);

}  // namespace psp::check
