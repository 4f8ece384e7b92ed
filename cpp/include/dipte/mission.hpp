#pragma once
/// Over the mission (docs/mission.md): the orbit decays by drag from deployment until it
/// re-enters, and the Floquet verdict is evaluated at every orbit. The decay integrates
/// Gauss's equations averaged over each frozen orbit (quadrature at the model's uniform
/// sample times t_j = j T / N) plus J2's secular rates of omega_p and the node, in the orbit
/// count n with an embedded Runge-Kutta pair (Dormand-Prince 5(4)) under error control; the
/// verdict at the start of every orbit k is the fast path's (floquet_fast, the charts'
/// Magnus kernel) at that orbit's own elements, and the product of every orbit's damped
/// monodromy is the linear amplification from deployment. SI units inside (m, s, kg, rad);
/// days and kilometres only in names that say so.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dipte/atmosphere.hpp"
#include "dipte/floquet.hpp"
#include "dipte/interrupt.hpp"
#include "dipte/model_spec.hpp"
#include "dipte/nonlinear_pitch.hpp"
#include "dipte/orbit.hpp"

namespace dipte {

struct Config;  // dipte/config.hpp

inline constexpr double kEarthJ2 = 1.08262668e-3;     ///< J2 [-] (Vallado, ch. 9)
inline constexpr double kSecondsPerDay = 86400;       ///< [s]
inline constexpr double kDaysPerYear = 365.25;        ///< Julian year [d]

/// The osculating-mean elements the decay integrates (Keplerian, frozen over one orbit).
struct MissionElements {
  double semi_major_axis = 0;      ///< a [m]
  double eccentricity = 0;         ///< e [-]
  double inclination = 0;          ///< i [rad]
  double argument_of_perigee = 0;  ///< omega_p [rad]
  double raan = 0;                 ///< Omega, right ascension of the ascending node [rad]
  double time = 0;                 ///< t [s] since deployment (days count Keplerian periods)
};

/// Changes per orbit (d/dn, n the orbit count) of each element: [m], [-], [rad], [rad], [rad], [s].
struct ElementRates {
  double semi_major_axis = 0, eccentricity = 0, inclination = 0, argument_of_perigee = 0, raan = 0, time = 0;
};

/// The velocity of the vehicle relative to the air [m/s] at inertial position r [m] and
/// velocity v [m/s] (Earth-centred, z the Earth's axis): v_rel = v - omega_E z x r in the
/// co-rotating atmosphere (atmosphere.co_rotating), v in an atmosphere at rest. The one place
/// the drag's air speed is defined.
Eigen::Vector3d drag_relative_velocity(const Eigen::Vector3d& r, const Eigen::Vector3d& v, bool co_rotating);

/// Gauss's equations for the drag a_D = -(1/2) rho |v_rel| v_rel B (B = C_D S_ref / m
/// [m^2/kg]), integrated over one frozen orbit by the trapezoid rule at the N uniform times
/// t_j = j T / N from apogee (the model's sample times; spectrally accurate for the periodic
/// integrand): the change per orbit of a, e, i, omega_p and Omega. rho = density_scale x the
/// profile's density at r - R_E (InputError outside the profile). N >= 4.
ElementRates drag_rates_per_orbit(const MissionElements& elements, const DensityProfile& profile,
                                  double density_scale, double ballistic_coefficient, int nodes, bool co_rotating);

/// J2's secular rates per orbit (d/dn = T d/dt): d omega_p/dt = 3 n J2 R_E^2 (4 - 5 sin^2 i) /
/// (4 p^2), d Omega/dt = -3 n J2 R_E^2 cos i / (2 p^2); a, e and i unchanged; time: T.
ElementRates j2_rates_per_orbit(const MissionElements& elements);

/// What a mission run takes beside the model.
struct MissionOptions {
  double drag_coefficient = 2.2;               ///< C_D [-], > 0
  double mass = 4;                             ///< m [kg], > 0
  double reentry_altitude = 120e3;             ///< the mission ends when perigee falls below this [m]
  double max_years = 25;                       ///< longest mission [Julian years], > 0
  /// Solar activity: 0 keeps the model's own profile throughout; a value in [70, 250] sfu
  /// takes solar_profile(f107) (solar.hpp) throughout.
  double f107 = 0;
  /// Or a table of F10.7 [sfu] against day [d since deployment] (strictly increasing days,
  /// the first <= 0): F10.7 linear between rows, the profile solar_profile(F10.7(day)) at
  /// every epoch; the mission ends at the table's last day. Non-empty replaces f107.
  std::vector<double> f107_days, f107_values;
  std::string f107_origin = "mission.f107_table";  ///< where the table came from (messages)
  double rtol = 1e-10;                         ///< the decay's relative tolerance per step, > 0
  int quadrature_nodes = 0;                    ///< N of drag_rates_per_orbit; 0: the model's fit_samples
  double max_change_per_orbit = 0.01;          ///< averaging holds while |da/dn| / a <= this [-]
  FastOptions fast{};                          ///< the verdict's fast path
  double boundary_tolerance = default_boundary_tolerance;            ///< | |phi| - 1 | below this: class boundary
  int threads = 0;                             ///< OpenMP threads over orbits (0: all)
  /// The nonlinear pitch at chosen epochs (docs/mission.md): days since deployment [d], each
  /// >= 0 and within the mission (InputError naming the day and the mission's length once the
  /// decay has fixed it, before any verdict). At each, simulate_nonlinear on the frozen orbit
  /// flown then (the last orbit starting at or before the epoch, at its own elements and the
  /// profile of its epoch, with the kepler forcing as Python's nonlinear_run), for pitch_orbits
  /// orbits from apogee.
  std::vector<double> pitch_epochs_days;
  double pitch_orbits = 5;                        ///< orbits of each nonlinear run [-], > 0
  double pitch_alpha0 = 2 * pi / 180;             ///< alpha(0) [rad] at apogee (the [pitch] default, 2 deg)
  double pitch_alpha_rate0 = 0;                   ///< alpha'(0) [rad/s]
  int pitch_points_per_orbit = default_points_per_orbit;  ///< samples per orbit of each run, >= 4
  IntegratorOptions pitch_integrator{};           ///< CVODE's options of each run
  std::optional<MomentCurve> pitch_curve;         ///< C_m(alpha) of the runs; none: C_ma alpha
  /// Where each option came from, for messages ("mission.mass_kg"): set by mission_options.
  std::string where = "mission";
};

/// Throws InputError naming the option and its value unless every option is valid.
void validate(const MissionOptions& options);

/// The mission's timeline and its summary. Orbit k (k = 0 .. orbits() - 1) starts at n = k
/// with the elements below; its verdict is that frozen orbit's.
struct MissionResult {
  // Per orbit, at its start.
  std::vector<double> day;                  ///< [d] since deployment
  std::vector<double> semi_major_axis;      ///< a [m]
  std::vector<double> eccentricity;         ///< e [-]
  std::vector<double> perigee_km, apogee_km;  ///< altitudes above the spherical Earth [km]
  std::vector<double> inclination;          ///< i [rad]
  std::vector<double> argument_of_perigee;  ///< omega_p [rad], in [0, 2 pi)
  std::vector<double> raan;                 ///< Omega [rad], in [0, 2 pi)
  std::vector<double> period;               ///< T [s]
  std::vector<double> f107;                 ///< F10.7 [sfu] of the orbit's profile (empty: the model's profile)
  std::vector<double> phi;                  ///< tr(Phi_H) / 2
  std::vector<double> rotation_number;      ///< rho [half-turns per orbit]
  std::vector<double> damped_spectral_radius;  ///< max |lambda_D| per orbit
  std::vector<std::int8_t> hill_class;      ///< StabilityClass (0 stable, 1 unstable, 2 period doubling, 3 boundary)
  std::vector<std::array<double, 4>> damped_monodromy;  ///< Phi_D of the orbit, row major
  /// log10 of the linear amplification after the orbit: the spectral norm of
  /// Phi_D(k) ... Phi_D(0), the state (alpha, alpha') at apogee carried from deployment.
  std::vector<double> log10_amplification;
  /// The product Phi_D(N-1) ... Phi_D(0) = 10^amplification_log10_scale x amplification_matrix
  /// (the matrix scaled to Frobenius norm 1, so that no product over- or underflows).
  Eigen::Matrix2d amplification_matrix = Eigen::Matrix2d::Identity();
  double amplification_log10_scale = 0;

  // The nonlinear pitch at the chosen epochs (MissionOptions::pitch_epochs_days), in their order.
  std::vector<double> pitch_epoch_days;          ///< [d] since deployment, as asked
  std::vector<std::size_t> pitch_epoch_orbit;    ///< the orbit whose frozen elements each run took [-]
  std::vector<double> pitch_max_abs_alpha_deg;   ///< max |alpha| over the run [deg]
  std::vector<std::string> pitch_motion;         ///< the run's motion: librates, tumbles or other_attitude

  // The mission.
  double lifetime_days = 0;   ///< from deployment to the end [d]
  double orbits_flown = 0;    ///< n at the end (fractional) [-]
  /// Why it ended: "reentry" (perigee below the re-entry altitude), "averaging" (a changes by
  /// more than max_change_per_orbit in one orbit: the orbit-averaged equations stop holding,
  /// re-entry is imminent), "max_years" (not re-entered) or "f107_table" (the table's last day).
  std::string end_reason;
  bool reentered = false;     ///< end_reason is "reentry" or "averaging"
  double end_perigee_km = 0, end_apogee_km = 0;  ///< at the end [km]
  std::vector<std::size_t> class_changes;  ///< orbits whose class differs from the previous orbit's
  double stable_fraction = 0;  ///< of the mission's time in orbits of class stable [-]
  /// The first orbit from which every orbit is stable; -1 when the last orbit is not.
  long first_stably_stable_orbit = -1;
  double drag_coefficient = 0, mass = 0;   ///< C_D [-] and m [kg] used
  double ballistic_coefficient = 0;        ///< B = C_D S_ref / m [m^2/kg]
  // The decay integration and the run.
  long steps = 0, rejected_steps = 0, rate_evaluations = 0;
  double seconds = 0, decay_seconds = 0;   ///< wall time: all, and the decay alone [s]
  int threads = 0;
  std::size_t orbits() const { return day.size(); }
};

/// The mission of `model` (its orbit at deployment, vehicle, coefficients and profile) with
/// these options. Progress in orbits evaluated; check_interrupt between blocks of orbits.
/// InputError when the profile does not reach down to the re-entry altitude, the perigee is
/// already below it, or an option is invalid.
MissionResult run_mission(const ModelSpec& model, const MissionOptions& options = {}, const Progress& progress = {});

/// Appends one row of an F10.7 table: InputError naming `where` unless day [d] follows the last
/// day strictly and F10.7 [sfu] lies in [70, 250].
void append_f107_row(std::vector<double>& days, std::vector<double>& values, double day, double f107,
                     const std::string& where);

/// A table of F10.7 against day from a text file: two columns (whitespace or commas) per line,
/// day [d since deployment] and F10.7 [sfu]; '#' starts a comment line. InputError naming the
/// line and the value for a malformed line, days not strictly increasing or F10.7 outside [70, 250].
void read_f107_file(const std::string& path, std::vector<double>& days, std::vector<double>& values);

/// The mission options of a configuration's [mission] and [orbit] keys. With aero.model =
/// "geometry", C_D (at the perigee trim) and m (the mass model's) come from the geometry.
MissionOptions mission_options(const Config& config, const ModelSpec& model);

}  // namespace dipte
