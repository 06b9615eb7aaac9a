#include "exact/tools/pictures/render.hpp"

#include "exact/tools/pictures/palette.hpp"
#include "exact/tools/ray_shoot.hpp"
#include "exact/tree/query.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

namespace psp {

namespace {
constexpr int kMaxSide = 8192;  // a larger view is a typo, not a picture
}

std::string view_problem(const Source& s, const ViewOptions& o) {
  if (o.width < 1 || o.height < 1 || o.width > kMaxSide || o.height > kMaxSide)
    return "the image size must be 1..8192 pixels on each side, not " + std::to_string(o.width) + "x" +
           std::to_string(o.height);
  if (o.half_width <= 0) return "the field of view's half-width must be > 0, not " + to_string(o.half_width);
  const Point3& e = o.eye;
  const std::string at = "the view point " + to_string(e.x) + "," + to_string(e.y) + "," + to_string(e.z);
  const auto w = window_of(s);
  if (height_above(s, e) != 0)
    return at + (w ? " is not in the window's plane z = " + to_string(w->z) : " is not in the source's plane");
  if (!strictly_inside(s, e))
    return at + " is not strictly inside the " + (w ? "window " + to_string(*w) : "source " + to_string(s));
  return "";
}

std::string view_problem(const Window& w, const ViewOptions& o) { return view_problem(source_of(w), o); }

namespace {

// x rounded to a multiple of 2^-20: a short rational for display.
Rat rounded(double x) {
  Rat r(static_cast<long>(std::llround(x * 1048576.0)), 1048576L);
  r.canonicalize();
  return r;
}

Point3 unit(double x, double y, double z) {
  const double l = std::sqrt(x * x + y * y + z * z);
  return {rounded(x / l), rounded(y / l), rounded(z / l)};
}

}  // namespace

ViewFrame view_frame(const Source& s) {
  const Vec3& n = s.normal;
  if (n.x == 0 && n.y == 0 && n.z > 0) return ViewFrame{};  // facing +z: the axes, exactly
  const double nx = n.x.get_d(), ny = n.y.get_d(), nz = n.z.get_d();
  const Vec3 e = s.corners[1] - s.corners[0];
  double ex = e.x.get_d(), ey = e.y.get_d(), ez = e.z.get_d();
  const double nn = nx * nx + ny * ny + nz * nz, en = (ex * nx + ey * ny + ez * nz) / nn;
  ex -= en * nx, ey -= en * ny, ez -= en * nz;  // in the plane, whatever the rounding
  // U and V made exactly orthogonal to n_S after rounding, so that every
  // pixel's d . n_S = N . n_S > 0, whatever the field of view.
  auto in_plane = [&](const Point3& p) {
    const Rat t = dot(n, p) / dot(n, n);
    return Point3{p.x - t * n.x, p.y - t * n.y, p.z - t * n.z};
  };
  ViewFrame f;
  f.n = unit(nx, ny, nz);
  f.u = in_plane(unit(ex, ey, ez));
  f.v = in_plane(unit(ny * ez - nz * ey, nz * ex - nx * ez, nx * ey - ny * ex));  // N x U
  if (dot(n, f.n) <= 0) f.n = {n.x, n.y, n.z};  // (not for a rounded unit n_S) n_S itself
  return f;
}

Point3 pixel_direction(const ViewOptions& o, int i, int j) { return pixel_direction(o, ViewFrame{}, i, j); }

Point3 pixel_direction(const ViewOptions& o, const ViewFrame& f, int i, int j) {
  const Rat w(o.width);
  const Rat a = o.half_width * Rat(2 * i + 1 - o.width) / w, b = o.half_width * Rat(2 * j + 1 - o.height) / w;
  if (f.u == Point3{Rat(1), Rat(0), Rat(0)} && f.v == Point3{Rat(0), Rat(1), Rat(0)} &&
      f.n == Point3{Rat(0), Rat(0), Rat(1)})
    return {a, b, Rat(1)};  // the axes: exactly (u_i, w_j, 1)
  return {a * f.u.x + b * f.v.x + f.n.x, a * f.u.y + b * f.v.y + f.n.y, a * f.u.z + b * f.v.z + f.n.z};
}

Point3 source_centre(const Source& s) { return corner_centroid(s); }

View render_view(const PspTree& tree, const Scene& scene, const ViewOptions& o) {
  if (const std::string why = view_problem(tree.source, o); !why.empty()) throw std::invalid_argument(why);
  const ViewFrame frame = view_frame(tree.source);
  View v;
  v.options = o;
  v.pixels.resize(static_cast<size_t>(o.width) * o.height);
  const Point3& e = o.eye;
  std::set<int> seen, leaves;
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      const Point3 d = pixel_direction(o, frame, i, j);
      const QueryResult r = query_line(tree, scene, e, Point3{e.x + d.x, e.y + d.y, e.z + d.z});
      // The eye is inside the source and d . n_S > 0: the line is in the tree's domain.
      if (!r.in_tree) throw std::logic_error("render_view: a pixel's line is outside the tree's domain");
      ViewPixel& px = v.pixels[static_cast<size_t>(j) * o.width + i];
      px.leaf = r.leaf;
      px.on_boundary = r.on_boundary;
      if (r.leaf >= 0 && tree.visibility) {
        // A V leaf is an open cell whose every line sees one polygon first;
        // a line of it that meets an edge line is a limit of such lines and
        // sees the same closed polygon (a polygon it touched in front would
        // be crossed by its neighbours).
        px.visible = r.leaf_visible.value_or(-1);
        px.by_tree = true;
      } else if (r.leaf >= 0 && !r.on_boundary) {
        px.visible = r.visible.value_or(-1);  // the leaf's stabbed set, first hit beyond the source
        px.by_tree = true;
      } else {
        px.visible = first_closed_hit(scene, e, d).polygon;
      }
      if (px.visible >= 0) seen.insert(px.visible);
      if (px.leaf >= 0) leaves.insert(px.leaf);
      v.boundary_pixels += px.on_boundary;
      v.off_leaf_pixels += px.leaf < 0;
    }
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      ViewPixel& px = v.pixels[static_cast<size_t>(j) * o.width + i];
      px.leaf_edge = (i + 1 < o.width && v.at(i + 1, j).leaf != px.leaf) ||
                     (j + 1 < o.height && v.at(i, j + 1).leaf != px.leaf);
    }
  v.polygons_seen.assign(seen.begin(), seen.end());
  v.leaves_seen = static_cast<long>(leaves.size());
  return v;
}

namespace {

Rgb pixel_colour(const ViewPixel& px) {
  if (px.on_boundary) return kBoundaryMarker;
  const Rgb c = polygon_colour(px.visible);
  return px.leaf_edge ? darkened(c, kLeafEdgeDarkening) : c;
}

std::string pixel_class(const ViewPixel& px) {
  if (px.on_boundary) return "boundary";
  const std::string base = px.visible >= 0 ? "poly-" + std::to_string(px.visible) : "none";
  return px.leaf_edge ? base + " edge" : base;
}

}  // namespace

Image view_image(const View& v) {
  Image img(v.width(), v.height(), kBackground);
  for (int j = 0; j < v.height(); ++j)
    for (int i = 0; i < v.width(); ++i) img.at(i, j) = pixel_colour(v.at(i, j));
  return img;
}

std::string view_svg(const View& v) {
  SvgDocument doc(v.width(), v.height(), true);
  const ViewOptions& o = v.options;
  doc.comment("psp render: view from " + to_string(o.eye.x) + "," + to_string(o.eye.y) + "," + to_string(o.eye.z) +
              " towards +z, half-width " + to_string(o.half_width) + "; " + std::to_string(v.boundary_pixels) +
              " boundary pixels");
  for (int j = 0; j < v.height(); ++j)
    for (int i = 0; i < v.width();) {
      const Rgb c = pixel_colour(v.at(i, j));
      const std::string cls = pixel_class(v.at(i, j));
      int end = i + 1;
      while (end < v.width() && pixel_class(v.at(end, j)) == cls) ++end;  // the class fixes the colour
      doc.rect(i, j, end - i, 1, c, cls);
      i = end;
    }
  return doc.str();
}

}  // namespace psp
