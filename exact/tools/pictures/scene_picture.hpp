// The 3-D SCENE picture: the polygons, the window (the source) and the view
// point with its field of view, seen from an oblique camera and drawn by the
// painter's algorithm. This picture is DISPLAY ONLY: its geometry is in
// doubles, its depth order is by polygon centroid (which can be wrong for
// interlocking polygons), and nothing in it is an answer of the library --
// the exact answers are the view's (render.hpp).
#pragma once

#include "exact/core/source.hpp"
#include "exact/core/window.hpp"
#include "exact/tools/pictures/image_io.hpp"
#include "exact/tools/pictures/render.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace psp {

struct ScenePictureOptions {
  int width = 640, height = 480;
  double azimuth_degrees = -60, elevation_degrees = 22;  // where the camera stands, seen from the scene
  std::optional<ViewOptions> view;  // draws the view point and its field of view
  // From-region answers (psp render --what pvs|visible): the source polygon
  // drawn instead of the window; per polygon 1 VISIBLE (its colour), 0
  // HIDDEN (pale grey), -1 not asked (empty: no answers); witness segments.
  std::vector<Point3> source;
  std::vector<int> answers;
  std::vector<std::pair<Point3, Point3>> witnesses;
};

// The tree's source (or window) is drawn, unless o.source names another.
std::string scene_svg(const Scene& scene, const Source& source, const ScenePictureOptions& o);
Image scene_image(const Scene& scene, const Source& source, const ScenePictureOptions& o);
std::string scene_svg(const Scene& scene, const Window& window, const ScenePictureOptions& o);
Image scene_image(const Scene& scene, const Window& window, const ScenePictureOptions& o);

}  // namespace psp
