// Errors as Python exceptions: graspsim.InputError (a ValueError) carries the library's message
// unchanged, every diagnostic as "file:line: message" as the CLI prints it, plus the diagnostics
// as (file, line, message) tuples.
#include "python/src/bindings.h"

#include "core/common/error.h"

namespace graspsim::python {

void bindErrors(py::module_& m) {
  static py::handle input_error = py::exception<InputError>(m, "InputError", PyExc_ValueError).release();
  input_error.attr("__module__") = "graspsim";  // its public name, graspsim.InputError
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::list diagnostics;
      for (const Diagnostic& d : e.diagnostics()) diagnostics.append(py::make_tuple(d.where.file, d.where.line, d.message));
      py::object error = input_error(e.what());
      error.attr("diagnostics") = diagnostics;
      PyErr_SetObject(input_error.ptr(), error.ptr());
    }
  });
}

}  // namespace graspsim::python
