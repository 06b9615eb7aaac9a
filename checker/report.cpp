#include "checker/report.hpp"

#include "checker/checker.hpp"
#include "checker/cone_check.hpp"
#include "checker/input.hpp"
#include "checker/pvs_check.hpp"
#include "checker/visible_check.hpp"
#include "exact/core/cpus.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/json_write.hpp"
#include "exact/core/version.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>
#include <sys/resource.h>
#include <unistd.h>
#include <iostream>
#include <string>
#include <vector>

namespace psp::check {

namespace {

// --max-memory MB: caps the address space; an allocation that fails then
// (GMP's or operator new's) ends the check with exit 3 and a message, not
// with GMP's abort. The message is built before, as nothing may be
// allocated on the failure path. Under --json it goes to stderr: stdout
// holds JSON only.
char g_oom[96] = "STOPPED: out of memory; nothing verified\n";
int g_oom_fd = 1;
[[noreturn]] void checker_out_of_memory(std::size_t) {
  const ssize_t n = ::write(g_oom_fd, g_oom, std::strlen(g_oom));
  (void)n;
  ::_exit(kExitLimit);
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

// The one exit-code table (docs/exit-codes.md).
int exit_code(const Verdict& v) {
  if (v.verified) return kExitOk;
  if (v.limit_exceeded) return kExitLimit;
  if (v.malformed) return kExitUsage;
  if (v.internal_error) return kExitInternal;
  return kExitRejected;
}

// docs/schemas/check-visible.schema.json.
std::string visible_json(const Verdict& v) {
  JsonObject facts;
  for (const auto& [k, n] : v.facts) facts.add(k, n);
  JsonObject j;
  j.add("version", kVersion)
      .add("command", "check --visible")
      .add("verdict", v.verified ? "VERIFIED" : "REJECTED")
      .add("verified", v.verified)
      .add("message", v.message);
  if (v.answer.empty()) j.raw("answer", "null");
  else j.add("answer", v.answer);
  j.add("nodes", v.nodes)
      .add("leaves", v.leaves)
      .add("work", static_cast<long long>(v.work))
      .add("certificate_bytes", static_cast<long long>(v.certificate_bytes))
      .add("facts", facts)
      .add("seconds", v.seconds);
  return j.str();
}

// docs/schemas/check.schema.json and check-cone.schema.json.
std::string verdict_json(const Verdict& v, bool cone) {
  JsonObject facts;
  for (const auto& [k, n] : v.facts) facts.add(k, n);
  JsonObject j;
  j.add("version", kVersion)
      .add("command", cone ? "check --cone" : "check")
      .add("verdict", v.verified ? "VERIFIED" : "REJECTED")
      .add("verified", v.verified)
      .add("message", v.message);
  if (!cone)
    j.add("nodes", v.nodes)
        .add("leaves", v.leaves)
        .add("certified_empty_leaves", v.certified_empty_leaves)
        .add("certified_nonempty_leaves", v.certified_nonempty_leaves)
        .add("degenerate_incidences", v.degenerate_incidences)
        .add("work", static_cast<long long>(v.work))
        .add("certificate_bytes", static_cast<long long>(v.certificate_bytes));
  j.add("facts", facts).add("seconds", v.seconds);
  if (!cone) j.add("threads", static_cast<long>(v.threads));
  return j.str();
}

// Text: the verdict line on stdout. JSON: the document when there is a
// verdict (exit 0 or 1); otherwise stdout stays empty and the reason goes
// to stderr.
int report(const Verdict& v, bool json, bool cone, bool visible = false) {
  const int code = exit_code(v);
  if (!json) std::cout << v.message << '\n';
  else if (code == kExitOk || code == kExitRejected) std::cout << (visible ? visible_json(v) : verdict_json(v, cone)) << '\n';
  else std::cerr << v.message << '\n';
  return code;
}

// docs/schemas/check-pvs.schema.json.
std::string pvs_json(const PvsVerdict& v) {
  std::string rejected = "[";
  for (size_t i = 0; i < v.rejected.size(); ++i) {
    JsonObject r;
    r.add("file", v.rejected[i].file).add("message", v.rejected[i].message);
    rejected += (i ? ", " : "") + r.str();
  }
  rejected += "]";
  std::string cells = "[";
  for (size_t i = 0; i < v.cells.size(); ++i) {
    JsonObject c;
    c.add("cell", v.cells[i].cell)
        .add("visible", v.cells[i].visible)
        .add("hidden", v.cells[i].hidden)
        .add("rejected", v.cells[i].rejected);
    cells += (i ? ", " : "") + c.str();
  }
  cells += "]";
  JsonObject j;
  j.add("version", kVersion)
      .add("command", "check --pvs")
      .add("verdict", v.verified ? "VERIFIED" : "REJECTED")
      .add("verified", v.verified)
      .add("message", v.message)
      .add("objects", v.visible + v.hidden + static_cast<long>(v.rejected.size()))
      .add("visible", v.visible)
      .add("hidden", v.hidden)
      .raw("rejected", rejected);
  if (!v.cells.empty()) j.raw("cells", cells);
  j.add("work", static_cast<long long>(v.work))
      .add("certificate_bytes", static_cast<long long>(v.certificate_bytes))
      .add("seconds", v.seconds);
  return j.str();
}

// check --pvs: each rejected object's line (text), then the summary line.
int report_pvs(const PvsVerdict& v, bool json) {
  const int code = v.verified                       ? kExitOk
                   : v.limit_exceeded               ? kExitLimit
                   : v.malformed                    ? kExitUsage
                   : v.internal_error               ? kExitInternal
                                                    : kExitRejected;
  if (!json) {
    for (const auto& r : v.rejected) std::cout << r.file << ": " << r.message << '\n';
    std::cout << v.message << '\n';
  } else if (code == kExitOk || code == kExitRejected) {
    std::cout << pvs_json(v) << '\n';
  } else {
    std::cerr << v.message << '\n';
  }
  return code;
}

Verdict unreadable(const std::string& message) {
  Verdict v;
  v.malformed = true;
  v.message = "REJECTED: " + message;
  return v;
}

const char* kHelp =
    " SCENE TREE [CERT] [--json] [--time-limit S] [--max-memory MB] [--threads N]   |  --cone FILE  |  --visible DIR  |  --pvs DIR\n"
    "Re-derives the PSP tree of SCENE from the certificate CERT and checks that\n"
    "TREE (docs/tree-format.md) is it; or checks a cone file's claim\n"
    "(docs/cone-format.md). A file `-` is standard input (at most one).\n"
    "--visible DIR checks the answer of `psp visible --certify DIR` (docs/visible-certificate-format.md):\n"
    "DIR/scene.off, DIR/query.pspquery, DIR/certificate.pspvcert.\n"
    "--pvs DIR checks every object's answer of `psp pvs --certify DIR`: DIR/scene.off, read once, and each\n"
    "DIR/objects/K.pspquery with K.pspvcert; VERIFIED when each one is (at least one), else a line per\n"
    "rejected object and REJECTED, with the counts of VISIBLE, HIDDEN and rejected. A DIR of view cells\n"
    "(psp pvs --cells ... --certify DIR) has DIR/cells/C/cell.pspcell and, per object, the files of the one\n"
    "face that sees it (VISIBLE) or of all six (HIDDEN), each checked against the face derived from the cell.\n"
    "--json prints one JSON object (docs/schemas/check.schema.json) instead of the verdict line.\n"
    "--threads N: the facts' arithmetic on N threads (default: the CPUs the process may use), read and\n"
    "resolved in the certificate's order: the same verdict and message for every N (docs/parallel.md).\n"
    "Exit (docs/exit-codes.md): 0 VERIFIED, 1 REJECTED (a claim refuted or not proven),\n"
    "2 a usage error or an input that is malformed or unreadable (FILE:LINE: reason),\n"
    "3 --time-limit or --max-memory stopped it (nothing verified), 4 an internal error.\n";

}  // namespace

int main_with_args(const char* program, int argc, char** argv, int first) {
  std::vector<std::string> files;
  bool json = false, cone = false, visible = false, pvs = false;
  double time_limit = 0;
  long max_memory = 0;
  int threads = 0;  // 0: the CPUs
  for (int i = first; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--json")) json = true;
    else if (!std::strcmp(argv[i], "--cone")) cone = true;
    else if (!std::strcmp(argv[i], "--visible")) visible = true;
    else if (!std::strcmp(argv[i], "--pvs")) pvs = true;
    else if (!std::strcmp(argv[i], "--threads")) {
      char* end = nullptr;
      const long n = i + 1 < argc ? std::strtol(argv[i + 1], &end, 10) : 0;
      if (i + 1 >= argc || !end || *end || n < 1 || n > 256) {
        std::cerr << program << ": --threads needs a whole number from 1 to 256\n";
        return kExitUsage;
      }
      threads = static_cast<int>(n);
      ++i;
    } else if (!std::strcmp(argv[i], "--time-limit") || !std::strcmp(argv[i], "--max-memory")) {
      const bool time = argv[i][2] == 't';
      char* end = nullptr;
      const double x = i + 1 < argc ? std::strtod(argv[i + 1], &end) : 0;
      if (i + 1 >= argc || !end || *end || !(x > 0) || x > 1e9) {
        std::cerr << program << ": " << argv[i] << " needs a positive number\n";
        return kExitUsage;
      }
      ++i;
      if (time) time_limit = x;
      else max_memory = static_cast<long>(x);
    } else if (!std::strcmp(argv[i], "--help")) {
      std::cout << "usage: " << program << kHelp;
      return kExitOk;
    } else if (!std::strcmp(argv[i], "--version")) {
      std::cout << "psp " << kVersion << '\n';
      return kExitOk;
    } else if (argv[i][0] == '-' && argv[i][1] == '-') {
      std::cerr << program << ": unknown option '" << argv[i] << "'\n";
      return kExitUsage;
    } else {
      files.push_back(argv[i]);
    }
  }
  if (json) g_oom_fd = 2;
  if (max_memory > 0) limit_checker_memory(max_memory);
  if (std::count(files.begin(), files.end(), "-") > 1) {
    std::cerr << program << ": standard input ('-') can be read only once\n";
    return kExitUsage;
  }
  if (pvs) {
    if (cone || visible || files.size() != 1 || files[0] == "-") {
      std::cerr << program << ": usage: " << program << " --pvs DIR [--json] [--time-limit S]\n";
      return kExitUsage;
    }
    return report_pvs(check_pvs_dir(files[0], time_limit), json);
  }
  if (visible) {
    if (cone || files.size() != 1 || files[0] == "-") {
      std::cerr << program << ": usage: " << program << " --visible DIR [--json] [--time-limit S]\n";
      return kExitUsage;
    }
    return report(check_visible_dir(files[0], time_limit), json, false, true);
  }
  if (cone) {
    if (files.size() != 1) {
      std::cerr << program << ": usage: " << program << " --cone CONE.pspcone [--json]\n";
      return kExitUsage;
    }
    Input in;
    if (!in.open(files[0])) return report(unreadable(files[0] + ": cannot open the cone file"), json, true);
    return report(check_cone(in.stream(), in.name()), json, true);
  }
  if (files.size() < 2 || files.size() > 3) {
    std::cerr << program << ": usage: " << program << " SCENE TREE [CERT] [--json]\n";
    return kExitUsage;
  }
  Scene scene;
  try {
    Input s;
    s.open(files[0]);
    scene = s.scene();
  } catch (const std::exception& e) {
    return report(unreadable(e.what()), json, false);
  }
  Input tree, cert;
  if (!tree.open(files[1])) return report(unreadable(files[1] + ": cannot open the tree file"), json, false);
  if (files.size() == 3 && !cert.open(files[2]))
    return report(unreadable(files[2] + ": cannot open the certificate"), json, false);
  const Verdict v = check(scene, tree.stream(), tree.name(), files.size() == 3 ? &cert.stream() : nullptr,
                          files.size() == 3 ? cert.name() : "", time_limit,
                          threads > 0 ? threads : available_cpus());
  return report(v, json, false);
}

}  // namespace psp::check
