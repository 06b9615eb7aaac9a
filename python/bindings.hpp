// The parts of the _psp extension module, one file each (module.cpp calls them).
#pragma once

#include <pybind11/pybind11.h>

namespace psp_python {

namespace py = pybind11;

void bind_errors(py::module_& m);  // psp.InputError, psp.BuildLimitExceeded, psp.QueryLimitExceeded
void bind_scene(py::module_& m);   // Scene, Window and their readers
void bind_tree(py::module_& m);    // build, Tree, queries
void bind_check(py::module_& m);   // the independent checker, audit
void bind_render(py::module_& m);  // View: the view from a point of the window
void bind_visible(py::module_& m); // from-region visibility

}  // namespace psp_python
