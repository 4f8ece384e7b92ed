#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "register.hpp"

namespace py = pybind11;

void dipte::bindings::register_errors(py::module_& m) {
  // Every dipte error derives from dipte.Error; InputError is also a ValueError so that
  // idiomatic `except ValueError` works too.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<InputError> input(
      m, "InputError", py::make_tuple(error, py::handle(PyExc_ValueError)));
  static py::exception<SolverError> solver(m, "SolverError", error.ptr());
  static py::exception<ConvergenceError> convergence(m, "ConvergenceError", error.ptr());
  static py::exception<Cancelled> cancelled(m, "Cancelled", error.ptr());
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::set_error(input, e.what());
    } catch (const SolverError& e) {
      py::set_error(solver, e.what());
    } catch (const ConvergenceError& e) {
      py::set_error(convergence, e.what());
    } catch (const Cancelled& e) {
      // Stopped by a Python signal handler (Interruptible): its exception is already set.
      if (!PyErr_Occurred()) py::set_error(cancelled, e.what());
    } catch (const Error& e) {
      py::set_error(error, e.what());
    }
  });
}
