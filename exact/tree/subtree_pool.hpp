// The task pool of the parallel build (exact/tree/builder.hpp): threads - 1
// worker threads (std::thread) and one FIFO queue of jobs; the calling thread
// is the last worker (it grows the root's task, then helps in wait_all).
//
// A builder asks hungry() at each split: true when no job is queued and
// some worker is idle, so a subtree is handed over exactly when a thread
// would otherwise wait (docs/parallel.md).
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace psp {

// The CPUs that several builds share (psp experiment: scenes in parallel,
// each with subtree threads): a build's thread holds a slot while it runs,
// and a build hands a subtree over only when it can take a free slot, so
// never more threads run than there are slots (docs/parallel.md).
class CpuSlots {
 public:
  explicit CpuSlots(int slots) : free_(slots) {}
  // A slot if one is free.
  bool try_take() {
    int f = free_.load(std::memory_order_relaxed);
    while (f > 0)
      if (free_.compare_exchange_weak(f, f - 1, std::memory_order_relaxed)) return true;
    return false;
  }
  // A slot whether or not one is free (a scene's own thread).
  void take() { free_.fetch_sub(1, std::memory_order_relaxed); }
  void give() { free_.fetch_add(1, std::memory_order_relaxed); }

 private:
  std::atomic<int> free_;
};

class SubtreePool {
 public:
  // Starts threads - 1 workers (fewer if the system refuses a thread: the
  // build then only runs on those it has). threads <= 1: no workers.
  explicit SubtreePool(int threads);
  ~SubtreePool();
  SubtreePool(const SubtreePool&) = delete;
  SubtreePool& operator=(const SubtreePool&) = delete;

  // The threads that run jobs, the caller included.
  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  // Would a job submitted now start at once?
  bool hungry() const {
    return queued_.load(std::memory_order_relaxed) == 0 &&
           busy_.load(std::memory_order_relaxed) < threads();
  }
  // A job must not throw (the builder's jobs catch everything themselves).
  void submit(std::function<void()> job);
  // The caller runs queued jobs until every submitted job has finished.
  void wait_all();

 private:
  void work();
  bool run_one(std::unique_lock<std::mutex>& lock);

  std::mutex m_;
  std::condition_variable cv_;       // a job was queued, or stop
  std::condition_variable idle_cv_;  // a job finished
  std::deque<std::function<void()>> queue_;
  std::atomic<int> queued_{0};
  std::atomic<int> busy_{1};  // the caller is busy with the root's task
  long unfinished_ = 0;       // submitted and not yet finished
  bool stop_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace psp
