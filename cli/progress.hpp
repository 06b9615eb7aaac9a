// Progress on stderr for long runs: a bar with an ETA on a terminal, a line
// every ten seconds otherwise. Never writes to stdout.
#pragma once

#include <chrono>
#include <string>

namespace psp::cli {

class Progress {
 public:
  Progress(std::string label, bool enabled);
  ~Progress();
  // fraction in [0, 1]; detail is shown after the bar.
  void update(double fraction, const std::string& detail);
  void finish();

 private:
  std::string label_;
  bool enabled_, tty_, drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace psp::cli
