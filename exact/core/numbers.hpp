// Exact number types of the project and their text form.
//
// Every sign the exact build decides is a sign of an Int or a Rat below; the
// floating-point build (issue 5) instantiates the same templates with double.
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace psp {

using Int = mpz_class;
using Rat = mpq_class;

inline int sign(const Int& x) { return sgn(x); }
inline int sign(const Rat& x) { return sgn(x); }
inline int sign(double x) { return (x > 0) - (x < 0); }

// Result of parsing one number written in a scene file or on the command line.
struct ParsedRational {
  bool ok = false;
  Rat value;
  std::string error;  // what is wrong, when !ok
};

// Parses an exact rational: an integer ("-12"), a decimal with optional
// exponent ("0.1", "-2.5e-3", ".5") or a fraction "p/q" (q != 0, both
// integers, optional sign on p). A decimal is read exactly: "0.1" is 1/10.
ParsedRational parse_rational(std::string_view text);

std::string to_string(const Int& x);
std::string to_string(const Rat& x);  // "p/q" or "p" when integral

// GMP cannot report a failed allocation to its caller: its memory functions
// must neither return on failure nor throw (GMP manual, "Custom
// Allocation"). This installs GMP memory functions (malloc, realloc, free,
// so blocks GMP allocated before are freed alike: safe at any time) that
// call on_failure(bytes) when the allocation of `bytes` fails. The handler
// must not return; it may _exit. With on_failure == nullptr -- and if a
// handler returns after all -- the default runs: it writes "psp: out of
// memory (GMP needed N bytes)" to stderr with write(2) (no allocation) and
// ends the process with _exit(kOutOfMemoryExit). Nothing is flushed or
// unwound: output written through atomic_file is never half-visible, and the
// caller sees exit status 3. (A number too large for GMP's own size fields
// still makes GMP abort: "gmp: overflow in mpz type".)
constexpr int kOutOfMemoryExit = 3;
void install_gmp_allocation_guard(void (*on_failure)(std::size_t bytes) = nullptr);
// The default handler above (for tests, and for handlers that add to it).
[[noreturn]] void gmp_out_of_memory(std::size_t bytes);

// Nearest double (for display and the float build only, never for a sign).
inline double to_double(const Rat& x) { return x.get_d(); }
inline double to_double(const Int& x) { return x.get_d(); }

}  // namespace psp
