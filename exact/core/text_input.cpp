#include "exact/core/text_input.hpp"

#include "exact/core/window.hpp"

#include <algorithm>
#include <cstring>

namespace psp::text {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

bool LineReader::next(std::string_view& line) {
  if (!in_) {
    if (pos_ >= text_.size()) return false;
    const size_t nl = text_.find('\n', pos_);
    const size_t stop = nl == std::string_view::npos ? text_.size() : nl;
    line = take(text_.data() + pos_, stop - pos_);
    pos_ = nl == std::string_view::npos ? text_.size() : nl + 1;
    return true;
  }
  size_t scanned = pos_;
  for (;;) {
    const void* nl = std::memchr(buf_.data() + scanned, '\n', end_ - scanned);
    if (nl) {
      const size_t at = static_cast<size_t>(static_cast<const char*>(nl) - buf_.data());
      line = take(buf_.data() + pos_, at - pos_);
      pos_ = at + 1;
      return true;
    }
    if (end_ - pos_ > kMaxSceneLineBytes) too_long(number_ + 1);
    if (eof_) {
      if (pos_ == end_) return false;
      line = take(buf_.data() + pos_, end_ - pos_);
      pos_ = end_;
      return true;
    }
    scanned = end_ - pos_;  // fill() moves the unread part to the front
    fill();
  }
}

void LineReader::fill() {
  if (pos_ > 0) {
    std::memmove(&buf_[0], buf_.data() + pos_, end_ - pos_);
    end_ -= pos_;
    base_ += pos_;
    pos_ = 0;
  }
  if (end_ == buf_.size()) buf_.resize(std::min(2 * buf_.size(), kMaxSceneLineBytes + 2));
  in_->read(&buf_[end_], static_cast<std::streamsize>(buf_.size() - end_));
  const auto got = static_cast<size_t>(in_->gcount());
  end_ += got;
  if (in_->bad()) throw InputError(name_, number_ + 1, "read error");
  if (got == 0 || in_->eof()) eof_ = true;
}

std::string_view LineReader::bytes(std::size_t n) {
  if (!in_) {
    const size_t k = std::min(n, text_.size() - std::min(pos_, text_.size()));
    const std::string_view out = text_.substr(pos_, k);
    pos_ += k;
    return out;
  }
  while (end_ - pos_ < n && !eof_) fill();
  const size_t k = std::min(n, end_ - pos_);
  const std::string_view out(buf_.data() + pos_, k);
  pos_ += k;
  return out;
}

std::string_view LineReader::peek(std::size_t n) {
  if (!in_) return text_.substr(std::min(pos_, text_.size()), n);
  while (end_ - pos_ < n && !eof_) fill();
  return std::string_view(buf_.data() + pos_, std::min(n, end_ - pos_));
}

std::uint64_t LineReader::offset() const { return in_ ? base_ + pos_ : pos_; }

std::string_view LineReader::take(const char* p, size_t n) {
  ++number_;
  if (n > kMaxSceneLineBytes) too_long(number_);
  if (n > 0 && p[n - 1] == '\r') --n;
  return std::string_view(p, n);
}

void LineReader::too_long(int line) const {
  throw InputError(name_, line,
                   "the line is longer than the limit of " + std::to_string(kMaxSceneLineBytes) +
                       " bytes (16 MiB)");
}

void split(std::string_view raw, std::vector<std::string_view>& out) {
  out.clear();
  size_t i = 0;
  while (i < raw.size()) {
    while (i < raw.size() && is_space(raw[i])) ++i;
    const size_t start = i;
    while (i < raw.size() && !is_space(raw[i])) ++i;
    if (i > start) out.push_back(raw.substr(start, i - start));
  }
}

void window_comment(const std::string& name, int line, std::string_view comment,
                    std::optional<std::string>& hint) {
  static constexpr std::string_view tag = "psp-window:";
  const size_t t = comment.find(tag);
  if (t == std::string_view::npos) return;
  std::string_view rest = comment.substr(t + tag.size());
  size_t i = 0;
  while (i < rest.size() && is_space(rest[i])) ++i;
  size_t j = i;
  while (j < rest.size() && !is_space(rest[j])) ++j;
  hint = std::string(rest.substr(i, j - i));
  try {
    parse_window(*hint);
  } catch (const std::invalid_argument& e) {
    throw InputError(name, line, std::string("psp-window comment: ") + e.what());
  }
}

bool Tokens::next() {
  if (unread_) {
    unread_ = false;
    return true;
  }
  std::string_view raw;
  while (lines_.next(raw)) {
    if (const size_t hash = raw.find('#'); hash != std::string_view::npos) {
      hint_comment(name_, lines_.number(), raw.substr(hash + 1), hints_);
      raw = raw.substr(0, hash);
    }
    split(raw, tokens);
    if (!tokens.empty()) {
      line = lines_.number();
      return true;
    }
  }
  return false;
}

// The message is built only for a token past the limit (every coordinate
// and index of a file passes here).
void check_length(const std::string& name, int line, std::string_view token, std::string_view what,
                  std::string_view suffix) {
  if (token.size() > kMaxNumberChars)
    throw InputError(name, line, std::string(what) + std::string(suffix) + ": the number has " +
                                     std::to_string(token.size()) + " characters, more than the limit of " +
                                     std::to_string(kMaxNumberChars));
}

Rat coordinate(const std::string& name, int line, std::string_view token, const char* axis) {
  check_length(name, line, token, axis, " coordinate");
  auto r = parse_rational(token);
  if (!r.ok) throw InputError(name, line, std::string(axis) + " coordinate: " + r.error);
  return std::move(r.value);
}

long count(const std::string& name, int line, std::string_view token, const char* what) {
  check_length(name, line, token, what);
  // 1 to 18 plain digits (a face's indices): the value parse_rational would
  // give, without making a rational; anything else takes the general path.
  if (!token.empty() && token.size() <= 18) {
    long v = 0;
    size_t i = 0;
    for (; i < token.size() && token[i] >= '0' && token[i] <= '9'; ++i) v = v * 10 + (token[i] - '0');
    if (i == token.size()) return v;
  }
  auto r = parse_rational(token);
  if (!r.ok || r.value.get_den() != 1 || r.value < 0 || !r.value.get_num().fits_slong_p())
    throw InputError(name, line, std::string(what) + " '" + std::string(token) +
                                     "' is not a non-negative integer");
  return r.value.get_num().get_si();
}

}  // namespace psp::text
