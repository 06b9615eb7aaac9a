// The public API (api/psp/psp.hpp): thin calls into the layers.
#include "psp/psp.hpp"

#include "checker/checker.hpp"
#include "checker/pvs_check.hpp"
#include "exact/query/pvs_certify.hpp"
#include "checker/visible_check.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/mesh_scene.hpp"
#include "exact/core/query_hints.hpp"
#include "exact/tree/tree_io.hpp"

#include <chrono>
#include <sstream>

namespace psp {

Scene load_scene(const std::string& path) { return read_scene(path); }

Scene load_scene(const std::string& path, const std::string& objects) {
  MeshOptions o;
  if (!objects.empty()) o.objects = parse_objects_option(objects);
  Scene scene = read_mesh_scene(path, o);
  if (objects.empty()) apply_objects_hint(scene);
  return scene;
}

Scene scene_from_off(const std::string& off_text, const std::string& name) { return parse_off(off_text, name); }

namespace {

// Rationals from user code may be unreduced (mpq_class(2, 4)); the readers
// give canonical ones, and the polygon checks and the checker expect them.
Point3 canonical(Point3 p) {
  p.x.canonicalize();
  p.y.canonicalize();
  p.z.canonicalize();
  return p;
}

void check_polygon(const std::string& name, const char* what, size_t k, const Polygon& p) {
  if (auto defect = polygon_defect(p))
    throw InputError(name, 0, std::string(what) + " " + std::to_string(k) + ": " + *defect);
}

}  // namespace

Scene scene_from_polygons(const std::vector<std::vector<Point3>>& polygons, const std::string& name) {
  Scene scene;
  scene.source = name;
  scene.polygons.reserve(polygons.size());
  for (size_t k = 0; k < polygons.size(); ++k) {
    std::vector<Point3> points;
    points.reserve(polygons[k].size());
    for (const Point3& v : polygons[k]) points.push_back(canonical(v));
    Polygon p{PolygonVertices(std::move(points)), 0};
    check_polygon(name, "polygon", k, p);
    scene.polygons.push_back(std::move(p));
  }
  return scene;
}

Scene scene_from_mesh(std::vector<Point3> vertices, const std::vector<std::vector<std::uint32_t>>& faces,
                      const std::string& name) {
  if (vertices.size() > UINT32_MAX)
    throw InputError(name, 0, "more than " + std::to_string(UINT32_MAX) + " vertices");
  for (Point3& v : vertices) v = canonical(std::move(v));
  const auto table = std::make_shared<const PolygonVertices::Table>(std::move(vertices));
  Scene scene;
  scene.source = name;
  scene.polygons.reserve(faces.size());
  for (size_t k = 0; k < faces.size(); ++k) {
    for (std::uint32_t i : faces[k])
      if (i >= table->size())
        throw InputError(name, 0, "face " + std::to_string(k) + ": vertex index " + std::to_string(i) +
                                      " out of range (" + std::to_string(table->size()) + " vertices)");
    Polygon p{PolygonVertices(table, faces[k]), 0};
    check_polygon(name, "face", k, p);
    scene.polygons.push_back(std::move(p));
  }
  return scene;
}

Window window_from_string(const std::string& text) { return parse_window(text); }

Tree build(const Scene& scene, const Window& window, const BuildOptions& options) {
  return build(scene, source_of(window), options);
}

Tree build(const Scene& scene, const Source& source, const BuildOptions& options) {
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
  PipelineResult r = build_tree(scene, source, o);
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

VisibleAnswer visible(const Scene& scene, const Window& window, const std::vector<int>& target,
                      const VisibleOptions& options) {
  return visible_from_window(scene, window, target, options);
}

VisibleAnswer visible(const Scene& scene, const Source& source, const std::vector<int>& target,
                      const VisibleOptions& options) {
  return visible_from(scene, source, target, options);
}

PvsResult pvs(const Scene& scene, const Source& source, const PvsOptions& options) {
  return pvs(scene, source, scene_objects(scene), options);
}

PvsResult pvs(const Scene& scene, const ViewCell& cell, const PvsOptions& options) {
  return pvs(scene, cell, scene_objects(scene), options);
}

namespace {
CertifiedPvs certified(PvsCertifier& certifier, PvsResult result) {
  CertifiedPvs out;
  out.result = std::move(result);
  out.written = certifier.written();
  out.uncertified = certifier.uncertified();
  return out;
}
}  // namespace

CertifiedPvs pvs_certified(const Scene& scene, const Source& source, const std::string& dir, PvsOptions options) {
  PvsCertifier certifier(dir, scene);
  options.visible.certify = true;
  options.answered = certifier.for_source(source);
  return certified(certifier, pvs(scene, source, scene_objects(scene), options));
}

CertifiedPvs pvs_certified(const Scene& scene, const ViewCell& cell, const std::string& dir, PvsOptions options) {
  PvsCertifier certifier(dir, scene);
  options.visible.certify = true;
  options.answered = certifier.for_cell(0, cell);
  return certified(certifier, pvs(scene, cell, scene_objects(scene), options));
}

View render(const Tree& tree, const ViewOptions& options) {
  return render_view(tree.tree(), tree.scene(), options);
}

ViewOptions centre_view(const Window& window, int width, int height) {
  return centre_view(source_of(window), width, height);
}

ViewOptions centre_view(const Source& source, int width, int height) {
  ViewOptions o;
  o.eye = source_centre(source);
  o.width = width;
  o.height = height;
  return o;
}

void save_view(const View& view, const std::string& path) {
  const auto ends = [&](const std::string& e) {
    return path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0;
  };
  if (ends(".png")) write_file_atomically(path, png_bytes(view_image(view)));
  else if (ends(".svg")) write_file_atomically(path, view_svg(view));
  else throw std::invalid_argument("save_view: '" + path + "' is neither .png nor .svg");
}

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

VisibleCheck check_visible(const std::string& scene_off, const std::string& query_text,
                           const std::string& certificate_text) {
  VisibleCheck r;
  Scene scene;
  try {
    scene = parse_off(scene_off, "scene.off");
  } catch (const std::exception& e) {
    r.malformed = true;
    r.message = std::string("REJECTED: scene.off: ") + e.what();
    return r;
  }
  std::istringstream query(query_text), cert(certificate_text);
  const check::Verdict v = check::check_visible(scene, query, "query.pspquery", cert, "certificate.pspvcert");
  r.verified = v.verified;
  r.malformed = v.malformed;
  r.message = v.message;
  r.answer = v.answer;
  r.seconds = v.seconds;
  return r;
}

PvsCheck check_pvs(const std::string& dir, double time_limit) {
  const check::PvsVerdict v = check::check_pvs_dir(dir, time_limit);
  PvsCheck r;
  r.verified = v.verified;
  r.malformed = v.malformed;
  r.limit_exceeded = v.limit_exceeded;
  r.message = v.message;
  r.visible = v.visible;
  r.hidden = v.hidden;
  for (const auto& x : v.rejected) r.rejected.push_back({x.file, x.message});
  for (const auto& c : v.cells) r.cells.push_back({c.cell, c.visible, c.hidden, c.rejected});
  r.seconds = v.seconds;
  return r;
}

AuditReport audit(const Scene& scene, const std::string& tree_text) {
  std::istringstream in(tree_text);
  return audit_tree(scene, check::read_tree_file(in, "tree"));
}

}  // namespace psp
