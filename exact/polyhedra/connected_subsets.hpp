// Enumerates every connected vertex subset of a small graph, each exactly
// once, up to a size limit (Wernicke's ESU algorithm).
#pragma once

#include <functional>
#include <vector>

namespace psp {

// visit(subset) returns true to stop the enumeration. Returns true if stopped.
inline bool for_each_connected_subset(const std::vector<std::vector<int>>& adjacency,
                                      int max_size,
                                      const std::function<bool(const std::vector<int>&)>& visit) {
  const int n = static_cast<int>(adjacency.size());
  std::vector<int> subset;
  // near_count[u]: how many subset vertices u equals or neighbours.
  std::vector<int> near_count(static_cast<size_t>(n), 0);
  std::function<bool(std::vector<int>, int)> extend = [&](std::vector<int> ext, int root) {
    if (visit(subset)) return true;
    if (static_cast<int>(subset.size()) >= max_size) return false;
    while (!ext.empty()) {
      const int w = ext.back();
      ext.pop_back();
      // Exclusive neighbours of w: > root, not in or next to the subset.
      std::vector<int> next = ext;
      for (int u : adjacency[static_cast<size_t>(w)])
        if (u > root && near_count[static_cast<size_t>(u)] == 0) next.push_back(u);
      subset.push_back(w);
      ++near_count[static_cast<size_t>(w)];
      for (int u : adjacency[static_cast<size_t>(w)]) ++near_count[static_cast<size_t>(u)];
      const bool stop = extend(std::move(next), root);
      for (int u : adjacency[static_cast<size_t>(w)]) --near_count[static_cast<size_t>(u)];
      --near_count[static_cast<size_t>(w)];
      subset.pop_back();
      if (stop) return true;
    }
    return false;
  };
  for (int v = 0; v < n; ++v) {
    subset.assign(1, v);
    ++near_count[static_cast<size_t>(v)];
    for (int u : adjacency[static_cast<size_t>(v)]) ++near_count[static_cast<size_t>(u)];
    std::vector<int> ext;
    for (int u : adjacency[static_cast<size_t>(v)])
      if (u > v) ext.push_back(u);
    const bool stop = extend(std::move(ext), v);
    for (int u : adjacency[static_cast<size_t>(v)]) --near_count[static_cast<size_t>(u)];
    --near_count[static_cast<size_t>(v)];
    if (stop) return true;
  }
  return false;
}

}  // namespace psp
