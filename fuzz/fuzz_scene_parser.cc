// libFuzzer target: the OFF, OBJ and PLY scene parsers must reject any
// input with an InputError, never crash, hang or exhaust memory. Each input
// is also read with every mesh option (triangulation, skipping, objects),
// and its distinct edges are listed.
#include "exact/core/mesh_edges.hpp"
#include "exact/core/mesh_scene.hpp"
#include "exact/core/scene.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const char* name : {"fuzz.off", "fuzz.obj", "fuzz.ply"}) {
    try {
      const psp::Scene s = psp::mesh_scene(psp::parse_mesh(text, name));
      (void)psp::edge_lines(s);
    } catch (const psp::InputError&) {
    }
    try {
      psp::MeshOptions o;
      o.triangulate = o.skip_degenerate = true;
      o.objects.by = size % 2 ? psp::ObjectsBy::Components : psp::ObjectsBy::Groups;
      const psp::Scene s = psp::mesh_scene(psp::parse_mesh(text, name), o);
      (void)psp::mesh_edges(s);
    } catch (const psp::InputError&) {
    }
  }
  return 0;
}
