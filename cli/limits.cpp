#include "cli/limits.hpp"

#include "exact/core/atomic_file.hpp"

#include <gmp.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <sys/resource.h>
#include <unistd.h>

namespace psp::cli {

std::vector<OptionSpec> limit_options() {
  return {
      {"max-nodes", true, "stop (exit 3, nothing written) when the tree grows past N nodes"},
      {"time-limit", true, "stop (exit 3, nothing written) after SECONDS (within about a second)"},
      {"max-memory", true, "cap the address space at MB megabytes; out of memory exits 3"},
  };
}

namespace {

// Written by limit_memory, read by the failure path, which must not allocate.
char g_oom_message[96] = "psp: out of memory\n";

[[noreturn]] void out_of_memory() {
  const ssize_t n = ::write(2, g_oom_message, std::strlen(g_oom_message));
  (void)n;
  remove_live_temporaries();
  ::_exit(kExitLimit);
}

}  // namespace

void limit_memory(long megabytes) {
  std::snprintf(g_oom_message, sizeof g_oom_message, "psp: out of memory (limit %ld MB)\n", megabytes);
  struct rlimit r;
  if (::getrlimit(RLIMIT_AS, &r) != 0) throw std::runtime_error("cannot read the memory limit");
  const rlim_t want = static_cast<rlim_t>(megabytes) << 20;
  r.rlim_cur = r.rlim_max == RLIM_INFINITY ? want : std::min(want, r.rlim_max);
  if (::setrlimit(RLIMIT_AS, &r) != 0) throw std::runtime_error("cannot set the memory limit");
  install_gmp_allocation_guard([](std::size_t) { out_of_memory(); });  // exact/core/numbers.hpp
  std::set_new_handler([] { out_of_memory(); });
}

void Watchdog::arm(std::chrono::steady_clock::time_point deadline, std::string message) {
  disarm();
  armed_ = true;
  thread_ = std::thread([this, deadline, message = std::move(message)] {
    std::unique_lock<std::mutex> lock(m_);
    if (cv_.wait_until(lock, deadline, [this] { return !armed_; })) return;
    // Still armed: the lock is held, so disarm() (before a commit) cannot
    // race with the exit.
    std::fputs(message.c_str(), stderr);
    std::fflush(stderr);
    remove_live_temporaries();
    ::_exit(kExitLimit);
  });
}

void Watchdog::disarm() {
  {
    std::lock_guard<std::mutex> lock(m_);
    armed_ = false;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

Limits apply_limits(const Args& args) {
  Limits l;
  if (args.has("max-memory")) limit_memory(static_cast<long>(args.get_int("max-memory", 0, 1, 1L << 30)));
  l.budget.max_nodes = static_cast<long>(args.get_int("max-nodes", 0, 1, INT32_MAX));
  if (args.has("time-limit")) {
    l.seconds = args.get_double("time-limit", 0);
    if (!(l.seconds > 0) || !std::isfinite(l.seconds) || l.seconds > 1e9)
      throw UsageError("psp " + args.command() + ": --time-limit must be a positive number of seconds");
    l.budget.deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(l.seconds));
  }
  return l;
}

}  // namespace psp::cli
