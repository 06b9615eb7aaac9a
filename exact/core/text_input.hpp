// The buffered input the scene readers share: lines of text (with the
// input limits of scene.hpp), whitespace tokens, exact numbers, and raw
// bytes for binary PLY. Only the current line (or a few bytes) is held.
#pragma once

#include "exact/core/query_hints.hpp"
#include "exact/core/scene.hpp"

#include <cstdint>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace psp::text {

bool is_space(char c);

// Lines or bytes of an in-memory text or a stream. A line is returned
// without its '\n' (and a '\r' before it); a line longer than
// kMaxSceneLineBytes is an InputError naming it.
class LineReader {
 public:
  LineReader(const std::string& name, std::string_view text) : name_(name), text_(text) {}
  LineReader(const std::string& name, std::istream& in) : name_(name), in_(&in) {
    buf_.resize(std::size_t{1} << 20);
  }

  // The next line; false at the end.
  bool next(std::string_view& line);
  // Up to n bytes from the current place (fewer only at the end of the
  // input); the view lives until the next call. n must be at most 1 MiB.
  std::string_view bytes(std::size_t n);
  // The same bytes without consuming them (to tell a format by its start).
  std::string_view peek(std::size_t n);
  int number() const { return number_; }  // lines read so far
  std::uint64_t offset() const;           // bytes consumed so far

 private:
  std::string_view take(const char* p, std::size_t n);
  void fill();  // keeps the unread part, reads more after it
  [[noreturn]] void too_long(int line) const;
  const std::string& name_;
  std::string_view text_;
  std::istream* in_ = nullptr;
  std::string buf_;
  std::size_t pos_ = 0, end_ = 0;
  std::uint64_t base_ = 0;  // offset in the stream of buf_[0]
  bool eof_ = false;
  int number_ = 0;
};

// The tokens of the next line that has any ('#' starts a comment); the psp
// comments ("psp-window:", "psp-source:", "psp-target:", "psp-objects:")
// are read into `hints` (query_hints.hpp's hint_comment).
class Tokens {
 public:
  Tokens(const std::string& name, LineReader& lines, FileHints& hints)
      : name_(name), lines_(lines), hints_(hints) {}

  bool next();  // false at the end of the input
  // The next call of next() gives the current tokens again (they stay
  // valid: the line reader has not moved on).
  void unget() { unread_ = !tokens.empty(); }
  std::vector<std::string_view> tokens;  // views into the current line
  int line = 0;                          // its number

 private:
  const std::string& name_;
  LineReader& lines_;
  FileHints& hints_;
  bool unread_ = false;
};

// Splits a line at whitespace.
void split(std::string_view raw, std::vector<std::string_view>& out);

// Reads "psp-window: x0,y0,x1,y1,z" out of a comment into hint (throws an
// InputError naming the line when it does not parse); no tag, no change.
void window_comment(const std::string& name, int line, std::string_view comment,
                    std::optional<std::string>& hint);

// Exact numbers of a line, with the number length limit.
void check_length(const std::string& name, int line, std::string_view token, std::string_view what,
                  std::string_view suffix = {});
Rat coordinate(const std::string& name, int line, std::string_view token, const char* axis);
long count(const std::string& name, int line, std::string_view token, const char* what);

}  // namespace psp::text
