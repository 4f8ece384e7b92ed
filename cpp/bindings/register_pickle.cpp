// Pickling of every engine class Python sees (pickle.hpp): the structs through their fields,
// the classes with private state through their public constructors. Registered after every
// class exists (module.cpp calls this last); tests/python/test_pickle.py round-trips each and
// names the few that refuse pickling, with the reason.
#include <string>

#include "dipte/aero/coupling.hpp"
#include "dipte/aero/gas_surface.hpp"
#include "dipte/aero/mass.hpp"
#include "dipte/aero/mesh.hpp"
#include "dipte/aero/panel_aero.hpp"
#include "dipte/aero/shapes.hpp"
#include "dipte/aero/vehicle_file.hpp"
#include "dipte/atmosphere.hpp"
#include "dipte/attitude.hpp"
#include "dipte/basis_fit.hpp"
#include "dipte/coefficient_source.hpp"
#include "dipte/config.hpp"
#include "dipte/continuation.hpp"
#include "dipte/elliptic.hpp"
#include "dipte/floquet.hpp"
#include "dipte/lyapunov.hpp"
#include "dipte/margin.hpp"
#include "dipte/mission.hpp"
#include "dipte/model.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"
#include "dipte/parameters.hpp"
#include "dipte/periodic_motion.hpp"
#include "dipte/pitch.hpp"
#include "dipte/roll_yaw.hpp"
#include "dipte/sweep.hpp"
#include "dipte/uncertain.hpp"
#include "pickle.hpp"
#include "register.hpp"

namespace py = pybind11;

namespace dipte::bindings {

// Structs inside bound classes that are no Python class themselves.
template <>
struct Codec<ModelOptions> : Fields<ModelOptions, &ModelOptions::forcing, &ModelOptions::rate_coupling,
                                    &ModelOptions::gravity_gradient, &ModelOptions::density_scale> {};
template <>
struct Codec<ModelParameters>
    : Fields<ModelParameters, &ModelParameters::apogee_km, &ModelParameters::perigee_km,
             &ModelParameters::inclination_deg, &ModelParameters::argument_of_perigee_deg, &ModelParameters::vehicle,
             &ModelParameters::coefficients, &ModelParameters::options> {};
template <>
struct Codec<FitSourceOptions>
    : Fields<FitSourceOptions, &FitSourceOptions::density, &FitSourceOptions::speed,
             &FitSourceOptions::equation_of_centre, &FitSourceOptions::samples, &FitSourceOptions::sampling> {};

void register_pickle(py::module_&) {
  pickle_fields<aero::Box, &aero::Box::center, &aero::Box::size, &aero::Box::divisions>();
  pickle_fields<aero::Plate, &aero::Plate::center, &aero::Plate::edge_a, &aero::Plate::edge_b, &aero::Plate::divisions_a, &aero::Plate::divisions_b>();
  pickle_fields<aero::RearPanels, &aero::RearPanels::count, &aero::RearPanels::panel_length, &aero::RearPanels::panel_width, &aero::RearPanels::hinge_angle, &aero::RearPanels::divisions>();
  pickle_fields<aero::MassProperties, &aero::MassProperties::mass, &aero::MassProperties::center_of_mass, &aero::MassProperties::inertia>();
  pickle_fields<aero::MassPart, &aero::MassPart::mass, &aero::MassPart::centroid, &aero::MassPart::second_moment>();
  pickle_fields<aero::FlowConditions, &aero::FlowConditions::speed, &aero::FlowConditions::temperature, &aero::FlowConditions::molar_mass>();
  pickle_fields<aero::GasSurface, &aero::GasSurface::model, &aero::GasSurface::energy_accommodation, &aero::GasSurface::normal_accommodation, &aero::GasSurface::tangential_accommodation, &aero::GasSurface::wall_temperature>();
  pickle_fields<aero::AeroOptions, &aero::AeroOptions::reference_area, &aero::AeroOptions::reference_length, &aero::AeroOptions::center_of_mass, &aero::AeroOptions::surface, &aero::AeroOptions::flow, &aero::AeroOptions::ray_cast_shadows, &aero::AeroOptions::back_face_flux, &aero::AeroOptions::open_mesh, &aero::AeroOptions::center_of_mass_outside>();
  pickle_fields<aero::AeroPoint, &aero::AeroPoint::alpha, &aero::AeroPoint::pitch_rate, &aero::AeroPoint::drag, &aero::AeroPoint::lift, &aero::AeroPoint::moment, &aero::AeroPoint::force, &aero::AeroPoint::moment_vector, &aero::AeroPoint::moment_slope, &aero::AeroPoint::pitch_damping, &aero::AeroPoint::shadowed>();
  pickle_fields<aero::AeroCurve, &aero::AeroCurve::alpha, &aero::AeroCurve::drag, &aero::AeroCurve::lift, &aero::AeroCurve::moment, &aero::AeroCurve::moment_slope, &aero::AeroCurve::pitch_damping, &aero::AeroCurve::force, &aero::AeroCurve::moment_vector, &aero::AeroCurve::shadowed>();
  pickle_fields<aero::FlowPoint, &aero::FlowPoint::force, &aero::FlowPoint::moment, &aero::FlowPoint::shadowed>();
  pickle_fields<aero::LateralDerivatives, &aero::LateralDerivatives::clbeta, &aero::LateralDerivatives::cnbeta, &aero::LateralDerivatives::clp, &aero::LateralDerivatives::clr, &aero::LateralDerivatives::cnp, &aero::LateralDerivatives::cnr>();
  pickle_fields<aero::Trim, &aero::Trim::alpha, &aero::Trim::moment_slope, &aero::Trim::pitch_damping, &aero::Trim::stable>();
  pickle_fields<aero::GeometryVehicle, &aero::GeometryVehicle::mesh, &aero::GeometryVehicle::mass, &aero::GeometryVehicle::reference_area, &aero::GeometryVehicle::reference_length, &aero::GeometryVehicle::flow, &aero::GeometryVehicle::surface, &aero::GeometryVehicle::source, &aero::GeometryVehicle::text, &aero::GeometryVehicle::hinge_angle_deg, &aero::GeometryVehicle::has_rear_panels, &aero::GeometryVehicle::center_of_mass_outside>();
  pickle_fields<aero::CouplingOptions, &aero::CouplingOptions::ray_cast_shadows, &aero::CouplingOptions::back_face_flux, &aero::CouplingOptions::orbit_samples, &aero::CouplingOptions::threads, &aero::CouplingOptions::co_rotating>();
  pickle_fields<aero::OrbitAeroSample, &aero::OrbitAeroSample::time, &aero::OrbitAeroSample::altitude, &aero::OrbitAeroSample::flow, &aero::OrbitAeroSample::speed_ratio, &aero::OrbitAeroSample::trim, &aero::OrbitAeroSample::drag>();
  pickle_fields<aero::GeometryCoupling, &aero::GeometryCoupling::source, &aero::GeometryCoupling::triangles, &aero::GeometryCoupling::mass, &aero::GeometryCoupling::vehicle, &aero::GeometryCoupling::coefficients, &aero::GeometryCoupling::trim, &aero::GeometryCoupling::trims, &aero::GeometryCoupling::curve, &aero::GeometryCoupling::options, &aero::GeometryCoupling::speed_ratio, &aero::GeometryCoupling::flow_source, &aero::GeometryCoupling::flow_origin, &aero::GeometryCoupling::along_orbit, &aero::GeometryCoupling::coupling, &aero::GeometryCoupling::input>();
  pickle_fields<AttitudeInitial, &AttitudeInitial::roll, &AttitudeInitial::pitch, &AttitudeInitial::yaw, &AttitudeInitial::roll_rate, &AttitudeInitial::pitch_rate, &AttitudeInitial::yaw_rate>();
  pickle_fields<AttitudeHistory, &AttitudeHistory::time, &AttitudeHistory::quaternion, &AttitudeHistory::roll, &AttitudeHistory::pitch, &AttitudeHistory::yaw, &AttitudeHistory::rate, &AttitudeHistory::sideslip, &AttitudeHistory::moment_model, &AttitudeHistory::stats>();
  pickle_fields<AxisConfig, &AxisConfig::name, &AxisConfig::start, &AxisConfig::stop, &AxisConfig::num, &AxisConfig::scale>();
  pickle_fields<Jacobi, &Jacobi::sn, &Jacobi::cn, &Jacobi::dn>();
  pickle_fields<ResidualStats, &ResidualStats::sum_squares, &ResidualStats::rms, &ResidualStats::max_abs, &ResidualStats::max_rel>();
  pickle_fields<BasisFit, &BasisFit::series, &BasisFit::samples, &BasisFit::target_sum_squares, &BasisFit::rank, &BasisFit::condition_number, &BasisFit::periodicity_defect, &BasisFit::periodicity_defect_rate, &BasisFit::fits_evaluated>();
  pickle_fields<OrbitSamples, &OrbitSamples::time, &OrbitSamples::density, &OrbitSamples::speed, &OrbitSamples::equation_of_centre>();
  pickle_fields<HillSpectrum, &HillSpectrum::classification, &HillSpectrum::multipliers, &HillSpectrum::spectral_radius, &HillSpectrum::exponent>();
  pickle_fields<FloquetResult, &FloquetResult::hill_monodromy, &FloquetResult::damped_monodromy, &FloquetResult::phi, &FloquetResult::rotation_number, &FloquetResult::hill, &FloquetResult::hill_det_error, &FloquetResult::damping_integral, &FloquetResult::damped_det_error, &FloquetResult::damped_multipliers, &FloquetResult::damped_spectral_radius, &FloquetResult::damped_multiplier_error, &FloquetResult::asymptotically_stable, &FloquetResult::period, &FloquetResult::stats, &FloquetResult::error_estimate, &FloquetResult::error_estimate_trusted>();
  pickle_fields<FastOptions, &FastOptions::theta, &FastOptions::min_steps, &FastOptions::error_estimate>();
  pickle_fields<StabilityMargin, &StabilityMargin::parameter, &StabilityMargin::value, &StabilityMargin::span, &StabilityMargin::searched_below, &StabilityMargin::searched_above, &StabilityMargin::rotation_number, &StabilityMargin::below, &StabilityMargin::above, &StabilityMargin::phi_at_below, &StabilityMargin::phi_at_above, &StabilityMargin::guaranteed, &StabilityMargin::max_rotation_step, &StabilityMargin::about, &StabilityMargin::about_note, &StabilityMargin::motion_amplitude, &StabilityMargin::motion_ends_below, &StabilityMargin::motion_ends_above>();
  pickle_fields<StableBand, &StableBand::lower, &StableBand::upper, &StableBand::rotation_floor, &StableBand::rotation_lower, &StableBand::rotation_upper>();
  pickle_fields<StableBands, &StableBands::parameter, &StableBands::lo, &StableBands::hi, &StableBands::truncated, &StableBands::value, &StableBands::bands, &StableBands::guaranteed, &StableBands::max_rotation_step, &StableBands::evaluations>();
  pickle_fields<MissionElements, &MissionElements::semi_major_axis, &MissionElements::eccentricity, &MissionElements::inclination, &MissionElements::argument_of_perigee, &MissionElements::raan, &MissionElements::time>();
  pickle_fields<ElementRates, &ElementRates::semi_major_axis, &ElementRates::eccentricity, &ElementRates::inclination, &ElementRates::argument_of_perigee, &ElementRates::raan, &ElementRates::time>();
  pickle_fields<MissionOptions, &MissionOptions::drag_coefficient, &MissionOptions::mass, &MissionOptions::reentry_altitude, &MissionOptions::max_years, &MissionOptions::f107, &MissionOptions::f107_days, &MissionOptions::f107_values, &MissionOptions::f107_origin, &MissionOptions::rtol, &MissionOptions::quadrature_nodes, &MissionOptions::max_change_per_orbit, &MissionOptions::fast, &MissionOptions::boundary_tolerance, &MissionOptions::threads, &MissionOptions::pitch_epochs_days, &MissionOptions::pitch_orbits, &MissionOptions::pitch_alpha0, &MissionOptions::pitch_alpha_rate0, &MissionOptions::pitch_points_per_orbit, &MissionOptions::pitch_integrator, &MissionOptions::pitch_curve, &MissionOptions::where>();
  pickle_fields<MissionResult, &MissionResult::day, &MissionResult::semi_major_axis, &MissionResult::eccentricity, &MissionResult::perigee_km, &MissionResult::apogee_km, &MissionResult::inclination, &MissionResult::argument_of_perigee, &MissionResult::raan, &MissionResult::period, &MissionResult::f107, &MissionResult::phi, &MissionResult::rotation_number, &MissionResult::damped_spectral_radius, &MissionResult::hill_class, &MissionResult::damped_monodromy, &MissionResult::log10_amplification, &MissionResult::pitch_epoch_days, &MissionResult::pitch_epoch_orbit, &MissionResult::pitch_max_abs_alpha_deg, &MissionResult::pitch_motion, &MissionResult::amplification_matrix, &MissionResult::amplification_log10_scale, &MissionResult::lifetime_days, &MissionResult::orbits_flown, &MissionResult::end_reason, &MissionResult::reentered, &MissionResult::end_perigee_km, &MissionResult::end_apogee_km, &MissionResult::class_changes, &MissionResult::stable_fraction, &MissionResult::first_stably_stable_orbit, &MissionResult::drag_coefficient, &MissionResult::mass, &MissionResult::ballistic_coefficient, &MissionResult::steps, &MissionResult::rejected_steps, &MissionResult::rate_evaluations, &MissionResult::seconds, &MissionResult::decay_seconds, &MissionResult::threads>();
  pickle_fields<BasisOptions, &BasisOptions::family, &BasisOptions::scaling, &BasisOptions::target, &BasisOptions::harmonics, &BasisOptions::m, &BasisOptions::search_m, &BasisOptions::m_max>();
  pickle_fields<Environment, &Environment::density, &Environment::density_rate, &Environment::speed, &Environment::speed_rate, &Environment::true_anomaly, &Environment::true_anomaly_rate, &Environment::true_anomaly_accel, &Environment::flow_direction, &Environment::flow_direction_rate, &Environment::flow_direction_accel, &Environment::flow_radial, &Environment::flow_transverse, &Environment::crossflow, &Environment::sideslip, &Environment::air_turn_rate>();
  pickle_fields<FittedQuantity, &FittedQuantity::fit, &FittedQuantity::held_out>();
  pickle_fields<Vehicle, &Vehicle::reference_area, &Vehicle::reference_length, &Vehicle::inertia, &Vehicle::inertia_xx, &Vehicle::inertia_zz>();
  pickle_fields<AeroCoefficients, &AeroCoefficients::cmq, &AeroCoefficients::cmadot, &AeroCoefficients::cma, &AeroCoefficients::clbeta, &AeroCoefficients::cnbeta, &AeroCoefficients::clp, &AeroCoefficients::clr, &AeroCoefficients::cnp, &AeroCoefficients::cnr>();
  pickle_fields<PitchCoefficientArrays, &PitchCoefficientArrays::pitch_rate_moment, &PitchCoefficientArrays::alpha_rate_moment, &PitchCoefficientArrays::alpha_moment, &PitchCoefficientArrays::gravity_stiffness, &PitchCoefficientArrays::gravity_forcing, &PitchCoefficientArrays::damping, &PitchCoefficientArrays::damping_rate, &PitchCoefficientArrays::stiffness, &PitchCoefficientArrays::hill, &PitchCoefficientArrays::forcing>();
  pickle_fields<IntegratorOptions, &IntegratorOptions::method, &IntegratorOptions::rtol, &IntegratorOptions::atol, &IntegratorOptions::max_steps>();
  pickle_fields<IntegratorStats, &IntegratorStats::steps, &IntegratorStats::rhs_evaluations, &IntegratorStats::error_test_failures, &IntegratorStats::nonlinear_iterations, &IntegratorStats::nonlinear_convergence_failures>();
  pickle_fields<PitchHistory, &PitchHistory::time, &PitchHistory::alpha, &PitchHistory::alpha_rate, &PitchHistory::stats>();
  pickle_fields<PitchSummary, &PitchSummary::max_abs_alpha_per_orbit, &PitchSummary::max_abs_alpha_at_perigee, &PitchSummary::pointing_limit, &PitchSummary::steady_max_abs_alpha, &PitchSummary::pointing_margin, &PitchSummary::pointing_met, &PitchSummary::settling_time>();
  pickle_fields<NonlinearPitchHistory, &NonlinearPitchHistory::time, &NonlinearPitchHistory::alpha, &NonlinearPitchHistory::alpha_rate, &NonlinearPitchHistory::motion, &NonlinearPitchHistory::full_turns, &NonlinearPitchHistory::max_abs_alpha, &NonlinearPitchHistory::final_centre, &NonlinearPitchHistory::moment_model, &NonlinearPitchHistory::stats>();
  pickle_fields<PeriodicMotion, &PeriodicMotion::converged, &PeriodicMotion::iterations, &PeriodicMotion::residual, &PeriodicMotion::alpha0, &PeriodicMotion::alpha_rate0, &PeriodicMotion::max_abs_alpha, &PeriodicMotion::time, &PeriodicMotion::alpha, &PeriodicMotion::alpha_rate, &PeriodicMotion::floquet, &PeriodicMotion::steps>();
  pickle_fields<ContinuationPoint, &ContinuationPoint::parameter, &ContinuationPoint::alpha0, &ContinuationPoint::alpha_rate0, &ContinuationPoint::max_abs_alpha, &ContinuationPoint::floquet>();
  pickle_fields<Bifurcation, &Bifurcation::kind, &Bifurcation::parameter, &Bifurcation::alpha0, &Bifurcation::after>();
  pickle_fields<Continuation, &Continuation::parameter, &Continuation::points, &Continuation::bifurcations, &Continuation::reached_stop, &Continuation::stopped>();
  pickle_fields<NonlinearLyapunov, &NonlinearLyapunov::exponent_per_orbit, &NonlinearLyapunov::exponent_per_second, &NonlinearLyapunov::orbits, &NonlinearLyapunov::period, &NonlinearLyapunov::end_orbits, &NonlinearLyapunov::log_growth, &NonlinearLyapunov::stats>();
  pickle_fields<PredictabilityOptions, &PredictabilityOptions::uncertainty, &PredictabilityOptions::threshold, &PredictabilityOptions::tolerance_ratio, &PredictabilityOptions::regular_growth>();
  pickle_fields<Predictability, &Predictability::lyapunov, &Predictability::options, &Predictability::horizon_orbits, &Predictability::horizon_s, &Predictability::separation_orbits, &Predictability::max_separation, &Predictability::chaotic, &Predictability::beyond_horizon>();
  pickle_fields<FiveNumberSummary, &FiveNumberSummary::min, &FiveNumberSummary::lower_quartile, &FiveNumberSummary::median, &FiveNumberSummary::upper_quartile, &FiveNumberSummary::max>();
  pickle_fields<EnsembleOptions, &EnsembleOptions::perturbations, &EnsembleOptions::perturbation_step, &EnsembleOptions::rtols>();
  pickle_fields<NonlinearEnsemble, &NonlinearEnsemble::options, &NonlinearEnsemble::alpha0, &NonlinearEnsemble::rtol, &NonlinearEnsemble::full_turns, &NonlinearEnsemble::max_abs_alpha, &NonlinearEnsemble::final_alpha, &NonlinearEnsemble::tumbling, &NonlinearEnsemble::turns, &NonlinearEnsemble::max_abs, &NonlinearEnsemble::final, &NonlinearEnsemble::steps>();
  pickle_fields<NonlinearAssessment, &NonlinearAssessment::predictability, &NonlinearAssessment::ensemble>();
  pickle_fields<OrbitState, &OrbitState::mean_anomaly, &OrbitState::eccentric_anomaly, &OrbitState::true_anomaly, &OrbitState::radius, &OrbitState::altitude, &OrbitState::speed, &OrbitState::radius_rate, &OrbitState::speed_rate, &OrbitState::true_anomaly_rate, &OrbitState::true_anomaly_accel>();
  pickle_fields<OrbitStates, &OrbitStates::mean_anomaly, &OrbitStates::eccentric_anomaly, &OrbitStates::true_anomaly, &OrbitStates::radius, &OrbitStates::altitude, &OrbitStates::speed, &OrbitStates::radius_rate, &OrbitStates::speed_rate, &OrbitStates::true_anomaly_rate, &OrbitStates::true_anomaly_accel>();
  pickle_fields<RollYawSpectrum, &RollYawSpectrum::classification, &RollYawSpectrum::multipliers, &RollYawSpectrum::spectral_radius, &RollYawSpectrum::invariants, &RollYawSpectrum::tolerance, &RollYawSpectrum::repeated>();
  pickle_fields<RollYawResult, &RollYawResult::monodromy, &RollYawResult::spectrum, &RollYawResult::error_estimate, &RollYawResult::invariant_error, &RollYawResult::damping_integral, &RollYawResult::det_error, &RollYawResult::reference, &RollYawResult::reference_converged, &RollYawResult::reference_alpha0, &RollYawResult::reference_alpha_rate0, &RollYawResult::reference_max_abs_alpha, &RollYawResult::period, &RollYawResult::stats, &RollYawResult::path, &RollYawResult::steps>();
  pickle_fields<RollYawMargin, &RollYawMargin::parameter, &RollYawMargin::value, &RollYawMargin::span, &RollYawMargin::searched_below, &RollYawMargin::searched_above, &RollYawMargin::design_class, &RollYawMargin::reference, &RollYawMargin::about_note, &RollYawMargin::below, &RollYawMargin::above, &RollYawMargin::class_below, &RollYawMargin::class_above, &RollYawMargin::reference_ends_below, &RollYawMargin::reference_ends_above, &RollYawMargin::unresolved_below, &RollYawMargin::unresolved_above, &RollYawMargin::guaranteed, &RollYawMargin::max_invariant_step, &RollYawMargin::evaluations>();
  pickle_fields<RollYawChart, &RollYawChart::axes, &RollYawChart::reference, &RollYawChart::classes, &RollYawChart::spectral_radius, &RollYawChart::error_estimate, &RollYawChart::path, &RollYawChart::steps_per_period, &RollYawChart::seconds>();
  pickle_fields<SweepAxis, &SweepAxis::name, &SweepAxis::values>();
  pickle_fields<GridBound, &GridBound::key, &GridBound::bound>();
  pickle_fields<SweepOptions, &SweepOptions::path, &SweepOptions::fast, &SweepOptions::cvode, &SweepOptions::boundary_tolerance, &SweepOptions::max_memory_bytes, &SweepOptions::threads, &SweepOptions::progress_interval, &SweepOptions::grid_bounds, &SweepOptions::bounds_only>();
  pickle_fields<DipteChartSpec, &DipteChartSpec::model, &DipteChartSpec::axes, &DipteChartSpec::options>();
  pickle_fields<MathieuChartSpec, &MathieuChartSpec::axes, &MathieuChartSpec::options>();
  pickle_fields<LyapunovCoefficients, &LyapunovCoefficients::I1, &LyapunovCoefficients::I2, &LyapunovCoefficients::k0, &LyapunovCoefficients::k1, &LyapunovCoefficients::k2, &LyapunovCoefficients::k3>();
  pickle_fields<LyapunovReduction, &LyapunovReduction::trapezoid, &LyapunovReduction::boole, &LyapunovReduction::adaptive, &LyapunovReduction::samples, &LyapunovReduction::period, &LyapunovReduction::damping_sum, &LyapunovReduction::cma, &LyapunovReduction::hill_integral, &LyapunovReduction::lyapunov_number, &LyapunovReduction::min_hill, &LyapunovReduction::hypothesis_holds, &LyapunovReduction::admissible, &LyapunovReduction::lyapunov_stable, &LyapunovReduction::cma_low, &LyapunovReduction::cma_high, &LyapunovReduction::discriminant, &LyapunovReduction::w1, &LyapunovReduction::w2>();
  pickle_fields<Distribution, &Distribution::name, &Distribution::kind, &Distribution::low, &Distribution::high, &Distribution::mean, &Distribution::std_dev, &Distribution::median, &Distribution::log_std>();
  pickle_fields<UqOptions, &UqOptions::method, &UqOptions::samples, &UqOptions::scramblings, &UqOptions::seed, &UqOptions::indices, &UqOptions::confidence, &UqOptions::nearest>();
  // Config through its fields, not its TOML: `given` records which keys the source gave.
  pickle_fields<Config, &Config::model, &Config::aero_model, &Config::aero_vehicle, &Config::aero_ray_cast_shadows, &Config::aero_back_face_flux, &Config::aero_orbit_samples, &Config::aero_moment_curve, &Config::given, &Config::mission_drag_coefficient, &Config::mission_mass_kg, &Config::mission_reentry_altitude_km, &Config::mission_max_years, &Config::mission_f107, &Config::mission_f107_days, &Config::mission_f107_values, &Config::mission_f107_origin, &Config::mission_f107_file, &Config::mission_rtol, &Config::profile, &Config::interpolation, &Config::co_rotating, &Config::source, &Config::fit_samples, &Config::fit_sampling, &Config::forcing, &Config::rate_coupling, &Config::alpha0_deg, &Config::alpha_rate0_deg_s, &Config::orbits, &Config::full_cone_deg, &Config::points_per_orbit, &Config::method, &Config::rtol, &Config::atol, &Config::axes, &Config::path, &Config::fast, &Config::cvode_rtol, &Config::cvode_atol, &Config::boundary_tolerance, &Config::max_memory_mb, &Config::threads, &Config::csv, &Config::npz, &Config::uq_inputs, &Config::uq_method, &Config::uq_samples, &Config::uq_scramblings, &Config::uq_seed, &Config::uq_indices, &Config::uq_confidence, &Config::uq_nearest, &Config::uq_npz, &Config::uq_summary>();
  pickle_fields<ModelSpec, &ModelSpec::apogee_km, &ModelSpec::perigee_km, &ModelSpec::inclination_deg, &ModelSpec::argument_of_perigee_deg, &ModelSpec::vehicle, &ModelSpec::coefficients, &ModelSpec::options, &ModelSpec::profile, &ModelSpec::source, &ModelSpec::fit, &ModelSpec::co_rotating, &ModelSpec::geometry>();

  // Private state, through the public constructors (each rebuilds what it derives, bit for bit).
  pickle_with<DensityProfile>(
      [](const DensityProfile& p) {
        return py::make_tuple(p.altitudes(), p.densities(), p.temperatures(), p.molar_masses(),
                              Codec<Interpolation>::encode(p.interpolation()), p.source(), p.provenance());
      },
      [](const py::tuple& s) {
        return DensityProfile(s[0].cast<std::vector<double>>(), s[1].cast<std::vector<double>>(),
                              s[2].cast<std::vector<double>>(), s[3].cast<std::vector<double>>(),
                              Codec<Interpolation>::decode(s[4]), s[5].cast<std::string>())
            .with_provenance(s[6].cast<std::vector<std::string>>());
      });
  pickle_with<BasisSeries>(
      [](const BasisSeries& b) {
        return py::make_tuple(Codec<BasisFamily>::encode(b.family()), Codec<ArgumentScaling>::encode(b.scaling()),
                              Codec<FitTarget>::encode(b.target()), b.harmonics(), b.m(), b.period(), b.coefficients());
      },
      [](const py::tuple& s) {
        return BasisSeries(Codec<BasisFamily>::decode(s[0]), Codec<ArgumentScaling>::decode(s[1]),
                           Codec<FitTarget>::decode(s[2]), s[3].cast<int>(), s[4].cast<double>(), s[5].cast<double>(),
                           s[6].cast<Eigen::VectorXd>());
      });
  pickle_with<MomentCurve>([](const MomentCurve& c) { return py::make_tuple(c.alpha(), c.moment()); },
                           [](const py::tuple& s) {
                             return MomentCurve(s[0].cast<Eigen::ArrayXd>(), s[1].cast<Eigen::ArrayXd>());
                           });
  pickle_with<aero::TriangleMesh>(
      [](const aero::TriangleMesh& m) { return py::make_tuple(m.vertices(), m.triangles(), m.source()); },
      [](const py::tuple& s) {
        return aero::TriangleMesh(s[0].cast<std::vector<Eigen::Vector3d>>(), s[1].cast<std::vector<std::array<int, 3>>>(),
                                  s[2].cast<std::string>());
      });
  pickle_with<aero::PanelAero>([](const aero::PanelAero& p) { return py::make_tuple(p.mesh(), p.options()); },
                               [](const py::tuple& s) {
                                 return aero::PanelAero(s[0].cast<aero::TriangleMesh>(), s[1].cast<aero::AeroOptions>());
                               });
  pickle_with<ExactSource>(
      [](const ExactSource& e) { return py::make_tuple(e.orbit(), e.profile(), e.co_rotating()); },
      [](const py::tuple& s) {
        return ExactSource(s[0].cast<Orbit>(), s[1].cast<DensityProfile>(), s[2].cast<bool>());
      });
  pickle_with<PitchModel>(
      [](const PitchModel& p) {
        return py::make_tuple(std::const_pointer_cast<CoefficientSource>(p.source_ptr()), p.vehicle(), p.coefficients(), Codec<ModelOptions>::encode(p.options()));
      },
      [](const py::tuple& s) {
        return PitchModel(s[0].cast<std::shared_ptr<CoefficientSource>>(), s[1].cast<Vehicle>(),
                          s[2].cast<AeroCoefficients>(), Codec<ModelOptions>::decode(s[3]));
      });
  pickle_with<ModelSystem>([](const ModelSystem& s) { return py::make_tuple(s.model()); },
                           [](const py::tuple& s) { return ModelSystem(s[0].cast<PitchModel>()); });
  pickle_with<MathieuSystem>([](const MathieuSystem& s) { return py::make_tuple(s.a(), s.q()); },
                             [](const py::tuple& s) { return MathieuSystem(s[0].cast<double>(), s[1].cast<double>()); });
  // A registry entry (it holds the engine's accessors): its name, looked up again.
  pickle_with<Parameter>([](const Parameter& p) { return py::make_tuple(p.name); },
                         [](const py::tuple& s) {
                           const std::string name = s[0].cast<std::string>();
                           for (const char* family : {"dipte", "mathieu"}) {
                             for (const auto& n : uncertain_parameter_names(family)) {
                               if (n == name) return uncertain_parameter(name, family);
                             }
                           }
                           return model_parameter(name);  // the InputError naming it
                         });
}

}  // namespace dipte::bindings
