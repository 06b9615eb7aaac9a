#include "exact/core/mesh.hpp"

#include "exact/core/text_input.hpp"

#include <cctype>
#include <fstream>

namespace psp {

const char* format_name(MeshFormat f) {
  switch (f) {
    case MeshFormat::Off: return "OFF";
    case MeshFormat::Obj: return "OBJ";
    case MeshFormat::PlyAscii: return "PLY ascii";
    case MeshFormat::PlyBinaryLittle: return "PLY binary little endian";
    case MeshFormat::PlyBinaryBig: return "PLY binary big endian";
  }
  return "?";
}

std::string face_place(const Mesh& mesh, std::size_t f) {
  const MeshFace& face = mesh.faces[f];
  if (face.line > 0) return mesh.source + ":" + std::to_string(face.line);
  return mesh.source + ": byte " + std::to_string(face.byte) + " (face " + std::to_string(f) + ")";
}

InputError face_error(const Mesh& mesh, std::size_t f, const std::string& what) {
  const MeshFace& face = mesh.faces[f];
  if (face.line > 0) return InputError(mesh.source, face.line, what);
  return InputError(mesh.source, 0,
                    "byte " + std::to_string(face.byte) + " (face " + std::to_string(f) + "): " + what);
}

namespace {

enum class Kind { Off, Obj, Ply };

Kind kind_of(const std::string& path) {
  const size_t dot = path.find_last_of("./");
  if (dot == std::string::npos || path[dot] != '.') return Kind::Off;
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == "obj") return Kind::Obj;
  if (ext == "ply") return Kind::Ply;
  return Kind::Off;
}

Mesh read_by_kind(Kind kind, text::LineReader& in, const std::string& name, std::size_t bytes) {
  switch (kind) {
    case Kind::Obj: return read_obj_mesh(in, name);
    case Kind::Ply: return read_ply_mesh(in, name, bytes);
    case Kind::Off: break;
  }
  return read_off_mesh(in, name, bytes);
}

}  // namespace

Mesh read_mesh(const std::string& path) {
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
  text::LineReader lines(path, in);
  return read_by_kind(kind_of(path), lines, path, bytes);
}

Mesh read_mesh(std::istream& in, const std::string& name) {
  text::LineReader lines(name, in);
  const std::string_view head = lines.peek(5);
  if (head.substr(0, 4) == "ply\n" || head == "ply\r\n") return read_ply_mesh(lines, name, 0);
  Mesh mesh;
  mesh.source = name;
  text::Tokens first(name, lines, mesh.hints);
  const bool obj = first.next() && is_obj_statement(first.tokens[0]);
  first.unget();
  if (obj) read_obj_tokens(first, mesh);
  else read_off_tokens(first, mesh, 0);
  return mesh;
}

Mesh parse_mesh(std::string_view text, const std::string& name) {
  text::LineReader lines(name, text);
  return read_by_kind(kind_of(name), lines, name, text.size());
}

}  // namespace psp
