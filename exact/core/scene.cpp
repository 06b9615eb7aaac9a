#include "exact/core/scene.hpp"

#include "exact/core/window.hpp"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

namespace psp {

InputError::InputError(std::string file, int line, const std::string& what)
    : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : "") +
                         ": " + what),
      file_(std::move(file)),
      line_(line) {}

std::vector<EdgeLine> edge_lines(const Scene& scene) {
  std::vector<EdgeLine> out;
  for (int k = 0; k < static_cast<int>(scene.polygons.size()); ++k) {
    const auto& v = scene.polygons[k].vertices;
    const int m = static_cast<int>(v.size());
    for (int i = 0; i < m; ++i) {
      const Point3& p = v[i];
      const Point3& q = v[(i + 1) % m];
      out.push_back(EdgeLine{k, i, p, q, plucker_integer(p, q)});
    }
  }
  return out;
}

namespace {

// Exact arithmetic of the face test, in N = Int (every coordinate of the
// face an integer: the common case, and much faster) or N = Rat.
template <class N>
struct FaceCoordinates;

template <>
struct FaceCoordinates<Rat> {
  const PolygonVertices& v;
  const Rat& operator()(size_t i, int axis) const {
    const Point3& p = v[i];
    return axis == 0 ? p.x : axis == 1 ? p.y : p.z;
  }
};

template <>
struct FaceCoordinates<Int> {
  const PolygonVertices& v;
  const Int& operator()(size_t i, int axis) const {
    const Point3& p = v[i];
    return axis == 0 ? p.x.get_num() : axis == 1 ? p.y.get_num() : p.z.get_num();
  }
};

bool all_integral(const PolygonVertices& v) {
  for (const Point3& p : v)
    if (p.x.get_den() != 1 || p.y.get_den() != 1 || p.z.get_den() != 1) return false;
  return true;
}

// The face test after the vertex count and the zero-length edges; O(m).
//
// Newell's normal n is twice the vector area. With n != 0 and every vertex
// on the plane n . x = n . v0, the face is convex exactly when, walking its
// edges e_i = v(i+1) - v(i):
//   (1) every turn is to the left or straight: t_i = (e_i x e(i+1)) . n >= 0;
//   (2) a straight turn goes on, not back: t_i = 0 implies e_i . e(i+1) > 0;
//   (3) the edge directions go round exactly once.
// (1) and (2) say that the direction angle never decreases and each step
// turns by less than a half turn; (3) that the steps add up to one full
// turn; a closed polygon with both is convex (and simple). Conversely a
// convex face, vertices listed along its boundary in either orientation
// (its Newell normal follows the order), satisfies all three. The previous
// O(m^2) test -- every vertex on the left of, or on, every edge line --
// accepted the same faces except ones going round k >= 2 times (a square
// listed twice), which (3) rejects (proofs-notes/convex-faces.md; the
// agreement is tested against a copy of the old test in
// tests/test_scene_limits.cpp).
//
// The turns are computed in the projection along the largest component c of
// n (one-to-one on the plane), with the second projected coordinate negated
// when n_c < 0, so that the projected polygon turns counter-clockwise: then
// sign(t_i) is the sign of the 2-D cross product. (3) is counted exactly:
// split the directions into the half-turn [0, pi) ("upper": y > 0, or y = 0
// and x > 0) and [pi, 2 pi); under (1) and (2) each step moves the angle by
// less than a half turn, so the direction crosses angle 0 exactly when it
// passes from the lower half to the upper one. One turn = one such passage.
template <class N, class Coord>
std::optional<std::string> face_defect(size_t m, const Coord& c) {
  N n[3] = {0, 0, 0};
  for (size_t i = 0; i < m; ++i) {
    const size_t j = (i + 1) % m;
    n[0] += (c(i, 1) - c(j, 1)) * (c(i, 2) + c(j, 2));
    n[1] += (c(i, 2) - c(j, 2)) * (c(i, 0) + c(j, 0));
    n[2] += (c(i, 0) - c(j, 0)) * (c(i, 1) + c(j, 1));
  }
  if (n[0] == 0 && n[1] == 0 && n[2] == 0) {
    for (size_t i = 1; i < m; ++i) {
      const size_t j = (i + 1) % m;
      N a[3], b[3];
      for (int k = 0; k < 3; ++k) {
        a[k] = c(i, k) - c(0, k);
        b[k] = c(j, k) - c(0, k);
      }
      if (a[1] * b[2] != a[2] * b[1] || a[2] * b[0] != a[0] * b[2] || a[0] * b[1] != a[1] * b[0])
        return std::string("the face is not convex: it crosses itself (zero signed area)");
    }
    return std::string("the face is degenerate: its vertices are collinear");
  }
  // A triangle with a nonzero normal is planar and convex.
  if (m == 3) return std::nullopt;
  const N plane = n[0] * c(0, 0) + n[1] * c(0, 1) + n[2] * c(0, 2);
  for (size_t i = 0; i < m; ++i)
    if (n[0] * c(i, 0) + n[1] * c(i, 1) + n[2] * c(i, 2) != plane)
      return "the face is not planar: vertex " + std::to_string(i) +
             " is off the plane of the others";
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (abs(n[k]) > abs(n[axis])) axis = k;
  const int ax = (axis + 1) % 3, ay = (axis + 2) % 3;
  const bool flip = sgn(n[axis]) < 0;
  auto edge = [&](size_t i, N& x, N& y) {
    const size_t j = (i + 1) % m;
    x = c(j, ax) - c(i, ax);
    y = c(j, ay) - c(i, ay);
    if (flip) y = -y;
  };
  auto upper = [](const N& x, const N& y) { return sgn(y) > 0 || (sgn(y) == 0 && sgn(x) > 0); };
  N x0, y0, x1, y1, t, u;
  edge(0, x0, y0);
  long rounds = 0;
  for (size_t i = 0; i < m; ++i) {
    edge((i + 1) % m, x1, y1);  // e_i = (x0, y0), e(i+1) = (x1, y1)
    t = x0 * y1 - y0 * x1;
    const int turn = sgn(t);
    if (turn < 0)
      return "the face is not convex: vertex " + std::to_string((i + 2) % m) +
             " lies outside edge " + std::to_string(i) + "->" + std::to_string((i + 1) % m);
    if (turn == 0) {
      u = x0 * x1 + y0 * y1;
      if (sgn(u) < 0)
        return "the face is not convex: it doubles back at vertex " +
               std::to_string((i + 1) % m) + " (edges " + std::to_string(i) + "->" +
               std::to_string((i + 1) % m) + " and " + std::to_string((i + 1) % m) + "->" +
               std::to_string((i + 2) % m) + " point in opposite directions)";
    }
    if (!upper(x0, y0) && upper(x1, y1)) ++rounds;
    std::swap(x0, x1);
    std::swap(y0, y1);
  }
  if (rounds != 1)
    return "the face is not convex: its boundary goes round " + std::to_string(rounds) +
           " times (a convex face goes round once)";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> polygon_defect(const Polygon& polygon) {
  const auto& v = polygon.vertices;
  const size_t m = v.size();
  if (m < 3) return "a face needs at least 3 vertices, this one has " + std::to_string(m);
  for (size_t i = 0; i < m; ++i)
    if (v[i] == v[(i + 1) % m])
      return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % m) +
             " of the face coincide (zero-length edge)";
  if (all_integral(v)) return face_defect<Int>(m, FaceCoordinates<Int>{v});
  return face_defect<Rat>(m, FaceCoordinates<Rat>{v});
}

namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

// The lines of a text or a stream, one at a time: only the current line is
// held (in a buffer of 1 MiB, grown for a longer line up to the limit).
class LineReader {
 public:
  LineReader(const std::string& name, std::string_view text) : name_(name), text_(text) {}
  LineReader(const std::string& name, std::istream& in) : name_(name), in_(&in) {
    buf_.resize(std::size_t{1} << 20);
  }

  // The next line without its '\n' (and a '\r' before it); false at the end.
  bool next(std::string_view& line) {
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
      scanned = end_;
      if (end_ - pos_ > kMaxSceneLineBytes) too_long(number_ + 1);
      if (eof_) {
        if (pos_ == end_) return false;
        line = take(buf_.data() + pos_, end_ - pos_);
        pos_ = end_;
        return true;
      }
      // Keep the unfinished line, read more after it.
      if (pos_ > 0) {
        std::memmove(&buf_[0], buf_.data() + pos_, end_ - pos_);
        scanned -= pos_;
        end_ -= pos_;
        pos_ = 0;
      }
      if (end_ == buf_.size()) buf_.resize(std::min(2 * buf_.size(), kMaxSceneLineBytes + 2));
      in_->read(&buf_[end_], static_cast<std::streamsize>(buf_.size() - end_));
      const auto got = static_cast<size_t>(in_->gcount());
      end_ += got;
      if (in_->bad()) throw InputError(name_, number_ + 1, "read error");
      if (got == 0 || in_->eof()) eof_ = true;
    }
  }
  int number() const { return number_; }

 private:
  std::string_view take(const char* p, size_t n) {
    ++number_;
    if (n > kMaxSceneLineBytes) too_long(number_);
    if (n > 0 && p[n - 1] == '\r') --n;
    return std::string_view(p, n);
  }
  [[noreturn]] void too_long(int line) const {
    throw InputError(name_, line,
                     "the line is longer than the limit of " +
                         std::to_string(kMaxSceneLineBytes) + " bytes (16 MiB)");
  }
  const std::string& name_;
  std::string_view text_;
  std::istream* in_ = nullptr;
  std::string buf_;
  size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
  int number_ = 0;
};

// The tokens of the next line that has any ('#' starts a comment); remembers
// a "psp-window:" value from a comment.
class Tokens {
 public:
  Tokens(const std::string& name, LineReader& lines, Scene& scene)
      : name_(name), lines_(lines), scene_(scene) {}

  // False at the end of the input.
  bool next() {
    if (unread_) {
      unread_ = false;
      return true;
    }
    std::string_view raw;
    while (lines_.next(raw)) {
      if (const size_t hash = raw.find('#'); hash != std::string_view::npos) {
        hint(raw.substr(hash + 1));
        raw = raw.substr(0, hash);
      }
      split(raw);
      if (!tokens.empty()) {
        line = lines_.number();
        return true;
      }
    }
    return false;
  }
  // The next call of next() gives the current tokens again (they stay valid:
  // the line reader has not moved on).
  void unget() { unread_ = !tokens.empty(); }
  std::vector<std::string_view> tokens;  // views into the current line
  int line = 0;                          // its number (the last line that had tokens)

 private:
  bool unread_ = false;
  void split(std::string_view raw) {
    tokens.clear();
    size_t i = 0;
    while (i < raw.size()) {
      while (i < raw.size() && is_space(raw[i])) ++i;
      const size_t start = i;
      while (i < raw.size() && !is_space(raw[i])) ++i;
      if (i > start) tokens.push_back(raw.substr(start, i - start));
    }
  }
  void hint(std::string_view comment) {
    static constexpr std::string_view tag = "psp-window:";
    const size_t t = comment.find(tag);
    if (t == std::string_view::npos) return;
    std::string_view rest = comment.substr(t + tag.size());
    size_t i = 0;
    while (i < rest.size() && is_space(rest[i])) ++i;
    size_t j = i;
    while (j < rest.size() && !is_space(rest[j])) ++j;
    scene_.window_hint = std::string(rest.substr(i, j - i));
    try {
      parse_window(*scene_.window_hint);
    } catch (const std::invalid_argument& e) {
      throw InputError(name_, lines_.number(), std::string("psp-window comment: ") + e.what());
    }
  }
  const std::string& name_;
  LineReader& lines_;
  Scene& scene_;
};

void check_length(const std::string& name, int line, std::string_view token, const std::string& what) {
  if (token.size() > kMaxNumberChars)
    throw InputError(name, line, what + ": the number has " + std::to_string(token.size()) +
                                     " characters, more than the limit of " +
                                     std::to_string(kMaxNumberChars));
}

Rat coordinate(const std::string& name, int line, std::string_view token, const char* axis) {
  check_length(name, line, token, std::string(axis) + " coordinate");
  auto r = parse_rational(token);
  if (!r.ok) throw InputError(name, line, std::string(axis) + " coordinate: " + r.error);
  return std::move(r.value);
}

long count(const std::string& name, int line, std::string_view token, const char* what) {
  check_length(name, line, token, what);
  auto r = parse_rational(token);
  if (!r.ok || r.value.get_den() != 1 || r.value < 0 || !r.value.get_num().fits_slong_p())
    throw InputError(name, line, std::string(what) + " '" + std::string(token) +
                                     "' is not a non-negative integer");
  return r.value.get_num().get_si();
}

void check_polygon(const std::string& name, const Polygon& p) {
  if (auto defect = polygon_defect(p)) throw InputError(name, p.source_line, *defect);
}

// Each vertex line has at least 6 bytes ("0 0 0\n"), each face line 7: a
// count in the file reserves no more than the file can hold.
size_t claimed(long count, size_t bytes, size_t per_line) {
  return static_cast<size_t>(std::min<unsigned long>(static_cast<unsigned long>(count),
                                                     bytes / per_line + 1));
}

void parse_off_tokens(Tokens& in, Scene& scene, const std::string& name, size_t bytes) {
  if (!in.next()) throw InputError(name, 0, "empty file: expected an OFF header");
  std::vector<std::string> head(in.tokens.begin(), in.tokens.end());
  int count_line = in.line;
  if (head[0] == "OFF") {
    head.erase(head.begin());
    if (head.empty()) {
      if (!in.next()) throw InputError(name, in.line, "missing the counts line");
      head.assign(in.tokens.begin(), in.tokens.end());
      count_line = in.line;
    }
  } else if (head[0].find("OFF") != std::string::npos) {
    throw InputError(name, in.line,
                     "'" + head[0] + "' variant of OFF is not supported (plain OFF only)");
  } else {
    throw InputError(name, in.line, "expected 'OFF' on the first line");
  }
  if (head.size() < 2 || head.size() > 3)
    throw InputError(name, count_line, "the counts line must be 'vertices faces [edges]'");
  const long nv = count(name, count_line, head[0], "vertex count");
  const long nf = count(name, count_line, head[1], "face count");
  if (head.size() == 3) count(name, count_line, head[2], "edge count");
  if (nv > static_cast<long>(UINT32_MAX))
    throw InputError(name, count_line, "more than " + std::to_string(UINT32_MAX) + " vertices");
  auto table = std::make_shared<PolygonVertices::Table>();
  table->reserve(claimed(nv, bytes, 6));
  for (long i = 0; i < nv; ++i) {
    if (!in.next())
      throw InputError(name, in.line,
                       "file ends after " + std::to_string(i) + " of " + std::to_string(nv) +
                           " vertices");
    if (in.tokens.size() != 3)
      throw InputError(name, in.line,
                       "a vertex needs exactly 3 coordinates, found " +
                           std::to_string(in.tokens.size()));
    table->push_back(Point3{coordinate(name, in.line, in.tokens[0], "x"),
                            coordinate(name, in.line, in.tokens[1], "y"),
                            coordinate(name, in.line, in.tokens[2], "z")});
  }
  const std::shared_ptr<const PolygonVertices::Table> shared = table;
  scene.polygons.reserve(claimed(nf, bytes, 7));
  for (long f = 0; f < nf; ++f) {
    if (!in.next())
      throw InputError(name, in.line,
                       "file ends after " + std::to_string(f) + " of " + std::to_string(nf) +
                           " faces");
    const long k = count(name, in.line, in.tokens[0], "face vertex count");
    if (static_cast<long>(in.tokens.size()) != k + 1)
      throw InputError(name, in.line,
                       "face says " + std::to_string(k) + " vertices but lists " +
                           std::to_string(in.tokens.size() - 1) +
                           " values (colours after the indices are not supported)");
    std::vector<std::uint32_t> index;
    index.reserve(static_cast<size_t>(k));
    for (long j = 1; j <= k; ++j) {
      const long idx = count(name, in.line, in.tokens[static_cast<size_t>(j)], "vertex index");
      if (idx >= nv)
        throw InputError(name, in.line,
                         "vertex index " + std::to_string(idx) + " out of range (" +
                             std::to_string(nv) + " vertices)");
      index.push_back(static_cast<std::uint32_t>(idx));
    }
    Polygon p{PolygonVertices(shared, std::move(index)), in.line};
    check_polygon(name, p);
    scene.polygons.push_back(std::move(p));
  }
  if (in.next())
    throw InputError(name, in.line,
                     "unexpected content after the " + std::to_string(nf) + " faces");
}

void parse_obj_tokens(Tokens& in, Scene& scene, const std::string& name) {
  // Faces refer to the vertices defined so far; the table grows behind them
  // (they index it, so its reallocation moves nothing they hold).
  auto table = std::make_shared<PolygonVertices::Table>();
  const std::shared_ptr<const PolygonVertices::Table> shared = table;
  while (in.next()) {
    const std::string_view key = in.tokens[0];
    if (key == "v") {
      if (in.tokens.size() != 4)
        throw InputError(name, in.line,
                         "'v' needs exactly 3 coordinates (no weights or colours)");
      if (table->size() >= UINT32_MAX)
        throw InputError(name, in.line, "more than " + std::to_string(UINT32_MAX) + " vertices");
      table->push_back(Point3{coordinate(name, in.line, in.tokens[1], "x"),
                              coordinate(name, in.line, in.tokens[2], "y"),
                              coordinate(name, in.line, in.tokens[3], "z")});
    } else if (key == "f") {
      std::vector<std::uint32_t> index;
      index.reserve(in.tokens.size() - 1);
      for (size_t j = 1; j < in.tokens.size(); ++j) {
        const std::string_view idx = in.tokens[j].substr(0, in.tokens[j].find('/'));
        check_length(name, in.line, idx, "face index");
        auto r = parse_rational(idx);
        if (!r.ok || r.value.get_den() != 1 || r.value == 0 || !r.value.get_num().fits_slong_p())
          throw InputError(name, in.line,
                           "face index '" + std::string(in.tokens[j]) + "' is malformed");
        const long i = r.value.get_num().get_si();
        const long resolved = i > 0 ? i - 1 : static_cast<long>(table->size()) + i;
        if (resolved < 0 || resolved >= static_cast<long>(table->size()))
          throw InputError(name, in.line,
                           "face index " + std::to_string(i) + " refers to no vertex defined so far");
        index.push_back(static_cast<std::uint32_t>(resolved));
      }
      Polygon p{PolygonVertices(shared, std::move(index)), in.line};
      check_polygon(name, p);
      scene.polygons.push_back(std::move(p));
    } else if (key == "vn" || key == "vt" || key == "vp" || key == "o" || key == "g" ||
               key == "s" || key == "usemtl" || key == "mtllib" || key == "l") {
      continue;  // no geometry we use
    } else {
      throw InputError(name, in.line, "unknown OBJ statement '" + std::string(key) + "'");
    }
  }
}

Scene parse_off_lines(LineReader& lines, const std::string& name, size_t bytes) {
  Scene scene;
  scene.source = name;
  Tokens in(name, lines, scene);
  parse_off_tokens(in, scene, name, bytes);
  return scene;
}

Scene parse_obj_lines(LineReader& lines, const std::string& name) {
  Scene scene;
  scene.source = name;
  Tokens in(name, lines, scene);
  parse_obj_tokens(in, scene, name);
  return scene;
}

bool is_obj_name(const std::string& path) {
  return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".obj") == 0 ||
                              path.compare(path.size() - 4, 4, ".OBJ") == 0);
}

}  // namespace

Scene parse_off(const std::string& text, const std::string& name) {
  LineReader lines(name, text);
  return parse_off_lines(lines, name, text.size());
}

Scene parse_obj(const std::string& text, const std::string& name) {
  LineReader lines(name, text);
  return parse_obj_lines(lines, name);
}

Scene read_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  // The size bounds what a count in the file may reserve; a pipe has none
  // to tell (then nothing is reserved ahead).
  size_t bytes = 0;
  if (in.seekg(0, std::ios::end)) {
    const auto end = in.tellg();
    if (end > 0) bytes = static_cast<size_t>(end);
    in.seekg(0, std::ios::beg);
  }
  if (!in) {
    in.clear();
    bytes = 0;
  }
  LineReader lines(path, in);
  return is_obj_name(path) ? parse_obj_lines(lines, path) : parse_off_lines(lines, path, bytes);
}

Scene read_scene(std::istream& in, const std::string& name) {
  // A stream has no name to tell its format: its first statement does. OBJ
  // when it is an OBJ statement, else OFF (as for a file of unknown
  // extension), whose parser names what is wrong.
  LineReader lines(name, in);
  Scene scene;
  scene.source = name;
  Tokens first(name, lines, scene);
  static const std::string_view obj[] = {"v", "f", "vn", "vt", "vp", "o", "g", "s", "usemtl", "mtllib", "l"};
  bool is_obj = false;
  if (first.next())
    for (const auto k : obj) is_obj = is_obj || first.tokens[0] == k;
  first.unget();
  if (is_obj) parse_obj_tokens(first, scene, name);
  else parse_off_tokens(first, scene, name, 0);
  return scene;
}

std::string to_off(const Scene& scene, const Window* window) {
  std::ostringstream out;
  out << "OFF\n";
  if (window) out << "# psp-window: " << to_string(*window) << "\n";
  size_t nv = 0;
  for (const auto& p : scene.polygons) nv += p.vertices.size();
  out << nv << ' ' << scene.polygons.size() << " 0\n";
  for (const auto& p : scene.polygons)
    for (const auto& v : p.vertices)
      out << to_string(v.x) << ' ' << to_string(v.y) << ' ' << to_string(v.z) << '\n';
  size_t at = 0;
  for (const auto& p : scene.polygons) {
    out << p.vertices.size();
    for (size_t i = 0; i < p.vertices.size(); ++i) out << ' ' << at++;
    out << '\n';
  }
  return out.str();
}

}  // namespace psp
