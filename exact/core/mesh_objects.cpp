#include "exact/core/mesh_objects.hpp"

#include "exact/core/vertex_ids.hpp"

#include <algorithm>
#include <stdexcept>

namespace psp {

namespace {

std::size_t face_number(const std::string& s, const std::string& whole) {
  if (s.empty() || s.size() > 10 || s.find_first_not_of("0123456789") != std::string::npos)
    throw std::invalid_argument("--objects ranges: '" + s + "' in '" + whole +
                                "' is not a face number (0, 1, ...)");
  return static_cast<std::size_t>(std::stoull(s));
}

// Union-find with path halving.
struct Sets {
  std::vector<std::uint32_t> up;
  explicit Sets(std::size_t n) : up(n) {
    for (std::size_t i = 0; i < n; ++i) up[i] = static_cast<std::uint32_t>(i);
  }
  std::uint32_t find(std::uint32_t a) {
    while (up[a] != a) a = up[a] = up[up[a]];
    return a;
  }
  void join(std::uint32_t a, std::uint32_t b) { up[find(a)] = find(b); }
};

// Renumbers the objects 0, 1, ... by rank (the first face, or the order
// of the ranges), dropping those no polygon is in.
void compact(MeshObjects& o, const std::vector<std::size_t>& rank) {
  std::vector<int> renamed(o.names.size(), -1);
  for (int k : o.of_polygon) renamed[k] = 1;
  std::vector<std::size_t> used;
  for (std::size_t k = 0; k < o.names.size(); ++k)
    if (renamed[k] > 0) used.push_back(k);
  std::stable_sort(used.begin(), used.end(), [&](std::size_t a, std::size_t b) { return rank[a] < rank[b]; });
  std::vector<std::string> names;
  for (std::size_t j = 0; j < used.size(); ++j) {
    renamed[used[j]] = static_cast<int>(j);
    names.push_back(std::move(o.names[used[j]]));
  }
  for (int& k : o.of_polygon) k = renamed[k];
  o.names = std::move(names);
}

// Objects numbered by first appearance along the polygons.
void by_first_polygon(MeshObjects& o) {
  std::vector<std::size_t> rank(o.names.size(), SIZE_MAX);
  for (std::size_t k = 0; k < o.of_polygon.size(); ++k)
    rank[o.of_polygon[k]] = std::min(rank[o.of_polygon[k]], k);
  compact(o, rank);
}

}  // namespace

ObjectsOption parse_objects_option(const std::string& text) {
  ObjectsOption o;
  if (text == "faces") return o;
  if (text == "groups") {
    o.by = ObjectsBy::Groups;
    return o;
  }
  if (text == "components") {
    o.by = ObjectsBy::Components;
    return o;
  }
  static const std::string tag = "ranges:";
  if (text.compare(0, tag.size(), tag) != 0)
    throw std::invalid_argument("--objects must be faces, groups, components or ranges:A-B,C-D, not '" +
                                text + "'");
  o.by = ObjectsBy::Ranges;
  const std::string list = text.substr(tag.size());
  std::size_t at = 0;
  while (at <= list.size()) {
    const std::size_t comma = std::min(list.find(',', at), list.size());
    const std::string item = list.substr(at, comma - at);
    const std::size_t dash = item.find('-');
    const std::size_t a = face_number(item.substr(0, dash), list);
    const std::size_t b = dash == std::string::npos ? a : face_number(item.substr(dash + 1), list);
    if (b < a) throw std::invalid_argument("--objects ranges: '" + item + "' ends before it starts");
    o.ranges.emplace_back(a, b);
    at = comma + 1;
  }
  auto sorted = o.ranges;
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t k = 1; k < sorted.size(); ++k)
    if (sorted[k].first <= sorted[k - 1].second)
      throw std::invalid_argument("--objects ranges: the ranges " + std::to_string(sorted[k - 1].first) + "-" +
                                  std::to_string(sorted[k - 1].second) + " and " +
                                  std::to_string(sorted[k].first) + "-" + std::to_string(sorted[k].second) +
                                  " overlap");
  return o;
}

MeshObjects mesh_objects(const Mesh& mesh, const Scene& scene, const std::vector<std::uint32_t>& face_of_polygon,
                         const ObjectsOption& option) {
  const std::size_t nf = mesh.faces.size(), np = scene.polygons.size();
  MeshObjects o;
  o.of_polygon.resize(np);
  switch (option.by) {
    case ObjectsBy::Faces:
      for (std::size_t k = 0; k < np; ++k) {
        if (k == 0 || face_of_polygon[k] != face_of_polygon[k - 1])
          o.names.push_back("face " + std::to_string(face_of_polygon[k]));
        o.of_polygon[k] = static_cast<int>(o.names.size()) - 1;
      }
      return o;
    case ObjectsBy::Groups:
      o.names = mesh.groups;
      for (std::size_t k = 0; k < np; ++k) o.of_polygon[k] = static_cast<int>(mesh.faces[face_of_polygon[k]].group);
      by_first_polygon(o);
      return o;
    case ObjectsBy::Components: {
      // One set per distinct vertex position; a polygon joins its
      // vertices, and the polygons of one face are joined too.
      const SceneVertexIds ids(scene);
      Sets sets(ids.count());
      for (std::size_t k = 0; k < np; ++k) {
        for (std::size_t i = 1; i < scene.polygons[k].vertices.size(); ++i) sets.join(ids.id(k, i), ids.id(k, 0));
        if (k > 0 && face_of_polygon[k] == face_of_polygon[k - 1]) sets.join(ids.id(k, 0), ids.id(k - 1, 0));
      }
      std::vector<int> object_of_root(ids.count(), -1);
      for (std::size_t k = 0; k < np; ++k) {
        int& j = object_of_root[sets.find(ids.id(k, 0))];
        if (j < 0) {
          j = static_cast<int>(o.names.size());
          o.names.push_back("component " + std::to_string(j));
        }
        o.of_polygon[k] = j;
      }
      return o;
    }
    case ObjectsBy::Ranges: {
      std::vector<int> object_of_face(nf, -1);
      std::vector<std::size_t> rank;
      for (const auto& [a, b] : option.ranges) {
        if (b >= nf)
          throw std::invalid_argument("--objects ranges: " + std::to_string(a) + "-" + std::to_string(b) +
                                      " goes past the last face of " + mesh.source + " (" +
                                      std::to_string(nf) + " faces: 0-" +
                                      (nf ? std::to_string(nf - 1) : std::string("none")) + ")");
        const int j = static_cast<int>(o.names.size());
        o.names.push_back(a == b ? std::to_string(a) : std::to_string(a) + "-" + std::to_string(b));
        rank.push_back(rank.size());
        for (std::size_t f = a; f <= b; ++f) object_of_face[f] = j;
      }
      const int rest = static_cast<int>(o.names.size());
      o.names.push_back("rest");
      rank.push_back(rank.size());
      for (std::size_t k = 0; k < np; ++k) {
        const int j = object_of_face[face_of_polygon[k]];
        o.of_polygon[k] = j >= 0 ? j : rest;
      }
      compact(o, rank);
      return o;
    }
  }
  return o;
}

}  // namespace psp
