#include "exact/core/query_hints.hpp"

#include "exact/core/text_input.hpp"

#include <stdexcept>
#include <string_view>

namespace psp {

namespace {

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t at = text.find(sep, start);
    parts.push_back(text.substr(start, at == std::string::npos ? std::string::npos : at - start));
    if (at == std::string::npos) return parts;
    start = at + 1;
  }
}

std::string trimmed(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

// A non-negative decimal integer below 2^31 (a face, an object, a count).
long whole(const std::string& token, const std::string& what) {
  if (token.empty() || token.size() > 10 || token.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument(what + " '" + token + "' is not a non-negative integer");
  const long v = std::stol(token);
  if (v > 0x7fffffffL) throw std::invalid_argument(what + " '" + token + "' is too large");
  return v;
}

}  // namespace

std::vector<Point3> parse_source_hint(const std::string& text) {
  static const char* axis[3] = {"x", "y", "z"};
  std::vector<Point3> points;
  const auto corners = split(trimmed(text), ';');
  for (size_t i = 0; i < corners.size(); ++i) {
    const auto c = split(trimmed(corners[i]), ',');
    if (c.size() != 3)
      throw std::invalid_argument("source point " + std::to_string(i) + " '" + corners[i] +
                                  "' must be x,y,z");
    Rat v[3];
    for (int a = 0; a < 3; ++a) {
      auto r = parse_rational(trimmed(c[static_cast<size_t>(a)]));
      if (!r.ok)
        throw std::invalid_argument("source point " + std::to_string(i) + " " + axis[a] + ": " + r.error);
      v[a] = r.value;
    }
    points.push_back(Point3{v[0], v[1], v[2]});
  }
  Polygon p;
  p.vertices = points;
  if (auto defect = polygon_defect(p)) throw std::invalid_argument("the source polygon: " + *defect);
  return points;
}

std::string source_hint(const std::vector<Point3>& source) {
  std::string s;
  for (size_t i = 0; i < source.size(); ++i)
    s += (i ? ";" : "") + to_string(source[i].x) + "," + to_string(source[i].y) + "," + to_string(source[i].z);
  return s;
}

TargetHint parse_target_hint(const std::string& text) {
  const auto words = split(trimmed(text), ' ');
  std::vector<std::string> w;
  for (const auto& x : words)
    if (!x.empty()) w.push_back(x);
  TargetHint t;
  if (w.size() == 2 && w[0] == "every" && (w[1] == "face" || w[1] == "object")) {
    t.kind = w[1] == "face" ? TargetHint::EveryFace : TargetHint::EveryObject;
    return t;
  }
  if (w.size() == 2 && (w[0] == "face" || w[0] == "object")) {
    t.kind = w[0] == "face" ? TargetHint::Face : TargetHint::Object;
    t.index = whole(w[1], w[0]);
    return t;
  }
  throw std::invalid_argument("target '" + trimmed(text) +
                              "' must be 'face K', 'object K', 'every face' or 'every object'");
}

std::string target_hint(const TargetHint& t) {
  switch (t.kind) {
    case TargetHint::Face: return "face " + std::to_string(t.index);
    case TargetHint::Object: return "object " + std::to_string(t.index);
    case TargetHint::EveryFace: return "every face";
    case TargetHint::EveryObject: return "every object";
  }
  return "";
}

std::vector<int> parse_objects_hint(const std::string& text, long faces) {
  std::vector<int> object;
  int id = 0;
  for (const auto& token : split(trimmed(text), ' ')) {
    if (token.empty()) continue;
    const size_t star = token.find('*');
    const long count = whole(token.substr(0, star), "object size");
    const long repeat = star == std::string::npos ? 1 : whole(token.substr(star + 1), "object repeat");
    if (count == 0) throw std::invalid_argument("an object of 0 faces ('" + token + "')");
    for (long r = 0; r < repeat; ++r, ++id) {
      if (static_cast<long>(object.size()) + count > faces)
        throw std::invalid_argument("the objects have more faces than the scene's " + std::to_string(faces));
      object.insert(object.end(), static_cast<size_t>(count), id);
    }
  }
  if (static_cast<long>(object.size()) != faces)
    throw std::invalid_argument("the objects cover " + std::to_string(object.size()) + " of the " +
                                std::to_string(faces) + " faces");
  return object;
}

std::string objects_hint(const std::vector<int>& object) {
  // Run lengths, then equal neighbours folded into C*R.
  std::vector<long> runs;
  for (size_t i = 0; i < object.size(); ++i) {
    if (i == 0 ? object[i] != 0 : object[i] != object[i - 1] && object[i] != object[i - 1] + 1)
      throw std::invalid_argument("objects must be numbered 0, 1, ... in face order, each one run of faces");
    if (i == 0 || object[i] != object[i - 1]) runs.push_back(0);
    ++runs.back();
  }
  std::string s;
  for (size_t i = 0; i < runs.size();) {
    size_t j = i;
    while (j < runs.size() && runs[j] == runs[i]) ++j;
    s += (s.empty() ? "" : " ") + std::to_string(runs[i]) + (j - i > 1 ? "*" + std::to_string(j - i) : "");
    i = j;
  }
  return s;
}

void check_query_hints(const std::optional<std::string>& target, const std::optional<std::string>& objects_text,
                       long faces) {
  long objects = faces;  // without psp-objects each face is its own object
  if (objects_text) {
    const auto object = parse_objects_hint(*objects_text, faces);
    objects = object.empty() ? 0 : object.back() + 1;
  }
  if (!target) return;
  const TargetHint t = parse_target_hint(*target);
  if (t.kind == TargetHint::Face && t.index >= faces)
    throw std::invalid_argument("target face " + std::to_string(t.index) + " out of range (" +
                                std::to_string(faces) + " faces)");
  if (t.kind == TargetHint::Object && !objects_text)
    throw std::invalid_argument("target 'object " + std::to_string(t.index) +
                                "' needs a '# psp-objects:' comment");
  if (t.kind == TargetHint::Object && t.index >= objects)
    throw std::invalid_argument("target object " + std::to_string(t.index) + " out of range (" +
                                std::to_string(objects) + " objects)");
}

void check_query_hints(const Scene& scene) {
  check_query_hints(scene.target_hint, scene.objects_hint, static_cast<long>(scene.polygons.size()));
}

namespace text {

namespace {

// The rest of the comment after the tag, trimmed (values hold spaces),
// checked by `check` (which throws std::invalid_argument).
template <class Check>
void query_comment(const std::string& name, int line, std::string_view comment, std::string_view tag,
                   std::optional<std::string>& into, int& at, const Check& check) {
  const size_t t = comment.find(tag);
  if (t == std::string_view::npos) return;
  std::string_view rest = comment.substr(t + tag.size());
  while (!rest.empty() && is_space(rest.front())) rest.remove_prefix(1);
  while (!rest.empty() && is_space(rest.back())) rest.remove_suffix(1);
  const std::string what(tag.substr(0, tag.size() - 1));
  if (into) throw InputError(name, line, "a second " + what + " comment");
  into = std::string(rest);
  at = line;
  try {
    check(*into);
  } catch (const std::invalid_argument& e) {
    throw InputError(name, line, what + " comment: " + e.what());
  }
}

}  // namespace

void hint_comment(const std::string& name, int line, std::string_view comment, FileHints& h) {
  if (comment.find("psp-") == std::string_view::npos) return;
  if (comment.find("psp-window:") != std::string_view::npos) {
    window_comment(name, line, comment, h.window);
    h.window_line = line;
    return;
  }
  query_comment(name, line, comment, "psp-source:", h.source, h.source_line,
                [](const std::string& v) { parse_source_hint(v); });
  query_comment(name, line, comment, "psp-target:", h.target, h.target_line,
                [](const std::string& v) { parse_target_hint(v); });
  // Its counts are checked against the faces at the end (check_file_hints).
  query_comment(name, line, comment, "psp-objects:", h.objects, h.objects_line, [](const std::string&) {});
}

void check_file_hints(const std::string& name, const FileHints& h, long faces) {
  auto at = [&](int line, const auto& check) {
    try {
      check();
    } catch (const std::invalid_argument& e) {
      throw InputError(name, line, std::string("psp query comment: ") + e.what());
    }
  };
  if (h.objects) at(h.objects_line, [&] { parse_objects_hint(*h.objects, faces); });
  if (h.target) at(h.target_line, [&] { check_query_hints(h.target, h.objects, faces); });
}

}  // namespace text

void apply_objects_hint(Scene& scene) {
  if (!scene.object_of_polygon.empty() || !scene.objects_hint) return;
  std::vector<int> of = parse_objects_hint(*scene.objects_hint, static_cast<long>(scene.polygons.size()));
  int objects = 0;
  for (const int o : of) objects = std::max(objects, o + 1);
  scene.object_names.clear();
  for (int o = 0; o < objects; ++o) scene.object_names.push_back("object " + std::to_string(o));
  scene.object_of_polygon = std::move(of);
}

}  // namespace psp
