#include "exact/tree/tree_io.hpp"

#include "exact/core/header_line.hpp"
#include "exact/core/version.hpp"

#include <sstream>

namespace psp {

void write_tree(std::ostream& out, const PspTree& t, Trim trim, bool with_records) {
  const bool v = trim == Trim::V || trim == Trim::CGV;
  // 1.1 for the separator table, 1.2 for a source line (docs/tree-format.md).
  out << "PSPTREE 1." << tree_minor_version(t.source, v ? 1 : 0) << '\n';
  out << kProducerComment;  // a comment: no reader gives it a meaning
  out << header_line(t.source);
  out << "lines " << t.lines.size() << '\n';
  out << "trim " << to_string(trim) << '\n';
  if (v) {
    out << "separators " << t.separators.size() << '\n';
    for (size_t k = 0; k < t.separators.size(); ++k) {
      const Separator& s = t.separators[k];
      out << "s " << t.lines.size() + k << ' ' << s.first << ' ' << s.second << ' ' << s.normal[0] << ' '
          << s.normal[1] << ' ' << s.normal[2] << '\n';
    }
  }
  out << "nodes " << t.nodes.size() << '\n';
  for (size_t id = 0; id < t.nodes.size(); ++id) {
    const Node& n = t.nodes[id];
    if (!n.is_leaf()) {
      out << "i " << id << ' ' << n.split << ' ' << n.child[0] << ' ' << n.child[1] << '\n';
      continue;
    }
    const char e = n.emptiness == Emptiness::Empty ? 'e' : n.emptiness == Emptiness::NonEmpty ? 'n' : 'u';
    out << "l " << id << ' ' << e << ' ' << n.stabs.size();
    for (const auto& s : n.stabs) out << ' ' << s.polygon << ':' << (s.direction > 0 ? '+' : '-');
    out << '\n';
  }
  size_t records = 0;
  if (with_records)
    for (const auto& n : t.nodes) records += n.records.size();
  out << "records " << records << '\n';
  if (with_records)
    for (size_t v = 0; v < t.nodes.size(); ++v)
      for (const auto& r : t.nodes[v].records)
        out << "r " << v << ' ' << r.line << ' ' << (r.side == Side::Positive ? '+' : '-') << '\n';
  out << "end\n";
}

std::string tree_text(const PspTree& tree, Trim trim, bool with_records) {
  std::ostringstream s;
  write_tree(s, tree, trim, with_records);
  return s.str();
}

}  // namespace psp
