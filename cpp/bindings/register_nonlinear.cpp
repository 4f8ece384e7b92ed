#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "dipte/continuation.hpp"
#include "dipte/margin.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"
#include "dipte/periodic_motion.hpp"
#include "real_array.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {
namespace {

ContinuationOptions continuation_options(double step, double min_step, double max_step, int max_points,
                                         double max_amplitude, double tolerance, const FastOptions& fast_options) {
  ContinuationOptions o;
  o.step = step, o.min_step = min_step, o.max_step = max_step, o.max_points = max_points;
  o.max_amplitude = max_amplitude, o.motion.tolerance = tolerance, o.motion.fast_options = fast_options;
  return o;
}

std::string g4(double x) {  // 4 significant digits: a summary, not the data
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return std::string(text);
}

std::string five(const FiveNumberSummary& d, double scale) {
  return g4(d.min * scale) + " / " + g4(d.lower_quartile * scale) + " / " + g4(d.median * scale) + " / " +
         g4(d.upper_quartile * scale) + " / " + g4(d.max * scale);
}

}  // namespace

void register_nonlinear(py::module_& m) {
  py::class_<MomentCurve>(m, "MomentCurve",
                          "C_m(alpha) over the full circle (alpha [rad] from -pi to +pi, C_m [-]), "
                          "interpolated by a periodic cubic spline (docs/model.md).")
      .def(py::init([](const RealArray& alpha, const RealArray& moment) {
             return MomentCurve(alpha.vector("alpha"), moment.vector("moment"));
           }),
           "alpha"_a, "moment"_a)
      .def("value", &MomentCurve::value, "alpha"_a, "C_m [-] at alpha [rad].")
      .def("slope", &MomentCurve::slope, "alpha"_a, "dC_m/dalpha [1/rad] at alpha [rad].")
      .def_property_readonly("alpha", &MomentCurve::alpha, "the sample angles [rad]")
      .def_property_readonly("moment", &MomentCurve::moment, "the sampled C_m [-]")
      .def("__repr__", [](const MomentCurve& c) {
        return "MomentCurve(" + std::to_string(c.alpha().size()) + " samples over -180..180 deg, C_m from " +
               format_value(c.moment().minCoeff()) + " to " + format_value(c.moment().maxCoeff()) + ")";
      });

  py::class_<NonlinearPitchHistory>(m, "NonlinearPitchHistory",
                                    "A nonlinear pitch history: time [s], alpha [rad, unwrapped], "
                                    "alpha_rate [rad/s] and what the vehicle did.")
      .def_readonly("time", &NonlinearPitchHistory::time, "Times [s] since apogee")
      .def_readonly("alpha", &NonlinearPitchHistory::alpha, "Angle of attack alpha [rad], unwrapped")
      .def_readonly("alpha_rate", &NonlinearPitchHistory::alpha_rate, "alpha' [rad/s]")
      .def_property_readonly("motion", [](const NonlinearPitchHistory& h) { return to_string(h.motion); },
                             "'librates', 'tumbles' or 'other_attitude'")
      .def_readonly("full_turns", &NonlinearPitchHistory::full_turns, "net full turns relative to the flow [-]")
      .def_readonly("max_abs_alpha", &NonlinearPitchHistory::max_abs_alpha, "max |alpha| [rad]")
      .def_readonly("final_centre", &NonlinearPitchHistory::final_centre,
                    "centre of alpha's range over the last orbit [rad]")
      .def_property_readonly("moment_model",
                             [](const NonlinearPitchHistory& h) { return to_string(h.moment_model); },
                             "'curve' or 'small_angle' (C_m = C_ma alpha)")
      .def_readonly("stats", &NonlinearPitchHistory::stats, "CVODE's counters for the run")
      .def("__repr__", [](const NonlinearPitchHistory& h) {
        constexpr double deg = 180 / 3.14159265358979323846;
        const auto g4 = [](double x) {  // 4 significant digits: a summary, not the data
          char text[32];
          std::snprintf(text, sizeof text, "%.4g", x);
          return std::string(text);
        };
        return "NonlinearPitchHistory(" + to_string(h.motion) + ", " + std::to_string(h.full_turns) +
               " full turns, max |alpha| " + g4(h.max_abs_alpha * deg) + " deg, last orbit centred at " +
               g4(h.final_centre * deg) + " deg, " + std::to_string(h.time.size()) + " samples to t = " +
               g4(h.time[h.time.size() - 1]) + " s, C_m " + to_string(h.moment_model) + ", " +
               std::to_string(h.stats.steps) + " CVODE steps)";
      });

  m.def("plate_moment_curve", &plate_moment_curve, "cma"_a,
        "C_m = C_ma sin alpha max(cos alpha, 0) over the full circle (every 0.5 deg): a flat plate behind the centre "
        "of mass in free-molecular flow; aero.moment_curve = 'plate'.");
  m.def("simulate_nonlinear",
        [](const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
           const std::optional<MomentCurve>& curve, int points_per_orbit, const IntegratorOptions& options) {
          Interruptible guard;
          return simulate_nonlinear(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, options);
        },
        "model"_a, "alpha0"_a, "alpha_rate0"_a, "orbits"_a, "curve"_a = py::none(), "points_per_orbit"_a = default_points_per_orbit,
        "options"_a = IntegratorOptions{},
        "Integrates the nonlinear pitch equation with CVODE from apogee (alpha0 [rad], alpha_rate0 [rad/s]) "
        "over `orbits` periods; without a curve C_m = C_ma alpha.");

  py::class_<PeriodicMotion>(m, "PeriodicMotion",
                             "The forced T-periodic motion of the nonlinear pitch equation and the Floquet result "
                             "of the variational equation about it (docs/model.md).")
      .def_readonly("converged", &PeriodicMotion::converged, "Newton shooting converged to the tolerance")
      .def_readonly("iterations", &PeriodicMotion::iterations, "Newton iterations [-]")
      .def_readonly("residual", &PeriodicMotion::residual,
                    "max(|delta alpha|, |delta alpha'| T / (2 pi)) over one period at the last iterate [rad]")
      .def_readonly("alpha0", &PeriodicMotion::alpha0, "alpha at t = 0 (apogee) on the periodic motion [rad]")
      .def_readonly("alpha_rate0", &PeriodicMotion::alpha_rate0, "alpha' at t = 0 [rad/s]")
      .def_readonly("max_abs_alpha", &PeriodicMotion::max_abs_alpha, "max |alpha| over the sampled period [rad]")
      .def_readonly("time", &PeriodicMotion::time, "One period's sample times [s]")
      .def_readonly("alpha", &PeriodicMotion::alpha, "alpha at those times [rad]")
      .def_readonly("alpha_rate", &PeriodicMotion::alpha_rate, "alpha' at those times [rad/s]")
      .def_readonly("steps", &PeriodicMotion::steps, "The fast path's collocation steps a period [-] (0 on the CVODE path)")
      .def_readonly("floquet", &PeriodicMotion::floquet,
                    "FloquetResult of the variational equation about the motion (phi, class, rho, lambda_D)")
      .def("__repr__", [](const PeriodicMotion& p) {
        return std::string("PeriodicMotion(") + (p.converged ? "converged" : "NOT converged") + " in " +
               std::to_string(p.iterations) + " iterations, max |alpha| " + format_value(p.max_abs_alpha * 180 / pi) +
               " deg, about it: " + to_string(p.floquet.hill.classification) + ", phi = " + format_value(p.floquet.phi) + ")";
      });
  m.def("periodic_motion",
        [](const PitchModel& model, const std::optional<MomentCurve>& curve, double tolerance, int max_iterations,
           double alpha0, double alpha_rate0, int points, bool fast, const FastOptions& fast_options,
           const IntegratorOptions& integrator, double forcing_scale) {
          Interruptible guard;
          PeriodicMotionOptions o;
          o.tolerance = tolerance, o.max_iterations = max_iterations, o.alpha0 = alpha0, o.alpha_rate0 = alpha_rate0;
          o.points = points, o.fast = fast, o.fast_options = fast_options, o.integrator = integrator;
          o.forcing_scale = forcing_scale;
          return periodic_motion(model, curve, o);
        },
        "model"_a, "curve"_a = py::none(), py::kw_only(), "tolerance"_a = PeriodicMotionOptions{}.tolerance,
        "max_iterations"_a = PeriodicMotionOptions{}.max_iterations, "alpha0"_a = PeriodicMotionOptions{}.alpha0,
        "alpha_rate0"_a = PeriodicMotionOptions{}.alpha_rate0, "points"_a = PeriodicMotionOptions{}.points,
        "fast"_a = PeriodicMotionOptions{}.fast, "fast_options"_a = PeriodicMotionOptions{}.fast_options,
        "integrator"_a = PeriodicMotionOptions{}.integrator, "forcing_scale"_a = PeriodicMotionOptions{}.forcing_scale,
        "The T-periodic motion of the model's nonlinear pitch equation (kepler forcing) by Newton shooting on "
        "(alpha(0) [rad], alpha'(0) [rad/s]) from (alpha0, alpha_rate0), to tolerance [rad] (see PeriodicMotion."
        "residual), and the Floquet result about it; without a curve C_m = C_ma alpha. fast: sixth-order "
        "Gauss-Legendre collocation on a fixed grid (fast_options: theta [rad per step], min_steps, error_estimate: "
        "Richardson from the 2h grid, in floquet.error_estimate); False: CVODE with `integrator`. forcing_scale [-]: "
        "the forcing terms (-phi_v'', f_g cos 2 alpha, M_q phi_v') times this factor (1: the model).");

  {
    const MarginOptions d{};
    const PeriodicMotionOptions pm{};
    m.def("stability_margin_about_motion",
          [](const ModelSpec& spec, const std::string& parameter, double span, const std::optional<MomentCurve>& curve,
             double xtol, double step, int samples, double tolerance, const FastOptions& fast_options,
             double max_amplitude) {
            PeriodicMotionOptions o;
            o.tolerance = tolerance, o.fast_options = fast_options;
            return stability_margin_about_motion(spec, parameter, span, curve, MarginOptions{xtol, step, samples, {}}, o,
                                                 max_amplitude);
          },
          "spec"_a, "parameter"_a, "span"_a, "curve"_a = py::none(), py::kw_only(), "xtol"_a = d.xtol,
          "max_rotation_step"_a = d.max_rotation_step, "min_samples"_a = d.min_samples, "tolerance"_a = pm.tolerance,
          "fast_options"_a = pm.fast_options, "max_amplitude"_a = pi / 2, py::call_guard<Interruptible>(),
          "The margin of the spec's design value of a registry parameter about its forced periodic motion "
          "(kepler forcing): the motion followed in the parameter by Newton shooting from each neighbour's state "
          "(tolerance [rad], fast_options), the band of the rotation number about it deciding; a stepped search "
          "(never guaranteed: rho changes by at most max_rotation_step [half-turns] between samples, at least "
          "min_samples of them), boundaries to xtol |value|; a side ends where the motion is lost "
          "(motion_ends_below / above: a fold, or max |alpha| beyond max_amplitude [rad]). curve: C_m(alpha) "
          "(None: C_ma alpha). Without the kepler forcing or a motion at the design value: the margin about "
          "alpha = 0, about = 'alpha_zero' and about_note saying why.");
  }
  py::class_<ContinuationPoint>(m, "ContinuationPoint", "The periodic motion at one point of a branch.")
      .def_readonly("parameter", &ContinuationPoint::parameter, "the parameter's value [its unit]")
      .def_readonly("alpha0", &ContinuationPoint::alpha0, "alpha(0) on the motion [rad]")
      .def_readonly("alpha_rate0", &ContinuationPoint::alpha_rate0, "alpha'(0) [rad/s]")
      .def_readonly("max_abs_alpha", &ContinuationPoint::max_abs_alpha, "max |alpha| over one period [rad]")
      .def_readonly("floquet", &ContinuationPoint::floquet, "FloquetResult about the motion");
  py::class_<Bifurcation>(m, "Bifurcation", "A multiplier through +1 or -1 on a branch of periodic motions.")
      .def_property_readonly("kind", [](const Bifurcation& b) { return to_string(b.kind); },
                             "'fold' (+1, the branch turns back), 'branch_point' (+1, it goes on) or "
                             "'period_doubling' (-1)")
      .def_readonly("parameter", &Bifurcation::parameter, "where [the parameter's unit]")
      .def_readonly("alpha0", &Bifurcation::alpha0, "alpha(0) there [rad]")
      .def_readonly("after", &Bifurcation::after, "between points after and after + 1 (an index [-])")
      .def("__repr__", [](const Bifurcation& b) {
        return "Bifurcation(" + to_string(b.kind) + " at " + format_value(b.parameter) + ")";
      });
  py::class_<Continuation>(m, "Continuation", "A branch of periodic motions (docs/model.md).")
      .def_readonly("parameter", &Continuation::parameter, "the registry parameter continued in")
      .def_readonly("points", &Continuation::points, "ContinuationPoint list in the order continuation met them")
      .def_readonly("bifurcations", &Continuation::bifurcations, "Bifurcation list where a multiplier crosses +-1")
      .def_readonly("reached_stop", &Continuation::reached_stop, "Whether the branch reached the stop value")
      .def_readonly("stopped", &Continuation::stopped, "why the branch ended");
  m.def("continue_periodic_motion",
        [](const ModelSpec& spec, const std::string& parameter, double start, double stop,
           const std::optional<MomentCurve>& curve, double step, double min_step, double max_step, int max_points,
           double max_amplitude, double tolerance, const FastOptions& fast_options) {
          Interruptible guard;
          const ContinuationOptions o =
              continuation_options(step, min_step, max_step, max_points, max_amplitude, tolerance, fast_options);
          return continue_periodic_motion(spec, parameter, start, stop, curve, o);
        },
        "spec"_a, "parameter"_a, "start"_a, "stop"_a, "curve"_a = py::none(), py::kw_only(),
        "step"_a = ContinuationOptions{}.step, "min_step"_a = ContinuationOptions{}.min_step,
        "max_step"_a = ContinuationOptions{}.max_step, "max_points"_a = ContinuationOptions{}.max_points,
        "max_amplitude"_a = ContinuationOptions{}.max_amplitude, "tolerance"_a = PeriodicMotionOptions{}.tolerance,
        "fast_options"_a = PeriodicMotionOptions{}.fast_options,
        "Pseudo-arclength continuation of the forced periodic motion in a registry parameter that does not change "
        "the orbit, from start to stop (its unit), with folds, branch points and period doublings located; "
        "steps in scaled units (alpha [rad], alpha' T / (2 pi) [rad], parameter / |stop - start|), max_amplitude "
        "[rad] ends the branch.");
  m.def("continue_periodic_motion",
        [](const MathieuSystem& system, const std::string& parameter, double start, double stop,
           const std::string& nonlinearity, double forcing, int harmonic, double step, double min_step,
           double max_step, int max_points, double max_amplitude, double tolerance, const FastOptions& fast_options) {
          Interruptible guard;
          const ContinuationOptions o =
              continuation_options(step, min_step, max_step, max_points, max_amplitude, tolerance, fast_options);
          return continue_periodic_motion(MathieuFamily(system.a(), system.q()), parameter, start, stop,
                                          ForcedOscillator{nonlinearity, forcing, harmonic}, o);
        },
        "system"_a, "parameter"_a, "start"_a, "stop"_a, py::kw_only(), "nonlinearity"_a = ForcedOscillator{}.nonlinearity,
        "forcing"_a = ForcedOscillator{}.forcing, "harmonic"_a = ForcedOscillator{}.harmonic,
        "step"_a = ContinuationOptions{}.step, "min_step"_a = ContinuationOptions{}.min_step,
        "max_step"_a = ContinuationOptions{}.max_step, "max_points"_a = ContinuationOptions{}.max_points,
        "max_amplitude"_a = ContinuationOptions{}.max_amplitude, "tolerance"_a = PeriodicMotionOptions{}.tolerance,
        "fast_options"_a = PeriodicMotionOptions{}.fast_options,
        "The same for the forced oscillator of a Mathieu system, alpha'' = -(a - 2 q cos 2t) s(alpha) + forcing "
        "cos(2 harmonic t) (T = pi; s = sin for nonlinearity 'sine', the identity for 'linear'), continued in "
        "'a' or 'q' from start to stop.");
  py::class_<NonlinearLyapunov>(m, "NonlinearLyapunov",
                                "The finite-time Lyapunov exponent of a nonlinear run (docs/model.md, "
                                "\"Chaotic motion\").")
      .def_readonly("exponent_per_orbit", &NonlinearLyapunov::exponent_per_orbit, "FTLE lambda [1/orbit]")
      .def_readonly("exponent_per_second", &NonlinearLyapunov::exponent_per_second, "FTLE lambda / T [1/s]")
      .def_readonly("orbits", &NonlinearLyapunov::orbits, "run length [orbits]")
      .def_readonly("period", &NonlinearLyapunov::period, "orbital period T [s]")
      .def_readonly("end_orbits", &NonlinearLyapunov::end_orbits, "each orbit's end t_j / T [orbits]")
      .def_readonly("log_growth", &NonlinearLyapunov::log_growth,
                    "ln(|delta(t_j)| / |delta(0)|) of the tangent at those times [-]")
      .def_readonly("stats", &NonlinearLyapunov::stats, "CVODE's counters")
      .def("__repr__", [](const NonlinearLyapunov& l) {
        return "NonlinearLyapunov(" + g4(l.exponent_per_orbit) + " /orbit = " + g4(l.exponent_per_second) +
               " /s over " + g4(l.orbits) + " orbits)";
      });
  py::class_<PredictabilityOptions>(m, "PredictabilityOptions",
                                    "Initial uncertainty, separation threshold and tolerance ratio of the "
                                    "predictability horizon.")
      .def(py::init([](double uncertainty, double threshold, double tolerance_ratio, double regular_growth) {
             PredictabilityOptions o{uncertainty, threshold, tolerance_ratio, regular_growth};
             validate(o);
             return o;
           }),
           "uncertainty"_a = PredictabilityOptions{}.uncertainty, "threshold"_a = PredictabilityOptions{}.threshold,
           "tolerance_ratio"_a = PredictabilityOptions{}.tolerance_ratio,
           "regular_growth"_a = PredictabilityOptions{}.regular_growth)
      .def_readonly("uncertainty", &PredictabilityOptions::uncertainty, "initial uncertainty delta_0 [rad]")
      .def_readonly("threshold", &PredictabilityOptions::threshold, "separation threshold Delta [rad]")
      .def_readonly("tolerance_ratio", &PredictabilityOptions::tolerance_ratio,
                    "the second run at rtol / ratio, atol / ratio [-]")
      .def_readonly("regular_growth", &PredictabilityOptions::regular_growth,
                    "tangent growth per orbit of run beyond which the exponent is clearly positive [-]")
      .def("__repr__", [](const PredictabilityOptions& o) {
        return "PredictabilityOptions(uncertainty=" + format_value(o.uncertainty) + ", threshold=" +
               format_value(o.threshold) + ", tolerance_ratio=" + format_value(o.tolerance_ratio) +
               ", regular_growth=" + format_value(o.regular_growth) + ")";
      });
  py::class_<Predictability>(m, "Predictability",
                             "The FTLE of a nonlinear run, the horizon it implies and the horizon measured by two "
                             "runs at different tolerances.")
      .def_readonly("lyapunov", &Predictability::lyapunov, "NonlinearLyapunov of the run")
      .def_readonly("options", &Predictability::options, "PredictabilityOptions used")
      .def_readonly("horizon_orbits", &Predictability::horizon_orbits,
                    "ln(threshold / uncertainty) / lambda [orbits] (inf when lambda <= 0)")
      .def_readonly("horizon_s", &Predictability::horizon_s, "the same [s]")
      .def_readonly("separation_orbits", &Predictability::separation_orbits,
                    "when the runs at rtol and rtol / ratio first differ by more than the threshold [orbits] "
                    "(inf: never within the run)")
      .def_readonly("max_separation", &Predictability::max_separation,
                    "max |alpha_1 - alpha_2| of those runs [rad]")
      .def_readonly("chaotic", &Predictability::chaotic,
                    "the exponent is clearly positive (tangent growth beyond regular_growth x orbits) or the two "
                    "runs separate within the run")
      .def_readonly("beyond_horizon", &Predictability::beyond_horizon,
                    "horizon or separation within the run: the run's own figures are not reproducible")
      .def("__repr__", [](const Predictability& p) {
        return std::string("Predictability(") + (p.chaotic ? "chaotic" : "regular") +
               (p.beyond_horizon ? " beyond its horizon" : "") + ", FTLE " +
               g4(p.lyapunov.exponent_per_orbit) + " /orbit, horizon " + g4(p.horizon_orbits) +
               " orbits, runs at two tolerances separate " +
               (std::isfinite(p.separation_orbits) ? "at " + g4(p.separation_orbits) + " orbits"
                                                   : "never (max " + g4(p.max_separation) + " rad)") +
               ", of " + g4(p.lyapunov.orbits) + ")";
      });
  py::class_<FiveNumberSummary>(m, "FiveNumberSummary", "Five-number summary of a sample (quartiles as numpy's linear).")
      .def_readonly("min", &FiveNumberSummary::min, "smallest value [the sample's units]")
      .def_readonly("lower_quartile", &FiveNumberSummary::lower_quartile, "25 % quantile [the sample's units]")
      .def_readonly("median", &FiveNumberSummary::median, "50 % quantile [the sample's units]")
      .def_readonly("upper_quartile", &FiveNumberSummary::upper_quartile, "75 % quantile [the sample's units]")
      .def_readonly("max", &FiveNumberSummary::max, "largest value [the sample's units]")
      .def("__repr__", [](const FiveNumberSummary& d) { return "FiveNumberSummary(min / q1 / median / q3 / max = " + five(d, 1) + ")"; });
  m.def("five_number_summary", [](const RealArray& sample) { return five_number_summary(sample.vector("sample")); }, "sample"_a,
        "The five-number summary (min, quartiles, median, max) of a sample; quartiles as numpy.quantile's linear.");
  py::class_<EnsembleOptions>(m, "EnsembleOptions",
                              "The ensemble's members: alpha0 + i step for i < perturbations, at every rtol.")
      .def(py::init([](int perturbations, double perturbation_step, std::vector<double> rtols) {
             EnsembleOptions o{perturbations, perturbation_step, std::move(rtols)};
             validate(o);
             return o;
           }),
           "perturbations"_a = EnsembleOptions{}.perturbations,
           "perturbation_step"_a = EnsembleOptions{}.perturbation_step, "rtols"_a = EnsembleOptions{}.rtols)
      .def_readonly("perturbations", &EnsembleOptions::perturbations, "initial angles per tolerance [-]")
      .def_readonly("perturbation_step", &EnsembleOptions::perturbation_step, "step of alpha0 [rad]")
      .def_readonly("rtols", &EnsembleOptions::rtols, "the tolerances (atol scaled with each) [-]")
      .def("__repr__", [](const EnsembleOptions& o) {
        std::string r;
        for (const double x : o.rtols) r += (r.empty() ? "" : ", ") + format_value(x);
        return "EnsembleOptions(perturbations=" + std::to_string(o.perturbations) + ", perturbation_step=" +
               format_value(o.perturbation_step) + ", rtols=[" + r + "])";
      });
  py::class_<NonlinearEnsemble>(m, "NonlinearEnsemble",
                                "Nonlinear runs over small changes of tolerance and initial angle, and the "
                                "distribution of their figures.")
      .def_readonly("options", &NonlinearEnsemble::options, "EnsembleOptions: the members' definition")
      .def_readonly("alpha0", &NonlinearEnsemble::alpha0, "each member's alpha(0) [rad]")
      .def_readonly("rtol", &NonlinearEnsemble::rtol, "each member's rtol [-]")
      .def_readonly("full_turns", &NonlinearEnsemble::full_turns, "net full turns, signed [-]")
      .def_readonly("max_abs_alpha", &NonlinearEnsemble::max_abs_alpha, "max |alpha| [rad]")
      .def_readonly("final_alpha", &NonlinearEnsemble::final_alpha, "alpha at the end, unwrapped [rad]")
      .def_readonly("tumbling", &NonlinearEnsemble::tumbling, "members that tumble [-]")
      .def_readonly("turns", &NonlinearEnsemble::turns, "FiveNumberSummary of full_turns [-]")
      .def_readonly("max_abs", &NonlinearEnsemble::max_abs, "FiveNumberSummary of max_abs_alpha [rad]")
      .def_readonly("final", &NonlinearEnsemble::final, "FiveNumberSummary of final_alpha [rad]")
      .def_readonly("steps", &NonlinearEnsemble::steps, "CVODE steps over all members [-]")
      .def("__repr__", [](const NonlinearEnsemble& e) {
        return "NonlinearEnsemble(" + std::to_string(e.alpha0.size()) + " runs, " + std::to_string(e.tumbling) +
               " tumble; full turns min / q1 / median / q3 / max = " + five(e.turns, 1) + "; max |alpha| " +
               five(e.max_abs, 180 / pi) + " deg)";
      });
  py::class_<NonlinearAssessment>(m, "NonlinearAssessment",
                                  "A nonlinear run's predictability and, when chaotic, the ensemble that replaces "
                                  "its single-run figures.")
      .def_readonly("predictability", &NonlinearAssessment::predictability, "Predictability of the run")
      .def_readonly("ensemble", &NonlinearAssessment::ensemble, "NonlinearEnsemble, or None (a regular run)")
      .def("__repr__", [](const NonlinearAssessment& a) {
        return "NonlinearAssessment(" + std::string(a.predictability.chaotic ? "chaotic" : "regular") + ", FTLE " +
               g4(a.predictability.lyapunov.exponent_per_orbit) + " /orbit, horizon " +
               g4(a.predictability.horizon_orbits) + " orbits" +
               (a.ensemble ? ", " + std::to_string(a.ensemble->alpha0.size()) + " runs: full turns median " +
                                 g4(a.ensemble->turns.median) + " (" + g4(a.ensemble->turns.min) + " to " +
                                 g4(a.ensemble->turns.max) + ")"
                           : std::string()) +
               ")";
      });
  m.def("nonlinear_lyapunov",
        [](const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
           const std::optional<MomentCurve>& curve, const IntegratorOptions& options) {
          Interruptible guard;
          return nonlinear_lyapunov(model, alpha0, alpha_rate0, orbits, curve, options);
        },
        "model"_a, "alpha0"_a, "alpha_rate0"_a, "orbits"_a, "curve"_a = py::none(), "options"_a = IntegratorOptions{},
        "The finite-time Lyapunov exponent of simulate_nonlinear's run (alpha0 [rad], alpha_rate0 [rad/s], "
        "orbits): the variational equation beside the motion, renormalised every orbit.");
  m.def("nonlinear_predictability",
        [](const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
           const std::optional<MomentCurve>& curve, int points_per_orbit, const IntegratorOptions& options,
           const PredictabilityOptions& predictability) {
          Interruptible guard;
          return nonlinear_predictability(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, options,
                                          predictability);
        },
        "model"_a, "alpha0"_a, "alpha_rate0"_a, "orbits"_a, "curve"_a = py::none(), "points_per_orbit"_a = default_points_per_orbit,
        "options"_a = IntegratorOptions{}, "predictability"_a = PredictabilityOptions{},
        "The FTLE, the predictability horizon ln(threshold / uncertainty) / lambda and the separation time of "
        "runs at rtol and rtol / ratio.");
  m.def("nonlinear_ensemble",
        [](const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
           const std::optional<MomentCurve>& curve, int points_per_orbit, const IntegratorOptions& options,
           const EnsembleOptions& ensemble) {
          Interruptible guard;
          return nonlinear_ensemble(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, options, ensemble);
        },
        "model"_a, "alpha0"_a, "alpha_rate0"_a, "orbits"_a, "curve"_a = py::none(), "points_per_orbit"_a = default_points_per_orbit,
        "options"_a = IntegratorOptions{}, "ensemble"_a = EnsembleOptions{},
        "simulate_nonlinear over alpha0 + i step and every rtol of `ensemble` (serially), with the distribution "
        "of net full turns, max |alpha| and final alpha.");
  m.def("assess_nonlinear",
        [](const PitchModel& model, double alpha0, double alpha_rate0, double orbits,
           const std::optional<MomentCurve>& curve, int points_per_orbit, const IntegratorOptions& options,
           const PredictabilityOptions& predictability, const EnsembleOptions& ensemble, bool always_ensemble) {
          Interruptible guard;
          return assess_nonlinear(model, alpha0, alpha_rate0, orbits, curve, points_per_orbit, options,
                                  predictability, ensemble, always_ensemble);
        },
        "model"_a, "alpha0"_a, "alpha_rate0"_a, "orbits"_a, "curve"_a = py::none(), "points_per_orbit"_a = default_points_per_orbit,
        "options"_a = IntegratorOptions{}, "predictability"_a = PredictabilityOptions{},
        "ensemble"_a = EnsembleOptions{}, "always_ensemble"_a = false,
        "simulate_nonlinear's run judged: its Predictability and, when chaotic (or always_ensemble), the "
        "NonlinearEnsemble whose distribution replaces the single run's figures.");
}

}  // namespace dipte::bindings
