#include <pybind11/complex.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "dipte/errors.hpp"
#include "dipte/floquet.hpp"
#include "dipte/margin.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/parameters.hpp"
#include "real_array.hpp"
#include "register.hpp"

namespace py = pybind11;
using namespace py::literals;

namespace dipte::bindings {

namespace {

// A Python subclass of PeriodicSystem: period and name (properties, or methods) and
// at(t) -> (d, d_rate, k) are its own. Every call takes the GIL (the engine releases it
// around long work), so a Python system is slow but works on every path, charts included.
class PyPeriodicSystem : public PeriodicSystem {
 public:
  double period() const override {
    py::gil_scoped_acquire gil;  // also for the cast and the object's release
    return member("period").cast<double>();
  }
  void at(double t, double& d, double& d_rate, double& k) const override {
    py::gil_scoped_acquire gil;
    const py::tuple r = member("at", false)(t);
    if (r.size() != 3) throw InputError("PeriodicSystem.at(t) must return (d, d_rate, k), got " + std::to_string(r.size()) + " values");
    d = r[0].cast<double>(), d_rate = r[1].cast<double>(), k = r[2].cast<double>();
  }
  std::string name() const override {
    py::gil_scoped_acquire gil;
    return member("name").cast<std::string>();
  }
  bool smooth() const override {  // optional in a subclass: unknown means no
    py::gil_scoped_acquire gil;
    try {
      return member("smooth").cast<bool>();
    } catch (const InputError&) {
      return false;
    }
  }
  std::vector<double> breakpoints() const override {  // optional in a subclass: none by default
    py::gil_scoped_acquire gil;
    try {
      return member("breakpoints").cast<std::vector<double>>();
    } catch (const InputError&) {
      return {};
    }
  }
  int breakpoint_continuity() const override {  // optional in a subclass: a jump by default
    py::gil_scoped_acquire gil;
    try {
      return member("breakpoint_continuity").cast<int>();
    } catch (const InputError&) {
      return -1;
    }
  }

 private:
  // The subclass's attribute: a property's value, or a method (called when `call`), never the
  // base class's own (which would call back here).
  py::object member(const char* attribute, bool call = true) const {  // the caller holds the GIL
    const py::handle self = py::detail::get_object_handle(static_cast<const PeriodicSystem*>(this),
                                                          py::detail::get_type_info(typeid(PeriodicSystem)));
    const py::object base = py::module_::import("dipte._core").attr("PeriodicSystem").attr("__dict__")[attribute];
    const py::object mine = py::getattr(py::type::handle_of(self), attribute, py::none());
    if (mine.is_none() || mine.is(base)) {
      throw InputError(std::string("PeriodicSystem subclass does not define ") + attribute);
    }
    py::object value = py::getattr(self, attribute);
    return call && PyCallable_Check(value.ptr()) ? value() : value;
  }
};

}  // namespace

namespace {

// The family each input stands for in a margin or band search: a model's (its orbit fixed),
// a spec's (every registry parameter), a Mathieu system's (a and q).
DipteFamily family_of(const PitchModel& model) { return DipteFamily(model); }
DipteFamily family_of(const ModelSpec& spec) { return DipteFamily(spec); }
MathieuFamily family_of(const MathieuSystem& system) { return MathieuFamily(system.a(), system.q()); }

// stability_margin and stable_bands for one kind of input, with MarginOptions' fields as keywords.
template <class Input>
void def_regions(py::module_& m, const char* input, const char* margin_doc, const char* bands_doc) {
  const MarginOptions d{};
  m.def("stability_margin",
        [](const Input& in, const std::string& parameter, double span, double xtol, double step, int samples,
           const FastOptions& fast) {
          return stability_margin(family_of(in), parameter, span, MarginOptions{xtol, step, samples, fast});
        },
        py::arg(input), "parameter"_a, "span"_a, py::kw_only(), "xtol"_a = d.xtol,
        "max_rotation_step"_a = d.max_rotation_step, "min_samples"_a = d.min_samples, "fast"_a = d.fast,
        py::call_guard<Interruptible>(), margin_doc);
  m.def("stable_bands",
        [](const Input& in, const std::string& parameter, double lo, double hi, double xtol, double step,
           int samples, const FastOptions& fast) {
          return stable_bands(family_of(in), parameter, lo, hi, MarginOptions{xtol, step, samples, fast});
        },
        py::arg(input), "parameter"_a, "lo"_a, "hi"_a, py::kw_only(), "xtol"_a = d.xtol,
        "max_rotation_step"_a = d.max_rotation_step, "min_samples"_a = d.min_samples, "fast"_a = d.fast,
        py::call_guard<Interruptible>(), bands_doc);
}

}  // namespace

void register_floquet(py::module_& m) {
  py::class_<PeriodicSystem, PyPeriodicSystem, std::shared_ptr<PeriodicSystem>>(
      m, "PeriodicSystem",
      "T-periodic d(t) [1/s], d'(t) [1/s^2], k(t) [1/s^2] for Floquet analysis. Subclass it in Python "
      "with period (property), at(t) -> (d, d_rate, k) and name (property).")
      .def(py::init<>())
      .def_property_readonly("period", &PeriodicSystem::period, "T [s, or the system's time unit]")
      .def_property_readonly("name", &PeriodicSystem::name, "Name for messages and chart inputs")
      .def_property_readonly("smooth", &PeriodicSystem::smooth,
                             "whether d, d', k are smooth enough for the fast path's error estimate (a subclass "
                             "may define it; unknown systems say False). Smooth means: between the breakpoints")
      .def_property_readonly("breakpoints", &PeriodicSystem::breakpoints, "Times [s] in [0, T) where d, d' or k may jump or lose smoothness")
      .def_property_readonly("breakpoint_continuity", &PeriodicSystem::breakpoint_continuity,
                             "How smooth d, d', k stay at the breakpoints [-]: -1 a jump (the default), 0 a kink, 1 a "
                             "continuous first derivative; below 1 the fast path puts a grid node at each (a subclass "
                             "may define it)")
      .def("at",
           [](const PeriodicSystem& s, double t) {
             double d, d1, k;
             s.at(t, d, d1, k);
             return py::make_tuple(d, d1, k);
           },
           "t"_a, "(d [1/s], d' [1/s^2], k [1/s^2]) at t")
      .def("hill",
           [](const PeriodicSystem& s, const RealArray& t) {
             return py::vectorize([&s](double x) { return s.hill(x); })(t.array);
           },
           "t"_a, "b(t) = -k + d'/2 - d^2/4");
  py::class_<AffineSystem, PeriodicSystem, std::shared_ptr<AffineSystem>>(
      m, "AffineSystem", "A system whose coefficients are weighted sums of basis functions of time (the DiPTE model).")
      .def("forcing",
           [](const AffineSystem& s, const RealArray& t) {
             return py::vectorize([&s](double x) { return s.forcing(x); })(t.array);
           },
           "t"_a, "the forcing f(t) [rad/s^2]");
  py::class_<ModelSystem, AffineSystem, std::shared_ptr<ModelSystem>>(
      m, "ModelSystem", "The DiPTE pitch model's homogeneous equation as a periodic system.")
      .def(py::init<const PitchModel&>(), "model"_a)
      .def_property_readonly("model", &ModelSystem::model, "The pitch model");
  py::class_<MathieuSystem, PeriodicSystem, std::shared_ptr<MathieuSystem>>(
      m, "MathieuSystem", "x'' + (a - 2 q cos 2t) x = 0, T = pi")
      .def(py::init<double, double>(), "a"_a, "q"_a)
      .def_property_readonly("a", &MathieuSystem::a, "Mathieu's a [-]")
      .def_property_readonly("q", &MathieuSystem::q, "Mathieu's q [-]");
  py::class_<TabulatedSystem, PeriodicSystem, std::shared_ptr<TabulatedSystem>>(
      m, "TabulatedSystem", "d and k sampled over one period, periodic cubic splines")
      .def(py::init([](const RealArray& t, const RealArray& d, const RealArray& k, double period, double tolerance) {
             return std::make_shared<TabulatedSystem>(t.vector("t"), d.vector("damping"), k.vector("stiffness"), period,
                                                      tolerance);
           }),
           "t"_a, "damping"_a, "stiffness"_a, "period"_a, "periodicity_tolerance"_a = 0.5);
  py::class_<SeriesSystem, PeriodicSystem, std::shared_ptr<SeriesSystem>>(m, "SeriesSystem", "A periodic system given by elliptic-basis series of d(t) [1/s] and k(t) [1/s^2] over period T [s].")
      .def(py::init<BasisSeries, BasisSeries>(), "damping"_a, "stiffness"_a);

  py::class_<HillSpectrum>(m, "HillSpectrum", "Floquet multipliers of Hill's equation over one period and what they mean.")
      .def_property_readonly("classification", [](const HillSpectrum& s) { return to_string(s.classification); }, "stable, unstable, period_doubling or boundary")
      .def_property_readonly("multipliers", [](const HillSpectrum& s) {
        return std::vector<std::complex<double>>{s.multipliers[0], s.multipliers[1]};
      }, "Floquet multipliers of Hill's equation [-] per period")
      .def_readonly("spectral_radius", &HillSpectrum::spectral_radius, "max |multiplier| [-] per period")
      .def_readonly("exponent", &HillSpectrum::exponent, "arccosh(|phi|)/T [1/s] (unstable only)")
      .def("__repr__", [](const HillSpectrum& s) {
        const std::string head = "HillSpectrum(" + to_string(s.classification) + ", spectral radius " +
                                 format_value(s.spectral_radius) + " per period, ";
        if (s.classification == StabilityClass::stable) return head + "elliptic)";
        return head + "exponent " + format_value(s.exponent) + " per unit of T (1/s for a pitch model))";
      });
  m.def("hill_spectrum", &hill_spectrum, "phi"_a, "period"_a, "boundary_tolerance"_a = default_boundary_tolerance, "Multipliers and class of Hill's equation from phi = tr(Phi_H)/2 [-], period [s] and boundary tolerance [-].");

  py::class_<FloquetResult>(m, "FloquetResult", "Both monodromies and every check (docs/model.md).")
      .def_readonly("hill_monodromy", &FloquetResult::hill_monodromy, "Phi_H over one period, state (beta [rad], beta' [rad/s]): entries [-], [s]; [1/s], [-]")
      .def_readonly("damped_monodromy", &FloquetResult::damped_monodromy, "Phi_D over one period, state (alpha [rad], alpha' [rad/s]): entries [-], [s]; [1/s], [-]")
      .def_readonly("phi", &FloquetResult::phi, "tr(Phi_H)/2 [-] (|phi| < 1: Hill stable)")
      .def_readonly("rotation_number", &FloquetResult::rotation_number,
                    "lifted rotation number rho [half-turns per period]: an integer where |phi| >= 1, "
                    "phi = cos(pi rho) where |phi| < 1; its integer part names the band (docs/model.md)")
      .def_readonly("hill", &FloquetResult::hill, "Hill's multipliers and class")
      .def_readonly("hill_det_error", &FloquetResult::hill_det_error, "|det Phi_H - 1| [-]")
      .def_readonly("damping_integral", &FloquetResult::damping_integral, "int_0^T d dt [-]")
      .def_readonly("damped_det_error", &FloquetResult::damped_det_error, "|det Phi_D / exp(int d) - 1| [-]")
      .def_property_readonly("damped_multipliers", [](const FloquetResult& r) {
        return std::vector<std::complex<double>>{r.damped_multipliers[0], r.damped_multipliers[1]};
      }, "lambda_D [-] per period")
      .def_readonly("damped_spectral_radius", &FloquetResult::damped_spectral_radius, "max |lambda_D| [-] per period (< 1: asymptotically stable)")
      .def_readonly("damped_multiplier_error", &FloquetResult::damped_multiplier_error, "Estimated error of the damped multipliers [-]")
      .def_readonly("asymptotically_stable", &FloquetResult::asymptotically_stable, "max |lambda_D| < 1")
      .def_readonly("period", &FloquetResult::period, "T [s]")
      .def_readonly("stats", &FloquetResult::stats, "CVODE's counters (CVODE path)")
      .def_readonly("error_estimate", &FloquetResult::error_estimate,
                    "fast path: estimate of |phi error| [-] (nan on the CVODE path)")
      .def_readonly("error_estimate_trusted", &FloquetResult::error_estimate_trusted,
                    "False where the coefficients are not known to be smooth between listed breakpoints (a "
                    "system without smooth = True): the estimate may then be far too small")
      .def("__repr__", [](const FloquetResult& r) {
        return "FloquetResult(" + to_string(r.hill.classification) + ", phi = " + format_value(r.phi) +
               ", rotation number " + format_value(r.rotation_number) + " half-turns per period, max |lambda_D| = " + format_value(r.damped_spectral_radius) + " per period (" +
               (r.asymptotically_stable ? "asymptotically stable" : "not asymptotically stable") +
               "), error estimate " + format_value(r.error_estimate) +
               (r.error_estimate_trusted ? "" : " (not trusted)") + ")";
      });

  py::class_<FastOptions>(m, "FastOptions", "Fast-path (Magnus) step grid options.")
      .def(py::init([](double theta, int min_steps, bool error_estimate) {
             return FastOptions{theta, min_steps, error_estimate};
           }),
           "theta"_a = FastOptions{}.theta, "min_steps"_a = FastOptions{}.min_steps,
           "error_estimate"_a = FastOptions{}.error_estimate)
      .def_readonly("theta", &FastOptions::theta, "max phase advance per step [rad]")
      .def_readonly("min_steps", &FastOptions::min_steps, "At least this many steps per period [-]")
      .def_readonly("error_estimate", &FastOptions::error_estimate, "Richardson estimate of |delta phi| on")
      .def("__repr__", [](const FastOptions& o) {
        return "FastOptions(theta=" + format_value(o.theta) + ", min_steps=" + std::to_string(o.min_steps) +
               ", error_estimate=" + (o.error_estimate ? "True" : "False") + ")";
      });

  m.def("floquet_cvode", &floquet_cvode, "system"_a, "options"_a = IntegratorOptions{},
        "boundary_tolerance"_a = default_boundary_tolerance, py::call_guard<Interruptible>(),
        "Reference path: CVODE integrates both monodromies over one period.");
  m.def("floquet_fast",
        [](const PeriodicSystem& system, const FastOptions& options, double boundary_tolerance) {
          FloquetResult r;
          {
            Interruptible guard;
            r = floquet_fast(system, options, boundary_tolerance);
          }
          if (options.error_estimate && !r.error_estimate_trusted) warn_untrusted_estimate("floquet_fast");
          return r;
        },
        "system"_a, "options"_a = FastOptions{}, "boundary_tolerance"_a = default_boundary_tolerance,
        "Fast path: 6th-order Magnus on a fixed grid, with a Richardson error estimate; "
        "UntrustedEstimateWarning when the estimate is not trusted (error_estimate_trusted).");
  py::class_<StabilityMargin>(m, "StabilityMargin",
                               "The ends of the band (stable) or instability interval that holds a design value, "
                               "from the lifted rotation number (None where no boundary lies within the searched span).")
      .def_readonly("parameter", &StabilityMargin::parameter, "Name of the parameter searched")
      .def_readonly("value", &StabilityMargin::value, "The design value [the parameter's unit]")
      .def_readonly("span", &StabilityMargin::span, "Searched value +- span [the parameter's unit]")
      .def_readonly("searched_below", &StabilityMargin::searched_below, "Lowest value searched [the parameter's unit]")
      .def_readonly("searched_above", &StabilityMargin::searched_above, "Highest value searched [the parameter's unit]")
      .def_readonly("rotation_number", &StabilityMargin::rotation_number, "rho at the design value [half-turns per period]")
      .def_readonly("below", &StabilityMargin::below, "Nearest boundary below the value [the parameter's unit] (None: none within the span)")
      .def_readonly("above", &StabilityMargin::above, "Nearest boundary above the value [the parameter's unit] (None: none within the span)")
      .def_readonly("phi_at_below", &StabilityMargin::phi_at_below, "|phi| [-] at the boundary below (1 to the tolerance)")
      .def_readonly("phi_at_above", &StabilityMargin::phi_at_above, "|phi| [-] at the boundary above (1 to the tolerance)")
      .def_readonly("guaranteed", &StabilityMargin::guaranteed,
                    "True: rho is monotone in the parameter over the range (b affine in it, db/dp of one sign at every "
                    "node), so no band was skipped; False: a stepped search (max_rotation_step)")
      .def_readonly("max_rotation_step", &StabilityMargin::max_rotation_step,
                    "The stepped search's largest change of rho between samples [half-turns] (0 when guaranteed)")
      .def_readonly("about", &StabilityMargin::about,
                    "Whose multipliers: 'alpha_zero' (the equation linearised about alpha = 0) or 'periodic_motion' "
                    "(the variational equation about the forced periodic motion, followed in the parameter)")
      .def_readonly("about_note", &StabilityMargin::about_note,
                    "Why a margin about the motion fell back to alpha = 0 ('' otherwise)")
      .def_readonly("motion_amplitude", &StabilityMargin::motion_amplitude,
                    "The motion's max |alpha| at the design value [rad] (0 about alpha = 0)")
      .def_readonly("motion_ends_below", &StabilityMargin::motion_ends_below,
                    "Where the followed motion is lost below the value before a boundary (a fold, or beyond "
                    "max_amplitude) [the parameter's unit] (None: not lost)")
      .def_readonly("motion_ends_above", &StabilityMargin::motion_ends_above, "Where the followed motion is lost above the value before a boundary [the parameter's unit] (None: not lost)")
      .def_property_readonly("distance", &StabilityMargin::distance, "Distance to the nearer boundary [the parameter's unit] (None: none found)")
      .def("__repr__", [](const StabilityMargin& s) {
        const std::string unit = parameter_unit(s.parameter);
        auto text = [&](const std::optional<double>& x) { return x ? with_unit(*x, unit) : std::string("None"); };
        return "StabilityMargin(" + s.parameter + " = " + with_unit(s.value, unit) + ": below " + text(s.below) +
               ", above " + text(s.above) + ", within +- " + with_unit(s.span, unit) + ", " +
               (s.guaranteed ? "guaranteed" : "not guaranteed") + ", about " + s.about + ")";
      });
  py::class_<StableBand>(m, "StableBand", "One stability interval of a parameter: |phi| < 1 and m < rho < m + 1 inside.")
      .def_readonly("lower", &StableBand::lower, "Lower end [the parameter's unit] (the range's end where it cuts the band)")
      .def_readonly("upper", &StableBand::upper, "Upper end [the parameter's unit]")
      .def_readonly("rotation_floor", &StableBand::rotation_floor, "m, rho's integer part in the band [-]")
      .def_readonly("rotation_lower", &StableBand::rotation_lower, "rho at the lower end [half-turns per period]")
      .def_readonly("rotation_upper", &StableBand::rotation_upper, "rho at the upper end [half-turns per period]")
      .def_property_readonly("width", [](const StableBand& b) { return b.upper - b.lower; }, "upper - lower [the parameter's unit]")
      .def("__repr__", [](const StableBand& b) {
        return "StableBand(" + format_value(b.lower) + " .. " + format_value(b.upper) + ", " +
               std::to_string(b.rotation_floor) + " < rho < " + std::to_string(b.rotation_floor + 1) + ")";
      });
  py::class_<StableBands>(m, "StableBands", "Every stable band of a parameter in a range, in increasing order.")
      .def_readonly("parameter", &StableBands::parameter, "Name of the parameter")
      .def_readonly("lo", &StableBands::lo, "Range searched, lower end [the parameter's unit]")
      .def_readonly("hi", &StableBands::hi, "Range searched, upper end [the parameter's unit]")
      .def_readonly("truncated", &StableBands::truncated,
                    "The search stopped below the hi asked for, at the last value that can be evaluated (hi)")
      .def_readonly("value", &StableBands::value, "The design value [the parameter's unit]")
      .def_readonly("bands", &StableBands::bands, "The bands (list of StableBand)")
      .def_readonly("guaranteed", &StableBands::guaranteed, "As StabilityMargin.guaranteed")
      .def_readonly("max_rotation_step", &StableBands::max_rotation_step, "As StabilityMargin.max_rotation_step [half-turns]")
      .def_readonly("evaluations", &StableBands::evaluations, "Floquet evaluations the search made [-]")
      .def("nearest_stable", &StableBands::nearest_stable, "x"_a,
           "The stable value nearest x [the parameter's unit] (x inside a band; None without bands)")
      .def("__len__", [](const StableBands& b) { return b.bands.size(); })
      .def("__repr__", [](const StableBands& b) {
        return "StableBands(" + b.parameter + " in [" + format_value(b.lo) + ", " + format_value(b.hi) + "]: " +
               std::to_string(b.bands.size()) + " bands, " + (b.guaranteed ? "guaranteed" : "not guaranteed") + ")";
      });
  m.def("with_parameter", &with_parameter, "model"_a, "parameter"_a, "value"_a,
        "The model with one registry parameter changed (not the orbit's), forcing none.");
  const char* margin_doc =
      "The ends [the parameter's unit] of the band or instability interval holding the design value of a parameter "
      "(registry names: cma, damping_sum, inertia, sigma, density_scale, ...; with a ModelSpec also perigee_km and "
      "apogee_km; a and q of a MathieuSystem) within value +- span, from the lifted rotation number rho: bisection "
      "on rho's band, guaranteed to skip no band where rho is monotone in the parameter, else a search stepping so "
      "that rho changes by at most max_rotation_step [half-turns] between samples (at least min_samples of them); "
      "boundaries to xtol |value| (xtol at 0). By the fast path (fast: FastOptions). below, above and distance are "
      "None where no boundary lies within the span.";
  const char* bands_doc =
      "Every stable band of a parameter in [lo, hi] [the parameter's unit], by the same search as stability_margin "
      "(boundaries to xtol max(|lo|, |hi|)).";
  def_regions<PitchModel>(m, "model", margin_doc, bands_doc);
  def_regions<ModelSpec>(m, "spec", margin_doc, bands_doc);
  def_regions<MathieuSystem>(m, "system", margin_doc, bands_doc);
  // The roll-yaw margin (dipte/margin.hpp): classes as their names, as RollYawResult's.
  auto class_name = [](const std::optional<RollYawClass>& c) -> std::optional<std::string> {
    return c ? std::optional<std::string>(to_string(*c)) : std::nullopt;
  };
  py::class_<RollYawMargin>(m, "RollYawMargin",
                            "How far a registry parameter moves before the roll-yaw verdict changes between unstable "
                            "and not unstable (docs/model.md, \"Roll-yaw margins\"); None where no boundary lies "
                            "within the searched span.")
      .def_readonly("parameter", &RollYawMargin::parameter, "Name of the parameter searched")
      .def_readonly("value", &RollYawMargin::value, "The design value [the parameter's unit]")
      .def_readonly("span", &RollYawMargin::span, "Searched value +- span [the parameter's unit]")
      .def_readonly("searched_below", &RollYawMargin::searched_below, "Lowest value searched [the parameter's unit]")
      .def_readonly("searched_above", &RollYawMargin::searched_above, "Highest value searched [the parameter's unit]")
      .def_property_readonly("design_class", [](const RollYawMargin& r) { return to_string(r.design_class); },
                             "The roll-yaw class at the design value")
      .def_property_readonly("reference", [](const RollYawMargin& r) { return to_string(r.reference); },
                             "The pitch motion linearised about: 'periodic_motion' or 'alpha_zero'")
      .def_readonly("about_note", &RollYawMargin::about_note, "Why the reference fell back to alpha = 0 ('' otherwise)")
      .def_readonly("below", &RollYawMargin::below, "Nearest boundary below the value [the parameter's unit] (None: none within the span)")
      .def_readonly("above", &RollYawMargin::above, "Nearest boundary above the value [the parameter's unit] (None: none within the span)")
      .def_property_readonly("class_below", [class_name](const RollYawMargin& r) { return class_name(r.class_below); },
                             "The class just past the boundary below (None: no boundary)")
      .def_property_readonly("class_above", [class_name](const RollYawMargin& r) { return class_name(r.class_above); },
                             "The class just past the boundary above (None: no boundary)")
      .def_readonly("reference_ends_below", &RollYawMargin::reference_ends_below,
                    "Where the periodic reference is lost below the value before a boundary [the parameter's unit] (None: not lost)")
      .def_readonly("reference_ends_above", &RollYawMargin::reference_ends_above,
                    "Where the periodic reference is lost above the value before a boundary [the parameter's unit] (None: not lost)")
      .def_readonly("unresolved_below", &RollYawMargin::unresolved_below,
                    "Where the search below ended unresolved: the invariants changed by more than max_invariant_step across the smallest step [the parameter's unit] (None: resolved)")
      .def_readonly("unresolved_above", &RollYawMargin::unresolved_above,
                    "Where the search above ended unresolved [the parameter's unit] (None: resolved)")
      .def_readonly("guaranteed", &RollYawMargin::guaranteed, "Always False: a stepped search")
      .def_readonly("max_invariant_step", &RollYawMargin::max_invariant_step,
                    "The largest change of the invariants c1, c2 between samples [-]")
      .def_readonly("evaluations", &RollYawMargin::evaluations, "Roll-yaw Floquet analyses the search made [-]")
      .def_property_readonly("distance", &RollYawMargin::distance,
                             "Distance to the nearer boundary [the parameter's unit] (None: none found)")
      .def("__repr__", [](const RollYawMargin& r) {
        const std::string unit = parameter_unit(r.parameter);
        auto text = [&](const std::optional<double>& x) { return x ? with_unit(*x, unit) : std::string("None"); };
        return "RollYawMargin(" + r.parameter + " = " + with_unit(r.value, unit) + ", " + to_string(r.design_class) +
               ": below " + text(r.below) + ", above " + text(r.above) + ", within +- " + with_unit(r.span, unit) +
               ", about " + to_string(r.reference) + ", " + std::to_string(r.evaluations) + " analyses)";
      });
  m.def("fast_path_isa", &fast_path_isa,
        "The instruction set the fast path runs on (avx512, avx2 or baseline; DIPTE_SIMD "
        "forces one). Results are bit-identical for every variant.");
}

}  // namespace dipte::bindings
