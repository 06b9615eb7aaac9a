// The parts every query scene shares: answers, view cells, objects, files.
#include "exact/core/query_scenes.hpp"

#include "exact/core/query_hints.hpp"
#include "exact/core/window.hpp"

#include <algorithm>
#include <stdexcept>

namespace psp {

std::string to_string(Expected e) {
  switch (e) {
    case Expected::Visible: return "visible";
    case Expected::Hidden: return "hidden";
    case Expected::Unknown: break;
  }
  return "unknown";
}

std::vector<std::vector<Point3>> view_cell_faces(const ViewCell& c) {
  const Rat x[2] = {c.lo.x, c.hi.x}, y[2] = {c.lo.y, c.hi.y}, z[2] = {c.lo.z, c.hi.z};
  auto p = [&](int i, int j, int k) { return Point3{x[i], y[j], z[k]}; };
  // Each listed counter-clockwise seen from outside the cell.
  return {
      {p(0, 0, 0), p(0, 0, 1), p(0, 1, 1), p(0, 1, 0)},  // -x
      {p(1, 0, 0), p(1, 1, 0), p(1, 1, 1), p(1, 0, 1)},  // +x
      {p(0, 0, 0), p(1, 0, 0), p(1, 0, 1), p(0, 0, 1)},  // -y
      {p(0, 1, 0), p(0, 1, 1), p(1, 1, 1), p(1, 1, 0)},  // +y
      {p(0, 0, 0), p(0, 1, 0), p(1, 1, 0), p(1, 0, 0)},  // -z
      {p(0, 0, 1), p(1, 0, 1), p(1, 1, 1), p(0, 1, 1)},  // +z
  };
}

std::vector<int> object_faces(const QueryScene& q, int object) {
  std::vector<int> faces;
  for (int k = 0; k < static_cast<int>(q.object.size()); ++k)
    if (object == kEveryObject || q.object[static_cast<size_t>(k)] == object) faces.push_back(k);
  return faces;
}

int object_count(const QueryScene& q) { return q.object.empty() ? 0 : q.object.back() + 1; }

std::optional<Window> source_window(const QueryScene& q) {
  const auto& v = q.source;
  if (v.size() != 4 || v[0].z != v[2].z) return std::nullopt;
  const Window w{std::min(v[0].x, v[2].x), std::min(v[0].y, v[2].y), std::max(v[0].x, v[2].x),
                 std::max(v[0].y, v[2].y), v[0].z};
  // The window's corners in its order (counter-clockwise from +z), from any start.
  const Point3 c[4] = {{w.x0, w.y0, w.z}, {w.x1, w.y0, w.z}, {w.x1, w.y1, w.z}, {w.x0, w.y1, w.z}};
  bool match = false;
  for (int r = 0; r < 4 && !match; ++r) {
    match = true;
    for (int i = 0; i < 4; ++i) match = match && v[static_cast<size_t>(i)] == c[(i + r) % 4];
  }
  if (!match || !(w.x0 < w.x1) || !(w.y0 < w.y1)) return std::nullopt;
  for (const auto& p : q.scene.polygons)
    for (const auto& x : p.vertices)
      if (!(x.z > w.z)) return std::nullopt;
  return w;
}

namespace {

std::string point_text(const Point3& p) { return to_string(p.x) + "," + to_string(p.y) + "," + to_string(p.z); }

bool one_face_per_object(const QueryScene& q) {
  for (size_t k = 0; k < q.object.size(); ++k)
    if (q.object[k] != static_cast<int>(k)) return false;
  return true;
}

}  // namespace

std::string query_scene_off(const QueryScene& q, const Window* window) {
  Scene s = q.scene;
  s.source_hint = source_hint(q.source);
  const bool faces = one_face_per_object(q);
  TargetHint t;
  if (q.target == kEveryObject) t.kind = faces ? TargetHint::EveryFace : TargetHint::EveryObject;
  else t = TargetHint{faces ? TargetHint::Face : TargetHint::Object, q.target};
  s.target_hint = target_hint(t);
  if (!faces) s.objects_hint = objects_hint(q.object);
  std::string text = to_off(s, window);
  // The comments for people go after the header, before the hints.
  std::string notes = "# psp-query: " + q.name + "\n# psp-expected: " + to_string(q.expected) + ": " + q.reason + "\n";
  if (q.witness) notes += "# psp-witness: " + point_text(q.witness->p) + ";" + point_text(q.witness->q) + "\n";
  if (q.view_cell) notes += "# psp-view-cell: " + point_text(q.view_cell->lo) + ";" + point_text(q.view_cell->hi) + "\n";
  text.insert(text.find('\n') + 1, notes);
  return text;
}

QueryScene query_scene_from_hints(const Scene& scene) {
  if (!scene.source_hint) throw std::invalid_argument("the scene names no source (no '# psp-source:' comment)");
  check_query_hints(scene);
  QueryScene q;
  q.name = scene.source;
  q.scene = scene;
  q.source = parse_source_hint(*scene.source_hint);
  const long faces = static_cast<long>(scene.polygons.size());
  if (scene.objects_hint) {
    q.object = parse_objects_hint(*scene.objects_hint, faces);
  } else {
    for (int k = 0; k < static_cast<int>(faces); ++k) q.object.push_back(k);
  }
  q.target = kEveryObject;
  if (scene.target_hint) {
    const TargetHint t = parse_target_hint(*scene.target_hint);
    if (t.kind == TargetHint::Face) {
      // A face of an object stands for its object only when it is alone in it.
      const int o = q.object[static_cast<size_t>(t.index)];
      if (object_faces(q, o).size() != 1)
        throw std::invalid_argument("target face " + std::to_string(t.index) + " is one face of object " +
                                    std::to_string(o) + "; name the object");
      q.target = o;
    } else if (t.kind == TargetHint::Object) {
      q.target = static_cast<int>(t.index);
    }
  }
  q.reason = "read from a file (answers are not read back)";
  return q;
}

}  // namespace psp
