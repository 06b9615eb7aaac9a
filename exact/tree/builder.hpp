// Building the tree: SPEC §3-§4, the paper's Fig. 4.
//
// Two builders produce the same tree from the same cut decisions:
//  * build_sequential is Fig. 4 literally: each line is inserted from the
//    root, passed to every child whose cone it cuts, and splits the leaves
//    it reaches. It recomputes cells along paths; it is the reference.
//  * build_depth_first grows one node at a time: a node receives the lines
//    that cut its parent (after the parent's split), in insertion order; the
//    first that cuts it becomes its split, the later ones that cut it go to
//    both children, the others are recorded. Which lines reach a node, and
//    in which order, is the same as in Fig. 4, so the tree is identical
//    (proofs-notes/depth-first-equals-fig4.md); only the cells on the
//    current path are alive, so memory stays small.
//
// Both are templates on an Engine that owns the cell representation and
// the cut test:
//   typename Engine::Cell;
//   Cell root(const PspTree&);
//   Side decide(Cell&, int line);                // cut, or which side
//   void split(const Cell&, int line, Cell& positive, Cell& negative);
//   void at_leaf(Cell&, PspTree&, int node);     // e.g. emptiness
//   size_t mark(); void rollback(size_t);         // scratch reuse on backtrack
//   void begin_node(int node);                    // before a node's tests
//   void end_node(Cell&, PspTree&, int node);     // after an internal node's subtree
//   bool leaf_cells_needed() const;               // does at_leaf look at the cell?
#pragma once

#include "exact/tree/tree.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace psp {

// Called now and then during a build: nodes so far and an estimate of the
// fraction done (the binary measure of the finished leaves).
using BuildProgress = std::function<void(long nodes, double fraction)>;

struct BuildTiming {
  double seconds = 0;
};

// Limits of one build (psp build --max-nodes, --time-limit): checked at every
// node the builder visits, so a build that exceeds one stops with
// BuildLimitExceeded soon after (a node's tests are the unit of work).
struct BuildBudget {
  long max_nodes = 0;  // 0: no limit
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  bool limited() const { return max_nodes > 0 || deadline != std::chrono::steady_clock::time_point::max(); }
};

class BuildLimitExceeded : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Fills every leaf's label from the recorded sides and splits on its path.
// Throws std::logic_error if some line's side is unknown at a leaf (which
// would mean a line was lost during insertion).
void compute_labels(PspTree& tree);

namespace detail {
inline std::int32_t add_children(PspTree& t, std::int32_t v, std::int32_t line) {
  const auto c0 = static_cast<std::int32_t>(t.nodes.size());
  t.nodes.emplace_back();
  t.nodes.emplace_back();
  Node& n = t.nodes[static_cast<size_t>(v)];
  n.split = line;
  n.child[0] = c0;
  n.child[1] = c0 + 1;
  for (int i = 0; i < 2; ++i) {
    Node& c = t.nodes[static_cast<size_t>(c0 + i)];
    c.parent = v;
    c.depth = n.depth + 1;
  }
  return c0;
}
}  // namespace detail

template <class Engine>
class DepthFirstBuilder {
 public:
  using Cell = typename Engine::Cell;
  // lazy_leaves: when a split's children receive no lines and the engine
  // does not look at leaf cells, the split's cells are not computed
  // (proofs-notes/skips.md); the tree is the same.
  DepthFirstBuilder(PspTree& tree, Engine& engine, BuildProgress progress = {},
                    bool lazy_leaves = true, BuildBudget budget = {})
      : t_(tree), engine_(engine), progress_(std::move(progress)), lazy_(lazy_leaves),
        budget_(budget) {}
  long skipped_splits = 0;

  // Another insertion order than SPEC's (a permutation of the lines), for the
  // theorem that the leaves do not depend on it.
  void set_order(std::vector<int> order) { order_ = std::move(order); }

  BuildTiming run() {
    const auto start = std::chrono::steady_clock::now();
    last_report_ = start;
    sign_.assign(t_.lines.size(), 0);
    std::vector<int> all(t_.lines.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    if (!order_.empty()) all = order_;
    Cell root = engine_.root(t_);
    grow(0, root, all);
    t_.thread_leaves();
    BuildTiming timing;
    timing.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return timing;
  }

 private:
  void grow(std::int32_t v, Cell& cell, const std::vector<int>& candidates) {
    if (budget_.limited()) check_budget();
    engine_.begin_node(v);
    std::vector<int> passed;
    std::int32_t split = -1;
    for (int e : candidates) {
      const Side s = engine_.decide(cell, e);
      if (s == Side::Cut) {
        if (split < 0) split = e;
        else passed.push_back(e);
      } else {
        t_.nodes[static_cast<size_t>(v)].records.push_back(SideRecord{e, s});
        sign_[static_cast<size_t>(e)] = static_cast<std::int8_t>(to_int(s));
      }
    }
    if (split < 0) {
      Node& n = t_.nodes[static_cast<size_t>(v)];
      for (size_t i = 0; i < sign_.size(); ++i)
        if (sign_[i] == 0) throw std::logic_error("a line's side is unknown at a leaf");
      n.stabs = label_from_signs(t_, sign_);
      engine_.at_leaf(cell, t_, v);
      done_ += 1.0 / static_cast<double>(1ull << std::min(n.depth, 62));
      report();
    } else {
      const std::int32_t c0 = detail::add_children(t_, v, split);
      const size_t before = engine_.mark();
      Cell positive, negative;
      if (lazy_ && passed.empty() && !engine_.leaf_cells_needed()) ++skipped_splits;
      else engine_.split(cell, split, positive, negative);
      const size_t after = engine_.mark();
      sign_[static_cast<size_t>(split)] = 1;
      grow(c0, positive, passed);
      engine_.rollback(after);  // what the positive subtree made is dead now
      sign_[static_cast<size_t>(split)] = -1;
      grow(c0 + 1, negative, passed);
      engine_.rollback(before);
      sign_[static_cast<size_t>(split)] = 0;
      engine_.end_node(cell, t_, v);
    }
    for (const auto& r : t_.nodes[static_cast<size_t>(v)].records)
      sign_[static_cast<size_t>(r.line)] = 0;
  }

  void check_budget() const {
    const long nodes = static_cast<long>(t_.nodes.size());
    if (budget_.max_nodes > 0 && nodes > budget_.max_nodes)
      throw BuildLimitExceeded("the tree has " + std::to_string(nodes) + " nodes, more than the limit of " +
                               std::to_string(budget_.max_nodes));
    if (std::chrono::steady_clock::now() > budget_.deadline)
      throw BuildLimitExceeded("the time limit ran out with " + std::to_string(nodes) + " nodes built");
  }

  void report() {
    if (!progress_) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report_ < std::chrono::milliseconds(500)) return;
    last_report_ = now;
    progress_(static_cast<long>(t_.nodes.size()), done_);
  }

  PspTree& t_;
  Engine& engine_;
  BuildProgress progress_;
  std::vector<std::int8_t> sign_;
  double done_ = 0;
  std::chrono::steady_clock::time_point last_report_;
  bool lazy_;
  BuildBudget budget_;
  std::vector<int> order_;
};

template <class Engine>
BuildTiming build_depth_first(PspTree& tree, Engine& engine, BuildProgress progress = {},
                              bool lazy_leaves = true, long* skipped_splits = nullptr,
                              BuildBudget budget = {}) {
  DepthFirstBuilder<Engine> b(tree, engine, std::move(progress), lazy_leaves, budget);
  const BuildTiming t = b.run();
  if (skipped_splits) *skipped_splits = b.skipped_splits;
  return t;
}

// The tree for the lines inserted in `order` (a permutation) instead of SPEC's.
template <class Engine>
BuildTiming build_in_order(PspTree& tree, Engine& engine, const std::vector<int>& order) {
  DepthFirstBuilder<Engine> b(tree, engine);
  b.set_order(order);
  return b.run();
}

// Fig. 4 literally. Cells are rebuilt along each insertion path.
template <class Engine>
BuildTiming build_sequential(PspTree& t, Engine& engine) {
  using Cell = typename Engine::Cell;
  const auto start = std::chrono::steady_clock::now();
  std::function<void(std::int32_t, Cell&, int)> insert = [&](std::int32_t v, Cell& cell,
                                                              int e) {
    if (t.nodes[static_cast<size_t>(v)].is_leaf()) {
      detail::add_children(t, v, e);
      return;
    }
    const int split = t.nodes[static_cast<size_t>(v)].split;
    Cell halves[2];
    engine.split(cell, split, halves[0], halves[1]);
    for (int i = 0; i < 2; ++i) {
      const std::int32_t c = t.nodes[static_cast<size_t>(v)].child[i];
      const Side s = engine.decide(halves[i], e);
      if (s == Side::Cut) insert(c, halves[i], e);
      else t.nodes[static_cast<size_t>(c)].records.push_back(SideRecord{e, s});
    }
  };
  for (int e = 0; e < static_cast<int>(t.lines.size()); ++e) {
    Cell root = engine.root(t);
    const Side s = engine.decide(root, e);
    if (s == Side::Cut) insert(0, root, e);
    else t.nodes[0].records.push_back(SideRecord{e, s});
  }
  compute_labels(t);
  t.thread_leaves();
  BuildTiming timing;
  timing.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return timing;
}

}  // namespace psp
