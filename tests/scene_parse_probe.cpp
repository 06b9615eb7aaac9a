// scene_parse_probe FILE: parses a scene file (OFF or OBJ) and prints how
// many polygons and polygon vertices it has; exit 1 with the error message
// when the file is malformed. For measuring the parser alone (time, peak
// memory) and for the command-line tests of its limits.
#include "exact/core/scene.hpp"

#include <cstdio>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: scene_parse_probe FILE\n");
    return 2;
  }
  try {
    const psp::Scene s = psp::read_scene(argv[1]);
    size_t corners = 0;
    for (const auto& p : s.polygons) corners += p.vertices.size();
    std::printf("polygons %zu corners %zu\n", s.polygons.size(), corners);
    return 0;
  } catch (const psp::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
