#include "checker/pvs_check.hpp"

#include "checker/input.hpp"
#include "checker/pvs_cells_check.hpp"
#include "checker/visible_check.hpp"

#include <algorithm>
#include <chrono>
#include <dirent.h>
#include <fstream>
#include <map>
#include <new>
#include <sstream>
#include <sys/stat.h>

namespace psp::check {

namespace {

// The summary line of a verdict with rejections and counts in place.
void summarize(PvsVerdict& v) {
  const std::string counts = std::to_string(v.visible) + " VISIBLE, " + std::to_string(v.hidden) + " HIDDEN, " +
                             std::to_string(v.rejected.size()) + " rejected";
  const std::string what = v.cells.empty() ? " objects" : " answers of " + std::to_string(v.cells.size()) + " cells";
  v.verified = v.rejected.empty();
  v.message = v.verified ? "VERIFIED: " + std::to_string(v.visible + v.hidden) + what + " (" + counts + ")"
                         : "REJECTED: " + std::to_string(v.rejected.size()) + " of " +
                               std::to_string(v.visible + v.hidden + static_cast<long>(v.rejected.size())) + what +
                               " (" + counts + ")";
}

using Clock = std::chrono::steady_clock;

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Object K's files in order: numbers by value, then any other name.
bool object_before(const std::string& a, const std::string& b) {
  auto number = [](const std::string& s) {
    return !s.empty() && s.size() < 10 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  const bool na = number(a), nb = number(b);
  if (na != nb) return na;
  if (na) return std::stol(a) < std::stol(b);
  return a < b;
}

// The query file's "source" line (empty when it has none: check_visible
// rejects it then).
std::string source_line(const std::string& query) {
  std::istringstream in(query);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("source ", 0) == 0) return line;
  return std::string();
}

}  // namespace

double seconds_left(double time_limit, std::chrono::steady_clock::time_point start) {
  if (time_limit <= 0) return 0;
  const double left = time_limit - std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return left <= 0 ? 1e-9 : left;
}

void stopped_at(PvsVerdict& v, const Verdict& one, double time_limit, const std::string& where,
                const std::string& counted) {
  v.limit_exceeded = one.limit_exceeded;
  v.internal_error = one.internal_error;
  const bool time = one.limit_exceeded && one.message.rfind("STOPPED: the time limit", 0) == 0;
  v.message = time ? "STOPPED: the time limit of " + std::to_string(time_limit) + " s was reached at " + where +
                         " (" + std::to_string(v.visible + v.hidden) + " " + counted +
                         " verified before it); the PVS is not verified"
                   : one.message + " (at " + where + ")";
}

PvsVerdict check_pvs_dir(const std::string& dir, double time_limit) {
  const auto start = Clock::now();
  PvsVerdict v;
  auto finish = [&](PvsVerdict& r) -> PvsVerdict {
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return r;
  };
  auto malformed = [&](const std::string& what) {
    v.malformed = true;
    v.message = "REJECTED: " + what;
    return finish(v);
  };
  try {
    const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
    Input s;
    if (!s.open(base + kVisibleScene)) return malformed(base + kVisibleScene + ": cannot open the scene");
    Scene scene;
    try {
      scene = s.scene();
    } catch (const std::exception& e) {
      return malformed(e.what());
    }
    const std::string objects_dir = base + kPvsObjects;
    struct stat st;
    if (::stat((base + kPvsCells).c_str(), &st) == 0) {
      if (::stat(objects_dir.c_str(), &st) == 0)
        return malformed(base + ": holds both objects/ (the PVS of one source) and cells/ (of view cells)");
      check_pvs_cells(scene, base, v, time_limit, start);
      if (!v.malformed && !v.limit_exceeded && !v.internal_error) summarize(v);
      return finish(v);
    }
    DIR* d = ::opendir(objects_dir.c_str());
    if (!d) return malformed(objects_dir + "/: cannot open the directory of the objects");
    std::map<std::string, int> names;  // K -> 1 query, 2 certificate, 3 both
    for (dirent* e; (e = ::readdir(d));) {
      const std::string n = e->d_name;
      if (n.find(".tmp.") != std::string::npos) continue;  // a writer's temporary
      if (ends_with(n, ".pspquery")) names[n.substr(0, n.size() - 9)] |= 1;
      else if (ends_with(n, ".pspvcert")) names[n.substr(0, n.size() - 9)] |= 2;
    }
    ::closedir(d);
    std::vector<std::string> order;
    for (const auto& [k, _] : names) order.push_back(k);
    std::sort(order.begin(), order.end(), object_before);
    long queries = 0;
    std::string first_source, first_query;
    for (const std::string& k : order) {
      const std::string qname = std::string(kPvsObjects) + "/" + k + ".pspquery";
      const std::string cname = std::string(kPvsObjects) + "/" + k + ".pspvcert";
      const int have = names[k];
      if (!(have & 1)) {
        v.rejected.push_back({cname, "REJECTED: " + cname + ": a certificate without its query " + qname});
        continue;
      }
      ++queries;
      if (!(have & 2)) {
        v.rejected.push_back({qname, "REJECTED: " + cname + ": cannot open the certificate"});
        continue;
      }
      std::ifstream qf(base + qname, std::ios::binary);
      std::ostringstream qtext;
      qtext << qf.rdbuf();
      if (!qf) {
        v.rejected.push_back({qname, "REJECTED: " + qname + ": cannot read the query"});
        continue;
      }
      // One PVS is the answers from one source (shards of other runs must not mix in).
      const std::string src = source_line(qtext.str());
      if (!src.empty()) {
        if (first_source.empty()) first_source = src, first_query = qname;
        else if (src != first_source) {
          v.rejected.push_back({qname, "REJECTED: " + qname + ": from another source than " + first_query});
          continue;
        }
      }
      std::ifstream cf(base + cname, std::ios::binary);
      if (!cf) {
        v.rejected.push_back({qname, "REJECTED: " + cname + ": cannot open the certificate"});
        continue;
      }
      std::istringstream qin(qtext.str());
      const Verdict one =
          check_visible(scene, qin, base + qname, cf, base + cname, seconds_left(time_limit, start));
      v.work += one.work;
      v.certificate_bytes += one.certificate_bytes;
      if (one.limit_exceeded || one.internal_error) {
        stopped_at(v, one, time_limit, qname, "objects");
        return finish(v);
      }
      if (one.verified) (one.answer == "VISIBLE" ? v.visible : v.hidden) += 1;
      else v.rejected.push_back({qname, one.message});
    }
    if (queries == 0 && v.rejected.empty()) return malformed(objects_dir + "/: no object's query (*.pspquery)");
    summarize(v);
    return finish(v);
  } catch (const std::bad_alloc&) {
    v.limit_exceeded = true;
    v.message = "STOPPED: out of memory while checking; nothing verified";
  } catch (const std::exception& e) {
    v.internal_error = true;
    v.message = std::string("ERROR: an internal error of the checker: ") + e.what() + "; nothing verified";
  }
  return finish(v);
}

}  // namespace psp::check
