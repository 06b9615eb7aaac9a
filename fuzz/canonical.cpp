#include "fuzz/canonical.hpp"

#include "checker/structure.hpp"

#include <algorithm>
#include <set>
#include <sstream>

namespace psp::fuzz {

namespace {

// The separator as its unordered pair and primitive normal, first below.
std::string separator_meaning(const check::TreeFile::Separator& s) {
  Vec6<Rat> r{s.n[0], s.n[1], s.n[2], 0, 0, 0};
  if (s.first > s.second)
    for (auto& x : r) x = -x;
  Vec6<Int> n = primitive_integer_multiple(r);
  std::ostringstream o;
  o << std::min(s.first, s.second) << '/' << std::max(s.first, s.second) << '/' << n[0] << ',' << n[1] << ',' << n[2];
  return o.str();
}

}  // namespace

std::optional<std::string> tree_meaning(const check::TreeFile& t, bool with_records) {
  if (check::structure_defect(t)) return std::nullopt;
  std::ostringstream o;
  // The header's meaning is its corners (a window's line or a source line
  // with repeated or collinear vertices that read as the same corners).
  o << "header " << to_string(t.source) << " lines " << t.lines << " trim " << t.trim << '\n';
  std::vector<std::string> seps;
  for (const auto& s : t.separators) seps.push_back(separator_meaning(s));
  std::set<std::string> table(seps.begin(), seps.end());
  o << "separators";
  for (const auto& s : table) o << ' ' << s;
  o << '\n';
  std::vector<long> stack{0};
  while (!stack.empty()) {
    const long v = stack.back();
    stack.pop_back();
    const auto& n = t.nodes[static_cast<size_t>(v)];
    if (n.split >= 0) {
      o << "i " << (n.split < t.lines ? "line " + std::to_string(n.split)
                                       : "sep " + seps[static_cast<size_t>(n.split - t.lines)]);
      stack.push_back(n.neg);
      stack.push_back(n.pos);  // positive first in pre-order
    } else {
      o << "l " << n.emptiness;
      for (const auto& [p, d] : n.stabs) o << ' ' << p << (d > 0 ? '+' : '-');
    }
    if (auto it = t.records.find(v); with_records && it != t.records.end())
      for (const auto& [line, side] : it->second) o << " r" << line << (side > 0 ? '+' : '-');
    o << '\n';
  }
  return o.str();
}

std::optional<std::string> tree_meaning(const std::string& text, bool with_records) {
  std::istringstream in(text);
  try {
    return tree_meaning(check::read_tree_file(in, "tree"), with_records);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool has_records(const std::string& text) {
  std::istringstream in(text);
  try {
    return check::read_tree_file(in, "tree").has_records;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace psp::fuzz

namespace psp::fuzz {

std::string trim_named(const std::string& text) {
  std::istringstream in(text);
  try {
    return check::read_tree_file(in, "tree").trim;
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace psp::fuzz
