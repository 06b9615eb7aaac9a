// Exact conversions between Python numbers and the library's rationals.
// Nothing goes through a decimal string of a float: a float is the exact
// dyadic rational it stores (mpq_set_d is exact), an int crosses as its
// digits, a Fraction as numerator and denominator.
#pragma once

#include <psp/psp.hpp>
#include <pybind11/pybind11.h>

#include <string>

namespace psp_python {

namespace py = pybind11;

// A Python int from a GMP integer (any size).
py::object to_python(const psp::Int& x);
// A fractions.Fraction from a rational.
py::object to_python(const psp::Rat& x);
// (x, y, z) as Fractions.
py::tuple to_python(const psp::Point3& p);

// The exact rational of a Python value: int (or anything with __index__),
// float (finite), Fraction or numbers.Rational, Decimal (or anything with
// as_integer_ratio), or a string "-12", "0.1", "1/3", "2.5e-3" (read
// exactly). `what` names the value in the TypeError / ValueError.
psp::Rat to_rat(py::handle value, const std::string& what = "value");
// The exact rational of a finite double; ValueError naming `what` otherwise.
psp::Rat rat_from_double(double d, const std::string& what);
// A point from any sequence of three such values.
psp::Point3 to_point(py::handle value, const std::string& what = "point");

}  // namespace psp_python
