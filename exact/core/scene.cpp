#include "exact/core/scene.hpp"

#include "exact/core/mesh_scene.hpp"
#include "exact/core/text_input.hpp"
#include "exact/core/window.hpp"

#include <sstream>
#include <unordered_map>

namespace psp {

InputError::InputError(std::string file, int line, const std::string& what)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : "") +
                         ": " + what),
      file_(std::move(file)),
      line_(line) {}

std::vector<EdgeLine> edge_lines(const Scene& scene) {
  std::vector<EdgeLine> out;
  for (int k = 0; k < static_cast<int>(scene.polygons.size()); ++k) {
    const auto& v = scene.polygons[k].vertices;
    const int m = static_cast<int>(v.size());
    for (int i = 0; i < m; ++i) {
      const Point3& p = v[i];
      const Point3& q = v[(i + 1) % m];
      out.push_back(EdgeLine{k, i, p, q, plucker_integer(p, q)});
    }
  }
  return out;
}

std::size_t object_count(const Scene& scene) {
  return scene.object_of_polygon.empty() ? scene.polygons.size() : scene.object_names.size();
}

int object_of(const Scene& scene, std::size_t polygon) {
  return scene.object_of_polygon.empty() ? static_cast<int>(polygon) : scene.object_of_polygon[polygon];
}

std::string object_name(const Scene& scene, std::size_t object) {
  if (object < scene.object_names.size()) return scene.object_names[object];
  return "face " + std::to_string(object);
}

// The readers are in mesh_*.cpp; a mesh becomes a scene in mesh_scene.cpp.
Scene parse_off(const std::string& text, const std::string& name) {
  text::LineReader lines(name, text);
  return mesh_scene(read_off_mesh(lines, name, text.size()));
}

Scene parse_obj(const std::string& text, const std::string& name) {
  text::LineReader lines(name, text);
  return mesh_scene(read_obj_mesh(lines, name));
}

Scene read_scene(const std::string& path) { return mesh_scene(read_mesh(path)); }

Scene read_scene(std::istream& in, const std::string& name) { return mesh_scene(read_mesh(in, name)); }

std::string to_off(const Scene& scene, const Window* window) {
  std::ostringstream out;
  out << "OFF\n";
  if (window) out << "# psp-window: " << to_string(*window) << "\n";
  if (scene.source_hint) out << "# psp-source: " << *scene.source_hint << "\n";
  if (scene.target_hint) out << "# psp-target: " << *scene.target_hint << "\n";
  if (scene.objects_hint) out << "# psp-objects: " << *scene.objects_hint << "\n";
  size_t nv = 0;
  for (const auto& p : scene.polygons) nv += p.vertices.size();
  out << nv << ' ' << scene.polygons.size() << " 0\n";
  for (const auto& p : scene.polygons)
    for (const auto& v : p.vertices)
      out << to_string(v.x) << ' ' << to_string(v.y) << ' ' << to_string(v.z) << '\n';
  size_t at = 0;
  for (const auto& p : scene.polygons) {
    out << p.vertices.size();
    for (size_t i = 0; i < p.vertices.size(); ++i) out << ' ' << at++;
    out << '\n';
  }
  return out.str();
}

std::string to_off_shared(const Scene& scene) {
  std::vector<std::string> points;
  std::unordered_map<std::string, size_t> index;
  std::vector<std::vector<size_t>> faces;
  for (const auto& p : scene.polygons) {
    auto& f = faces.emplace_back();
    for (const auto& v : p.vertices) {
      std::string text = to_string(v.x) + ' ' + to_string(v.y) + ' ' + to_string(v.z);
      const auto [at, fresh] = index.emplace(text, points.size());
      if (fresh) points.push_back(std::move(text));
      f.push_back(at->second);
    }
  }
  std::ostringstream out;
  out << "OFF\n";
  if (scene.source_hint) out << "# psp-source: " << *scene.source_hint << "\n";
  if (scene.target_hint) out << "# psp-target: " << *scene.target_hint << "\n";
  if (scene.objects_hint) out << "# psp-objects: " << *scene.objects_hint << "\n";
  out << points.size() << ' ' << faces.size() << " 0\n";
  for (const auto& p : points) out << p << '\n';
  for (const auto& f : faces) {
    out << f.size();
    for (const size_t i : f) out << ' ' << i;
    out << '\n';
  }
  return out.str();
}

}  // namespace psp
