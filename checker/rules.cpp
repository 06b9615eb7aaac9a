#include "checker/rules.hpp"
#include "checker/sign_filter.hpp"

#include <stdexcept>

namespace psp::check::rules {

Vec6<Int> six_ints(const Site& in, const Tokens& tok, size_t at) {
  if (tok.size() < at + 6) in.fail("'" + tok[0] + "' is cut short: a 6-vector needs six integers");
  Vec6<Int> v;
  for (int k = 0; k < 6; ++k) v[k] = in.integer(tok[at + static_cast<size_t>(k)]);
  return v;
}

Vec6<Int> negated(Vec6<Int> v) {
  for (auto& c : v) c = -c;
  return v;
}

Int side_form(const Vec6<Int>& a, const Vec6<Int>& b) {
  return a[0] * b[3] + a[1] * b[4] + a[2] * b[5] + a[3] * b[0] + a[4] * b[1] + a[5] * b[2];
}

void cut(const Site& in, const Tokens& tok, size_t at, const Rows& a, const Vec6<Int>& h, const std::string& where) {
  const Vec6<Int> xp = six_ints(in, tok, at), xn = six_ints(in, tok, at + 6);
  for (const auto& c : a)
    if (sign_of_product(c, xp) <= 0 || sign_of_product(c, xn) <= 0)
      in.fail(where + ": a cut witness is not strictly inside the cell");
  if (sign_of_product(h, xp) <= 0 || sign_of_product(h, xn) >= 0)
    in.fail(where + ": the cut witnesses are not on opposite strict sides");
}

void combination(const Site& in, const Tokens& tok, size_t at, const Vec6<Int>& target, const Rows& a,
                 const std::set<int>* allowed, const std::string& what) {
  if (tok.size() < at + 2) in.fail(what + ": missing 'den k'");
  const Int den = in.integer(tok[at]);
  if (den <= 0) in.fail(what + ": the denominator must be positive");
  const long k = in.small(tok[at + 1], 0, 1000);
  if (tok.size() != at + 2 + 2 * static_cast<size_t>(k)) in.fail(what + ": wrong number of terms");
  Vec6<Int> sum{0, 0, 0, 0, 0, 0};
  for (long i = 0; i < k; ++i) {
    const long tag = in.small(tok[at + 2 + 2 * static_cast<size_t>(i)], 0, static_cast<long>(a.size()) - 1);
    if (allowed && !allowed->count(static_cast<int>(tag)))
      in.fail(what + ": constraint " + std::to_string(tag) + " is not a facet here");
    const Int num = in.integer(tok[at + 3 + 2 * static_cast<size_t>(i)]);
    if (num < 0) in.fail(what + ": a Farkas multiplier is negative");
    for (int c = 0; c < 6; ++c) sum[c] += num * a[static_cast<size_t>(tag)][c];
  }
  for (int c = 0; c < 6; ++c)
    if (sum[c] != den * target[c])
      in.fail(what + ": the multipliers do not sum to the claimed vector (coordinate " + std::to_string(c) + ": " +
              sum[c].get_str() + " vs " + Int(den * target[c]).get_str() + ")");
}

void real_line_inside(const Site& in, const Tokens& tok, size_t at, const Rows& a, const std::string& what) {
  if (tok.size() != at + 6) in.fail(what + ": needs two 3-D points");
  const Point3 p{in.rational(tok[at]), in.rational(tok[at + 1]), in.rational(tok[at + 2])};
  const Point3 q{in.rational(tok[at + 3]), in.rational(tok[at + 4]), in.rational(tok[at + 5])};
  if (p == q) in.fail(what + ": the two points coincide");
  const Vec6<Rat> line = plucker_rational(p, q);  // on the quadric by construction
  for (const auto& c : a) {
    Rat s = 0;
    for (int k = 0; k < 6; ++k) s += Rat(c[k]) * line[k];
    if (s <= 0) in.fail(what + ": the line is not strictly inside");
  }
}

void quadric_point_in_cell(const Site& in, const Tokens& tok, size_t at, const Rows& a, const std::string& what) {
  const Vec6<Int> x = six_ints(in, tok, at);
  bool nonzero = false;
  for (const auto& c : x) nonzero = nonzero || c != 0;
  if (!nonzero) in.fail(what + ": the zero point is the origin");
  if (side_form(x, x) != 0) in.fail(what + ": the zero point is not on the quadric");
  for (const auto& c : a)
    if (sign_of_product(c, x) < 0) in.fail(what + ": the zero point is outside the cell");
}

namespace {

// tau * Q >= 0 on {a . x >= 0}: all pairs of extreme rays (Rule 6).
void rays_one_signed(const Site& in, const Rows& a, int tau, const std::string& what, WorkBudget& budget) {
  if (rank(a) < 6) in.fail(what + ": the cell is not pointed (unsupported)");
  const Rows r = extreme_rays(a, budget);
  budget.charge(static_cast<std::int64_t>(r.size() * r.size() / 16));
  // side(r_i, r_j) = r_i . swap(r_j), swap exchanging the halves: its sign
  // by the filter (sign_filter.hpp) where it decides, else exactly.
  std::vector<Approx6> approx, swapped;
  Rows swaps;
  for (const auto& x : r) {
    swaps.push_back({x[3], x[4], x[5], x[0], x[1], x[2]});
    approx.emplace_back(x);
    swapped.emplace_back(swaps.back());
  }
  for (size_t i = 0; i < r.size(); ++i)
    for (size_t j = i; j < r.size(); ++j)
      if (tau * filtered_sign_of_product(r[i], approx[i], swaps[j], swapped[j], sign_of_product) < 0)
        in.fail(what + ": two rays of a region have side of the wrong sign");
}

}  // namespace

void quadric_one_signed(const Site& in, const Tokens& tok, size_t& at, Rows region, int tau, const std::string& what,
                        WorkBudget& budget, long& splits, long& regions) {
  const size_t base = region.size();
  std::vector<char> open;  // per open split: 0 while its first subtree is read, 1 the second
  for (;;) {
    if (at >= tok.size()) in.fail(what + ": the split tree is cut short");
    if (tok[at] == "leaf") {
      ++at;
      rays_one_signed(in, region, tau, what, budget);
      ++regions;
      while (!open.empty() && open.back() == 1) {  // close the splits this leaf ends
        open.pop_back();
        region.pop_back();
      }
      if (open.empty()) break;
      open.back() = 1;
      region.back() = negated(region.back());  // now the g . x <= 0 side
      continue;
    }
    if (tok[at] != "split" || tok.size() < at + 7) in.fail(what + ": expected 'leaf' or 'split g'");
    if (static_cast<int>(open.size()) >= kMaxSplitDepth)
      in.fail(what + ": the split tree is nested deeper than " + std::to_string(kMaxSplitDepth));
    region.push_back(six_ints(in, tok, at + 1));
    at += 7;
    ++splits;
    open.push_back(0);
  }
  if (region.size() != base) throw std::logic_error("split tree: region not restored");
}

}  // namespace psp::check::rules
