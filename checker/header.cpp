#include "checker/header.hpp"

#include <stdexcept>
#include <vector>

namespace psp::check {

namespace {

Header window_header(Lines& in, const std::vector<std::string>& tok) {
  if (tok.size() != 6) in.malformed("'window' needs 5 values, found " + std::to_string(tok.size() - 1));
  const Window w{in.rational(tok[1]), in.rational(tok[2]), in.rational(tok[3]), in.rational(tok[4]),
                 in.rational(tok[5])};
  if (!(w.x0 < w.x1) || !(w.y0 < w.y1)) in.fail("empty window");
  return {source_of(w), w};
}

Point3 corner(Lines& in, const std::string& text, long i) {
  std::vector<std::string> parts;
  size_t from = 0;
  for (;;) {
    const size_t comma = text.find(',', from);
    parts.push_back(text.substr(from, comma == std::string::npos ? std::string::npos : comma - from));
    if (comma == std::string::npos || parts.size() > 3) break;
    from = comma + 1;
  }
  if (parts.size() != 3)
    in.malformed("source corner " + std::to_string(i) + " '" + text.substr(0, 64) + "' must be x,y,z");
  for (const auto& p : parts)
    if (p.empty()) in.malformed("source corner " + std::to_string(i) + " has an empty coordinate");
  return {in.rational(parts[0]), in.rational(parts[1]), in.rational(parts[2])};
}

Header source_header(Lines& in, const std::vector<std::string>& tok) {
  if (tok.size() < 2) in.malformed("'source' needs a corner count and the corners");
  const long k = in.small(tok[1], 3, kMaxCorners);
  if (static_cast<long>(tok.size()) != 2 + k)
    in.malformed("'source " + tok[1] + "' lists " + std::to_string(tok.size() - 2) + " corners");
  std::vector<Point3> v;
  for (long i = 0; i < k; ++i) v.push_back(corner(in, tok[static_cast<size_t>(2 + i)], i));
  try {
    Header h;
    h.source = make_source(v);
    h.window = window_of(h.source);
    return h;
  } catch (const std::invalid_argument& e) {
    in.fail(std::string("the source line: ") + e.what());
  }
}

}  // namespace

Header read_header(Lines& in) {
  std::vector<std::string> tok;
  if (!in.next(tok)) in.malformed("file ends; expected 'window' or 'source'");
  if (tok[0] == "window") return window_header(in, tok);
  if (tok[0] == "source") return source_header(in, tok);
  in.malformed("expected 'window' or 'source', found '" + tok[0] + "'");
}

bool same_header(const Header& a, const Header& b) { return same_corners(a.source, b.source); }

std::string describe(const Header& h) {
  return h.window ? "window " + to_string(*h.window) : "source " + to_string(h.source);
}

}  // namespace psp::check
