#include "exact/tree/trim.hpp"

#include "exact/tree/visibility.hpp"

#include <functional>
#include <stdexcept>

namespace psp {

namespace {

// Copies the nodes reachable from the root of `scratch` (whose children
// were built bottom-up) into pre-order, fixing parents, depths and threads.
PspTree renumber(const PspTree& like, const std::vector<Node>& scratch, std::int32_t root) {
  PspTree out;
  out.source = like.source;
  out.window = like.window;
  out.header = like.header;
  out.lines = like.lines;
  out.normals = like.normals;
  out.polygon_first_line = like.polygon_first_line;
  std::function<std::int32_t(std::int32_t, std::int32_t, std::int32_t)> copy =
      [&](std::int32_t v, std::int32_t parent, std::int32_t depth) {
        const auto id = static_cast<std::int32_t>(out.nodes.size());
        out.nodes.push_back(scratch[static_cast<size_t>(v)]);
        Node& n = out.nodes.back();
        n.parent = parent;
        n.depth = depth;
        if (!scratch[static_cast<size_t>(v)].is_leaf()) {
          const std::int32_t a = copy(scratch[static_cast<size_t>(v)].child[0], id, depth + 1);
          const std::int32_t b = copy(scratch[static_cast<size_t>(v)].child[1], id, depth + 1);
          out.nodes[static_cast<size_t>(id)].child[0] = a;
          out.nodes[static_cast<size_t>(id)].child[1] = b;
        }
        return id;
      };
  copy(root, -1, 0);
  out.thread_leaves();
  return out;
}

bool same_visibility(const Node& a, const Node& b) {
  if (a.stabs.empty() && b.stabs.empty()) return true;
  return a.stabs.size() == 1 && b.stabs.size() == 1 && a.stabs[0] == b.stabs[0];
}

Emptiness merged_emptiness(Emptiness a, Emptiness b) {
  if (a == Emptiness::NonEmpty || b == Emptiness::NonEmpty) return Emptiness::NonEmpty;
  if (a == Emptiness::Empty && b == Emptiness::Empty) return Emptiness::Empty;
  return Emptiness::Unknown;
}

}  // namespace

PspTree trim_constant_visibility(const PspTree& t) {
  std::vector<Node> scratch;
  std::function<std::int32_t(std::int32_t)> walk = [&](std::int32_t v) -> std::int32_t {
    const Node& n = t.nodes[static_cast<size_t>(v)];
    Node copy = n;
    if (n.is_leaf()) {
      scratch.push_back(copy);
      return static_cast<std::int32_t>(scratch.size()) - 1;
    }
    const std::int32_t a = walk(n.child[0]);
    const std::int32_t b = walk(n.child[1]);
    const Node& x = scratch[static_cast<size_t>(a)];
    const Node& y = scratch[static_cast<size_t>(b)];
    if (x.is_leaf() && y.is_leaf() && same_visibility(x, y)) {
      copy.split = -1;
      copy.child[0] = copy.child[1] = -1;
      copy.stabs = x.stabs;
      copy.emptiness = merged_emptiness(x.emptiness, y.emptiness);
    } else {
      copy.child[0] = a;
      copy.child[1] = b;
    }
    scratch.push_back(copy);
    return static_cast<std::int32_t>(scratch.size()) - 1;
  };
  const std::int32_t root = walk(0);
  return renumber(t, scratch, root);
}

PspTree trim_empty(const PspTree& t) {
  std::vector<Node> scratch;
  const std::int32_t kEmpty = -2;
  std::function<std::int32_t(std::int32_t)> walk = [&](std::int32_t v) -> std::int32_t {
    const Node& n = t.nodes[static_cast<size_t>(v)];
    if (n.is_leaf()) {
      if (n.emptiness == Emptiness::Unknown)
        throw std::logic_error("G trimming needs every leaf's emptiness");
      if (n.emptiness == Emptiness::Empty) return kEmpty;
      scratch.push_back(n);
      return static_cast<std::int32_t>(scratch.size()) - 1;
    }
    const std::int32_t a = walk(n.child[0]);
    const std::int32_t b = walk(n.child[1]);
    if (a == kEmpty && b == kEmpty) return kEmpty;
    if (a == kEmpty || b == kEmpty) {
      // The parent is replaced by the surviving subtree; what was recorded
      // at the parent still holds for every real line of it.
      const std::int32_t keep = a == kEmpty ? b : a;
      Node& k = scratch[static_cast<size_t>(keep)];
      k.records.insert(k.records.begin(), n.records.begin(), n.records.end());
      return keep;
    }
    Node copy = n;
    copy.child[0] = a;
    copy.child[1] = b;
    scratch.push_back(copy);
    return static_cast<std::int32_t>(scratch.size()) - 1;
  };
  std::int32_t root = walk(0);
  if (root == kEmpty) {  // the whole window holds no real line: keep one empty leaf
    Node leaf = t.nodes[0];
    leaf.split = -1;
    leaf.child[0] = leaf.child[1] = -1;
    leaf.stabs.clear();
    leaf.emptiness = Emptiness::Empty;
    scratch.push_back(leaf);
    root = static_cast<std::int32_t>(scratch.size()) - 1;
  }
  return renumber(t, scratch, root);
}

PspTree trim(const PspTree& t, Trim mode) {
  switch (mode) {
    case Trim::None: return t;
    case Trim::C: return trim_constant_visibility(t);
    case Trim::G: return trim_empty(t);
    case Trim::CG: return trim_constant_visibility(trim_empty(t));
    case Trim::V: return trim_visibility(t, scene_of(t), false);
    case Trim::CGV: return trim_visibility(trim_empty(t), scene_of(t), true);
  }
  return t;
}

Scene scene_of(const PspTree& t) {
  Scene s;
  for (int k = 0; k < t.polygon_count(); ++k) {
    Polygon p;
    for (int e = t.polygon_first_line[static_cast<size_t>(k)]; e < t.polygon_first_line[static_cast<size_t>(k) + 1]; ++e)
      p.vertices.push_back(t.lines[static_cast<size_t>(e)].from);
    s.polygons.push_back(std::move(p));
  }
  return s;
}

}  // namespace psp
