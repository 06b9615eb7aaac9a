// The checker's reader of text files: lines split into tokens, '#' comments,
// errors that name the file and line. Shared by the tree, certificate and
// cone readers; independent of the solver.
#pragma once

#include "exact/core/numbers.hpp"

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

// Lines of a text stream, split into tokens, with their numbers. Hostile
// input is bounded here: a line longer than kMaxLine bytes or a NUL byte
// (binary data, /dev/zero) is rejected as soon as it is met, so memory
// never grows past one line (docs/trust-base.md).
class Lines {
 public:
  static constexpr size_t kMaxLine = size_t{1} << 22;  // 4 MiB
  Lines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
  // The next non-empty, non-comment line; false at the end of the stream.
  bool next(std::vector<std::string>& tokens) {
    std::string raw;
    while (read_line(raw)) {
      if (auto h = raw.find('#'); h != std::string::npos) raw.erase(h);
      std::istringstream words(raw);
      tokens.clear();
      std::string w;
      while (words >> w) tokens.push_back(w);
      if (!tokens.empty()) return true;
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw Reject{name_ + ":" + std::to_string(replay_ ? replay_ : number_) + ": " + what};
  }
  [[noreturn]] void malformed(const std::string& what) const {
    throw Reject{name_ + ":" + std::to_string(replay_ ? replay_ : number_) + ": " + what, true};
  }
  // Errors about a fact read earlier name that fact's line.
  void replaying(long line) { replay_ = line; }
  void expect(std::vector<std::string>& tokens, const std::string& keyword, size_t count) {
    if (!next(tokens)) malformed("file ends; expected '" + keyword + "'");
    if (tokens[0] != keyword) malformed("expected '" + keyword + "', found '" + tokens[0] + "'");
    if (tokens.size() != count)
      malformed("'" + keyword + "' needs " + std::to_string(count - 1) + " values, found " +
           std::to_string(tokens.size() - 1));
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
  long number() const { return number_; }
  // Bytes read so far (the certificate's size, for the work budget).
  std::int64_t bytes() const { return bytes_; }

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

  std::istream& in_;
  std::string name_;
  long number_ = 0, replay_ = 0;
  std::int64_t bytes_ = 0;
};

}  // namespace psp::check
