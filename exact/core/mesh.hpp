// A mesh file as read, before its faces become a scene's polygons
// (mesh_scene.hpp): the shared vertex table, the faces as index lists with
// the place that defined each, and the OBJ groups. The readers (OFF, OBJ,
// PLY ascii and binary) check the syntax, the counts and the index ranges;
// the faces' geometry is checked when the scene is made.
//
// We read every format ourselves: CGAL's polygon-soup readers
// (CGAL::IO::read_PLY, read_OBJ, read_OFF) parse decimal text into doubles,
// which is not exact ("0.1" is not 1/10), and they do not report the line
// of a bad value.
#pragma once

#include "exact/core/query_hints.hpp"
#include "exact/core/scene.hpp"

#include <cstdint>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace psp {

namespace text {
class LineReader;
class Tokens;
}  // namespace text

struct MeshFace {
  std::vector<std::uint32_t> index;  // into Mesh::vertices
  int line = 0;                      // text: the line of the face (0 in binary PLY)
  std::uint64_t byte = 0;            // binary PLY: offset of the face's record
  std::uint32_t group = 0;           // into Mesh::groups
};

enum class MeshFormat { Off, Obj, PlyAscii, PlyBinaryLittle, PlyBinaryBig };

struct Mesh {
  std::string source;  // the file name
  MeshFormat format = MeshFormat::Off;
  std::shared_ptr<const PolygonVertices::Table> vertices;
  std::vector<MeshFace> faces;
  // OBJ: the names of 'g'/'o' statements that faces follow ("default"
  // before any); OFF and PLY: one group, "all".
  std::vector<std::string> groups;
  // The psp comments (psp-window, psp-source, psp-target, psp-objects) and
  // their lines; mesh_scene checks them against the faces.
  text::FileHints hints;
};

const char* format_name(MeshFormat f);  // "OFF", "OBJ", "PLY ascii", ...

// Where face f was defined, for an error: "FILE:LINE", or for binary PLY
// "FILE: byte N (face f)"; face_error is the InputError to throw there.
std::string face_place(const Mesh& mesh, std::size_t f);
InputError face_error(const Mesh& mesh, std::size_t f, const std::string& what);

// Readers. Each throws InputError naming the file and the line (binary PLY:
// the byte offset and the element) of the first problem. `bytes` is the
// size of the input when known (0: unknown, e.g. a pipe): no count claimed
// by the file makes the reader reserve more than the input can hold.
Mesh read_off_mesh(text::LineReader& in, const std::string& name, std::size_t bytes);
Mesh read_obj_mesh(text::LineReader& in, const std::string& name);
Mesh read_ply_mesh(text::LineReader& in, const std::string& name, std::size_t bytes);
// The OFF and OBJ readers from tokens already started (read_mesh of a
// stream looks at the first statement); mesh.source names the input.
void read_off_tokens(text::Tokens& in, Mesh& mesh, std::size_t bytes);
void read_obj_tokens(text::Tokens& in, Mesh& mesh);
bool is_obj_statement(std::string_view key);

// By extension: .off, .obj, .ply (any case); other names are read as OFF.
// A .ply file must start with the line "ply".
Mesh read_mesh(const std::string& path);
// From a stream (standard input, `-`), which has no extension: PLY when it
// starts with the line "ply", OBJ when its first statement is one, else
// OFF. `name` stands for the file in messages ("stdin:3: ...").
Mesh read_mesh(std::istream& in, const std::string& name);
// In memory, as the file `name` would be read (the format by its extension).
Mesh parse_mesh(std::string_view text, const std::string& name);

}  // namespace psp
