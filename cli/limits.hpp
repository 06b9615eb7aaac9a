// Resource limits of a command (psp build --max-nodes, --time-limit,
// --max-memory), shared so that other commands (the checker's) can adopt
// them. Exceeding any limit exits with kExitLimit, after removing the
// registered temporaries (exact/core/atomic_file.hpp): no output is left behind.
#pragma once

#include "cli/args.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/tree/builder.hpp"

#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace psp::cli {

// Thrown by a command that stopped at a limit; main() prints it, exits 3.
class LimitError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// --max-nodes N, --time-limit SECONDS, --max-memory MB.
std::vector<OptionSpec> limit_options();

// --max-memory MB: caps the address space (RLIMIT_AS) and makes every
// allocation failure, in GMP or operator new, print
// "psp: out of memory (limit N MB)", remove the temporaries and _exit(kExitLimit)
// (instead of GMP's abort or an uncaught std::bad_alloc).
void limit_memory(long megabytes);

// --time-limit: a thread that, if still armed `grace` seconds after the
// deadline, prints `message`, removes the temporaries and _exit(kExitLimit). It
// covers the phases without a budget check of their own (trims, the
// visibility section); the builder's own check (BuildBudget) usually stops
// first and more cleanly. Disarm before committing outputs.
class Watchdog {
 public:
  Watchdog() = default;
  ~Watchdog() { disarm(); }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  void arm(std::chrono::steady_clock::time_point deadline, std::string message);
  void disarm();

 private:
  std::mutex m_;
  std::condition_variable cv_;
  bool armed_ = false;
  std::thread thread_;
};

// The limits given on the command line, applied: memory at once, and the
// build's node and time budget (the deadline counts from this call).
struct Limits {
  BuildBudget budget;
  double seconds = 0;  // --time-limit, 0: none
};
Limits apply_limits(const Args& args);

}  // namespace psp::cli
