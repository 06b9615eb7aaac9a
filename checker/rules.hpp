// The certificate's rules, one function each, named after their paragraph
// in proofs-notes/certificates.md (in the style of drat-trim/lrat-check:
// small, total, exact). Each reads one fact's values from its tokens,
// checks them by substitution into exact integer inequalities against the
// constraints it is given, and fails through Site::fail (naming the
// certificate's line) when the fact does not hold. None decides anything
// the way the solver does: no LP, no double description, no emptiness test.
#pragma once

#include "checker/lines.hpp"
#include "checker/linalg.hpp"

#include <set>
#include <string>
#include <vector>

namespace psp::check::rules {

using Rows = std::vector<Vec6<Int>>;
using Tokens = std::vector<std::string>;

Vec6<Int> six_ints(const Site& in, const Tokens& tok, size_t at);
Vec6<Int> negated(Vec6<Int> v);
Int side_form(const Vec6<Int>& a, const Vec6<Int>& b);  // side(a, b) on Plücker vectors

// Rule 1 (cut): tok[at..at+11] are x+ and x-, both strictly inside every
// row of `a`, with h . x+ > 0 > h . x-.
void cut(const Site& in, const Tokens& tok, size_t at, const Rows& a, const Vec6<Int>& h, const std::string& where);

// Rules 2 and 3 (side, drop): tok[at..] = den k (tag num)*, with den > 0,
// num >= 0, tags among `allowed` (when given), and den * target = sum num a_tag.
void combination(const Site& in, const Tokens& tok, size_t at, const Vec6<Int>& target, const Rows& a,
                 const std::set<int>* allowed, const std::string& what);

// Rule 5 (a real line inside): tok[at..at+5] are rational points p != q and
// a . plucker(p, q) > 0 for every row.
void real_line_inside(const Site& in, const Tokens& tok, size_t at, const Rows& a, const std::string& what);

// Rule 7 (degenerate incidence): tok[at..at+5] is x != 0 with Q(x) = 0 and
// a . x >= 0 for every row.
void quadric_point_in_cell(const Site& in, const Tokens& tok, size_t at, const Rows& a, const std::string& what);

// Rule 6 (no real line inside): tok[at..] is a split tree ("leaf" | "split
// g tree tree") over `region`, at most kMaxSplitDepth deep, read with an
// explicit stack; on every leaf region tau * side(r, r') >= 0 for all
// extreme rays. Advances `at` past the tree; counts splits and regions.
constexpr int kMaxSplitDepth = 32;
void quadric_one_signed(const Site& in, const Tokens& tok, size_t& at, Rows region, int tau, const std::string& what,
                        WorkBudget& budget, long& splits, long& regions);

}  // namespace psp::check::rules
