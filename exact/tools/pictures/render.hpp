// The VIEW from a point of the source, answered by a PSP tree (issue 11,
// item 5). A pinhole camera at a rational point `eye` strictly inside the
// tree's source (its window) looks along n_S (a window's: towards +z); pixel
// (i, j) of a W x H image is the exact ray eye + t (u_i U + w_j V + N),
// t > 0, through its pixel centre on the image plane one unit ahead:
//   u_i = R (2i + 1 - W) / W,   w_j = R (2j + 1 - H) / W
// (R the half-width of the field of view, square pixels), in the frame
// (U, V, N) of view_frame(): for a source facing +z (every window) the axes,
// so that (u_i, w_j, 1) is the direction; columns grow with +x and rows with
// +y: seen from below with +x to the right, +y is down, so the picture is
// not mirrored. Every answer here is exact; only the colours (and, for a
// tilted source, the frame's rounding) are display.
#pragma once

#include "exact/tools/pictures/image_io.hpp"
#include "exact/tree/tree.hpp"

#include <string>
#include <vector>

namespace psp {

struct ViewOptions {
  Point3 eye;
  int width = 256, height = 256;
  Rat half_width = 1;  // tan of half the horizontal field of view: 1 is 90 degrees
};

// Why the view cannot be taken (the eye not strictly inside the source or
// window, a size or field of view out of range), or "" when it can.
std::string view_problem(const Source& s, const ViewOptions& o);
std::string view_problem(const Window& w, const ViewOptions& o);

// The camera's frame, rational: U (columns), V (rows), N (ahead, a positive
// multiple of n_S up to rounding). A source facing +z gets the exact axes;
// another the orthonormal frame of its plane (U along its first edge,
// V = N x U) rounded to multiples of 2^-20 -- display only: each pixel's
// ray is exact, whichever frame it came from, and N . n_S > 0 keeps it in
// the tree's domain.
struct ViewFrame {
  Point3 u{Rat(1), Rat(0), Rat(0)}, v{Rat(0), Rat(1), Rat(0)}, n{Rat(0), Rat(0), Rat(1)};
};
ViewFrame view_frame(const Source& s);

// The exact direction (u_i, w_j, 1) of pixel (i, j), in the axes' frame.
Point3 pixel_direction(const ViewOptions& o, int i, int j);
// u_i U + w_j V + N.
Point3 pixel_direction(const ViewOptions& o, const ViewFrame& f, int i, int j);

// The centre of the source (its corners' centroid; a window's centre).
Point3 source_centre(const Source& s);

struct ViewPixel {
  int visible = -1;  // the polygon the ray sees first, -1: none
  int leaf = -1;     // the tree's leaf of the ray's line, -1: on a split hyperplane
  // query_line's on_boundary: the line meets an edge line of the scene, or
  // lies on a split hyperplane of the tree.
  bool on_boundary = false;
  // `visible` is the tree's answer (the leaf's label); false where the tree
  // has none -- on a split hyperplane, or a non-V tree's line meeting an edge
  // line -- and `visible` is exact ray shooting instead (ray_shoot.hpp).
  bool by_tree = false;
  bool leaf_edge = false;  // the leaf differs from the right or lower neighbour's
};

struct View {
  ViewOptions options;
  std::vector<ViewPixel> pixels;  // row-major, top row (j = 0) first
  std::vector<int> polygons_seen;  // sorted ids
  long boundary_pixels = 0;        // on_boundary
  long off_leaf_pixels = 0;        // leaf == -1
  long leaves_seen = 0;            // distinct leaves
  int width() const { return options.width; }
  int height() const { return options.height; }
  const ViewPixel& at(int i, int j) const { return pixels[static_cast<size_t>(j) * options.width + i]; }
};

// Asks the tree for every pixel's line (query_line). A V/CGV tree's leaf
// names the visible polygon; another tree's leaf its stabbed set, of which
// the first hit beyond the source is taken. Throws std::invalid_argument
// with view_problem()'s message when the view cannot be taken.
View render_view(const PspTree& tree, const Scene& scene, const ViewOptions& o);

// The picture of a view: polygon colours, leaf edges darkened, boundary
// pixels in the marker colour (palette.hpp).
Image view_image(const View& v);
// The same as SVG: per row, one rectangle per run of equal pixels, each
// classed ("poly-K", "none", "boundary", plus "edge" on leaf edges).
std::string view_svg(const View& v);

}  // namespace psp
