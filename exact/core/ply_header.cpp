#include "exact/core/ply_header.hpp"

#include "exact/core/text_input.hpp"

#include <cstdint>

namespace psp::ply {

namespace {

struct TypeRow {
  Type type;
  const char* name;   // PLY 1.0's name
  const char* sized;  // the sized alias
  std::size_t size;
};

constexpr TypeRow kTypes[] = {
    {Type::Int8, "char", "int8", 1},       {Type::UInt8, "uchar", "uint8", 1},
    {Type::Int16, "short", "int16", 2},    {Type::UInt16, "ushort", "uint16", 2},
    {Type::Int32, "int", "int32", 4},      {Type::UInt32, "uint", "uint32", 4},
    {Type::Float32, "float", "float32", 4}, {Type::Float64, "double", "float64", 8},
};

const TypeRow& row(Type t) { return kTypes[static_cast<int>(t)]; }

std::optional<Type> parse_type(std::string_view s) {
  for (const TypeRow& r : kTypes)
    if (s == r.name || s == r.sized) return r.type;
  return std::nullopt;
}

}  // namespace

std::size_t size_of(Type t) { return row(t).size; }
bool is_integral(Type t) { return t != Type::Float32 && t != Type::Float64; }
bool is_signed(Type t) { return t == Type::Int8 || t == Type::Int16 || t == Type::Int32; }
const char* name_of(Type t) { return row(t).name; }

std::uint64_t Element::min_record_bytes(bool binary) const {
  std::uint64_t n = 0;
  for (const Property& p : properties) n += binary ? size_of(p.list ? p.count : p.value) : 2;
  return n;
}

Header read_header(text::LineReader& in, const std::string& name) {
  Header h;
  std::string_view raw;
  std::vector<std::string_view> t;
  if (!in.next(raw)) throw InputError(name, 0, "empty file: expected a PLY header ('ply')");
  text::split(raw, t);
  if (t.size() != 1 || t[0] != "ply")
    throw InputError(name, 1, "not a PLY file: the first line must be 'ply'");
  bool have_format = false, ended = false;
  auto fail = [&](const std::string& what) -> InputError { return InputError(name, in.number(), what); };
  while (in.next(raw)) {
    text::split(raw, t);
    if (t.empty()) continue;
    const std::string_view key = t[0];
    if (key == "end_header") {
      if (t.size() != 1) throw fail("'end_header' takes nothing after it");
      ended = true;
      break;
    }
    if (key == "comment") {
      text::hint_comment(name, in.number(), raw.substr(raw.find("comment") + 7), h.hints);
    } else if (key == "obj_info") {
      continue;
    } else if (key == "format") {
      if (have_format) throw fail("a second 'format' line");
      if (t.size() != 3) throw fail("the format line must be 'format KIND 1.0'");
      if (t[1] == "ascii") h.format = MeshFormat::PlyAscii;
      else if (t[1] == "binary_little_endian") h.format = MeshFormat::PlyBinaryLittle;
      else if (t[1] == "binary_big_endian") h.format = MeshFormat::PlyBinaryBig;
      else
        throw fail("unknown PLY format '" + std::string(t[1]) +
                   "' (ascii, binary_little_endian or binary_big_endian)");
      if (t[2] != "1.0") throw fail("PLY version '" + std::string(t[2]) + "' is not supported (1.0 only)");
      have_format = true;
    } else if (key == "element") {
      if (!have_format) throw fail("'element' before the 'format' line");
      if (t.size() != 3) throw fail("the element line must be 'element NAME COUNT'");
      Element e;
      e.name = std::string(t[1]);
      e.count = static_cast<std::uint64_t>(text::count(name, in.number(), t[2], "element count"));
      e.line = in.number();
      for (const Element& o : h.elements)
        if (o.name == e.name) throw fail("a second element '" + e.name + "'");
      if (e.name == "vertex" && e.count > UINT32_MAX)
        throw fail("more than " + std::to_string(UINT32_MAX) + " vertices");
      if (e.name == "face" && e.count > static_cast<std::uint64_t>(INT32_MAX))
        throw fail("more than " + std::to_string(INT32_MAX) + " faces");
      h.elements.push_back(std::move(e));
    } else if (key == "property") {
      if (h.elements.empty()) throw fail("'property' before any 'element'");
      Property p;
      if (t.size() >= 2 && t[1] == "list") {
        if (t.size() != 5) throw fail("a list property must be 'property list COUNT_TYPE VALUE_TYPE NAME'");
        const auto c = parse_type(t[2]), v = parse_type(t[3]);
        if (!c || !v) throw fail("unknown type '" + std::string(!c ? t[2] : t[3]) + "'");
        if (!is_integral(*c)) throw fail("the count type of a list must be an integer type, not " + std::string(t[2]));
        p.list = true;
        p.count = *c;
        p.value = *v;
        p.name = std::string(t[4]);
      } else {
        if (t.size() != 3) throw fail("a property must be 'property TYPE NAME'");
        const auto v = parse_type(t[1]);
        if (!v) throw fail("unknown type '" + std::string(t[1]) + "'");
        p.value = *v;
        p.name = std::string(t[2]);
      }
      for (const Property& o : h.elements.back().properties)
        if (o.name == p.name) throw fail("a second property '" + p.name + "' in element '" + h.elements.back().name + "'");
      h.elements.back().properties.push_back(std::move(p));
    } else {
      throw fail("unknown PLY header line '" + std::string(key) + "'");
    }
  }
  if (!ended) throw InputError(name, in.number(), "the header ends without 'end_header'");
  if (!have_format) throw InputError(name, in.number(), "the header has no 'format' line");
  // The roles, checked where the header declares them.
  for (int i = 0; i < static_cast<int>(h.elements.size()); ++i) {
    const Element& e = h.elements[i];
    auto find = [&](const char* a, const char* b) {
      for (int k = 0; k < static_cast<int>(e.properties.size()); ++k)
        if (e.properties[k].name == a || (b && e.properties[k].name == b)) return k;
      return -1;
    };
    if (e.name == "vertex") {
      h.vertex = i;
      int* role[3] = {&h.x, &h.y, &h.z};
      const char* axis[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        *role[a] = find(axis[a], nullptr);
        if (*role[a] < 0)
          throw InputError(name, e.line, std::string("element vertex has no property ") + axis[a]);
        if (e.properties[*role[a]].list)
          throw InputError(name, e.line, std::string("property ") + axis[a] + " of element vertex is a list");
      }
    } else if (e.name == "face") {
      h.face = i;
      h.indices = find("vertex_indices", "vertex_index");
      if (h.indices < 0)
        throw InputError(name, e.line, "element face has no list property vertex_indices (or vertex_index)");
      const Property& p = e.properties[h.indices];
      if (!p.list) throw InputError(name, e.line, "property " + p.name + " of element face is not a list");
      if (!is_integral(p.value))
        throw InputError(name, e.line, "the vertex indices of element face are of type " +
                                           std::string(name_of(p.value)) + ", not an integer type");
    }
  }
  return h;
}

}  // namespace psp::ply
