// Test helpers for mesh input (issue 12): one mesh written as OFF, OBJ and
// PLY (ascii, binary little and big endian, with properties and elements
// the reader must skip), temporary files, and the error an input raises.
#pragma once

#include "exact/core/scene.hpp"

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace psp::test {

struct MeshText {
  std::vector<std::array<double, 3>> vertices;
  std::vector<std::vector<int>> faces;
};

std::string as_off(const MeshText& m);
std::string as_obj(const MeshText& m);

struct PlyLayout {
  std::string format = "ascii";  // ascii, binary_little_endian, binary_big_endian
  std::string coordinate = "double";  // float, double, int, short, uchar, ...
  std::string count = "uchar", index = "int";
  bool extras = true;  // skipped properties and elements around the ones read
};
std::string as_ply(const MeshText& m, const PlyLayout& layout = {});

// Raw bytes of a value of a PLY type, in the layout's byte order.
std::string ply_bytes(const std::string& type, double value, bool big_endian);

// A file under /tmp with this content and suffix (removed by the caller).
std::string temp_file(const std::string& content, const std::string& suffix);
// The message of the InputError f throws ("" when it throws none).
std::string input_error(const std::function<void()>& f);

}  // namespace psp::test
