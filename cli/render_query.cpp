#include "cli/render_query.hpp"

#include "cli/exit_status.hpp"
#include "cli/query_options.hpp"
#include "exact/core/atomic_file.hpp"
#include "exact/core/exit_codes.hpp"
#include "exact/query/pvs.hpp"
#include "exact/tools/pictures/image_io.hpp"
#include "exact/tools/pictures/scene_picture.hpp"

#include <iostream>
#include <sstream>

namespace psp::cli {

std::vector<OptionSpec> render_query_options() {
  std::vector<OptionSpec> out = source_options();
  const auto t = target_options();
  out.insert(out.end(), t.begin(), t.end());
  out.push_back({"no-witnesses", false, "with --what pvs|visible: no witness lines"});
  return out;
}

int render_query(const Args& args, const std::string& what) {
  Scene scene = load_query_scene(args);
  const Source source = choose_source(args, scene);
  ScenePictureOptions so;
  if (args.has("size")) {
    std::stringstream in(args.get("size"));
    char x = 0;
    if (!(in >> so.width >> x >> so.height) || x != 'x' || so.width < 16 || so.height < 16 || so.width > 8192 ||
        so.height > 8192)
      throw UsageError("psp render: --size '" + args.get("size") + "': want WxH, 16..8192 each");
  }
  so.source = source.corners;
  so.answers.assign(scene.polygons.size(), -1);
  long visible = 0, hidden = 0;
  auto record = [&](const std::vector<int>& faces, const VisibleAnswer& a) {
    for (const int f : faces) so.answers[static_cast<size_t>(f)] = a.visible ? 1 : 0;
    (a.visible ? visible : hidden) += 1;
    if (a.witness && !args.has("no-witnesses")) so.witnesses.push_back(*a.witness);
  };
  if (what == "visible") {
    const std::vector<int> target = choose_target(args, scene);
    // The occluders pale, the target in colour, whatever its answer.
    so.answers.assign(scene.polygons.size(), 0);
    const VisibleAnswer a = visible_from(scene, source, target);
    record(target, a);
    for (const int f : target) so.answers[static_cast<size_t>(f)] = 1;
  } else {
    for (const auto& e : pvs(scene, source, scene_objects(scene)).entries) record(e.faces, e.answer);
  }
  const std::string out = args.get("out");
  const bool png = out.size() >= 4 && out.compare(out.size() - 4, 4, ".png") == 0;
  // A dummy window: the picture draws the source instead.
  const Window w{0, 0, 1, 1, 0};
  write_file_atomically(out, png ? png_bytes(scene_image(scene, w, so)) : scene_svg(scene, w, so));
  std::cout << "render: " << what << " from the source " << to_string(source) << ": " << visible << " VISIBLE, "
            << hidden << " HIDDEN, " << so.witnesses.size() << " witness lines -> " << out << '\n';
  return kExitOk;
}

}  // namespace psp::cli
