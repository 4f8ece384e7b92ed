#include "register.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "dipte's C++ engine (private: use the dipte package)";
  m.attr("__version__") = DIPTE_VERSION;
  dipte::bindings::register_errors(m);
  dipte::bindings::register_orbit(m);
  dipte::bindings::register_atmosphere(m);
  dipte::bindings::register_fit(m);
  dipte::bindings::register_model(m);
  dipte::bindings::register_aero(m);  // before the ModelSpec and Config that refer to its types
  dipte::bindings::register_parameters(m);
  dipte::bindings::register_floquet(m);
  dipte::bindings::register_sweep(m);
  dipte::bindings::register_uncertain(m);
  dipte::bindings::register_config(m);
  dipte::bindings::register_nonlinear(m);
  dipte::bindings::register_attitude(m);
  dipte::bindings::register_mission(m);
  dipte::bindings::register_roll_yaw(m);
  dipte::bindings::register_pickle(m);
  dipte::bindings::register_reprs(m);
  dipte::bindings::add_text_signatures(m);  // last: every function exists
}
