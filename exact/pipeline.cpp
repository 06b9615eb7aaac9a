#include "exact/pipeline.hpp"

#include "exact/ray_engine.hpp"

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
  if (name == "exact") return ArithMode::Exact;
  if (name == "filtered") return ArithMode::Filtered;
  if (name == "double") return ArithMode::Double;
  throw std::invalid_argument("unknown arithmetic '" + name + "' (exact, filtered or double)");
}

std::string to_string(ArithMode m) {
  return m == ArithMode::Exact ? "exact" : m == ArithMode::Filtered ? "filtered" : "double";
}

PipelineResult build_tree(const Scene& scene, const Window& window, const PipelineOptions& o) {
  PipelineResult r;
  r.tree = empty_tree(scene, window);
  if (o.certificate) {
    if (o.cut != CutMethod::Rays) throw std::invalid_argument("certificates need the ray cut test");
    if (o.arith == ArithMode::Double) throw std::invalid_argument("certificates need exact arithmetic");
    CertifyingEngine e(*o.certificate, o.leaves);
    r.build_seconds = build_depth_first(r.tree, e, o.progress).seconds;
    e.finish();
    r.cut_tests = e.inner.cut_tests;
    r.dd_steps = e.inner.dd_steps;
    r.leaves = e.inner.leaves;
    r.certificate = e.stats;
  } else if (o.cut == CutMethod::Rays && o.arith == ArithMode::Double) {
    FloatRayEngine e(o.leaves, ArithOptions{false, o.tolerance});
    r.build_seconds =
        build_depth_first(r.tree, e, o.progress, o.lazy_leaves, &r.skipped_splits).seconds;
    r.cut_tests = e.cut_tests;
    r.dd_steps = e.dd_steps;
    r.leaves = e.leaves;
    r.signs = e.sign_counters();
  } else if (o.cut == CutMethod::Rays) {
    RayEngine e(o.leaves, ArithOptions{o.arith == ArithMode::Filtered, 0});
    r.build_seconds =
        build_depth_first(r.tree, e, o.progress, o.lazy_leaves, &r.skipped_splits).seconds;
    r.cut_tests = e.cut_tests;
    r.dd_steps = e.dd_steps;
    r.leaves = e.leaves;
    r.signs = e.sign_counters();
  } else {
    if (o.arith == ArithMode::Double) throw std::invalid_argument("--cut lp has no float build");
    LpEngine e(o.lp, o.witness_reuse, o.leaves);
    r.build_seconds =
        build_depth_first(r.tree, e, o.progress, o.lazy_leaves, &r.skipped_splits).seconds;
    r.cut_tests = e.cut_tests;
    r.lp_calls = e.lp_solves;
    r.dd_steps = e.dd_from_scratch;
    r.cuts_decided_by_witnesses = e.decided_by_witnesses;
    r.leaves = e.leaves;
  }
  return r;
}

TrimResult timed_trim(const PspTree& tree, Trim mode) {
  const auto start = std::chrono::steady_clock::now();
  TrimResult r;
  r.tree = trim(tree, mode);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

}  // namespace psp
