// The OFF reader: "OFF", the counts (on the header line or the next), the
// vertices (3 exact coordinates each), the faces (a count, then indices).
#include "exact/core/mesh.hpp"
#include "exact/core/text_input.hpp"

#include <algorithm>
#include <cstdint>

namespace psp {

namespace {

// Each vertex line has at least 6 bytes ("0 0 0\n"), each face line 7: a
// count in the file reserves no more than the file can hold.
size_t claimed(long count, size_t bytes, size_t per_line) {
  return static_cast<size_t>(
      std::min<unsigned long>(static_cast<unsigned long>(count), bytes / per_line + 1));
}

}  // namespace

Mesh read_off_mesh(text::LineReader& lines, const std::string& name, size_t bytes) {
  Mesh mesh;
  mesh.source = name;
  text::Tokens in(name, lines, mesh.hints);
  read_off_tokens(in, mesh, bytes);
  return mesh;
}

void read_off_tokens(text::Tokens& in, Mesh& mesh, size_t bytes) {
  using text::count;
  using text::coordinate;
  const std::string& name = mesh.source;
  mesh.format = MeshFormat::Off;
  mesh.groups = {"all"};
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
  if (nf > static_cast<long>(INT32_MAX))
    throw InputError(name, count_line, "more than " + std::to_string(INT32_MAX) + " faces");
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
  mesh.vertices = table;
  mesh.faces.reserve(claimed(nf, bytes, 7));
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
    MeshFace face;
    face.line = in.line;
    face.index.reserve(static_cast<size_t>(k));
    for (long j = 1; j <= k; ++j) {
      const long idx = count(name, in.line, in.tokens[static_cast<size_t>(j)], "vertex index");
      if (idx >= nv)
        throw InputError(name, in.line,
                         "vertex index " + std::to_string(idx) + " out of range (" +
                             std::to_string(nv) + " vertices)");
      face.index.push_back(static_cast<std::uint32_t>(idx));
    }
    mesh.faces.push_back(std::move(face));
  }
  if (in.next())
    throw InputError(name, in.line,
                     "unexpected content after the " + std::to_string(nf) + " faces");
}

}  // namespace psp
