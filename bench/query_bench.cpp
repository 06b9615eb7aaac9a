#include "bench/query_bench.hpp"

#include "bench/bench_util.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/mesh_scene.hpp"
#include "exact/core/query_scenes.hpp"
#include "exact/core/source.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/shaft.hpp"
#include "exact/query/visible.hpp"
#include "exact/query/visible_files.hpp"
#include "checker/visible_check.hpp"
#include "exact/core/scene.hpp"

#include <malloc.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <type_traits>

namespace psp::bench {

namespace {

// ---- a query in a child process, under a time budget -------------------

// What a child sends back: one record per repeat (or one failure).
struct Record {
  char kind = 'R';  // 'R' a run, 'E' an error (what), 'P' a PVS run, 'C' the certified run and its check
  int visible = 0;
  double geometry_seconds = 0;  // the scene's SceneGeometry (whatever the source: once per scene)
  double setup_seconds = 0;     // VisibilityQuery's construction for the source (clipping, back faces)
  VisibleStats stats;
  long faces_searched = 0;   // target faces whose shaft was searched
  long pvs_visible = 0, pvs_hidden = 0;
  double pvs_seconds = 0;
  long pvs_cells = 0;
  // 'C': the query again with its certificate (setup + answer), the
  // certificate's bytes, and the independent checker's time on the written
  // texts (reading scene.off included, as psp check --visible does).
  double certified_seconds = 0, check_seconds = 0, check_read_seconds = 0;
  long certificate_bytes = 0;
  int check_verified = 0;
  char what[240] = {};
};
static_assert(std::is_trivially_copyable<Record>::value, "records go through a pipe");

struct Bounded {
  std::vector<Record> records;
  bool timed_out = false;
  bool crashed = false;     // the child died without an error record (a signal, memory)
  double peak_rss_mb = 0;   // the child's (its copy of the parent's pages included)
  double base_rss_mb = 0;   // the parent's resident memory when it forked
  double wall = 0;
  double cpu = 0;           // the child's user + system seconds (all its threads)
};

double rss_now_mb() {
  std::ifstream f("/proc/self/statm");
  long pages = 0, resident = 0;
  if (!(f >> pages >> resident)) return 0;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / (1024.0 * 1024.0);
}

bool write_all(int fd, const void* data, size_t n) {
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

Record error_record(const char* what) {
  Record r;
  r.kind = 'E';
  std::snprintf(r.what, sizeof r.what, "%s", what);
  return r;
}

// Runs body(emit) in a child; emit(record) sends a record to the parent.
// The child is killed once `budget` seconds have passed; the records it sent
// before then are kept.
template <class Body>
Bounded run_bounded(double budget, const Body& body) {
  Bounded b;
  // Freed heap the parent still holds would count in the child's peak: give it back first.
  ::malloc_trim(0);
  b.base_rss_mb = rss_now_mb();
  std::fflush(stdout);
  std::fflush(stderr);
  int fd[2];
  const Stopwatch wall;
  pid_t pid = -1;
  if (::pipe(fd) == 0) pid = ::fork();
  if (pid < 0) {  // no child: run here, unbounded
    try {
      body([&](const Record& r) { b.records.push_back(r); });
    } catch (const std::exception& e) {
      b.records.push_back(error_record(e.what()));
    }
    b.wall = wall.seconds();
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    b.peak_rss_mb = static_cast<double>(u.ru_maxrss) / 1024.0;
    return b;
  }
  if (pid == 0) {
    ::close(fd[0]);
    try {
      body([&](const Record& r) { write_all(fd[1], &r, sizeof r); });
    } catch (const std::exception& e) {
      const Record r = error_record(e.what());
      write_all(fd[1], &r, sizeof r);
    } catch (...) {
      const Record r = error_record("unknown exception");
      write_all(fd[1], &r, sizeof r);
    }
    ::close(fd[1]);
    ::_exit(0);
  }
  ::close(fd[1]);
  Record r;
  size_t have = 0;
  char* buf = reinterpret_cast<char*>(&r);
  for (;;) {
    const double left = budget - wall.seconds();
    if (left <= 0) {
      b.timed_out = true;
      break;
    }
    pollfd p{fd[0], POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min(left * 1000 + 1, 1e9)));
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0) continue;  // the deadline is checked above
    const ssize_t got = ::read(fd[0], buf + have, sizeof r - have);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) break;  // the child is done
    have += static_cast<size_t>(got);
    if (have == sizeof r) {
      b.records.push_back(r);
      have = 0;
    }
  }
  if (b.timed_out) ::kill(pid, SIGKILL);
  ::close(fd[0]);
  int status = 0;
  rusage u{};
  while (::wait4(pid, &status, 0, &u) < 0 && errno == EINTR) {
  }
  b.wall = wall.seconds();
  b.peak_rss_mb = static_cast<double>(u.ru_maxrss) / 1024.0;
  b.cpu = static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  if (!b.timed_out && (!WIFEXITED(status) || WEXITSTATUS(status) != 0)) b.crashed = true;
  return b;
}

// ---- one visible query -------------------------------------------------

struct QueryResult {
  std::string answer;  // VISIBLE, HIDDEN, TIMEOUT, ERROR
  std::string error;
  int repeats = 0;
  // medians; ms = geometry_ms + setup_ms + answer_ms (from scratch), prepared_ms = setup_ms + answer_ms
  double ms = 0, geometry_ms = 0, setup_ms = 0, answer_ms = 0, prepared_ms = 0, cull_ms = 0, search_ms = 0;
  // -1: not known (a query stopped at the budget knows only what culling keeps).
  long occluders = 0, after_cull = 0, in_play = 0, cells = 0, splits = 0;
  double rss_mb = 0;
  // The certified run (-1: not run, e.g. no budget left): its time
  // (prepared: setup + answer), the certificate's size, the check's time.
  double certified_ms = -1, check_ms = -1, check_read_ms = -1;
  long certificate_kb = -1;
  bool check_verified = false;
  bool answered() const { return answer == "VISIBLE" || answer == "HIDDEN"; }
};

// What shaft culling keeps for every target face with a part beyond the
// source (shaft.hpp's public tests, as visible.cpp applies them), summed:
// for a query stopped at the budget, which has no statistics.
long culling_survivors(const Scene& scene, const Source& source, const std::vector<int>& target) {
  long kept = 0;
  for (const int f : target) {
    const auto face = beyond_source(source, scene.polygons[static_cast<size_t>(f)]);
    if (!face) continue;
    const Shaft shaft(source, *face);
    for (size_t k = 0; k < scene.polygons.size(); ++k) {
      if (std::find(target.begin(), target.end(), static_cast<int>(k)) != target.end()) continue;
      if (!overlap(outward_box(scene.polygons[k].vertices), shaft.box())) continue;
      const auto part = beyond_source(source, scene.polygons[k]);
      if (part && !shaft.misses(*part)) ++kept;
    }
  }
  return kept;
}

// The target faces whose shafts the search walks (visible.cpp's loop): the
// faces with a part beyond the source, up to the witness's face when early
// exit stops there.
long faces_searched(const Scene& scene, const Source& source, const std::vector<int>& target,
                    const VisibleAnswer& a) {
  long n = 0;
  for (const int f : target) {
    if (!beyond_source(source, scene.polygons[static_cast<size_t>(f)])) continue;
    ++n;
    if (a.visible && f == a.witness_face) break;
  }
  return n;
}

QueryResult run_query(const Scene& scene, const Source& source, const std::vector<int>& target,
                      const QueryBenchOptions& o) {
  const int repeats = std::max(1, o.repeats);
  const double budget = o.budget;
  const Bounded b = run_bounded(budget, [&](const auto& emit) {
    const Stopwatch total;
    for (int i = 0; i < repeats; ++i) {
      const Stopwatch t;
      const auto geometry = std::make_shared<const SceneGeometry>(scene);
      geometry->closed_meshes();  // made on first use; whatever the source, so timed here
      Record r;
      r.geometry_seconds = t.seconds();
      const Stopwatch ts;
      const VisibilityQuery q(geometry, source);
      r.setup_seconds = ts.seconds();
      const VisibleAnswer a = q.answer(target);
      r.visible = a.visible ? 1 : 0;
      r.stats = a.stats;
      r.faces_searched = i == 0 ? faces_searched(scene, source, target, a) : 0;
      emit(r);
      // Another run only when it fits in what is left of the budget.
      if (total.seconds() + t.seconds() > budget * 0.9) break;
    }
    // Once more with the certificate, then the independent check of it
    // (when the budget still has room for about both).
    if (total.seconds() * 4 > budget) return;
    const auto geometry = std::make_shared<const SceneGeometry>(scene);
    geometry->closed_meshes();
    VisibleOptions co;
    co.certify = true;
    Record c;
    c.kind = 'C';
    const Stopwatch tc;
    const VisibleAnswer a = VisibilityQuery(geometry, source, co).answer(target);
    c.certified_seconds = tc.seconds();
    if (a.uncertified) {
      std::snprintf(c.what, sizeof c.what, "%ld facts not certified", a.uncertified);
      c.check_seconds = -1;
      emit(c);
      return;
    }
    const VisibleCertificateFiles files = visible_certificate_files(scene, source, target, a);
    c.certificate_bytes = static_cast<long>(files.certificate.size());
    // PSP_BENCH_KEEP_CERTS=DIR keeps each certificate directory (DIR/q<pid>),
    // to time `psp check --visible` on the benchmark's own queries.
    if (const char* keep = std::getenv("PSP_BENCH_KEEP_CERTS"))
      write_visible_certificate(std::string(keep) + "/q" + std::to_string(getpid()), files);
    const Stopwatch tk;
    const Scene read = parse_off(files.scene, "scene.off");
    c.check_read_seconds = tk.seconds();
    std::istringstream query(files.query), certificate(files.certificate);
    const check::Verdict v = check::check_visible(read, query, "query.pspquery", certificate, "certificate.pspvcert");
    c.check_seconds = tk.seconds();
    c.check_verified = v.verified ? 1 : 0;
    if (!v.verified) std::snprintf(c.what, sizeof c.what, "%s", v.message.c_str());
    emit(c);
  });
  QueryResult res;
  res.rss_mb = b.peak_rss_mb;
  std::vector<double> ms, geometry, setup, ans, prepared, cull, search;
  std::vector<Record> runs;
  for (const Record& r : b.records) {
    if (r.kind == 'C') {
      res.certified_ms = 1e3 * r.certified_seconds;
      res.check_ms = r.check_seconds < 0 ? -1 : 1e3 * r.check_seconds;
      res.check_read_ms = r.check_seconds < 0 ? -1 : 1e3 * r.check_read_seconds;
      res.certificate_kb = r.check_seconds < 0 ? -1 : (r.certificate_bytes + 1023) / 1024;
      res.check_verified = r.check_verified != 0;
      if (r.what[0]) res.error = std::string("certificate: ") + r.what;
      continue;
    }
    runs.push_back(r);
  }
  for (const Record& r : runs) {
    if (r.kind == 'E') {
      res.answer = "ERROR";
      res.error = r.what;
      return res;
    }
    ++res.repeats;
    geometry.push_back(1e3 * r.geometry_seconds);
    setup.push_back(1e3 * r.setup_seconds);
    ans.push_back(1e3 * r.stats.seconds);
    prepared.push_back(1e3 * (r.setup_seconds + r.stats.seconds));
    ms.push_back(1e3 * (r.geometry_seconds + r.setup_seconds + r.stats.seconds));
    cull.push_back(1e3 * r.stats.seconds_cull);
    search.push_back(1e3 * r.stats.seconds_search);
  }
  if (runs.empty()) {
    res.answer = b.timed_out ? "TIMEOUT" : "ERROR";
    if (b.crashed) res.error = "the query's process died";
    res.ms = 1e3 * b.wall;
    res.geometry_ms = res.setup_ms = res.answer_ms = res.prepared_ms = res.cull_ms = res.search_ms = -1;
    res.in_play = res.cells = res.splits = -1;
    res.occluders = static_cast<long>(scene.polygons.size() - target.size());
    res.after_cull = b.timed_out ? culling_survivors(scene, source, target) : -1;
    return res;
  }
  const Record& first = runs.front();
  res.answer = first.visible ? "VISIBLE" : "HIDDEN";
  res.ms = median(ms), res.geometry_ms = median(geometry), res.setup_ms = median(setup);
  res.answer_ms = median(ans), res.prepared_ms = median(prepared);
  res.cull_ms = median(cull), res.search_ms = median(search);
  const VisibleStats& s = first.stats;
  res.occluders = s.occluders;
  // Summed over the faces searched, as occluders_in_play is.
  res.after_cull = first.faces_searched * (s.occluders - s.behind_source) - s.culled;
  res.in_play = s.occluders_in_play;
  res.cells = s.cells;
  res.splits = s.splits;
  return res;
}

// How many cores `threads` busy threads get right now (their CPU time over
// the wall time of 0.5 s): on a shared machine, what jobs=2 can gain at most.
double cores_available(int threads) {
  rusage u0{}, u1{};
  getrusage(RUSAGE_SELF, &u0);
  const Stopwatch wall;
  std::vector<std::thread> busy;
  for (int t = 0; t < threads; ++t)
    busy.emplace_back([&wall] {
      volatile unsigned long x = 0;
      while (wall.seconds() < 0.5) x = x + 1;
    });
  for (auto& t : busy) t.join();
  getrusage(RUSAGE_SELF, &u1);
  auto secs = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return (secs(u1.ru_utime) - secs(u0.ru_utime) + secs(u1.ru_stime) - secs(u0.ru_stime)) / wall.seconds();
}

// ---- output --------------------------------------------------------------

// The machine is shared: the load when a section starts says how far to trust it.
void print_load() {
  std::ifstream f("/proc/loadavg");
  double one = 0, five = 0;
  if (f >> one >> five)
    std::printf("# load average %.2f (1 min), %.2f (5 min) on %ld cores\n", one, five, sysconf(_SC_NPROCESSORS_ONLN));
}

std::FILE* open_csv(const std::string& out, const std::string& name, const char* header) {
  if (out.empty()) return nullptr;
  make_directories(out);
  std::FILE* f = std::fopen((out + "/" + name).c_str(), "w");
  if (f) std::fprintf(f, "%s\n", header);
  return f;
}

struct Goal {
  std::string goal, measured, verdict, detail;
};
std::vector<Goal>& goals() {
  static std::vector<Goal> g;
  return g;
}

// goals_SECTION.csv: each section's own, so that a section run alone keeps the other's.
void write_goals(const std::string& out, const std::string& section) {
  std::FILE* csv = open_csv(out, "goals_" + section + ".csv", "goal,measured,verdict,detail");
  if (!csv) return;
  for (const Goal& g : goals())
    std::fprintf(csv, "\"%s\",\"%s\",%s,\"%s\"\n", g.goal.c_str(), g.measured.c_str(), g.verdict.c_str(),
                 g.detail.c_str());
  std::fclose(csv);
  goals().clear();
}

std::string fmt(const char* f, double x) {
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

void add_goal(const std::string& goal, const std::string& measured, bool met, const std::string& detail) {
  goals().push_back({goal, measured, met ? "met" : "missed", detail});
  std::printf("  goal %-50s measured %-22s %-6s %s\n", goal.c_str(), measured.c_str(), met ? "met" : "missed",
              detail.c_str());
}

constexpr const char* kVisibleHeader =
    "%-8s %-20s %7s %-14s %-8s %3s %10s %9s %9s %9s %9s %8s %9s %8s %8s %7s %9s %9s %8s %7s %8s\n";
constexpr const char* kVisibleCsv =
    "kind,scene,triangles,pose,target,answer,repeats,ms,geometry_ms,setup_ms,answer_ms,prepared_ms,occluders,"
    "after_cull,in_play,cells,"
    "splits,cull_ms,search_ms,rss_mb,certified_ms,certificate_kb,check_ms,check_read_ms,check_verified";

void print_visible_header() {
  std::printf(kVisibleHeader, "kind", "scene", "polys", "pose", "answer", "rep", "ms", "geom_ms", "setup_ms",
              "answer_ms", "prep_ms",
              "occl", "culled_to", "in_play", "cells", "splits", "cull_ms", "search_ms", "cert_ms", "cert_kb", "check_ms");
}

// A number for the table ("-" when not known) and for the CSV (empty then).
std::string num(long x, bool csv) { return x < 0 ? (csv ? "" : "-") : std::to_string(x); }
std::string num(double x, bool csv) {
  if (x < 0) return csv ? "" : "-";
  char b[32];
  std::snprintf(b, sizeof b, csv ? "%g" : "%.2f", x);
  return b;
}

void print_visible(std::FILE* csv, const std::string& kind, const std::string& scene, long polys,
                   const std::string& pose, const std::string& target, const QueryResult& r) {
  auto t = [](auto x) { return num(x, false); };
  std::printf("%-8s %-20s %7ld %-14s %-8s %3d %10.2f %9s %9s %9s %9s %8s %9s %8s %8s %7s %9s %9s %8s %7s %8s%s%s\n", kind.c_str(),
              scene.c_str(), polys, pose.c_str(), r.answer.c_str(), r.repeats, r.ms, t(r.geometry_ms).c_str(),
              t(r.setup_ms).c_str(), t(r.answer_ms).c_str(), t(r.prepared_ms).c_str(), t(r.occluders).c_str(), t(r.after_cull).c_str(), t(r.in_play).c_str(),
              t(r.cells).c_str(), t(r.splits).c_str(), t(r.cull_ms).c_str(), t(r.search_ms).c_str(),
              t(r.certified_ms).c_str(), t(r.certificate_kb).c_str(), t(r.check_ms).c_str(),
              r.error.empty() ? "" : "  ", r.error.c_str());
  auto c = [](auto x) { return num(x, true); };
  if (csv)
    std::fprintf(csv, "%s,%s,%ld,%s,%s,%s,%d,%g,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%s,%g,%s,%s,%s,%s,%d\n", kind.c_str(), scene.c_str(),
                 polys, pose.c_str(), target.c_str(), r.answer.c_str(), r.repeats, r.ms, c(r.geometry_ms).c_str(),
                 c(r.setup_ms).c_str(), c(r.answer_ms).c_str(), c(r.prepared_ms).c_str(), c(r.occluders).c_str(), c(r.after_cull).c_str(), c(r.in_play).c_str(),
                 c(r.cells).c_str(), c(r.splits).c_str(), c(r.cull_ms).c_str(), c(r.search_ms).c_str(), r.rss_mb,
                 c(r.certified_ms).c_str(), c(r.certificate_kb).c_str(), c(r.check_ms).c_str(), c(r.check_read_ms).c_str(), r.check_verified ? 1 : 0);
  std::fflush(stdout);
  if (csv) std::fflush(csv);
}

// ---- mesh poses ----------------------------------------------------------

struct Bounds {
  Rat lo[3], hi[3];
};

Bounds bounds(const Scene& s) {
  Bounds b;
  bool first = true;
  for (const auto& p : s.polygons)
    for (const Point3& v : p.vertices) {
      const Rat* c[3] = {&v.x, &v.y, &v.z};
      for (int a = 0; a < 3; ++a) {
        if (first || *c[a] < b.lo[a]) b.lo[a] = *c[a];
        if (first || *c[a] > b.hi[a]) b.hi[a] = *c[a];
      }
      first = false;
    }
  return b;
}

// x rounded to a multiple of `unit` (a power of two): short exact numbers.
Rat snap(double x, const Rat& unit) {
  Rat r(Rat(Int(static_cast<long>(std::llround(x / unit.get_d())))) * unit);
  r.canonicalize();
  return r;
}

Point3 axis_point(int a, const Rat& along, int b, const Rat& vb, int c, const Rat& vc) {
  Rat p[3];
  p[a] = along, p[b] = vb, p[c] = vc;
  return Point3{p[0], p[1], p[2]};
}

// A square in the plane x_a = at, centred on (cb, cc), half side h; its
// vertex order makes n_S point along `dir` (+1 or -1) on axis a.
std::vector<Point3> square(int a, const Rat& at, const Rat& cb, const Rat& cc, const Rat& h, int dir) {
  const int b = (a + 1) % 3, c = (a + 2) % 3;
  // (b, c, a) is right-handed: counter-clockwise in (b, c) turns about +a.
  std::vector<Point3> v = {axis_point(a, at, b, cb - h, c, cc - h), axis_point(a, at, b, cb + h, c, cc - h),
                           axis_point(a, at, b, cb + h, c, cc + h), axis_point(a, at, b, cb - h, c, cc + h)};
  if (dir < 0) std::reverse(v.begin(), v.end());
  return v;
}

Polygon polygon_of(const std::vector<Point3>& v) {
  Polygon p;
  p.vertices = v;
  return p;
}

struct Pose {
  std::string name;
  std::vector<Point3> source;
  std::vector<Point3> target;  // a square added to the scene (empty: a mesh face is the target)
  int face = -1;               // the mesh face, when a face is the target
};

const char* kAxis = "xyz";

// Poses around a mesh: for each axis, the source on the low side (and, for
// x, on the high side too), looking across; a small target square behind
// the middle (mostly HIDDEN), one at the silhouette's edge, and a large one
// (mostly VISIBLE past the mesh's outline); then mesh faces seen from the
// -x source: the nearest, the farthest and one on the outline.
std::vector<Pose> mesh_poses(const Scene& mesh, bool with_faces) {
  const Bounds bb = bounds(mesh);
  double lo[3], hi[3], ext = 0;
  for (int a = 0; a < 3; ++a) {
    lo[a] = bb.lo[a].get_d(), hi[a] = bb.hi[a].get_d();
    ext = std::max(ext, hi[a] - lo[a]);
  }
  // A power of two near ext / 1024: the poses' coordinates are multiples of it.
  const int e = static_cast<int>(std::floor(std::log2(ext))) - 10;
  Rat unit = e >= 0 ? Rat(Int(1) << e) : Rat(Int(1), Int(1) << -e);
  unit.canonicalize();
  std::vector<Pose> out;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const double eb = hi[b] - lo[b], ec = hi[c] - lo[c];
    const Rat cb = snap((lo[b] + hi[b]) / 2, unit), cc = snap((lo[c] + hi[c]) / 2, unit);
    const Rat low = snap(lo[a] - ext / 4, unit), high = snap(hi[a] + ext / 4, unit);
    const Rat hs = snap(ext / 40, unit);
    for (int side : {-1, +1}) {
      if (side > 0 && a != 0) continue;
      const Rat& src_at = side < 0 ? low : high;
      const Rat& tgt_at = side < 0 ? high : low;
      const std::vector<Point3> src = square(a, src_at, cb, cc, hs, -side);
      const std::string dir = std::string(side < 0 ? "+" : "-") + kAxis[a];
      out.push_back({dir + " small", src, square(a, tgt_at, cb, cc, snap(std::min(eb, ec) / 20, unit), -side), -1});
      out.push_back({dir + " rim", src,
                     square(a, tgt_at, snap((lo[b] + hi[b]) / 2 + eb / 2, unit), cc, snap(std::min(eb, ec) / 10, unit),
                            -side),
                     -1});
      out.push_back({dir + " large", src, square(a, tgt_at, cb, cc, snap(0.75 * std::max(eb, ec), unit), -side), -1});
    }
  }
  if (with_faces) {
    const std::vector<Point3> src = out.front().source;  // looking along +x
    int near = 0, far = 0, rim = 0;
    double nx = 1e300, fx = -1e300, ry = -1e300;
    for (size_t k = 0; k < mesh.polygons.size(); ++k) {
      double x = 0, y = 0;
      for (const Point3& v : mesh.polygons[k].vertices) x += v.x.get_d(), y += v.y.get_d();
      const double m = static_cast<double>(mesh.polygons[k].vertices.size());
      x /= m, y /= m;
      if (x < nx) nx = x, near = static_cast<int>(k);
      if (x > fx) fx = x, far = static_cast<int>(k);
      if (y > ry) ry = y, rim = static_cast<int>(k);
    }
    out.push_back({"+x face near", src, {}, near});
    out.push_back({"+x face far", src, {}, far});
    out.push_back({"+x face rim", src, {}, rim});
  }
  return out;
}

std::string base_name(const std::string& path) {
  const size_t s = path.find_last_of('/');
  std::string b = s == std::string::npos ? path : path.substr(s + 1);
  const size_t d = b.find_last_of('.');
  return d == std::string::npos ? b : b.substr(0, d);
}

bool readable(const std::string& path) {
  struct stat st{};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

std::vector<std::vector<int>> objects_of(const QueryScene& q) {
  std::vector<std::vector<int>> out;
  for (int k = 0; k < object_count(q); ++k) out.push_back(object_faces(q, k));
  return out;
}

// Medians over a set of queries' from-scratch and answer-only times.
struct Summary {
  std::vector<double> ms, answer_ms, prepared_ms;
  int timeouts = 0, errors = 0, count = 0;
  void add(const QueryResult& r) {
    ++count;
    if (r.answer == "TIMEOUT") {
      ++timeouts;
      ms.push_back(r.ms);  // at least the budget
      answer_ms.push_back(r.ms);
      prepared_ms.push_back(r.ms);
    } else if (r.answer == "ERROR") {
      ++errors;
    } else {
      ms.push_back(r.ms);
      answer_ms.push_back(r.answer_ms);
      prepared_ms.push_back(r.prepared_ms);
    }
  }
  int within(double limit) const {
    return static_cast<int>(std::count_if(ms.begin(), ms.end(), [&](double x) { return x <= limit; }));
  }
};

// The certified runs of the HIDDEN answers: their cost over the plain
// query's, and the check's over the query's from scratch (neither counting
// the reading of the scene; the check's reading of scene.off is reported).
struct CertificateSummary {
  std::vector<double> certified_ratio, check_ratio, check_ms, read_ms, kb;
  int rejected = 0, visible_checked = 0;
  void add(const QueryResult& r) {
    if (!r.answered() || r.check_ms < 0) return;
    if (!r.check_verified) ++rejected;
    if (r.answer != "HIDDEN") {
      visible_checked += r.check_verified ? 1 : 0;
      return;
    }
    certified_ratio.push_back(r.certified_ms / std::max(r.prepared_ms, 1e-3));
    // Both without reading the scene: the query's from-scratch time starts
    // from a Scene in memory too.
    check_ratio.push_back((r.check_ms - r.check_read_ms) / std::max(r.ms, 1e-3));
    check_ms.push_back(r.check_ms);
    read_ms.push_back(r.check_read_ms);
    kb.push_back(static_cast<double>(r.certificate_kb));
  }
};

void certificate_goals(const CertificateSummary& c) {
  const std::string counts = std::to_string(c.certified_ratio.size()) + " HIDDEN answers certified and checked, " +
                             std::to_string(c.visible_checked) + " VISIBLE witnesses checked";
  if (c.rejected) {
    // A rejected certificate is a bug of the solver or the checker: say so loudly.
    std::printf("  !! %d certificate(s) REJECTED by the checker (see the rows' notes)\n", c.rejected);
  }
  if (c.certified_ratio.empty()) {
    goals().push_back({"certified HIDDEN <= 3x the query", "-", "not run", "no HIDDEN answer certified"});
    goals().push_back({"check of a HIDDEN certificate <= the query", "-", "not run", "no HIDDEN answer certified"});
    std::printf("  goal certified HIDDEN answers: not measured (none)\n");
    return;
  }
  const double cr = median(c.certified_ratio), kr = median(c.check_ratio);
  const std::string rejected = c.rejected ? "; " + std::to_string(c.rejected) + " REJECTED" : "";
  add_goal("certified HIDDEN <= 3x the query", "median " + fmt("%.2f", cr) + "x", cr <= 3 && !c.rejected,
           counts + " (certified setup + answer over setup + answer; max " +
               fmt("%.2f", *std::max_element(c.certified_ratio.begin(), c.certified_ratio.end())) + "x)" + rejected);
  add_goal("check of a HIDDEN certificate <= the query", "median " + fmt("%.2f", kr) + "x", kr <= 1 && !c.rejected,
           "check over the query from scratch, neither reading the scene; median check " +
               fmt("%.2f", median(c.check_ms)) + " ms (reading scene.off " + fmt("%.2f", median(c.read_ms)) +
               " ms of it), certificate median " + fmt("%.0f", median(c.kb)) + " KiB" +
               rejected);
}

void time_goal(const std::string& goal, const Summary& s, double limit_ms) {
  if (s.ms.empty()) {
    goals().push_back({goal, "-", "not run", "no query answered"});
    std::printf("  goal %-50s not run (no query answered)\n", goal.c_str());
    return;
  }
  const double m = median(s.ms), a = median(s.answer_ms), p = median(s.prepared_ms);
  const int prepared_within =
      static_cast<int>(std::count_if(s.prepared_ms.begin(), s.prepared_ms.end(), [&](double x) { return x <= limit_ms; }));
  const double mx = *std::max_element(s.ms.begin(), s.ms.end());
  std::string detail = std::to_string(s.within(limit_ms)) + "/" + std::to_string(s.ms.size()) +
                       " queries within; max " + fmt("%.1f", mx) + " ms; with the scene prepared (SceneGeometry once) median " +
                       fmt("%.2f", p) + " ms, " + std::to_string(prepared_within) + " within; answer only (query prepared) median " +
                       fmt("%.2f", a) + " ms";
  if (s.timeouts) detail += "; " + std::to_string(s.timeouts) + " over the budget";
  if (s.errors) detail += "; " + std::to_string(s.errors) + " errors left out";
  add_goal(goal, "median " + fmt("%.2f", m) + " ms", m <= limit_ms, detail);
}

}  // namespace

// ---- the sections --------------------------------------------------------

bool parse_query_option(const std::string& flag, const std::function<std::string()>& value,
                        QueryBenchOptions& o) {
  auto ints = [](const std::string& s) {
    std::vector<int> v;
    std::stringstream ss(s);
    std::string x;
    while (std::getline(ss, x, ',')) v.push_back(std::atoi(x.c_str()));
    return v;
  };
  if (flag == "--meshes") o.meshes = value();
  else if (flag == "--mesh-names") {
    o.mesh_names.clear();
    std::stringstream ss(value());
    std::string x;
    while (std::getline(ss, x, ',')) o.mesh_names.push_back(x);
  } else if (flag == "--max-triangles") o.max_triangles = std::atol(value().c_str());
  else if (flag == "--repeats") o.repeats = std::max(1, std::atoi(value().c_str()));
  else if (flag == "--budget") o.budget = std::atof(value().c_str());
  else if (flag == "--pvs-budget") o.pvs_budget = std::atof(value().c_str());
  else if (flag == "--city-sizes") o.city_sizes = ints(value());
  else if (flag == "--city-cells") o.city_cells = std::max(1, std::atoi(value().c_str()));
  else if (flag == "--pvs-cities") o.pvs_cities = ints(value());
  else if (flag == "--jobs") o.jobs = ints(value());
  else if (flag == "--no-mesh-faces") o.mesh_faces = false;
  else return false;
  return true;
}

const char* query_options_usage() {
  return "[--meshes DIR] [--mesh-names a,b] [--max-triangles N] [--repeats K] [--budget S] [--pvs-budget S] "
         "[--city-sizes 100,1000,10000] [--city-cells K] [--pvs-cities 100,1000] [--jobs 1,2] [--no-mesh-faces]";
}

void visible_section(const QueryBenchOptions& o) {
  std::printf("\n# From-region queries (issue 12): is the target VISIBLE from the source (SPEC §8)\n"
              "# ms = from scratch (setup: clipping and box trees, + answer), median of up to %d runs, each query\n"
              "# stopped after %g s (TIMEOUT); culled_to = occluders after shaft culling and in_play = those some\n"
              "# line to the target can cross, both summed over the target faces searched; then once more with\n"
              "# --certify: cert_ms (setup + answer, certified), cert_kb, check_ms (the independent checker, reading\n"
              "# scene.off included)\n",
              o.repeats, o.budget);
  print_load();
  std::FILE* csv = open_csv(o.out, "visible.csv", kVisibleCsv);
  Summary small_meshes, big_city;
  CertificateSummary certificates;

  // Real meshes.
  std::vector<std::string> found;
  if (o.meshes.empty()) {
    std::printf("# meshes: none given (--meshes DIR; bench/query_bench.sh extracts libcgal-demo's): "
                "procedural scenes only\n");
  } else {
    for (const auto& name : o.mesh_names) {
      const std::string path = o.meshes + "/" + name + ".off";
      if (readable(path)) found.push_back(path);
      else std::printf("# mesh %s: not in %s, skipped\n", name.c_str(), o.meshes.c_str());
    }
    if (found.empty()) std::printf("# meshes: none found in %s: procedural scenes only\n", o.meshes.c_str());
  }
  if (!found.empty()) {
    std::printf("\n## Meshes: the mesh between a source square (1/20 of the mesh's size, 1/4 of it away from the\n"
                "## bounding box) and a target square beyond it (small: behind the middle; rim: at the outline's\n"
                "## edge; large: 1.5 times the mesh's width), or a mesh face as the target (near/far/rim seen\n"
                "## from the -x side)\n");
    print_visible_header();
  }
  for (const auto& path : found) {
    const std::string name = base_name(path);
    Scene mesh;
    MeshReport report;
    const Stopwatch read;
    try {
      MeshOptions mo;
      mo.skip_degenerate = true;
      mesh = read_mesh_scene(path, mo, &report);
    } catch (const std::exception& e) {
      std::printf("# mesh %s: not read: %s\n", name.c_str(), e.what());
      continue;
    }
    const long tris = static_cast<long>(mesh.polygons.size());
    std::printf("# %s: %ld polygons (%zu faces in the file, %zu degenerate skipped), read in %.2f s\n",
                name.c_str(), tris, report.file_faces, report.skipped_degenerate, read.seconds());
    if (tris > o.max_triangles) {
      std::printf("# %s: %ld triangles > --max-triangles %ld: skipped\n", name.c_str(), tris, o.max_triangles);
      continue;
    }
    for (const Pose& pose : mesh_poses(mesh, o.mesh_faces)) {
      Source source;
      try {
        source = make_source(pose.source);
      } catch (const std::exception& e) {
        std::printf("# %s %s: bad source: %s\n", name.c_str(), pose.name.c_str(), e.what());
        continue;
      }
      std::vector<int> target;
      if (pose.target.empty()) {
        target = {pose.face};
      } else {
        mesh.polygons.push_back(polygon_of(pose.target));
        target = {static_cast<int>(mesh.polygons.size() - 1)};
      }
      const QueryResult r = run_query(mesh, source, target, o);
      if (!pose.target.empty()) mesh.polygons.pop_back();
      print_visible(csv, "mesh", name, tris, pose.name,
                    pose.target.empty() ? "face " + std::to_string(pose.face) : "square", r);
      if (tris <= 50000) small_meshes.add(r);
      certificates.add(r);
    }
  }

  // Cities.
  if (!o.city_sizes.empty()) {
    std::printf("\n## Cities (city_scene, 5 quads a box, ground): the scene's own street-level source (a face of a\n"
                "## view cell) and target box, view cells 0..%d\n",
                o.city_cells - 1);
    print_visible_header();
  }
  for (const int n : o.city_sizes) {
    for (int cell = 0; cell < o.city_cells; ++cell) {
      CityOptions co;
      co.boxes = n;
      co.view_cell = cell;
      QueryScene q;
      try {
        q = city_scene(co);
      } catch (const std::exception& e) {
        std::printf("# city %d: %s\n", n, e.what());
        break;
      }
      const Source source = make_source(q.source);
      const std::vector<int> target = object_faces(q, q.target);
      const QueryResult r = run_query(q.scene, source, target, o);
      print_visible(csv, "city", "city-" + std::to_string(n), static_cast<long>(q.scene.polygons.size()),
                    "cell " + std::to_string(cell), "box " + std::to_string(q.target), r);
      if (n == 10000) big_city.add(r);
      certificates.add(r);
    }
  }
  if (csv) std::fclose(csv);
  std::printf("\n# Goals (issue 12) against the measured medians\n");
  if (!found.empty()) time_goal("visible <= 10 ms per query, meshes <= 50k triangles", small_meshes, 10);
  else {
    goals().push_back({"visible <= 10 ms per query, meshes <= 50k triangles", "-", "not run", "no meshes"});
    std::printf("  goal visible <= 10 ms per query on meshes: not measured (no meshes)\n");
  }
  if (std::find(o.city_sizes.begin(), o.city_sizes.end(), 10000) != o.city_sizes.end())
    time_goal("visible <= 100 ms per query, 10,000-box city", big_city, 100);
  certificate_goals(certificates);
  write_goals(o.out, "visible");
}

void pvs_section(const QueryBenchOptions& o) {
  std::printf("\n# Potentially visible sets (issue 12): every object's answer; one run each, stopped after %g s;\n"
              "# peak = the run's process (a fork of the benchmark: base of it was there before); cpu_s = its\n"
              "# user + system time over all threads (cpu_s / seconds near 2 when jobs=2 ran in parallel);\n"
              "# cores = what two busy threads got right after the run (the machine is shared)\n",
              o.pvs_budget);
  print_load();
  std::printf("# a control: 1 busy thread got %.2f cores, 2 busy threads %.2f cores just now\n", cores_available(1),
              cores_available(2));
  std::FILE* csv = open_csv(o.out, "pvs.csv",
                            "scene,polygons,objects,source,jobs,status,seconds,cpu_seconds,cores_after,peak_rss_mb,"
                            "base_rss_mb,visible,hidden,cells");
  std::printf("%-12s %7s %7s %-10s %4s %-8s %9s %9s %6s %9s %9s %7s %7s %9s\n", "scene", "polys", "objects",
              "source", "jobs", "status", "seconds", "cpu_s", "cores", "peak_MiB", "base_MiB", "VISIBLE", "HIDDEN",
              "cells");
  struct Run {
    std::string scene;
    int jobs;
    std::string status;
    double seconds, rss;
  };
  std::vector<Run> runs;
  auto measure = [&](const std::string& scene_name, const QueryScene& q, bool view_cell) {
    const auto objects = objects_of(q);
    for (const int jobs : o.jobs) {
      const Bounded b = run_bounded(o.pvs_budget, [&](const auto& emit) {
        PvsOptions po;
        po.jobs = jobs;
        const PvsResult r =
            view_cell ? pvs(q.scene, *q.view_cell, objects, po) : pvs(q.scene, make_source(q.source), objects, po);
        Record rec;
        rec.kind = 'P';
        rec.pvs_visible = r.visible, rec.pvs_hidden = r.hidden, rec.pvs_seconds = r.seconds;
        for (const auto& e : r.entries) rec.pvs_cells += e.answer.stats.cells;
        emit(rec);
      });
      std::string status = "ok", what;
      Record rec;
      if (b.records.empty()) {
        status = b.timed_out ? "TIMEOUT" : "ERROR";
        rec.pvs_seconds = b.wall;
        if (b.crashed) what = "the run's process died";
      } else if (b.records.front().kind == 'E') {
        status = "ERROR";
        what = b.records.front().what;
      } else {
        rec = b.records.front();
      }
      const double cores = cores_available(2);
      const char* from = view_cell ? "view cell" : "source";
      std::printf("%-12s %7zu %7zu %-10s %4d %-8s %9.2f %9.2f %6.2f %9.1f %9.1f %7ld %7ld %9ld%s%s\n",
                  scene_name.c_str(), q.scene.polygons.size(), objects.size(), from, jobs, status.c_str(),
                  rec.pvs_seconds, b.cpu, cores, b.peak_rss_mb, b.base_rss_mb, rec.pvs_visible, rec.pvs_hidden,
                  rec.pvs_cells, what.empty() ? "" : "  ", what.c_str());
      if (csv) {
        std::fprintf(csv, "%s,%zu,%zu,%s,%d,%s,%g,%g,%g,%g,%g,%ld,%ld,%ld\n", scene_name.c_str(),
                     q.scene.polygons.size(), objects.size(), from, jobs, status.c_str(), rec.pvs_seconds, b.cpu,
                     cores, b.peak_rss_mb, b.base_rss_mb, rec.pvs_visible, rec.pvs_hidden, rec.pvs_cells);
        std::fflush(csv);
      }
      std::fflush(stdout);
      runs.push_back({scene_name, jobs, status, rec.pvs_seconds, b.peak_rss_mb});
    }
  };
  for (const int n : o.pvs_cities) {
    CityOptions co;
    co.boxes = n;
    measure("city-" + std::to_string(n), city_scene(co), true);
  }
  TerrainOptions to;
  to.cells = 10;
  measure("terrain-200", terrain_scene(to), false);
  if (csv) std::fclose(csv);

  std::printf("\n# Goals (issue 12) against the measured times\n");
  for (const Run& r : runs) {
    const std::string jobs = " (jobs=" + std::to_string(r.jobs) + ")";
    const bool ok = r.status == "ok";
    const std::string t = (ok ? "" : r.status + " after ") + fmt("%.2f s", r.seconds);
    if (r.scene == "city-1000") {
      add_goal("PVS of a 1,000-box-city view cell < 10 s" + jobs, t, ok && r.seconds < 10, "");
      add_goal("PVS of a 1,000-box-city view cell < 1 GiB" + jobs, fmt("peak %.0f MiB", r.rss), ok && r.rss < 1024,
               "the whole process, scene included");
    } else if (r.scene == "terrain-200") {
      add_goal("every face of the 200-triangle terrain < 30 s" + jobs, t, ok && r.seconds < 30, "");
    }
  }
  write_goals(o.out, "pvs");
}

void query_bench_finish(const QueryBenchOptions& o) {
  if (o.out.empty()) return;
  std::fflush(stdout);
  const std::string cmd = "/usr/bin/python3 '" PSP_SOURCE_DIR "/scripts/plot_query_bench.py' '" + o.out + "'";
  if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "psp_bench: plotting failed: %s\n", cmd.c_str());
}

}  // namespace psp::bench
