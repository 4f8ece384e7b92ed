#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "dipte/errors.hpp"
#include "dipte/model.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/pitch.hpp"
#include "real_array.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

void register_model(py::module_& m) {
  py::class_<BasisOptions>(m, "BasisOptions", "Options of one basis fit (docs/model.md).")
      .def(py::init([](const std::string& family, const std::string& scaling,
                       const std::string& target, int harmonics, double mm, bool search_m,
                       double m_max) {
             return BasisOptions{parse_basis_family(family), parse_argument_scaling(scaling),
                                 parse_fit_target(target), harmonics, mm, search_m, m_max};
           }),
           "family"_a = to_string(BasisOptions{}.family), "scaling"_a = to_string(BasisOptions{}.scaling),
           "target"_a = to_string(BasisOptions{}.target), "harmonics"_a = BasisOptions{}.harmonics,
           "m"_a = BasisOptions{}.m, "search_m"_a = BasisOptions{}.search_m, "m_max"_a = BasisOptions{}.m_max)
      .def_property_readonly("family", [](const BasisOptions& o) { return to_string(o.family); }, basis_family_choices().alternatives().c_str())
      .def_property_readonly("scaling", [](const BasisOptions& o) { return to_string(o.scaling); },
                             ("Argument scaling: " + argument_scaling_choices().alternatives()).c_str())
      .def_property_readonly("target", [](const BasisOptions& o) { return to_string(o.target); }, "Fit the values (linear) or their logarithm (log)")
      .def_readonly("harmonics", &BasisOptions::harmonics, "Harmonics H [-]")
      .def_readonly("m", &BasisOptions::m, "Elliptic parameter m = k^2 [-] (when not searched)")
      .def_readonly("search_m", &BasisOptions::search_m, "Search m for the least held-out error (else use m)")
      .def_readonly("m_max", &BasisOptions::m_max, "Upper end of the search over m [-]");

  py::class_<Environment>(m, "Environment", "rho, v, nu and their rates at one time (SI).")
      .def_readonly("density", &Environment::density, "[kg/m^3]")
      .def_readonly("density_rate", &Environment::density_rate, "[kg/m^3/s]")
      .def_readonly("speed", &Environment::speed, "Speed through the air |v_rel| [m/s] (v in still air)")
      .def_readonly("speed_rate", &Environment::speed_rate, "d|v_rel|/dt [m/s^2]")
      .def_readonly("true_anomaly", &Environment::true_anomaly, "[rad]")
      .def_readonly("true_anomaly_rate", &Environment::true_anomaly_rate, "[rad/s]")
      .def_readonly("true_anomaly_accel", &Environment::true_anomaly_accel, "[rad/s^2]")
      .def_readonly("flow_direction", &Environment::flow_direction,
                    "phi_rel = nu - gamma_rel + pi/2 [rad]: the inertial direction of v_rel's in-plane part")
      .def_readonly("flow_direction_rate", &Environment::flow_direction_rate, "phi_rel' [rad/s]")
      .def_readonly("flow_direction_accel", &Environment::flow_direction_accel, "phi_rel'' [rad/s^2]")
      .def_readonly("flow_radial", &Environment::flow_radial, "v_rel along r [m/s] (= r')")
      .def_readonly("flow_transverse", &Environment::flow_transverse, "v_rel along h x r [m/s] (r nu' - omega_E cos i r)")
      .def_readonly("crossflow", &Environment::crossflow, "v_rel along the orbit normal [m/s]: omega_E r sin i cos u")
      .def_readonly("sideslip", &Environment::sideslip, "atan2(crossflow, in-plane |v_rel|) [rad]")
      .def_readonly("air_turn_rate", &Environment::air_turn_rate, "omega_E cos i [rad/s] (0 in still air)");

  py::class_<CoefficientSource, std::shared_ptr<CoefficientSource>>(
      m, "CoefficientSource", "Where rho(t), v(t), nu(t) come from: ExactSource or FitSource.")
      .def("at", &CoefficientSource::at, "t"_a, "Environment at t [s] after apogee")
      .def_property_readonly("orbit", &CoefficientSource::orbit, "The orbit the source describes")
      .def_property_readonly("name", &CoefficientSource::name, source_choices().alternatives().c_str())
      .def_property_readonly("co_rotating", &CoefficientSource::co_rotating,
                             "Whether the air turns with the Earth (else it is at rest)");
  py::class_<ExactSource, CoefficientSource, std::shared_ptr<ExactSource>>(
      m, "ExactSource", "Kepler's orbit plus the interpolated density profile.")
      .def(py::init<Orbit, DensityProfile, bool>(), "orbit"_a, "profile"_a, "co_rotating"_a = default_co_rotating)
      .def_property_readonly("profile", &ExactSource::profile, "The interpolated density profile");

  py::class_<FittedQuantity>(m, "FittedQuantity", "A fit and its held-out residuals.")
      .def_readonly("fit", &FittedQuantity::fit, "The basis fit")
      .def_readonly("held_out", &FittedQuantity::held_out, "Residuals at the held-out midpoints [unit of the fitted quantity]");
  py::class_<FitSource, CoefficientSource, std::shared_ptr<FitSource>>(
      m, "FitSource", "Elliptic-basis series of rho(t), v(t) and nu(t) - M(t).")
      .def(py::init([](const Orbit& o, const DensityProfile& p, int samples,
                       const std::string& sampling, const BasisOptions& density,
                       const BasisOptions& speed, const BasisOptions& equation_of_centre, bool co_rotating) {
             return std::make_shared<FitSource>(
                 o, p, FitSourceOptions{density, speed, equation_of_centre, samples, parse_sampling(sampling)},
                 co_rotating);
           }),
           "orbit"_a, "profile"_a, "samples"_a = FitSourceOptions{}.samples,
           "sampling"_a = to_string(FitSourceOptions{}.sampling), "density"_a = FitSourceOptions{}.density,
           "speed"_a = FitSourceOptions{}.speed,
           "equation_of_centre"_a = FitSourceOptions{}.equation_of_centre, "co_rotating"_a = default_co_rotating,
           py::call_guard<Interruptible>())
      .def_property_readonly("density", &FitSource::density, "Fit of rho(t) [kg/m^3]")
      .def_property_readonly("speed", &FitSource::speed, "Fit of the speed through the air |v_rel|(t) [m/s] (v in still air)")
      .def_property_readonly("equation_of_centre", &FitSource::equation_of_centre, "Fit of nu(t) - M(t) [rad]")
      .def_property_readonly("samples", &FitSource::samples, "The samples fitted (times [s], density [kg/m^3], speed [m/s])")
      .def_property_readonly("held_out", &FitSource::held_out, "The held-out midpoint samples (times [s], density [kg/m^3], speed [m/s])");

  m.def(
      "make_source",
      [](const Orbit& orbit, const DensityProfile& profile, const std::string& source, int samples,
         const std::string& sampling, bool co_rotating) {
        FitSourceOptions fit;
        fit.samples = samples;
        fit.sampling = parse_sampling(sampling);
        return make_source(orbit, profile, source, fit, co_rotating);
      },
      "orbit"_a, "profile"_a, "source"_a = source_choices().name(default_source),
      "samples"_a = FitSourceOptions{}.samples, "sampling"_a = to_string(FitSourceOptions{}.sampling),
      "co_rotating"_a = default_co_rotating, py::call_guard<Interruptible>(),
      R"(The coefficient source over an orbit.

Parameters
----------
orbit : Orbit
    The orbit.
profile : DensityProfile
    The density profile.
source : str
    'exact' (Kepler + profile) or 'fit' (elliptic-basis series of the fit's samples).
samples : int
    Samples of the fit [-] (source 'fit' only).
sampling : str
    How the fit's samples are placed (source 'fit' only).
co_rotating : bool
    The air turns with the Earth (default) or is at rest (docs/model.md).

Returns
-------
CoefficientSource
    The source, for PitchModel.

Raises
------
InputError
    Where `source` or `sampling` is not one of its names.)");

  py::class_<Vehicle>(m, "Vehicle",
                      "S_ref [m^2], l_ref [m], J = I_yy [kg m^2] and the inertias I_xx, I_zz [kg m^2] "
                      "(body x along the flow, y the pitch axis); DiPTE defaults.")
      .def(py::init([](double s, double l, double j, double ixx, double izz) {
             const Vehicle v{s, l, j, ixx, izz};
             validate(v);
             return v;
           }),
           "reference_area"_a = Vehicle{}.reference_area, "reference_length"_a = Vehicle{}.reference_length,
           "inertia"_a = Vehicle{}.inertia, "inertia_xx"_a = Vehicle{}.inertia_xx,
           "inertia_zz"_a = Vehicle{}.inertia_zz)
      .def_readonly("reference_area", &Vehicle::reference_area, "S_ref [m^2]")
      .def_readonly("reference_length", &Vehicle::reference_length, "l_ref [m]")
      .def_readonly("inertia", &Vehicle::inertia, "J = I_yy, pitch moment of inertia [kg m^2]")
      .def_readonly("inertia_xx", &Vehicle::inertia_xx, "I_xx, about the flow axis [kg m^2]")
      .def_readonly("inertia_zz", &Vehicle::inertia_zz, "I_zz [kg m^2]")
      .def_property_readonly("sigma", &Vehicle::sigma, "(I_zz - I_xx) / J [-], the gravity-gradient ratio")
      .def("__repr__", [](const Vehicle& v) {
        return "Vehicle(S_ref=" + format_value(v.reference_area) + " m^2, l_ref=" + format_value(v.reference_length) +
               " m, J=" + with_unit(v.inertia, "kg m^2") + ", I_xx=" + with_unit(v.inertia_xx, "kg m^2") +
               ", I_zz=" + with_unit(v.inertia_zz, "kg m^2") + ", sigma=" + format_value(v.sigma()) + ")";
      });
  const AeroCoefficients d{};
  py::class_<AeroCoefficients>(m, "AeroCoefficients",
                               "C_mq, C_madot, C_ma [-] (pitch) and the lateral derivatives C_lbeta, C_nbeta [1/rad], "
                               "C_lp, C_lr, C_np, C_nr [-] (roll-yaw, docs/model.md); DiPTE defaults.")
      .def(py::init([](double q, double ad, double a, double lb, double nb, double lp, double lr, double np,
                       double nr) { return AeroCoefficients{q, ad, a, lb, nb, lp, lr, np, nr}; }),
           "cmq"_a = d.cmq, "cmadot"_a = d.cmadot, "cma"_a = d.cma, "clbeta"_a = d.clbeta, "cnbeta"_a = d.cnbeta,
           "clp"_a = d.clp, "clr"_a = d.clr, "cnp"_a = d.cnp, "cnr"_a = d.cnr)
      .def_readonly("cmq", &AeroCoefficients::cmq, "C_mq [-]")
      .def_readonly("cmadot", &AeroCoefficients::cmadot, "C_madot [-]")
      .def_readonly("cma", &AeroCoefficients::cma, "C_ma [-]")
      .def_readonly("clbeta", &AeroCoefficients::clbeta, "C_lbeta, roll moment from sideslip [1/rad]")
      .def_readonly("cnbeta", &AeroCoefficients::cnbeta, "C_nbeta, yaw moment from sideslip [1/rad] (> 0 restores)")
      .def_readonly("clp", &AeroCoefficients::clp, "C_lp, roll moment from p^ = omega_x l / (2 V) [-]")
      .def_readonly("clr", &AeroCoefficients::clr, "C_lr, roll moment from r^ = omega_z l / (2 V) [-]")
      .def_readonly("cnp", &AeroCoefficients::cnp, "C_np, yaw moment from p^ [-]")
      .def_readonly("cnr", &AeroCoefficients::cnr, "C_nr, yaw moment from r^ [-]")
      .def_property_readonly("damping_sum", &AeroCoefficients::damping_sum, "w = C_mq + C_madot [-]")
      .def("__repr__", [](const AeroCoefficients& c) {
        std::string lateral;
        const std::pair<const char*, double> fields[] = {{"clbeta", c.clbeta}, {"cnbeta", c.cnbeta}, {"clp", c.clp},
                                                         {"clr", c.clr},       {"cnp", c.cnp},       {"cnr", c.cnr}};
        for (const auto& [name, value] : fields) {
          if (value != 0) lateral += std::string(", ") + name + "=" + format_value(value);
        }
        return "AeroCoefficients(cmq=" + format_value(c.cmq) + ", cmadot=" + format_value(c.cmadot) +
               ", cma=" + format_value(c.cma) + lateral + ")";
      });

  py::class_<PitchCoefficientArrays>(m, "PitchCoefficientArrays", "Pitch-equation coefficients at many times.")
      .def_readonly("pitch_rate_moment", &PitchCoefficientArrays::pitch_rate_moment, "M_q [1/s]")
      .def_readonly("alpha_rate_moment", &PitchCoefficientArrays::alpha_rate_moment, "M_adot [1/s]")
      .def_readonly("alpha_moment", &PitchCoefficientArrays::alpha_moment, "M_a, aerodynamic stiffness [1/s^2]")
      .def_readonly("gravity_stiffness", &PitchCoefficientArrays::gravity_stiffness,
                    "k_g = 3 sigma (mu / r^3) cos 2 gamma [1/s^2]")
      .def_readonly("gravity_forcing", &PitchCoefficientArrays::gravity_forcing,
                    "f_g = -(3 sigma / 2)(mu / r^3) sin 2 gamma [rad/s^2]")
      .def_readonly("damping", &PitchCoefficientArrays::damping, "d [1/s]")
      .def_readonly("damping_rate", &PitchCoefficientArrays::damping_rate, "d' [1/s^2]")
      .def_readonly("stiffness", &PitchCoefficientArrays::stiffness, "k = M_a + k_g [1/s^2]")
      .def_readonly("hill", &PitchCoefficientArrays::hill, "b [1/s^2]")
      .def_readonly("forcing", &PitchCoefficientArrays::forcing, "theta'' + f_g [rad/s^2]");

  py::class_<PitchModel>(m, "PitchModel", "d(t), k(t), b(t) and the forcing of the pitch equation.")
      .def(py::init([](std::shared_ptr<CoefficientSource> source, const Vehicle& v, const AeroCoefficients& c,
                       const std::string& forcing, bool rate_coupling, bool gravity_gradient, double density_scale) {
             return PitchModel(std::move(source), v, c,
                               ModelOptions{parse_forcing(forcing), rate_coupling, gravity_gradient, density_scale});
           }),
           "source"_a, "vehicle"_a = Vehicle{}, "coefficients"_a = AeroCoefficients{}, "forcing"_a = to_string(ModelOptions{}.forcing),
           "rate_coupling"_a = ModelOptions{}.rate_coupling, "gravity_gradient"_a = ModelOptions{}.gravity_gradient,
           "density_scale"_a = ModelOptions{}.density_scale)
      .def("at_times", &PitchModel::at_times, "t"_a, "coefficients at times t [s]")
      .def_property_readonly("period", &PitchModel::period, "T [s]")
      .def_property_readonly("area_factor", &PitchModel::area_factor, "A = S l^2 / (4 J) [m^2/kg]")
      .def_property_readonly("vehicle", &PitchModel::vehicle, "Inertias [kg m^2], reference area [m^2] and length [m]")
      .def_property_readonly("coefficients", &PitchModel::coefficients, "C_mq, C_madot, C_ma [-]")
      .def_property_readonly("forcing", [](const PitchModel& p) { return to_string(p.forcing()); }, forcing_choices().alternatives().c_str())
      .def_property_readonly("rate_coupling", &PitchModel::rate_coupling, "Whether the orbit's pitch rate enters the damping moment")
      .def_property_readonly("gravity_gradient", &PitchModel::gravity_gradient, "whether k_g and f_g are included")
      .def_property_readonly("density_scale", &PitchModel::density_scale, "rho -> density_scale rho [-]")
      .def_property_readonly("source", &PitchModel::source_ptr, "Where rho(t), v(t), nu(t) come from")
      .def("__repr__", [](const PitchModel& p) {
        return "PitchModel(" + p.source().name() + " source, T=" + format_value(p.period()) + " s, C_ma=" +
               format_value(p.coefficients().cma) + ", w=" + format_value(p.coefficients().damping_sum()) +
               ", J=" + format_value(p.vehicle().inertia) + " kg m^2, sigma=" + format_value(p.vehicle().sigma()) +
               ", gravity_gradient=" + (p.gravity_gradient() ? "True" : "False") + ", forcing=" +
               to_string(p.forcing()) + ")";
      });

  m.def("forcing_acceleration",
        [](const std::string& name, const RealArray& e, const RealArray& nu, const RealArray& nu1,
           const RealArray& nu2) {
          const Forcing f = parse_forcing(name);
          return py::vectorize([f](double a, double b, double c, double d) {
            return forcing_acceleration(f, a, b, c, d);
          })(e.array, nu.array, nu1.array, nu2.array);
        },
        "forcing"_a, "eccentricity"_a, "true_anomaly"_a, "true_anomaly_rate"_a,
        "true_anomaly_accel"_a, "theta'' [rad/s^2] of 'kepler', 'paper' or 'none'");
  m.def("velocity_direction",
        [](const RealArray& e, const RealArray& nu) { return py::vectorize(&velocity_direction)(e.array, nu.array); },
        "eccentricity"_a, "true_anomaly"_a,
        "phi_v = nu - gamma + pi/2 [rad]");
  m.def("flight_path_angle",
        [](const RealArray& e, const RealArray& nu) { return py::vectorize(&flight_path_angle)(e.array, nu.array); },
        "eccentricity"_a, "true_anomaly"_a, "Flight-path angle gamma [rad] at eccentricity e [-] and true anomaly nu [rad].");

  py::class_<IntegratorOptions>(m, "IntegratorOptions", "CVODE method, tolerances, step budget.")
      .def(py::init([](const std::string& method, double rtol, double atol, long max_steps) {
             IntegratorOptions o{parse_method(method), rtol, atol, max_steps};
             validate(o);
             return o;
           }),
           "method"_a = to_string(IntegratorOptions{}.method), "rtol"_a = IntegratorOptions{}.rtol,
           "atol"_a = IntegratorOptions{}.atol, "max_steps"_a = IntegratorOptions{}.max_steps)
      .def_property_readonly("method", [](const IntegratorOptions& o) { return to_string(o.method); }, method_choices().alternatives().c_str())
      .def_readonly("rtol", &IntegratorOptions::rtol, "CVODE relative tolerance [-]")
      .def_readonly("atol", &IntegratorOptions::atol, "CVODE absolute tolerance [rad, rad/s: the state's units]")
      .def_readonly("max_steps", &IntegratorOptions::max_steps, "Step budget per call [-]")
      .def("__repr__", [](const IntegratorOptions& o) {
        return "IntegratorOptions(method='" + to_string(o.method) + "', rtol=" + format_value(o.rtol) +
               ", atol=" + format_value(o.atol) + ", max_steps=" + std::to_string(o.max_steps) + ")";
      });
  py::class_<IntegratorStats>(m, "IntegratorStats", "CVODE's counters.")
      .def_readonly("steps", &IntegratorStats::steps, "Internal steps taken [-]")
      .def_readonly("rhs_evaluations", &IntegratorStats::rhs_evaluations, "Right-hand side evaluations [-]")
      .def_readonly("error_test_failures", &IntegratorStats::error_test_failures, "Steps rejected by the local error test [-]")
      .def_readonly("nonlinear_iterations", &IntegratorStats::nonlinear_iterations, "Nonlinear solver iterations [-]")
      .def_readonly("nonlinear_convergence_failures", &IntegratorStats::nonlinear_convergence_failures, "Nonlinear solver convergence failures [-]");

  py::class_<PitchHistory>(m, "PitchHistory", "alpha(t) [rad] and alpha'(t) [rad/s] on the time grid [s].")
      .def_readonly("time", &PitchHistory::time, "Times [s] since apogee")
      .def_readonly("alpha", &PitchHistory::alpha, "Angle of attack alpha [rad] at each time")
      .def_readonly("alpha_rate", &PitchHistory::alpha_rate, "alpha' [rad/s] at each time")
      .def_readonly("stats", &PitchHistory::stats, "CVODE's counters for the run");
  m.def("simulate_pitch",
        [](const PitchModel& model, double alpha0, double alpha_rate0,
           const RealArray& times, const IntegratorOptions& options) {
          const auto t = times.vector("times");
          Interruptible guard;
          return simulate_pitch(model, alpha0, alpha_rate0, t, options);
        },
        "model"_a, "alpha0"_a, "alpha_rate0"_a, "times"_a, "options"_a = IntegratorOptions{},
        "Integrates the pitch equation with CVODE from times[0] (alpha0 [rad], alpha_rate0 [rad/s]).");
  m.def("simulate_linear",
        [](const py::function& fn, double alpha0, double alpha_rate0,
           const RealArray& real_times, const IntegratorOptions& options) {
          const auto times = real_times.vector("times");
          const LinearCoefficients c = [&fn](double t, double& d, double& k, double& f) {
            const py::tuple r = fn(t);
            d = r[0].cast<double>(), k = r[1].cast<double>(), f = r[2].cast<double>();
          };
          return simulate_linear(c, alpha0, alpha_rate0, times, options);
        },
        "coefficients"_a, "alpha0"_a, "alpha_rate0"_a,
        "times"_a, "options"_a = IntegratorOptions{},
        "alpha'' = d alpha' + k alpha + f for a callable coefficients(t) -> (d, k, f) "
        "(slow from Python: for tests and small studies).");
  m.def("orbit_time_grid", &orbit_time_grid, "period"_a, "orbits"_a, "points_per_orbit"_a = default_points_per_orbit,
        "max_memory_bytes"_a = std::size_t(4) << 30,
        "Output times [s]: points_per_orbit per orbit [-] over `orbits` orbits of period [s]; refused before "
        "allocating when the pitch history on them would need more than max_memory_bytes [B].");

  py::class_<PitchSummary>(m, "PitchSummary", "Per-orbit maxima [rad] and the pointing check.")
      .def_readonly("max_abs_alpha_per_orbit", &PitchSummary::max_abs_alpha_per_orbit, "max |alpha| [rad] in each orbit")
      .def_readonly("max_abs_alpha_at_perigee", &PitchSummary::max_abs_alpha_at_perigee, "max |alpha| [rad] near each perigee pass")
      .def_readonly("pointing_limit", &PitchSummary::pointing_limit, "Half the full pointing cone [rad]")
      .def_readonly("steady_max_abs_alpha", &PitchSummary::steady_max_abs_alpha, "max |alpha| [rad] over the settling orbits at the end")
      .def_readonly("pointing_margin", &PitchSummary::pointing_margin, "pointing_limit - steady_max_abs_alpha [rad] (< 0: not met)")
      .def_readonly("pointing_met", &PitchSummary::pointing_met, "steady max |alpha| within the pointing limit")
      .def_readonly("settling_time", &PitchSummary::settling_time, "Time [s] after which |alpha| stays within the limit (nan: never)");
  m.def("summarize_pitch", &summarize_pitch, "history"_a, "period"_a, "full_cone"_a,
        "settle_orbits"_a = 5, "perigee_window"_a = 0.1, "Per-orbit maxima [rad] and the pointing check of a history over orbits of `period` [s]; full_cone [rad], settle_orbits [orbits], perigee_window [-] of the orbit.");
}

}  // namespace dipte::bindings
