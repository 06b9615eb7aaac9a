// A scene: convex planar polygons with exact rational vertices (SPEC §3),
// and the directed edge lines it contributes, in insertion order.
#pragma once

#include "exact/plucker.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace psp {

struct Polygon {
  std::vector<Point3> vertices;
  int source_line = 0;  // line of the file that defined it (0: generated)
};

struct Window;

struct Scene {
  std::vector<Polygon> polygons;
  std::string source;              // file name, or a description
  std::optional<std::string> window_hint;  // "x0,y0,x1,y1,z" from a file comment
};

// One directed edge line v_i -> v_{i+1} of a polygon (SPEC §3).
struct EdgeLine {
  int polygon = 0;
  int edge = 0;
  Point3 from, to;
  Vec6<Int> plucker;  // primitive integer, positive multiple of (d, m)
};

// The edge lines in SPEC §3's insertion order: polygon after polygon in
// file order, v0->v1, v1->v2, ..., v(m-1)->v0 within a polygon.
std::vector<EdgeLine> edge_lines(const Scene& scene);

// Why a polygon is not a convex planar polygon with distinct consecutive
// vertices, or nullopt when it is one.
std::optional<std::string> polygon_defect(const Polygon& polygon);

// An error in an input file: names the file, the line and the problem.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, const std::string& what);
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  std::string file_;
  int line_;
};

// Reads an OFF or OBJ file (by extension; OFF when unknown). Throws
// InputError on any malformed content, non-planar or non-convex face.
Scene read_scene(const std::string& path);
Scene parse_off(const std::string& text, const std::string& name);
Scene parse_obj(const std::string& text, const std::string& name);

// OFF text of the scene (exact coordinates). The window, if given, is
// written as a "# psp-window:" comment that read_scene picks up again.
std::string to_off(const Scene& scene, const Window* window = nullptr);

}  // namespace psp
