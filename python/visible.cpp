// psp.visible: from-region visibility (psp::visible), the witness as Fractions.
#include "bindings.hpp"
#include "convert.hpp"

#include <psp/psp.hpp>
#include <pybind11/stl.h>

namespace psp_python {

namespace {

py::dict stats(const psp::VisibleStats& s) {
  py::dict d;
  d["occluders"] = s.occluders;
  d["behind_source"] = s.behind_source;
  d["culled"] = s.culled;
  d["occluders_in_play"] = s.occluders_in_play;
  d["cells"] = s.cells;
  d["splits"] = s.splits;
  d["blocked"] = s.blocked;
  d["empty"] = s.empty;
  d["free_cells"] = s.free_cells;
  d["emptiness_tests"] = s.emptiness_tests;
  d["seconds"] = s.seconds;
  d["seconds_cull"] = s.seconds_cull;
  d["seconds_search"] = s.seconds_search;
  return d;
}

psp::VisibleAnswer visible(const psp::Scene& scene, const psp::Window& window, const std::vector<int>& target,
                           bool early_exit) {
  psp::VisibleOptions o;
  o.early_exit = early_exit;
  py::gil_scoped_release release;
  return psp::visible(scene, window, target, o);
}

psp::VisibleAnswer visible_source(const psp::Scene& scene, const std::string& source, const std::vector<int>& target,
                                  bool early_exit) {
  psp::VisibleOptions o;
  o.early_exit = early_exit;
  const psp::Source s = psp::parse_source(source);  // std::invalid_argument becomes ValueError
  py::gil_scoped_release release;
  return psp::visible(scene, s, target, o);
}

}  // namespace

void bind_visible(py::module_& m) {
  py::class_<psp::VisibleAnswer>(m, "VisibleAnswer", "The answer of psp.visible: VISIBLE with a witness, or HIDDEN.")
      .def_property_readonly("visible", [](const psp::VisibleAnswer& a) { return a.visible; })
      .def_property_readonly("answer", [](const psp::VisibleAnswer& a) { return a.visible ? "VISIBLE" : "HIDDEN"; })
      .def_property_readonly(
          "witness",
          [](const psp::VisibleAnswer& a) -> py::object {
            if (!a.witness) return py::none();
            return py::make_tuple(to_python(a.witness->first), to_python(a.witness->second));
          },
          "(p, q) as tuples of Fractions: p strictly inside the window, q strictly inside a target face; or None.")
      .def_property_readonly("witness_face",
                             [](const psp::VisibleAnswer& a) -> py::object {
                               if (a.witness_face < 0) return py::none();
                               return py::int_(a.witness_face);
                             })
      .def_property_readonly("stats", [](const psp::VisibleAnswer& a) { return stats(a.stats); })
      .def("__repr__", [](const psp::VisibleAnswer& a) {
        return std::string("<psp.VisibleAnswer ") + (a.visible ? "VISIBLE" : "HIDDEN") + ">";
      });
  m.def("_visible", &visible, py::arg("scene"), py::arg("window"), py::arg("target"), py::arg("early_exit"));
  m.def("_visible_source", &visible_source, py::arg("scene"), py::arg("source"), py::arg("target"),
        py::arg("early_exit"));
}

}  // namespace psp_python
