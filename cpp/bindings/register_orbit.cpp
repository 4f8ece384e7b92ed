#include <pybind11/eigen.h>

#include "dipte/orbit.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

void dipte::bindings::register_orbit(py::module_& m) {
  m.attr("earth_radius") = earth_radius;
  m.attr("earth_mu") = earth_mu;
  m.attr("earth_rotation_rate") = earth_rotation_rate;
  m.def("solve_kepler", &solve_kepler, "mean_anomaly"_a, "eccentricity"_a,
        "Eccentric anomaly E [rad] solving E - e sin E = M, to full double precision.");

  py::class_<OrbitState>(m, "OrbitState", "Orbit state at one time (SI units).")
      .def_readonly("mean_anomaly", &OrbitState::mean_anomaly, "M [rad]")
      .def_readonly("eccentric_anomaly", &OrbitState::eccentric_anomaly, "E [rad]")
      .def_readonly("true_anomaly", &OrbitState::true_anomaly, "nu [rad], continuous in t")
      .def_readonly("radius", &OrbitState::radius, "r [m]")
      .def_readonly("altitude", &OrbitState::altitude, "r - earth_radius [m]")
      .def_readonly("speed", &OrbitState::speed, "v [m/s]")
      .def_readonly("radius_rate", &OrbitState::radius_rate, "dr/dt [m/s]")
      .def_readonly("speed_rate", &OrbitState::speed_rate, "dv/dt [m/s^2]")
      .def_readonly("true_anomaly_rate", &OrbitState::true_anomaly_rate, "dnu/dt [rad/s]")
      .def_readonly("true_anomaly_accel", &OrbitState::true_anomaly_accel, "d2nu/dt2 [rad/s^2]");

  py::class_<OrbitStates>(m, "OrbitStates", "Orbit states at many times: one array each (SI).")
      .def_readonly("mean_anomaly", &OrbitStates::mean_anomaly, "M [rad]")
      .def_readonly("eccentric_anomaly", &OrbitStates::eccentric_anomaly, "E [rad]")
      .def_readonly("true_anomaly", &OrbitStates::true_anomaly, "nu [rad], continuous in t")
      .def_readonly("radius", &OrbitStates::radius, "r [m]")
      .def_readonly("altitude", &OrbitStates::altitude, "r - earth_radius [m]")
      .def_readonly("speed", &OrbitStates::speed, "v [m/s]")
      .def_readonly("radius_rate", &OrbitStates::radius_rate, "dr/dt [m/s]")
      .def_readonly("speed_rate", &OrbitStates::speed_rate, "dv/dt [m/s^2]")
      .def_readonly("true_anomaly_rate", &OrbitStates::true_anomaly_rate, "dnu/dt [rad/s]")
      .def_readonly("true_anomaly_accel", &OrbitStates::true_anomaly_accel, "d2nu/dt2 [rad/s^2]");

  py::class_<Orbit>(m, "Orbit", "Two-body Kepler orbit; t = 0 at apogee; SI units.")
      .def_static("from_altitudes_km", &Orbit::from_altitudes_km, "apogee_km"_a, "perigee_km"_a,
                  "Orbit from apogee and perigee altitudes above the equatorial radius [km].")
      .def_static("from_elements", &Orbit::from_elements, "semi_major_axis"_a, "eccentricity"_a,
                  "Orbit from semi-major axis [m] and eccentricity.")
      .def_property_readonly("semi_major_axis", &Orbit::semi_major_axis, "a [m]")
      .def_property_readonly("eccentricity", &Orbit::eccentricity, "e [-]")
      .def_property_readonly("semi_latus_rectum", &Orbit::semi_latus_rectum, "p [m]")
      .def_property_readonly("mean_motion", &Orbit::mean_motion, "n [rad/s]")
      .def_property_readonly("period", &Orbit::period, "T [s]")
      .def_property_readonly("apogee_radius", &Orbit::apogee_radius, "[m]")
      .def_property_readonly("perigee_radius", &Orbit::perigee_radius, "[m]")
      .def_property_readonly("apogee_altitude", &Orbit::apogee_altitude, "[m]")
      .def_property_readonly("perigee_altitude", &Orbit::perigee_altitude, "[m]")
      .def("with_orientation", &Orbit::with_orientation, "inclination_deg"_a, "argument_of_perigee_deg"_a,
           "The same orbit with inclination [deg] in [0, 180] and argument of perigee [deg] in [0, 360).")
      .def_property_readonly("inclination", &Orbit::inclination, "i [rad] (default 51.6 deg)")
      .def_property_readonly("argument_of_perigee", &Orbit::argument_of_perigee, "omega_p [rad] (default 0)")
      .def_property_readonly("inclination_deg", &Orbit::inclination_deg, "i [deg]")
      .def_property_readonly("argument_of_perigee_deg", &Orbit::argument_of_perigee_deg, "omega_p [deg]")
      .def("state", &Orbit::state, "t"_a, "State at time t [s] after apogee.")
      .def("states", &Orbit::states, "t"_a,
           "States at times t [s] (1-D float64 array, read without copying).")
      .def("__repr__", [](const Orbit& o) {
        return "Orbit(apogee " + with_unit(o.apogee_altitude() / 1e3, "km") + ", perigee " +
               with_unit(o.perigee_altitude() / 1e3, "km") + ", e = " + format_value(o.eccentricity()) +
               ", T = " + with_unit(o.period(), "s") + ", i = " + with_unit(o.inclination_deg(), "deg") +
               ", omega_p = " + with_unit(o.argument_of_perigee_deg(), "deg") + ")";
      });
}
