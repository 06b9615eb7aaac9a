// libFuzzer target: the checker treats a certificate as hostile input. The
// scene and tree are fixed (the shared vector one_above, its tree); the
// certificate is fuzzed. Any verdict is fine; a crash, hang or leak is not.
// The input is split at the first NUL: before it the tree, after it the
// certificate (so both readers see mutations).
#include "checker/checker.hpp"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

namespace {
const psp::Scene& scene() {
  static const psp::Scene s = psp::parse_off("OFF\n3 1 0\n1 1 3\n3 1 2\n2 3 4\n3 0 1 2\n", "one_above.off");
  return s;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const auto cut = input.find('\0');
  std::istringstream tree(cut == std::string::npos ? std::string() : input.substr(0, cut));
  std::istringstream cert(cut == std::string::npos ? input : input.substr(cut + 1));
  (void)psp::check::check(scene(), tree, "fuzz.psptree", &cert, "fuzz.pspcert");
  return 0;
}
