#include "exact/tree/builder.hpp"

namespace psp {

void compute_labels(PspTree& tree) {
  std::vector<std::int8_t> sign(tree.lines.size(), 0);
  std::function<void(std::int32_t)> walk = [&](std::int32_t v) {
    const Node& n = tree.nodes[static_cast<size_t>(v)];
    for (const auto& r : n.records) sign[static_cast<size_t>(r.line)] = static_cast<std::int8_t>(to_int(r.side));
    if (n.is_leaf()) {
      for (auto s : sign)
        if (s == 0) throw std::logic_error("a line's side is unknown at a leaf");
      tree.nodes[static_cast<size_t>(v)].stabs = label_from_signs(tree, sign);
    } else {
      const int split = n.split;
      const std::int32_t c0 = n.child[0], c1 = n.child[1];
      sign[static_cast<size_t>(split)] = 1;
      walk(c0);
      sign[static_cast<size_t>(split)] = -1;
      walk(c1);
      sign[static_cast<size_t>(split)] = 0;
    }
    for (const auto& r : tree.nodes[static_cast<size_t>(v)].records)
      sign[static_cast<size_t>(r.line)] = 0;
  };
  walk(0);
}

}  // namespace psp
