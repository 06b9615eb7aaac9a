// The view from a point of the window (psp::render): per-pixel exact answers
// as numpy arrays, and the picture as PNG or SVG.
#include "bindings.hpp"
#include "convert.hpp"

#include <psp/psp.hpp>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <functional>
#include <stdexcept>

namespace psp_python {

namespace {

// An (H, W) array of one field of every pixel.
template <class T>
py::array_t<T> plane(const psp::View& v, const std::function<T(const psp::ViewPixel&)>& field) {
  py::array_t<T> out({static_cast<py::ssize_t>(v.height()), static_cast<py::ssize_t>(v.width())});
  T* d = out.mutable_data();
  for (size_t k = 0; k < v.pixels.size(); ++k) d[k] = field(v.pixels[k]);
  return out;
}

psp::View render(const psp::Tree& t, py::handle eye, int width, int height, py::handle fov) {
  psp::ViewOptions o = psp::centre_view(t.source(), width, height);
  if (!eye.is_none()) o.eye = to_point(eye, "eye");
  if (!fov.is_none()) o.half_width = to_rat(fov, "fov");
  py::gil_scoped_release release;
  return psp::render(t, o);
}

}  // namespace

void bind_render(py::module_& m) {
  py::class_<psp::View>(m, "View", "The view from a point of the window, every pixel answered by the tree.")
      .def_property_readonly("width", &psp::View::width)
      .def_property_readonly("height", &psp::View::height)
      .def_property_readonly("eye", [](const psp::View& v) { return to_python(v.options.eye); })
      .def_property_readonly(
          "visible", [](const psp::View& v) { return plane<std::int64_t>(v, [](const psp::ViewPixel& p) { return p.visible; }); },
          "(H, W) int64: the polygon each pixel's ray sees first, -1: none. Row 0 is the top row.")
      .def_property_readonly(
          "leaf", [](const psp::View& v) { return plane<std::int64_t>(v, [](const psp::ViewPixel& p) { return p.leaf; }); },
          "(H, W) int64: the tree's leaf of each pixel's line, -1 on a split hyperplane.")
      .def_property_readonly(
          "on_boundary", [](const psp::View& v) { return plane<bool>(v, [](const psp::ViewPixel& p) { return p.on_boundary; }); },
          "(H, W) bool: the line meets an edge line or lies on a split hyperplane.")
      .def_property_readonly("polygons_seen", [](const psp::View& v) { return v.polygons_seen; })
      .def_property_readonly("leaves_seen", [](const psp::View& v) { return v.leaves_seen; })
      .def("direction", [](const psp::View& v, int i, int j) {
             if (i < 0 || j < 0 || i >= v.width() || j >= v.height()) throw std::invalid_argument("pixel out of range");
             return to_python(psp::pixel_direction(v.options, i, j));
           }, py::arg("i"), py::arg("j"), "The exact direction (u, w, 1) of pixel column i, row j.")
      .def("save", &psp::save_view, py::arg("path"), "Writes the picture: PATH.png or PATH.svg.")
      .def("png", [](const psp::View& v) { return py::bytes(psp::png_bytes(psp::view_image(v))); })
      .def("svg", [](const psp::View& v) { return psp::view_svg(v); })
      .def("__repr__", [](const psp::View& v) {
        return "<psp.View " + std::to_string(v.width()) + "x" + std::to_string(v.height()) + ": " +
               std::to_string(v.polygons_seen.size()) + " polygons seen, " + std::to_string(v.leaves_seen) + " leaves>";
      });
  m.def("_render", &render, py::arg("tree"), py::arg("eye"), py::arg("width"), py::arg("height"), py::arg("fov"));
}

}  // namespace psp_python
