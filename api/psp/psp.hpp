/// \file psp.hpp
/// \brief The public API of psp-exact: exact, certified Plücker-space
/// partition trees (Mount & Pu) of polygon scenes, and the independent
/// checker of such trees.
///
/// Everything here is exact: coordinates are rationals (GMP), every sign is
/// decided exactly. One include gives it all:
/// \code
///   #include <psp/psp.hpp>
///   psp::Scene scene = psp::load_scene("scene.off");
///   psp::Tree tree = psp::build(scene, psp::default_window(scene), {psp::Trim::V});
///   psp::QueryResult r = tree.query({0, 0, -1}, {1, 1, 5});
/// \endcode
/// docs/api.md has a complete program; docs/conventions.md the conventions
/// (SPEC: the window, line directions, trims).
#pragma once

#include "exact/core/scene.hpp"
#include "exact/core/source.hpp"
#include "exact/core/version.hpp"
#include "exact/core/window.hpp"
#include "exact/tools/audit.hpp"
#include "exact/tools/pipeline.hpp"
#include "exact/query/pvs.hpp"
#include "exact/query/pvs_cell_files.hpp"
#include "exact/query/visible.hpp"
#include "exact/query/visible_files.hpp"
#include "exact/tools/pictures/render.hpp"
#include "exact/tree/query.hpp"
#include "exact/tree/tree.hpp"
#include "exact/tree/trim.hpp"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace psp {

/// The library's version, "MAJOR.MINOR.PATCH".
inline std::string version() { return kVersion; }

// ------------------------------------------------------------- scenes ---

/// Reads an OFF or OBJ scene (by extension). Throws psp::InputError naming
/// the file and line of any malformed, non-planar or non-convex face.
Scene load_scene(const std::string& path);
/// The same with the faces grouped into objects for from-region queries:
/// "faces", "groups" (OBJ g/o), "components" or "ranges:A-B,C-D"
/// (exact/core/mesh_objects.hpp); "" takes the file's "# psp-objects:"
/// comment, else each face is its own object.
Scene load_scene(const std::string& path, const std::string& objects);

/// A scene from the text of an OFF file (`name` is used in error messages).
Scene scene_from_off(const std::string& off_text, const std::string& name = "scene.off");

/// A scene from polygons given by their vertices (each a convex planar
/// polygon, vertices in order). Throws psp::InputError naming the polygon
/// ("NAME: polygon K: what") for a bad one.
Scene scene_from_polygons(const std::vector<std::vector<Point3>>& polygons,
                          const std::string& name = "polygons");

/// A scene from a vertex table and faces that index it, like an OFF file's
/// two sections (the faces share the table, as a parsed file's do). Each face
/// must be a convex planar polygon, vertices in order. Throws psp::InputError
/// naming the face ("NAME: face K: what") for an index out of range or a bad
/// face.
Scene scene_from_mesh(std::vector<Point3> vertices, const std::vector<std::vector<std::uint32_t>>& faces,
                      const std::string& name = "mesh");

/// Parses a window "x0,y0,x1,y1,z" (exact rationals such as "1/3" or "0.25").
Window window_from_string(const std::string& text);

// --------------------------------------------------------------- trees ---

/// How to build a tree.
struct BuildOptions {
  Trim trim = Trim::CG;                   ///< none, C, G, CG, V or CGV (SPEC §6)
  ArithMode arithmetic = ArithMode::Filtered;  ///< Exact, Filtered (exact; the default) or Double
  bool certify = false;                   ///< also write the certificate of every decision
  long max_nodes = 0;                     ///< stop (BuildLimitExceeded) beyond this many nodes; 0: none
  double time_limit = 0;                  ///< seconds; 0: none
};

/// A built tree together with the scene it belongs to.
class Tree {
 public:
  /// The tree, trimmed as asked.
  const PspTree& tree() const { return tree_; }
  const Scene& scene() const { return *scene_; }
  /// The header: the source polygon (SPEC §8; a window's four corners).
  const Source& source() const { return tree_.source; }
  /// The window when the header is one (SPEC §2), else none.
  const std::optional<Window>& window() const { return tree_.window; }
  Trim trim() const { return trim_; }
  TreeStats stats() const { return tree_.stats(); }
  double seconds() const { return seconds_; }

  /// What the tree answers for the directed line p -> q (exact): its leaf,
  /// the polygons it stabs and, for lines through the window, the first one.
  QueryResult query(const Point3& p, const Point3& q) const;

  /// The tree in the PSPTREE text format (docs/tree-format.md).
  std::string text() const;
  /// The certificate (docs/certificate-format.md); empty unless built with
  /// `certify`.
  const std::string& certificate() const { return certificate_; }
  /// Decisions no certificate could be given for (then check_tree() rejects).
  long uncertified() const { return uncertified_; }

 private:
  friend Tree build(const Scene&, const Source&, const BuildOptions&);
  std::shared_ptr<const Scene> scene_;
  PspTree tree_;
  Trim trim_ = Trim::None;
  std::string certificate_;
  long uncertified_ = 0;
  double seconds_ = 0;
};

/// Builds the exact tree of the scene behind the window (SPEC §2-§6).
/// Throws std::invalid_argument for a trim the scene does not support (V,
/// CGV: polygons that reach the window's plane or overlap), and
/// BuildLimitExceeded when a limit of the options is reached.
Tree build(const Scene& scene, const Window& window, const BuildOptions& options = {});
/// The same behind any convex planar source polygon (SPEC §8: make_source,
/// parse_source): its k edge lines are the header, the tree's lines cross it
/// along n_S. A window's source_of() gives the window's tree, node for node.
Tree build(const Scene& scene, const Source& source, const BuildOptions& options = {});

// ------------------------------------------------- from-region queries ---

/// Is the target (one face, or an object: several faces) VISIBLE from the
/// window (SPEC §8): do the lines crossing the window's interior upwards
/// whose first hit lies in the target have interior in line space? A
/// VISIBLE answer carries a rational witness p -> q (p strictly inside the
/// window, q strictly inside a target face, the segment missing every other
/// closed polygon, checked exactly). proofs-notes/from-region.md.
VisibleAnswer visible(const Scene& scene, const Window& window, const std::vector<int>& target,
                      const VisibleOptions& options = {});
/// The same from any convex planar source polygon (SPEC §8: make_source or
/// parse_source("x,y,z;x,y,z;..."); the lines leave it along n_S).
VisibleAnswer visible(const Scene& scene, const Source& source, const std::vector<int>& target,
                      const VisibleOptions& options = {});

/// The potentially visible set (SPEC §8): every object of the scene (its
/// faces, OBJ groups, components or ranges as read; each face by default)
/// VISIBLE with its witness or HIDDEN, from the source; or from a view
/// cell (VISIBLE iff from one of its six faces, each facing out).
/// options.shard/shards pick every N-th object, options.jobs threads.
PvsResult pvs(const Scene& scene, const Source& source, const PvsOptions& options = {});
PvsResult pvs(const Scene& scene, const ViewCell& cell, const PvsOptions& options = {});

/// The same, every object's proof written into `dir` as it is answered:
/// the directory `psp pvs --certify DIR` writes (a view cell as cell 0 of
/// --cells), which check_pvs(dir) verifies. The entries no longer hold the
/// proofs. An object with a fact that could not be certified gets no files
/// and is listed in `uncertified` as (cell, object), cell -1 for a source.
/// Throws std::invalid_argument when `dir` holds another scene's PVS.
struct CertifiedPvs {
  PvsResult result;
  long written = 0;
  std::vector<std::pair<int, int>> uncertified;
};
CertifiedPvs pvs_certified(const Scene& scene, const Source& source, const std::string& dir,
                           PvsOptions options = {});
CertifiedPvs pvs_certified(const Scene& scene, const ViewCell& cell, const std::string& dir,
                           PvsOptions options = {});

// ------------------------------------------------------------ pictures ---

/// The view from a point of the window (docs/render.md): a pinhole camera at
/// `options.eye` (strictly inside the window) looking towards +z, each
/// pixel's ray answered exactly by the tree (ViewPixel::visible, ::leaf).
/// Throws std::invalid_argument when the view cannot be taken.
View render(const Tree& tree, const ViewOptions& options);
/// The options of a view from the window's centre.
ViewOptions centre_view(const Window& window, int width = 256, int height = 256);
/// The same from a source's centre (its corners' centroid), looking along n_S.
ViewOptions centre_view(const Source& source, int width = 256, int height = 256);
/// Writes the view's picture, PNG or SVG by the extension of `path`
/// (atomically: the file is complete or absent).
void save_view(const View& view, const std::string& path);

// -------------------------------------------------- the independent checker ---

/// What the independent checker (checker/, which shares nothing of the
/// solver but numbers, Plücker primitives and the scene reader) says.
struct CheckResult {
  bool verified = false;   ///< the tree is proved right
  bool malformed = false;  ///< an input is not in its format
  std::string message;     ///< the verdict line: VERIFIED ... or REJECTED: why
  long nodes = 0, leaves = 0;
  double seconds = 0;
};

/// Checks a tree and its certificate (texts in the documented formats)
/// against the scene; without a certificate only the tree's consistency.
CheckResult check_tree(const Scene& scene, const std::string& tree_text, const std::string& certificate_text = "");
/// Checks a built tree with its own certificate (built with `certify`).
CheckResult check_tree(const Tree& tree);

/// Checks a from-region answer (SPEC §8) with the independent checker: the
/// texts psp visible --certify writes (visible_certificate_files(scene,
/// source, target, answer) of an answer found with VisibleOptions::certify:
/// scene OFF, query, certificate). `message` is the verdict; `answer` the
/// proven "VISIBLE" or "HIDDEN" once verified.
struct VisibleCheck {
  bool verified = false, malformed = false;
  std::string message, answer;
  double seconds = 0;
};
VisibleCheck check_visible(const std::string& scene_off, const std::string& query_text,
                           const std::string& certificate_text);

/// Checks a certified PVS directory with the independent checker: what
/// `psp pvs --certify DIR` writes for one source (write_pvs_scene,
/// write_pvs_object) or, with --cells, for view cells (write_pvs_cell,
/// write_pvs_cell_object of pvs_cell_object_files(cell, entry); each face
/// derived by the checker from cell.pspcell). docs/visible-certificate-format.md.
struct PvsCheck {
  bool verified = false, malformed = false, limit_exceeded = false;
  std::string message;          ///< the summary line: VERIFIED ... or REJECTED: ...
  long visible = 0, hidden = 0;  ///< verified answers (per cell and object with cells)
  struct Rejection {
    std::string file, message;  ///< which file, and why (naming cell, object and face)
  };
  std::vector<Rejection> rejected;
  struct Cell {
    long cell = 0, visible = 0, hidden = 0, rejected = 0;
  };
  std::vector<Cell> cells;  ///< a DIR of view cells: per cell, in order
  double seconds = 0;
};
PvsCheck check_pvs(const std::string& dir, double time_limit = 0);

/// Audits a tree that comes without a certificate (e.g. from a float
/// implementation) against the exact tree: every wrong node, with the exact
/// reason. Throws psp::check::MalformedFile for a malformed tree text.
AuditReport audit(const Scene& scene, const std::string& tree_text);

}  // namespace psp
