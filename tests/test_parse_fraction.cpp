// parse_rational's fast paths (issue 12: a certificate's scene.off writes
// every coordinate as p/q or an integer, and the checker reads them all):
// the same accepted values and the same errors as the general parser, kept
// here as the reference -- on fractions, malformed numbers, signs, zero
// denominators, huge exponents and integers past a long.
#include "exact/core/numbers.hpp"
#include "exact/core/scene.hpp"
#include "exact/core/text_input.hpp"

#include <catch2/catch.hpp>

#include <random>

using namespace psp;

namespace {

bool digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

bool integer(std::string_view s, Int& out) {
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (!digits(s)) return false;
  out.set_str(std::string(s), 10);
  if (negative) out = -out;
  return true;
}

// The general parser before the fast paths (numbers.cpp as it was).
ParsedRational reference(std::string_view text) {
  ParsedRational r;
  if (text.empty()) {
    r.error = "empty number";
    return r;
  }
  const std::string shown(text);
  if (auto slash = text.find('/'); slash != std::string_view::npos) {
    Int p, q;
    std::string_view den = text.substr(slash + 1);
    if (!integer(text.substr(0, slash), p) || !digits(den)) {
      r.error = "'" + shown + "' is not a fraction p/q of integers";
      return r;
    }
    q.set_str(std::string(den), 10);
    if (q == 0) {
      r.error = "'" + shown + "' has a zero denominator";
      return r;
    }
    r.value = Rat(p, q);
    r.value.canonicalize();
    r.ok = true;
    return r;
  }
  std::string_view s = text;
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  long exponent = 0;
  if (auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    Int ex;
    if (!integer(s.substr(e + 1), ex) || !ex.fits_slong_p() || ex > 100000 || ex < -100000) {
      r.error = "'" + shown + "' has a malformed or huge exponent";
      return r;
    }
    exponent = ex.get_si();
    s = s.substr(0, e);
  }
  std::string_view whole = s, frac;
  if (auto dot = s.find('.'); dot != std::string_view::npos) {
    whole = s.substr(0, dot);
    frac = s.substr(dot + 1);
  }
  if ((whole.empty() && frac.empty()) || (!whole.empty() && !digits(whole)) || (!frac.empty() && !digits(frac))) {
    r.error = "'" + shown + "' is not a number (integer, decimal or p/q)";
    return r;
  }
  Int mantissa;
  mantissa.set_str(std::string(whole) + std::string(frac), 10);
  if (negative) mantissa = -mantissa;
  const long scale = exponent - static_cast<long>(frac.size());
  Int ten;
  mpz_ui_pow_ui(ten.get_mpz_t(), 10, static_cast<unsigned long>(scale >= 0 ? scale : -scale));
  r.value = scale >= 0 ? Rat(mantissa * ten) : Rat(mantissa, ten);
  r.value.canonicalize();
  r.ok = true;
  return r;
}

void same(const std::string& s) {
  const ParsedRational got = parse_rational(s), want = reference(s);
  CAPTURE(s);
  REQUIRE(got.ok == want.ok);
  CHECK(got.error == want.error);
  if (got.ok) {
    CHECK(got.value == want.value);
    // Canonical: the same numerator and denominator, not just equal.
    CHECK(got.value.get_num() == want.value.get_num());
    CHECK(got.value.get_den() == want.value.get_den());
  }
}

}  // namespace

TEST_CASE("parse_rational: fractions and integers as the general parser reads them", "[numbers][parse]") {
  for (const char* s :
       {"0", "-0", "+0", "1/2", "2/4", "-2/4", "+2/4", "-0/5", "0/7", "7/1", "1/0", "-1/0", "0/0", "1/00", "3/+6",
        "3/-6", "+-3/6", "--1/2", "/5", "5/", "/", "1//2", "1/2/3", "01/02", "145187/1000000", "-13/512",
        "999999999999999999/999999999999999998", "-999999999999999999/3", "1000000000000000000/3",
        "3/1000000000000000000", "9223372036854775807/2", "-9223372036854775808/2", "99999999999999999999/10",
        "1/99999999999999999999", "1.5/2", "1e3/2", "1/2e3", " 1/2", "1/2 ", "a/b", "1/b", "١/2", "1e100001",
        "1e-100001", "1e100000", "2.5e-3", ".5", "5.", ".", "e5", "1e", "1e+", "-", "+", "", "123456789012345678",
        "1234567890123456789", "-1234567890123456789012345678901234567890", "0x10", "1_000"})
    same(s);
}

TEST_CASE("parse_rational: random strings of number characters", "[numbers][parse]") {
  std::mt19937 rng(3);
  const std::string alphabet = "0123456789000///--++..eE";
  for (int i = 0; i < 20000; ++i) {
    std::string s;
    const int n = 1 + static_cast<int>(rng() % 24);
    for (int k = 0; k < n; ++k) s += alphabet[rng() % alphabet.size()];
    same(s);
  }
  // Well-formed fractions of every length around the fast path's 18 digits.
  for (int i = 0; i < 5000; ++i) {
    std::string p = rng() % 3 == 0 ? "-" : rng() % 5 == 0 ? "+" : "", q;
    const int np = 1 + static_cast<int>(rng() % 21), nq = 1 + static_cast<int>(rng() % 21);
    for (int k = 0; k < np; ++k) p += static_cast<char>('0' + rng() % 10);
    for (int k = 0; k < nq; ++k) q += static_cast<char>('0' + (rng() % 4 == 0 ? 0 : rng() % 10));
    same(p + "/" + q);
  }
}

TEST_CASE("text::count: plain digits read directly, the rest as before", "[numbers][parse]") {
  // What count() accepted before its fast path: parse_rational's value when
  // it is a non-negative integer that fits a long, else the error.
  auto reference = [](const std::string& s) -> std::pair<bool, long> {
    const ParsedRational r = parse_rational(s);
    if (!r.ok || r.value.get_den() != 1 || r.value < 0 || !r.value.get_num().fits_slong_p()) return {false, 0};
    return {true, r.value.get_num().get_si()};
  };
  std::mt19937 rng(4);
  std::vector<std::string> cases = {"0", "7", "007", "-0", "+0", "+5", "-5", "5/1", "10/2", "1e2", "3.0", "1.5", "",
                                    "123456789012345678", "999999999999999999", "1234567890123456789",
                                    "9223372036854775807", "9223372036854775808", "x", "1 ", "0x1"};
  const std::string alphabet = "0123456789+-/.e";
  for (int i = 0; i < 5000; ++i) {
    std::string s;
    const int n = 1 + static_cast<int>(rng() % 22);
    for (int k = 0; k < n; ++k) s += alphabet[rng() % (i % 2 ? 10 : alphabet.size())];
    cases.push_back(s);
  }
  for (const std::string& s : cases) {
    CAPTURE(s);
    const auto want = reference(s);
    bool ok = true;
    long got = 0;
    try {
      got = text::count("f", 1, s, "face vertex count");
    } catch (const InputError& e) {
      ok = false;
      CHECK(std::string(e.what()).find("face vertex count '" + s + "' is not a non-negative integer") !=
            std::string::npos);
    }
    CHECK(ok == want.first);
    if (ok) CHECK(got == want.second);
  }
}
