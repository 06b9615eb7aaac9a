#include "exact/core/cpus.hpp"

#include <fstream>
#include <sched.h>
#include <sstream>
#include <string>

namespace psp {

int cpus_of_cpu_max(const char* text) {
  std::istringstream in(text);
  std::string quota;
  long long period = 0;
  if (!(in >> quota >> period) || quota == "max" || period <= 0) return 0;
  long long q = 0;
  try {
    q = std::stoll(quota);
  } catch (const std::exception&) {
    return 0;
  }
  if (q <= 0) return 0;
  const long long cpus = (q + period - 1) / period;
  return cpus > 1 << 20 ? 1 << 20 : static_cast<int>(cpus);
}

namespace {

// The smallest cpu.max quota of the process's cgroup (v2: the "0::" line of
// /proc/self/cgroup) and its parents, or 0.
int cgroup_quota() {
  std::ifstream self("/proc/self/cgroup");
  std::string line, path;
  while (std::getline(self, line))
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  if (path.empty() || path[0] != '/') return 0;
  int best = 0;
  for (;;) {
    std::ifstream f("/sys/fs/cgroup" + (path == "/" ? std::string() : path) + "/cpu.max");
    std::string text;
    if (f && std::getline(f, text)) {
      const int c = cpus_of_cpu_max(text.c_str());
      if (c > 0 && (best == 0 || c < best)) best = c;
    }
    if (path == "/") break;
    const size_t slash = path.rfind('/');
    path = slash == 0 ? "/" : path.substr(0, slash);
  }
  return best;
}

}  // namespace

int available_cpus() {
  int cpus = 1;
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) cpus = CPU_COUNT(&set);
  const int quota = cgroup_quota();
  if (quota > 0 && quota < cpus) cpus = quota;
  return cpus < 1 ? 1 : cpus;
}

}  // namespace psp
