// The checker's reader of text files: lines split into tokens, '#' comments,
// errors that name the file and line. Shared by the tree, certificate and
// cone readers; independent of the solver.
#pragma once

#include "exact/core/numbers.hpp"

#include <algorithm>
#include <cstdint>
#include <istream>
#include <streambuf>
#include <sstream>
#include <string>
#include <vector>

namespace psp::check {

// A rejection. `malformed`: the file is not in the format at all (a syntax
// error, a bad number, binary data) -- exit 2 --, as opposed to a
// well-formed claim that is refuted or not proven -- exit 1.
struct Reject {
  std::string what;
  bool malformed = false;
};

// Where a fact was read -- the file's name and line -- with what the rules
// need to parse its values and reject it there. Copied with a fact that is
// checked later or on another thread (fact_pool.hpp), it still names that
// fact's line.
class Site {
 public:
  explicit Site(std::string name) : name_(std::move(name)) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw Reject{name_ + ":" + std::to_string(replay_ ? replay_ : number_) + ": " + what};
  }
  [[noreturn]] void malformed(const std::string& what) const {
    throw Reject{name_ + ":" + std::to_string(replay_ ? replay_ : number_) + ": " + what, true};
  }
  Int integer(const std::string& s) const {
    size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
    if (i == s.size() || s.find_first_not_of("0123456789", i) != std::string::npos)
      malformed("'" + s + "' is not an integer");
    Int v;
    v.set_str(s[0] == '+' ? s.substr(1) : s, 10);  // base 10: "010" is ten, not octal eight
    return v;
  }
  long small(const std::string& s, long lo, long hi) const {
    const Int v = integer(s);
    if (!v.fits_slong_p() || v < lo || v > hi)
      fail("'" + s + "' is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v.get_si();
  }
  Rat rational(const std::string& s) const {
    auto r = parse_rational(s);
    if (!r.ok) malformed(r.error);
    return r.value;
  }
  // Errors about a fact read earlier name that fact's line.
  void replaying(long line) { replay_ = line; }
  long number() const { return number_; }

 protected:
  std::string name_;
  long number_ = 0, replay_ = 0;
};

// Lines of a text stream, split into tokens, with their numbers. Hostile
// input is bounded here: a line longer than kMaxLine bytes or a NUL byte
// (binary data, /dev/zero) is rejected as soon as it is met, so memory
// never grows past one line (docs/trust-base.md).
class Lines : public Site {
 public:
  static constexpr size_t kMaxLine = size_t{1} << 22;  // 4 MiB
  Lines(std::istream& in, std::string name) : Site(std::move(name)), in_(in) {}
  // The next non-empty, non-comment line; false at the end of the stream.
  // Words split at the C locale's white space, as `>>` splits them; the
  // strings of `tokens` are reused (reading is the serial part of a check).
  bool next(std::vector<std::string>& tokens) {
    while (read_line(raw_)) {
      const size_t end = std::min(raw_.find('#'), raw_.size());
      size_t n = 0;
      for (size_t i = 0; i < end;) {
        if (blank(raw_[i])) {
          ++i;
          continue;
        }
        size_t j = i;
        while (j < end && !blank(raw_[j])) ++j;
        if (n == tokens.size()) tokens.emplace_back();
        tokens[n++].assign(raw_, i, j - i);
        i = j;
      }
      tokens.resize(n);
      if (n > 0) return true;
    }
    return false;
  }
  void expect(std::vector<std::string>& tokens, const std::string& keyword, size_t count) {
    if (!next(tokens)) malformed("file ends; expected '" + keyword + "'");
    if (tokens[0] != keyword) malformed("expected '" + keyword + "', found '" + tokens[0] + "'");
    if (tokens.size() != count)
      malformed("'" + keyword + "' needs " + std::to_string(count - 1) + " values, found " +
           std::to_string(tokens.size() - 1));
  }
  // Bytes read so far (the certificate's size, for the work budget).
  std::int64_t bytes() const { return bytes_; }
  // The current line, to check its fact later.
  Site here() const { return Site(*this); }

 private:
  bool read_line(std::string& out) {
    out.clear();
    std::streambuf* sb = in_.rdbuf();
    if (!sb) return false;
    int c = sb->sbumpc();
    if (c == std::char_traits<char>::eof()) return false;
    ++number_;
    for (; c != std::char_traits<char>::eof() && c != '\n'; c = sb->sbumpc()) {
      ++bytes_;
      if (c == 0) malformed("a NUL byte: this is not a text file");
      if (out.size() >= kMaxLine) malformed("a line longer than " + std::to_string(kMaxLine) + " bytes");
      out.push_back(static_cast<char>(c));
    }
    if (c == '\n') ++bytes_;
    if (!out.empty() && out.back() == '\r') out.pop_back();
    return true;
  }

  static bool blank(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }  // \t \n \v \f \r

  std::istream& in_;
  std::string raw_;
  std::int64_t bytes_ = 0;
};

}  // namespace psp::check
