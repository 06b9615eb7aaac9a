#include "cli/query_options.hpp"

#include "cli/scene_source.hpp"
#include "exact/core/mesh_objects.hpp"
#include "exact/core/query_hints.hpp"
#include "exact/query/pvs.hpp"

#include <sstream>

namespace psp::cli {

namespace {

[[noreturn]] void usage(const Args& args, const std::string& what) {
  throw UsageError("psp " + args.command() + ": " + what);
}

long index_in(const Args& args, const std::string& option, const std::string& text, size_t count,
              const std::string& what) {
  char* end = nullptr;
  const long k = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end || k < 0 || static_cast<size_t>(k) >= count)
    usage(args, "--" + option + " '" + text + "': want " + what + " in 0.." + std::to_string(count ? count - 1 : 0));
  return k;
}

// A polygon given inline ("x,y,z;...") or as a file of exactly one face.
std::vector<Point3> polygon_argument(const Args& args, const std::string& option) {
  const std::string text = args.get(option);
  try {
    if (text.find(';') != std::string::npos) return parse_source_hint(text);
    const Scene one = read_scene_file(args, text, MeshOptions{});
    if (one.polygons.size() != 1)
      usage(args, "--" + option + " " + text + ": the file must hold exactly one face (it has " +
                      std::to_string(one.polygons.size()) + ")");
    return one.polygons[0].vertices;
  } catch (const std::invalid_argument& e) {
    usage(args, "--" + option + ": " + e.what());
  }
}

}  // namespace

std::vector<OptionSpec> header_options() {
  return {
      {"source", true, "x,y,z;x,y,z;... or a one-face OFF file: the source polygon (lines leave it along n_S)"},
      {"source-face", true, "K: face K of the scene is the source"},
  };
}

std::vector<OptionSpec> source_options() {
  std::vector<OptionSpec> out = header_options();
  out.push_back({"objects", true, "faces (default), groups, components or ranges:A-B,C-D: the scene's objects"});
  return out;
}

std::vector<OptionSpec> target_options() {
  return {
      {"target", true, "x,y,z;x,y,z;... or a one-face file: a target polygon added to the scene"},
      {"target-face", true, "K or K,L,...: the target, one face or an object of several (face indices)"},
      {"target-object", true, "NAME or K: the target, an object (--objects or the scene's psp-objects)"},
  };
}

Scene load_query_scene(const Args& args) {
  Scene scene;
  if (args.has("objects") && !args.has("random")) {
    if (args.positional().empty()) usage(args, "missing the scene file");
    MeshOptions o = mesh_options_of(args);
    try {
      o.objects = parse_objects_option(args.get("objects"));
    } catch (const std::invalid_argument& e) {
      usage(args, std::string("--objects: ") + e.what());
    }
    scene = read_scene_file(args, args.positional()[0], o);
  } else {
    scene = load_scene(args);
  }
  if (!args.has("objects")) {
    try {
      apply_objects_hint(scene);
    } catch (const std::invalid_argument& e) {
      usage(args, std::string("the scene's psp-objects comment: ") + e.what());
    }
  }
  return scene;
}

Source choose_source(const Args& args, const Scene& scene) {
  const int given = args.has("source") + args.has("source-face") + args.has("window");
  if (given > 1) usage(args, "give one of --source, --source-face and --window");
  try {
    if (args.has("source")) return make_source(polygon_argument(args, "source"));
    if (args.has("source-face")) {
      const long k = index_in(args, "source-face", args.get("source-face"), scene.polygons.size(), "a face index");
      return make_source(scene.polygons[static_cast<size_t>(k)].vertices);
    }
    if (scene.source_hint && !args.has("window")) return parse_source(*scene.source_hint);
    return source_of(choose_window(args, scene));
  } catch (const std::invalid_argument& e) {
    usage(args, e.what());
  }
}

std::string source_origin(const Args& args, const Scene& scene) {
  if (args.has("source")) return "--source";
  if (args.has("source-face")) return "face " + args.get("source-face");
  if (scene.source_hint && !args.has("window")) return "psp-source comment";
  return "window " + to_string(choose_window(args, scene));
}

std::vector<int> choose_target(const Args& args, Scene& scene) {
  const int given = args.has("target") + args.has("target-face") + args.has("target-object");
  if (given > 1) usage(args, "give one of --target, --target-face and --target-object");
  std::vector<int> out;
  if (args.has("target")) {
    Polygon p;
    p.vertices = polygon_argument(args, "target");
    if (auto defect = polygon_defect(p)) usage(args, "--target: " + *defect);
    scene.polygons.push_back(std::move(p));
    if (!scene.object_of_polygon.empty()) {
      scene.object_of_polygon.push_back(static_cast<int>(scene.object_names.size()));
      scene.object_names.push_back("target");
    }
    return {static_cast<int>(scene.polygons.size() - 1)};
  }
  if (args.has("target-face")) {
    std::stringstream in(args.get("target-face"));
    std::string part;
    while (std::getline(in, part, ','))
      out.push_back(static_cast<int>(index_in(args, "target-face", part, scene.polygons.size(), "a face index")));
    if (out.empty()) usage(args, "--target-face needs at least one face");
    return out;
  }
  const auto faces = scene_objects(scene);
  if (args.has("target-object")) {
    const std::string name = args.get("target-object");
    for (size_t o = 0; o < faces.size(); ++o)
      if (object_name(scene, o) == name) return faces[o];
    return faces[static_cast<size_t>(index_in(args, "target-object", name, faces.size(), "an object name or index"))];
  }
  if (scene.target_hint) {
    const TargetHint t = parse_target_hint(*scene.target_hint);
    if (t.kind == TargetHint::Face) return {static_cast<int>(t.index)};
    if (t.kind == TargetHint::Object && static_cast<size_t>(t.index) < faces.size())
      return faces[static_cast<size_t>(t.index)];
  }
  usage(args, "give the target: --target POLY, --target-face K or --target-object NAME");
}

}  // namespace psp::cli
