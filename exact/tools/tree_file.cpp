#include "exact/tools/tree_file.hpp"

#include "checker/structure.hpp"

#include <stdexcept>
#include <string>

namespace psp {

PspTree tree_from_file(const Scene& scene, const check::TreeFile& file) {
  PspTree t = empty_tree(scene, file.source);
  const long lines = static_cast<long>(t.lines.size()), polygons = static_cast<long>(scene.polygons.size());
  if (file.lines != lines)
    throw std::invalid_argument("the tree file has " + std::to_string(file.lines) + " edge lines, the scene " +
                                std::to_string(lines));
  if (auto why = check::structure_defect(file)) throw std::invalid_argument("the tree file is not one tree: " + *why);
  for (size_t k = 0; k < file.separators.size(); ++k) {
    const auto& s = file.separators[k];
    if (s.first < 0 || s.first >= polygons || s.second < 0 || s.second >= polygons)
      throw std::invalid_argument("separator " + std::to_string(lines + static_cast<long>(k)) +
                                  " names a polygon the scene does not have");
    t.separators.push_back({static_cast<std::int32_t>(s.first), static_cast<std::int32_t>(s.second),
                            primitive_integer_multiple(Vec6<Rat>{s.n[0], s.n[1], s.n[2], 0, 0, 0})});
  }
  t.visibility = file.visibility();
  const long splits = lines + static_cast<long>(t.separators.size());
  t.nodes.assign(file.nodes.size(), Node{});
  // Top down from the root (structure_defect has made sure each node is
  // reached once), so depths and parents come out right.
  std::vector<long> todo{0};
  while (!todo.empty()) {
    const long id = todo.back();
    todo.pop_back();
    const auto& f = file.nodes[static_cast<size_t>(id)];
    Node& n = t.nodes[static_cast<size_t>(id)];
    if (f.split >= 0) {
      if (f.split >= splits)
        throw std::invalid_argument("node " + std::to_string(id) + " splits by " + std::to_string(f.split) +
                                    ", which is neither an edge line nor a separator");
      n.split = static_cast<std::int32_t>(f.split);
      n.child[0] = static_cast<std::int32_t>(f.pos);
      n.child[1] = static_cast<std::int32_t>(f.neg);
      for (long c : {f.pos, f.neg}) {
        Node& child = t.nodes[static_cast<size_t>(c)];
        child.parent = static_cast<std::int32_t>(id);
        child.depth = n.depth + 1;
        todo.push_back(c);
      }
      continue;
    }
    for (const auto& [polygon, direction] : f.stabs) {
      if (polygon < 0 || polygon >= polygons)
        throw std::invalid_argument("leaf " + std::to_string(id) + " names polygon " + std::to_string(polygon) +
                                    ", which the scene does not have");
      n.stabs.push_back(Stab{polygon, static_cast<std::int8_t>(direction)});
    }
    if (t.visibility) {
      if (n.stabs.size() > 1)
        throw std::invalid_argument("leaf " + std::to_string(id) + " of a visibility tree names " +
                                    std::to_string(n.stabs.size()) + " polygons (at most one: the visible one)");
      n.visible = n.stabs.empty() ? -1 : n.stabs[0].polygon;
    }
    n.emptiness = f.emptiness == 'e' ? Emptiness::Empty : f.emptiness == 'n' ? Emptiness::NonEmpty : Emptiness::Unknown;
  }
  t.thread_leaves();
  return t;
}

}  // namespace psp
