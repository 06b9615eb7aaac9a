// Scenes for SPEC §8's from-region queries (issue 12): a scene, a source
// polygon, a target and, where the construction decides it, the answer.
//
// Every generator is exact and reproducible: integer or dyadic-rational
// coordinates, SplitMix64 for every random choice (no standard library
// distribution), so one (parameters, seed) gives one scene on every machine.
// docs/query-scenes.md describes each scene and proves its known answer.
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/window.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace psp {

// What SPEC §8 answers for the target: known by construction, or not.
enum class Expected { Unknown, Visible, Hidden };
std::string to_string(Expected e);  // "unknown", "visible", "hidden"

struct Segment3 {
  Point3 p, q;
};

// An axis-aligned box [lo, hi] (lo < hi on every axis): a PVS view cell.
struct ViewCell {
  Point3 lo, hi;
};

// The six faces of a view cell, each a source polygon facing out of the
// cell (-x, +x, -y, +y, -z, +z): a line from the cell's interior leaves it
// through one of them, so the cell's PVS is the union of theirs.
std::vector<std::vector<Point3>> view_cell_faces(const ViewCell& cell);

constexpr int kEveryObject = -1;  // target: every object (the source's PVS)

struct QueryScene {
  std::string name;  // the generator and its parameters, e.g. "slit k=8 seed=1"
  Scene scene;
  // The object of each polygon (object.size() == scene.polygons.size()).
  // Objects are numbered in face order and each is a run of consecutive
  // faces (0,0,0,1,1,2,...), so a file can store them as run lengths.
  std::vector<int> object;
  // A convex planar polygon, not a scene polygon; its vertex order gives
  // n_S by the right-hand rule, and the query's lines leave it along n_S.
  std::vector<Point3> source;
  int target = kEveryObject;  // an object id, or kEveryObject
  Expected expected = Expected::Unknown;
  std::string reason;  // one line: why `expected` holds (or why it is not known)
  // When expected == Visible: p in the source's interior, q in the interior
  // of a target face, n_S . (q - p) > 0, and [p, q] meets no other polygon.
  std::optional<Segment3> witness;
  std::optional<ViewCell> view_cell;  // the cell `source` is a face of, if any
};

// The polygon indices of an object (of every polygon for kEveryObject).
std::vector<int> object_faces(const QueryScene& q, int object);
int object_count(const QueryScene& q);

// ---- the city: boxes on a street grid, view cells on the streets --------

struct CityOptions {
  int boxes = 100;           // N >= 1
  std::uint64_t seed = 1;
  int box_faces = 5;         // 5 or 6 quads, 10 or 12 triangles (5 and 10: no bottom)
  bool ground = true;        // one ground quad under the whole city (object N)
  int view_cell = 0;         // which street-level view cell (any index >= 0)
};

// N boxes, four lots to a block, blocks on a grid with streets between;
// the source is a face of a small view cell in a street at eye height, the
// target a box drawn from the seed. The layout depends on (N, seed) only;
// the view cell and the target also on view_cell. Throws
// std::invalid_argument for bad options.
QueryScene city_scene(const CityOptions& options);
// Polygons a city of these options has: N * box_faces (+1 with the ground).
long city_polygon_count(const CityOptions& options);

// ---- the terrain: a height field ---------------------------------------

struct TerrainOptions {
  int cells = 10;  // an n x n grid of square cells, 2 n^2 triangles (n >= 1)
  std::uint64_t seed = 1;
};

// Triangles over the grid (heights integers in [0, 24]), a small vertical
// source beside the x = 0 side, above every height, looking across (+x);
// every face is a target (kEveryObject; each face is its own object).
QueryScene terrain_scene(const TerrainOptions& options);

// ---- adversarial apertures, each with its answer by construction ---------

struct ApertureOptions {
  std::string name;        // one of aperture_names()
  int k = 8;               // the small quantity is 16 * 2^-k (1 <= k <= 60)
  std::uint64_t seed = 1;  // jitter that keeps the answer
  int grid = 4;            // mesh-crack: cells per side of the wall's grid (1..48)
  // Keep the source an axis-aligned square facing +z (the jitter then only
  // turns and mirrors about z and translates): SPEC §2's window is the
  // source whenever every polygon lies above it.
  bool upright = false;
};

struct ApertureInfo {
  std::string name;
  Expected expected;
  std::string summary;
};
// THE table of apertures (name, answer, one line), in a fixed order.
const std::vector<ApertureInfo>& apertures();
std::vector<std::string> aperture_names();

// Throws std::invalid_argument for an unknown name or a parameter out of range.
QueryScene aperture_scene(const ApertureOptions& options);

// The source as SPEC §2's window, when it is one -- an axis-aligned
// rectangle counter-clockwise from +z -- and every polygon lies strictly
// above it: then the PSP tree of that window is the source's own.
std::optional<Window> source_window(const QueryScene& q);

// ---- files: the query in OFF comments (docs/conventions.md) --------------

// OFF text of the scene with the query in comment lines after the header:
// "# psp-source:", "# psp-target:", "# psp-objects:" (read back by
// read_scene into the Scene's hints), and for people "# psp-query:",
// "# psp-expected:", "# psp-witness:", "# psp-view-cell:". `window`, if
// given, is written as "# psp-window:" too.
std::string query_scene_off(const QueryScene& q, const Window* window = nullptr);

// The query parts of a scene read from a file, from its hints: throws
// std::invalid_argument when it has no "psp-source" or a hint is out of
// range. expected is Unknown (files do not carry answers back).
QueryScene query_scene_from_hints(const Scene& scene);

}  // namespace psp
