#include "exact/tools/pipeline.hpp"

#include "exact/tree/ray_engine.hpp"

#include <cfenv>
#include <chrono>
#include <stdexcept>

namespace psp {

CutMethod parse_cut_method(const std::string& name) {
  if (name == "rays") return CutMethod::Rays;
  if (name == "lp") return CutMethod::Lp;
  throw std::invalid_argument("unknown cut test '" + name + "' (rays or lp)");
}

std::string to_string(CutMethod m) { return m == CutMethod::Rays ? "rays" : "lp"; }

ArithMode parse_arith(const std::string& name) {
  std::string names;
  for (const auto& a : kArithModes) {
    if (name == a.name) return a.mode;
    names += (names.empty() ? "" : ", ") + std::string(a.name);
  }
  throw std::invalid_argument("unknown arithmetic '" + name + "' (" + names + ")");
}

std::string to_string(ArithMode m) {
  for (const auto& a : kArithModes)
    if (a.mode == m) return a.name;
  return "?";
}

namespace {

// The filters' error bounds and the float build assume IEEE round-to-nearest
// (proofs-notes/interval-filter.md). A host program may have changed it (PPL
// leaves it rounding upwards); the build runs in the default mode and the
// caller's mode is restored afterwards.
class RoundToNearest {
 public:
  RoundToNearest() : saved_(std::fegetround()) {
    if (saved_ != FE_TONEAREST) std::fesetround(FE_TONEAREST);
  }
  ~RoundToNearest() {
    if (saved_ != FE_TONEAREST) std::fesetround(saved_);
  }
  RoundToNearest(const RoundToNearest&) = delete;
  RoundToNearest& operator=(const RoundToNearest&) = delete;

 private:
  int saved_;
};

// The depth-first build with o's progress, budget, laziness and threads.
template <class Engine>
void run_builder(Engine& e, const PipelineOptions& o, PipelineResult& r, bool lazy) {
  DepthFirstBuilder<Engine> b(r.tree, e, o.progress, lazy, o.budget);
  b.set_threads(o.threads);
  b.set_slots(o.slots);
  r.build_seconds = b.run().seconds;
  r.skipped_splits = b.skipped_splits;
  r.threads = b.threads_used();
  r.hand_overs = b.hand_overs();
}

// The ray engines, exact or float: one build, the same counters.
template <class Engine>
void build_with_rays(Engine& e, const PipelineOptions& o, PipelineResult& r) {
  run_builder(e, o, r, o.lazy_leaves);
  r.cut_tests = e.cut_tests;
  r.dd_steps = e.dd_steps;
  r.leaves = e.leaves;
  r.signs = e.sign_counters();
}

}  // namespace

PipelineResult build_tree(const Scene& scene, const Window& window, const PipelineOptions& o) {
  return build_tree(scene, source_of(window), o);
}

PipelineResult build_tree(const Scene& scene, const Source& source, const PipelineOptions& o) {
  const RoundToNearest rounding;
  PipelineResult r;
  r.tree = empty_tree(scene, source);
  if (o.certificate) {
    if (o.cut != CutMethod::Rays) throw std::invalid_argument("certificates need the ray cut test");
    if (o.arith == ArithMode::Double) throw std::invalid_argument("certificates need exact arithmetic");
    CertifyingEngine e(*o.certificate, o.leaves);
    run_builder(e, o, r, true);  // serial: the certificate is one stream (docs/parallel.md)
    e.finish(!o.certificate_open);
    r.cut_tests = e.inner.cut_tests;
    r.dd_steps = e.inner.dd_steps;
    r.leaves = e.inner.leaves;
    r.certificate = e.stats;
  } else if (o.cut == CutMethod::Rays && o.arith == ArithMode::Double) {
    FloatRayEngine e(o.leaves, ArithOptions{false, o.tolerance});
    build_with_rays(e, o, r);
  } else if (o.cut == CutMethod::Rays) {
    RayEngine e(o.leaves, ArithOptions{o.arith == ArithMode::Filtered, 0});
    build_with_rays(e, o, r);
  } else {
    if (o.arith == ArithMode::Double) throw std::invalid_argument("--cut lp has no float build");
    LpEngine e(o.lp, o.witness_reuse, o.leaves);
    run_builder(e, o, r, o.lazy_leaves);
    r.cut_tests = e.cut_tests;
    r.lp_calls = e.lp_solves;
    r.dd_steps = e.dd_from_scratch;
    r.cuts_decided_by_witnesses = e.decided_by_witnesses;
    r.leaves = e.leaves;
  }
  return r;
}

TrimResult timed_trim(const PspTree& tree, Trim mode, std::ostream* certificate, CertificateStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  TrimResult r;
  if (mode == Trim::V || mode == Trim::CGV) {
    CellCertifier cells;
    const Scene scene = scene_of(tree);
    r.tree = mode == Trim::V ? trim_visibility(tree, scene, false, &r.visibility, certificate, &cells)
                             : trim_visibility(trim_empty(tree), scene, true, &r.visibility, certificate, &cells);
    if (certificate) *certificate << "end\n";
    if (stats) *stats = cells.stats;
  } else {
    if (certificate) throw std::invalid_argument("timed_trim: only V and CGV write a certificate section");
    r.tree = trim(tree, mode);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace psp
