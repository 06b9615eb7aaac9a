#include "mesh_files.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace psp::test {

namespace {

std::string decimal(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

bool is_float(const std::string& t) { return t == "float" || t == "float32" || t == "double" || t == "float64"; }

// A value as ASCII PLY writes it: integers without a point.
std::string text_value(const std::string& type, double v) {
  return is_float(type) ? decimal(v) : std::to_string(static_cast<long long>(v));
}

}  // namespace

std::string ply_bytes(const std::string& type, double value, bool big) {
  std::uint64_t u = 0;
  std::size_t n = 0;
  if (type == "float" || type == "float32") {
    const float f = static_cast<float>(value);
    std::uint32_t b;
    std::memcpy(&b, &f, 4);
    u = b;
    n = 4;
  } else if (type == "double" || type == "float64") {
    std::memcpy(&u, &value, 8);
    n = 8;
  } else {
    const auto i = static_cast<long long>(value);
    u = static_cast<std::uint64_t>(i);
    n = type == "char" || type == "int8" || type == "uchar" || type == "uint8"     ? 1
        : type == "short" || type == "int16" || type == "ushort" || type == "uint16" ? 2
                                                                                      : 4;
  }
  std::string out(n, '\0');
  for (std::size_t k = 0; k < n; ++k) out[big ? n - 1 - k : k] = static_cast<char>((u >> (8 * k)) & 0xff);
  return out;
}

std::string as_off(const MeshText& m) {
  std::ostringstream o;
  o << "OFF\n" << m.vertices.size() << ' ' << m.faces.size() << " 0\n";
  for (const auto& v : m.vertices) o << decimal(v[0]) << ' ' << decimal(v[1]) << ' ' << decimal(v[2]) << '\n';
  for (const auto& f : m.faces) {
    o << f.size();
    for (int i : f) o << ' ' << i;
    o << '\n';
  }
  return o.str();
}

std::string as_obj(const MeshText& m) {
  std::ostringstream o;
  o << "# the tests' mesh\nmtllib none.mtl\no mesh\n";
  for (const auto& v : m.vertices) o << "v " << decimal(v[0]) << ' ' << decimal(v[1]) << ' ' << decimal(v[2]) << '\n';
  o << "vt 0 0\nvn 0 0 1\ns off\n";
  const long nv = static_cast<long>(m.vertices.size());
  for (std::size_t k = 0; k < m.faces.size(); ++k) {
    o << 'f';
    // Every index form: i, i/t, i//n, i/t/n, and negative (relative) ones.
    for (std::size_t j = 0; j < m.faces[k].size(); ++j) {
      const long i = m.faces[k][j];
      switch ((k + j) % 5) {
        case 0: o << ' ' << i + 1; break;
        case 1: o << ' ' << i + 1 << "/1"; break;
        case 2: o << ' ' << i + 1 << "//1"; break;
        case 3: o << ' ' << i + 1 << "/1/1"; break;
        default: o << ' ' << i - nv << "/1/1"; break;
      }
    }
    o << '\n';
  }
  return o.str();
}

std::string as_ply(const MeshText& m, const PlyLayout& l) {
  const bool ascii = l.format == "ascii", big = l.format == "binary_big_endian";
  std::ostringstream h;
  h << "ply\nformat " << l.format << " 1.0\ncomment the tests' mesh\nobj_info nothing\n";
  h << "element vertex " << m.vertices.size() << '\n';
  if (l.extras) h << "property uchar red\n";
  h << "property " << l.coordinate << " x\nproperty " << l.coordinate << " y\n";
  if (l.extras) h << "property list uchar short junk\n";
  h << "property " << l.coordinate << " z\n";
  if (l.extras) h << "property float nx\nelement material 2\nproperty int id\nproperty list int double values\n";
  h << "element face " << m.faces.size() << '\n';
  if (l.extras) h << "property int label\n";
  h << "property list " << l.count << ' ' << l.index << " vertex_indices\n";
  if (l.extras) h << "property uchar flags\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n";
  h << "end_header\n";
  std::string body;
  // One record: (type, value) pairs; ascii puts them on one line.
  auto record = [&](const std::vector<std::pair<std::string, double>>& values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (ascii) body += (i ? " " : "") + text_value(values[i].first, values[i].second);
      else body += ply_bytes(values[i].first, values[i].second, big);
    }
    if (ascii) body += '\n';
  };
  for (const auto& v : m.vertices) {
    std::vector<std::pair<std::string, double>> r;
    if (l.extras) r.push_back({"uchar", 7});
    r.push_back({l.coordinate, v[0]});
    r.push_back({l.coordinate, v[1]});
    if (l.extras) r.insert(r.end(), {{"uchar", 2}, {"short", -1}, {"short", 2}});
    r.push_back({l.coordinate, v[2]});
    if (l.extras) r.push_back({"float", 0.5});
    record(r);
  }
  if (l.extras)
    for (int k = 0; k < 2; ++k) {
      std::vector<std::pair<std::string, double>> r = {{"int", k}, {"int", k + 1}};
      for (int j = 0; j <= k; ++j) r.push_back({"double", 1.5});
      record(r);
    }
  for (std::size_t k = 0; k < m.faces.size(); ++k) {
    std::vector<std::pair<std::string, double>> r;
    if (l.extras) r.push_back({"int", static_cast<double>(k)});
    r.push_back({l.count, static_cast<double>(m.faces[k].size())});
    for (int i : m.faces[k]) r.push_back({l.index, static_cast<double>(i)});
    if (l.extras) r.push_back({"uchar", 3});
    record(r);
  }
  if (l.extras) record({{"int", 0}, {"int", 1}});
  return h.str() + body;
}

std::string temp_file(const std::string& content, const std::string& suffix) {
  char name[] = "/tmp/psp-mesh-input-XXXXXX";
  const int fd = mkstemp(name);
  REQUIRE(fd >= 0);
  close(fd);
  const std::string path = std::string(name) + suffix;
  std::rename(name, path.c_str());
  std::ofstream(path, std::ios::binary) << content;
  return path;
}

std::string input_error(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace psp::test
