// The OBJ reader: 'v' (3 exact coordinates), 'f' (indices i, i/t, i//n,
// i/t/n; negative ones count back from the last vertex defined), and the
// 'g'/'o' names that group the faces after them. Normals, texture
// coordinates, smoothing, materials and polylines are skipped.
#include "exact/core/mesh.hpp"
#include "exact/core/text_input.hpp"

#include <cstdint>
#include <map>

namespace psp {

namespace {

// The name of a 'g' or 'o' statement: its words joined by one space
// ("g a b" is the group "a b"); a bare 'g' is OBJ's "default" group.
std::string group_name(const std::vector<std::string_view>& tokens) {
  std::string name;
  for (size_t i = 1; i < tokens.size(); ++i) {
    if (i > 1) name += ' ';
    name += tokens[i];
  }
  return name.empty() ? std::string("default") : name;
}

}  // namespace

Mesh read_obj_mesh(text::LineReader& lines, const std::string& name) {
  Mesh mesh;
  mesh.source = name;
  text::Tokens in(name, lines, mesh.hints);
  read_obj_tokens(in, mesh);
  return mesh;
}

bool is_obj_statement(std::string_view key) {
  for (const char* k : {"v", "f", "vn", "vt", "vp", "o", "g", "s", "usemtl", "mtllib", "l"})
    if (key == k) return true;
  return false;
}

void read_obj_tokens(text::Tokens& in, Mesh& mesh) {
  const std::string& name = mesh.source;
  mesh.format = MeshFormat::Obj;
  // Faces refer to the vertices defined so far; the table grows behind them.
  auto table = std::make_shared<PolygonVertices::Table>();
  mesh.vertices = table;
  // A group exists once a face is in it: names that no face follows (an 'o'
  // directly followed by a 'g', say) make no empty group.
  std::map<std::string, std::uint32_t, std::less<>> group_of;
  std::string current = "default";
  std::uint32_t current_group = UINT32_MAX;  // not yet created
  while (in.next()) {
    const std::string_view key = in.tokens[0];
    if (key == "v") {
      if (in.tokens.size() != 4)
        throw InputError(name, in.line, "'v' needs exactly 3 coordinates (no weights or colours)");
      if (table->size() >= UINT32_MAX)
        throw InputError(name, in.line, "more than " + std::to_string(UINT32_MAX) + " vertices");
      table->push_back(Point3{text::coordinate(name, in.line, in.tokens[1], "x"),
                              text::coordinate(name, in.line, in.tokens[2], "y"),
                              text::coordinate(name, in.line, in.tokens[3], "z")});
    } else if (key == "f") {
      if (mesh.faces.size() >= static_cast<size_t>(INT32_MAX))
        throw InputError(name, in.line, "more than " + std::to_string(INT32_MAX) + " faces");
      MeshFace face;
      face.line = in.line;
      face.index.reserve(in.tokens.size() - 1);
      for (size_t j = 1; j < in.tokens.size(); ++j) {
        const std::string_view idx = in.tokens[j].substr(0, in.tokens[j].find('/'));
        text::check_length(name, in.line, idx, "face index");
        auto r = parse_rational(idx);
        if (!r.ok || r.value.get_den() != 1 || r.value == 0 || !r.value.get_num().fits_slong_p())
          throw InputError(name, in.line, "face index '" + std::string(in.tokens[j]) + "' is malformed");
        const long i = r.value.get_num().get_si();
        const long resolved = i > 0 ? i - 1 : static_cast<long>(table->size()) + i;
        if (resolved < 0 || resolved >= static_cast<long>(table->size()))
          throw InputError(name, in.line,
                           "face index " + std::to_string(i) + " refers to no vertex defined so far");
        face.index.push_back(static_cast<std::uint32_t>(resolved));
      }
      if (current_group == UINT32_MAX) {
        auto [at, added] = group_of.emplace(current, static_cast<std::uint32_t>(mesh.groups.size()));
        if (added) mesh.groups.push_back(current);
        current_group = at->second;
      }
      face.group = current_group;
      mesh.faces.push_back(std::move(face));
    } else if (key == "g" || key == "o") {
      current = group_name(in.tokens);
      current_group = UINT32_MAX;
    } else if (is_obj_statement(key)) {
      continue;  // vn vt vp s usemtl mtllib l: no geometry we use
    } else {
      throw InputError(name, in.line, "unknown OBJ statement '" + std::string(key) + "'");
    }
  }
}

}  // namespace psp
