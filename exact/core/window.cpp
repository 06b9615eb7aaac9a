#include "exact/core/window.hpp"

#include "exact/core/scene.hpp"

#include <sstream>
#include <stdexcept>
#include <vector>

namespace psp {

std::array<Vec6<Int>, 4> window_edge_lines(const Window& w) {
  const Point3 a{w.x0, w.y0, w.z}, b{w.x1, w.y0, w.z}, c{w.x1, w.y1, w.z},
      d{w.x0, w.y1, w.z};
  return {plucker_integer(a, b), plucker_integer(b, c), plucker_integer(c, d),
          plucker_integer(d, a)};
}

std::array<Vec6<Int>, 4> header_normals(const Window& w) {
  auto lines = window_edge_lines(w);
  std::array<Vec6<Int>, 4> out;
  for (int i = 0; i < 4; ++i) out[i] = hyperplane_normal(lines[i]);
  return out;
}

Window parse_window(const std::string& text) {
  static const char* names[5] = {"x0", "y0", "x1", "y1", "z"};
  std::vector<std::string> parts;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) parts.push_back(item);
  if (parts.size() != 5)
    throw std::invalid_argument("window '" + text +
                                "' must have five values x0,y0,x1,y1,z");
  Rat v[5];
  for (int i = 0; i < 5; ++i) {
    auto r = parse_rational(parts[i]);
    if (!r.ok)
      throw std::invalid_argument(std::string("window value ") + names[i] + ": " +
                                  r.error);
    v[i] = r.value;
  }
  Window w{v[0], v[1], v[2], v[3], v[4]};
  if (!(w.x0 < w.x1) || !(w.y0 < w.y1))
    throw std::invalid_argument("window '" + text +
                                "' needs x0 < x1 and y0 < y1");
  return w;
}

std::string to_string(const Window& w) {
  return to_string(w.x0) + "," + to_string(w.y0) + "," + to_string(w.x1) + "," +
         to_string(w.y1) + "," + to_string(w.z);
}

Window default_window(const Scene& scene) {
  if (scene.window_hint) return parse_window(*scene.window_hint);
  if (scene.polygons.empty())
    throw std::invalid_argument("an empty scene has no bounding box; pass --window");
  const Point3& first = scene.polygons.front().vertices.front();
  Point3 lo = first, hi = first;
  for (const auto& poly : scene.polygons)
    for (const auto& v : poly.vertices) {
      if (v.x < lo.x) lo.x = v.x;
      if (v.y < lo.y) lo.y = v.y;
      if (v.z < lo.z) lo.z = v.z;
      if (v.x > hi.x) hi.x = v.x;
      if (v.y > hi.y) hi.y = v.y;
      if (v.z > hi.z) hi.z = v.z;
    }
  if (!(lo.x < hi.x) || !(lo.y < hi.y))
    throw std::invalid_argument(
        "the scene's bounding box is flat in x or y, so it gives no default "
        "window; pass --window x0,y0,x1,y1,z");
  return Window{lo.x, lo.y, hi.x, hi.y, lo.z - (hi.z - lo.z) / 4};
}

Window spec_window(const Int& size) {
  return Window{0, 0, Rat(size), Rat(size), Rat(-size) / 4};
}

}  // namespace psp
