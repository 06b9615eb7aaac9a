#include "exact/core/numbers.hpp"

#include <unistd.h>

#include <atomic>
#include <cctype>
#include <numeric>
#include <cstdlib>

namespace psp {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

// "[+-]digits" -> Int; false when not of that form.
bool parse_integer(std::string_view s, Int& out) {
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (!all_digits(s)) return false;
  out.set_str(std::string(s), 10);
  if (negative) out = -out;
  return true;
}

Int power_of_ten(unsigned long e) {
  Int p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, e);
  return p;
}

// "[+-]digits" with at most 18 digits: fits a long, no allocation.
bool small_integer(std::string_view s, long& out) {
  size_t i = 0;
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    i = 1;
  }
  if (s.size() == i || s.size() - i > 18) return false;
  long v = 0;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  out = negative ? -v : v;
  return true;
}

// "p/q" with p "[+-]digits" and q "digits", each at most 18 digits, q != 0:
// reduced in longs (a certificate's scene.off writes every coordinate so),
// the same canonical value as Rat(p, q).canonicalize(). Anything else, a
// zero denominator included, is left to the general path and its errors.
bool small_fraction(std::string_view s, Rat& out) {
  const size_t slash = s.find('/');
  if (slash == std::string_view::npos) return false;
  const std::string_view den = s.substr(slash + 1);
  long p = 0, q = 0;
  if (den.empty() || den[0] < '0' || den[0] > '9') return false;  // no sign on q
  if (!small_integer(s.substr(0, slash), p) || !small_integer(den, q) || q == 0) return false;
  const long a = std::gcd(p, q);  // >= 1 as q != 0; |p| < 10^18: no overflow
  mpz_set_si(mpq_numref(out.get_mpq_t()), p / a);
  mpz_set_si(mpq_denref(out.get_mpq_t()), q / a);
  return true;
}

}  // namespace

ParsedRational parse_rational(std::string_view text) {
  ParsedRational r;
  if (text.empty()) {
    r.error = "empty number";
    return r;
  }
  if (long v = 0; small_integer(text, v)) {  // the common case of a scene file
    r.value = v;
    r.ok = true;
    return r;
  }
  if (small_fraction(text, r.value)) {
    r.ok = true;
    return r;
  }
  const std::string shown(text);
  if (auto slash = text.find('/'); slash != std::string_view::npos) {
    Int p, q;
    std::string_view den = text.substr(slash + 1);
    if (!parse_integer(text.substr(0, slash), p) || !all_digits(den)) {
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
  // Decimal: [sign] digits [. digits] [(e|E) [sign] digits]
  std::string_view s = text;
  bool negative = false;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  long exponent = 0;
  if (auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    Int ex;
    if (!parse_integer(s.substr(e + 1), ex) || !ex.fits_slong_p() ||
        ex > 100000 || ex < -100000) {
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
  if ((whole.empty() && frac.empty()) || (!whole.empty() && !all_digits(whole)) ||
      (!frac.empty() && !all_digits(frac))) {
    r.error = "'" + shown + "' is not a number (integer, decimal or p/q)";
    return r;
  }
  Int mantissa;
  mantissa.set_str(std::string(whole) + std::string(frac), 10);
  if (negative) mantissa = -mantissa;
  long scale = exponent - static_cast<long>(frac.size());
  if (scale >= 0)
    r.value = Rat(mantissa * power_of_ten(static_cast<unsigned long>(scale)));
  else
    r.value = Rat(mantissa, power_of_ten(static_cast<unsigned long>(-scale)));
  r.value.canonicalize();
  r.ok = true;
  return r;
}

std::string to_string(const Int& x) { return x.get_str(); }

std::string to_string(const Rat& x) {
  if (x.get_den() == 1) return x.get_num().get_str();
  return x.get_str();
}

namespace {

std::atomic<void (*)(std::size_t)> gmp_failure_handler{nullptr};

[[noreturn]] void allocation_failed(std::size_t bytes) {
  if (auto* handler = gmp_failure_handler.load()) handler(bytes);
  gmp_out_of_memory(bytes);  // no handler, or it returned
}

void* guarded_allocate(std::size_t n) {
  void* p = std::malloc(n ? n : 1);
  if (!p) allocation_failed(n);
  return p;
}

void* guarded_reallocate(void* old, std::size_t /*old_size*/, std::size_t n) {
  void* p = std::realloc(old, n ? n : 1);
  if (!p) allocation_failed(n);
  return p;
}

void guarded_free(void* p, std::size_t /*size*/) { std::free(p); }

}  // namespace

void gmp_out_of_memory(std::size_t bytes) {
  // Formatted by hand into a fixed buffer: the heap is what just failed.
  char buf[96];
  const char head[] = "psp: out of memory (GMP needed ";
  const char tail[] = " bytes)\n";
  size_t at = 0;
  for (const char* c = head; *c; ++c) buf[at++] = *c;
  char digits[24];
  int nd = 0;
  do {
    digits[nd++] = static_cast<char>('0' + bytes % 10);
    bytes /= 10;
  } while (bytes > 0);
  while (nd > 0) buf[at++] = digits[--nd];
  for (const char* c = tail; *c; ++c) buf[at++] = *c;
  for (size_t done = 0; done < at;) {
    const ssize_t w = ::write(2, buf + done, at - done);
    if (w <= 0) break;
    done += static_cast<size_t>(w);
  }
  ::_exit(kOutOfMemoryExit);
}

void install_gmp_allocation_guard(void (*on_failure)(std::size_t bytes)) {
  gmp_failure_handler.store(on_failure);
  mp_set_memory_functions(guarded_allocate, guarded_reallocate, guarded_free);
}

}  // namespace psp
