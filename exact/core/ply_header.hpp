// The header of a PLY file: its format, its elements and their properties,
// checked against what the mesh reader needs (mesh_ply.cpp).
#pragma once

#include "exact/core/mesh.hpp"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace psp::ply {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

std::size_t size_of(Type t);
bool is_integral(Type t);
bool is_signed(Type t);
const char* name_of(Type t);

struct Property {
  std::string name;
  bool list = false;
  Type count = Type::UInt8;  // lists: the type of the count
  Type value = Type::Float32;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  int line = 0;  // where the header declares it
  std::vector<Property> properties;
  // Binary: the fewest bytes a record takes (its scalars and list counts).
  // ASCII: 2 per property (a value and a separator).
  std::uint64_t min_record_bytes(bool binary) const;
};

struct Header {
  MeshFormat format = MeshFormat::PlyAscii;
  std::vector<Element> elements;
  text::FileHints hints;  // from "comment psp-window: ...", "comment psp-source: ...", ...
  // Roles: the element 'vertex' with its x, y, z properties, the element
  // 'face' with its list 'vertex_indices' (or 'vertex_index'); -1: absent.
  int vertex = -1, face = -1;
  int x = -1, y = -1, z = -1, indices = -1;
};

// Reads the header lines up to and including "end_header" and checks them:
// the magic "ply", one "format ascii|binary_little_endian|binary_big_endian
// 1.0", element and property lines (known types, integral list counts),
// comments; 'vertex' needs scalar x, y, z, 'face' an integral index list.
// Throws InputError naming the line.
Header read_header(text::LineReader& in, const std::string& name);

}  // namespace psp::ply
