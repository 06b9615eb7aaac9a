#include "convert.hpp"

#include <cmath>

namespace psp_python {

namespace {

py::object steal(PyObject* o) {
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::object>(o);
}

// Module-lifetime references, taken once (leaked on purpose: no destructor
// may run after the interpreter is gone).
py::handle fraction_type() {
  static py::handle type = py::object(py::module_::import("fractions").attr("Fraction")).release();
  return type;
}

// Hexadecimal both ways: linear-time in CPython and GMP, unlike decimal.
psp::Int int_from_pylong(py::handle h) {
  int overflow = 0;
  const long v = PyLong_AsLongAndOverflow(h.ptr(), &overflow);
  if (!overflow) {
    if (v == -1 && PyErr_Occurred()) throw py::error_already_set();
    return psp::Int(v);
  }
  const std::string hex = steal(PyNumber_ToBase(h.ptr(), 16)).cast<std::string>();  // [-]0x...
  const bool negative = hex[0] == '-';
  psp::Int z(hex.substr(negative ? 3 : 2), 16);
  return negative ? psp::Int(-z) : z;
}

}  // namespace

py::object to_python(const psp::Int& x) {
  if (x.fits_slong_p()) return steal(PyLong_FromLong(x.get_si()));
  const std::string hex = x.get_str(16);
  return steal(PyLong_FromString(hex.c_str(), nullptr, 16));
}

py::object to_python(const psp::Rat& x) {
  return fraction_type()(to_python(psp::Int(x.get_num())), to_python(psp::Int(x.get_den())));
}

py::tuple to_python(const psp::Point3& p) { return py::make_tuple(to_python(p.x), to_python(p.y), to_python(p.z)); }

psp::Rat rat_from_double(double d, const std::string& what) {
  if (!std::isfinite(d)) throw py::value_error(what + ": " + std::to_string(d) + " is not a finite number");
  psp::Rat r;
  mpq_set_d(r.get_mpq_t(), d);  // exact: every finite double is a dyadic rational
  return r;
}

psp::Rat to_rat(py::handle value, const std::string& what) {
  PyObject* o = value.ptr();
  if (PyUnicode_Check(o)) {
    const std::string text = value.cast<std::string>();
    psp::ParsedRational r = psp::parse_rational(text);
    if (!r.ok) throw py::value_error(what + ": '" + text + "': " + r.error);
    return r.value;
  }
  if (PyLong_Check(o)) return psp::Rat(int_from_pylong(value));
  if (PyFloat_Check(o)) return rat_from_double(PyFloat_AS_DOUBLE(o), what);
  if (PyIndex_Check(o)) return psp::Rat(int_from_pylong(steal(PyNumber_Index(o))));  // numpy integers
  if (py::hasattr(value, "numerator") && py::hasattr(value, "denominator")) {  // Fraction, numbers.Rational
    psp::Rat r(int_from_pylong(steal(PyNumber_Index(value.attr("numerator").ptr()))),
               int_from_pylong(steal(PyNumber_Index(value.attr("denominator").ptr()))));
    if (r.get_den() == 0) throw py::value_error(what + ": zero denominator");
    r.canonicalize();
    return r;
  }
  if (py::hasattr(value, "as_integer_ratio")) {  // Decimal, numpy floats: exact, and raises for inf/nan
    py::tuple nd = value.attr("as_integer_ratio")();
    psp::Rat r(int_from_pylong(nd[0]), int_from_pylong(nd[1]));
    r.canonicalize();
    return r;
  }
  throw py::type_error(what + ": cannot read a " + std::string(Py_TYPE(o)->tp_name) +
                       " as an exact rational (give an int, float, Fraction or string such as \"1/3\")");
}

psp::Point3 to_point(py::handle value, const std::string& what) {
  if (!py::isinstance<py::sequence>(value) || PyUnicode_Check(value.ptr()))
    throw py::type_error(what + ": a point is a sequence of three numbers");
  py::sequence s = py::reinterpret_borrow<py::sequence>(value);
  if (s.size() != 3) throw py::value_error(what + ": a point needs 3 coordinates, got " + std::to_string(s.size()));
  return {to_rat(s[0], what + "[0]"), to_rat(s[1], what + "[1]"), to_rat(s[2], what + "[2]")};
}

}  // namespace psp_python
