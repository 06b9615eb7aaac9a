#include "checker/fact_pool.hpp"

#include <system_error>

namespace psp::check {

FactPool::FactPool(int threads) : serial_(threads <= 1) {
  for (int i = 1; i < threads; ++i) {
    try {
      workers_.emplace_back([this] { work(); });
    } catch (const std::system_error&) {
      break;  // fewer threads: the same verdict, later
    }
  }
}

FactPool::~FactPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();  // each ends its current check first
}

// A check on any thread, capped at its fact's whole budget (what earlier
// checks spent is not known yet); the shared total bounds the work in flight.
void FactPool::run(Item& item) {
  WorkBudget b;
  b.left = item.allowed;
  b.shared = &shared_total_;
  b.shared_cap = &shared_cap_;
  try {
    item.check(b, item.tally);
  } catch (const WorkBudget::SharedSpent&) {
    item.shared_stop = true;
  } catch (...) {
    item.error = std::current_exception();
  }
  shared_total_ += b.unsynced;
  item.spent = item.allowed - b.left;  // > allowed when its own cap was passed
}

// The serial check: the budget refilled to `allowed`, less what was spent.
void FactPool::run_here(const Check& check, std::int64_t allowed) {
  WorkBudget b;
  b.left = allowed - spent_;
  const std::int64_t given = b.left;
  Tally t;
  try {
    check(b, t);
  } catch (...) {
    failed_ = true;
    throw;
  }
  spent_ += given - b.left;
  tally_.splits += t.splits;
  tally_.regions += t.regions;
}

// In queue order. The serial check would have had allowed - spent_ steps:
// a check that spent more (by the time it failed, if it did) stops there
// with Spent, before any later failure of its own; one stopped by the
// shared total runs again serially, to learn its exact outcome.
void FactPool::resolve(Item& item) {
  if (item.shared_stop) {
    run_here(item.check, item.allowed);
    return;
  }
  failed_ = true;
  if (item.spent > item.allowed - spent_) throw WorkBudget::Spent{};
  if (item.error) std::rethrow_exception(item.error);
  failed_ = false;
  spent_ += item.spent;
  tally_.splits += item.tally.splits;
  tally_.regions += item.tally.regions;
}

FactPool::Item* FactPool::claim_locked() {
  if (next_ >= items_.size()) return nullptr;
  return &items_[next_++];
}

// Resolves the done prefix; with `all`, or while too much waits, this
// thread runs checks too, or waits for the workers.
void FactPool::resolve_done(std::unique_lock<std::mutex>& lock, bool all) {
  for (;;) {
    while (!items_.empty() && items_.front().done) {
      Item item = std::move(items_.front());
      items_.pop_front();
      --next_;
      queued_bytes_ -= item.bytes;
      lock.unlock();
      resolve(item);  // may throw: the lock stays released
      lock.lock();
    }
    if (items_.empty() || (!all && items_.size() < kMaxQueued && queued_bytes_ < kMaxQueuedBytes)) return;
    if (Item* item = claim_locked()) {
      lock.unlock();
      run(*item);
      lock.lock();
      item->done = true;
    } else {
      finished_.wait(lock);
    }
  }
}

void FactPool::add(Check check, std::int64_t allowed, size_t bytes) {
  if (serial_) {
    run_here(check, allowed);
    return;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  shared_cap_.store(allowed);  // the budget grows with the bytes read
  items_.emplace_back();
  items_.back().check = std::move(check);
  items_.back().allowed = allowed;
  items_.back().bytes = bytes;
  queued_bytes_ += bytes;
  wake_.notify_one();
  resolve_done(lock, false);
}

void FactPool::settle() {
  if (serial_ || failed_) return;
  std::unique_lock<std::mutex> lock(mutex_);
  resolve_done(lock, true);
}

void FactPool::go_serial() {
  settle();
  serial_ = true;
}

void FactPool::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    wake_.wait(lock, [&] { return stop_ || next_ < items_.size(); });
    if (stop_) return;
    Item* item = claim_locked();
    lock.unlock();
    run(*item);
    lock.lock();
    item->done = true;
    finished_.notify_all();
  }
}

}  // namespace psp::check
