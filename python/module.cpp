// psp._psp: the C++ part of the Python package `psp` (python/psp/__init__.py
// adds the conveniences). It binds the public API, psp/psp.hpp, only.
#include "bindings.hpp"

#include <psp/psp.hpp>

PYBIND11_MODULE(_psp, m) {
  m.doc() = "Exact, certified Pluecker-space partition trees (psp-exact): the compiled core.";
  m.def("version", &psp::version, "The C++ library's version, MAJOR.MINOR.PATCH.");
  psp_python::bind_errors(m);
  psp_python::bind_scene(m);
  psp_python::bind_tree(m);
  psp_python::bind_check(m);
  psp_python::bind_render(m);
  psp_python::bind_visible(m);
}
