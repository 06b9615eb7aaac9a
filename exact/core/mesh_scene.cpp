#include "exact/core/mesh_scene.hpp"

#include "exact/core/face_check.hpp"
#include "exact/core/query_hints.hpp"
#include "exact/core/triangulate.hpp"

namespace psp {

namespace {

// A target face or object, or objects as runs of faces, count the file's
// faces; once faces were skipped or triangulated the polygons are not
// those faces, and the comments would name the wrong ones: an error at the
// comment's line. A source and "every face"/"every object" name no face.
void names_no_face_of(const Mesh& mesh, const Scene& s, const MeshReport& r) {
  const text::FileHints& h = mesh.hints;
  const TargetHint::Kind kind = h.target ? parse_target_hint(*h.target).kind : TargetHint::EveryObject;
  const bool names_faces = kind == TargetHint::Face || kind == TargetHint::Object;
  if (!h.objects && !names_faces) return;
  const int line = h.objects ? h.objects_line : h.target_line;
  std::string how;
  if (r.skipped_degenerate) how = "skipping degenerate faces";
  if (r.ear_clipped + r.fanned) how += std::string(how.empty() ? "" : " and ") + "triangulating";
  throw InputError(mesh.source, line,
                   std::string("psp query comment: ") + (h.objects ? "the objects name" : "the target names") + " the file's " +
                       std::to_string(mesh.faces.size()) + " faces, but " + how + " made " +
                       std::to_string(s.polygons.size()) + (s.polygons.size() == 1 ? " polygon" : " polygons") +
                       " of them");
}

}  // namespace

Scene mesh_scene(Mesh mesh, const MeshOptions& options, MeshReport* report) {
  MeshReport r;
  const std::size_t nf = mesh.faces.size();
  r.file_faces = nf;
  r.file_vertices = mesh.vertices ? mesh.vertices->size() : 0;
  if (!mesh.vertices) mesh.vertices = std::make_shared<PolygonVertices::Table>();
  // The query comments name the file's faces: checked against them here,
  // where a bad one is an error at its comment's line.
  const text::FileHints& hints = mesh.hints;
  text::check_file_hints(mesh.source, hints, static_cast<long>(nf));
  Scene s;
  s.source = mesh.source;
  s.window_hint = hints.window;
  s.source_hint = hints.source;
  s.target_hint = hints.target;
  s.objects_hint = hints.objects;
  s.polygons.reserve(nf);
  std::vector<std::uint32_t> face_of_polygon;
  face_of_polygon.reserve(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    MeshFace& face = mesh.faces[f];
    PolygonVertices v(mesh.vertices, std::move(face.index));
    const FaceCheck c = check_face(v);
    if (!c) {
      s.polygons.push_back(Polygon{std::move(v), face.line});
      face_of_polygon.push_back(static_cast<std::uint32_t>(f));
      continue;
    }
    if (c.problem == FaceProblem::Degenerate && options.skip_degenerate) {
      if (r.skipped_places.size() < kMaxReportedPlaces) r.skipped_places.push_back(face_place(mesh, f));
      ++r.skipped_degenerate;
      continue;
    }
    if (!options.triangulate || (c.problem != FaceProblem::NotConvex && c.problem != FaceProblem::NotPlanar))
      throw face_error(mesh, f, c.why);
    const FaceTriangulation t = triangulate_face(v, c.problem);
    if (!t.error.empty()) throw face_error(mesh, f, c.why + "; it cannot be triangulated: " + t.error);
    ++(t.fan ? r.fanned : r.ear_clipped);
    r.triangles += t.triangles.size();
    const auto& index = v.indices();
    for (const FaceTriangle& tri : t.triangles) {
      s.polygons.push_back(
          Polygon{PolygonVertices(mesh.vertices, {index[tri[0]], index[tri[1]], index[tri[2]]}), face.line});
      face_of_polygon.push_back(static_cast<std::uint32_t>(f));
    }
  }
  // Each polygon its own object needs no table (Scene's default).
  const bool one_to_one = r.skipped_degenerate == 0 && r.ear_clipped + r.fanned == 0;
  if (!one_to_one) names_no_face_of(mesh, s, r);
  if (options.objects.by != ObjectsBy::Faces || !one_to_one) {
    MeshObjects o = mesh_objects(mesh, s, face_of_polygon, options.objects);
    s.object_of_polygon = std::move(o.of_polygon);
    s.object_names = std::move(o.names);
  }
  if (report) *report = std::move(r);
  return s;
}

Scene read_mesh_scene(const std::string& path, const MeshOptions& options, MeshReport* report) {
  return mesh_scene(read_mesh(path), options, report);
}

std::string describe(const MeshReport& r) {
  auto faces = [](std::size_t n, const char* kind) {
    return std::to_string(n) + " " + kind + (n == 1 ? " face" : " faces");
  };
  std::string out;
  if (r.skipped_degenerate) {
    out += "skipped " + faces(r.skipped_degenerate, "degenerate") + " (";
    for (std::size_t k = 0; k < r.skipped_places.size(); ++k) out += (k ? ", " : "") + r.skipped_places[k];
    out += r.skipped_degenerate > r.skipped_places.size() ? ", ...)" : ")";
  }
  if (r.ear_clipped + r.fanned) {
    if (!out.empty()) out += "; ";
    out += "triangulated ";
    if (r.ear_clipped) out += faces(r.ear_clipped, "non-convex") + " (ear clipping)";
    if (r.ear_clipped && r.fanned) out += " and ";
    if (r.fanned) out += faces(r.fanned, "non-planar") + (r.fanned == 1 ? " (fan)" : " (fans)");
    out += " into " + std::to_string(r.triangles) + " triangles";
  }
  return out;
}

}  // namespace psp
