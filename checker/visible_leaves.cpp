#include "checker/visible_leaves.hpp"

#include "checker/rules.hpp"
#include "checker/separation.hpp"
#include "checker/visible_geometry.hpp"

#include <algorithm>
#include <set>

namespace psp::check::visible {

bool next_fact(Lines& in, Tokens& tok) {
  if (!in.next(tok)) return false;
  for (const auto& t : tok)
    if (t.size() > kMaxNumberChars)
      in.malformed("a number of " + std::to_string(t.size()) + " characters (at most " +
                   std::to_string(kMaxNumberChars) + ")");
  return true;
}

Rows edge_hyperplanes(const Polygon& polygon) {
  Rows out;
  const auto& v = polygon.vertices;
  for (size_t i = 0; i < v.size(); ++i) out.push_back(hyperplane_normal(plucker_integer(v[i], v[(i + 1) % v.size()])));
  return out;
}

void infeasible(const Lines& in, const Tokens& tok, const Rows& a) {
  if (tok.size() < 2) in.malformed("'infeasible' needs a count of terms");
  const long k = in.small(tok[1], 0, 1000);
  if (tok.size() != 2 + 2 * static_cast<size_t>(k)) in.malformed("infeasible: wrong number of terms");
  Vec6<Int> sum{0, 0, 0, 0, 0, 0};
  bool positive = false;
  for (long i = 0; i < k; ++i) {
    const size_t at = 2 + 2 * static_cast<size_t>(i);
    const long tag = in.small(tok[at], 0, static_cast<long>(a.size()) - 1);
    const Int num = in.integer(tok[at + 1]);
    if (num < 0) in.fail("infeasible: a multiplier is negative");
    positive = positive || num > 0;
    for (int c = 0; c < 6; ++c) sum[c] += num * a[static_cast<size_t>(tag)][c];
  }
  // Some a . x > 0 for all rows would make sum . x > 0, yet sum = 0.
  if (!positive) in.fail("infeasible: every multiplier is zero");
  for (int c = 0; c < 6; ++c)
    if (sum[c] != 0) in.fail("infeasible: the multipliers do not sum to zero (coordinate " + std::to_string(c) + ")");
}

namespace {

// tok[at..] = den k (tag num)* with den * target = sum num a_tag: target > 0
// on the open cell, as target != 0 forces some num > 0.
void strictly_positive(const Lines& in, const Tokens& tok, size_t at, const Vec6<Int>& target, const Rows& a,
                       const std::string& what) {
  bool zero = true;
  for (const auto& c : target) zero = zero && c == 0;
  if (zero) in.fail(what + ": the hyperplane is zero (a degenerate edge)");
  rules::combination(in, tok, at, target, a, nullptr, what);
}

bool in_list(const std::vector<int>& list, long k) { return std::find(list.begin(), list.end(), k) != list.end(); }

}  // namespace

void blocked(Lines& in, const Tokens& tok, const Rows& a, const Blocking& b) {
  const bool tie = tok.size() == 4 && tok[3] == "tie";
  if (tok.size() != 7 && !tie) in.malformed("'blocked O s n0 n1 n2 c' needs 6 values ('blocked O s tie': 3)");
  const long o = in.small(tok[1], 0, static_cast<long>(b.scene->polygons.size()) - 1);
  const std::string who = "blocked by polygon " + tok[1];
  // Another target face may block F's lines: they then meet it first, and
  // its own tree blocks them before it (proofs-notes/visible-certificates.md).
  if (o == b.face_index) in.fail(who + ": it is the tree's own face");
  if (tok[2] != "+" && tok[2] != "-") in.malformed("blocked: the sign is + or -");
  const int s = tok[2] == "+" ? 1 : -1;
  const Polygon* plus = b.beyond(static_cast<int>(o));
  if (!plus) in.fail(who + ": it has no part beyond the source's plane");
  if (tie) {
    if (b.minor < 1) in.fail(who + ": a tie is a fact of format 1.1; the file is PSPVCERT 1." + std::to_string(b.minor));
    if (!in_one_plane(*plus, *b.face)) in.fail(who + ": a tie, yet it is not in the target face's plane");
    // A target face in that plane shares the first hit: the lines reach the target.
    if (in_list(*b.target, o)) in.fail(who + ": a tie with a face of the target");
  }
  Rat n[3];
  if (!tie) {
    if (in_one_plane(*plus, *b.face)) in.fail(who + ": it lies in the target face's plane");
    n[0] = Rat(in.integer(tok[3])), n[1] = Rat(in.integer(tok[4])), n[2] = Rat(in.integer(tok[5]));
    const Rat c = in.rational(tok[6]);
    if (auto why = plane_defect(*plus, *b.face, n, c)) in.fail(who + ": the separator: " + *why);
  }
  const Rows edges = edge_hyperplanes(*plus);
  Tokens f;
  for (size_t i = 0; i < edges.size(); ++i) {
    const std::string edge = who + ", edge " + std::to_string(i);
    if (!next_fact(in, f)) in.malformed("file ends inside a blocked leaf; expected 'side " + std::to_string(i) + "'");
    if (f[0] != "side" || f.size() < 2 || in.small(f[1], 0, 1000000000) != static_cast<long>(i))
      in.fail(who + ": expected 'side " + std::to_string(i) + "' (its part beyond the source has " +
              std::to_string(edges.size()) + " edges), found '" + f[0] + "'");
    strictly_positive(in, f, 2, s > 0 ? edges[i] : rules::negated(edges[i]), a, edge);
  }
  if (tie) return;
  if (!next_fact(in, f)) in.malformed("file ends inside a blocked leaf; expected 'before'");
  if (f[0] != "before") in.fail(who + ": expected 'before' (the separator's side), found '" + f[0] + "'");
  const Vec6<Int> sep{n[0].get_num(), n[1].get_num(), n[2].get_num(), 0, 0, 0};
  strictly_positive(in, f, 1, sep, a, who + ": the separator's side");
}

namespace {

long bits_of(const Int& x) { return static_cast<long>(mpz_sizeinbase(x.get_mpz_t(), 2)); }

}  // namespace

void empty(const Lines& in, const Tokens& tok, const Rows& a, WorkBudget& budget, long& splits, long& regions) {
  if (tok.size() < 4) in.malformed("'empty' needs its constraints, a sign and a split tree");
  const long k = in.small(tok[1], 1, static_cast<long>(a.size()));
  if (tok.size() < 2 + static_cast<size_t>(k) + 2) in.malformed("empty: cut short");
  Rows region;
  std::set<long> tags;
  long bits = 0;
  for (long i = 0; i < k; ++i) {
    const long t = in.small(tok[2 + static_cast<size_t>(i)], 0, static_cast<long>(a.size()) - 1);
    if (!tags.insert(t).second) in.fail("empty: constraint " + std::to_string(t) + " given twice");
    region.push_back(a[static_cast<size_t>(t)]);
    for (const auto& x : region.back()) bits = std::max(bits, bits_of(x));
  }
  size_t at = 2 + static_cast<size_t>(k);
  if (tok[at] != "+" && tok[at] != "-") in.malformed("empty: the sign is + or -");
  const int tau = tok[at] == "+" ? 1 : -1;
  ++at;
  const std::string what = "empty leaf";
  if (at < tok.size() && tok[at] == "zero") {
    rules::quadric_point_in_cell(in, tok, at + 1, a, what);  // Rule 7, on the closed cell
    at += 7;
  }
  // The split tree's hyperplanes join the regions: their digits count too.
  for (size_t i = at; i < tok.size(); ++i) bits = std::max(bits, static_cast<long>(tok[i].size() * 10 / 3 + 1));
  // A step's products grow with the numbers' length: charge long ones more.
  const std::int64_t weight = 1 + (bits / 1024) * (bits / 1024);
  WorkBudget local;
  local.left = budget.left / weight;
  const std::int64_t granted = local.left;
  rules::quadric_one_signed(in, tok, at, region, tau, what, local, splits, regions);  // Rule 6
  budget.charge((granted - local.left) * weight);
  if (at != tok.size()) in.fail("empty: text after the split tree");
}

}  // namespace psp::check::visible
