// The independent checker and the audit of foreign trees (both without the GIL).
#include "bindings.hpp"

#include <psp/psp.hpp>
#include <pybind11/stl.h>

namespace psp_python {

void bind_check(py::module_& m) {
  py::class_<psp::CheckResult>(m, "CheckResult", "The independent checker's verdict.")
      .def_readonly("verified", &psp::CheckResult::verified, "The tree is proved right.")
      .def_readonly("malformed", &psp::CheckResult::malformed, "An input is not in its format.")
      .def_readonly("message", &psp::CheckResult::message, "VERIFIED ... or REJECTED: why.")
      .def_readonly("nodes", &psp::CheckResult::nodes)
      .def_readonly("leaves", &psp::CheckResult::leaves)
      .def_readonly("seconds", &psp::CheckResult::seconds)
      .def("__bool__", [](const psp::CheckResult& r) { return r.verified; })
      .def("__repr__", [](const psp::CheckResult& r) { return "<psp.CheckResult " + r.message + ">"; });

  m.def("_check_tree", py::overload_cast<const psp::Tree&>(&psp::check_tree), py::arg("tree"),
        py::call_guard<py::gil_scoped_release>());
  m.def("_check_texts",
        py::overload_cast<const psp::Scene&, const std::string&, const std::string&>(&psp::check_tree),
        py::arg("scene"), py::arg("tree_text"), py::arg("certificate_text"), py::call_guard<py::gil_scoped_release>());

  // One wrong node of an audited tree: AuditIssue(node, path, kind, detail, proof).
  static py::handle issue = py::module_::import("collections")
                                .attr("namedtuple")("AuditIssue", "node path kind detail proof",
                                                    py::arg("module") = "psp")
                                .release();
  m.attr("AuditIssue") = issue;
  m.def(
      "_audit",
      [](const psp::Scene& scene, const std::string& tree_text) {
        psp::AuditReport report;
        {
          py::gil_scoped_release release;
          report = psp::audit(scene, tree_text);
        }
        py::list out;
        for (const psp::AuditIssue& i : report.issues) out.append(issue(i.node, i.path, i.kind, i.detail, i.proof));
        return out;
      },
      py::arg("scene"), py::arg("tree_text"));
}

}  // namespace psp_python
