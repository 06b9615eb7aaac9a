// libFuzzer target: the OFF and OBJ scene parsers must reject any input with
// an InputError, never crash, hang or exhaust memory.
#include "exact/core/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (int obj = 0; obj < 2; ++obj) {
    try {
      const psp::Scene s = obj ? psp::parse_obj(text, "fuzz.obj") : psp::parse_off(text, "fuzz.off");
      (void)psp::edge_lines(s);
    } catch (const psp::InputError&) {
    }
  }
  return 0;
}
