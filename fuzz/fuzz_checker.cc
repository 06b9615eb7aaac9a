// libFuzzer target: the checker treats the tree and the certificate as
// hostile input. The first byte chooses a scene and trim
// (fuzz/oracle_cases.hpp); then the tree, a NUL, the certificate. Any
// REJECTED is fine; a crash, hang or leak is not, and neither is a VERIFIED
// tree whose meaning is not the solver's tree (the oracle: abort).
#include "checker/checker.hpp"
#include "fuzz/canonical.hpp"
#include "fuzz/oracle_cases.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const auto& cases = psp::fuzz::oracle_cases();
  const auto& c0 = cases[data[0] % cases.size()];
  if (!c0.solver.ok) return 0;
  const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);
  const auto cut = input.find('\0');
  const std::string tree_text = cut == std::string::npos ? std::string() : input.substr(0, cut);
  std::istringstream tree(tree_text);
  std::istringstream cert(cut == std::string::npos ? input : input.substr(cut + 1));
  const auto v = psp::check::check(c0.scene, tree, "fuzz.psptree", &cert, "fuzz.pspcert");
  if (v.verified) {
    // The solver's tree of the same scene in the trim the file names (a
    // renamed trim can still be a right tree: a CG tree with no empty leaf).
    const size_t scene = (data[0] % cases.size()) / 6 * 6;
    const psp::fuzz::OracleCase* want_case = nullptr;
    for (size_t k = scene; k < scene + 6 && k < cases.size(); ++k)
      if (psp::to_string(cases[k].trim) == psp::fuzz::trim_named(tree_text)) want_case = &cases[k];
    const auto m = psp::fuzz::tree_meaning(tree_text);
    bool right = want_case && m &&
                 *m == (psp::fuzz::has_records(tree_text) ? want_case->meaning : want_case->meaning_bare);
    if (!right && m) {  // another header, stated in both files: the solver's tree for it
      std::istringstream in(tree_text);
      const auto f = psp::check::read_tree_file(in, "tree");
      const auto c = psp::fuzz::certified_tree(c0.scene, f.source, psp::parse_trim(f.trim));
      right = c.ok && *m == psp::fuzz::tree_meaning(c.tree, f.has_records);
    }
    if (!right) {
      std::fprintf(stderr, "VERIFIED a tree that is not the solver's: %s\n", v.message.c_str());
      std::abort();
    }
  }
  return 0;
}
