#include "exact/query/visible.hpp"

#include "exact/query/back_faces.hpp"

#include "exact/certify/certify.hpp"
#include "exact/core/interval.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/core/vec3.hpp"
#include "exact/polyhedra/cone.hpp"
#include "exact/polyhedra/grassmann.hpp"
#include "exact/query/visible_record.hpp"
#include "exact/tree/visibility.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <stdexcept>

namespace psp {

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Vec3 normal_vec(const Polygon& poly) {
  const Normal3 n = newell_normal(poly);
  return {n.x, n.y, n.z};
}

// Does the closed segment [p, q] meet the closed convex polygon? Exact.
bool segment_meets(const Polygon& poly, const Point3& p, const Point3& q) {
  return segment_meets_polygon(poly, plane_of(poly), p, q);
}

Point3 along(const Point3& p, const Point3& q, const Rat& t) {
  return {p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.z + t * (q.z - p.z)};
}

// Affine coordinates in a polygon's plane: x = a + u e1 + v e2, over a
// spanning corner, so that rounding u, v keeps the point in the plane.
struct PlaneFrame {
  Point3 a;
  Vec3 e1, e2, g;
  explicit PlaneFrame(const std::vector<Point3>& v) : a(v[0]) {
    Polygon p;
    p.vertices = v;
    const Vec3 n = normal_vec(p);
    size_t i2 = 2;
    for (; i2 < v.size(); ++i2)
      if (dot(cross(v[1] - a, v[i2] - a), n) != 0) break;
    e1 = v[1] - a;
    e2 = v[i2 % v.size()] - a;
    g = cross(e1, e2);
  }
  // Cramer's rule in the plane: u = ((r x e2) . g) / (g . g), v = ((e1 x r) . g) / (g . g).
  std::pair<Rat, Rat> coordinates(const Point3& x) const {
    const Vec3 r = x - a;
    const Rat gg = dot(g, g);
    return {dot(cross(r, e2), g) / gg, dot(cross(e1, r), g) / gg};
  }
  Point3 point(const Rat& u, const Rat& v) const {
    return {a.x + u * e1.x + v * e2.x, a.y + u * e1.y + v * e2.y, a.z + u * e1.z + v * e2.z};
  }
};

Rat rounded(const Rat& x, const Int& grid) {
  Int f;
  mpz_fdiv_q(f.get_mpz_t(), Int(x.get_num() * grid * 2 + x.get_den()).get_mpz_t(), Int(2 * x.get_den()).get_mpz_t());
  Rat r(f, grid);
  r.canonicalize();  // GMP's operations need canonical fractions
  return r;
}

bool in_target(const std::vector<int>& target, int k) {
  return std::find(target.begin(), target.end(), k) != target.end();
}

// An occluder crossing the target face: the search cannot order them, so
// the face is cut by the occluder's plane and each piece searched alone.
struct CrossingOccluder : std::invalid_argument {
  int polygon;
  CrossingOccluder(int k, const std::string& what) : std::invalid_argument(what), polygon(k) {}
};

// One occluder as the search sees it: its edge hyperplanes and the
// separator that orders it against the target face.
struct Occluder {
  int polygon;
  const Polygon* shape;  // its part beyond the source
  const std::vector<Hyperplane<Int>>* edges;  // the shape's (edge_hyperplanes)
  // Positive side: the occluder is crossed first. Made when first needed:
  // most occluders are gone from a cell by their edges alone.
  mutable std::optional<Hyperplane<Int>> before_target;
  // In the target face's plane (and no face of the target): a line through
  // both meets them at one point, a tie, which is never a first hit in the
  // target (SPEC §8's witness meets no other closed polygon). Such an
  // occluder blocks every line through its interior, with no separator.
  bool tie = false;
};

// An occluder still in play in a cell, with the edges whose side the cell
// (or an ancestor) already showed: a sub-cell lies on the same side, so
// they are not classified again (proofs-notes/from-region.md, "Inherited
// edge sides"). Bit i: edge i (the first 64 edges; the rest are always
// classified).
struct InPlay {
  int k;
  std::uint64_t known = 0, positive = 0;
};

// The search over the lines from the source to one target face.
class Search {
 public:
  Search(const Source& source, const Polygon& face, int face_index, const VisibleOptions& o, VisibleStats& st,
         VisibleRecorder* rec)
      : source_(source), face_(face), face_edges_(edge_hyperplanes(face)), face_index_(face_index), o_(o), st_(st),
        rec_(rec) {}

  // An occluder (its part beyond the source, with its edges' hyperplanes)
  // that shaft culling kept; not coplanar with the face (a line crossing
  // both meets them at one point, which lies in the target: such an
  // occluder never blocks).
  void add(int polygon, const Polygon& o, const std::vector<Hyperplane<Int>>& edges, bool tie = false) {
    occluders_.push_back(Occluder{polygon, &o, &edges, std::nullopt, tie});
  }

  // The cells of lines crossing the face in direction sigma; true on a witness.
  bool run(int sigma, VisibleAnswer& answer) {
    Cone<Int> root = whole_space<Int>();
    std::vector<Vec6<Int>> rows = source_header_normals(source_);
    for (const auto& h : face_edges_) rows.push_back(sigma > 0 ? h.normal : negated(h.normal));
    if (rec_) rec_->begin_tree(face_index_, sigma);
    try {
      for (const auto& h : rows) add_halfspace(root, h);
    } catch (const std::invalid_argument&) {
      if (rec_) rec_->root_infeasible(rows);
      return false;  // no line crosses the source and the face this way
    }
    std::vector<InPlay> all(occluders_.size());
    for (size_t i = 0; i < all.size(); ++i) all[i].k = static_cast<int>(i);
    ++st_.cells;
    return cell(root, all, true, answer);
  }

 private:
  // What an occluder is to a cell: gone (no line of it crosses the occluder
  // before the face), blocking (every line does), or undecided, with a
  // hyperplane that cuts the cell.
  enum class Verdict { Gone, Blocks, Undecided };
  Verdict judge(const Cone<Int>& c, const Occluder& o, InPlay& p, const Hyperplane<Int>*& cut, int& cuts) const {
    bool pos = false, neg = false;
    cut = nullptr;
    cuts = 0;
    const auto& edges = *o.edges;
    for (size_t i = 0; i < edges.size(); ++i) {
      const auto& h = edges[i];
      const std::uint64_t bit = i < 64 ? std::uint64_t{1} << i : 0;
      Side s;
      if (p.known & bit) {
        s = p.positive & bit ? Side::Positive : Side::Negative;
      } else {
        s = classify(c, h);
        if (s != Side::Cut) p.known |= bit, p.positive |= s == Side::Positive ? bit : 0;
      }
      pos = pos || s == Side::Positive;
      neg = neg || s == Side::Negative;
      if (pos && neg) return Verdict::Gone;  // strict opposite sides: the closed polygon is missed
      if (s == Side::Cut) {
        ++cuts;
        if (!cut) cut = &h;
      }
    }
    if (cut) return Verdict::Undecided;
    if (o.tie) return Verdict::Blocks;  // every line crosses its interior, in the face's plane
    if (!o.before_target) {
      const auto plane = separating_plane(*o.shape, face_);
      if (!plane)
        throw CrossingOccluder(o.polygon, "polygons " + std::to_string(o.polygon) + " and " +
                                              std::to_string(face_index_) + " cross beyond the source");
      o.before_target.emplace(plane->normal);
    }
    const Side order = classify(c, *o.before_target);
    if (order == Side::Negative) return Verdict::Gone;  // the face is crossed first
    if (order == Side::Positive) return Verdict::Blocks;
    cut = &*o.before_target;
    return Verdict::Undecided;
  }

  bool cell(const Cone<Int>& c, const std::vector<InPlay>& in_play, bool root, VisibleAnswer& answer) {
    check_stop();
    std::vector<InPlay> still;
    const Hyperplane<Int>* split = nullptr;
    int fewest = 1 << 30;
    for (InPlay p : in_play) {
      const int k = p.k;
      const Hyperplane<Int>* cut = nullptr;
      int cuts = 0;
      const Verdict v = judge(c, occluders_[static_cast<size_t>(k)], p, cut, cuts);
      if (v == Verdict::Blocks) {
        ++st_.blocked;
        if (rec_) record_blocked(c, occluders_[static_cast<size_t>(k)]);
        return false;
      }
      if (v == Verdict::Undecided) {
        still.push_back(p);
        // Split where an occluder is nearest to being decided: the fewest
        // of its edges cut the cell (a separator alone counts as none).
        if (cuts < fewest) split = cut, fewest = cuts;
      }
    }
    if (root) st_.occluders_in_play += static_cast<long>(still.size());
    if (still.empty()) return free_cell(c, answer);
    ++st_.splits;
    if (rec_) rec_->split(split->normal);
    Cone<Int> pos, neg;
    const size_t mark = c.store->mark();
    split_cone(c, *split, pos, neg);
    bool found = false;
    for (const Cone<Int>* half : {&pos, &neg}) {
      ++st_.cells;
      if (o_.emptiness_on_split) {
        ++st_.emptiness_tests;
        // Only the verdict, q_sign and zero are read (the recorder's): no points.
        const EmptinessResult<Int> r = decide_emptiness(*half, false);
        if (r.verdict == Emptiness::Empty) {
          ++st_.empty;
          if (rec_) rec_->empty(*half, r);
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
    // The verdict first, without points; the points only for the witness
    // (the same test again, with them: the same result as ever).
    const EmptinessResult<Int> v = decide_emptiness(c, false);
    if (v.verdict != Emptiness::NonEmpty) {
      ++st_.empty;
      if (rec_) rec_->empty(c, v);
      return false;
    }
    if (answer.witness) return true;  // counting every cell: keep the first witness
    const EmptinessResult<Int> r = decide_emptiness(c);
    const auto line = real_line_in_cell(c, r, ray_sum(c));
    if (!line) throw std::logic_error("visible: a non-empty free cell without a rational real line");
    answer.witness = endpoints(line->first, line->second);
    answer.witness_face = face_index_;
    return true;
  }

  void check_stop() const {
    if (o_.cancel && o_.cancel->load(std::memory_order_relaxed)) throw VisibleStopped("visible: cancelled");
    if (o_.deadline != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() > o_.deadline)
      throw VisibleStopped("visible: the time limit ran out after " + std::to_string(st_.cells) + " cells");
  }

  // The certificate's facts for a blocked cell (judge found them to hold).
  void record_blocked(const Cone<Int>& c, const Occluder& o) const {
    std::vector<Vec6<Int>> edges;
    for (const auto& h : *o.edges) edges.push_back(h.normal);
    if (o.tie) rec_->blocked_tie(c, o.polygon, edges);
    else rec_->blocked(c, o.polygon, *o.shape, edges, o.before_target->normal);
  }

  // The line's points on the source's plane and on the face's plane.
  std::pair<Point3, Point3> endpoints(const Point3& a, const Point3& b) const {
    const Rat ha = height_above(source_, a), hb = height_above(source_, b);
    const Vec3 n = normal_vec(face_);
    const Rat ta = dot(n, (a - face_.vertices[0])), tb = dot(n, (b - face_.vertices[0]));
    return {along(a, b, ha / (ha - hb)), along(a, b, ta / (ta - tb))};
  }

  const Source& source_;
  const Polygon& face_;
  const std::vector<Hyperplane<Int>> face_edges_;  // made once for both crossing directions
  int face_index_;
  const VisibleOptions& o_;
  VisibleStats& st_;
  VisibleRecorder* rec_;  // nullptr unless certifying
  std::vector<Occluder> occluders_;
};

}  // namespace

VisibilityQuery::VisibilityQuery(const Scene& scene, const Source& source, const VisibleOptions& options)
    : VisibilityQuery(std::make_shared<const SceneGeometry>(scene), source, options) {}

VisibilityQuery::VisibilityQuery(std::shared_ptr<const SceneGeometry> geometry, const Source& source,
                                 const VisibleOptions& options)
    : geometry_(std::move(geometry)), scene_(geometry_->scene()), source_(source), options_(options) {
  const auto start = Clock::now();
  const Rat offset = dot(source_.normal, source_.corners[0]);  // height(x) = n . x - offset
  // The sign of a height, filtered: intervals first, exact when they straddle 0.
  const RoundToNearestScope nearest;
  const Interval nx = to_interval(source_.normal.x), ny = to_interval(source_.normal.y),
                 nz = to_interval(source_.normal.z), off = to_interval(offset);
  auto height_sign = [&](const Point3& x, const Interval3& ix) {
    const Interval h = nx * ix[0] + ny * ix[1] + nz * ix[2] - off;
    const FilterSign f = h.certain_sign();
    return decided(f) ? sign_of(f) : sgn(dot(source_.normal, x) - offset);
  };
  const size_t n = scene_.polygons.size();
  beyond_.assign(n, 0);
  in_plane_.assign(n, false);
  for (size_t k = 0; k < n; ++k) {
    const auto& poly = scene_.polygons[k];
    const auto& iv = geometry_->vertices(static_cast<int>(k));
    bool above = false, below = false;
    for (size_t i = 0; i < iv.size(); ++i) {
      const int s = height_sign(poly.vertices[i], iv[i]);
      above = above || s > 0;
      below = below || s < 0;
    }
    in_plane_[k] = !above && !below;
    if (!above) {
      ++behind_;
      continue;
    }
    ++beyond_count_;
    if (!below) {  // wholly beyond: the polygon itself
      beyond_[k] = 1;
      continue;
    }
    beyond_[k] = 2;
    clipped_.emplace(static_cast<int>(k), Clipped{});
  }
  if (options_.back_faces) back_face_ = droppable_back_faces(*geometry_, source_);
  setup_seconds_ = since(start);
}

const VisibilityQuery::Clipped& VisibilityQuery::clipped(int k) const {
  const Clipped& c = clipped_.at(k);
  std::call_once(*c.part_once, [&] {
    c.part = *beyond_source(source_, scene_.polygons[static_cast<size_t>(k)]);
    const RoundToNearestScope nearest;
    for (const auto& x : c.part.vertices) c.vertices.push_back(to_intervals(x));
    c.box = outward_box(c.part.vertices);
  });
  return c;
}

const std::vector<Hyperplane<Int>>& VisibilityQuery::clipped_edges(int k) const {
  const Clipped& c = clipped(k);
  std::call_once(*c.edges_once, [&] { c.edges = edge_hyperplanes(c.part); });
  return c.edges;
}

const Polygon& VisibilityQuery::beyond(int k) const {
  return beyond_[static_cast<size_t>(k)] == 2 ? clipped(k).part : scene_.polygons[static_cast<size_t>(k)];
}

VertexIntervals VisibilityQuery::beyond_vertices(int k) const {
  if (beyond_[static_cast<size_t>(k)] == 2) return clipped(k).vertices;
  return geometry_->vertices(k);
}

bool VisibilityQuery::in_face_plane(int face, int k) const {
  const Polygon& o = beyond(k);
  const auto& iv = beyond_vertices(k);
  for (size_t i = 0; i < iv.size(); ++i)
    if (geometry_->side(face, o.vertices[i], iv[i]) != 0) return false;
  return true;
}

bool VisibilityQuery::is_witness(const std::vector<int>& target, const Point3& p, const Point3& q) const {
  if (!strictly_inside(source_, p) || !(height_above(source_, q) > 0)) return false;
  int face = -1;
  for (const int f : target)
    if (f >= 0 && static_cast<size_t>(f) < scene_.polygons.size() &&
        strictly_inside(scene_.polygons[static_cast<size_t>(f)], q))
      face = f;
  if (face < 0) return false;
  std::vector<int> near;
  geometry_->boxes().overlapping(outward_box(std::vector<Point3>{p, q}), near);
  const RoundToNearestScope nearest;
  const Interval3 ip = to_intervals(p), iq = to_intervals(q);
  // Another face of the target in the face's plane meets the segment at q
  // at most: a tie within the target (a duplicate face of one object), so
  // the face is still a first hit. Any other polygon it meets is in front.
  auto tied_in_target = [&](int k) {
    return beyond_[static_cast<size_t>(k)] && std::find(target.begin(), target.end(), k) != target.end() &&
           in_face_plane(face, k);
  };
  for (const int k : near)
    if (!in_plane_[static_cast<size_t>(k)] && k != face && geometry_->segment_meets(k, p, q, ip, iq) &&
        !tied_in_target(k))
      return false;
  return true;
}

std::pair<Point3, Point3> VisibilityQuery::simpler(int face, const std::vector<int>& target,
                                                   const std::pair<Point3, Point3>& witness) const {
  const Polygon& t = scene_.polygons[static_cast<size_t>(face)];
  const PlaneFrame fs(source_.corners), ft(t.vertices);
  const auto [ps, pt] = fs.coordinates(witness.first);
  const auto [qs, qt] = ft.coordinates(witness.second);
  for (unsigned k = 0; k <= 64; ++k) {
    const Int grid = Int(1) << k;
    const Point3 p = fs.point(rounded(ps, grid), rounded(pt, grid));
    const Point3 q = ft.point(rounded(qs, grid), rounded(qt, grid));
    if (is_witness(target, p, q)) return {p, q};
  }
  return witness;
}

VisibleAnswer VisibilityQuery::answer(const std::vector<int>& target) const {
  const auto start = Clock::now();
  VisibleAnswer a = search(target, options_.back_faces);
  // Every witness is checked in 3-D, against every polygon, before it is given.
  auto witness_fails = [&] { return a.witness && !is_witness(target, a.witness->first, a.witness->second); };
  bool fails = witness_fails();
  // Without back faces the search may free lines that a dropped face
  // blocks (a mesh that is not embedded): its witness then fails, and the
  // search runs again with them all. (A HIDDEN answer stays right with
  // fewer occluders: they only free lines.)
  if (fails && options_.back_faces) {
    const long dropped = a.stats.back_faces;
    a = search(target, false);
    a.stats.back_faces = dropped;
    a.stats.back_face_retries = 1;
    fails = witness_fails();
  }
  if (fails) throw std::logic_error("visible: the witness fails the exact segment test");  // belt and braces
  a.stats.seconds = since(start);
  a.stats.seconds_setup = setup_seconds_;
  return a;
}

VisibleAnswer VisibilityQuery::search(const std::vector<int>& target, bool drop_back_faces) const {
  if (target.empty()) throw std::invalid_argument("visible: the target has no face");
  for (const int f : target)
    if (f < 0 || static_cast<size_t>(f) >= scene_.polygons.size())
      throw std::invalid_argument("visible: target face " + std::to_string(f) + " is not in the scene (" +
                                  std::to_string(scene_.polygons.size()) + " polygons)");
  VisibleAnswer answer;
  VisibleStats& st = answer.stats;
  st.occluders = static_cast<long>(scene_.polygons.size() - target.size());
  st.behind_source = behind_;
  for (const int f : target) st.behind_source -= beyond_[static_cast<size_t>(f)] ? 0 : 1;
  std::vector<int> candidates;
  std::optional<VisibleRecorder> recorder;
  if (options_.certify) recorder.emplace();
  long crossed = 0;  // cuts nested deeper than a certificate may hold them: not certified
  for (const int face : target) {
    if (!beyond_[static_cast<size_t>(face)]) continue;  // no part of the face beyond the source: no line reaches it
    // The face, or the pieces an occluder crossing it cuts it into: lines
    // through the cut are a null set, so the pieces' answers are the face's
    // (proofs-notes/visible-certificates.md, "Cut target faces"). Searched
    // depth first, the first piece of a cut before the second, as the
    // certificate lists them.
    struct Piece {
      Polygon polygon;
      int depth;  // cuts above it
    };
    std::vector<Piece> pieces = {{beyond(face), 0}};
    while (!pieces.empty() && !(answer.visible && options_.early_exit)) {
      const Piece piece = std::move(pieces.back());
      pieces.pop_back();
      if (recorder) recorder->begin_piece();
      try {
        search_piece(target, face, piece.polygon, drop_back_faces, candidates, answer, recorder ? &*recorder : nullptr);
      } catch (const CrossingOccluder& c) {
        if (answer.visible) break;  // a witness already: nothing to redo
        // The occluder's plane u . x = offset, u a primitive integer normal
        // (the certificate's; the opposite of the polygon's own, so that its
        // first piece, u . x >= offset, is the one searched first as ever).
        const Polygon& o = beyond(c.polygon);
        const Normal3 nn = newell_normal(o);
        const Vec6<Int> un = primitive_integer_multiple(Vec6<Rat>{-nn.x, -nn.y, -nn.z, 0, 0, 0});
        const Vec3 u{Rat(un[0]), Rat(un[1]), Rat(un[2])}, m{Rat(-un[0]), Rat(-un[1]), Rat(-un[2])};
        const Rat offset = dot(u, o.vertices[0]);
        if (++st.target_pieces > kMaxVisibleCuts) throw std::invalid_argument("visible: too many occluders cross the target");
        auto first = clip_to_halfspace(piece.polygon, u, offset), second = clip_to_halfspace(piece.polygon, m, -offset);
        if (recorder) {
          recorder->discard_piece();  // its trees were for the whole piece
          recorder->cut(face, c.polygon, u, offset);
          // Past the checker's bounds, or a plane that does not cut the
          // piece in two (never, as the occluder crosses it): no certificate.
          if (piece.depth + 1 > kMaxVisibleCutDepth || !first || !second) ++crossed;
        }
        if (second) pieces.push_back({std::move(*second), piece.depth + 1});
        if (first) pieces.push_back({std::move(*first), piece.depth + 1});
      }
    }
    if (answer.visible && options_.early_exit) break;
  }
  if (recorder && !answer.visible) {
    answer.certificate = recorder->text();
    answer.uncertified = recorder->uncertified() + crossed;
  }
  if (answer.witness && options_.simple_witness)
    answer.witness = simpler(answer.witness_face, target, *answer.witness);
  return answer;
}

void VisibilityQuery::search_piece(const std::vector<int>& target, int face, const Polygon& piece,
                                   bool drop_back_faces, std::vector<int>& candidates, VisibleAnswer& answer,
                                   VisibleRecorder* recorder) const {
  VisibleStats& st = answer.stats;
  auto cull_start = Clock::now();
  const long back_faces_before = st.back_faces;
  Search s(source_, piece, face, options_, st, recorder);
  long kept = 0;
  auto consider = [&](int k) {
    if (k == face || !beyond_[static_cast<size_t>(k)]) return;  // the target's other faces occlude too
    if (drop_back_faces && back_face_[static_cast<size_t>(k)]) {
      ++st.back_faces;
      return;
    }
    ++kept;
    const auto& edges = beyond_[static_cast<size_t>(k)] == 2 ? clipped_edges(k) : geometry_->edges(k);
    // The piece lies in the face's plane: intervals mostly show an occluder is not.
    if (!in_face_plane(face, k)) s.add(k, beyond(k), edges);
    // In the face's plane: a tie for the lines through both. Another face
    // of the target shares the first hit, so it never blocks; any other
    // polygon blocks the lines through its interior (Occluder::tie).
    else if (std::find(target.begin(), target.end(), k) == target.end()) s.add(k, beyond(k), edges, true);
  };
  candidates.clear();
  if (options_.shaft_culling) {
    const Shaft shaft(source_, piece);
    // Subtrees of boxes beyond one of the hull's planes are culled whole;
    // misses() then decides each remaining polygon exactly.
    geometry_->boxes().overlapping(shaft.box(), candidates, [&](const Box& b) { return shaft.box_beyond(b); });
    std::sort(candidates.begin(), candidates.end());  // file order, as without culling
    for (const int k : candidates) {
      if (k == face || !beyond_[static_cast<size_t>(k)]) continue;
      if (beyond_[static_cast<size_t>(k)] == 2 && !overlap(clipped(k).box, shaft.box())) continue;
      if (shaft.misses(beyond(k), beyond_vertices(k))) continue;
      consider(k);
    }
  } else {
    for (int k = 0; k < static_cast<int>(scene_.polygons.size()); ++k) consider(k);
  }
  st.culled += beyond_count_ - 1 - kept - st.back_faces + back_faces_before;
  st.seconds_cull += since(cull_start);
  const auto search_start = Clock::now();
  for (const int sigma : {+1, -1})
    if (s.run(sigma, answer)) answer.visible = true;
  st.seconds_search += since(search_start);
}

void accumulate(VisibleStats& into, const VisibleStats& s) {
  into.occluders = std::max(into.occluders, s.occluders);
  into.behind_source += s.behind_source, into.culled += s.culled, into.back_faces += s.back_faces;
  into.back_face_retries += s.back_face_retries, into.target_pieces += s.target_pieces;
  into.occluders_in_play += s.occluders_in_play, into.cells += s.cells, into.splits += s.splits;
  into.blocked += s.blocked, into.empty += s.empty, into.free_cells += s.free_cells;
  into.emptiness_tests += s.emptiness_tests;
  into.seconds += s.seconds, into.seconds_cull += s.seconds_cull, into.seconds_search += s.seconds_search;
  into.seconds_setup += s.seconds_setup;
}

VisibleAnswer visible_from(const Scene& scene, const Source& source, const std::vector<int>& target,
                           const VisibleOptions& options) {
  return VisibilityQuery(scene, source, options).answer(target);
}

VisibleAnswer visible_from_window(const Scene& scene, const Window& window, const std::vector<int>& target,
                                  const VisibleOptions& options) {
  return visible_from(scene, source_of(window), target, options);
}

std::pair<Point3, Point3> simpler_witness(const Scene& scene, const Source& source, int face,
                                          const std::vector<int>& target, const std::pair<Point3, Point3>& witness) {
  return VisibilityQuery(scene, source).simpler(face, target, witness);
}

bool is_witness(const Scene& scene, const Source& source, const std::vector<int>& target, const Point3& p,
                const Point3& q) {
  return VisibilityQuery(scene, source).is_witness(target, p, q);
}

bool segment_meets_other(const Scene& scene, const Point3& p, const Point3& q, const std::vector<int>& except) {
  for (size_t k = 0; k < scene.polygons.size(); ++k) {
    if (in_target(except, static_cast<int>(k))) continue;
    if (segment_meets(scene.polygons[k], p, q)) return true;
  }
  return false;
}

}  // namespace psp
