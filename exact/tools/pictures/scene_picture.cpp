#include "exact/tools/pictures/scene_picture.hpp"

#include "exact/tools/pictures/canvas.hpp"
#include "exact/tools/pictures/palette.hpp"
#include "exact/tools/pictures/render.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace psp {

namespace {

using P3 = std::array<double, 3>;
using P2 = std::pair<double, double>;

P3 point(const Point3& p) { return {to_double(p.x), to_double(p.y), to_double(p.z)}; }
double dotp(const P3& a, const P3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
P3 crossp(const P3& a, const P3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
P3 unit(P3 a) {
  const double n = std::sqrt(dotp(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

// One thing to draw, in picture coordinates, for either backend.
struct Shape {
  enum Kind { Polygon, Line, Disc } kind = Polygon;
  std::vector<P2> pts;  // Disc: the centre
  Rgb fill, stroke;
  double opacity = 1, stroke_width = 0, radius = 0;
  bool filled = true, dashed = false;
  std::string cls, label;
};

// An orthographic camera from the chosen direction, z up, fitted to the picture.
class Camera {
 public:
  Camera(const std::vector<P3>& all, const ScenePictureOptions& o) {
    const double degree = std::acos(-1.0) / 180;
    const double az = o.azimuth_degrees * degree, el = o.elevation_degrees * degree;
    to_camera_ = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
    right_ = unit(crossp({-to_camera_[0], -to_camera_[1], -to_camera_[2]}, {0, 0, 1}));
    up_ = crossp(right_, {-to_camera_[0], -to_camera_[1], -to_camera_[2]});
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (const auto& p : all) {
      const double x = dotp(p, right_), y = -dotp(p, up_);
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
    const double margin = 24, w = std::max(x1 - x0, 1e-300), h = std::max(y1 - y0, 1e-300);
    scale_ = std::min((o.width - 2 * margin) / w, (o.height - 2 * margin) / h);
    ox_ = (o.width - scale_ * (x0 + x1)) / 2;
    oy_ = (o.height - scale_ * (y0 + y1)) / 2;
  }
  P2 project(const P3& p) const { return {ox_ + scale_ * dotp(p, right_), oy_ - scale_ * dotp(p, up_)}; }
  double depth(const P3& p) const { return dotp(p, to_camera_); }  // larger: nearer the camera

 private:
  P3 to_camera_, right_, up_;
  double scale_ = 1, ox_ = 0, oy_ = 0;
};

P3 centroid(const std::vector<P3>& pts) {
  P3 c{0, 0, 0};
  for (const auto& p : pts)
    for (int k = 0; k < 3; ++k) c[k] += p[k] / static_cast<double>(pts.size());
  return c;
}

std::vector<Shape> shapes(const Scene& scene, const Source& src, const ScenePictureOptions& o) {
  std::vector<std::vector<P3>> faces;
  for (const auto& poly : scene.polygons) {
    std::vector<P3> f;
    for (const auto& v : poly.vertices) f.push_back(point(v));
    faces.push_back(f);
  }
  std::vector<P3> window;
  for (const auto& p : o.source.empty() ? src.corners : o.source) window.push_back(point(p));
  // The field of view: the four corner rays from the eye along the view's
  // frame (render.hpp; a window's: the axes) up to the farthest point of the
  // scene ahead.
  std::vector<P3> fov;
  P3 eye{};
  if (o.view) {
    eye = point(o.view->eye);
    const ViewFrame frame = view_frame(src);
    const P3 fu = point(frame.u), fv = point(frame.v), fn = point(frame.n);
    double ahead = 0;
    for (const auto& f : faces)
      for (const auto& p : f) ahead = std::max(ahead, dotp({p[0] - eye[0], p[1] - eye[1], p[2] - eye[2]}, fn));
    const double t = ahead > 0 ? ahead : 1;
    const double u = to_double(o.view->half_width), v = u * o.view->height / o.view->width;
    for (const auto& [su, sv] : std::vector<P2>{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      P3 c;
      for (int k = 0; k < 3; ++k) c[k] = eye[k] + t * (su * u * fu[k] + sv * v * fv[k] + fn[k]);
      fov.push_back(c);
    }
  }
  std::vector<P3> all = window;
  for (const auto& f : faces) all.insert(all.end(), f.begin(), f.end());
  for (const auto& [p, q] : o.witnesses) all.push_back(point(p)), all.push_back(point(q));
  all.insert(all.end(), fov.begin(), fov.end());
  const Camera cam(all, o);
  auto projected = [&](const std::vector<P3>& pts) {
    std::vector<P2> out;
    for (const auto& p : pts) out.push_back(cam.project(p));
    return out;
  };
  // The painter's order: far first, by centroid depth (display only).
  struct Item {
    double depth;
    Shape shape;
  };
  std::vector<Item> items;
  for (size_t k = 0; k < faces.size(); ++k) {
    Shape s;
    s.pts = projected(faces[k]);
    s.fill = polygon_colour(static_cast<int>(k));
    s.stroke = darkened(s.fill, 0.5);
    s.opacity = 0.9;
    s.stroke_width = faces.size() > 2000 ? 0.3 : 1.2;
    s.cls = "polygon poly-" + std::to_string(k);
    if (faces.size() <= 60) s.label = std::to_string(k);  // labels would hide a mesh
    if (k < o.answers.size() && o.answers[k] == 0) {
      s.fill = {225, 225, 225};
      s.stroke = {170, 170, 170};
      s.opacity = 0.55;
      s.cls += " hidden";
    } else if (k < o.answers.size() && o.answers[k] == 1) {
      s.cls += " visible";
    }
    items.push_back({cam.depth(centroid(faces[k])), s});
  }
  Shape win;
  win.pts = projected(window);
  win.fill = {60, 110, 200};
  win.stroke = {30, 60, 140};
  win.opacity = 0.18;
  win.stroke_width = 1.8;
  win.dashed = true;
  win.cls = o.source.empty() && window_of(src) ? "window" : "source";
  items.push_back({cam.depth(centroid(window)), win});
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.depth < b.depth; });
  std::vector<Shape> out;
  for (auto& i : items) out.push_back(std::move(i.shape));
  for (const auto& [p, q] : o.witnesses) {  // on top: each witness p -> q, q marked
    Shape l;
    l.kind = Shape::Line;
    l.pts = {cam.project(point(p)), cam.project(point(q))};
    l.stroke = {200, 20, 20};
    l.stroke_width = 1.2;
    l.opacity = 0.85;
    l.cls = "witness";
    out.push_back(l);
    Shape d;
    d.kind = Shape::Disc;
    d.pts = {l.pts[1]};
    d.radius = 2.5;
    d.fill = {200, 20, 20};
    d.cls = "witness-end";
    out.push_back(d);
  }
  if (o.view) {  // on top: the field of view and the eye
    const P2 e = cam.project(eye);
    const Rgb ray{40, 40, 40};
    for (size_t k = 0; k < fov.size(); ++k) {
      Shape l;
      l.kind = Shape::Line;
      l.pts = {e, cam.project(fov[k])};
      l.stroke = ray;
      l.stroke_width = 0.8;
      l.opacity = 0.6;
      l.cls = "fov";
      out.push_back(l);
    }
    Shape top;
    top.pts = projected(fov);
    top.filled = false;
    top.stroke = ray;
    top.stroke_width = 0.8;
    top.dashed = true;
    top.cls = "fov";
    out.push_back(top);
    Shape d;
    d.kind = Shape::Disc;
    d.pts = {e};
    d.radius = 4;
    d.fill = {200, 20, 20};
    d.cls = "eye";
    out.push_back(d);
  }
  return out;
}

}  // namespace

std::string scene_svg(const Scene& scene, const Window& window, const ScenePictureOptions& o) {
  return scene_svg(scene, source_of(window), o);
}

Image scene_image(const Scene& scene, const Window& window, const ScenePictureOptions& o) {
  return scene_image(scene, source_of(window), o);
}

std::string scene_svg(const Scene& scene, const Source& window, const ScenePictureOptions& o) {
  SvgDocument doc(o.width, o.height);
  doc.comment("psp render --what scene: display only (double-precision projection, painter's order by centroid)");
  doc.rect(0, 0, o.width, o.height, Rgb{255, 255, 255}, "background");
  std::vector<std::pair<P2, std::string>> labels;
  for (const Shape& s : shapes(scene, window, o)) {
    if (s.kind == Shape::Polygon) {
      doc.polygon(s.pts, s.fill, s.opacity, s.stroke, s.stroke_width, s.cls, s.dashed, s.filled);
      if (!s.label.empty()) {
        P2 c{0, 0};
        for (const auto& p : s.pts) c.first += p.first / s.pts.size(), c.second += p.second / s.pts.size();
        labels.push_back({c, s.label});
      }
    } else if (s.kind == Shape::Line) {
      doc.line(s.pts[0].first, s.pts[0].second, s.pts[1].first, s.pts[1].second, s.stroke, s.stroke_width, s.cls);
    } else {
      doc.circle(s.pts[0].first, s.pts[0].second, s.radius, s.fill, s.cls);
    }
  }
  for (const auto& [c, text] : labels) doc.text(c.first - 3, c.second + 4, 11, text, Rgb{20, 20, 20});
  return doc.str();
}

Image scene_image(const Scene& scene, const Source& window, const ScenePictureOptions& o) {
  Canvas canvas(o.width, o.height, Rgb{255, 255, 255});
  for (const Shape& s : shapes(scene, window, o)) {
    if (s.kind == Shape::Polygon) {
      if (s.filled) canvas.fill_polygon(s.pts, s.fill, s.opacity);
      if (s.stroke_width > 0) canvas.polyline(s.pts, true, s.stroke, s.stroke_width, s.dashed);
    } else if (s.kind == Shape::Line) {
      canvas.line(s.pts[0].first, s.pts[0].second, s.pts[1].first, s.pts[1].second, s.stroke, s.stroke_width, false,
                  s.opacity);
    } else {
      canvas.disc(s.pts[0].first, s.pts[0].second, s.radius, s.fill);
    }
  }
  return canvas.image();
}

}  // namespace psp
