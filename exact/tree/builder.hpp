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

#include "exact/tree/leaf_analysis.hpp"
#include "exact/tree/subtree_pool.hpp"
#include "exact/tree/tree.hpp"

#include <atomic>
#include <chrono>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <type_traits>
#include <unordered_map>
#include <utility>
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

// Does the engine support the parallel build? It then has
//   Engine fork() const;            // same options, own scratch, zero counts
//   Cell adopt(const Cell&) const;  // a cell of another engine, as this one's
//   void absorb(const Engine&);     // add a finished fork's counts
//   LeafAnalysis leaves;            // with disagreements by node
template <class E, class = void>
struct can_fork : std::false_type {};
// (fork() must give an E: an engine derived from a forkable one, e.g. a
// test's recording wrapper, is built serially.)
template <class E>
struct can_fork<E, std::void_t<std::enable_if_t<std::is_same_v<decltype(std::declval<const E&>().fork()), E>>,
                               decltype(std::declval<E&>().absorb(std::declval<const E&>())),
                               decltype(std::declval<E&>().leaves.disagreements)>> : std::true_type {};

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
  // Subtrees grown on up to this many threads (engines with fork() only;
  // 1: the serial build). The tree, its node ids and every count are the
  // same for every number (proofs-notes/parallel-subtrees.md).
  void set_threads(int threads) { threads_ = threads; }
  // Slots shared with other builds (psp experiment): a subtree is handed
  // over only when one is free, and the slot is given back when it is done.
  void set_slots(CpuSlots* slots) { slots_ = slots; }
  // The threads the last run() used, and how many subtrees it handed over.
  int threads_used() const { return threads_used_; }
  long hand_overs() const { return hand_overs_.load(); }

  BuildTiming run() {
    const auto start = std::chrono::steady_clock::now();
    last_report_ = start;
    nodes_.store(static_cast<long>(t_.nodes.size()));
    Task root;
    root.candidates.resize(t_.lines.size());
    for (size_t i = 0; i < t_.lines.size(); ++i) root.candidates[i] = static_cast<int>(i);
    if (!order_.empty()) root.candidates = order_;
    root.engine = &engine_;
    root.tree = &t_;  // the root's task grows into the tree itself (engines may look at it)
    root.sign.assign(t_.lines.size(), 0);
    Cell cell = engine_.root(t_);
    if constexpr (can_fork<Engine>::value) {
      if (threads_ > 1) {
        pool_ = std::make_unique<SubtreePool>(threads_);
        if (pool_->threads() > 1) accumulated_ = std::make_unique<Engine>(engine_.fork());
        else pool_.reset();
      }
    }
    threads_used_ = pool_ ? pool_->threads() : 1;
    if (pool_) {
      run_task(root, cell);
      pool_->wait_all();
      pool_.reset();
      if (error_) std::rethrow_exception(error_);
    } else {
      grow(root, 0, cell, root.candidates);
    }
    skipped_splits = root.skipped;
    for (const auto& k : tasks_) skipped_splits += k->skipped;
    if (!root.holes.empty()) {
      if constexpr (can_fork<Engine>::value) {
        engine_.absorb(*accumulated_);
        assemble(root);
      }
    }
    accumulated_.reset();
    tasks_.clear();
    t_.thread_leaves();
    BuildTiming timing;
    timing.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return timing;
  }

 private:
  // One subtree grown by one thread into its own nodes (tree->nodes[0] is
  // the subtree's root), with its own engine. The root's task: the caller's
  // engine and the tree itself; the others: `own`. A hole is a node whose
  // subtree another task grows.
  struct Task {
    Engine* engine = nullptr;
    PspTree* tree = nullptr;
    std::unique_ptr<Engine> forked;
    Cell cell;
    std::vector<int> candidates;
    std::vector<std::int8_t> sign;  // the side of each line on the path, 0: not yet
    PspTree own;
    std::vector<std::pair<std::int32_t, Task*>> holes;
    std::vector<SkeletonDisagreement> disagreements;  // by own node ids
    long skipped = 0;
  };
  struct Cancelled {};  // another task failed: stop quietly

  void grow(Task& k, std::int32_t v, Cell& cell, const std::vector<int>& candidates) {
    if (budget_.limited()) check_budget();
    if (pool_ && cancelled_.load(std::memory_order_relaxed)) throw Cancelled{};
    Engine& engine = *k.engine;
    PspTree& t = *k.tree;
    engine.begin_node(v);
    std::vector<int> passed;
    std::int32_t split = -1;
    for (int e : candidates) {
      const Side s = engine.decide(cell, e);
      if (s == Side::Cut) {
        if (split < 0) split = e;
        else passed.push_back(e);
      } else {
        t.nodes[static_cast<size_t>(v)].records.push_back(SideRecord{e, s});
        k.sign[static_cast<size_t>(e)] = static_cast<std::int8_t>(to_int(s));
      }
    }
    if (split < 0) {
      for (size_t i = 0; i < k.sign.size(); ++i)
        if (k.sign[i] == 0) throw std::logic_error("a line's side is unknown at a leaf");
      t.nodes[static_cast<size_t>(v)].stabs = label_from_signs(t_, k.sign);
      engine.at_leaf(cell, t, v);
      add_done(1.0 / static_cast<double>(1ull << std::min(t.nodes[static_cast<size_t>(v)].depth, 62)));
      report();
    } else {
      const std::int32_t c0 = detail::add_children(t, v, split);
      nodes_.fetch_add(2, std::memory_order_relaxed);
      const size_t before = engine.mark();
      Cell positive, negative;
      if (lazy_ && passed.empty() && !engine.leaf_cells_needed()) ++k.skipped;
      else engine.split(cell, split, positive, negative);
      const size_t after = engine.mark();
      bool handed_over = false;
      if constexpr (can_fork<Engine>::value) {
        if (pool_ && passed.size() >= kMinHandOverLines && pool_->hungry() &&
            (!slots_ || slots_->try_take())) {
          hand_over(k, c0 + 1, negative, passed, split);
          handed_over = true;
        }
      }
      k.sign[static_cast<size_t>(split)] = 1;
      grow(k, c0, positive, passed);
      engine.rollback(after);  // what the positive subtree made is dead now
      if (!handed_over) {
        k.sign[static_cast<size_t>(split)] = -1;
        grow(k, c0 + 1, negative, passed);
      }
      engine.rollback(before);
      k.sign[static_cast<size_t>(split)] = 0;
      engine.end_node(cell, t, v);
    }
    for (const auto& r : t.nodes[static_cast<size_t>(v)].records)
      k.sign[static_cast<size_t>(r.line)] = 0;
  }

  // Subtrees with fewer lines to insert are not worth a hand-over.
  static constexpr size_t kMinHandOverLines = 4;

  // The negative child `node` of k's current split becomes a task of its own.
  void hand_over(Task& k, std::int32_t node, const Cell& negative, const std::vector<int>& passed,
                 std::int32_t split) {
    auto task = std::make_unique<Task>();
    task->forked = std::make_unique<Engine>(k.engine->fork());
    task->engine = task->forked.get();
    task->cell = task->engine->adopt(negative);
    task->candidates = passed;
    task->sign = k.sign;
    task->sign[static_cast<size_t>(split)] = -1;
    Node root;
    root.depth = k.tree->nodes[static_cast<size_t>(node)].depth;
    task->own.nodes.push_back(root);
    task->tree = &task->own;
    Task* p = task.get();
    k.holes.emplace_back(node, p);
    hand_overs_.fetch_add(1, std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> g(tasks_mutex_);
      tasks_.push_back(std::move(task));
    }
    pool_->submit([this, p] { run_task(*p, p->cell); });
  }

  // Grows a task's subtree; a failure stops every task (the first is rethrown).
  void run_task(Task& k, Cell& cell) {
    try {
      grow(k, 0, cell, k.candidates);
    } catch (const Cancelled&) {
    } catch (...) {
      std::lock_guard<std::mutex> g(tasks_mutex_);
      if (!error_) error_ = std::current_exception();
      cancelled_.store(true);
    }
    if constexpr (can_fork<Engine>::value) {
      if (k.forked) {
        if (slots_) slots_->give();
        k.disagreements = std::move(k.forked->leaves.disagreements);
        {
          std::lock_guard<std::mutex> g(tasks_mutex_);
          accumulated_->absorb(*k.forked);
        }
        k.cell = Cell();
        k.forked.reset();  // its scratch vectors
        k.engine = nullptr;
      }
    }
  }

  // The tasks' nodes into t_, numbered as the serial build numbers them:
  // depth first, positive first, both children of a split numbered when it
  // is reached (proofs-notes/parallel-subtrees.md).
  void assemble(Task& root) {
    root.disagreements = std::move(engine_.leaves.disagreements);
    std::vector<Node> out(1);
    out.reserve(static_cast<size_t>(nodes_.load()));
    std::vector<SkeletonDisagreement> found;
    std::unordered_map<const Task*, std::unordered_map<std::int32_t, Task*>> holes;
    std::unordered_map<const Task*, std::unordered_map<std::int32_t, SkeletonDisagreement::Kind>> kinds;
    auto index = [&](const Task& k) {
      for (const auto& [node, task] : k.holes) holes[&k][node] = task;
      for (const auto& d : k.disagreements) kinds[&k][d.node] = d.kind;
    };
    index(root);
    for (const auto& k : tasks_) index(*k);
    struct Frame {
      Task* task;
      std::int32_t local, global;
    };
    // Iterative pre-order; the negative child is pushed first so that the
    // positive subtree is numbered first.
    std::vector<Frame> stack{{&root, 0, 0}};
    while (!stack.empty()) {
      Frame f = stack.back();
      stack.pop_back();
      if (const auto h = holes.find(f.task); h != holes.end())
        if (const auto it = h->second.find(f.local); it != h->second.end()) {
          f.task = it->second;
          f.local = 0;
        }
      Node& src = f.task->tree->nodes[static_cast<size_t>(f.local)];
      const std::int32_t parent = f.global == 0 ? -1 : out[static_cast<size_t>(f.global)].parent;
      const std::int32_t l0 = src.child[0], l1 = src.child[1];
      out[static_cast<size_t>(f.global)] = std::move(src);
      Node& n = out[static_cast<size_t>(f.global)];
      n.parent = parent;
      if (n.is_leaf()) {
        if (const auto h = kinds.find(f.task); h != kinds.end())
          if (const auto it = h->second.find(f.local); it != h->second.end())
            found.push_back({f.global, it->second});
        continue;
      }
      const auto c0 = static_cast<std::int32_t>(out.size());
      out.emplace_back();
      out.emplace_back();
      out[static_cast<size_t>(c0)].parent = f.global;
      out[static_cast<size_t>(c0) + 1].parent = f.global;
      out[static_cast<size_t>(f.global)].child[0] = c0;
      out[static_cast<size_t>(f.global)].child[1] = c0 + 1;
      stack.push_back({f.task, l1, c0 + 1});
      stack.push_back({f.task, l0, c0});
    }
    t_.nodes = std::move(out);
    engine_.leaves.disagreements = std::move(found);
  }

  void check_budget() const {
    const long nodes = nodes_.load(std::memory_order_relaxed);
    if (budget_.max_nodes > 0 && nodes > budget_.max_nodes)
      throw BuildLimitExceeded("the tree has " + std::to_string(nodes) + " nodes, more than the limit of " +
                               std::to_string(budget_.max_nodes));
    if (std::chrono::steady_clock::now() > budget_.deadline)
      throw BuildLimitExceeded("the time limit ran out with " + std::to_string(nodes) + " nodes built");
  }

  void add_done(double x) {
    double old = done_.load(std::memory_order_relaxed);
    while (!done_.compare_exchange_weak(old, old + x, std::memory_order_relaxed)) {
    }
  }

  void report() {
    if (!progress_) return;
    std::unique_lock<std::mutex> lock(report_mutex_, std::try_to_lock);
    if (!lock) return;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report_ < std::chrono::milliseconds(500)) return;
    last_report_ = now;
    progress_(nodes_.load(std::memory_order_relaxed), done_.load(std::memory_order_relaxed));
  }

  PspTree& t_;
  Engine& engine_;
  BuildProgress progress_;
  std::atomic<double> done_{0};
  std::atomic<long> nodes_{0};  // of every task: the tree's size so far
  std::mutex report_mutex_;
  std::chrono::steady_clock::time_point last_report_;
  bool lazy_;
  BuildBudget budget_;
  std::vector<int> order_;
  int threads_ = 1, threads_used_ = 1;
  std::unique_ptr<SubtreePool> pool_;
  CpuSlots* slots_ = nullptr;
  std::unique_ptr<Engine> accumulated_;  // the finished tasks' counts
  std::mutex tasks_mutex_;
  std::deque<std::unique_ptr<Task>> tasks_;
  std::atomic<bool> cancelled_{false};
  std::atomic<long> hand_overs_{0};
  std::exception_ptr error_;
};

// threads > 1: subtrees on that many threads (engines with fork()), the
// same tree.
template <class Engine>
BuildTiming build_depth_first(PspTree& tree, Engine& engine, BuildProgress progress = {},
                              bool lazy_leaves = true, long* skipped_splits = nullptr,
                              BuildBudget budget = {}, int threads = 1) {
  DepthFirstBuilder<Engine> b(tree, engine, std::move(progress), lazy_leaves, budget);
  b.set_threads(threads);
  const BuildTiming t = b.run();
  if (skipped_splits) *skipped_splits = b.skipped_splits;
  return t;
}

// The tree for the lines inserted in `order` (a permutation) instead of SPEC's.
template <class Engine>
BuildTiming build_in_order(PspTree& tree, Engine& engine, const std::vector<int>& order, int threads = 1) {
  DepthFirstBuilder<Engine> b(tree, engine);
  b.set_order(order);
  b.set_threads(threads);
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
