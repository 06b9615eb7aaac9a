// Exports of what the library computed, for other tools: the top of a tree
// as Graphviz DOT, and polygons (visible / hidden from a view) and segments
// as OBJ and PLY. Coordinates in OBJ and PLY are written as doubles (%.17g:
// exact for integers below 2^53): those files are for display.
#pragma once

#include "exact/tree/tree.hpp"

#include <string>
#include <vector>

namespace psp {

// The tree's nodes of depth <= max_depth: internal nodes name their split
// (an edge line with its polygon, or a separator), leaves their label (the
// visible polygon of a V tree, else the stabbed set) and emptiness; an
// internal node at max_depth stands for its whole subtree ("N-node subtree").
std::string tree_dot(const PspTree& tree, int max_depth);

// A segment p -> q, e.g. a witness line (SPEC §8) or a pixel's ray.
struct Segment {
  Point3 p, q;
};

// The polygons, those whose id is in `visible` in group "visible", the rest
// in group "hidden", then the segments as "l" elements in group "segments".
std::string obj_text(const Scene& scene, const std::vector<int>& visible, const std::vector<Segment>& segments,
                     const std::string& comment = "");
// ASCII PLY: one face per polygon with its colour (the view's palette when
// visible, grey when hidden), the segments as an "edge" element.
std::string ply_text(const Scene& scene, const std::vector<int>& visible, const std::vector<Segment>& segments,
                     const std::string& comment = "");

}  // namespace psp
