// psp mesh-info SCENE [--objects faces|groups|components|ranges:A-B,...]
//                     [--triangulate] [--skip-degenerate] [--json]
// A quick look at a mesh file as psp reads it: faces, vertices, distinct
// edges (boundary, non-manifold), objects, bounding box, read time.
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/input.hpp"
#include "cli/json.hpp"
#include "cli/scene_source.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/mesh_edges.hpp"
#include "exact/core/mesh_scene.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace psp::cli {

namespace {

constexpr std::size_t kListedObjects = 20;   // in the text output
constexpr std::size_t kJsonObjects = 1000;   // in --json

double since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// Processor time too: on a shared machine the wall time says little.
double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", s);
  return buf;
}

// An exact number for a person: itself when short, else ~ its double.
std::string shown(const Rat& x) {
  const std::string s = to_string(x);
  if (s.size() <= 20) return s;
  char buf[40];
  std::snprintf(buf, sizeof buf, "~%.9g", x.get_d());
  return buf;
}

std::string json_double(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace

int cmd_mesh_info(int argc, char** argv) {
  std::vector<OptionSpec> specs = {
      {"objects", true, "faces (default), groups (OBJ g/o), components, or ranges:A-B,C-D (face numbers)"},
      {"json", false, "print one JSON object on stdout"},
      {"quiet", false, "no notes on stderr"},
      {"help", false, "this help"},
  };
  const auto mesh_specs = mesh_options();
  specs.insert(specs.begin() + 1, mesh_specs.begin(), mesh_specs.end());
  Args args("mesh-info", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp mesh-info SCENE.off|SCENE.obj|SCENE.ply|- [options]   (-: stdin)\n"
              << Args::usage(specs)
              << "Prints what psp reads from the file: faces and vertices, the polygons they make, the\n"
                 "distinct edges (an edge shared by two faces is one), boundary edges (one face) and\n"
                 "non-manifold ones (three or more), the objects with their polygon counts, and the\n"
                 "exact bounding box. See docs/conventions.md, \"Mesh input\".\n"
              << kExitCodesHelp;
    return kExitOk;
  }
  if (args.positional().size() != 1)
    throw UsageError(args.positional().empty() ? "psp mesh-info: missing the scene file"
                                               : "psp mesh-info: unexpected argument '" + args.positional()[1] + "'");
  const std::string path = args.positional()[0];
  MeshOptions options = mesh_options_of(args);
  try {
    options.objects = parse_objects_option(args.get("objects", "faces"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("psp mesh-info: ") + e.what());
  }

  const auto start = std::chrono::steady_clock::now();
  const double cpu_start = cpu_seconds();
  MeshReport report;
  Mesh mesh = is_stdin(path) ? read_mesh(std::cin, input_name(path)) : read_mesh(path);
  const MeshFormat format = mesh.format;
  const std::size_t groups = mesh.groups.size();
  Scene scene;
  try {
    scene = mesh_scene(std::move(mesh), options, &report);
  } catch (const std::invalid_argument& e) {  // a range past the end of the file
    throw UsageError(std::string("psp mesh-info: ") + e.what());
  }
  const double read_seconds = since(start), read_cpu = cpu_seconds() - cpu_start;
  const std::string note = describe(report);
  if (!note.empty() && !args.has("quiet"))
    std::cerr << "psp mesh-info: " << input_name(path) << ": " << note << '\n';

  const auto edges_start = std::chrono::steady_clock::now();
  const MeshEdges edges = mesh_edges(scene);
  const double edge_seconds = since(edges_start), edge_cpu = cpu_seconds() - cpu_start - read_cpu;

  std::size_t sizes[3] = {0, 0, 0};  // triangles, quads, larger
  for (const Polygon& p : scene.polygons) ++sizes[p.vertices.size() == 3 ? 0 : p.vertices.size() == 4 ? 1 : 2];
  std::vector<std::size_t> per_object(object_count(scene), 0);
  for (std::size_t k = 0; k < scene.polygons.size(); ++k) ++per_object[object_of(scene, k)];
  bool have_box = false;
  Rat lo[3], hi[3];
  for (const Polygon& p : scene.polygons)
    for (const Point3& v : static_cast<const PolygonVertices&>(p.vertices)) {
      const Rat* c[3] = {&v.x, &v.y, &v.z};
      for (int a = 0; a < 3; ++a) {
        if (!have_box || *c[a] < lo[a]) lo[a] = *c[a];
        if (!have_box || *c[a] > hi[a]) hi[a] = *c[a];
      }
      have_box = true;
    }
  const std::string objects_by = args.get("objects", "faces");
  const std::string objects_kind = objects_by.substr(0, objects_by.find(':'));

  if (args.has("json")) {
    JsonObject j = json_document("mesh-info");
    j.add("file", input_name(path)).add("format", format_name(format));
    j.add("file_faces", static_cast<long>(report.file_faces))
        .add("file_vertices", static_cast<long>(report.file_vertices))
        .add("groups", static_cast<long>(groups));
    j.add("faces", static_cast<long>(scene.polygons.size()))
        .add("triangles", static_cast<long>(sizes[0]))
        .add("quads", static_cast<long>(sizes[1]))
        .add("larger_faces", static_cast<long>(sizes[2]))
        .add("vertices", static_cast<long>(edges.vertices))
        .add("edges", static_cast<long>(edges.edges.size()))
        .add("boundary_edges", static_cast<long>(edges.boundary()))
        .add("non_manifold_edges", static_cast<long>(edges.non_manifold()))
        .add("edge_lines", static_cast<long>(edges.lines))
        .add("skipped_degenerate", static_cast<long>(report.skipped_degenerate))
        .add("ear_clipped", static_cast<long>(report.ear_clipped))
        .add("fanned", static_cast<long>(report.fanned))
        .add("objects_by", objects_kind)
        .add("objects", static_cast<long>(per_object.size()));
    if (objects_kind == "faces") {
      j.raw("object_list", "null");  // the faces again
    } else {
      std::vector<std::string> list;
      for (std::size_t k = 0; k < per_object.size() && k < kJsonObjects; ++k)
        list.push_back(
            JsonObject().add("name", object_name(scene, k)).add("faces", static_cast<long>(per_object[k])).str());
      j.raw("object_list", json_array(list)).add("object_list_truncated", per_object.size() > kJsonObjects);
    }
    if (have_box) {
      std::vector<std::string> exact, approx;
      for (int a = 0; a < 3; ++a) {
        exact.push_back(json_quote(to_string(lo[a])));
        exact.push_back(json_quote(to_string(hi[a])));
        approx.push_back(json_double(lo[a].get_d()));
        approx.push_back(json_double(hi[a].get_d()));
      }
      j.raw("bbox", json_array(exact)).raw("bbox_approx", json_array(approx));
    } else {
      j.raw("bbox", "null").raw("bbox_approx", "null");
    }
    j.add("read_seconds", read_seconds).add("read_cpu_seconds", read_cpu);
    j.add("edge_seconds", edge_seconds).add("edge_cpu_seconds", edge_cpu);
    std::cout << j.str() << '\n';
    return kExitOk;
  }
  std::cout << "mesh " << input_name(path) << " (" << format_name(format) << "): " << report.file_faces << " faces, "
            << report.file_vertices << " vertices in the file\n";
  std::cout << "faces: " << scene.polygons.size() << " (" << sizes[0] << " triangles, " << sizes[1]
            << " quads, " << sizes[2] << " larger)";
  if (!note.empty()) std::cout << "; " << note;
  std::cout << '\n';
  std::cout << "vertices: " << edges.vertices << " distinct positions\n";
  std::cout << "edges: " << edges.edges.size() << " distinct, " << edges.boundary() << " boundary (one face), "
            << edges.non_manifold() << " non-manifold (3+ faces), on " << edges.lines << " distinct lines\n";
  std::cout << "objects (" << objects_kind << "): " << per_object.size() << '\n';
  // Each face its own object: the list would be the faces again.
  const std::size_t listed = objects_kind == "faces" ? 0 : std::min(per_object.size(), kListedObjects);
  for (std::size_t k = 0; k < listed; ++k)
    std::cout << "  " << object_name(scene, k) << ": " << per_object[k] << (per_object[k] == 1 ? " face\n" : " faces\n");
  if (listed && per_object.size() > listed) std::cout << "  ... (" << per_object.size() - listed << " more)\n";
  if (have_box)
    std::cout << "bounding box: [" << shown(lo[0]) << ", " << shown(hi[0]) << "] x [" << shown(lo[1]) << ", "
              << shown(hi[1]) << "] x [" << shown(lo[2]) << ", " << shown(hi[2]) << "]\n";
  else
    std::cout << "bounding box: none (no faces)\n";
  std::cout << "read " << seconds(read_seconds) << " (cpu " << seconds(read_cpu) << "), edges "
            << seconds(edge_seconds) << " (cpu " << seconds(edge_cpu) << ")\n";
  return kExitOk;
}

}  // namespace psp::cli
