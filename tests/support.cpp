#include "support.hpp"

#include "exact/core/json_read.hpp"
#include "exact/core/plucker.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/polyhedra/vector_store.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace psp::test {

std::string data_path(const std::string& name) { return std::string(PSP_TEST_DATA) + "/" + name; }

Scene scene_from_text(const std::string& off_text, const std::string& name) {
  return parse_off(off_text, name);
}

std::vector<Vector> load_vectors() {
  std::ifstream in(data_path("vectors/expected.json"));
  std::stringstream buf;
  buf << in.rdbuf();
  const JsonValue doc = parse_json(buf.str());
  std::vector<Vector> out;
  for (const auto& [name, v] : doc.fields) {
    Vector x;
    x.name = name;
    x.scene = read_scene(data_path("vectors/" + v["file"].as_string()));
    const auto& w = v["window"];
    x.window = parse_window(w["x0"].as_string() + "," + w["y0"].as_string() + "," +
                            w["x1"].as_string() + "," + w["y1"].as_string() + "," +
                            w["z"].as_string());
    x.leaves = v["untrimmed"]["leaves"].as_int();
    x.transparent_leaves = v["untrimmed"]["transparent_leaves"].as_int();
    x.nodes = v["untrimmed"]["nodes"].as_int();
    x.height = static_cast<int>(v["untrimmed"]["height"].as_int());
    x.c_leaves = v["C"]["leaves"].as_int();
    x.c_nodes = v["C"]["nodes"].as_int();
    x.g_leaves = v["G"]["leaves"].as_int();
    x.g_nodes = v["G"]["nodes"].as_int();
    x.cg_leaves = v["CG"]["leaves"].as_int();
    x.cg_nodes = v["CG"]["nodes"].as_int();
    out.push_back(std::move(x));
  }
  return out;
}

namespace {
Rat unit(SplitMix64& rng) {  // uniform in the open interval (0, 1)
  const std::int64_t den = 1 << 20;
  Rat r(rng.uniform(1, den - 1), den);
  r.canonicalize();  // gmpxx needs lowest terms
  return r;
}
}  // namespace

TestLine random_window_line(SplitMix64& rng, const Window& w) {
  Point3 p{w.x0 + (w.x1 - w.x0) * unit(rng), w.y0 + (w.y1 - w.y0) * unit(rng), w.z};
  const Rat span = (w.x1 - w.x0) + (w.y1 - w.y0);
  Point3 q{p.x + span * (2 * unit(rng) - 1), p.y + span * (2 * unit(rng) - 1),
           p.z + span * unit(rng)};
  return {p, q};
}

std::optional<int> locate_leaf(const PspTree& tree, const Vec6<Int>& line) {
  int v = 0;
  while (!tree.nodes[static_cast<size_t>(v)].is_leaf()) {
    const Node& n = tree.nodes[static_cast<size_t>(v)];
    const int s = sign(side(line, tree.lines[static_cast<size_t>(n.split)].plucker));
    if (s == 0) return std::nullopt;
    v = s > 0 ? n.child[0] : n.child[1];
  }
  return v;
}

FilteredGram filtered_gram(const Generators<Int>& gens) {
  std::vector<std::array<double, 6>> approx;
  std::vector<long> bits;
  for (size_t i = 0; i < gens.size(); ++i) {
    approx.push_back(Filter<Int>::approx(gens[i]).v);
    long b = 0;
    for (const auto& x : gens[i]) b = std::max(b, bit_length(x));
    bits.push_back(b);
  }
  return FilteredGram(gens, approx, bits);
}

Polygon polygon_of(const std::vector<Point3>& vertices) {
  Polygon p;
  p.vertices = vertices;
  return p;
}

std::vector<int> cgv_visible_faces(const Scene& scene, const Window& window) {
  return cgv_visible_faces(scene, source_of(window));
}

std::vector<int> cgv_visible_faces(const Scene& scene, const Source& source) {
  PipelineOptions o;
  o.leaves.emptiness = true;
  const PspTree cgv = timed_trim(build_tree(scene, source, o).tree, Trim::CGV).tree;
  std::vector<int> seen;
  for (const auto& n : cgv.nodes)
    if (n.is_leaf() && n.visible >= 0 && n.emptiness == Emptiness::NonEmpty) seen.push_back(n.visible);
  std::sort(seen.begin(), seen.end());
  seen.erase(std::unique(seen.begin(), seen.end()), seen.end());
  return seen;
}

std::vector<Frame> all_frames() {
  std::vector<Frame> frames;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs)
      frames.push_back({{p[0], p[1], p[2]}, {signs & 1 ? -1 : 1, signs & 2 ? -1 : 1, signs & 4 ? -1 : 1}});
  return frames;
}

std::vector<Point3> mapped(const Frame& f, const std::vector<Point3>& v) {
  std::vector<Point3> out;
  for (const auto& p : v) out.push_back(f(p));
  if (f.mirrors()) std::reverse(out.begin(), out.end());
  return out;
}

std::string temporary_directory(const std::string& stem) {
  std::string name = "/tmp/" + stem + "-XXXXXX";
  if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("cannot make a directory like " + name);
  return name;
}

std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Polygon quad(Rat x0, Rat y0, Rat x1, Rat y1, Rat z) {
  Polygon p;
  p.vertices = {{x0, y0, z}, {x1, y0, z}, {x1, y1, z}, {x0, y1, z}};
  return p;
}

Scene walled_box() {
  Scene s;
  auto quad = [&](Point3 a, Point3 b, Point3 c, Point3 d) { s.polygons.push_back(polygon_of({a, b, c, d})); };
  quad({0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0});
  quad({0, 0, 0}, {0, 4, 0}, {0, 4, 4}, {0, 0, 4});
  quad({4, 0, 0}, {4, 0, 4}, {4, 4, 4}, {4, 4, 0});
  quad({0, 0, 0}, {0, 0, 4}, {4, 0, 4}, {4, 0, 0});
  quad({0, 4, 0}, {4, 4, 0}, {4, 4, 4}, {0, 4, 4});
  // The roof, around the hole [1,3]^2.
  quad({0, 0, 4}, {4, 0, 4}, {4, 1, 4}, {0, 1, 4});
  quad({0, 3, 4}, {4, 3, 4}, {4, 4, 4}, {0, 4, 4});
  quad({0, 1, 4}, {1, 1, 4}, {1, 3, 4}, {0, 3, 4});
  quad({3, 1, 4}, {4, 1, 4}, {4, 3, 4}, {3, 3, 4});
  quad({1, 1, 8}, {3, 1, 8}, {3, 3, 8}, {1, 3, 8});    // 9: above the hole
  quad({10, 0, 1}, {11, 0, 1}, {11, 1, 1}, {10, 1, 1});  // 10: beside the box
  return s;
}

}  // namespace psp::test
