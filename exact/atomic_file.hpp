// Writing a file all at once: the text goes to a temporary file beside the
// target, which is renamed over it only when complete, so a failure never
// leaves half a file behind.
#pragma once

#include <string>

namespace psp {

// Throws std::runtime_error (naming the path) when the file cannot be written.
void write_file_atomically(const std::string& path, const std::string& contents);

// mkdir -p: creates the directory and its missing parents; throws
// std::runtime_error naming the one that cannot be made.
void make_directories(const std::string& path);

}  // namespace psp
