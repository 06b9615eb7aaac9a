#include "exact/core/header_line.hpp"

#include "exact/core/window.hpp"

namespace psp {

bool needs_source_line(const Source& source) { return !window_of(source); }

std::string header_line(const Source& source) {
  if (const auto w = window_of(source))
    return "window " + to_string(w->x0) + ' ' + to_string(w->y0) + ' ' + to_string(w->x1) + ' ' +
           to_string(w->y1) + ' ' + to_string(w->z) + '\n';
  std::string line = "source " + std::to_string(source.corners.size());
  for (const auto& c : source.corners) line += ' ' + to_string(c.x) + ',' + to_string(c.y) + ',' + to_string(c.z);
  return line + '\n';
}

int tree_minor_version(const Source& source, int otherwise) { return needs_source_line(source) ? 2 : otherwise; }

int certificate_minor_version(const Source& source) { return needs_source_line(source) ? 1 : 0; }

std::string describe_header(const Source& source) {
  if (const auto w = window_of(source)) return "window " + to_string(*w);
  return "source " + to_string(source);
}

}  // namespace psp
