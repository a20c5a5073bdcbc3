// fvp::Error -> fvp.Error (a RuntimeError) with the tools' one-line message,
// "<file>: <problem>", and the two parts as .path and .problem.
#include <fvp/core/error.hpp>

#include "bindings.hpp"

namespace fvp::python {

namespace py = pybind11;

void bindErrors(py::module_& m) {
  // Leaked on purpose: the exception type lives as long as the interpreter.
  static py::handle error_type =
      py::exception<fvp::Error>(m, "Error", PyExc_RuntimeError).release();
  error_type.attr("__doc__") =
      "An fvp error: bad input or a failed step. str(e) is the line the tools print,\n"
      "\"<file>: <problem>\" when a file is to blame; e.path is that file (None when\n"
      "no file is) and e.problem the problem alone.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const fvp::Error& e) {
      py::object error = error_type(e.what());
      error.attr("path") = e.path().empty() ? py::none() : py::object(py::str(e.path().string()));
      error.attr("problem") = e.problem();
      PyErr_SetObject(error_type.ptr(), error.ptr());
    }
  });
}

}  // namespace fvp::python
