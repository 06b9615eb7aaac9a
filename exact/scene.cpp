#include "exact/scene.hpp"

#include "exact/window.hpp"

#include <fstream>
#include <sstream>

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

struct Vec3 {
  Rat x, y, z;
};
Vec3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Rat dot3(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

std::optional<std::string> polygon_defect(const Polygon& polygon) {
  const auto& v = polygon.vertices;
  const size_t m = v.size();
  if (m < 3) return "a face needs at least 3 vertices, this one has " + std::to_string(m);
  for (size_t i = 0; i < m; ++i)
    if (v[i] == v[(i + 1) % m])
      return "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % m) +
             " of the face coincide (zero-length edge)";
  // Newell's normal: twice the vector area; zero iff all vertices are collinear
  // (for a planar polygon).
  Vec3 n{0, 0, 0};
  for (size_t i = 0; i < m; ++i) {
    const Point3& a = v[i];
    const Point3& b = v[(i + 1) % m];
    n.x += (a.y - b.y) * (a.z + b.z);
    n.y += (a.z - b.z) * (a.x + b.x);
    n.z += (a.x - b.x) * (a.y + b.y);
  }
  if (n.x == 0 && n.y == 0 && n.z == 0) {
    for (size_t i = 1; i < m; ++i) {
      const Vec3 c = cross(sub(v[i], v[0]), sub(v[(i + 1) % m], v[0]));
      if (c.x != 0 || c.y != 0 || c.z != 0)
        return std::string("the face is not convex: it crosses itself (zero signed area)");
    }
    return std::string("the face is degenerate: its vertices are collinear");
  }
  for (size_t i = 0; i < m; ++i)
    if (dot3(n, sub(v[i], v[0])) != 0)
      return "the face is not planar: vertex " + std::to_string(i) +
             " is off the plane of the others";
  // Convex and consistently oriented: every vertex lies on the left of (or on)
  // every directed edge, seen from the normal's side.
  for (size_t i = 0; i < m; ++i) {
    Vec3 e = sub(v[(i + 1) % m], v[i]);
    for (size_t j = 0; j < m; ++j)
      if (dot3(cross(e, sub(v[j], v[i])), n) < 0)
        return "the face is not convex: vertex " + std::to_string(j) +
               " lies outside edge " + std::to_string(i) + "->" +
               std::to_string((i + 1) % m);
  }
  return std::nullopt;
}

namespace {

// Splits text into lines; strips '#' comments but remembers a psp-window hint.
struct Line {
  int number;
  std::vector<std::string> tokens;
};

std::vector<Line> tokenize(const std::string& text, std::optional<std::string>& hint) {
  std::vector<Line> lines;
  std::istringstream in(text);
  std::string raw;
  int number = 0;
  const std::string tag = "psp-window:";
  while (std::getline(in, raw)) {
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    if (auto hash = raw.find('#'); hash != std::string::npos) {
      std::string comment = raw.substr(hash + 1);
      if (auto t = comment.find(tag); t != std::string::npos) {
        std::istringstream c(comment.substr(t + tag.size()));
        std::string value;
        c >> value;
        hint = value;
      }
      raw.erase(hash);
    }
    std::istringstream words(raw);
    Line line{number, {}};
    std::string w;
    while (words >> w) line.tokens.push_back(w);
    if (!line.tokens.empty()) lines.push_back(std::move(line));
  }
  return lines;
}

Rat coordinate(const std::string& name, int line, const std::string& token,
               const char* axis) {
  auto r = parse_rational(token);
  if (!r.ok) throw InputError(name, line, std::string(axis) + " coordinate: " + r.error);
  return r.value;
}

long count(const std::string& name, int line, const std::string& token, const char* what) {
  auto r = parse_rational(token);
  if (!r.ok || r.value.get_den() != 1 || r.value < 0 || !r.value.get_num().fits_slong_p())
    throw InputError(name, line, std::string(what) + " '" + token +
                                     "' is not a non-negative integer");
  return r.value.get_num().get_si();
}

void check_polygon(const std::string& name, const Polygon& p) {
  if (auto defect = polygon_defect(p)) throw InputError(name, p.source_line, *defect);
}

void check_window_hint(const std::string& name, const std::optional<std::string>& hint) {
  if (!hint) return;
  try {
    parse_window(*hint);
  } catch (const std::invalid_argument& e) {
    throw InputError(name, 0, std::string("psp-window comment: ") + e.what());
  }
}

}  // namespace

Scene parse_off(const std::string& text, const std::string& name) {
  Scene scene;
  scene.source = name;
  auto lines = tokenize(text, scene.window_hint);
  check_window_hint(name, scene.window_hint);
  size_t at = 0;
  if (lines.empty()) throw InputError(name, 0, "empty file: expected an OFF header");
  std::vector<std::string> head = lines[0].tokens;
  if (head[0] == "OFF") {
    head.erase(head.begin());
    if (head.empty()) {
      if (lines.size() < 2) throw InputError(name, lines[0].number, "missing the counts line");
      head = lines[1].tokens;
      at = 2;
    } else {
      at = 1;
    }
  } else if (head[0].find("OFF") != std::string::npos) {
    throw InputError(name, lines[0].number,
                     "'" + head[0] + "' variant of OFF is not supported (plain OFF only)");
  } else {
    throw InputError(name, lines[0].number, "expected 'OFF' on the first line");
  }
  const int count_line = lines[at - 1].number;
  if (head.size() < 2 || head.size() > 3)
    throw InputError(name, count_line,
                     "the counts line must be 'vertices faces [edges]'");
  const long nv = count(name, count_line, head[0], "vertex count");
  const long nf = count(name, count_line, head[1], "face count");
  if (head.size() == 3) count(name, count_line, head[2], "edge count");
  std::vector<Point3> verts;  // not reserved: a count is only a claim until the lines are there
  for (long i = 0; i < nv; ++i, ++at) {
    if (at >= lines.size())
      throw InputError(name, lines.back().number,
                       "file ends after " + std::to_string(i) + " of " +
                           std::to_string(nv) + " vertices");
    const Line& l = lines[at];
    if (l.tokens.size() != 3)
      throw InputError(name, l.number,
                       "a vertex needs exactly 3 coordinates, found " +
                           std::to_string(l.tokens.size()));
    verts.push_back(Point3{coordinate(name, l.number, l.tokens[0], "x"),
                           coordinate(name, l.number, l.tokens[1], "y"),
                           coordinate(name, l.number, l.tokens[2], "z")});
  }
  for (long f = 0; f < nf; ++f, ++at) {
    if (at >= lines.size())
      throw InputError(name, lines.back().number,
                       "file ends after " + std::to_string(f) + " of " +
                           std::to_string(nf) + " faces");
    const Line& l = lines[at];
    const long k = count(name, l.number, l.tokens[0], "face vertex count");
    if (static_cast<long>(l.tokens.size()) != k + 1)
      throw InputError(name, l.number,
                       "face says " + std::to_string(k) + " vertices but lists " +
                           std::to_string(l.tokens.size() - 1) +
                           " values (colours after the indices are not supported)");
    Polygon p;
    p.source_line = l.number;
    for (long j = 1; j <= k; ++j) {
      long idx = count(name, l.number, l.tokens[j], "vertex index");
      if (idx >= nv)
        throw InputError(name, l.number,
                         "vertex index " + std::to_string(idx) + " out of range (" +
                             std::to_string(nv) + " vertices)");
      p.vertices.push_back(verts[idx]);
    }
    check_polygon(name, p);
    scene.polygons.push_back(std::move(p));
  }
  if (at < lines.size())
    throw InputError(name, lines[at].number,
                     "unexpected content after the " + std::to_string(nf) + " faces");
  return scene;
}

Scene parse_obj(const std::string& text, const std::string& name) {
  Scene scene;
  scene.source = name;
  auto lines = tokenize(text, scene.window_hint);
  check_window_hint(name, scene.window_hint);
  std::vector<Point3> verts;
  for (const Line& l : lines) {
    const std::string& key = l.tokens[0];
    if (key == "v") {
      if (l.tokens.size() != 4)
        throw InputError(name, l.number,
                         "'v' needs exactly 3 coordinates (no weights or colours)");
      verts.push_back(Point3{coordinate(name, l.number, l.tokens[1], "x"),
                             coordinate(name, l.number, l.tokens[2], "y"),
                             coordinate(name, l.number, l.tokens[3], "z")});
    } else if (key == "f") {
      Polygon p;
      p.source_line = l.number;
      for (size_t j = 1; j < l.tokens.size(); ++j) {
        std::string idx = l.tokens[j].substr(0, l.tokens[j].find('/'));
        auto r = parse_rational(idx);
        if (!r.ok || r.value.get_den() != 1 || r.value == 0 ||
            !r.value.get_num().fits_slong_p())
          throw InputError(name, l.number, "face index '" + l.tokens[j] + "' is malformed");
        long i = r.value.get_num().get_si();
        long resolved = i > 0 ? i - 1 : static_cast<long>(verts.size()) + i;
        if (resolved < 0 || resolved >= static_cast<long>(verts.size()))
          throw InputError(name, l.number,
                           "face index " + std::to_string(i) + " refers to no vertex defined so far");
        p.vertices.push_back(verts[resolved]);
      }
      check_polygon(name, p);
      scene.polygons.push_back(std::move(p));
    } else if (key == "vn" || key == "vt" || key == "vp" || key == "o" || key == "g" ||
               key == "s" || key == "usemtl" || key == "mtllib" || key == "l") {
      continue;  // no geometry we use
    } else {
      throw InputError(name, l.number, "unknown OBJ statement '" + key + "'");
    }
  }
  return scene;
}

Scene read_scene(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "cannot open the file");
  std::stringstream buf;
  buf << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "read error");
  const bool obj = path.size() >= 4 &&
                   (path.compare(path.size() - 4, 4, ".obj") == 0 ||
                    path.compare(path.size() - 4, 4, ".OBJ") == 0);
  return obj ? parse_obj(buf.str(), path) : parse_off(buf.str(), path);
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
