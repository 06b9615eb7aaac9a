#include "checker/structure.hpp"

#include <vector>

namespace psp::check {

std::optional<std::string> structure_defect(const TreeFile& t) {
  const long n = static_cast<long>(t.nodes.size());
  if (n == 0) return "the tree has no nodes";
  std::vector<long> parent(static_cast<size_t>(n), -2);  // -2: not reached yet
  std::vector<long> stack{0};
  parent[0] = -1;
  long reached = 1;
  while (!stack.empty()) {
    const long v = stack.back();
    stack.pop_back();
    const auto& node = t.nodes[static_cast<size_t>(v)];
    if (!node.seen) return "node " + std::to_string(v) + " is not given";
    if (node.split < 0) continue;
    for (const long c : {node.pos, node.neg}) {
      if (c < 0 || c >= n) return "node " + std::to_string(v) + " has a child " + std::to_string(c) + " out of range";
      if (parent[static_cast<size_t>(c)] != -2)
        return "node " + std::to_string(c) + " is reached twice (from node " +
               std::to_string(parent[static_cast<size_t>(c)] < 0 ? 0 : parent[static_cast<size_t>(c)]) +
               " and from node " + std::to_string(v) + "): the file is not a tree";
      parent[static_cast<size_t>(c)] = v;
      ++reached;
      stack.push_back(c);
    }
  }
  if (reached != n)
    for (long v = 0; v < n; ++v)
      if (parent[static_cast<size_t>(v)] == -2)
        return "node " + std::to_string(v) + " is not reached from the root (" + std::to_string(n - reached) +
               " unreachable nodes)";
  return std::nullopt;
}

}  // namespace psp::check
