// Input files of a command: a path, or `-` for standard input, which one
// run can read only once (docs/exit-codes.md: two `-` are a usage error).
#pragma once

#include "exact/core/scene.hpp"

#include <fstream>
#include <iostream>
#include <istream>
#include <string>
#include <utility>
#include <vector>

namespace psp::cli {

inline bool is_stdin(const std::string& path) { return path == "-"; }

// The FILE of "FILE:LINE: reason": "stdin" for `-`.
inline std::string input_name(const std::string& path) { return is_stdin(path) ? "stdin" : path; }

// Each input as {what it is, its path}. Throws UsageError when two of them
// are `-`, naming both; call it before reading anything.
void claim_stdin(const std::string& command, const std::vector<std::pair<std::string, std::string>>& inputs);

// The file, or std::cin for `-`. Throws InputError(path, 0, "cannot open
// the WHAT") when the file cannot be opened.
class InputFile {
 public:
  InputFile(const std::string& path, const std::string& what);
  std::istream& stream() { return stdin_ ? static_cast<std::istream&>(std::cin) : file_; }
  std::string name() const { return input_name(path_); }

 private:
  std::string path_;
  bool stdin_;
  std::ifstream file_;
};

// read_scene of the file, or of standard input for `-`.
Scene read_scene_input(const std::string& path);

}  // namespace psp::cli
