// Arrays (numpy or nested sequences) into the library's exact points,
// faces and lines. Numeric numpy arrays are read from their buffers: a
// float64 entry becomes the exact rational it stores, an integer entry that
// integer. Other inputs go element by element through to_rat.
#pragma once

#include <psp/psp.hpp>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace psp_python {

namespace py = pybind11;

// Rows of `width` rationals from a (N, width) array or a sequence of
// length-`width` sequences; `what` names the argument in errors.
std::vector<psp::Rat> rational_rows(py::handle rows, size_t width, const char* what);

// A (V, 3) array or sequence of points.
std::vector<psp::Point3> points(py::handle vertices);

// Faces as index lists: a (F, k) integer array or a sequence of sequences.
// Negative or too large indices are a psp::InputError naming the face.
std::vector<std::vector<std::uint32_t>> faces(py::handle faces, size_t vertex_count, const std::string& name);

// Directed lines p -> q from an (N, 2, 3) or (N, 6) array (p then q).
std::vector<std::pair<psp::Point3, psp::Point3>> lines(py::handle lines);

}  // namespace psp_python
