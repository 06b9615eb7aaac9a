// The procedural city of issue 12: boxes on a street grid, street-level
// view cells. All coordinates are integers.
//
// Blocks of 2 x 2 lots (a lot is 32 x 32) stand on a G x G grid with a pitch
// of 80, so streets 16 wide run between them and around the city; each lot
// holds one box inset by 1..8 on every side, 8..96 high. Boxes fill the
// blocks row by row; G = ceil(sqrt(ceil(N / 4))). A view cell is a 4 x 4 x 4
// box in the middle of a street, 1 above the ground: it never meets a box.
#include "exact/core/query_scenes.hpp"

#include "exact/core/random_scene.hpp"

#include <stdexcept>

namespace psp {

namespace {

constexpr std::int64_t kLot = 32, kPitch = 80, kStreet = 16;

Point3 pt(std::int64_t x, std::int64_t y, std::int64_t z) { return Point3{Rat(x), Rat(y), Rat(z)}; }

Polygon quad(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  Polygon p;
  p.vertices = {a, b, c, d};
  return p;
}

Polygon tri(const Point3& a, const Point3& b, const Point3& c) {
  Polygon p;
  p.vertices = {a, b, c};
  return p;
}

int blocks_per_side(int boxes) {
  const long blocks = (boxes + 3) / 4;
  int g = 1;
  while (static_cast<long>(g) * g < blocks) ++g;
  return g;
}

// The faces of the box [x0,x1] x [y0,y1] x [0,h], outward (counter-clockwise
// seen from outside): sides, top, and the bottom when asked; as two
// triangles each when asked.
void add_box(Scene& s, std::vector<int>& object, int id, std::int64_t x0, std::int64_t y0, std::int64_t x1,
             std::int64_t y1, std::int64_t h, bool bottom, bool triangles) {
  const Point3 a = pt(x0, y0, 0), b = pt(x1, y0, 0), c = pt(x1, y1, 0), d = pt(x0, y1, 0);
  const Point3 A = pt(x0, y0, h), B = pt(x1, y0, h), C = pt(x1, y1, h), D = pt(x0, y1, h);
  std::vector<Polygon> faces = {quad(a, b, B, A), quad(b, c, C, B), quad(c, d, D, C), quad(d, a, A, D), quad(A, B, C, D)};
  if (bottom) faces.push_back(quad(a, d, c, b));
  for (const Polygon& f : faces) {
    const auto& v = f.vertices;
    if (triangles) {
      s.polygons.push_back(tri(v[0], v[1], v[2]));
      s.polygons.push_back(tri(v[0], v[2], v[3]));
      object.insert(object.end(), 2, id);
    } else {
      s.polygons.push_back(f);
      object.push_back(id);
    }
  }
}

std::uint64_t mix(std::uint64_t seed, std::uint64_t salt) {
  SplitMix64 g(seed ^ (salt * 0x9E3779B97F4A7C15ull));
  return g.next();
}

}  // namespace

long city_polygon_count(const CityOptions& o) {
  return static_cast<long>(o.boxes) * o.box_faces + (o.ground ? 1 : 0);
}

QueryScene city_scene(const CityOptions& o) {
  if (o.boxes < 1 || o.boxes > 1000000)
    throw std::invalid_argument("a city needs 1..1000000 boxes, not " + std::to_string(o.boxes));
  if (o.box_faces != 5 && o.box_faces != 6 && o.box_faces != 10 && o.box_faces != 12)
    throw std::invalid_argument("box faces must be 5 or 6 (quads) or 10 or 12 (triangles), not " +
                                std::to_string(o.box_faces));
  if (o.view_cell < 0) throw std::invalid_argument("the view cell index must be >= 0");
  const int g = blocks_per_side(o.boxes);
  const bool bottom = o.box_faces == 6 || o.box_faces == 12, triangles = o.box_faces >= 10;

  QueryScene q;
  q.name = "city N=" + std::to_string(o.boxes) + " seed=" + std::to_string(o.seed) +
           " faces=" + std::to_string(o.box_faces) + (o.ground ? " ground" : "") +
           " cell=" + std::to_string(o.view_cell);
  q.scene.source = "city(" + q.name + ")";
  q.scene.polygons.reserve(static_cast<size_t>(city_polygon_count(o)));
  q.object.reserve(static_cast<size_t>(city_polygon_count(o)));
  SplitMix64 layout(mix(o.seed, 1));
  for (int id = 0; id < o.boxes; ++id) {
    const int block = id / 4, lot = id % 4;
    const std::int64_t lx = (block % g) * kPitch + (lot % 2) * kLot, ly = (block / g) * kPitch + (lot / 2) * kLot;
    const std::int64_t x0 = lx + layout.uniform(1, 8), x1 = lx + kLot - layout.uniform(1, 8);
    const std::int64_t y0 = ly + layout.uniform(1, 8), y1 = ly + kLot - layout.uniform(1, 8);
    add_box(q.scene, q.object, id, x0, y0, x1, y1, layout.uniform(8, 96), bottom, triangles);
  }
  const std::int64_t lo = -kStreet, hi = g * kPitch;
  if (o.ground) {
    q.scene.polygons.push_back(quad(pt(lo, lo, 0), pt(hi, lo, 0), pt(hi, hi, 0), pt(lo, hi, 0)));
    q.object.push_back(o.boxes);
  }

  // The view cell: in street j (of G + 1, around the city too), along x or
  // y, at a point drawn along it; the source is one of its faces other than
  // the bottom one.
  SplitMix64 view(mix(o.seed, 2 + static_cast<std::uint64_t>(o.view_cell)));
  const bool along_y = view.uniform(0, 1);
  const std::int64_t across = view.uniform(0, g) * kPitch - kStreet / 2 - 2;  // the cell's low side across the street
  const std::int64_t along = view.uniform(lo, hi - 4);
  const std::int64_t cx = along_y ? across : along, cy = along_y ? along : across;
  q.view_cell = ViewCell{pt(cx, cy, 1), pt(cx + 4, cy + 4, 5)};
  static const int kSourceFaces[5] = {0, 1, 2, 3, 5};  // view_cell_faces without -z
  q.source = view_cell_faces(*q.view_cell)[static_cast<size_t>(kSourceFaces[view.uniform(0, 4)])];
  q.target = static_cast<int>(view.uniform(0, o.boxes - 1));
  q.expected = Expected::Unknown;
  q.reason = "not known by construction: a street-level view among boxes";
  return q;
}

}  // namespace psp
