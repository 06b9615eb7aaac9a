// psp render SCENE [--window ...|--source ...|--source-face K] [--tree TREE] [--view x,y,z] [--size WxH] [--fov R]
//            [--what view|scene] --out F.png|F.svg [--export-visible F.obj|F.ply] [--dot F.dot]
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/exit_status.hpp"
#include "cli/input.hpp"
#include "cli/query_options.hpp"
#include "cli/render_query.hpp"
#include "cli/scene_source.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/core/header_line.hpp"
#include "exact/tools/pictures/export.hpp"
#include "exact/tools/pictures/render.hpp"
#include "exact/tools/pictures/scene_picture.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/tools/tree_file.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

namespace psp::cli {

namespace {

std::string extension(const std::string& path) {
  const auto slash = path.find_last_of('/'), dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = path.substr(dot + 1);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return e;
}

// "--opt": the file's extension, which must be one of `allowed`.
std::string checked_extension(const Args& args, const std::string& opt, std::initializer_list<const char*> allowed) {
  const std::string path = args.get(opt), e = extension(path);
  std::string names;
  for (const char* a : allowed) {
    if (e == a) return e;
    names += std::string(names.empty() ? "" : " or ") + "." + a;
  }
  throw UsageError("psp render: --" + opt + " '" + path + "': unknown extension (want " + names + ")");
}

std::vector<Rat> rationals(const std::string& opt, const std::string& text, size_t count) {
  std::vector<Rat> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    const auto r = parse_rational(item);
    if (!r.ok) throw UsageError("psp render: --" + opt + " '" + text + "': " + r.error);
    out.push_back(r.value);
  }
  if (out.size() != count)
    throw UsageError("psp render: --" + opt + " '" + text + "': needs " + std::to_string(count) +
                     " comma-separated numbers");
  return out;
}

std::pair<int, int> image_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  auto side = [&](const std::string& s) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos) return -1;
    return std::stoi(s);
  };
  const int w = x == std::string::npos ? -1 : side(text.substr(0, x));
  const int h = x == std::string::npos ? -1 : side(text.substr(x + 1));
  if (w < 1 || h < 1 || w > 8192 || h > 8192)
    throw UsageError("psp render: --size '" + text + "': want WxH with 1 <= W, H <= 8192 (e.g. 256x256)");
  return {w, h};
}

// The tree to answer from: the file's, or one built now (V by default).
PspTree load_or_build(const Args& args, const Scene& scene, const Source& source,
                      const std::unique_ptr<check::TreeFile>& file) {
  if (file) {
    try {
      return tree_from_file(scene, *file);
    } catch (const std::invalid_argument& e) {
      throw UsageError("psp render: " + args.get("tree") + ": " + e.what());
    }
  }
  Trim mode;
  try {
    mode = parse_trim(args.get("trim", "v"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("psp render: ") + e.what());
  }
  if (mode == Trim::V || mode == Trim::CGV)
    if (auto why = visibility_unsupported(scene, source))
      throw UsageError("psp render: " + *why + " (--trim cg renders without the visibility map)");
  PipelineOptions o;
  o.leaves.skeleton = false;
  o.leaves.emptiness = mode == Trim::G || mode == Trim::CG || mode == Trim::CGV;  // G needs it, V does not
  return trim(build_tree(scene, source, o).tree, mode);
}

}  // namespace

int cmd_render(int argc, char** argv) {
  std::vector<OptionSpec> specs = {
      {"window", true, "x0,y0,x1,y1,z (exact rationals); default: the tree file's header, else the scene's (as psp build)"},
      {"tree", true, "answer from this tree file (docs/tree-format.md); default: build the tree now"},
      {"trim", true, "without --tree: the tree to build, v (default), cgv, none, c, g or cg"},
      {"view", true, "x,y,z: the eye, strictly inside the window or source (default: its centre)"},
      {"size", true, "WxH pixels (default 256x256; the scene picture 640x480)"},
      {"fov", true, "half-width of the field of view, an exact rational > 0 (default 1: 90 degrees)"},
      {"what", true, "view (default: the eye's view, answered by the tree), scene (a 3-D picture), or pvs / "
                     "visible (the scene picture with from-region answers and witness lines)"},
      {"out", true, "the picture: F.png or F.svg"},
      {"export-visible", true, "F.obj or F.ply: the polygons, grouped visible / hidden from the view"},
      {"dot", true, "F.dot: the tree's top levels as Graphviz DOT"},
      {"dot-depth", true, "levels in --dot (default 4)"},
      {"help", false, "this help"},
  };
  const auto mesh_specs = mesh_options();
  specs.insert(specs.end() - 1, mesh_specs.begin(), mesh_specs.end());
  const auto query_specs = render_query_options();
  specs.insert(specs.end() - 1, query_specs.begin(), query_specs.end());
  Args args("render", argc, argv, 2, specs);
  if (args.has("help")) {
    std::cout << "usage: psp render SCENE --out F.png|F.svg [options]   (SCENE or --tree may be -: stdin)\n"
              << Args::usage(specs)
              << "The view: pixel (i, j) is the ray from the eye towards (u_i, w_j, 1), u_i = R(2i+1-W)/W,\n"
                 "w_j = R(2j+1-H)/W; its colour is the polygon the tree says it sees first (exact),\n"
                 "darker where the leaf changes, magenta where the ray's line lies on a leaf boundary.\n"
                 "The scene picture is display only (doubles). See docs/render.md.\n"
              << kExitCodesHelp;
    return kExitOk;
  }
  // Every option is checked before any work, so a bad one costs nothing.
  if (args.positional().size() != 1)
    throw UsageError(args.positional().empty() ? "psp render: missing the scene file"
                                               : "psp render: unexpected argument '" + args.positional()[1] + "'");
  if (!args.has("out")) throw UsageError("psp render: give --out F.png or F.svg");
  const std::string out_kind = checked_extension(args, "out", {"png", "svg"});
  const std::string export_kind =
      args.has("export-visible") ? checked_extension(args, "export-visible", {"obj", "ply"}) : "";
  const std::string what = args.get("what", "view");
  if (what == "pvs" || what == "visible") {
    if (args.has("tree") || args.has("export-visible") || args.has("dot"))
      throw UsageError("psp render: --what " + what + " draws answers of psp " + what + ": no --tree, --export-visible or --dot");
    return render_query(args, what);
  }
  if (what != "view" && what != "scene")
    throw UsageError("psp render: --what '" + what + "': want view, scene, pvs or visible");
  const int dot_depth = static_cast<int>(args.get_int("dot-depth", 4, 0, 64));
  ViewOptions view;
  std::tie(view.width, view.height) = image_size(args.get("size", "256x256"));
  if (args.has("fov")) view.half_width = rationals("fov", args.get("fov"), 1)[0];

  claim_stdin("render", {{"the scene", args.positional()[0]}, {"--tree", args.get("tree")}});
  const Scene scene = read_scene_file(args, args.positional()[0], mesh_options_of(args));
  std::unique_ptr<check::TreeFile> file;
  if (args.has("tree")) {
    InputFile in(args.get("tree"), "tree file");
    try {
      file = std::make_unique<check::TreeFile>(check::read_tree_file(in.stream(), in.name()));
    } catch (const check::MalformedFile& e) {
      throw UsageError(std::string("psp render: ") + e.what());
    }
  }
  // The header: the tree file's; an explicit --window, --source or
  // --source-face must be it. Without a file, as psp build chooses.
  const bool given = args.has("window") || args.has("source") || args.has("source-face");
  const Source source = file && !given ? file->source : choose_source(args, scene);
  if (file && !same_corners(source, file->source)) {
    const auto w = window_of(source), fw = window_of(file->source);
    throw UsageError(w && fw ? "psp render: --window " + to_string(*w) + " is not the tree file's window " +
                                   to_string(*fw)
                             : "psp render: the " + describe_header(source) + " is not the tree file's " +
                                   describe_header(file->source));
  }
  if (args.has("view")) {
    const auto v = rationals("view", args.get("view"), 3);
    view.eye = {v[0], v[1], v[2]};
  } else {
    view.eye = source_centre(source);
  }
  if (const std::string why = view_problem(source, view); !why.empty()) throw UsageError("psp render: " + why);

  // The tree (and the view) only when something needs them.
  const bool need_view = what == "view" || !export_kind.empty();
  std::unique_ptr<PspTree> tree;
  if (need_view || args.has("dot")) tree = std::make_unique<PspTree>(load_or_build(args, scene, source, file));
  View v;
  if (need_view) v = render_view(*tree, scene, view);

  // Everything is staged in temporaries and renamed at the end: an error
  // before that leaves nothing behind (TemporaryFile removes them).
  std::vector<std::unique_ptr<TemporaryFile>> files;
  auto stage = [&](const std::string& path, const std::string& text) {
    files.push_back(std::make_unique<TemporaryFile>(path));
    files.back()->stream() << text;
  };
  if (what == "view") {
    stage(args.get("out"), out_kind == "png" ? png_bytes(view_image(v)) : view_svg(v));
  } else {
    ScenePictureOptions so;
    if (args.has("size")) so.width = view.width, so.height = view.height;
    so.view = view;
    stage(args.get("out"), out_kind == "png" ? png_bytes(scene_image(scene, source, so)) : scene_svg(scene, source, so));
  }
  const std::string about = "view from " + to_string(view.eye.x) + "," + to_string(view.eye.y) + "," +
                            to_string(view.eye.z) + ", " + describe_header(source);
  if (export_kind == "obj") stage(args.get("export-visible"), obj_text(scene, v.polygons_seen, {}, about));
  if (export_kind == "ply") stage(args.get("export-visible"), ply_text(scene, v.polygons_seen, {}, about));
  if (args.has("dot")) stage(args.get("dot"), tree_dot(*tree, dot_depth));
  for (auto& f : files) f->commit();

  if (need_view) {
    std::string ids;
    for (int id : v.polygons_seen) ids += (ids.empty() ? "" : ",") + std::to_string(id);
    std::cout << "render: " << view.width * view.height << " pixels, " << v.polygons_seen.size()
              << " polygons seen (" << (ids.empty() ? "none" : ids) << "), " << v.boundary_pixels
              << " boundary pixels, " << v.leaves_seen << " leaves seen -> " << args.get("out") << '\n';
  } else {
    std::cout << "render: scene picture of " << scene.polygons.size() << " polygons -> " << args.get("out") << '\n';
  }
  return kExitOk;
}

}  // namespace psp::cli
