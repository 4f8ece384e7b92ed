#pragma once
// One registration function per public header; module.cpp calls them in order.
#include <pybind11/pybind11.h>

#include <string>

#include "dipte/describe.hpp"  // with_unit and describe(), for __repr__
#include "dipte/errors.hpp"
#include "dipte/interrupt.hpp"

namespace dipte::bindings {
/// Issues dipte.UntrustedEstimateWarning (a UserWarning) for `what`, an error estimate made on
/// coefficients not known to be smooth between their breakpoints; with the GIL held. A filter
/// that turns the warning into an error raises it (py::error_already_set).
void warn_untrusted_estimate(const std::string& what);

/// The call guard of every engine call that may run long: the GIL is released, and the
/// engine's check_interrupt() (interrupt.hpp) asks Python's signal handlers, so that
/// Ctrl-C (KeyboardInterrupt) or a SIGTERM handler that raises stops the call within
/// about 0.02 s of work; that exception, not Cancelled, is what Python then sees.
class Interruptible {
 public:
  Interruptible()
      : scope_([] {
          pybind11::gil_scoped_acquire gil;
          return PyErr_CheckSignals() == 0;
        }) {}

 private:
  InterruptScope scope_;
  pybind11::gil_scoped_release release_;  // after scope_: released while the scope exists
};

// Runs a computation interruptibly (Interruptible), with progress reported on the calling
// thread, which takes the GIL only for the callback.
template <class Fn>
auto with_progress(const pybind11::object& progress, Fn compute) {
  if (!progress.is_none() && !PyCallable_Check(progress.ptr())) {
    throw InputError("progress must be a callable progress(done, total) or None, got a " +
                     std::string(pybind11::str(pybind11::type::of(progress).attr("__name__"))));
  }
  const Progress callback = [&](std::size_t done, std::size_t total) {
    if (!progress.is_none()) {
      pybind11::gil_scoped_acquire gil;
      if (PyErr_Occurred()) return false;  // a signal handler's exception: Python code must not run
      progress(done, total);
    }
    return true;
  };
  Interruptible guard;
  return compute(callback);
}

void register_errors(pybind11::module_& m);
void register_orbit(pybind11::module_& m);
void register_atmosphere(pybind11::module_& m);
void register_fit(pybind11::module_& m);
void register_model(pybind11::module_& m);
void register_parameters(pybind11::module_& m);
void register_floquet(pybind11::module_& m);
void register_sweep(pybind11::module_& m);
void register_uncertain(pybind11::module_& m);
void register_config(pybind11::module_& m);
void register_attitude(pybind11::module_& m);
void register_aero(pybind11::module_& m);
void register_nonlinear(pybind11::module_& m);
void register_mission(pybind11::module_& m);
void register_roll_yaw(pybind11::module_& m);
void register_pickle(pybind11::module_& m);  // last but the two below: every class exists
void register_reprs(pybind11::module_& m);  // __repr__ of the classes whose register_* gives none
/// CPython text signatures (inspect.signature) for every function of m, its submodules and
/// their classes, from the py::arg names and defaults (text_signatures.cpp); called last.
void add_text_signatures(pybind11::module_& m);
}  // namespace dipte::bindings
