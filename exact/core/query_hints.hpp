// The text of the query comments of a scene file (docs/conventions.md):
//   # psp-source: x,y,z;x,y,z;x,y,z[;...]   the source polygon (exact rationals)
//   # psp-target: face K | object K | every face | every object
//   # psp-objects: C[*R] C[*R] ...           objects as runs of consecutive faces
// The readers (text_input.hpp's Tokens for OFF and OBJ, ply_header.cpp for
// PLY's "comment psp-source: ...") collect them with "# psp-window:" into a
// text::FileHints, which the Mesh carries; mesh_scene checks the target and
// the objects against the file's faces and keeps each value as a string in
// the Scene (source_hint, target_hint, objects_hint).
#pragma once

#include "exact/core/scene.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace psp {

namespace text {

// The psp comments of one scene file as written (values trimmed), and the
// line each was on (0: absent; binary PLY's header lines count too).
struct FileHints {
  std::optional<std::string> window, source, target, objects;
  int window_line = 0, source_line = 0, target_line = 0, objects_line = 0;
};

// Reads any psp comment out of `comment` (the text after '#', or after
// PLY's "comment") into `hints`. The window, the source and the target are
// checked at once, and a second source, target or objects comment is an
// error: each an InputError naming `line`. A comment with "psp-window:" is
// only a window. No tag, no change.
void hint_comment(const std::string& name, int line, std::string_view comment, FileHints& hints);

// Once every face of the file is read: the objects cover exactly `faces`,
// the target's face or object exists. Throws an InputError naming the
// comment's line ("psp query comment: ...").
void check_file_hints(const std::string& name, const FileHints& hints, long faces);

}  // namespace text

// Each parse_* throws std::invalid_argument naming what is wrong.

// At least three points making a convex planar polygon (polygon_defect).
std::vector<Point3> parse_source_hint(const std::string& text);
std::string source_hint(const std::vector<Point3>& source);

struct TargetHint {
  enum Kind { Face, Object, EveryFace, EveryObject } kind = EveryObject;
  long index = -1;  // the face or object (Face, Object)
};
TargetHint parse_target_hint(const std::string& text);
std::string target_hint(const TargetHint& target);

// The object of each of `faces` faces: "5*3 1" is 0,0,0,0,0,1,1,1,1,1,2,2,2,2,2,3.
// The counts must add up to `faces`.
std::vector<int> parse_objects_hint(const std::string& text, long faces);
// Run lengths of object ids 0,0,..,1,.. (throws std::invalid_argument when
// the ids are not numbered in face order, one run each).
std::string objects_hint(const std::vector<int>& object);

// A scene's "# psp-objects:" comment as its objects (object_of_polygon,
// names "object K"), when it has no objects yet; no comment, no change.
// Throws std::invalid_argument when the counts do not cover the faces.
void apply_objects_hint(Scene& scene);

// The hints of a parsed scene against its faces: the target's face or
// object exists, "object K" has objects, the objects cover every face.
// Throws std::invalid_argument.
void check_query_hints(const Scene& scene);
// The same for the hints' text and a count of faces.
void check_query_hints(const std::optional<std::string>& target, const std::optional<std::string>& objects,
                       long faces);

}  // namespace psp
