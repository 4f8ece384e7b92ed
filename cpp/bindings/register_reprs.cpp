// __repr__ of the classes whose register_* file gives none: each is the engine's describe()
// (dipte/describe.hpp), so that C++ users get the same one-line text.
#include <pybind11/pybind11.h>

#include "dipte/aero/coupling.hpp"
#include "dipte/aero/mass.hpp"
#include "dipte/aero/mesh.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/config.hpp"
#include "dipte/coefficient_source.hpp"
#include "dipte/continuation.hpp"
#include "dipte/describe.hpp"
#include "dipte/fit_target.hpp"
#include "dipte/integrator.hpp"
#include "dipte/lyapunov.hpp"
#include "dipte/mission.hpp"
#include "dipte/model.hpp"
#include "dipte/orbit.hpp"
#include "dipte/periodic_spline.hpp"
#include "dipte/pitch.hpp"
#include "dipte/periodic_system.hpp"
#include "dipte/roll_yaw.hpp"
#include "dipte/sweep.hpp"
#include "dipte/uncertain.hpp"
#include "register.hpp"

namespace py = pybind11;

namespace dipte::bindings {
namespace {
// The bound class of each T... gets __repr__ = describe(const T&).
template <class... T>
void repr_from_describe() {
  (py::reinterpret_borrow<py::class_<T>>(py::type::of<T>()).def("__repr__", [](const T& t) { return describe(t); }), ...);
}

// The base T's __repr__ for it and every subclass (a Python one too): the object's class name,
// then describe_fields(const T&).
template <class T>
void repr_of_subclasses() {
  py::type::of<T>().attr("__repr__") = py::cpp_function(
      [](const py::object& self) {
        return py::str(py::type::of(self).attr("__name__")).cast<std::string>() + describe_fields(self.cast<const T&>());
      },
      py::is_method(py::type::of<T>()), py::name("__repr__"));
}
}  // namespace

void register_reprs(py::module_&) {
  repr_of_subclasses<PeriodicSystem>();  // ModelSystem, MathieuSystem, TabulatedSystem, SeriesSystem
  repr_of_subclasses<CoefficientSource>();  // ExactSource, FitSource
  repr_from_describe<AxisConfig, BasisOptions, DipteChartSpec, Environment, LyapunovCoefficients, MathieuChartSpec,
                     MissionOptions, SweepOptions, UqOptions>();
  repr_from_describe<aero::AeroOptions, aero::Box, aero::CouplingOptions, aero::FlowConditions, aero::GasSurface,
                     aero::MassPart, aero::Plate, aero::RearPanels>();
  repr_from_describe<BasisFit, BasisSeries, Continuation, ContinuationPoint, ElementRates, FittedQuantity,
                     IntegratorStats, LyapunovReduction, MissionElements, MissionResult, OrbitSamples, OrbitState,
                     OrbitStates, PitchCoefficientArrays, PitchHistory, PitchSummary, PeriodicSpline, ResidualStats,
                     RollYawChart, RollYawSpectrum>();
  repr_from_describe<aero::AeroCurve, aero::AeroPoint, aero::FlowPoint, aero::GeometryVehicle, aero::MassProperties,
                     aero::OrbitAeroSample, aero::PanelAero, aero::TriangleMesh, aero::Trim>();
}
}  // namespace dipte::bindings
