// extreme_rays (linalg.hpp): the enumeration of for_each_kernel_of_five,
// the same candidates in the same order with the same charges, with its
// minors and sign tests filtered in doubles (sign_filter.hpp). Exact
// minors are made only when a filter is undecided or a candidate is a ray,
// and then lazily, level by level from the deepest exact one: so the rays,
// the budget spent and the point where it runs out are exactly those of
// the plain exact enumeration (tests/test_extreme_rays.cpp compares them).
//
// The filter's error bound (sign_filter.hpp) is taken over the product of
// the chosen rows' 1-norms, which bounds the sum of the absolute values of
// every term of their minors (and, times a row's 1-norm, of the 6 x 6
// expansion that is the candidate's dot product with that row).
#include "checker/column_masks.hpp"
#include "checker/linalg.hpp"
#include "checker/sign_filter.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

namespace psp::check {

namespace {

// For each mask of size L, the terms of its minor's expansion along the
// newest row: column c, the level L-1 mask without it, and the sign.
struct Term {
  int c = 0, sub = 0;
  bool minus = false;
};
struct Expansion {
  int count = 0;
  int mask[20] = {};
  Term terms[20][6];
};
const Expansion& expansion(int L) {
  static const auto table = [] {
    std::array<Expansion, 7> t{};
    for (int l = 1; l <= 6; ++l)
      for (const int mask : column_masks().of_size[l]) {
        Expansion& e = t[static_cast<size_t>(l)];
        int j = 0;
        for (int c = 0; c < 6; ++c) {
          if (!(mask & (1 << c))) continue;
          e.terms[e.count][j] = {c, mask & ~(1 << c), (l - 1 + j) % 2 != 0};
          ++j;
        }
        e.mask[e.count++] = mask;
      }
    return t;
  }();
  return table[static_cast<size_t>(L)];
}

class Rays {
 public:
  Rays(const std::vector<Vec6<Int>>& a, WorkBudget& budget) : a_(a), budget_(budget) {
    for (const auto& r : a) {
      approx_.emplace_back(r);
      double n = 0;
      for (const double x : approx_.back().v) n += std::fabs(x);
      norm_.push_back(n);
      order_.push_back(order_.size());
    }
  }

  std::vector<Vec6<Int>> run() {
    const int k = static_cast<int>(a_.size());
    const std::int64_t per_candidate = 1 + static_cast<std::int64_t>(a_.size()) / 8;
    // next[L]: the row level L+1 tries next; depth-first, rows ascending
    // (for_each_kernel_of_five's recursion, unrolled).
    int next[6] = {0, 0, 0, 0, 0, 0};
    int level = 0;  // rows chosen
    for (;;) {
      if (next[level] >= k) {
        if (level == 0) break;
        --level;
        continue;
      }
      const int i = next[level]++;
      const int L = level + 1;
      budget_.charge(1);
      chosen_[L] = i;
      if (L <= 4) k_valid_ = false;                 // K belongs to other rows now
      if (exact_level_ >= L) exact_level_ = L - 1;  // level L's exact minors are another row's
      if (!nonzero(L)) continue;                   // dependent rows: no extension helps
      if (L < 5) {
        next[L] = i + 1;
        level = L;
        continue;
      }
      budget_.charge(per_candidate);
      visit();
    }
    return {rays_.begin(), rays_.end()};
  }

 private:
  // Level L's minors in doubles, from row chosen_[L] and level L-1
  // (expanding along the newest row, as for_each_kernel_of_five does); true
  // when some minor is nonzero.
  bool nonzero(int L) {
    const int row = chosen_[L];
    const Approx6& r = approx_[static_cast<size_t>(row)];
    const double scale = (L == 1 ? 1.0 : scale_[L - 1]) * norm_[static_cast<size_t>(row)];
    scale_[L] = scale;
    approx_ok_[L] = r.ok && (L == 1 || approx_ok_[L - 1]) && scale < SignFilter::kMaxBound;
    if (approx_ok_[L]) {
      if (scale == 0) return false;  // a zero row: every minor is zero
      const double bound = SignFilter::kRelative * scale;
      bool decided = false;
      if (L == 5) return level_five(r, bound);
      const Expansion& e = expansion(L);
      for (int m = 0; m < e.count; ++m) {
        double v = 0;
        if (L == 1) {
          v = r.v[e.terms[m][0].c];
        } else {
          for (int j = 0; j < L; ++j) {
            const Term& t = e.terms[m][j];
            const double x = r.v[t.c] * value_[L - 1][t.sub];
            v += t.minus ? -x : x;
          }
        }
        value_[L][e.mask[m]] = v;
        decided = decided || std::fabs(v) > bound;
      }
      if (decided) return true;
    }
    exact_to(L);
    for (const int mask : column_masks().of_size[L])
      if (minor_[L][mask] != 0) return true;
    return false;
  }

  // Level 5, the most frequent: the candidate v = K r is linear in the
  // newest row r, K made once per four rows from their minors (the same
  // terms as the expansion, summed in another order: the same bound).
  bool level_five(const Approx6& r, double bound) {
    if (!k_valid_) {
      for (int skip = 0; skip < 6; ++skip) {
        const int mask = 63 & ~(1 << skip);
        for (int c = 0; c < 6; ++c) {
          if (c == skip) {
            k_[skip][c] = 0;
            continue;
          }
          const int j = c - (c > skip ? 1 : 0);  // c's place among mask's columns
          const bool minus = ((4 + j) % 2 != 0) != (skip % 2 != 0);
          const double m = value_[4][mask & ~(1 << c)];
          k_[skip][c] = minus ? -m : m;
        }
      }
      k_valid_ = true;
    }
    bool decided = false;
    for (int skip = 0; skip < 6; ++skip) {
      double v = 0;
      for (int c = 0; c < 6; ++c) v += k_[skip][c] * r.v[c];
      kernel_[skip] = v;
      decided = decided || std::fabs(v) > bound;
    }
    if (decided) return true;
    exact_to(5);
    for (const int mask : column_masks().of_size[5])
      if (minor_[5][mask] != 0) return true;
    return false;
  }

  // Makes minor_[1..L] exact for the rows chosen now.
  void exact_to(int L) {
    for (int l = exact_level_ + 1; l <= L; ++l) {
      const Vec6<Int>& r = a_[static_cast<size_t>(chosen_[l])];
      for (const int mask : column_masks().of_size[l]) {
        Int& out = minor_[l][mask];
        if (l == 1) {
          out = r[__builtin_ctz(static_cast<unsigned>(mask))];
          continue;
        }
        out = 0;
        int j = 0;
        for (int c = 0; c < 6; ++c) {
          if (!(mask & (1 << c))) continue;
          const Int& sub = minor_[l - 1][mask & ~(1 << c)];
          if (sub != 0 && r[c] != 0) {
            if ((l - 1 + j) % 2 == 0) mpz_addmul(out.get_mpz_t(), r[c].get_mpz_t(), sub.get_mpz_t());
            else mpz_submul(out.get_mpz_t(), r[c].get_mpz_t(), sub.get_mpz_t());
          }
          ++j;
        }
      }
    }
    if (L > exact_level_) exact_level_ = L;
  }

  // The kernel of the five chosen rows: v_j = (-1)^j minor[5][all but j].
  Vec6<Int> kernel() {
    exact_to(5);
    Vec6<Int> v;
    for (int skip = 0; skip < 6; ++skip) {
      const Int& d = minor_[5][63 & ~(1 << skip)];
      if (skip % 2 == 0) mpz_set(v[skip].get_mpz_t(), d.get_mpz_t());
      else mpz_neg(v[skip].get_mpz_t(), d.get_mpz_t());
    }
    return v;
  }

  // extreme_rays' test of one candidate: every row's sign, the first
  // conflict rejects it; signs from the filter where it decides them.
  void visit() {
    const double* v = kernel_;
    const bool filtered = approx_ok_[5];
    bool have_exact = false;
    Vec6<Int> exact;
    int s = 0;
    // Rows in any order give the same outcome (a ray: no two opposite
    // signs; its orientation: the sign they share). The row that last
    // refuted a candidate goes first: it often refutes the next one too.
    for (size_t at = 0; at < order_.size(); ++at) {
      const size_t row = order_[at];
      // The five chosen rows: c . v is a determinant with a repeated row, 0.
      if (row == static_cast<size_t>(chosen_[5]) || row == static_cast<size_t>(chosen_[4]) ||
          row == static_cast<size_t>(chosen_[3]) || row == static_cast<size_t>(chosen_[2]) ||
          row == static_cast<size_t>(chosen_[1]))
        continue;
      const Approx6& c = approx_[row];
      int t = 2;
      if (filtered && c.ok) {
        double sum = 0;
        for (int q = 0; q < 6; ++q) sum += c.v[q] * v[q];
        t = SignFilter::sign(sum, norm_[row] * scale_[5]);
      }
      if (t == 2) {
        if (!have_exact) exact = kernel(), have_exact = true;
        t = sign_of_product(a_[row], exact);
      }
      if (t == 0) continue;
      if (s == 0) {
        s = t;
      } else if (t != s) {  // not a ray of the cone
        std::rotate(order_.begin(), order_.begin() + static_cast<std::ptrdiff_t>(at),
                    order_.begin() + static_cast<std::ptrdiff_t>(at) + 1);
        return;
      }
    }
    Vec6<Int> ray = have_exact ? std::move(exact) : kernel();
    if (s < 0)
      for (auto& x : ray) mpz_neg(x.get_mpz_t(), x.get_mpz_t());
    make_primitive(ray);
    rays_.insert(std::move(ray));
  }

  const std::vector<Vec6<Int>>& a_;
  WorkBudget& budget_;
  std::vector<Approx6> approx_;
  int chosen_[6] = {0, 0, 0, 0, 0, 0};  // chosen_[L]: the row of level L
  std::vector<double> norm_;   // each row's 1-norm, in doubles
  std::vector<size_t> order_;  // the order visit() tests the rows in
  double value_[6][64] = {}, scale_[6] = {};
  double k_[6][6] = {}, kernel_[6] = {};  // level 5: v = K r, and the candidate v
  bool k_valid_ = false;                  // K is for the four rows chosen now  // scale_[L]: the chosen rows' norms' product
  bool approx_ok_[6] = {true, true, true, true, true, true};
  Int minor_[6][64];
  int exact_level_ = 0;  // minor_[1..exact_level_] hold the chosen rows' minors
  std::set<Vec6<Int>> rays_;
};

}  // namespace

std::vector<Vec6<Int>> extreme_rays(const std::vector<Vec6<Int>>& a, WorkBudget& budget) {
  return Rays(a, budget).run();
}

}  // namespace psp::check
