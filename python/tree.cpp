// psp.build and the Tree: its statistics, texts and queries, one line or a
// batch (the batch runs in C++ without the GIL).
#include "arrays.hpp"
#include "bindings.hpp"
#include "convert.hpp"

#include <psp/psp.hpp>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdexcept>

namespace psp_python {

namespace {

py::dict stats(const psp::Tree& t) {
  const psp::TreeStats s = t.stats();
  py::dict d;
  d["leaves"] = s.leaves;
  d["nodes"] = s.nodes;
  d["height"] = s.height;
  d["transparent_leaves"] = s.transparent_leaves;
  return d;
}

psp::BuildOptions build_options(const std::string& trim, const std::string& arithmetic, bool certify, long max_nodes,
                                double time_limit) {
  psp::BuildOptions o;
  o.trim = psp::parse_trim(trim);
  o.arithmetic = psp::parse_arith(arithmetic);
  o.certify = certify;
  if (max_nodes < 0 || time_limit < 0) throw std::invalid_argument("max_nodes and time_limit must be >= 0");
  o.max_nodes = max_nodes;
  o.time_limit = time_limit;
  return o;
}

psp::Tree build(const psp::Scene& scene, const psp::Window& window, const std::string& trim,
                const std::string& arithmetic, bool certify, long max_nodes, double time_limit) {
  const psp::BuildOptions o = build_options(trim, arithmetic, certify, max_nodes, time_limit);
  py::gil_scoped_release release;
  return psp::build(scene, window, o);
}

psp::Tree build_source(const psp::Scene& scene, const std::string& source, const std::string& trim,
                       const std::string& arithmetic, bool certify, long max_nodes, double time_limit) {
  const psp::Source s = psp::parse_source(source);  // std::invalid_argument becomes ValueError
  const psp::BuildOptions o = build_options(trim, arithmetic, certify, max_nodes, time_limit);
  py::gil_scoped_release release;
  return psp::build(scene, s, o);
}

// One line's answer, with a message that names the line in a batch.
psp::QueryResult query(const psp::Tree& t, const psp::Point3& p, const psp::Point3& q, size_t row) {
  try {
    return t.query(p, q);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("lines[" + std::to_string(row) + "]: " + e.what());
  }
}

// The visible polygon of each line (-1: none, or not through the window),
// the `visible` of Tree.query line by line.
py::array_t<std::int64_t> visible(const psp::Tree& t, py::handle lines_in) {
  const std::vector<std::pair<psp::Point3, psp::Point3>> ls = lines(lines_in);
  py::array_t<std::int64_t> out(static_cast<py::ssize_t>(ls.size()));
  std::int64_t* r = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (size_t i = 0; i < ls.size(); ++i) {
      const psp::QueryResult q = query(t, ls[i].first, ls[i].second, i);
      r[i] = q.visible ? *q.visible : -1;
    }
  }
  return out;
}

py::object optional_int(const std::optional<int>& v) { return v ? py::object(py::int_(*v)) : py::object(py::none()); }

}  // namespace

void bind_tree(py::module_& m) {
  // (polygon, direction, t): the line p + t (q - p) crosses polygon's interior at t.
  static py::handle hit = py::module_::import("collections")
                              .attr("namedtuple")("Hit", "polygon direction t", py::arg("module") = "psp")
                              .release();
  m.attr("Hit") = hit;

  py::class_<psp::QueryResult>(m, "QueryResult", "What a tree answers for one directed line p -> q.")
      .def_property_readonly(
          "leaf", [](const psp::QueryResult& r) { return r.leaf >= 0 ? py::object(py::int_(r.leaf)) : py::none(); },
          "The leaf's node id, or None (not in the tree's domain, or on a split hyperplane).")
      .def_readonly("path", &psp::QueryResult::path, "'+'/'-' from the root to the leaf.")
      .def_readonly("in_tree", &psp::QueryResult::in_tree, "Strictly inside the header cone (through the window).")
      .def_readonly("through_window", &psp::QueryResult::through_window)
      .def_readonly("on_boundary", &psp::QueryResult::on_boundary,
                    "Meets an edge line, or lies on a split hyperplane.")
      .def_property_readonly(
          "stabbed",
          [](const psp::QueryResult& r) {
            py::list out;
            for (const psp::QueryHit& h : r.stabbed) out.append(hit(h.polygon, h.direction, to_python(h.t)));
            return out;
          },
          "The polygons the line crosses: Hit(polygon, direction, t), t a Fraction.")
      .def_property_readonly(
          "visible", [](const psp::QueryResult& r) { return optional_int(r.visible); },
          "The first stabbed polygon after the window, or None.")
      .def_readonly("visible_tie", &psp::QueryResult::visible_tie, "Two stabbed polygons hit at the same point.")
      .def_property_readonly(
          "leaf_visible", [](const psp::QueryResult& r) { return optional_int(r.leaf_visible); },
          "V and CGV trees: the polygon the leaf says its lines see (-1: none); else None.")
      .def("__repr__", [](const psp::QueryResult& r) {
        return "<psp.QueryResult leaf=" + (r.leaf >= 0 ? std::to_string(r.leaf) : std::string("None")) +
               " stabbed=" + std::to_string(r.stabbed.size()) +
               " visible=" + (r.visible ? std::to_string(*r.visible) : std::string("None")) + ">";
      });

  py::class_<psp::Tree>(m, "Tree", "A built PSP tree together with its scene (psp.build).")
      .def_property_readonly("stats", &stats, "leaves, nodes, height, transparent_leaves.")
      .def_property_readonly("trim", [](const psp::Tree& t) { return psp::to_string(t.trim()); })
      .def_property_readonly(
          "window", [](const psp::Tree& t) { return t.window(); },
          "The header's window (SPEC §2), or None when the header is another source polygon.")
      .def_property_readonly(
          "source",
          [](const psp::Tree& t) {
            py::list out;
            for (const auto& c : t.source().corners) out.append(to_python(c));
            return out;
          },
          "The header's corners [(x, y, z), ...] as Fractions (a window's four, counter-clockwise from +z).")
      .def_property_readonly("scene", &psp::Tree::scene)
      .def_property_readonly("seconds", &psp::Tree::seconds, "Build time, trims included.")
      .def_property_readonly("certificate", &psp::Tree::certificate,
                             "The certificate text ('' unless built with certify=True).")
      .def_property_readonly("uncertified", &psp::Tree::uncertified,
                             "Decisions no certificate could be given for (then psp.check rejects).")
      .def("text", &psp::Tree::text, "The tree in the PSPTREE text format (docs/tree-format.md).")
      .def(
          "query",
          [](const psp::Tree& t, py::handle p, py::handle q) {
            const psp::Point3 a = to_point(p, "p"), b = to_point(q, "q");
            py::gil_scoped_release release;
            return t.query(a, b);
          },
          py::arg("p"), py::arg("q"), "The leaf of the directed line p -> q, what it stabs and what it sees.")
      .def("visible", &visible, py::arg("lines"),
           "Visible polygon per line of an (N, 2, 3) or (N, 6) array (p then q), as int64; -1: none.")
      .def("__repr__", [](const psp::Tree& t) {
        const psp::TreeStats s = t.stats();
        return "<psp.Tree " + psp::to_string(t.trim()) + ": " + std::to_string(s.nodes) + " nodes, " +
               std::to_string(s.leaves) + " leaves, height " + std::to_string(s.height) + ">";
      });

  m.def("_build", &build, py::arg("scene"), py::arg("window"), py::arg("trim"), py::arg("arithmetic"),
        py::arg("certify"), py::arg("max_nodes"), py::arg("time_limit"));
  m.def("_build_source", &build_source, py::arg("scene"), py::arg("source"), py::arg("trim"), py::arg("arithmetic"),
        py::arg("certify"), py::arg("max_nodes"), py::arg("time_limit"));
}

}  // namespace psp_python
