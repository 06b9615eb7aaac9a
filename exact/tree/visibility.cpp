#include "exact/tree/visibility.hpp"

#include "exact/tree/builder.hpp"
#include "exact/polyhedra/grassmann.hpp"
#include "exact/core/integer_points.hpp"
#include "exact/core/polygon_normal.hpp"
#include "exact/core/vec3.hpp"
#include "exact/tree/ray_engine.hpp"

#include <functional>
#include <map>

namespace psp {

namespace {

// Newell's normal: never zero for an accepted polygon, even when its first
// three vertices are collinear (exact/core/polygon_normal.hpp).
Vec3 normal_of(const Polygon& p) {
  const Normal3 n = newell_normal(p);
  return {n.x, n.y, n.z};
}

// The separating axis of p = v[0..np-1] and q = v[np..np+nq-1], signed so
// that p lies below q along it, or nothing. Homogeneous in the points, so
// it is the same direction at any positive scale (integer_points.hpp).
template <class T>
std::optional<IVec3<T>> separating_axis(const std::vector<IVec3<T>>& v, std::size_t np, std::size_t nq) {
  const IVec3<T>* p = v.data();
  const IVec3<T>* q = v.data() + np;
  // Candidate normals (separating axes): the two face normals, the cross
  // products of their edges, and the in-plane edge normals (coplanar case).
  const IVec3<T> normal_p = newell_normal(p, np), normal_q = newell_normal(q, nq);
  std::vector<IVec3<T>> axes = {normal_p, normal_q};
  auto edge = [](const IVec3<T>* a, std::size_t n, std::size_t i) { return a[(i + 1) % n] - a[i]; };
  for (std::size_t i = 0; i < np; ++i)
    for (std::size_t j = 0; j < nq; ++j) axes.push_back(cross(edge(p, np, i), edge(q, nq, j)));
  for (std::size_t i = 0; i < np; ++i) axes.push_back(cross(normal_p, edge(p, np, i)));
  for (std::size_t j = 0; j < nq; ++j) axes.push_back(cross(normal_q, edge(q, nq, j)));
  T pmin, pmax, qmin, qmax, d;
  for (const auto& n : axes) {
    if (is_zero(n)) continue;
    pmin = pmax = dot(n, p[0]);
    qmin = qmax = dot(n, q[0]);
    for (std::size_t i = 1; i < np; ++i) d = dot(n, p[i]), pmin = std::min(pmin, d), pmax = std::max(pmax, d);
    for (std::size_t j = 1; j < nq; ++j) d = dot(n, q[j]), qmin = std::min(qmin, d), qmax = std::max(qmax, d);
    // A below B along n with their relative interiors strictly apart: a
    // gap, or touching where at most one of them lies in the touching plane.
    auto apart = [](const T& amin, const T& amax, const T& bmin, const T& bmax) {
      return amax <= bmin && (amax < bmin || amin < amax || bmin < bmax);
    };
    if (apart(pmin, pmax, qmin, qmax)) return n;
    if (apart(qmin, qmax, pmin, pmax)) return -n;
  }
  return std::nullopt;
}

template <class T>
std::optional<SeparatingPlane> primitive_plane(const std::optional<IVec3<T>>& axis) {
  if (!axis) return std::nullopt;
  Vec6<Int> n = plane_normal(*axis);
  make_primitive(n);
  return SeparatingPlane{std::move(n)};
}

}  // namespace

std::optional<SeparatingPlane> separating_plane(const Polygon& p, const Polygon& q) {
  // In integers at one scale (no rational is made): __int128 when the
  // scaled coordinates are small, GMP otherwise.
  thread_local ScaledPoints scaled;
  scale_to_integers(scaled, p.vertices, q.vertices);
  const std::size_t np = p.vertices.size(), nq = q.vertices.size();
  if (scaled.fits && np <= kNarrowMaxVertices && nq <= kNarrowMaxVertices)
    return primitive_plane(separating_axis(scaled.narrow, np, nq));
  return primitive_plane(separating_axis(scaled.wide, np, nq));
}

bool coplanar(const Polygon& p, const Polygon& q) {
  const Vec3 n = normal_of(p);
  const Rat c = dot(n, p.vertices[0]);
  for (const auto& v : q.vertices)
    if (dot(n, v) != c) return false;
  return true;
}

std::optional<std::string> visibility_unsupported(const Scene& scene, const Source& source) {
  // A window's height is 2 area (v.z - z): the same test, in its own words.
  const bool window = window_of(source).has_value();
  for (size_t k = 0; k < scene.polygons.size(); ++k)
    for (const auto& v : scene.polygons[k].vertices)
      if (!(height_above(source, v) > 0))
        return "polygon " + std::to_string(k) +
               (window ? " reaches the window's plane or below it; the visibility trim needs every polygon "
                         "strictly above the window"
                       : " reaches the source's plane or lies behind it; the visibility trim needs every "
                         "polygon strictly beyond the source (along its normal n_S)");
  return std::nullopt;
}

std::optional<std::string> visibility_unsupported(const Scene& scene, const Window& w) {
  return visibility_unsupported(scene, source_of(w));
}

namespace {

class VisibilitySplitter {
 public:
  VisibilitySplitter(PspTree& out, const Scene& scene, bool emptiness, VisibilityStats& stats,
                     std::ostream* certificate, VisibilityFacts* facts)
      : t_(out), scene_(scene), emptiness_(emptiness), stats_(stats), out_(certificate), facts_(facts) {}

  // Index of the separator with P before Q on its positive side (made on demand).
  int separator(int p, int q) {
    const auto key = std::make_pair(std::min(p, q), std::max(p, q));
    auto it = index_.find(key);
    if (it == index_.end()) {
      const auto plane = separating_plane(scene_.polygons[static_cast<size_t>(key.first)],
                                          scene_.polygons[static_cast<size_t>(key.second)]);
      if (!plane)
        throw std::invalid_argument("polygons " + std::to_string(key.first) + " and " +
                                    std::to_string(key.second) +
                                    " have no separating plane (they intersect or overlap): the "
                                    "visibility trim needs them apart");
      t_.separators.push_back({key.first, key.second, plane->normal});
      it = index_.emplace(key, static_cast<int>(t_.lines.size() + t_.separators.size() - 1)).first;
    }
    return it->second;
  }

  // Splits leaf v (its cell `cell`) until each piece sees one polygon first.
  void resolve(std::int32_t v, const Cone<Int>& cell) {
    std::vector<Stab> stabs = t_.nodes[static_cast<size_t>(v)].stabs;
    if (stabs.size() < 2) {
      finish(v, stabs.empty() ? -1 : 0);
      return;
    }
    // Where each pair's separator puts the cell: first[i][j] = +1 when i is
    // hit before j on all of it, -1 after, 0 when the separator cuts it.
    const size_t k = stabs.size();
    std::vector<std::vector<int>> first(k, std::vector<int>(k, 0));
    std::pair<int, int> cut{-1, -1};
    for (size_t i = 0; i < k; ++i)
      for (size_t j = i + 1; j < k; ++j) {
        const int pi = stabs[i].polygon, pj = stabs[j].polygon;
        if (coplanar(scene_.polygons[static_cast<size_t>(pi)], scene_.polygons[static_cast<size_t>(pj)])) {
          // Overlapping in one plane (a duplicate): hit at the same point; the
          // lower index counts as first (proofs-notes/visibility-map.md).
          first[i][j] = pi < pj ? 1 : -1;
          first[j][i] = -first[i][j];
          continue;
        }
        const int id = separator(pi, pj);
        const Separator& s = t_.separators[static_cast<size_t>(id) - t_.lines.size()];
        const Side side = classify(cell, Hyperplane<Int>(s.normal));
        if (out_) facts_->separator_fact(*out_, cell, id, s.normal, side, key_);
        const int i_first = (s.first == stabs[i].polygon) ? 1 : -1;
        const int f = side == Side::Cut ? 0 : (side == Side::Positive ? i_first : -i_first);
        first[i][j] = f;
        first[j][i] = -f;
        if (f == 0 && cut.first < 0) cut = {static_cast<int>(i), id};
      }
    for (size_t i = 0; i < k; ++i) {
      bool everywhere = true;
      for (size_t j = 0; j < k && everywhere; ++j) everywhere = i == j || first[i][j] > 0;
      if (everywhere) {
        finish(v, static_cast<int>(i));
        return;
      }
    }
    if (cut.first >= 0) {
      split(v, cut.second, cell);
      return;
    }
    // Every pair in one order on the whole cell, yet no polygon first: the
    // order is cyclic, which no real line can realise (along a line the hits
    // are totally ordered), so the cell holds no real line
    // (proofs-notes/visibility-map.md).
    ++stats_.cyclic_pieces;
    finish(v, -1);
    t_.nodes[static_cast<size_t>(v)].emptiness = Emptiness::Empty;
  }

 public:
  // A new cell: the certifier's cached interior point is stale.
  void next_cell() { --key_; }

 private:
  void finish(std::int32_t v, int index) {
    Node& n = t_.nodes[static_cast<size_t>(v)];
    if (index < 0) {
      n.visible = -1;
      n.stabs.clear();
    } else {
      const Stab s = n.stabs[static_cast<size_t>(index)];
      n.visible = s.polygon;
      n.stabs = {s};
    }
  }

  void split(std::int32_t v, int id, const Cone<Int>& cell) {
    ++stats_.separator_splits;
    const std::vector<Stab> stabs = t_.nodes[static_cast<size_t>(v)].stabs;
    // Without the emptiness test a piece of an empty cell is empty, of a
    // non-empty one unknown.
    const Emptiness e =
        t_.nodes[static_cast<size_t>(v)].emptiness == Emptiness::Empty ? Emptiness::Empty : Emptiness::Unknown;
    const std::int32_t c0 = detail::add_children(t_, v, id);
    for (int i = 0; i < 2; ++i) {
      Node& c = t_.nodes[static_cast<size_t>(c0 + i)];
      c.stabs = stabs;
      c.emptiness = e;
    }
    t_.nodes[static_cast<size_t>(v)].stabs.clear();
    Cone<Int> pos, neg;
    const size_t mark = cell.store->mark();
    split_cone(cell, Hyperplane<Int>(t_.separators[static_cast<size_t>(id) - t_.lines.size()].normal), pos, neg);
    int nonempty = 0;
    for (int i = 0; i < 2; ++i) {
      const Cone<Int>& half = i == 0 ? pos : neg;
      next_cell();
      if (emptiness_) {
        const auto r = decide_emptiness(half);
        if (out_) facts_->piece_fact(*out_, half, r, key_);
        t_.nodes[static_cast<size_t>(c0 + i)].emptiness = r.verdict;
        nonempty += r.verdict == Emptiness::NonEmpty;
        if (r.verdict == Emptiness::Empty) {
          ++stats_.empty_pieces;
          finish(c0 + i, -1);
          continue;
        }
      }
      resolve(c0 + i, half);
    }
    stats_.real_splits += nonempty == 2;
    cell.store->rollback(mark);
  }

  PspTree& t_;
  const Scene& scene_;
  bool emptiness_;
  VisibilityStats& stats_;
  std::ostream* out_;
  VisibilityFacts* facts_;
  long key_ = -2;  // the certifier's interior cache key of the current cell (node ids are >= 0)
  std::map<std::pair<int, int>, int> index_;
};

// Removes empty leaves G-style and merges siblings with the same visible
// polygon (in the same direction), bottom up; renumbers in pre-order.
PspTree merge_visible(const PspTree& t, bool remove_empty, VisibilityStats& stats) {
  PspTree out = t;
  out.nodes.clear();
  const std::int32_t kGone = -2;
  std::function<std::int32_t(std::int32_t, std::int32_t, std::int32_t)> walk =
      [&](std::int32_t v, std::int32_t parent, std::int32_t depth) -> std::int32_t {
    const Node& n = t.nodes[static_cast<size_t>(v)];
    if (n.is_leaf()) {
      if (remove_empty && n.emptiness == Emptiness::Empty) return kGone;
      Node copy = n;
      copy.parent = parent;
      copy.depth = depth;
      out.nodes.push_back(copy);
      return static_cast<std::int32_t>(out.nodes.size()) - 1;
    }
    const auto id = static_cast<std::int32_t>(out.nodes.size());
    out.nodes.push_back(n);
    out.nodes.back().parent = parent;
    out.nodes.back().depth = depth;
    const std::int32_t a = walk(n.child[0], id, depth + 1);
    const std::int32_t b = walk(n.child[1], id, depth + 1);
    if (a == kGone && b == kGone) {
      out.nodes.resize(static_cast<size_t>(id));
      return kGone;
    }
    if (a == kGone || b == kGone) {
      // Replaced by the surviving child: re-walk it one level up.
      out.nodes.resize(static_cast<size_t>(id));
      return walk(a == kGone ? n.child[1] : n.child[0], parent, depth);
    }
    Node& self = out.nodes[static_cast<size_t>(id)];
    self.child[0] = a;
    self.child[1] = b;
    const Node& x = out.nodes[static_cast<size_t>(a)];
    const Node& y = out.nodes[static_cast<size_t>(b)];
    if (x.is_leaf() && y.is_leaf() && x.visible == y.visible && x.stabs == y.stabs) {
      Node leaf = self;
      leaf.split = -1;
      leaf.child[0] = leaf.child[1] = -1;
      leaf.visible = x.visible;
      leaf.stabs = x.stabs;
      leaf.emptiness = x.emptiness == Emptiness::NonEmpty || y.emptiness == Emptiness::NonEmpty
                           ? Emptiness::NonEmpty
                           : x.emptiness == Emptiness::Empty && y.emptiness == Emptiness::Empty
                                 ? Emptiness::Empty
                                 : Emptiness::Unknown;
      out.nodes.resize(static_cast<size_t>(id));
      out.nodes.push_back(leaf);
      ++stats.merges;
    }
    return id;
  };
  if (walk(0, -1, 0) == kGone) {  // nothing but empty leaves: one empty leaf
    Node leaf;
    leaf.emptiness = Emptiness::Empty;
    out.nodes.push_back(leaf);
  }
  out.thread_leaves();
  return out;
}

}  // namespace

PspTree trim_visibility(const PspTree& tree, const Scene& scene, bool with_emptiness,
                        VisibilityStats* stats, std::ostream* certificate, VisibilityFacts* facts) {
  if (auto why = visibility_unsupported(scene, tree.source)) throw std::invalid_argument(*why);
  if (certificate && !facts) throw std::invalid_argument("trim_visibility: a certificate needs its VisibilityFacts writer");
  VisibilityStats local;
  VisibilityStats& st = stats ? *stats : local;
  PspTree t = tree;
  VisibilitySplitter splitter(t, scene, with_emptiness, st, certificate, facts);
  if (certificate) *certificate << "visibility " << (with_emptiness ? "CGV" : "V") << '\n';
  // The leaves in pre-order (the order the certificate names them in).
  std::vector<std::int32_t> leaves, todo{0};
  while (!todo.empty()) {
    const std::int32_t v = todo.back();
    todo.pop_back();
    const Node& n = t.nodes[static_cast<size_t>(v)];
    if (n.is_leaf()) leaves.push_back(v);
    else todo.insert(todo.end(), {n.child[1], n.child[0]});
  }
  for (size_t k = 0; k < leaves.size(); ++k) {
    const std::int32_t v = leaves[k];
    if (t.nodes[static_cast<size_t>(v)].stabs.size() >= 2) {
      ++st.leaves_split;
      if (certificate) *certificate << "vleaf " << k << '\n';
      splitter.next_cell();
      splitter.resolve(v, node_cone(t, v));
    } else {
      Node& n = t.nodes[static_cast<size_t>(v)];
      n.visible = n.stabs.empty() ? -1 : n.stabs[0].polygon;
    }
  }
  PspTree out = merge_visible(t, with_emptiness, st);
  out.visibility = true;
  return out;
}

}  // namespace psp
