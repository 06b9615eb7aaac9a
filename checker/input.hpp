// The checker's input files: a path, or `-` for standard input. Its own
// (the checker shares no command-line code with psp); docs/trust-base.md.
#pragma once

#include "exact/core/scene.hpp"

#include <fstream>
#include <iostream>
#include <string>

namespace psp::check {

class Input {
 public:
  // False when the file cannot be opened (standard input always can).
  bool open(const std::string& path) {
    stdin_ = path == "-";
    name_ = stdin_ ? "stdin" : path;
    if (stdin_) return true;
    file_.open(path, std::ios::binary);
    return static_cast<bool>(file_);
  }
  std::istream& stream() { return stdin_ ? static_cast<std::istream&>(std::cin) : file_; }
  // The FILE of "FILE:LINE: reason".
  const std::string& name() const { return name_; }
  Scene scene() { return stdin_ ? read_scene(std::cin, name_) : read_scene(name_); }

 private:
  bool stdin_ = false;
  std::string name_;
  std::ifstream file_;
};

}  // namespace psp::check
