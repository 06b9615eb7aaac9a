// psp.visible: from-region visibility (psp::visible), the witness as Fractions.
#include "bindings.hpp"
#include "convert.hpp"

#include <psp/psp.hpp>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <future>
#include <set>

namespace psp_python {

namespace {

py::dict stats(const psp::VisibleStats& s) {
  py::dict d;
  d["occluders"] = s.occluders;
  d["behind_source"] = s.behind_source;
  d["culled"] = s.culled;
  d["back_faces"] = s.back_faces;
  d["back_face_retries"] = s.back_face_retries;
  d["target_pieces"] = s.target_pieces;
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
  d["seconds_setup"] = s.seconds_setup;
  return d;
}

// time_limit seconds (0: none) as a deadline, and a cancel flag.
psp::VisibleOptions limited(psp::VisibleOptions o, double time_limit, const std::atomic<bool>& cancel) {
  if (!(time_limit >= 0) || !std::isfinite(time_limit) || time_limit > 1e9)
    throw py::value_error("time_limit must be a number of seconds >= 0 (0: none)");
  if (time_limit > 0)
    o.deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                        std::chrono::duration<double>(time_limit));
  o.cancel = &cancel;
  return o;
}

// Runs `work` (which must not touch Python objects) on another thread while
// this one, without the GIL, waits -- taking the GIL every 50 ms to let
// Python look at its signals: Ctrl-C sets `cancel`, the search stops at its
// next cell (VisibleOptions::cancel) and KeyboardInterrupt is raised.
template <class Work>
auto interruptible(Work work, std::atomic<bool>& cancel) -> decltype(work()) {
  auto result = std::async(std::launch::async, std::move(work));
  for (;;) {
    {
      py::gil_scoped_release release;
      if (result.wait_for(std::chrono::milliseconds(50)) == std::future_status::ready) break;
    }
    if (PyErr_CheckSignals() != 0) {
      cancel = true;
      {
        py::gil_scoped_release release;
        result.wait();
      }
      throw py::error_already_set();
    }
  }
  return result.get();  // its exception (VisibleStopped, ...) is raised here
}

psp::VisibleAnswer visible(const psp::Scene& scene, const psp::Window& window, const std::vector<int>& target,
                           bool early_exit, double time_limit) {
  std::atomic<bool> cancel{false};
  psp::VisibleOptions o;
  o.early_exit = early_exit;
  o = limited(o, time_limit, cancel);
  return interruptible([&] { return psp::visible(scene, window, target, o); }, cancel);
}

psp::VisibleAnswer visible_source(const psp::Scene& scene, const std::string& source, const std::vector<int>& target,
                                  bool early_exit, bool certify, double time_limit) {
  std::atomic<bool> cancel{false};
  psp::VisibleOptions o;
  o.early_exit = early_exit;
  o.certify = certify;
  o = limited(o, time_limit, cancel);
  const psp::Source s = psp::parse_source(source);  // std::invalid_argument becomes ValueError
  return interruptible([&] { return psp::visible(scene, s, target, o); }, cancel);
}

// Every object's (object, faces, answer, source_face, certified) as a
// list; certified is None unless the PVS was certified.
py::list entries(const psp::PvsResult& r, const std::set<int>* uncertified = nullptr) {
  py::list out;
  for (const auto& e : r.entries) {
    const py::object source_face = e.source_face < 0 ? py::object(py::none()) : py::object(py::int_(e.source_face));
    const py::object certified =
        uncertified ? py::object(py::bool_(uncertified->count(e.object) == 0)) : py::object(py::none());
    out.append(py::make_tuple(e.object, e.faces, e.answer, source_face, certified));
  }
  return out;
}

psp::PvsOptions pvs_options(int jobs, int shard, int shards, double time_limit, const std::atomic<bool>& cancel) {
  psp::PvsOptions o;
  o.jobs = jobs;
  o.shard = shard;
  o.shards = shards;
  o.visible = limited(o.visible, time_limit, cancel);
  return o;
}

// The PVS, certified into `dir` unless it is empty (psp::pvs_certified).
template <class From>
py::list pvs_from(const psp::Scene& scene, const From& from, int jobs, int shard, int shards, const std::string& dir,
                  double time_limit) {
  std::atomic<bool> cancel{false};
  const psp::PvsOptions o = pvs_options(jobs, shard, shards, time_limit, cancel);
  if (dir.empty()) return entries(interruptible([&] { return psp::pvs(scene, from, o); }, cancel));
  const psp::CertifiedPvs c = interruptible([&] { return psp::pvs_certified(scene, from, dir, o); }, cancel);
  std::set<int> uncertified;
  for (const auto& [cell, object] : c.uncertified) uncertified.insert(object);
  return entries(c.result, &uncertified);
}

py::list pvs_source(const psp::Scene& scene, const std::string& source, int jobs, int shard, int shards,
                    const std::string& dir, double time_limit) {
  return pvs_from(scene, psp::parse_source(source), jobs, shard, shards, dir, time_limit);
}

py::list pvs_cell(const psp::Scene& scene, py::handle lo, py::handle hi, int jobs, int shard, int shards,
                  const std::string& dir, double time_limit) {
  const psp::ViewCell cell{to_point(lo, "cell corner"), to_point(hi, "cell corner")};
  if (!(cell.lo.x < cell.hi.x && cell.lo.y < cell.hi.y && cell.lo.z < cell.hi.z))
    throw py::value_error("the view cell's first corner must be below the second on every axis");
  return pvs_from(scene, cell, jobs, shard, shards, dir, time_limit);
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
          "(p, q) as tuples of Fractions: p strictly inside the source, q strictly inside a target face; or None.")
      .def_property_readonly("witness_face",
                             [](const psp::VisibleAnswer& a) -> py::object {
                               if (a.witness_face < 0) return py::none();
                               return py::int_(a.witness_face);
                             })
      .def_property_readonly("stats", [](const psp::VisibleAnswer& a) { return stats(a.stats); })
      .def("__repr__", [](const psp::VisibleAnswer& a) {
        return std::string("<psp.VisibleAnswer ") + (a.visible ? "VISIBLE" : "HIDDEN") + ">";
      });
  m.def("_visible", &visible, py::arg("scene"), py::arg("window"), py::arg("target"), py::arg("early_exit"),
        py::arg("time_limit") = 0.0);
  m.def("_pvs_source", &pvs_source, py::arg("scene"), py::arg("source"), py::arg("jobs"), py::arg("shard"),
        py::arg("shards"), py::arg("certify_dir") = "", py::arg("time_limit") = 0.0);
  m.def("_pvs_cell", &pvs_cell, py::arg("scene"), py::arg("lo"), py::arg("hi"), py::arg("jobs"), py::arg("shard"),
        py::arg("shards"), py::arg("certify_dir") = "", py::arg("time_limit") = 0.0);
  m.def(
      "_certificate_files",
      [](const psp::Scene& scene, const std::string& source, const std::vector<int>& target,
         const psp::VisibleAnswer& a) {
        const psp::VisibleCertificateFiles f =
            psp::visible_certificate_files(scene, psp::parse_source(source), target, a);
        py::dict d;
        d["scene.off"] = f.scene;
        d["query.pspquery"] = f.query;
        d["certificate.pspvcert"] = f.certificate;
        return d;
      },
      py::arg("scene"), py::arg("source"), py::arg("target"), py::arg("answer"));
  py::class_<psp::VisibleCheck>(m, "VisibleCheck", "The independent checker's verdict on a from-region answer.")
      .def_readonly("verified", &psp::VisibleCheck::verified)
      .def_readonly("malformed", &psp::VisibleCheck::malformed)
      .def_readonly("message", &psp::VisibleCheck::message)
      .def_readonly("answer", &psp::VisibleCheck::answer, "VISIBLE or HIDDEN, once verified")
      .def_readonly("seconds", &psp::VisibleCheck::seconds)
      .def("__bool__", [](const psp::VisibleCheck& r) { return r.verified; })
      .def("__repr__", [](const psp::VisibleCheck& r) { return "<psp.VisibleCheck " + r.message + ">"; });
  py::class_<psp::PvsCheck>(m, "PvsCheck", "The independent checker's verdict on a certified PVS directory.")
      .def_readonly("verified", &psp::PvsCheck::verified)
      .def_readonly("malformed", &psp::PvsCheck::malformed)
      .def_readonly("limit_exceeded", &psp::PvsCheck::limit_exceeded)
      .def_readonly("message", &psp::PvsCheck::message)
      .def_readonly("visible", &psp::PvsCheck::visible, "verified VISIBLE answers")
      .def_readonly("hidden", &psp::PvsCheck::hidden, "verified HIDDEN answers")
      .def_property_readonly("rejected",
                             [](const psp::PvsCheck& r) {
                               py::list out;
                               for (const auto& x : r.rejected) out.append(py::make_tuple(x.file, x.message));
                               return out;
                             },
                             "(file, why) of every rejected answer")
      .def_readonly("seconds", &psp::PvsCheck::seconds)
      .def("__bool__", [](const psp::PvsCheck& r) { return r.verified; })
      .def("__repr__", [](const psp::PvsCheck& r) { return "<psp.PvsCheck " + r.message + ">"; });
  m.def("_check_pvs", &psp::check_pvs, py::arg("dir"), py::arg("time_limit") = 0.0,
        py::call_guard<py::gil_scoped_release>());
  m.def("_check_visible", &psp::check_visible, py::arg("scene_off"), py::arg("query"), py::arg("certificate"),
        py::call_guard<py::gil_scoped_release>());
  m.def("_visible_source", &visible_source, py::arg("scene"), py::arg("source"), py::arg("target"),
        py::arg("early_exit"), py::arg("certify") = false, py::arg("time_limit") = 0.0);
}

}  // namespace psp_python
