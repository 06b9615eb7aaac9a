#include "checker/report.hpp"

#include "checker/checker.hpp"
#include "checker/cone_check.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <sys/resource.h>
#include <unistd.h>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace psp::check {

namespace {

// --max-memory MB: caps the address space; an allocation that fails then
// (GMP's or operator new's) ends the check with exit 3 and a message, not
// with GMP's abort. The message is built before, as nothing may be
// allocated on the failure path.
char g_oom[96] = "STOPPED: out of memory; nothing verified\n";
[[noreturn]] void checker_out_of_memory(std::size_t) {
  const ssize_t n = ::write(1, g_oom, std::strlen(g_oom));
  (void)n;
  ::_exit(3);
}
void limit_checker_memory(long megabytes) {
  std::snprintf(g_oom, sizeof g_oom, "STOPPED: out of memory (limit %ld MB); nothing verified\n", megabytes);
  struct rlimit r;
  if (::getrlimit(RLIMIT_AS, &r) == 0) {
    const rlim_t want = static_cast<rlim_t>(megabytes) << 20;
    r.rlim_cur = r.rlim_max == RLIM_INFINITY ? want : std::min(want, r.rlim_max);
    ::setrlimit(RLIMIT_AS, &r);
  }
  install_gmp_allocation_guard(checker_out_of_memory);
  std::set_new_handler([] { checker_out_of_memory(0); });
}

std::string quote(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\';
    o += c;
  }
  return o + "\"";
}
}  // namespace

int main_with_args(const char* program, int argc, char** argv, int first) {
  std::vector<std::string> files;
  bool json = false, cone = false;
  double time_limit = 0;
  for (int i = first; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json")) json = true;
    else if (!std::strcmp(argv[i], "--cone")) cone = true;
    else if (!std::strcmp(argv[i], "--time-limit") || !std::strcmp(argv[i], "--max-memory")) {
      const bool time = argv[i][2] == 't';
      char* end = nullptr;
      const double x = i + 1 < argc ? std::strtod(argv[i + 1], &end) : 0;
      if (i + 1 >= argc || !end || *end || !(x > 0) || x > 1e9) {
        std::cerr << program << ": " << argv[i] << " needs a positive number\n";
        return 2;
      }
      ++i;
      if (time) time_limit = x;
      else limit_checker_memory(static_cast<long>(x));
    }
    else if (!std::strcmp(argv[i], "--help")) {
      std::cout << "usage: " << program << " SCENE TREE [CERT] [--json] [--time-limit S] [--max-memory MB]\n"
                << "       " << program << " --cone CONE.pspcone [--json]\n"
                << "Re-derives the PSP tree of SCENE from the certificate CERT and checks that\n"
                << "TREE (docs/tree-format.md) is it; or checks a cone file's claim\n"
                << "(docs/cone-format.md). Exit 0 when VERIFIED, 1 when REJECTED (a claim refuted or\n"
                << "not proven), 2 when an input is malformed or unreadable (FILE:LINE: reason),\n"
                << "3 when --time-limit or --max-memory stopped it (nothing verified).\n";
      return 0;
    } else files.push_back(argv[i]);
  }
  if (cone) {
    if (files.size() != 1) {
      std::cerr << program << ": usage: " << program << " --cone CONE.pspcone\n";
      return 2;
    }
    std::ifstream in(files[0]);
    if (!in) {
      std::cout << "REJECTED: " << files[0] << ": cannot open the cone file\n";
      return 2;
    }
    const Verdict v = check_cone(in, files[0]);
    std::cout << v.message << '\n';
    return v.verified ? 0 : 1;
  }
  if (files.size() < 2 || files.size() > 3) {
    std::cerr << program << ": usage: " << program << " SCENE TREE [CERT] [--json]\n";
    return 2;
  }
  // Exit codes: 0 VERIFIED, 1 REJECTED (a claim refuted or not proven),
  // 2 an input that is not in its format or cannot be read (FILE:LINE).
  Scene scene;
  try {
    scene = read_scene(files[0]);
  } catch (const std::exception& e) {
    std::cout << "REJECTED: " << e.what() << '\n';
    return 2;
  }
  std::ifstream tree(files[1]);
  if (!tree) {
    std::cout << "REJECTED: " << files[1] << ": cannot open the tree file\n";
    return 2;
  }
  std::ifstream cert;
  if (files.size() == 3) {
    cert.open(files[2]);
    if (!cert) {
      std::cout << "REJECTED: " << files[2] << ": cannot open the certificate\n";
      return 2;
    }
  }
  const Verdict v = check(scene, tree, files[1], files.size() == 3 ? &cert : nullptr,
                          files.size() == 3 ? files[2] : "", time_limit);
  std::cout << v.message << '\n';
  if (json) {
    std::ostringstream j;
    j << "{\"verified\": " << (v.verified ? "true" : "false") << ", \"message\": " << quote(v.message)
      << ", \"nodes\": " << v.nodes << ", \"leaves\": " << v.leaves
      << ", \"certified_empty_leaves\": " << v.certified_empty_leaves
      << ", \"certified_nonempty_leaves\": " << v.certified_nonempty_leaves
      << ", \"degenerate_incidences\": " << v.degenerate_incidences << ", \"work\": " << v.work
      << ", \"certificate_bytes\": " << v.certificate_bytes << ", \"facts\": {";
    bool firstf = true;
    for (const auto& [k, n] : v.facts) {
      j << (firstf ? "" : ", ") << quote(k) << ": " << n;
      firstf = false;
    }
    j << "}, \"seconds\": " << v.seconds << "}";
    std::cout << j.str() << '\n';
  }
  return v.verified ? 0 : v.limit_exceeded ? 3 : v.malformed ? 2 : 1;
}

}  // namespace psp::check
