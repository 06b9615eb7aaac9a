// The arithmetic of certificate facts checked on several threads (issue 13,
// item 5). The checker reads its certificate on one thread and does every
// structural check there, in order; each fact's arithmetic (a Farkas
// combination, a cut's witnesses, a cell's extreme rays) is a Check that
// owns copies of what it reads, queued here and run by any thread. Checks
// are *resolved* in queue order -- the serial check's order -- on the
// reading thread: the first one that fails is rethrown, and the work
// budget is charged as the serial check charges it, so the verdict and
// its message are the serial ones whatever the thread count
// (proofs-notes/certificates.md, "Checking in parallel").
#pragma once

#include "checker/linalg.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace psp::check {

class FactPool {
 public:
  // What checks count, summed over the resolved ones.
  struct Tally {
    long splits = 0, regions = 0;
  };
  // A fact's arithmetic: throws (Reject, ...) when the fact does not hold;
  // charges `budget`. It may run twice (see resolve), so it only reads
  // what it captured.
  using Check = std::function<void(WorkBudget& budget, Tally& tally)>;

  // threads <= 1: every check runs at once on the caller's thread, exactly
  // the serial check.
  explicit FactPool(int threads);
  ~FactPool();
  FactPool(const FactPool&) = delete;
  FactPool& operator=(const FactPool&) = delete;

  // Queues a check that may spend what its fact's budget `allowed` leaves
  // (kBaseWork + kWorkPerByte * bytes read, docs/trust-base.md) after the
  // checks before it; `bytes`: the size of what it holds (its tokens), for
  // the bound on memory. May throw the failure of an earlier check.
  void add(Check check, std::int64_t allowed, size_t bytes);
  // Runs everything queued and resolves it; throws the first failure.
  // After a failure was thrown it does nothing (what follows is moot).
  void settle();
  // Checks from now on run at once on the caller's thread (settled first).
  void go_serial();

  std::int64_t spent() const { return spent_; }  // by the resolved checks
  const Tally& tally() const { return tally_; }
  int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  struct Item {
    Check check;
    std::int64_t allowed = 0;
    // Its outcome, run with `allowed` as its own cap:
    std::exception_ptr error;
    std::int64_t spent = 0;
    bool shared_stop = false;  // stopped by the shared total: run it again serially
    Tally tally;
    size_t bytes = 0;
    bool done = false;
  };
  // Memory: at most this many checks wait or wait to be resolved, holding
  // at most kMaxQueuedBytes of tokens (a line may have 4 MiB).
  static constexpr size_t kMaxQueued = 1024, kMaxQueuedBytes = size_t{64} << 20;

  void run(Item& item);
  void run_here(const Check& check, std::int64_t allowed);
  void resolve(Item& item);
  Item* claim_locked();
  void resolve_done(std::unique_lock<std::mutex>& lock, bool all);
  void work();

  bool serial_;
  bool failed_ = false;
  std::int64_t spent_ = 0;
  Tally tally_;
  std::atomic<std::int64_t> shared_total_{0}, shared_cap_{0};

  std::mutex mutex_;
  std::condition_variable wake_, finished_;
  std::deque<Item> items_;  // unresolved, in queue order; push_back keeps references
  size_t next_ = 0;         // the first unclaimed item's index in items_
  size_t queued_bytes_ = 0;
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace psp::check
