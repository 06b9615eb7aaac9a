// The checker's reader of text files: lines split into tokens, '#' comments,
// errors that name the file and line. Shared by the tree, certificate and
// cone readers; independent of the solver.
#pragma once

#include "exact/numbers.hpp"

#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace psp::check {

struct Reject {
  std::string what;
};

// Lines of a text stream, split into tokens, with their numbers.
class Lines {
 public:
  Lines(std::istream& in, std::string name) : in_(in), name_(std::move(name)) {}
  // The next non-empty, non-comment line; false at the end of the stream.
  bool next(std::vector<std::string>& tokens) {
    std::string raw;
    while (std::getline(in_, raw)) {
      ++number_;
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
  // Errors about a fact read earlier name that fact's line.
  void replaying(int line) { replay_ = line; }
  void expect(std::vector<std::string>& tokens, const std::string& keyword, size_t count) {
    if (!next(tokens)) fail("file ends; expected '" + keyword + "'");
    if (tokens[0] != keyword) fail("expected '" + keyword + "', found '" + tokens[0] + "'");
    if (tokens.size() != count)
      fail("'" + keyword + "' needs " + std::to_string(count - 1) + " values, found " +
           std::to_string(tokens.size() - 1));
  }
  Int integer(const std::string& s) const {
    size_t i = (s[0] == '-' || s[0] == '+') ? 1 : 0;
    if (i == s.size() || s.find_first_not_of("0123456789", i) != std::string::npos)
      fail("'" + s + "' is not an integer");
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
    if (!r.ok) fail(r.error);
    return r.value;
  }
  int number() const { return number_; }

 private:
  std::istream& in_;
  std::string name_;
  int number_ = 0, replay_ = 0;
};

}  // namespace psp::check
