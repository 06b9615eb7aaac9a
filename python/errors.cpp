// C++ exceptions as Python ones. psp.InputError is a ValueError that keeps
// the file and line of the C++ psp::InputError (line 0: none).
#include "bindings.hpp"

#include <psp/psp.hpp>

#include <string>

namespace psp_python {

void bind_errors(py::module_& m) {
  // Leaked references: the translators may run until the interpreter ends.
  static PyObject* input_error = PyErr_NewExceptionWithDoc(
      "psp.InputError",
      "A malformed input (scene, window, tree text): the message names the file and line. "
      "Attributes: file, line (0 when there is none).",
      PyExc_ValueError, nullptr);
  static PyObject* limit = PyErr_NewExceptionWithDoc(
      "psp.BuildLimitExceeded", "psp.build stopped at max_nodes or time_limit.", PyExc_RuntimeError, nullptr);
  m.attr("InputError") = py::handle(input_error);
  static PyObject* query_limit = PyErr_NewExceptionWithDoc(
      "psp.QueryLimitExceeded", "psp.visible or psp.pvs stopped at its time_limit.", PyExc_RuntimeError, nullptr);
  m.attr("BuildLimitExceeded") = py::handle(limit);
  m.attr("QueryLimitExceeded") = py::handle(query_limit);
  py::register_exception_translator([](std::exception_ptr p) {
    auto raise_input = [](const char* what, const std::string& file, int line) {
      py::object e = py::reinterpret_borrow<py::object>(input_error)(what);
      e.attr("file") = file;
      e.attr("line") = line;
      PyErr_SetObject(input_error, e.ptr());
    };
    try {
      if (p) std::rethrow_exception(p);
    } catch (const psp::InputError& e) {
      raise_input(e.what(), e.file(), e.line());
    } catch (const psp::check::MalformedFile& e) {  // "NAME:LINE: what" of a tree or certificate text
      const std::string what = e.what();
      const size_t colon = what.find(':'), next = what.find(':', colon + 1);
      int line = 0;
      if (colon != std::string::npos && next != std::string::npos && next > colon + 1 &&
          what.find_first_not_of("0123456789", colon + 1) == next)
        line = std::stoi(what.substr(colon + 1, next - colon - 1));
      raise_input(e.what(), line ? what.substr(0, colon) : "", line);
    } catch (const psp::BuildLimitExceeded& e) {
      PyErr_SetString(limit, e.what());
    } catch (const psp::VisibleStopped& e) {
      PyErr_SetString(query_limit, e.what());
    }
  });
}

}  // namespace psp_python
