#include "checker/visible_check.hpp"

#include "checker/guarded.hpp"
#include "checker/input.hpp"
#include "checker/lines.hpp"
#include "checker/rules.hpp"
#include "checker/segment_filter.hpp"
#include "checker/visible_geometry.hpp"
#include "checker/visible_leaves.hpp"
#include "exact/core/source.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <new>
#include <optional>
#include <stdexcept>

namespace psp::check {

namespace {

using visible::Rows;
using visible::Tokens;
using Clock = std::chrono::steady_clock;

// What both files state: the query and its answer.
struct Query {
  Source source;
  std::vector<int> target;
  bool visible = false;
};

Query read_query(Lines& in, const Scene& scene) {
  Query q;
  Tokens tok;
  in.expect(tok, "source", 2);
  // Each coordinate is bounded like every number of the file.
  size_t run = 0;
  for (const char ch : tok[1]) {
    run = ch == ',' || ch == ';' ? 0 : run + 1;
    if (run > visible::kMaxNumberChars)
      in.malformed("the source: a coordinate of more than " + std::to_string(visible::kMaxNumberChars) + " characters");
  }
  try {
    q.source = parse_source(tok[1]);  // core: corners, n_S (SPEC §8)
  } catch (const std::invalid_argument& e) {
    in.malformed(std::string("the source: ") + e.what());
  }
  if (!in.next(tok) || tok[0] != "target" || tok.size() < 2) in.malformed("expected 'target k f1 .. fk'");
  const long k = in.small(tok[1], 1, 100000000);
  if (tok.size() != 2 + static_cast<size_t>(k)) in.malformed("'target' lists a wrong number of faces");
  for (long i = 0; i < k; ++i)
    q.target.push_back(
        static_cast<int>(in.small(tok[2 + static_cast<size_t>(i)], 0, static_cast<long>(scene.polygons.size()) - 1)));
  in.expect(tok, "answer", 2);
  if (tok[1] != "VISIBLE" && tok[1] != "HIDDEN") in.malformed("the answer is VISIBLE or HIDDEN");
  q.visible = tok[1] == "VISIBLE";
  return q;
}

// The magic line, `MAGIC 1.x`: the minor version x (0 when it has no digits).
int version(Lines& in, const char* magic) {
  Tokens tok;
  in.expect(tok, magic, 2);
  if (tok[1].rfind("1.", 0) != 0) in.malformed("unsupported " + std::string(magic) + " version '" + tok[1] + "' (1.x)");
  int minor = 0;
  for (size_t i = 2; i < tok[1].size() && i < 6 && tok[1][i] >= '0' && tok[1][i] <= '9'; ++i)
    minor = minor * 10 + (tok[1][i] - '0');
  return minor;
}

void expect_end(Lines& in) {
  Tokens tok;
  if (!visible::next_fact(in, tok)) in.malformed("file ends; expected 'end'");
  if (tok[0] != "end" || tok.size() != 1) in.fail("expected 'end', found '" + tok[0] + "'");
  if (in.next(tok)) in.fail("unexpected '" + tok[0] + "' after 'end'");
}

bool in_list(const std::vector<int>& list, int k) { return std::find(list.begin(), list.end(), k) != list.end(); }

// The certificate's body, checked against the scene and the query.
class Body {
 public:
  Body(const Scene& scene, const Query& q, Lines& in, std::optional<Clock::time_point> deadline)
      : scene_(scene), q_(q), in_(in), deadline_(deadline) {}

  void hidden(Verdict& v) {
    for (const int f : q_.target) {
      const Polygon* face = beyond(f);
      if (!face) continue;  // no line from the source reaches it: no tree
      // F+, or the pieces cuts make of it, depth first: a cut's first piece
      // (n . x >= c), all of it, before its second.
      std::vector<Piece> pieces = {{*face, 0}};
      while (!pieces.empty()) {
        Piece piece = std::move(pieces.back());
        pieces.pop_back();
        Tokens tok;
        if (!visible::next_fact(in_, tok)) in_.malformed("file ends; expected 'tree " + std::to_string(f) + " +'");
        if (tok[0] == "cut") {
          cut(tok, f, piece, pieces);
          continue;
        }
        trees(tok, f, piece.polygon);
      }
    }
    expect_end(in_);
    finish(v);
  }

  void set_minor_version(int minor) { minor_ = minor; }
  long cuts() const { return cuts_; }

  void witness(Verdict& v) {
    Tokens tok;
    if (!visible::next_fact(in_, tok)) in_.malformed("file ends; expected 'witness'");
    if (tok[0] != "witness")
      in_.fail("expected 'witness f px py pz qx qy qz' for a VISIBLE answer, found '" + tok[0] + "'");
    if (tok.size() != 8) in_.malformed("'witness' needs a face and two 3-D points");
    const int f = static_cast<int>(in_.small(tok[1], 0, static_cast<long>(scene_.polygons.size()) - 1));
    if (!in_list(q_.target, f)) in_.fail("witness: face " + tok[1] + " is not a target face");
    const Point3 p{in_.rational(tok[2]), in_.rational(tok[3]), in_.rational(tok[4])};
    const Point3 q{in_.rational(tok[5]), in_.rational(tok[6]), in_.rational(tok[7])};
    if (!strictly_inside(q_.source, p)) in_.fail("witness: p is not strictly inside the source");
    if (!(height_above(q_.source, q) > 0)) in_.fail("witness: q is not beyond the source's plane");
    if (!strictly_inside_polygon(scene_.polygons[static_cast<size_t>(f)], q))
      in_.fail("witness: q is not strictly inside face " + tok[1]);
    // Most polygons of a mesh are far from the segment: an exact box and
    // plane test skips them before the full segment-polygon test.
    const SegmentFilter near(p, q);
    for (size_t k = 0; k < scene_.polygons.size(); ++k) {
      const Polygon& poly = scene_.polygons[k];
      if (!near.may_meet(poly)) continue;  // provably misses [p, q]
      if (in_list(q_.target, static_cast<int>(k))) continue;
      // In the source's plane: a line from the source meets it at p only,
      // never beyond the source (the source face itself, say).
      if (std::all_of(poly.vertices.begin(), poly.vertices.end(),
                      [&](const Point3& x) { return height_above(q_.source, x) == 0; }))
        continue;
      if (segment_meets_polygon(poly, p, q)) in_.fail("witness: the segment p -> q meets polygon " + std::to_string(k));
    }
    ++facts_["witness"];
    expect_end(in_);
    finish(v);
  }

 private:
  struct Piece {
    Polygon polygon;
    size_t depth;  // cuts above it
  };

  // The two trees of one piece (F+ itself when no cut): `tok` is the first
  // one's opening line.
  void trees(Tokens tok, int f, const Polygon& piece) {
    const std::vector<Vec6<Int>> header = source_header_normals(q_.source);
    for (const int sigma : {1, -1}) {
      const std::string name = std::to_string(f) + (sigma > 0 ? " +" : " -");
      if (sigma < 0 && !visible::next_fact(in_, tok)) in_.malformed("file ends; expected 'tree " + name + "'");
      if (tok[0] != "tree" || tok.size() != 3 || tok[1] != std::to_string(f) || tok[2] != (sigma > 0 ? "+" : "-"))
        in_.fail("expected 'tree " + name + "' (each target face beyond the source, + then -), found '" + tok[0] +
                 (tok.size() > 1 ? " " + tok[1] : std::string()) + "'");
      Rows root = header;
      for (const auto& h : visible::edge_hyperplanes(piece)) root.push_back(sigma > 0 ? h : rules::negated(h));
      tree(root, f, piece, name);
      ++facts_["tree"];
    }
  }

  // "cut f O n0 n1 n2 c": the piece is cut by polygon O's plane n . x = c
  // into its parts n . x >= c and n . x <= c, each with interior, made
  // here (part_above_plane); they go onto `pieces`, the first on top.
  static constexpr size_t kMaxCutDepth = 1000;
  static constexpr long kMaxCuts = 100000;
  void cut(const Tokens& tok, int f, const Piece& piece, std::vector<Piece>& pieces) {
    check_deadline();
    if (minor_ < 1) in_.fail("'cut' is a fact of format 1.1; the file is PSPVCERT 1." + std::to_string(minor_));
    if (tok.size() != 7) in_.malformed("'cut f O n0 n1 n2 c' needs 6 values");
    if (tok[1] != std::to_string(f))
      in_.fail("expected a piece of face " + std::to_string(f) + ", found 'cut " + tok[1] + "'");
    if (piece.depth >= kMaxCutDepth) in_.fail("cuts are nested deeper than " + std::to_string(kMaxCutDepth));
    if (++cuts_ > kMaxCuts) in_.fail("more than " + std::to_string(kMaxCuts) + " cuts");
    const long o = in_.small(tok[2], 0, static_cast<long>(scene_.polygons.size()) - 1);
    const std::string who = "cut by polygon " + tok[2];
    if (o == f) in_.fail(who + ": it is the face itself");
    const Rat n[3] = {Rat(in_.integer(tok[3])), Rat(in_.integer(tok[4])), Rat(in_.integer(tok[5]))};
    const Rat c = in_.rational(tok[6]);
    if (n[0] == 0 && n[1] == 0 && n[2] == 0) in_.fail(who + ": the plane's normal is zero");
    const Polygon& occluder = scene_.polygons[static_cast<size_t>(o)];
    for (size_t i = 0; i < occluder.vertices.size(); ++i) {
      const Point3& x = occluder.vertices[i];
      if (n[0] * x.x + n[1] * x.y + n[2] * x.z != c)
        in_.fail(who + ": the plane is not the polygon's (its vertex " + std::to_string(i) + " is off it)");
    }
    if (!beyond(static_cast<int>(o))) in_.fail(who + ": it has no part beyond the source's plane");
    // Clipping costs a step per vertex and side, charged like an empty
    // fact's enumeration (a piece has at most |F+| + depth vertices).
    refill();
    budget_.charge(2 * static_cast<std::int64_t>(piece.polygon.vertices.size()));
    const Rat m[3] = {-n[0], -n[1], -n[2]};
    auto first = part_above_plane(piece.polygon, n, c), second = part_above_plane(piece.polygon, m, -c);
    if (!first || !second)
      in_.fail(who + ": its plane does not cut the piece (no vertex strictly on its " +
               std::string(first ? "negative" : "positive") + " side)");
    pieces.push_back({std::move(*second), piece.depth + 1});
    pieces.push_back({std::move(*first), piece.depth + 1});
    ++facts_["cut"];
  }

  // P+ (core's clipping), nullptr when P has no point beyond the source.
  const Polygon* beyond(int k) {
    auto it = beyond_.find(k);
    if (it == beyond_.end())
      it = beyond_.emplace(k, beyond_source(q_.source, scene_.polygons[static_cast<size_t>(k)])).first;
    return it->second ? &*it->second : nullptr;
  }

  // One tree in pre-order (positive child first), read with an explicit
  // stack: `a` holds the root's rows, then the open splits' halfspaces.
  static constexpr size_t kMaxDepth = 100000;
  void tree(Rows a, int face_index, const Polygon& face_plus, const std::string& name) {
    const size_t base = a.size();
    visible::Blocking b;
    b.scene = &scene_;
    b.target = &q_.target;
    b.face = &face_plus;
    b.face_index = face_index;
    b.beyond = [this](int k) { return beyond(k); };
    b.minor = minor_;
    std::vector<char> open;  // per open split: 0 while its positive child is read, 1 the negative
    Tokens tok;
    for (;;) {
      check_deadline();
      if (!visible::next_fact(in_, tok)) in_.malformed("file ends inside the tree of face " + name);
      ++nodes_;
      if (tok[0] == "split") {
        if (tok.size() != 7) in_.malformed("'split' needs a 6-vector");
        const Vec6<Int> g = rules::six_ints(in_, tok, 1);
        // g = 0 would put the whole cell on the "null set" g . x = 0.
        if (std::all_of(g.begin(), g.end(), [](const Int& x) { return x == 0; }))
          in_.fail("split: the zero vector is no hyperplane");
        if (open.size() >= kMaxDepth) in_.fail("the tree is nested deeper than " + std::to_string(kMaxDepth));
        a.push_back(g);
        open.push_back(0);
        ++facts_["split"];
        continue;
      }
      leaf(tok, a, b);
      ++leaves_;
      while (!open.empty() && open.back() == 1) {
        open.pop_back();
        a.pop_back();
      }
      if (open.empty()) break;
      open.back() = 1;
      a.back() = rules::negated(a.back());  // now the g . x < 0 child
    }
    if (a.size() != base) throw std::logic_error("visible tree: rows not restored");
  }

  void leaf(const Tokens& tok, const Rows& a, const visible::Blocking& b) {
    if (tok[0] == "blocked") {
      visible::blocked(in_, tok, a, b);
      ++facts_["blocked"];
    } else if (tok[0] == "empty") {
      refill();
      long splits = 0, regions = 0;
      visible::empty(in_, tok, a, budget_, splits, regions);
      ++facts_["empty"];
      facts_["empty_split"] += splits;
      facts_["empty_region"] += regions;
    } else if (tok[0] == "infeasible") {
      visible::infeasible(in_, tok, a);
      ++facts_["infeasible"];
    } else {
      in_.fail("expected a node: 'split', 'blocked', 'empty' or 'infeasible', found '" + tok[0] + "'");
    }
  }

  void check_deadline() const {
    if (deadline_ && Clock::now() > *deadline_) throw TimeLimit{};
  }
  // 10^6 + 100 steps per certificate byte read: five times the tree
  // checker's rate, as a from-region cell has more facets (honest
  // certificates spent at most 10.4 steps per byte, mesh-crack grids 8..24;
  // docs/trust-base.md).
  static constexpr std::int64_t kBaseWork = 1000000, kWorkPerByte = 100;
  void refill() {
    const std::int64_t allowed = kBaseWork + kWorkPerByte * in_.bytes();
    budget_.left += allowed - granted_;
    granted_ = allowed;
  }

  void finish(Verdict& v) {
    v.nodes = nodes_;
    v.leaves = leaves_;
    v.facts = facts_;
    v.work = granted_ - budget_.left;
    v.certificate_bytes = in_.bytes();
  }

  const Scene& scene_;
  const Query& q_;
  Lines& in_;
  std::optional<Clock::time_point> deadline_;
  std::map<int, std::optional<Polygon>> beyond_;
  std::map<std::string, long> facts_;
  long nodes_ = 0, leaves_ = 0;
  int minor_ = 0;  // PSPVCERT 1.minor: cuts from 1.1
  long cuts_ = 0;
  WorkBudget budget_{0};
  std::int64_t granted_ = 0;
};

}  // namespace

Verdict check_visible(const Scene& scene, std::istream& query, const std::string& query_name, std::istream& certificate,
                      const std::string& certificate_name, double time_limit) {
  return check_visible(scene, query, query_name, certificate, certificate_name, time_limit, nullptr);
}

Verdict check_visible(const Scene& scene, std::istream& query, const std::string& query_name, std::istream& certificate,
                      const std::string& certificate_name, double time_limit, VisibleQuery* read_query_out) {
  const auto start = Clock::now();
  Verdict v;
  guarded(v, time_limit, certificate_name, [&] {
    Lines ql(query, query_name);
    (void)version(ql, "PSPQUERY");
    const Query q = read_query(ql, scene);
    expect_end(ql);
    if (read_query_out) *read_query_out = VisibleQuery{q.source, q.target, q.visible};
    Lines cl(certificate, certificate_name);
    const int minor = version(cl, "PSPVCERT");
    const Query c = read_query(cl, scene);
    if (!same_corners(c.source, q.source)) cl.fail("the certificate's source is not the query's");
    if (c.target != q.target) cl.fail("the certificate's target is not the query's");
    if (c.visible != q.visible)
      cl.fail(std::string("the certificate proves ") + (c.visible ? "VISIBLE" : "HIDDEN") + ", the query says " +
              (q.visible ? "VISIBLE" : "HIDDEN"));
    std::optional<Clock::time_point> deadline;
    if (time_limit > 0)
      deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(time_limit));
    Body body(scene, q, cl, deadline);
    body.set_minor_version(minor);
    v.answer = q.visible ? "VISIBLE" : "HIDDEN";
    if (q.visible) {
      body.witness(v);
      v.message =
          "VERIFIED: VISIBLE: the witness segment runs from the source's interior to a target face's, "
          "meeting no other polygon";
    } else {
      body.hidden(v);
      v.message = "VERIFIED: HIDDEN: " + std::to_string(v.facts["tree"]) + " trees of " + std::to_string(v.leaves) +
                  " leaves (" + std::to_string(v.facts["blocked"]) + " blocked, " + std::to_string(v.facts["empty"]) +
                  " empty, " + std::to_string(v.facts["infeasible"]) +
                  " infeasible) cover every line from the source to the target";
      if (body.cuts() > 0)
        v.message += " (" + std::to_string(body.cuts()) + " cuts by occluders' planes, " +
                     std::to_string(v.facts["tree"] / 2) + " pieces)";
    }
    v.verified = true;
  });
  if (!v.verified) v.answer.clear();
  v.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return v;
}

Verdict check_visible_dir(const std::string& dir, double time_limit) {
  auto unreadable = [](const std::string& what) {
    Verdict v;
    v.malformed = true;
    v.message = "REJECTED: " + what;
    return v;
  };
  const std::string base = dir.empty() || dir.back() == '/' ? dir : dir + "/";
  Input s, q, c;
  if (!s.open(base + kVisibleScene)) return unreadable(base + kVisibleScene + ": cannot open the scene");
  Scene scene;
  try {
    scene = s.scene();
  } catch (const std::exception& e) {
    return unreadable(e.what());
  }
  if (!q.open(base + kVisibleQuery)) return unreadable(base + kVisibleQuery + ": cannot open the query");
  if (!c.open(base + kVisibleCertificate))
    return unreadable(base + kVisibleCertificate + ": cannot open the certificate");
  return check_visible(scene, q.stream(), q.name(), c.stream(), c.name(), time_limit);
}

}  // namespace psp::check
