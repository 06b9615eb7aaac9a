#include "fuzz/oracle_cases.hpp"

#include "fuzz/canonical.hpp"

namespace psp::fuzz {

const std::vector<OracleCase>& oracle_cases() {
  static const std::vector<OracleCase> cases = [] {
    // one_above (a triangle), a pentagon whose first three vertices are
    // collinear behind a triangle (issue 10), and three stacked triangles.
    const std::pair<const char*, const char*> scenes[] = {
        {"OFF\n3 1 0\n1 1 3\n3 1 2\n2 3 4\n3 0 1 2\n", "0,0,4,4,0"},
        {"OFF\n8 2 0\n0 0 5\n2 0 5\n4 0 5\n4 4 5\n0 4 5\n1 1 2\n3 1 2\n2 3 2\n5 0 1 2 3 4\n3 5 6 7\n", "0,0,4,4,0"},
        {"OFF\n9 3 0\n0 0 2\n4 0 2\n0 4 2\n0 0 4\n4 0 4\n4 4 4\n4 4 6\n0 4 6\n4 0 6\n3 0 1 2\n3 3 4 5\n3 6 7 8\n",
         "0,0,4,4,0"},
    };
    std::vector<OracleCase> out;
    for (const auto& [off, window] : scenes)
      for (const Trim t : {Trim::None, Trim::C, Trim::G, Trim::CG, Trim::V, Trim::CGV}) {
        OracleCase c;
        c.scene = parse_off(off, "oracle.off");
        c.window = parse_window(window);
        c.trim = t;
        c.solver = certified_tree(c.scene, c.window, t);
        c.meaning = tree_meaning(c.solver.tree).value_or("");
        c.meaning_bare = tree_meaning(c.solver.tree, false).value_or("");
        out.push_back(std::move(c));
      }
    return out;
  }();
  return cases;
}

std::string oracle_input(size_t k) {
  const auto& c = oracle_cases()[k];
  return std::string(1, static_cast<char>(k)) + c.solver.tree + std::string(1, '\0') + c.solver.cert;
}

}  // namespace psp::fuzz
