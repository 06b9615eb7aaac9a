#include "checker/checker.hpp"
#include "checker/fact_pool.hpp"
#include "checker/guarded.hpp"
#include "checker/header.hpp"

#include "checker/lines.hpp"
#include "checker/linalg.hpp"
#include "checker/rules.hpp"
#include "checker/separation.hpp"
#include "checker/structure.hpp"
#include "exact/core/trims.hpp"
#include "exact/core/window.hpp"

#include <algorithm>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

namespace psp::check {

namespace {

enum class Status { Unknown, Empty, NonEmpty };

struct Label {
  std::vector<std::pair<int, int>> stabs;  // (polygon, direction)
  bool operator==(const Label& o) const { return stabs == o.stabs; }
};

TreeFile read_tree(Lines& in) {
  TreeFile t;
  std::vector<std::string> tok;
  in.expect(tok, "PSPTREE", 2);
  if (tok[1].rfind("1.", 0) != 0) in.fail("unsupported tree format version '" + tok[1] + "' (1.x)");
  const Header header = read_header(in);
  t.source = header.source;
  t.window = header.window;
  in.expect(tok, "lines", 2);
  t.lines = in.small(tok[1], 0, 100000000);
  in.expect(tok, "trim", 2);
  t.trim = tok[1];
  // Only the names of kTrims as files spell them (not the --trim spellings).
  const auto known = find_trim(t.trim);
  if (!known || t.trim != trim_info(*known).name) {
    std::string names;
    for (const auto& i : kTrims) names += (names.empty() ? "" : ", ") + std::string(i.name);
    in.fail("unknown trim '" + t.trim + "' (" + names + ")");
  }
  if (t.visibility()) {
    in.expect(tok, "separators", 2);
    const long k = in.small(tok[1], 0, 100000000);
    for (long i = 0; i < k; ++i) {
      in.expect(tok, "s", 7);
      if (in.small(tok[1], 0, 1000000000) != t.lines + i)
        in.fail("separator ids run from " + std::to_string(t.lines) + " in order; expected " +
                std::to_string(t.lines + i));
      TreeFile::Separator sep;
      sep.first = in.small(tok[2], 0, 100000000);
      sep.second = in.small(tok[3], 0, 100000000);
      if (sep.first == sep.second) in.fail("a separator between a polygon and itself");
      for (int c = 0; c < 3; ++c) sep.n[c] = Rat(in.integer(tok[static_cast<size_t>(4 + c)]));
      t.separators.push_back(sep);
    }
  }
  const long splits = t.lines + static_cast<long>(t.separators.size());
  in.expect(tok, "nodes", 2);
  const long n = in.small(tok[1], 1, 100000000);
  // Node lines are collected by id and laid out once all are read, so that
  // memory follows the file's length, not the count it claims.
  std::map<long, TreeFile::Node> read;
  for (long k = 0; k < n; ++k) {
    if (!in.next(tok)) in.fail("file ends after " + std::to_string(k) + " of " + std::to_string(n) + " nodes");
    if (tok[0] == "i") {
      if (tok.size() != 5) in.fail("'i id split pos neg' has 4 values");
      const long id = in.small(tok[1], 0, n - 1);
      auto& x = read[id];
      if (x.seen) in.fail("node " + tok[1] + " given twice");
      x.seen = true;
      x.split = in.small(tok[2], 0, splits - 1);
      x.pos = in.small(tok[3], 1, n - 1);
      x.neg = in.small(tok[4], 1, n - 1);
    } else if (tok[0] == "l") {
      if (tok.size() < 4) in.fail("'l id emptiness count stabs...' is too short");
      const long id = in.small(tok[1], 0, n - 1);
      auto& x = read[id];
      if (x.seen) in.fail("node " + tok[1] + " given twice");
      x.seen = true;
      if (tok[2] != "e" && tok[2] != "n" && tok[2] != "u") in.fail("emptiness must be e, n or u");
      x.emptiness = tok[2][0];
      const long count = in.small(tok[3], 0, 100000000);
      if (static_cast<long>(tok.size()) != 4 + count) in.fail("the leaf lists a wrong number of stabs");
      for (long s = 0; s < count; ++s) {
        const std::string& st = tok[static_cast<size_t>(4 + s)];
        const auto colon = st.find(':');
        if (colon == std::string::npos || colon + 2 != st.size() || (st.back() != '+' && st.back() != '-'))
          in.fail("a stab is written polygon:+ or polygon:-, found '" + st + "'");
        x.stabs.emplace_back(static_cast<int>(in.small(st.substr(0, colon), 0, 100000000)),
                             st.back() == '+' ? 1 : -1);
      }
    } else {
      in.fail("expected a node line 'i ...' or 'l ...', found '" + tok[0] + "'");
    }
  }
  t.nodes.reserve(read.size());
  for (auto& [id, node] : read) t.nodes.push_back(std::move(node));  // ids 0..n-1, all present
  in.expect(tok, "records", 2);
  const long r = in.small(tok[1], 0, 1000000000);
  t.has_records = r > 0;
  // Recorded sides describe the cells of the untrimmed tree; a trimmed
  // tree's leaves are unions of them, so records there would be claims
  // nobody checks.
  if (r > 0 && t.trim != "none") in.fail("records are given for untrimmed trees only (trim none)");
  for (long k = 0; k < r; ++k) {
    in.expect(tok, "r", 4);
    const long node = in.small(tok[1], 0, n - 1), line = in.small(tok[2], 0, t.lines - 1);
    if (tok[3] != "+" && tok[3] != "-") in.fail("a recorded side is + or -");
    if (!t.records[node].emplace(line, tok[3] == "+" ? 1 : -1).second)
      in.fail("line " + tok[2] + " is recorded twice at node " + tok[1]);
  }
  in.expect(tok, "end", 1);
  return t;
}

// ------------------------------------------------------------ the model ---

using rules::negated;

// The tree the checker derives itself.
struct Derived {
  struct N {
    long split = -1, child[2] = {-1, -1}, parent = -1;
    int depth = 0;
    std::map<long, int> records;
    Label label;
    Status status = Status::Unknown;
    std::vector<int> facets;  // constraint indices whose halfspaces define the cell
    bool complete = false;    // its subtree is fully derived
  };
  std::vector<N> nodes;
};

class Checker {
 public:
  void set_deadline(std::chrono::steady_clock::time_point d) { deadline_ = d; }
  Checker(const Scene& scene, const TreeFile& tree, Lines* cert, int threads)
      : scene_(scene), tree_(tree), cert_(cert), pool_(threads) {
    for (const auto& e : edge_lines(scene)) {
      lines_.push_back(e.plucker);
      normals_.push_back({e.plucker[3], e.plucker[4], e.plucker[5], e.plucker[0], e.plucker[1], e.plucker[2]});
      polygon_of_.push_back(e.polygon);
    }
    polygons_ = static_cast<int>(scene.polygons.size());
    header_ = source_header_normals(tree.source);  // k >= 3 normals, the corners' edge lines
    if (static_cast<long>(lines_.size()) != tree.lines)
      throw Reject{"the tree has " + std::to_string(tree.lines) + " lines, the scene " +
                   std::to_string(lines_.size())};
  }

  // A structural rejection (or Spent) comes after every fact queued before
  // it in the serial order: their first failure, if any, is the verdict.
  void run(Verdict& v) {
    v.threads = pool_.threads();
    try {
      read(v);
    } catch (const Reject&) {
      pool_.settle();
      throw;
    } catch (const WorkBudget::Spent&) {
      pool_.settle();
      throw;
    }
  }

 private:
  void read(Verdict& v) {
    std::vector<std::string> tok;
    cert_->expect(tok, "PSPCERT", 2);
    if (tok[1].rfind("1.", 0) != 0) cert_->fail("unsupported certificate version '" + tok[1] + "' (1.x)");
    const Header mine{tree_.source, tree_.window}, theirs = read_header(*cert_);
    if (!same_header(theirs, mine))
      cert_->fail(mine.window && theirs.window ? std::string("the certificate's window is not the tree's")
                                               : "the certificate's header (" + describe(theirs) +
                                                     ") is not the tree's (" + describe(mine) + ")");
    cert_->expect(tok, "lines", 2);
    if (cert_->small(tok[1], 0, 100000000) != static_cast<long>(lines_.size()))
      cert_->fail("the certificate's line count is not the scene's");
    sign_.assign(lines_.size(), 0);
    d_.nodes.emplace_back();
    for (size_t t = 0; t < header_.size(); ++t) d_.nodes[0].facets.push_back(static_cast<int>(t));
    std::vector<long> all(lines_.size());
    for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<long>(i);
    derive(0, all);
    // Emptiness facts may follow the last node, then a visibility section.
    bool visibility = false;
    for (;;) {
      if (unread_) {
        tok = std::move(*unread_);
        unread_.reset();
      } else if (!cert_->next(tok)) {
        cert_->fail("certificate ends without 'end'");
      }
      if (tok[0] == "end") break;
      if (tok[0] == "visibility") {
        if (tok.size() != 2 || tok[1] != tree_.trim)
          cert_->fail("'visibility " + (tok.size() > 1 ? tok[1] : std::string()) + "' for a tree with trim " +
                      tree_.trim);
        visibility = true;
        break;
      }
      if (!queue_emptiness(tok)) cert_->fail("unexpected '" + tok[0] + "' after the last node");
    }
    if (!visibility) {
      if (tok.size() != 1) cert_->fail("'end' takes no values");
      if (cert_->next(tok)) cert_->fail("unexpected '" + tok[0] + "' after 'end'");
    }
    if (tree_.visibility() && !visibility)
      cert_->fail("the tree is " + tree_.trim + " but the certificate has no visibility section");
    // Emptiness facts about nodes that never completed (or never existed).
    for (auto& [node, facts] : emptiness_)
      for (const auto& [line, fact] : facts) {
        cert_->replaying(line);
        emptiness_fact(fact);
      }
    emptiness_.clear();
    cert_->replaying(0);
    // The visibility section's pieces are made as its facts are read: its
    // few checks run serially, after everything queued.
    pool_.go_serial();
    if (visibility) {
      derive_visibility();
      cert_->expect(tok, "end", 1);
      if (cert_->next(tok)) cert_->fail("unexpected '" + tok[0] + "' after 'end'");
    }
    compare(v);
    if (one_signed_) {
      facts_["empty_split"] += pool_.tally().splits;
      facts_["empty_region"] += pool_.tally().regions;
    }
    v.facts = facts_;
    v.certificate_bytes = cert_->bytes();
    v.work = pool_.spent();
  }

  // ------------------------------------------------- the visibility map ---
  // The base tree (untrimmed for V, G-trimmed for CGV), its leaves that stab
  // two or more polygons split by separators until one polygon is first on
  // each piece, as the certificate's facts prove (proofs-notes/visibility-map.md).
  void derive_visibility() {
    if (auto why = visibility_precondition(scene_, tree_.source)) throw Reject{"visibility: " + *why};
    cgv_ = tree_.trim == "CGV";
    Shape base = shape_of(0);
    if (cgv_) {
      require_emptiness();
      base = trim_g(base);
    }
    std::vector<Vec6<Int>> a = header_;
    long leaf = 0;
    Shape expanded = expand(base, a, leaf);
    visibility_ = cgv_ ? trim_g(expanded) : expanded;
  }

  struct Shape;
  Shape expand(const Shape& s, std::vector<Vec6<Int>>& a, long& leaf) {
    if (s.kids.empty()) {
      const long k = leaf++;
      if (s.label.stabs.size() < 2) return s;
      std::vector<std::string> tok;
      if (!cert_->next(tok)) cert_->fail("certificate ends inside the visibility section");
      if (tok[0] != "vleaf" || tok.size() != 2 || cert_->small(tok[1], 0, 1000000000) != k)
        cert_->fail("expected 'vleaf " + std::to_string(k) + "' (the next leaf that stabs two polygons)");
      Shape r = resolve(a, s.label, s.status, "leaf " + std::to_string(k));
      return r;
    }
    Shape out = s;
    const Vec6<Int>& h = normals_[static_cast<size_t>(s.split)];
    a.push_back(h);
    out.kids[0] = expand(s.kids[0], a, leaf);
    a.back() = negated(h);
    out.kids[1] = expand(s.kids[1], a, leaf);
    a.pop_back();
    return out;
  }

  Vec6<Int> separator_normal(long id) const {
    const auto& sep = tree_.separators[static_cast<size_t>(id - tree_.lines)];
    const Vec6<Rat> r{sep.n[0], sep.n[1], sep.n[2], 0, 0, 0};
    Vec6<Int> n;
    for (int k = 0; k < 6; ++k) n[k] = r[k].get_num();
    return n;
  }

  // The separator a fact names, checked to separate polygons p and q.
  long separator_of(const std::vector<std::string>& tok, int p, int q, const std::string& at) {
    if (tok.size() < 2 || (tok[0] != "cut" && tok[0] != "side"))
      cert_->fail(at + ": expected a separator fact 'cut' or 'side' (the polygons are not in one plane), found '" +
                  tok[0] + "'");
    const long id = cert_->small(tok[1], tree_.lines,
                                 tree_.lines + static_cast<long>(tree_.separators.size()) - 1);
    const auto& sep = tree_.separators[static_cast<size_t>(id - tree_.lines)];
    if (std::min(sep.first, sep.second) != std::min(p, q) || std::max(sep.first, sep.second) != std::max(p, q))
      cert_->fail(at + ": separator " + tok[1] + " is not between polygons " + std::to_string(p) + " and " +
                  std::to_string(q));
    check_separator(id);
    return id;
  }

  // Rule 9: the separator's plane has `first` below and `second` above
  // with their relative interiors strictly apart (once per separator).
  void check_separator(long id) {
    if (!sep_checked_.insert(id).second) return;
    const auto& sep = tree_.separators[static_cast<size_t>(id - tree_.lines)];
    const int n = static_cast<int>(scene_.polygons.size());
    const std::string name = std::to_string(id);
    if (sep.first >= n || sep.second >= n) throw Reject{"separator " + name + ": no such polygon"};
    if (auto why = separation_defect(scene_.polygons[static_cast<size_t>(sep.first)],
                                     scene_.polygons[static_cast<size_t>(sep.second)], sep.n))
      throw Reject{"separator " + name + " does not separate polygons " + std::to_string(sep.first) + " and " +
                   std::to_string(sep.second) + ": " + *why};
    ++facts_["separator"];
  }

  // A piece with constraints a whose lines all stab `label`'s polygons.
  Shape resolve(std::vector<Vec6<Int>>& a, const Label& label, Status status, const std::string& where) {
    const auto& st = label.stabs;
    const size_t k = st.size();
    std::vector<std::vector<int>> first(k, std::vector<int>(k, 0));
    long cut = -1;
    for (size_t i = 0; i < k; ++i)
      for (size_t j = i + 1; j < k; ++j) {
        const int p = st[i].first, q = st[j].first;
        int f;
        if (in_one_plane(scene_.polygons[static_cast<size_t>(p)], scene_.polygons[static_cast<size_t>(q)])) {
          f = p < q ? 1 : -1;  // hit at one point: the lower index counts as first
        } else {
          std::vector<std::string> tok;
          if (!cert_->next(tok)) cert_->fail("certificate ends inside the visibility section");
          const std::string at = where + ", polygons " + std::to_string(p) + " and " + std::to_string(q);
          const long id = separator_of(tok, p, q, at);
          const Vec6<Int> h = separator_normal(id);
          if (tok[0] == "cut") {
            if (tok.size() != 14) cert_->fail("'cut' needs a separator and two 6-vectors");
            rules::cut(*cert_, tok, 2, a, h, at);  // Rule 1, over the piece
            ++facts_["separator_cut"];
            f = 0;
            if (cut < 0) cut = id;
          } else if (tok[0] == "side") {
            if (tok.size() < 3 || (tok[2] != "+" && tok[2] != "-")) cert_->fail("'side' needs a separator and + or -");
            const int sign = tok[2] == "+" ? 1 : -1;
            combination(tok, 3, sign > 0 ? h : negated(h), a, nullptr, at + ": side");
            ++facts_["separator_side"];
            const auto& sep = tree_.separators[static_cast<size_t>(id - tree_.lines)];
            const int p_first = sep.first == p ? 1 : -1;
            f = sign > 0 ? p_first : -p_first;
          } else {
            cert_->fail(at + ": expected 'cut' or 'side', found '" + tok[0] + "'");
          }
        }
        first[i][j] = f;
        first[j][i] = -f;
      }
    for (size_t i = 0; i < k; ++i) {
      bool everywhere = true;
      for (size_t j = 0; j < k && everywhere; ++j) everywhere = i == j || first[i][j] > 0;
      if (everywhere) {
        Shape leaf;
        leaf.label.stabs = {st[i]};
        leaf.status = status;
        return leaf;
      }
    }
    if (cut < 0) {
      // One order per pair on the whole piece but none first: cyclic, which
      // no real line realises, so the piece holds none.
      if (status == Status::NonEmpty)
        throw Reject{where + ": a piece with a certified real line orders its polygons cyclically"};
      Shape leaf;
      leaf.status = Status::Empty;
      ++facts_["cyclic_piece"];
      return leaf;
    }
    Shape out;
    out.split = cut;
    const Vec6<Int> h = separator_normal(cut);
    for (int side = 0; side < 2; ++side) {
      a.push_back(side == 0 ? h : negated(h));
      Status s = status == Status::Empty ? Status::Empty : Status::Unknown;
      const std::string at = where + (side == 0 ? "+" : "-");
      bool empty = false;
      if (cgv_) {
        std::vector<std::string> tok;
        if (!cert_->next(tok)) cert_->fail("certificate ends inside the visibility section");
        if (tok[0] == "piece-nonempty") {
          if (tok.size() != 7) cert_->fail("'piece-nonempty' needs two 3-D points");
          rules::real_line_inside(*cert_, tok, 1, a, "piece-nonempty at " + at);  // Rule 5
          s = Status::NonEmpty;
          ++facts_["piece_nonempty"];
        } else if (tok[0] == "piece-empty") {
          piece_empty(tok, a, at);
          empty = true;
        } else {
          cert_->fail(at + ": expected 'piece-nonempty' or 'piece-empty', found '" + tok[0] + "'");
        }
      }
      if (empty) {
        Shape leaf;
        leaf.status = Status::Empty;
        out.kids.push_back(leaf);
      } else {
        out.kids.push_back(resolve(a, label, s, at));
      }
      a.pop_back();
    }
    return out;
  }

  // "piece-empty k tag... tau [zero x] tree": tau Q >= 0 on the region of the
  // listed constraints, which holds the piece.
  void piece_empty(const std::vector<std::string>& tok, const std::vector<Vec6<Int>>& a, const std::string& at) {
    if (tok.size() < 3) cert_->fail("'piece-empty' needs its facets, a sign and a split tree");
    const long k = cert_->small(tok[1], 1, static_cast<long>(a.size()));
    if (tok.size() < 2 + static_cast<size_t>(k) + 2) cert_->fail("piece-empty: cut short");
    std::vector<Vec6<Int>> region;
    std::set<long> tags;
    for (long i = 0; i < k; ++i) {
      const long t = cert_->small(tok[2 + static_cast<size_t>(i)], 0, static_cast<long>(a.size()) - 1);
      if (!tags.insert(t).second) cert_->fail("piece-empty: constraint " + std::to_string(t) + " given twice");
      region.push_back(a[static_cast<size_t>(t)]);
    }
    size_t at_tok = 2 + static_cast<size_t>(k);
    if (tok[at_tok] != "+" && tok[at_tok] != "-") cert_->fail("piece-empty: the sign is + or -");
    const int tau = tok[at_tok] == "+" ? 1 : -1;
    ++at_tok;
    one_signed(tok, at_tok, std::make_shared<const Rows>(a), std::move(region), tau, "piece-empty at " + at,
               "piece-empty");
    ++facts_["piece_empty"];
  }

  void require_emptiness() const {
    for (size_t i = 0; i < d_.nodes.size(); ++i)
      if (d_.nodes[i].split < 0 && d_.nodes[i].status == Status::Unknown)
        throw Reject{"leaf " + std::to_string(i) + " has no emptiness certificate (needed by " + tree_.trim + ")"};
  }

  // --- constraints of a derived node: header, then its path ---
  std::vector<Vec6<Int>> constraints(long v) const {
    std::vector<Vec6<Int>> path;
    for (long u = v; d_.nodes[static_cast<size_t>(u)].parent >= 0;) {
      const long p = d_.nodes[static_cast<size_t>(u)].parent;
      const auto& pn = d_.nodes[static_cast<size_t>(p)];
      const Vec6<Int>& h = normals_[static_cast<size_t>(pn.split)];
      path.push_back(pn.child[0] == u ? h : negated(h));
      u = p;
    }
    std::vector<Vec6<Int>> out = header_;
    out.insert(out.end(), path.rbegin(), path.rend());
    return out;
  }

  void combination(const std::vector<std::string>& tok, size_t at, const Vec6<Int>& target,
                   const std::vector<Vec6<Int>>& a, const std::set<int>* allowed, const std::string& what) {
    rules::combination(*cert_, tok, at, target, a, allowed, what);  // Rules 2 and 3
  }

  // --- the arithmetic of a fact, checked by the pool (fact_pool.hpp) ---
  // Each check holds copies of its tokens and values and the site of its
  // line; rows are shared, never changed once made.
  using Rows = std::vector<Vec6<Int>>;
  using RowsPtr = std::shared_ptr<const Rows>;
  static size_t bytes_of(const std::vector<std::string>& tok) {
    size_t n = 0;
    for (const auto& t : tok) n += t.size() + sizeof(std::string);
    return n;
  }
  std::int64_t budget_now() const { return kBaseWork + kWorkPerByte * cert_->bytes(); }
  void defer(FactPool::Check check, const std::vector<std::string>& tok) {
    pool_.add(std::move(check), budget_now(), bytes_of(tok));
  }
  void defer_combination(const std::vector<std::string>& tok, size_t at, const Vec6<Int>& target, RowsPtr a,
                         std::shared_ptr<const std::set<int>> allowed, std::string what) {
    defer([site = cert_->here(), tok, at, target, a = std::move(a), allowed = std::move(allowed),
           what = std::move(what)](WorkBudget&, FactPool::Tally&) {
      rules::combination(site, tok, at, target, *a, allowed.get(), what);  // Rules 2 and 3
    }, tok);
  }
  void defer_cut(const std::vector<std::string>& tok, RowsPtr a, const Vec6<Int>& h, std::string at) {
    defer([site = cert_->here(), tok, a = std::move(a), h, at = std::move(at)](WorkBudget&, FactPool::Tally&) {
      rules::cut(site, tok, 2, *a, h, at);  // Rule 1
    }, tok);
  }
  void defer_real_line(const std::vector<std::string>& tok, size_t at, RowsPtr a, std::string what) {
    defer([site = cert_->here(), tok, at, a = std::move(a), what = std::move(what)](WorkBudget&, FactPool::Tally&) {
      rules::real_line_inside(site, tok, at, *a, what);  // Rule 5
    }, tok);
  }

  std::optional<std::chrono::steady_clock::time_point> deadline_;
  void check_deadline() const {
    if (deadline_ && std::chrono::steady_clock::now() > *deadline_) throw TimeLimit{};
  }

  // Reads the next structural fact, handling emptiness facts on the way.
  void next_fact(std::vector<std::string>& tok) {
    check_deadline();
    if (unread_) {
      tok = std::move(*unread_);
      unread_.reset();
      return;
    }
    for (;;) {
      if (!cert_->next(tok)) cert_->fail("certificate ends in the middle of the tree");
      if (!queue_emptiness(tok)) return;
    }
  }
  // Emptiness facts wait until their node's subtree is derived (the cells
  // below must exist), then are checked at once: memory holds only facts
  // whose node is still open, at most kMaxPending of them.
  static constexpr long kMaxPending = 1000000;
  bool queue_emptiness(const std::vector<std::string>& tok) {
    if (tok[0] != "nonempty" && tok[0] != "empty") return false;
    if (tok.size() < 2) cert_->fail("'" + tok[0] + "' needs a node");
    const long v = cert_->small(tok[1], 0, 1000000000);
    if (v < static_cast<long>(d_.nodes.size()) && d_.nodes[static_cast<size_t>(v)].complete) {
      emptiness_fact(tok);
      return true;
    }
    if (++pending_ > kMaxPending)
      cert_->fail("more than " + std::to_string(kMaxPending) + " emptiness facts wait for their node");
    emptiness_[v].emplace_back(cert_->number(), tok);
    return true;
  }
  void node_completed(long v) {
    auto it = emptiness_.find(v);
    if (it == emptiness_.end()) return;
    auto facts = std::move(it->second);
    emptiness_.erase(it);
    pending_ -= static_cast<long>(facts.size());
    for (const auto& [line, fact] : facts) {
      cert_->replaying(line);
      emptiness_fact(fact);
    }
    cert_->replaying(0);
  }
  std::map<long, std::vector<std::pair<long, std::vector<std::string>>>> emptiness_;
  long pending_ = 0;
  void unread(std::vector<std::string> tok) { unread_ = std::move(tok); }
  std::optional<std::vector<std::string>> unread_;

  void derive(long v, const std::vector<long>& tested) {
    std::vector<std::string> tok;
    next_fact(tok);
    if (tok[0] != "node" || tok.size() != 2 || cert_->small(tok[1], 0, 1000000000) != v)
      cert_->fail("expected 'node " + std::to_string(v) + "'");
    const RowsPtr rows = std::make_shared<const Rows>(constraints(v));
    const Rows& a = *rows;
    auto& node = d_.nodes[static_cast<size_t>(v)];
    if (v != 0) {
      // The facets: the parent's, the new halfspace, minus certified drops.
      std::vector<int> f = d_.nodes[static_cast<size_t>(node.parent)].facets;
      f.push_back(static_cast<int>(a.size()) - 1);
      std::vector<std::vector<std::string>> drops;
      for (;;) {
        next_fact(tok);
        if (tok[0] != "drop") {
          unread(tok);
          break;
        }
        const long tag = cert_->small(tok.size() > 1 ? tok[1] : "", 0, static_cast<long>(a.size()) - 1);
        auto it = std::find(f.begin(), f.end(), static_cast<int>(tag));
        if (it == f.end()) cert_->fail("drop: constraint " + tok[1] + " is not a facet here");
        f.erase(it);
        drops.push_back(tok);
      }
      const auto kept = std::make_shared<const std::set<int>>(f.begin(), f.end());
      for (const auto& dt : drops) {
        defer_combination(dt, 2, a[static_cast<size_t>(std::stol(dt[1]))], rows, kept,
                          "drop of constraint " + dt[1] + " at node " + std::to_string(v));
        ++facts_["drop"];
      }
      node.facets = f;
    }
    // One fact per tested line, in order.
    long split = -1;
    std::vector<long> passed;
    std::vector<long> recorded;
    for (size_t i = 0; i < tested.size(); ++i) {
      next_fact(tok);
      const long e = tested[i];
      const std::string at = "node " + std::to_string(v) + ", line " + std::to_string(e);
      if (tok.size() < 2 || cert_->small(tok[1], 0, static_cast<long>(lines_.size()) - 1) != e)
        cert_->fail("expected a fact about line " + std::to_string(e) + " at node " + std::to_string(v));
      const Vec6<Int>& h = normals_[static_cast<size_t>(e)];
      if (tok[0] == "cut") {
        if (tok.size() != 14) cert_->fail("'cut' needs a line and two 6-vectors");
        defer_cut(tok, rows, h, at);
        ++facts_["cut"];
        if (split < 0) split = e;
        else passed.push_back(e);
      } else if (tok[0] == "side") {
        if (tok.size() < 3 || (tok[2] != "+" && tok[2] != "-")) cert_->fail("'side' needs a line and + or -");
        const int s = tok[2] == "+" ? 1 : -1;
        defer_combination(tok, 3, s > 0 ? h : negated(h), rows, nullptr, at + ": side");
        ++facts_["side"];
        node.records[e] = s;
        sign_[static_cast<size_t>(e)] = static_cast<signed char>(s);
        recorded.push_back(e);
      } else {
        cert_->fail("expected 'cut' or 'side' for line " + std::to_string(e) + ", found '" + tok[0] + "'");
      }
    }
    if (split < 0) {
      for (size_t e = 0; e < sign_.size(); ++e)
        if (sign_[e] == 0) cert_->fail("node " + std::to_string(v) + ": line " + std::to_string(e) + " has no side");
      for (int k = 0, b = 0; k < polygons_; ++k) {
        int e = b, s = sign_[static_cast<size_t>(b)];
        bool same = true;
        for (; e < static_cast<int>(polygon_of_.size()) && polygon_of_[static_cast<size_t>(e)] == k; ++e)
          same = same && sign_[static_cast<size_t>(e)] == s;
        if (same) node.label.stabs.emplace_back(k, s);
        b = e;
      }
    } else {
      node.split = split;  // `node` may dangle after the next two lines
      const long c0 = static_cast<long>(d_.nodes.size());
      d_.nodes.emplace_back();
      d_.nodes.emplace_back();
      for (int i = 0; i < 2; ++i) {
        auto& c = d_.nodes[static_cast<size_t>(c0 + i)];
        c.parent = v;
        c.depth = d_.nodes[static_cast<size_t>(v)].depth + 1;
        d_.nodes[static_cast<size_t>(v)].child[i] = c0 + i;
      }
      sign_[static_cast<size_t>(split)] = 1;
      derive(c0, passed);
      sign_[static_cast<size_t>(split)] = -1;
      derive(c0 + 1, passed);
      sign_[static_cast<size_t>(split)] = 0;
    }
    for (long e : recorded) sign_[static_cast<size_t>(e)] = 0;
    d_.nodes[static_cast<size_t>(v)].complete = true;
    node_completed(v);
  }

  // --- emptiness ---
  bool emptiness_fact(const std::vector<std::string>& tok) {
    if (tok[0] == "nonempty") {
      if (tok.size() != 8) cert_->fail("'nonempty' needs a node and two 3-D points");
      const long v = node_id(tok[1]);
      const auto& n = d_.nodes[static_cast<size_t>(v)];
      if (n.split >= 0 || !n.complete) cert_->fail("nonempty: node " + tok[1] + " is not a derived leaf");
      defer_real_line(tok, 2, std::make_shared<const Rows>(constraints(v)), "nonempty: node " + tok[1]);
      mark(v, Status::NonEmpty);
      ++facts_["nonempty"];
      return true;
    }
    if (tok[0] == "empty") {
      if (tok.size() < 4) cert_->fail("'empty' needs a node, a sign and a split tree");
      const long v = node_id(tok[1]);
      if (!d_.nodes[static_cast<size_t>(v)].complete) cert_->fail("empty: node " + tok[1] + " is not derived yet");
      if (tok[2] != "+" && tok[2] != "-") cert_->fail("empty: the sign is + or -");
      const int tau = tok[2] == "+" ? 1 : -1;
      const RowsPtr all = std::make_shared<const Rows>(constraints(v));
      Rows region;
      for (int f : d_.nodes[static_cast<size_t>(v)].facets) region.push_back((*all)[static_cast<size_t>(f)]);
      one_signed(tok, 3, all, std::move(region), tau, "empty at node " + tok[1], "empty");
      mark(v, Status::Empty);
      ++facts_["empty"];
      return true;
    }
    return false;
  }

  long node_id(const std::string& s) const {
    const long v = cert_->small(s, 0, 1000000000);
    if (v >= static_cast<long>(d_.nodes.size())) cert_->fail("node " + s + " does not exist (yet)");
    return v;
  }

  void mark(long v, Status s) {
    auto& n = d_.nodes[static_cast<size_t>(v)];
    if (n.split >= 0) {
      mark(n.child[0], s);
      mark(n.child[1], s);
      return;
    }
    if (n.status != Status::Unknown && n.status != s)
      cert_->fail("leaf " + std::to_string(v) + " is certified both empty and non-empty");
    n.status = s;
  }

  // The tail of an emptiness fact from tok[at]: "[zero x] tree", Rule 7 of
  // x over the cell's rows `all`, then Rule 6 over `region`, charged to
  // the work budget: kBaseWork + kWorkPerByte per certificate byte read so
  // far, less what was spent (docs/trust-base.md gives the constants'
  // origin; FactPool does the accounting).
  static constexpr std::int64_t kBaseWork = 1000000, kWorkPerByte = 20;
  void one_signed(const std::vector<std::string>& tok, size_t at, RowsPtr all, Rows region, int tau,
                  std::string what, const char* fact) {
    const bool zero = at < tok.size() && tok[at] == "zero";
    if (zero) ++degenerate_;
    one_signed_ = true;
    defer([site = cert_->here(), tok, at, all = std::move(all), region = std::move(region), tau,
           what = std::move(what), fact, zero, deadline = deadline_](WorkBudget& budget, FactPool::Tally& tally) {
      size_t i = at;
      if (zero) {
        rules::quadric_point_in_cell(site, tok, i + 1, *all, what);  // Rule 7
        i += 7;
      }
      if (deadline && std::chrono::steady_clock::now() > *deadline) throw TimeLimit{};
      rules::quadric_one_signed(site, tok, i, region, tau, what, budget, tally.splits, tally.regions);  // Rule 6
      if (i != tok.size()) site.fail(std::string(fact) + ": text after the split tree");
    }, tok);
  }
  bool one_signed_ = false;  // some fact had Rule 6 (its counts are reported)

  // --- the derived tree against the file ---
  void compare(Verdict& v) {
    long leaves = 0;
    for (const auto& n : d_.nodes)
      if (n.split < 0) {
        ++leaves;
        if (n.status == Status::Empty) ++v.certified_empty_leaves;
        if (n.status == Status::NonEmpty) ++v.certified_nonempty_leaves;
      }
    v.nodes = static_cast<long>(d_.nodes.size());
    v.leaves = leaves;
    v.degenerate_incidences = degenerate_;
    const bool needs_g = tree_.trim == "G" || tree_.trim == "CG";
    if (needs_g) require_emptiness();
    // The tree the file should hold: the derived one, trimmed as it says.
    // V and CGV merge siblings with the same visible polygon: C's rule, as
    // their leaves carry at most one polygon.
    Shape expected = visibility_ ? *visibility_ : shape_of(0);
    if (needs_g) expected = trim_g(expected);
    if (tree_.trim == "C" || tree_.trim == "CG" || visibility_) expected = trim_c(expected);
    // Every separator of the table is a claim about the scene, used by a
    // split or not: each must separate its pair.
    for (size_t k = 0; k < tree_.separators.size(); ++k) check_separator(tree_.lines + static_cast<long>(k));
    std::string where;
    visited_.assign(tree_.nodes.size(), 0);
    if (!same(expected, 0, where))
      throw Reject{"the tree file differs from the certified tree at " + where};
    for (size_t k = 0; k < visited_.size(); ++k)
      if (!visited_[k]) throw Reject{"node " + std::to_string(k) + " of the file is not part of the certified tree"};
  }

  // A tree shape with labels, for trimming and comparing.
  struct Shape {
    long split = -1;
    std::vector<Shape> kids;  // empty for a leaf, else two
    Label label;
    Status status = Status::Unknown;
    long derived = -1;  // the derived node it comes from (for records)
    bool trimmed = false;
  };
  Shape shape_of(long v) const {
    const auto& n = d_.nodes[static_cast<size_t>(v)];
    Shape s;
    s.derived = v;
    if (n.split < 0) {
      s.label = n.label;
      s.status = n.status;
      return s;
    }
    s.split = n.split;
    s.kids = {shape_of(n.child[0]), shape_of(n.child[1])};
    return s;
  }
  // G: empty leaves go; a parent of two empty children becomes an empty
  // leaf; a parent of one is replaced by the other child. The root stays.
  static std::optional<Shape> g_walk(const Shape& s) {
    if (s.kids.empty()) return s.status == Status::Empty ? std::nullopt : std::optional<Shape>(s);
    auto a = g_walk(s.kids[0]), b = g_walk(s.kids[1]);
    if (!a && !b) return std::nullopt;
    if (!a || !b) {
      Shape keep = a ? *a : *b;
      keep.trimmed = true;
      return keep;
    }
    Shape out = s;
    out.kids = {*a, *b};
    return out;
  }
  static Shape trim_g(const Shape& s) {
    auto r = g_walk(s);
    if (r) return *r;
    Shape leaf;
    leaf.status = Status::Empty;
    leaf.trimmed = true;
    return leaf;
  }
  // C: sibling leaves merge when both stab nothing, or both exactly one
  // polygon, the same in the same direction; repeated upwards.
  static Shape trim_c(const Shape& s) {
    if (s.kids.empty()) return s;
    Shape out = s;
    out.kids = {trim_c(s.kids[0]), trim_c(s.kids[1])};
    const Shape& a = out.kids[0];
    const Shape& b = out.kids[1];
    if (a.kids.empty() && b.kids.empty() &&
        ((a.label.stabs.empty() && b.label.stabs.empty()) ||
         (a.label.stabs.size() == 1 && a.label == b.label))) {
      Shape leaf;
      leaf.label = a.label;
      leaf.status = (a.status == Status::NonEmpty || b.status == Status::NonEmpty) ? Status::NonEmpty
                    : (a.status == Status::Empty && b.status == Status::Empty) ? Status::Empty
                                                                               : Status::Unknown;
      leaf.trimmed = true;
      leaf.derived = s.derived;
      return leaf;
    }
    return out;
  }

  bool same(const Shape& s, long id, std::string& where) const {
    if (id < 0 || id >= static_cast<long>(tree_.nodes.size()) || !tree_.nodes[static_cast<size_t>(id)].seen) {
      where = "node " + std::to_string(id) + " (missing in the file)";
      return false;
    }
    const auto& f = tree_.nodes[static_cast<size_t>(id)];
    const std::string at = "node " + std::to_string(id);
    if (visited_[static_cast<size_t>(id)]++) {
      where = at + " (reached twice: the file is not a tree)";
      return false;
    }
    if (s.kids.empty() != (f.split < 0)) {
      where = at + (s.kids.empty() ? ": the file splits a certified leaf (a split that does not cut)"
                                   : ": the file has a leaf where the certified tree splits (a missing split)");
      return false;
    }
    if (!s.kids.empty()) {
      if (f.split != s.split) {
        where = at + ": split line " + std::to_string(f.split) + ", certified " + std::to_string(s.split);
        return false;
      }
    } else {
      if (f.stabs != s.label.stabs) {
        where = at + ": wrong label";
        return false;
      }
      // Exactly the certified status: 'u' (no claim) only where the
      // certificate proves nothing, so what VERIFIED covers is what the
      // file says.
      const char want = s.status == Status::Empty ? 'e' : s.status == Status::NonEmpty ? 'n' : 'u';
      if (f.emptiness != want) {
        where = at + ": emptiness '" + std::string(1, f.emptiness) + "', certified '" + std::string(1, want) + "'";
        return false;
      }
    }
    // Recorded sides (untrimmed trees): those the file lists must be the derived ones.
    if (tree_.trim == "none" && tree_.has_records && s.derived >= 0) {
      const auto& mine = d_.nodes[static_cast<size_t>(s.derived)].records;
      auto it = tree_.records.find(id);
      const std::map<long, int> empty;
      const auto& theirs = it == tree_.records.end() ? empty : it->second;
      if (theirs != mine) {
        where = at + ": recorded sides differ from the certified ones";
        return false;
      }
    }
    if (s.kids.empty()) return true;
    return same(s.kids[0], f.pos, where) && same(s.kids[1], f.neg, where);
  }

  const Scene& scene_;
  const TreeFile& tree_;
  Lines* cert_;
  std::optional<Shape> visibility_;  // V and CGV: the split tree before merging
  bool cgv_ = false;
  std::set<long> sep_checked_;
  mutable std::vector<char> visited_;  // file nodes met by same()
  std::vector<Vec6<Int>> lines_, normals_, header_;
  std::vector<int> polygon_of_;
  int polygons_ = 0;
  std::vector<signed char> sign_;
  Derived d_;
  std::map<std::string, long> facts_;
  long degenerate_ = 0;
  FactPool pool_;  // last, so destroyed first: its threads end before the rest goes
};

}  // namespace

TreeFile read_tree_file(std::istream& in, const std::string& name) {
  try {
    Lines l(in, name);
    return read_tree(l);
  } catch (const Reject& r) {
    throw MalformedFile(r.what);
  }
}

Verdict check(const Scene& scene, std::istream& tree, const std::string& tree_name,
              std::istream* certificate, const std::string& certificate_name, double time_limit, int threads) {
  const auto start = std::chrono::steady_clock::now();
  Verdict v;
  guarded(v, time_limit, certificate_name, [&] {
    Lines tl(tree, tree_name);
    TreeFile t;
    try {
      t = read_tree(tl);
    } catch (Reject& r) {
      r.malformed = true;  // every error of the tree reader is one of format
      throw;
    }
    if (auto why = structure_defect(t)) throw Reject{tree_name + ": " + *why};
    if (!certificate) {
      // Without a certificate: only the file's own consistency.
      v.verified = false;
      v.message = "tree read (" + std::to_string(t.nodes.size()) +
                  " nodes); nothing verified without a certificate (use psp audit)";
      return;
    }
    // The scene in canonical form: a caller of this function (not the file
    // parser, which reduces) may hand in unreduced fractions, on which GMP's
    // comparisons are wrong (2/4 != 1/2).
    // Copied only when needed: the parser's scenes are reduced already and
    // share their vertex table, which a copy would undo.
    auto reduced_form = [](const Rat& r) { return r.get_den() > 0 && gcd(r.get_num(), r.get_den()) == 1; };
    bool all_reduced = true;
    for (const auto& p : scene.polygons)
      for (const auto& x : p.vertices) all_reduced = all_reduced && reduced_form(x.x) && reduced_form(x.y) && reduced_form(x.z);
    Scene reduced;
    if (!all_reduced) {
      reduced = scene;
      for (auto& p : reduced.polygons)
        for (auto& x : p.vertices)
          for (Rat* c : {&x.x, &x.y, &x.z}) c->canonicalize();
    }
    Lines cl(*certificate, certificate_name);
    Checker c(all_reduced ? scene : reduced, t, &cl, threads);
    if (time_limit > 0)
      c.set_deadline(start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                 std::chrono::duration<double>(time_limit)));
    c.run(v);
    v.verified = true;
    v.message = "VERIFIED: the tree is the certified PSP tree of the scene (" +
                std::to_string(v.nodes) + " nodes derived, trim " + t.trim + ")";
  });
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return v;
}

}  // namespace psp::check
