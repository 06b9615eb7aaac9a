#include "exact/tools/visible.hpp"

#include "exact/certify/certify.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/core/vec3.hpp"
#include "exact/polyhedra/cone.hpp"
#include "exact/polyhedra/grassmann.hpp"
#include "exact/tree/visibility.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <stdexcept>

namespace psp {

namespace {

// Does the closed segment p + t (q - p), t in [0, 1], meet the closed convex
// polygon? Cyrus-Beck in the polygon's plane after cutting the segment there.
bool segment_meets(const Polygon& poly, const Point3& p, const Point3& q) {
  const Normal3 nn = newell_normal(poly);
  const Vec3 n{nn.x, nn.y, nn.z};
  const Point3& v0 = poly.vertices[0];
  const Rat sp = dot(n, (p - v0)), sq = dot(n, (q - v0));
  if ((sp > 0 && sq > 0) || (sp < 0 && sq < 0)) return false;
  // The part of the segment in the plane: one point, or all of it.
  Rat lo = 0, hi = 1;
  if (sp != sq) lo = hi = sp / (sp - sq);
  const Vec3 d = (q - p);
  const size_t m = poly.vertices.size();
  for (size_t i = 0; i < m; ++i) {
    const Point3& a = poly.vertices[i];
    const Point3& b = poly.vertices[(i + 1) % m];
    const Vec3 inward = cross(n, (b - a));  // the polygon turns counter-clockwise about n
    const Rat at = dot(inward, (p - a)), slope = dot(inward, d);
    // at + t slope >= 0
    if (slope == 0) {
      if (at < 0) return false;
    } else if (slope > 0) {
      lo = std::max(lo, Rat(-at / slope));
    } else {
      hi = std::min(hi, Rat(-at / slope));
    }
    if (lo > hi) return false;
  }
  return true;
}

Point3 along(const Point3& p, const Point3& q, const Rat& t) {
  return {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z)};
}

// One occluder as the search sees it: its edge hyperplanes and the
// separator that orders it against the target face.
struct Occluder {
  int polygon;
  std::vector<Hyperplane<Int>> edges;
  std::optional<Hyperplane<Int>> before_target;  // positive side: the occluder is crossed first
};

class Search {
 public:
  Search(const Scene& scene, const Window& window, const std::vector<int>& target, int face,
         const VisibleOptions& o, VisibleStats& st)
      : scene_(scene), window_(window), target_(target), face_(face), o_(o), st_(st) {}

  // Every occluder, ordered against this face; false when none can block.
  void prepare(const std::vector<EdgeLine>& lines) {
    const Polygon& t = scene_.polygons[static_cast<size_t>(face_)];
    std::map<int, size_t> slot;
    for (const auto& l : lines) {
      if (std::find(target_.begin(), target_.end(), l.polygon) != target_.end()) continue;
      auto it = slot.find(l.polygon);
      if (it == slot.end()) {
        const Polygon& o = scene_.polygons[static_cast<size_t>(l.polygon)];
        Occluder oc{l.polygon, {}, std::nullopt};
        // Coplanar with the face: a line crossing both meets them at one
        // point, which lies in the target: such an occluder never blocks.
        if (coplanar(o, t)) {
          slot.emplace(l.polygon, SIZE_MAX);
          continue;
        }
        const auto plane = separating_plane(o, t);
        if (!plane)
          throw std::invalid_argument("polygons " + std::to_string(l.polygon) + " and " + std::to_string(face_) +
                                      " have no separating plane (they intersect): not supported yet");
        oc.before_target.emplace(plane->normal);
        it = slot.emplace(l.polygon, occluders_.size()).first;
        occluders_.push_back(std::move(oc));
      }
      if (it->second != SIZE_MAX) occluders_[it->second].edges.emplace_back(hyperplane_normal(l.plucker));
    }
  }

  // The cells of lines crossing the face in direction sigma; true on a witness.
  bool run(int sigma, VisibleAnswer& answer) {
    Cone<Int> root = whole_space<Int>();
    try {
      for (const auto& h : header_normals(window_)) add_halfspace(root, h);
      for (const auto& l : edge_lines(face_scene())) {
        Vec6<Int> h = hyperplane_normal(l.plucker);
        add_halfspace(root, sigma > 0 ? h : negated(h));
      }
    } catch (const std::invalid_argument&) {
      return false;  // no line crosses the window and the face this way
    }
    std::vector<int> all(occluders_.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    ++st_.cells;
    return cell(root, all, true, answer);
  }

 private:
  Scene face_scene() const {
    Scene s;
    s.polygons.push_back(scene_.polygons[static_cast<size_t>(face_)]);
    return s;
  }

  // What an occluder is to a cell: gone (no line of it crosses the occluder
  // before the face), blocking (every line does), or undecided, with a
  // hyperplane that cuts the cell.
  enum class Verdict { Gone, Blocks, Undecided };
  Verdict judge(const Cone<Int>& c, const Occluder& o, const Hyperplane<Int>*& cut) const {
    bool pos = false, neg = false;
    cut = nullptr;
    for (const auto& h : o.edges) {
      const Side s = classify(c, h);
      pos = pos || s == Side::Positive;
      neg = neg || s == Side::Negative;
      if (pos && neg) return Verdict::Gone;  // strict opposite sides: the closed polygon is missed
      if (s == Side::Cut && !cut) cut = &h;
    }
    if (cut) return Verdict::Undecided;
    const Side order = classify(c, *o.before_target);
    if (order == Side::Negative) return Verdict::Gone;  // the face is crossed first
    if (order == Side::Positive) return Verdict::Blocks;
    cut = &*o.before_target;
    return Verdict::Undecided;
  }

  bool cell(const Cone<Int>& c, const std::vector<int>& in_play, bool root, VisibleAnswer& answer) {
    std::vector<int> still;
    const Hyperplane<Int>* split = nullptr;
    for (const int k : in_play) {
      const Hyperplane<Int>* cut = nullptr;
      const Verdict v = judge(c, occluders_[static_cast<size_t>(k)], cut);
      if (v == Verdict::Blocks) {
        ++st_.blocked;
        return false;
      }
      if (v == Verdict::Undecided) {
        still.push_back(k);
        if (!split) split = cut;
      }
    }
    if (root) st_.occluders_in_play += static_cast<long>(still.size());
    if (still.empty()) return free_cell(c, answer);
    ++st_.splits;
    Cone<Int> pos, neg;
    const size_t mark = c.store->mark();
    split_cone(c, *split, pos, neg);
    bool found = false;
    for (const Cone<Int>* half : {&pos, &neg}) {
      ++st_.cells;
      if (o_.emptiness_on_split) {
        ++st_.emptiness_tests;
        if (decide_emptiness(*half).verdict == Emptiness::Empty) {
          ++st_.empty;
          continue;
        }
      }
      if (cell(*half, still, false, answer)) {
        found = true;
        if (o_.early_exit) break;
      }
    }
    c.store->rollback(mark);
    return found;
  }

  // No occluder is crossed before the face by any line of the cell: it
  // proves VISIBLE when it holds a real line, which is then the witness.
  bool free_cell(const Cone<Int>& c, VisibleAnswer& answer) {
    ++st_.free_cells;
    ++st_.emptiness_tests;
    const EmptinessResult<Int> r = decide_emptiness(c);
    if (r.verdict != Emptiness::NonEmpty) {
      ++st_.empty;
      return false;
    }
    if (answer.witness) return true;  // counting every cell: keep the first witness
    const auto line = real_line_in_cell(c, r, ray_sum(c));
    if (!line) throw std::logic_error("visible: a non-empty free cell without a rational real line");
    answer.witness = endpoints(line->first, line->second);
    answer.witness_face = face_;
    return true;
  }

  // The line's points on the window's plane and on the face's plane.
  std::pair<Point3, Point3> endpoints(const Point3& a, const Point3& b) const {
    const Point3 p = along(a, b, (window_.z - a.z) / (b.z - a.z));
    const Polygon& t = scene_.polygons[static_cast<size_t>(face_)];
    const Normal3 nn = newell_normal(t);
    const Vec3 n{nn.x, nn.y, nn.z};
    const Rat ta = dot(n, (a - t.vertices[0])), tb = dot(n, (b - t.vertices[0]));
    return {p, along(a, b, ta / (ta - tb))};
  }

  const Scene& scene_;
  const Window& window_;
  const std::vector<int>& target_;
  int face_;
  const VisibleOptions& o_;
  VisibleStats& st_;
  std::vector<Occluder> occluders_;
};

// Is q strictly inside the convex polygon (in its plane)?
bool strictly_inside(const Polygon& poly, const Point3& q) {
  const Normal3 nn = newell_normal(poly);
  const Vec3 n{nn.x, nn.y, nn.z};
  if (dot(n, (q - poly.vertices[0])) != 0) return false;
  const size_t m = poly.vertices.size();
  for (size_t i = 0; i < m; ++i) {
    const Point3& a = poly.vertices[i];
    const Point3& b = poly.vertices[(i + 1) % m];
    if (dot(cross(n, (b - a)), (q - a)) <= 0) return false;
  }
  return true;
}

Rat rounded(const Rat& x, const Int& grid) {
  Int f;
  mpz_fdiv_q(f.get_mpz_t(), Int(x.get_num() * grid * 2 + x.get_den()).get_mpz_t(), Int(2 * x.get_den()).get_mpz_t());
  Rat r(f, grid);
  r.canonicalize();  // GMP's operations need canonical fractions
  return r;
}

}  // namespace

std::pair<Point3, Point3> simpler_witness(const Scene& scene, const Window& w, int face, const std::vector<int>& target,
                                          const std::pair<Point3, Point3>& witness) {
  const Polygon& t = scene.polygons[static_cast<size_t>(face)];
  // q in affine coordinates of the face's plane: q = a + u (b - a) + v (c - a)
  // over a spanning corner, so that rounding u, v keeps q in the plane.
  const Point3& a = t.vertices[0];
  size_t i1 = 1, i2 = 2;
  const Normal3 nn = newell_normal(t);
  const Vec3 n{nn.x, nn.y, nn.z};
  for (i2 = 2; i2 < t.vertices.size(); ++i2)
    if (dot(cross((t.vertices[i1] - a), (t.vertices[i2] - a)), n) != 0) break;
  const Vec3 e1 = (t.vertices[i1] - a), e2 = t.vertices[i2 % t.vertices.size()] - a;
  const Vec3 g = cross(e1, e2);
  const Vec3 r = (witness.second - a);
  // Cramer's rule in the plane: u = ((r x e2) . g) / (g . g), v = ((e1 x r) . g) / (g . g).
  const Rat gg = dot(g, g);
  const Rat u = dot(cross(r, e2), g) / gg, v = dot(cross(e1, r), g) / gg;
  for (unsigned k = 0; k <= 64; ++k) {
    const Int grid = Int(1) << k;
    const Point3 p{rounded(witness.first.x, grid), rounded(witness.first.y, grid), w.z};
    const Rat ur = rounded(u, grid), vr = rounded(v, grid);
    const Point3 q{a.x + ur * e1.x + vr * e2.x, a.y + ur * e1.y + vr * e2.y, a.z + ur * e1.z + vr * e2.z};
    if (!(w.x0 < p.x && p.x < w.x1 && w.y0 < p.y && p.y < w.y1) || !strictly_inside(t, q)) continue;
    if (segment_meets_other(scene, p, q, target)) continue;
    return {p, q};
  }
  return witness;
}

bool segment_meets_other(const Scene& scene, const Point3& p, const Point3& q, const std::vector<int>& except) {
  for (size_t k = 0; k < scene.polygons.size(); ++k) {
    if (std::find(except.begin(), except.end(), static_cast<int>(k)) != except.end()) continue;
    if (segment_meets(scene.polygons[k], p, q)) return true;
  }
  return false;
}

VisibleAnswer visible_from_window(const Scene& scene, const Window& window, const std::vector<int>& target,
                                  const VisibleOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  if (target.empty()) throw std::invalid_argument("visible: the target has no face");
  for (const int f : target)
    if (f < 0 || static_cast<size_t>(f) >= scene.polygons.size())
      throw std::invalid_argument("visible: target face " + std::to_string(f) + " is not in the scene (" +
                                  std::to_string(scene.polygons.size()) + " polygons)");
  if (auto why = visibility_unsupported(scene, window)) throw std::invalid_argument("visible: " + *why);
  VisibleAnswer answer;
  answer.stats.occluders = static_cast<long>(scene.polygons.size() - target.size());
  const std::vector<EdgeLine> lines = edge_lines(scene);
  for (const int face : target) {
    Search s(scene, window, target, face, options, answer.stats);
    s.prepare(lines);
    for (const int sigma : {+1, -1})
      if (s.run(sigma, answer)) answer.visible = true;
    if (answer.visible && options.early_exit) break;
  }
  if (answer.witness) {
    if (options.simple_witness)
      answer.witness = simpler_witness(scene, window, answer.witness_face, target, *answer.witness);
    const auto& [p, q] = *answer.witness;
    // Belt and braces: the witness is checked in 3-D before it is given.
    if (segment_meets_other(scene, p, q, target))
      throw std::logic_error("visible: the witness segment meets an occluder");
  }
  answer.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return answer;
}

}  // namespace psp
