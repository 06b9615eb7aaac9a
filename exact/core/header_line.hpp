// The header line of the tree and certificate files (docs/tree-format.md,
// docs/certificate-format.md): SPEC §2's `window x0 y0 x1 y1 z` when the
// source is a window's (window_of), otherwise `source K x,y,z ...` with the
// K corners as exact rationals -- a line of format PSPTREE 1.2 / PSPCERT 1.1.
#pragma once

#include "exact/core/source.hpp"

#include <string>

namespace psp {

// True when the header needs the `source` line (no window gives it).
bool needs_source_line(const Source& source);

// The line, with its newline.
std::string header_line(const Source& source);

// The minor version of a file with this header: 2 (trees) or 1
// (certificates) for a source line, else `otherwise`.
int tree_minor_version(const Source& source, int otherwise);
int certificate_minor_version(const Source& source);

// For people: "window x0,y0,x1,y1,z" or "source x,y,z;x,y,z;...".
std::string describe_header(const Source& source);

}  // namespace psp
