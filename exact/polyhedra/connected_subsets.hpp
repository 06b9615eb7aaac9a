// Enumerates every connected vertex subset of a small graph, each exactly
// once, up to a size limit (Wernicke's ESU algorithm).
#pragma once

#include <vector>

namespace psp {

// visit(subset) returns true to stop the enumeration. Returns true if stopped.
// The extension lists of the open recursion levels live end to end in one
// buffer reserved up front (at most n entries per level), so the enumeration
// allocates three vectors per call, none per subset.
template <class Visit>
bool for_each_connected_subset(const std::vector<std::vector<int>>& adjacency, int max_size,
                               Visit&& visit) {
  const int n = static_cast<int>(adjacency.size());
  std::vector<int> subset;
  subset.reserve(static_cast<size_t>(max_size > 0 ? max_size : 1));
  // near_count[u]: how many subset vertices u equals or neighbours.
  std::vector<int> near_count(static_cast<size_t>(n), 0);
  std::vector<int> pool;  // pool[begin, end): a level's extension list
  pool.reserve(static_cast<size_t>(n) * static_cast<size_t>(max_size + 2));
  auto mark = [&](int w, int d) {
    near_count[static_cast<size_t>(w)] += d;
    for (int u : adjacency[static_cast<size_t>(w)]) near_count[static_cast<size_t>(u)] += d;
  };
  auto extend = [&](auto& self, size_t begin, size_t end, int root) -> bool {
    if (visit(static_cast<const std::vector<int>&>(subset))) return true;
    if (static_cast<int>(subset.size()) >= max_size) return false;
    while (end > begin) {
      const int w = pool[--end];
      // The next level's list: what is left of this one, then the exclusive
      // neighbours of w (> root, not in or next to the subset).
      const size_t next_begin = pool.size();
      for (size_t i = begin; i < end; ++i) pool.push_back(pool[i]);
      for (int u : adjacency[static_cast<size_t>(w)])
        if (u > root && near_count[static_cast<size_t>(u)] == 0) pool.push_back(u);
      const size_t next_end = pool.size();
      subset.push_back(w);
      mark(w, +1);
      const bool stop = self(self, next_begin, next_end, root);
      mark(w, -1);
      subset.pop_back();
      pool.resize(next_begin);
      if (stop) return true;
    }
    return false;
  };
  for (int v = 0; v < n; ++v) {
    subset.assign(1, v);
    mark(v, +1);
    pool.clear();
    for (int u : adjacency[static_cast<size_t>(v)])
      if (u > v) pool.push_back(u);
    const bool stop = extend(extend, 0, pool.size(), v);
    mark(v, -1);
    if (stop) return true;
  }
  return false;
}

}  // namespace psp
