#include "exact/tools/pictures/render.hpp"

#include "exact/tools/pictures/palette.hpp"
#include "exact/tools/ray_shoot.hpp"
#include "exact/tree/query.hpp"

#include <set>
#include <stdexcept>

namespace psp {

namespace {
constexpr int kMaxSide = 8192;  // a larger view is a typo, not a picture
}

std::string view_problem(const Window& w, const ViewOptions& o) {
  if (o.width < 1 || o.height < 1 || o.width > kMaxSide || o.height > kMaxSide)
    return "the image size must be 1..8192 pixels on each side, not " + std::to_string(o.width) + "x" +
           std::to_string(o.height);
  if (o.half_width <= 0) return "the field of view's half-width must be > 0, not " + to_string(o.half_width);
  const Point3& e = o.eye;
  if (e.z != w.z)
    return "the view point " + to_string(e.x) + "," + to_string(e.y) + "," + to_string(e.z) +
           " is not in the window's plane z = " + to_string(w.z);
  if (!(w.x0 < e.x && e.x < w.x1 && w.y0 < e.y && e.y < w.y1))
    return "the view point " + to_string(e.x) + "," + to_string(e.y) + "," + to_string(e.z) +
           " is not strictly inside the window " + to_string(w);
  return "";
}

Point3 pixel_direction(const ViewOptions& o, int i, int j) {
  const Rat w(o.width);
  return {o.half_width * Rat(2 * i + 1 - o.width) / w, o.half_width * Rat(2 * j + 1 - o.height) / w, Rat(1)};
}

View render_view(const PspTree& tree, const Scene& scene, const ViewOptions& o) {
  if (const std::string why = view_problem(tree.window, o); !why.empty()) throw std::invalid_argument(why);
  View v;
  v.options = o;
  v.pixels.resize(static_cast<size_t>(o.width) * o.height);
  const Point3& e = o.eye;
  std::set<int> seen, leaves;
  for (int j = 0; j < o.height; ++j)
    for (int i = 0; i < o.width; ++i) {
      const Point3 d = pixel_direction(o, i, j);
      const QueryResult r = query_line(tree, scene, e, Point3{e.x + d.x, e.y + d.y, e.z + d.z});
      // The eye is inside the window and d_z > 0: the line is in the tree's domain.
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
        px.visible = r.visible.value_or(-1);  // the leaf's stabbed set, first hit beyond the window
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
