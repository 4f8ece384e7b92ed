#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"
#include "register.hpp"

namespace py = pybind11;

namespace {
py::handle untrusted_estimate_warning;  // dipte.UntrustedEstimateWarning, alive with the module
}  // namespace

void dipte::bindings::warn_untrusted_estimate(const std::string& what) {
  const std::string message = what +
                              ": the error estimate is not trusted (the coefficients are not known to be smooth "
                              "between their breakpoints): it may be far below the actual error; check with the "
                              "CVODE path";
  if (PyErr_WarnEx(untrusted_estimate_warning.ptr(), message.c_str(), 1) != 0) throw py::error_already_set();
}

void dipte::bindings::register_errors(py::module_& m) {
  // Every dipte error derives from dipte.Error; InputError is also a ValueError so that
  // idiomatic `except ValueError` works too.
  static py::exception<Error> error(m, "Error", PyExc_RuntimeError);
  static py::exception<InputError> input(
      m, "InputError", py::make_tuple(error, py::handle(PyExc_ValueError)));
  static py::exception<SolverError> solver(m, "SolverError", error.ptr());
  static py::exception<ConvergenceError> convergence(m, "ConvergenceError", error.ptr());
  static py::exception<Cancelled> cancelled(m, "Cancelled", error.ptr());
  error.attr("__doc__") = "Base of every dipte error.";
  input.attr("__doc__") = "Bad input: the message names the value, where it came from and what was expected (also a ValueError).";
  solver.attr("__doc__") = "The integrator (CVODE) failed, e.g. its step budget ran out.";
  convergence.attr("__doc__") = "An iteration (root finding, a search) did not converge.";
  cancelled.attr("__doc__") = "A computation stopped by its progress callback; Ctrl-C raises KeyboardInterrupt instead.";
  static py::handle untrusted(PyErr_NewExceptionWithDoc(
      "dipte._core.UntrustedEstimateWarning",
      "An error estimate made on coefficients not known to be smooth between their breakpoints (a system "
      "without smooth = True): it may be far below the actual error; check with the CVODE path.",
      PyExc_UserWarning, nullptr));
  if (!untrusted) throw py::error_already_set();
  m.attr("UntrustedEstimateWarning") = untrusted;
  untrusted_estimate_warning = untrusted;
  m.def("check_interrupt", [](const std::string& what) { check_interrupt(what.c_str()); }, py::arg("what"),
        "The engine's interruption check, for Python loops that count as long ones (the test hook of "
        "_signal_at_check counts it); on a thread without an engine call it does nothing else.");
  m.def("_signal_at_check", &test_hook::signal_at_check, py::arg("n"), py::arg("signum"),
        "For tests: raise signal `signum` at the n-th interruption check from now (0: off); returns the checks "
        "counted since the previous call [-].");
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
