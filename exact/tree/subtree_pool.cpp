#include "exact/tree/subtree_pool.hpp"

#include <cfenv>
#include <system_error>

namespace psp {

SubtreePool::SubtreePool(int threads) {
  for (int i = 1; i < threads; ++i) {
    try {
      workers_.emplace_back([this] { work(); });
    } catch (const std::system_error&) {
      break;  // e.g. under --max-memory: build on the threads there are
    }
  }
}

SubtreePool::~SubtreePool() {
  {
    std::lock_guard<std::mutex> g(m_);
    stop_ = true;
  }
  cv_.notify_all();
  for (auto& w : workers_) w.join();
}

void SubtreePool::submit(std::function<void()> job) {
  {
    std::lock_guard<std::mutex> g(m_);
    queue_.push_back(std::move(job));
    queued_.fetch_add(1, std::memory_order_relaxed);
    ++unfinished_;
  }
  cv_.notify_one();
}

// With the lock held: runs the front job (unlocked while it runs).
bool SubtreePool::run_one(std::unique_lock<std::mutex>& lock) {
  if (queue_.empty()) return false;
  std::function<void()> job = std::move(queue_.front());
  queue_.pop_front();
  queued_.fetch_sub(1, std::memory_order_relaxed);
  busy_.fetch_add(1, std::memory_order_relaxed);
  lock.unlock();
  job();
  lock.lock();
  busy_.fetch_sub(1, std::memory_order_relaxed);
  --unfinished_;
  idle_cv_.notify_all();
  return true;
}

void SubtreePool::work() {
  // The filters' error bounds assume round-to-nearest (the caller's build
  // runs in it; a new thread may not inherit it everywhere).
  std::fesetround(FE_TONEAREST);
  std::unique_lock<std::mutex> lock(m_);
  for (;;) {
    cv_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (stop_ && queue_.empty()) return;
    run_one(lock);
  }
}

void SubtreePool::wait_all() {
  std::unique_lock<std::mutex> lock(m_);
  busy_.fetch_sub(1, std::memory_order_relaxed);  // the caller's own task is done
  while (unfinished_ > 0) {
    if (!run_one(lock)) idle_cv_.wait(lock, [this] { return unfinished_ == 0 || !queue_.empty(); });
  }
  busy_.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace psp
