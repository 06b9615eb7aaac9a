// libFuzzer target: the tree-file reader rejects malformed input with a
// message (std::runtime_error), never a crash.
#include "checker/checker.hpp"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    (void)psp::check::read_tree_file(in, "fuzz.psptree");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
