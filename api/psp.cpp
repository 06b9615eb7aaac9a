// The public API (api/psp/psp.hpp): thin calls into the layers.
#include "psp/psp.hpp"

#include "checker/checker.hpp"
#include "exact/tree/tree_io.hpp"

#include <chrono>
#include <sstream>

namespace psp {

Scene load_scene(const std::string& path) { return read_scene(path); }

Scene scene_from_off(const std::string& off_text, const std::string& name) { return parse_off(off_text, name); }

Scene scene_from_polygons(const std::vector<std::vector<Point3>>& polygons, const std::string& name) {
  // Through the OFF parser, so that the polygons are checked (planar,
  // convex, distinct consecutive vertices) exactly as a file's are.
  std::ostringstream off;
  size_t vertices = 0;
  for (const auto& p : polygons) vertices += p.size();
  off << "OFF\n" << vertices << ' ' << polygons.size() << " 0\n";
  for (const auto& p : polygons)
    for (const auto& v : p) off << v.x << ' ' << v.y << ' ' << v.z << '\n';
  size_t next = 0;
  for (const auto& p : polygons) {
    off << p.size();
    for (size_t i = 0; i < p.size(); ++i) off << ' ' << next++;
    off << '\n';
  }
  return parse_off(off.str(), name);
}

Window window_from_string(const std::string& text) { return parse_window(text); }

Tree build(const Scene& scene, const Window& window, const BuildOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PipelineOptions o;
  o.arith = options.arithmetic;
  o.leaves.emptiness = true;
  o.leaves.skeleton = false;  // a diagnostic of the paper's claim, not part of any answer
  o.budget.max_nodes = options.max_nodes;
  if (options.time_limit > 0)
    o.budget.deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(options.time_limit));
  std::ostringstream certificate;
  const bool visibility = options.trim == Trim::V || options.trim == Trim::CGV;
  if (options.certify) {
    if (options.arithmetic == ArithMode::Double)
      throw std::invalid_argument("psp::build: a certificate needs exact arithmetic");
    o.certificate = &certificate;
    o.certificate_open = visibility;
  }
  PipelineResult r = build_tree(scene, window, o);
  CertificateStats vcert;
  TrimResult t = timed_trim(r.tree, options.trim, o.certificate_open ? &certificate : nullptr, &vcert);
  Tree out;
  out.scene_ = std::make_shared<const Scene>(scene);
  out.tree_ = std::move(t.tree);
  out.trim_ = options.trim;
  if (options.certify) {
    out.certificate_ = certificate.str();
    out.uncertified_ = r.certificate.uncertified + vcert.uncertified;
  }
  out.seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

QueryResult Tree::query(const Point3& p, const Point3& q) const { return query_line(tree_, *scene_, p, q); }

// Recorded sides are part of the format only for untrimmed trees.
std::string Tree::text() const { return tree_text(tree_, trim_, trim_ == Trim::None); }

CheckResult check_tree(const Scene& scene, const std::string& tree_text, const std::string& certificate_text) {
  std::istringstream tree(tree_text), cert(certificate_text);
  const check::Verdict v =
      check::check(scene, tree, "tree", certificate_text.empty() ? nullptr : &cert, "certificate");
  CheckResult r;
  r.verified = v.verified;
  r.malformed = v.malformed;
  r.message = v.message;
  r.nodes = v.nodes;
  r.leaves = v.leaves;
  r.seconds = v.seconds;
  return r;
}

CheckResult check_tree(const Tree& tree) { return check_tree(tree.scene(), tree.text(), tree.certificate()); }

AuditReport audit(const Scene& scene, const std::string& tree_text) {
  std::istringstream in(tree_text);
  return audit_tree(scene, check::read_tree_file(in, "tree"));
}

}  // namespace psp
