// Scenes and windows: readers (files, OFF text, arrays, polygons) and the
// exact values they hold, as Fractions.
#include "arrays.hpp"
#include "bindings.hpp"
#include "convert.hpp"

#include <psp/psp.hpp>
#include <pybind11/stl.h>

namespace psp_python {

namespace {

py::list polygons(const psp::Scene& s) {
  py::list out;
  for (const psp::Polygon& p : s.polygons) {
    py::list vertices;
    for (const psp::Point3& v : p.vertices) vertices.append(to_python(v));
    out.append(std::move(vertices));
  }
  return out;
}

psp::Window window_from_values(py::handle x0, py::handle y0, py::handle x1, py::handle y1, py::handle z) {
  psp::Window w{to_rat(x0, "x0"), to_rat(y0, "y0"), to_rat(x1, "x1"), to_rat(y1, "y1"), to_rat(z, "z")};
  // The same rule as the window parser's (SPEC §2).
  if (!(w.x0 < w.x1) || !(w.y0 < w.y1))
    throw py::value_error("window " + psp::to_string(w) + " needs x0 < x1 and y0 < y1");
  return w;
}

}  // namespace

void bind_scene(py::module_& m) {
  py::class_<psp::Scene>(m, "Scene", "Convex planar polygons with exact rational vertices (SPEC §3).")
      .def("__len__", [](const psp::Scene& s) { return s.polygons.size(); })
      .def_property_readonly("polygons", &polygons, "Each polygon's vertices, as tuples of Fractions.")
      .def_property_readonly("source", [](const psp::Scene& s) { return s.source; }, "The file name or a description.")
      .def_property_readonly(
          "window_hint", [](const psp::Scene& s) { return s.window_hint; },
          "The file's '# psp-window:' comment, or None.")
      .def_property_readonly(
          "source_hint", [](const psp::Scene& s) { return s.source_hint; },
          "The file's '# psp-source:' comment (x,y,z;x,y,z;...), or None: psp.visible's default source.")
      .def_property_readonly(
          "target_hint", [](const psp::Scene& s) { return s.target_hint; },
          "The file's '# psp-target:' comment, or None.")
      .def_property_readonly(
          "objects", [](const psp::Scene& s) { return psp::scene_objects(s); },
          "The faces of each object (each face its own unless the scene was read with objects).")
      .def_property_readonly(
          "object_names",
          [](const psp::Scene& s) {
            std::vector<std::string> names;
            for (size_t k = 0; k < psp::object_count(s); ++k) names.push_back(psp::object_name(s, k));
            return names;
          },
          "Each object's name (OBJ groups by their names; 'face K' by default).")
      .def(
          "to_off", [](const psp::Scene& s, const psp::Window* w) { return psp::to_off(s, w); },
          py::arg("window") = nullptr, "OFF text (exact coordinates); a window is written as its comment.")
      .def("__repr__", [](const psp::Scene& s) {
        return "<psp.Scene " + s.source + ": " + std::to_string(s.polygons.size()) + " polygons>";
      });

  py::class_<psp::Window>(m, "Window", "The window: [x0,x1] x [y0,y1] at z (SPEC §2), exact.")
      .def(py::init(&psp::window_from_string), py::arg("text"), "From \"x0,y0,x1,y1,z\" (exact rationals).")
      .def(py::init(&window_from_values), py::arg("x0"), py::arg("y0"), py::arg("x1"), py::arg("y1"), py::arg("z"),
           "From five numbers: ints, floats (their exact value), Fractions or strings.")
      .def_property_readonly("x0", [](const psp::Window& w) { return to_python(w.x0); })
      .def_property_readonly("y0", [](const psp::Window& w) { return to_python(w.y0); })
      .def_property_readonly("x1", [](const psp::Window& w) { return to_python(w.x1); })
      .def_property_readonly("y1", [](const psp::Window& w) { return to_python(w.y1); })
      .def_property_readonly("z", [](const psp::Window& w) { return to_python(w.z); })
      .def("__str__", [](const psp::Window& w) { return psp::to_string(w); })
      .def("__repr__", [](const psp::Window& w) { return "psp.Window('" + psp::to_string(w) + "')"; })
      .def("__eq__", [](const psp::Window& a, const psp::Window& b) {
        return a.x0 == b.x0 && a.y0 == b.y0 && a.x1 == b.x1 && a.y1 == b.y1 && a.z == b.z;
      }, py::is_operator());

  m.def("default_window", &psp::default_window, py::arg("scene"),
        "The file's window comment, else SPEC §7's window below the scene's bounding box.");
  m.def("_load_scene", py::overload_cast<const std::string&, const std::string&>(&psp::load_scene), py::arg("path"),
        py::arg("objects"), py::call_guard<py::gil_scoped_release>());
  m.def("_scene_from_off", &psp::scene_from_off, py::arg("text"), py::arg("name"),
        py::call_guard<py::gil_scoped_release>());
  m.def(
      "_scene_from_polygons",
      [](py::handle polygons, const std::string& name) {
        std::vector<std::vector<psp::Point3>> ps;
        for (const py::handle p : polygons) ps.push_back(points(p));
        return psp::scene_from_polygons(ps, name);
      },
      py::arg("polygons"), py::arg("name"));
  m.def(
      "_scene_from_arrays",
      [](py::handle vertices, py::handle face_list, const std::string& name) {
        std::vector<psp::Point3> v = points(vertices);
        std::vector<std::vector<std::uint32_t>> f = faces(face_list, v.size(), name);
        py::gil_scoped_release release;
        return psp::scene_from_mesh(std::move(v), f, name);
      },
      py::arg("vertices"), py::arg("faces"), py::arg("name"));
}

}  // namespace psp_python
