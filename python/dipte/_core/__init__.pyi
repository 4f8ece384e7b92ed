"""
dipte's C++ engine (private: use the dipte package)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import aero
__all__: list[str] = ['AeroCoefficients', 'AffineSystem', 'AttitudeHistory', 'AttitudeInitial', 'AxisConfig', 'BasisFit', 'BasisOptions', 'BasisSeries', 'Bifurcation', 'Cancelled', 'CoefficientSource', 'Config', 'Continuation', 'ContinuationPoint', 'ConvergenceError', 'DensityProfile', 'DipteChartSpec', 'Distribution', 'ElementRates', 'EnsembleOptions', 'Environment', 'Error', 'ExactSource', 'FastOptions', 'FitSource', 'FittedQuantity', 'FiveNumberSummary', 'FloquetResult', 'GridBound', 'HillSpectrum', 'InputError', 'IntegratorOptions', 'IntegratorStats', 'Jacobi', 'LyapunovCoefficients', 'LyapunovReduction', 'MathieuChartSpec', 'MathieuSystem', 'MissionElements', 'MissionOptions', 'MissionResult', 'ModelSpec', 'ModelSystem', 'MomentCurve', 'NonlinearAssessment', 'NonlinearEnsemble', 'NonlinearLyapunov', 'NonlinearPitchHistory', 'Orbit', 'OrbitSamples', 'OrbitState', 'OrbitStates', 'Parameter', 'PeriodicMotion', 'PeriodicSpline', 'PeriodicSystem', 'PitchCoefficientArrays', 'PitchHistory', 'PitchModel', 'PitchSummary', 'Predictability', 'PredictabilityOptions', 'ResidualStats', 'RollYawChart', 'RollYawMargin', 'RollYawResult', 'RollYawSpectrum', 'SeriesSystem', 'SolverError', 'StabilityMargin', 'StableBand', 'StableBands', 'SweepAxis', 'SweepOptions', 'TabulatedSystem', 'UntrustedEstimateWarning', 'UqOptions', 'Vehicle', 'aero', 'assess_nonlinear', 'attitude_torque', 'chart_bytes', 'chart_spec', 'check_choice', 'check_config', 'check_distributions', 'check_interrupt', 'check_support', 'choices', 'config_choices', 'config_keys', 'config_profile', 'config_vehicle', 'continue_periodic_motion', 'default_config_toml', 'default_margin_span', 'drag_rates_per_orbit', 'earth_j2', 'earth_mu', 'earth_radius', 'earth_rotation_rate', 'ellipj', 'ellipk', 'evaluate_points_dipte', 'evaluate_points_mathieu', 'fast_path_isa', 'fit_basis', 'five_number_summary', 'flight_path_angle', 'floquet_cvode', 'floquet_fast', 'forcing_acceleration', 'geometry_keys', 'held_out_times', 'hill_class_legend', 'hill_spectrum', 'integrator_options', 'j2_rates_per_orbit', 'linear_axis', 'load_config', 'log_axis', 'lyapunov_reduction', 'make_pitch_model', 'make_source', 'mathieu_fast_options', 'max_gas_temperature', 'max_molar_mass', 'min_gas_temperature', 'min_molar_mass', 'mission_options', 'model_from_config', 'nearest_name', 'nonlinear_ensemble', 'nonlinear_lyapunov', 'nonlinear_predictability', 'orbit_time_grid', 'parameter', 'parameters', 'parameters_markdown', 'parse_config', 'periodic_motion', 'plate_moment_curve', 'read_f107_file', 'require_gas_temperature', 'require_molar_mass', 'residual_stats', 'roll_yaw_chart', 'roll_yaw_class_legend', 'roll_yaw_floquet', 'roll_yaw_margin', 'roll_yaw_margin_span', 'roll_yaw_matrix_at', 'roll_yaw_points', 'roll_yaw_spectrum', 'run_mission', 'sample_exact', 'sample_orbit', 'sampled_range', 'simulate_attitude', 'simulate_linear', 'simulate_nonlinear', 'simulate_pitch', 'solar_profile', 'solve_kepler', 'spec_orbit', 'stability_margin', 'stability_margin_about_motion', 'stable_bands', 'summarize_pitch', 'sweep_dipte', 'sweep_mathieu', 'sweep_options', 'sweep_system', 'uncertain_parameter', 'uncertain_parameter_names', 'velocity_direction', 'with_parameter']
class Error(RuntimeError):
    """
    Base of every dipte error.
    """
class InputError(Error, ValueError):
    """
    Bad input: the message names the value, where it came from and what was expected (also a ValueError).
    """
class SolverError(Error):
    """
    The integrator (CVODE) failed, e.g. its step budget ran out.
    """
class ConvergenceError(Error):
    """
    An iteration (root finding, a search) did not converge.
    """
class Cancelled(Error):
    """
    A computation stopped by its progress callback; Ctrl-C raises KeyboardInterrupt instead.
    """
class UntrustedEstimateWarning(UserWarning):
    """
    An error estimate made on coefficients not known to be smooth between their breakpoints (a system without smooth = True): it may be far below the actual error; check with the CVODE path.
    """
class OrbitState:
    """
    Orbit state at one time (SI units).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def altitude(self) -> float:
        """
        r - earth_radius [m]
        """
    @property
    def eccentric_anomaly(self) -> float:
        """
        E [rad]
        """
    @property
    def mean_anomaly(self) -> float:
        """
        M [rad]
        """
    @property
    def radius(self) -> float:
        """
        r [m]
        """
    @property
    def radius_rate(self) -> float:
        """
        dr/dt [m/s]
        """
    @property
    def speed(self) -> float:
        """
        v [m/s]
        """
    @property
    def speed_rate(self) -> float:
        """
        dv/dt [m/s^2]
        """
    @property
    def true_anomaly(self) -> float:
        """
        nu [rad], continuous in t
        """
    @property
    def true_anomaly_accel(self) -> float:
        """
        d2nu/dt2 [rad/s^2]
        """
    @property
    def true_anomaly_rate(self) -> float:
        """
        dnu/dt [rad/s]
        """
class OrbitStates:
    """
    Orbit states at many times: one array each (SI).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def altitude(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        r - earth_radius [m]
        """
    @property
    def eccentric_anomaly(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        E [rad]
        """
    @property
    def mean_anomaly(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        M [rad]
        """
    @property
    def radius(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        r [m]
        """
    @property
    def radius_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        dr/dt [m/s]
        """
    @property
    def speed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        v [m/s]
        """
    @property
    def speed_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        dv/dt [m/s^2]
        """
    @property
    def true_anomaly(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        nu [rad], continuous in t
        """
    @property
    def true_anomaly_accel(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        d2nu/dt2 [rad/s^2]
        """
    @property
    def true_anomaly_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        dnu/dt [rad/s]
        """
class Orbit:
    """
    Two-body Kepler orbit; t = 0 at apogee; SI units.
    """
    @staticmethod
    def from_altitudes_km(apogee_km: typing.SupportsFloat | typing.SupportsIndex, perigee_km: typing.SupportsFloat | typing.SupportsIndex) -> Orbit:
        """
        Orbit from apogee and perigee altitudes above the equatorial radius [km].
        """
    @staticmethod
    def from_elements(semi_major_axis: typing.SupportsFloat | typing.SupportsIndex, eccentricity: typing.SupportsFloat | typing.SupportsIndex) -> Orbit:
        """
        Orbit from semi-major axis [m] and eccentricity.
        """
    def __repr__(self) -> str:
        ...
    def state(self, t: typing.SupportsFloat | typing.SupportsIndex) -> OrbitState:
        """
        State at time t [s] after apogee.
        """
    def states(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> OrbitStates:
        """
        States at times t [s] (1-D float64 array, read without copying).
        """
    def with_orientation(self, inclination_deg: typing.SupportsFloat | typing.SupportsIndex, argument_of_perigee_deg: typing.SupportsFloat | typing.SupportsIndex) -> Orbit:
        """
        The same orbit with inclination [deg] in [0, 180] and argument of perigee [deg] in [0, 360).
        """
    @property
    def apogee_altitude(self) -> float:
        """
        [m]
        """
    @property
    def apogee_radius(self) -> float:
        """
        [m]
        """
    @property
    def argument_of_perigee(self) -> float:
        """
        omega_p [rad] (default 0)
        """
    @property
    def argument_of_perigee_deg(self) -> float:
        """
        omega_p [deg]
        """
    @property
    def eccentricity(self) -> float:
        """
        e [-]
        """
    @property
    def inclination(self) -> float:
        """
        i [rad] (default 51.6 deg)
        """
    @property
    def inclination_deg(self) -> float:
        """
        i [deg]
        """
    @property
    def mean_motion(self) -> float:
        """
        n [rad/s]
        """
    @property
    def perigee_altitude(self) -> float:
        """
        [m]
        """
    @property
    def perigee_radius(self) -> float:
        """
        [m]
        """
    @property
    def period(self) -> float:
        """
        T [s]
        """
    @property
    def semi_latus_rectum(self) -> float:
        """
        p [m]
        """
    @property
    def semi_major_axis(self) -> float:
        """
        a [m]
        """
class DensityProfile:
    """
    Tabulated density rho(h); log(rho) interpolated in altitude.
    """
    @staticmethod
    def embedded(name: str = 'mean', interpolation: typing.Literal['pchip', 'linear'] = 'pchip') -> DensityProfile:
        """
        Embedded NRLMSISE-00 profile: 'mean' (F10.7 150), 'low' (70), 'high' (250).
        """
    @staticmethod
    def embedded_names() -> list[str]:
        """
        Names of the embedded NRLMSISE-00 tables (mean, low, high solar activity).
        """
    @staticmethod
    def from_file(path: str, interpolation: typing.Literal['pchip', 'linear'] = 'pchip') -> DensityProfile:
        """
        From a text file of two columns, altitude [km] and density [kg/m^3], or four: and temperature [K], mean molar mass [kg/mol].
        """
    @staticmethod
    def from_text(text: str, source: str, interpolation: typing.Literal['pchip', 'linear'] = 'pchip') -> DensityProfile:
        """
        A profile from text: rows of altitude [km] and density [kg/m^3] (and optionally temperature [K] and molar mass [kg/mol]), '#' comments; `source` names it in messages.
        """
    def __getstate__(self) -> tuple[list[float], list[float], list[float], list[float], typing.Any, str, list[str]]:
        ...
    def __init__(self, altitude: numpy.typing.ArrayLike, density: numpy.typing.ArrayLike, interpolation: typing.Literal['pchip', 'linear'] = 'pchip', source: str = 'arrays', temperature: numpy.typing.ArrayLike | None = None, molar_mass: numpy.typing.ArrayLike | None = None) -> None:
        """
        From arrays: altitude [m] strictly increasing, density [kg/m^3] > 0; optionally temperature [K] > 0 and molar_mass [kg/mol] in (0, 1) at each altitude (None: the profile has no such column).
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def density(self, altitude: numpy.typing.ArrayLike) -> typing.Any:
        """
        rho [kg/m^3] at altitude [m] (scalar or array); InputError outside the table.
        """
    def density_derivative(self, altitude: numpy.typing.ArrayLike) -> typing.Any:
        """
        d rho/dh [kg/m^4] at altitude [m] (scalar or array).
        """
    def molar_mass(self, altitude: numpy.typing.ArrayLike) -> typing.Any:
        """
        Mean molar mass M [kg/mol] at altitude [m] (scalar or array); InputError outside the table or when the profile has no molar mass column.
        """
    def require_covers(self, low: typing.SupportsFloat | typing.SupportsIndex, high: typing.SupportsFloat | typing.SupportsIndex, what: str) -> None:
        """
        InputError unless the table covers altitudes low to high [m] (`what` names the user of the range).
        """
    def temperature(self, altitude: numpy.typing.ArrayLike) -> typing.Any:
        """
        Kinetic temperature T [K] at altitude [m] (scalar or array); InputError outside the table or when the profile has no temperature column.
        """
    @property
    def altitudes(self) -> list[float]:
        """
        table altitudes [m]
        """
    @property
    def densities(self) -> list[float]:
        """
        table densities [kg/m^3]
        """
    @property
    def has_molar_mass(self) -> bool:
        """
        Whether the profile tabulates the mean molar mass [kg/mol] (bool)
        """
    @property
    def has_temperature(self) -> bool:
        """
        Whether the profile tabulates the temperature [K] (bool)
        """
    @property
    def interpolation(self) -> str:
        """
        'pchip' or 'linear' (in log rho against altitude)
        """
    @property
    def max_altitude(self) -> float:
        """
        [m]
        """
    @property
    def min_altitude(self) -> float:
        """
        [m]
        """
    @property
    def molar_masses(self) -> list[float]:
        """
        table mean molar masses [kg/mol]; empty without the column
        """
    @property
    def provenance(self) -> list[str]:
        """
        the file's '#' comment lines: model, inputs, version
        """
    @property
    def source(self) -> str:
        """
        Where the table came from: embedded:<name>, a file path or 'arrays'.
        """
    @property
    def temperatures(self) -> list[float]:
        """
        table temperatures [K]; empty without the column
        """
class Jacobi:
    """
    sn, cn, dn at one argument
    """
    def __getstate__(self) -> tuple:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def cn(self) -> float:
        """
        cn(u | m) [-]
        """
    @property
    def dn(self) -> float:
        """
        dn(u | m) [-]
        """
    @property
    def sn(self) -> float:
        """
        sn(u | m) [-]
        """
class ResidualStats:
    """
    Residuals of an approximation (data space).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def max_abs(self) -> float:
        """
        max |y - f| [unit of y]
        """
    @property
    def max_rel(self) -> float:
        """
        max |y - f| / |y| [-]
        """
    @property
    def rms(self) -> float:
        """
        root mean square of y - f [unit of y]
        """
    @property
    def sum_squares(self) -> float:
        """
        S_r = sum (y - f)^2 [(unit of y)^2]
        """
class BasisSeries:
    """
    A fitted elliptic or Fourier series.
    """
    def __call__(self, t: numpy.typing.ArrayLike) -> typing.Any:
        """
        f at t [s] (a number or an array)
        """
    def __getstate__(self) -> tuple[typing.Any, typing.Any, typing.Any, int, float, float, typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        ...
    def __init__(self, family: typing.Literal['sn', 'cn', 'dn', 'sncn', 'fourier'], scaling: typing.Literal['periodic', 'paper'], target: typing.Literal['linear', 'log'], harmonics: typing.SupportsInt | typing.SupportsIndex, m: typing.SupportsFloat | typing.SupportsIndex, period: typing.SupportsFloat | typing.SupportsIndex, coefficients: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def basis_matrix(self, t: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        The design matrix Z at times t [s] (column 0 is the constant).
        """
    def derivatives(self, t: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        df/dt at times t [s]
        """
    def second_derivatives(self, t: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        d2f/dt2 at times t [s]
        """
    def values(self, t: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        f at times t [s]
        """
    @property
    def coefficients(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Weights of the basis functions [unit of the fitted quantity; for target log, of its logarithm: -]
        """
    @property
    def columns(self) -> int:
        """
        Number of basis functions [-]
        """
    @property
    def family(self) -> str:
        """
        'sn', 'cn', 'dn', 'sncn' or 'fourier'
        """
    @property
    def harmonics(self) -> int:
        """
        Harmonics H [-]
        """
    @property
    def m(self) -> float:
        """
        elliptic parameter m = k^2 [-]
        """
    @property
    def period(self) -> float:
        """
        T [s]
        """
    @property
    def quarter_period(self) -> float:
        """
        K(m), the complete elliptic integral [-]
        """
    @property
    def scaling(self) -> str:
        """
        Argument scaling: 'periodic' or 'paper'
        """
    @property
    def target(self) -> str:
        """
        What was fitted or interpolated: linear (the values) or log (their logarithm)
        """
class BasisFit:
    """
    A basis fit and its diagnostics.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def condition_number(self) -> float:
        """
        cond_2(Z) of the design matrix [-]
        """
    @property
    def fits_evaluated(self) -> int:
        """
        Least-squares fits made by the search over m [-]
        """
    @property
    def periodicity_defect(self) -> float:
        """
        |f(T) - f(0)| [unit of the fitted quantity]
        """
    @property
    def periodicity_defect_rate(self) -> float:
        """
        |f'(T) - f'(0)| [unit of the fitted quantity / s]
        """
    @property
    def rank(self) -> int:
        """
        Numerical rank of the design matrix Z [-]
        """
    @property
    def samples(self) -> ResidualStats:
        """
        residuals at the fitting samples
        """
    @property
    def series(self) -> BasisSeries:
        """
        The fitted series (evaluate it at times [s])
        """
    @property
    def target_sum_squares(self) -> float:
        """
        Sum of squared residuals in the fitted target's space [(unit of the target)^2; log target: -]
        """
class PeriodicSpline:
    """
    Periodic cubic spline (baseline).
    """
    def __call__(self, t: numpy.typing.ArrayLike) -> typing.Any:
        """
        f at t [s] (a number or an array)
        """
    def __init__(self, t: numpy.typing.ArrayLike, y: numpy.typing.ArrayLike, period: typing.SupportsFloat | typing.SupportsIndex, target: typing.Literal['linear', 'log'] = 'log') -> None:
        ...
    def __repr__(self) -> str:
        ...
    def derivatives(self, t: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        df/dt at times t [s]
        """
    def second_derivatives(self, t: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        d2f/dt2 at times t [s]
        """
    def values(self, t: numpy.typing.ArrayLike) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        f at times t [s]
        """
    @property
    def period(self) -> float:
        """
        T [s]
        """
    @property
    def target(self) -> str:
        """
        What was fitted or interpolated: linear (the values) or log (their logarithm)
        """
class OrbitSamples:
    """
    Samples over one orbit (SI).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def density(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        [kg/m^3]
        """
    @property
    def equation_of_centre(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        nu - M [rad]
        """
    @property
    def speed(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Speed through the air [m/s] (|v_rel|, or v in still air)
        """
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        [s]
        """
class BasisOptions:
    """
    Options of one basis fit (docs/model.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, family: typing.Literal['sn', 'cn', 'dn', 'sncn', 'fourier'] = 'sncn', scaling: typing.Literal['periodic', 'paper'] = 'periodic', target: typing.Literal['linear', 'log'] = 'log', harmonics: typing.SupportsInt | typing.SupportsIndex = 20, m: typing.SupportsFloat | typing.SupportsIndex = 0.19404, search_m: bool = True, m_max: typing.SupportsFloat | typing.SupportsIndex = 0.99) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def family(self) -> str:
        """
        'sn', 'cn', 'dn', 'sncn' or 'fourier'
        """
    @property
    def harmonics(self) -> int:
        """
        Harmonics H [-]
        """
    @property
    def m(self) -> float:
        """
        Elliptic parameter m = k^2 [-] (when not searched)
        """
    @property
    def m_max(self) -> float:
        """
        Upper end of the search over m [-]
        """
    @property
    def scaling(self) -> str:
        """
        Argument scaling: 'periodic' or 'paper'
        """
    @property
    def search_m(self) -> bool:
        """
        Search m for the least held-out error (else use m)
        """
    @property
    def target(self) -> str:
        """
        Fit the values (linear) or their logarithm (log)
        """
class Environment:
    """
    rho, v, nu and their rates at one time (SI).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def air_turn_rate(self) -> float:
        """
        omega_E cos i [rad/s] (0 in still air)
        """
    @property
    def crossflow(self) -> float:
        """
        v_rel along the orbit normal [m/s]: omega_E r sin i cos u
        """
    @property
    def density(self) -> float:
        """
        [kg/m^3]
        """
    @property
    def density_rate(self) -> float:
        """
        [kg/m^3/s]
        """
    @property
    def flow_direction(self) -> float:
        """
        phi_rel = nu - gamma_rel + pi/2 [rad]: the inertial direction of v_rel's in-plane part
        """
    @property
    def flow_direction_accel(self) -> float:
        """
        phi_rel'' [rad/s^2]
        """
    @property
    def flow_direction_rate(self) -> float:
        """
        phi_rel' [rad/s]
        """
    @property
    def flow_radial(self) -> float:
        """
        v_rel along r [m/s] (= r')
        """
    @property
    def flow_transverse(self) -> float:
        """
        v_rel along h x r [m/s] (r nu' - omega_E cos i r)
        """
    @property
    def sideslip(self) -> float:
        """
        atan2(crossflow, in-plane |v_rel|) [rad]
        """
    @property
    def speed(self) -> float:
        """
        Speed through the air |v_rel| [m/s] (v in still air)
        """
    @property
    def speed_rate(self) -> float:
        """
        d|v_rel|/dt [m/s^2]
        """
    @property
    def true_anomaly(self) -> float:
        """
        [rad]
        """
    @property
    def true_anomaly_accel(self) -> float:
        """
        [rad/s^2]
        """
    @property
    def true_anomaly_rate(self) -> float:
        """
        [rad/s]
        """
class CoefficientSource:
    """
    Where rho(t), v(t), nu(t) come from: ExactSource or FitSource.
    """
    def __repr__(self) -> str:
        ...
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> Environment:
        """
        Environment at t [s] after apogee
        """
    @property
    def co_rotating(self) -> bool:
        """
        Whether the air turns with the Earth (else it is at rest)
        """
    @property
    def name(self) -> str:
        """
        'exact' or 'fit'
        """
    @property
    def orbit(self) -> Orbit:
        """
        The orbit the source describes
        """
class ExactSource(CoefficientSource):
    """
    Kepler's orbit plus the interpolated density profile.
    """
    def __getstate__(self) -> tuple[Orbit, DensityProfile, bool]:
        ...
    def __init__(self, orbit: Orbit, profile: DensityProfile, co_rotating: bool = True) -> None:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def profile(self) -> DensityProfile:
        """
        The interpolated density profile
        """
class FittedQuantity:
    """
    A fit and its held-out residuals.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def fit(self) -> BasisFit:
        """
        The basis fit
        """
    @property
    def held_out(self) -> ResidualStats:
        """
        Residuals at the held-out midpoints [unit of the fitted quantity]
        """
class FitSource(CoefficientSource):
    """
    Elliptic-basis series of rho(t), v(t) and nu(t) - M(t).
    """
    def __init__(self, orbit: Orbit, profile: DensityProfile, samples: typing.SupportsInt | typing.SupportsIndex = 502, sampling: typing.Literal['uniform', 'paper'] = 'uniform', density: BasisOptions = ..., speed: BasisOptions = ..., equation_of_centre: BasisOptions = ..., co_rotating: bool = True) -> None:
        ...
    @property
    def density(self) -> FittedQuantity:
        """
        Fit of rho(t) [kg/m^3]
        """
    @property
    def equation_of_centre(self) -> FittedQuantity:
        """
        Fit of nu(t) - M(t) [rad]
        """
    @property
    def held_out(self) -> OrbitSamples:
        """
        The held-out midpoint samples (times [s], density [kg/m^3], speed [m/s])
        """
    @property
    def samples(self) -> OrbitSamples:
        """
        The samples fitted (times [s], density [kg/m^3], speed [m/s])
        """
    @property
    def speed(self) -> FittedQuantity:
        """
        Fit of the speed through the air |v_rel|(t) [m/s] (v in still air)
        """
class Vehicle:
    """
    S_ref [m^2], l_ref [m], J = I_yy [kg m^2] and the inertias I_xx, I_zz [kg m^2] (body x along the flow, y the pitch axis); DiPTE defaults.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, reference_area: typing.SupportsFloat | typing.SupportsIndex = 0.01, reference_length: typing.SupportsFloat | typing.SupportsIndex = 0.1, inertia: typing.SupportsFloat | typing.SupportsIndex = 0.042, inertia_xx: typing.SupportsFloat | typing.SupportsIndex = 0.006666666666666667, inertia_zz: typing.SupportsFloat | typing.SupportsIndex = 0.042) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def inertia(self) -> float:
        """
        J = I_yy, pitch moment of inertia [kg m^2]
        """
    @property
    def inertia_xx(self) -> float:
        """
        I_xx, about the flow axis [kg m^2]
        """
    @property
    def inertia_zz(self) -> float:
        """
        I_zz [kg m^2]
        """
    @property
    def reference_area(self) -> float:
        """
        S_ref [m^2]
        """
    @property
    def reference_length(self) -> float:
        """
        l_ref [m]
        """
    @property
    def sigma(self) -> float:
        """
        (I_zz - I_xx) / J [-], the gravity-gradient ratio
        """
class AeroCoefficients:
    """
    C_mq, C_madot, C_ma [-] (pitch) and the lateral derivatives C_lbeta, C_nbeta [1/rad], C_lp, C_lr, C_np, C_nr [-] (roll-yaw, docs/model.md); DiPTE defaults.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, cmq: typing.SupportsFloat | typing.SupportsIndex = -10.0, cmadot: typing.SupportsFloat | typing.SupportsIndex = 0.0, cma: typing.SupportsFloat | typing.SupportsIndex = -1.635, clbeta: typing.SupportsFloat | typing.SupportsIndex = 0.0, cnbeta: typing.SupportsFloat | typing.SupportsIndex = 0.0, clp: typing.SupportsFloat | typing.SupportsIndex = 0.0, clr: typing.SupportsFloat | typing.SupportsIndex = 0.0, cnp: typing.SupportsFloat | typing.SupportsIndex = 0.0, cnr: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def clbeta(self) -> float:
        """
        C_lbeta, roll moment from sideslip [1/rad]
        """
    @property
    def clp(self) -> float:
        """
        C_lp, roll moment from p^ = omega_x l / (2 V) [-]
        """
    @property
    def clr(self) -> float:
        """
        C_lr, roll moment from r^ = omega_z l / (2 V) [-]
        """
    @property
    def cma(self) -> float:
        """
        C_ma [-]
        """
    @property
    def cmadot(self) -> float:
        """
        C_madot [-]
        """
    @property
    def cmq(self) -> float:
        """
        C_mq [-]
        """
    @property
    def cnbeta(self) -> float:
        """
        C_nbeta, yaw moment from sideslip [1/rad] (> 0 restores)
        """
    @property
    def cnp(self) -> float:
        """
        C_np, yaw moment from p^ [-]
        """
    @property
    def cnr(self) -> float:
        """
        C_nr, yaw moment from r^ [-]
        """
    @property
    def damping_sum(self) -> float:
        """
        w = C_mq + C_madot [-]
        """
class PitchCoefficientArrays:
    """
    Pitch-equation coefficients at many times.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha_moment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        M_a, aerodynamic stiffness [1/s^2]
        """
    @property
    def alpha_rate_moment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        M_adot [1/s]
        """
    @property
    def damping(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        d [1/s]
        """
    @property
    def damping_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        d' [1/s^2]
        """
    @property
    def forcing(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        theta'' + f_g [rad/s^2]
        """
    @property
    def gravity_forcing(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        f_g = -(3 sigma / 2)(mu / r^3) sin 2 gamma [rad/s^2]
        """
    @property
    def gravity_stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        k_g = 3 sigma (mu / r^3) cos 2 gamma [1/s^2]
        """
    @property
    def hill(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        b [1/s^2]
        """
    @property
    def pitch_rate_moment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        M_q [1/s]
        """
    @property
    def stiffness(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        k = M_a + k_g [1/s^2]
        """
class PitchModel:
    """
    d(t), k(t), b(t) and the forcing of the pitch equation.
    """
    def __getstate__(self) -> tuple[CoefficientSource, Vehicle, AeroCoefficients, tuple]:
        ...
    def __init__(self, source: CoefficientSource, vehicle: Vehicle = ..., coefficients: AeroCoefficients = ..., forcing: typing.Literal['kepler', 'paper', 'none'] = 'kepler', rate_coupling: bool = False, gravity_gradient: bool = True, density_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def at_times(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> PitchCoefficientArrays:
        """
        coefficients at times t [s]
        """
    @property
    def area_factor(self) -> float:
        """
        A = S l^2 / (4 J) [m^2/kg]
        """
    @property
    def coefficients(self) -> AeroCoefficients:
        """
        C_mq, C_madot, C_ma [-]
        """
    @property
    def density_scale(self) -> float:
        """
        rho -> density_scale rho [-]
        """
    @property
    def forcing(self) -> str:
        """
        'kepler', 'paper' or 'none'
        """
    @property
    def gravity_gradient(self) -> bool:
        """
        whether k_g and f_g are included
        """
    @property
    def period(self) -> float:
        """
        T [s]
        """
    @property
    def rate_coupling(self) -> bool:
        """
        Whether the orbit's pitch rate enters the damping moment
        """
    @property
    def source(self) -> CoefficientSource:
        """
        Where rho(t), v(t), nu(t) come from
        """
    @property
    def vehicle(self) -> Vehicle:
        """
        Inertias [kg m^2], reference area [m^2] and length [m]
        """
class IntegratorOptions:
    """
    CVODE method, tolerances, step budget.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, method: typing.Literal['adams', 'bdf'] = 'adams', rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-10, atol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_steps: typing.SupportsInt | typing.SupportsIndex = 100000) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def atol(self) -> float:
        """
        CVODE absolute tolerance [rad, rad/s: the state's units]
        """
    @property
    def max_steps(self) -> int:
        """
        Step budget per call [-]
        """
    @property
    def method(self) -> str:
        """
        'adams' or 'bdf'
        """
    @property
    def rtol(self) -> float:
        """
        CVODE relative tolerance [-]
        """
class IntegratorStats:
    """
    CVODE's counters.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def error_test_failures(self) -> int:
        """
        Steps rejected by the local error test [-]
        """
    @property
    def nonlinear_convergence_failures(self) -> int:
        """
        Nonlinear solver convergence failures [-]
        """
    @property
    def nonlinear_iterations(self) -> int:
        """
        Nonlinear solver iterations [-]
        """
    @property
    def rhs_evaluations(self) -> int:
        """
        Right-hand side evaluations [-]
        """
    @property
    def steps(self) -> int:
        """
        Internal steps taken [-]
        """
class PitchHistory:
    """
    alpha(t) [rad] and alpha'(t) [rad/s] on the time grid [s].
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Angle of attack alpha [rad] at each time
        """
    @property
    def alpha_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        alpha' [rad/s] at each time
        """
    @property
    def stats(self) -> IntegratorStats:
        """
        CVODE's counters for the run
        """
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Times [s] since apogee
        """
class PitchSummary:
    """
    Per-orbit maxima [rad] and the pointing check.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def max_abs_alpha_at_perigee(self) -> list[float]:
        """
        max |alpha| [rad] near each perigee pass
        """
    @property
    def max_abs_alpha_per_orbit(self) -> list[float]:
        """
        max |alpha| [rad] in each orbit
        """
    @property
    def pointing_limit(self) -> float:
        """
        Half the full pointing cone [rad]
        """
    @property
    def pointing_margin(self) -> float:
        """
        pointing_limit - steady_max_abs_alpha [rad] (< 0: not met)
        """
    @property
    def pointing_met(self) -> bool:
        """
        steady max |alpha| within the pointing limit
        """
    @property
    def settling_time(self) -> float:
        """
        Time [s] after which |alpha| stays within the limit (nan: never)
        """
    @property
    def steady_max_abs_alpha(self) -> float:
        """
        max |alpha| [rad] over the settling orbits at the end
        """
class ModelSpec:
    """
    Everything that defines a DiPTE model: orbit altitudes [km], profile, coefficient source, vehicle, coefficients and the torques included. Read and change parameters by registry name with get/set.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, apogee_km: typing.SupportsFloat | typing.SupportsIndex = 700.0, perigee_km: typing.SupportsFloat | typing.SupportsIndex = 200.0, profile: DensityProfile = ..., source: typing.Literal['exact', 'fit'] = 'exact', vehicle: Vehicle = ..., coefficients: AeroCoefficients = ..., forcing: typing.Literal['kepler', 'paper', 'none'] = 'kepler', rate_coupling: bool = False, gravity_gradient: bool = True, density_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, fit_samples: typing.SupportsInt | typing.SupportsIndex = 502, fit_sampling: typing.Literal['uniform', 'paper'] = 'uniform', inclination_deg: typing.SupportsFloat | typing.SupportsIndex = 51.6, argument_of_perigee_deg: typing.SupportsFloat | typing.SupportsIndex = 0.0, co_rotating: bool = True) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def get(self, name: str) -> float:
        """
        A registry parameter's value (in its unit: see parameters()).
        """
    def with_options(self, forcing: typing.Literal['kepler', 'paper', 'none'] | None = None, gravity_gradient: bool | None = None, source: typing.Literal['exact', 'fit'] | None = None, profile: DensityProfile | None = None, fit_sampling: typing.Literal['uniform', 'paper'] | None = None, co_rotating: bool | None = None) -> ModelSpec:
        """
        A copy with the forcing ('kepler', 'paper', 'none'), the gravity gradient, the source ('exact', 'fit'), the density profile, the fit's sampling ('uniform', 'paper') or the co-rotating atmosphere changed.
        """
    def with_values(self, **kwargs) -> ModelSpec:
        """
        A copy with registry parameters set as chart axes set them, in the registry's order (e.g. with_values(cma=-3, sigma=0)).
        """
    @property
    def apogee_km(self) -> float:
        """
        [km]
        """
    @property
    def argument_of_perigee_deg(self) -> float:
        """
        Argument of perigee omega_p [deg]
        """
    @property
    def co_rotating(self) -> bool:
        """
        Whether the air turns with the Earth (else at rest)
        """
    @property
    def coefficients(self) -> AeroCoefficients:
        """
        C_mq, C_madot, C_ma [-]
        """
    @property
    def density_scale(self) -> float:
        """
        [-]
        """
    @property
    def fit_samples(self) -> int:
        """
        Samples per orbit for the fit source [-]
        """
    @property
    def fit_sampling(self) -> str:
        """
        uniform (in time, Kepler) or paper (uniform in true anomaly)
        """
    @property
    def forcing(self) -> str:
        """
        'kepler', 'paper' or 'none'
        """
    @property
    def geometry(self) -> aero.GeometryCoupling:
        """
        How the vehicle and coefficients came from the geometry (aero.GeometryCoupling), or None
        """
    @property
    def gravity_gradient(self) -> bool:
        """
        Whether the gravity-gradient torque is in the model
        """
    @property
    def inclination_deg(self) -> float:
        """
        Orbit inclination i [deg]
        """
    @property
    def perigee_km(self) -> float:
        """
        [km]
        """
    @property
    def profile(self) -> DensityProfile:
        """
        The density profile [kg/m^3 against altitude in m]
        """
    @property
    def rate_coupling(self) -> bool:
        """
        Whether the orbit's pitch rate enters the damping moment
        """
    @property
    def source(self) -> str:
        """
        'exact' or 'fit'
        """
    @property
    def vehicle(self) -> Vehicle:
        """
        Inertias [kg m^2], reference area [m^2] and length [m]
        """
class Parameter:
    """
    One entry of the parameter registry.
    """
    def __getstate__(self) -> tuple[str]:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def config_key(self) -> str:
        """
        'section.key', or '' when derived
        """
    @property
    def default(self) -> float:
        """
        Default value [the parameter's unit]
        """
    @property
    def description(self) -> str:
        """
        What the parameter is
        """
    @property
    def high(self) -> float:
        """
        Upper end of the valid range [the parameter's unit] (inf: none)
        """
    @property
    def high_open(self) -> bool:
        """
        The upper end itself is not valid
        """
    @property
    def label(self) -> str:
        """
        'C_ma [-]' style plot label
        """
    @property
    def low(self) -> float:
        """
        Lower end of the valid range [the parameter's unit] (-inf: none)
        """
    @property
    def low_open(self) -> bool:
        """
        The lower end itself is not valid
        """
    @property
    def margin_span(self) -> float:
        """
        Default margin search span either side of the design value [the parameter's unit], or a fraction [-] of it when margin_span_relative (NaN: none)
        """
    @property
    def margin_span_relative(self) -> bool:
        """
        margin_span is a fraction of the value
        """
    @property
    def name(self) -> str:
        """
        Registry name (a chart axis or config key)
        """
    @property
    def range_text(self) -> str:
        """
        The valid range as text, as messages give it
        """
    @property
    def retabulates(self) -> bool:
        """
        A change rebuilds the basis (orbit or profile) rather than only the weights
        """
    @property
    def symbol(self) -> str:
        """
        Symbol as the docs write it
        """
    @property
    def unit(self) -> str:
        """
        Unit ('-': dimensionless)
        """
class PeriodicSystem:
    """
    T-periodic d(t) [1/s], d'(t) [1/s^2], k(t) [1/s^2] for Floquet analysis. Subclass it in Python with period (property), at(t) -> (d, d_rate, k) and name (property).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float, float]:
        """
        (d [1/s], d' [1/s^2], k [1/s^2]) at t
        """
    def hill(self, t: numpy.typing.ArrayLike) -> typing.Any:
        """
        b(t) = -k + d'/2 - d^2/4
        """
    @property
    def breakpoint_continuity(self) -> int:
        """
        How smooth d, d', k stay at the breakpoints [-]: -1 a jump (the default), 0 a kink, 1 a continuous first derivative; below 1 the fast path puts a grid node at each (a subclass may define it)
        """
    @property
    def breakpoints(self) -> list[float]:
        """
        Times [s] in [0, T) where d, d' or k may jump or lose smoothness
        """
    @property
    def name(self) -> str:
        """
        Name for messages and chart inputs
        """
    @property
    def period(self) -> float:
        """
        T [s, or the system's time unit]
        """
    @property
    def smooth(self) -> bool:
        """
        whether d, d', k are smooth enough for the fast path's error estimate (a subclass may define it; unknown systems say False). Smooth means: between the breakpoints
        """
class AffineSystem(PeriodicSystem):
    """
    A system whose coefficients are weighted sums of basis functions of time (the DiPTE model).
    """
    def forcing(self, t: numpy.typing.ArrayLike) -> typing.Any:
        """
        the forcing f(t) [rad/s^2]
        """
class ModelSystem(AffineSystem):
    """
    The DiPTE pitch model's homogeneous equation as a periodic system.
    """
    def __getstate__(self) -> tuple[PitchModel]:
        ...
    def __init__(self, model: PitchModel) -> None:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def model(self) -> PitchModel:
        """
        The pitch model
        """
class MathieuSystem(PeriodicSystem):
    """
    x'' + (a - 2 q cos 2t) x = 0, T = pi
    """
    def __getstate__(self) -> tuple[float, float]:
        ...
    def __init__(self, a: typing.SupportsFloat | typing.SupportsIndex, q: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def a(self) -> float:
        """
        Mathieu's a [-]
        """
    @property
    def q(self) -> float:
        """
        Mathieu's q [-]
        """
class TabulatedSystem(PeriodicSystem):
    """
    d and k sampled over one period, periodic cubic splines
    """
    def __init__(self, t: numpy.typing.ArrayLike, damping: numpy.typing.ArrayLike, stiffness: numpy.typing.ArrayLike, period: typing.SupportsFloat | typing.SupportsIndex, periodicity_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        ...
class SeriesSystem(PeriodicSystem):
    """
    A periodic system given by elliptic-basis series of d(t) [1/s] and k(t) [1/s^2] over period T [s].
    """
    def __init__(self, damping: BasisSeries, stiffness: BasisSeries) -> None:
        ...
class HillSpectrum:
    """
    Floquet multipliers of Hill's equation over one period and what they mean.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def classification(self) -> str:
        """
        stable, unstable, period_doubling or boundary
        """
    @property
    def exponent(self) -> float:
        """
        arccosh(|phi|)/T [1/s] (unstable only)
        """
    @property
    def multipliers(self) -> list[complex]:
        """
        Floquet multipliers of Hill's equation [-] per period
        """
    @property
    def spectral_radius(self) -> float:
        """
        max |multiplier| [-] per period
        """
class FloquetResult:
    """
    Both monodromies and every check (docs/model.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def asymptotically_stable(self) -> bool:
        """
        max |lambda_D| < 1
        """
    @property
    def damped_det_error(self) -> float:
        """
        |det Phi_D / exp(int d) - 1| [-]
        """
    @property
    def damped_monodromy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        Phi_D over one period, state (alpha [rad], alpha' [rad/s]): entries [-], [s]; [1/s], [-]
        """
    @property
    def damped_multiplier_error(self) -> float:
        """
        Estimated error of the damped multipliers [-]
        """
    @property
    def damped_multipliers(self) -> list[complex]:
        """
        lambda_D [-] per period
        """
    @property
    def damped_spectral_radius(self) -> float:
        """
        max |lambda_D| [-] per period (< 1: asymptotically stable)
        """
    @property
    def damping_integral(self) -> float:
        """
        int_0^T d dt [-]
        """
    @property
    def error_estimate(self) -> float:
        """
        fast path: estimate of |phi error| [-] (nan on the CVODE path)
        """
    @property
    def error_estimate_trusted(self) -> bool:
        """
        False where the coefficients are not known to be smooth between listed breakpoints (a system without smooth = True): the estimate may then be far too small
        """
    @property
    def hill(self) -> HillSpectrum:
        """
        Hill's multipliers and class
        """
    @property
    def hill_det_error(self) -> float:
        """
        |det Phi_H - 1| [-]
        """
    @property
    def hill_monodromy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        Phi_H over one period, state (beta [rad], beta' [rad/s]): entries [-], [s]; [1/s], [-]
        """
    @property
    def period(self) -> float:
        """
        T [s]
        """
    @property
    def phi(self) -> float:
        """
        tr(Phi_H)/2 [-] (|phi| < 1: Hill stable)
        """
    @property
    def rotation_number(self) -> float:
        """
        lifted rotation number rho [half-turns per period]: an integer where |phi| >= 1, phi = cos(pi rho) where |phi| < 1; its integer part names the band (docs/model.md)
        """
    @property
    def stats(self) -> IntegratorStats:
        """
        CVODE's counters (CVODE path)
        """
class FastOptions:
    """
    Fast-path (Magnus) step grid options.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, theta: typing.SupportsFloat | typing.SupportsIndex = 0.25, min_steps: typing.SupportsInt | typing.SupportsIndex = 64, error_estimate: bool = True) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def error_estimate(self) -> bool:
        """
        Richardson estimate of |delta phi| on
        """
    @property
    def min_steps(self) -> int:
        """
        At least this many steps per period [-]
        """
    @property
    def theta(self) -> float:
        """
        max phase advance per step [rad]
        """
class StabilityMargin:
    """
    The ends of the band (stable) or instability interval that holds a design value, from the lifted rotation number (None where no boundary lies within the searched span).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def about(self) -> str:
        """
        Whose multipliers: 'alpha_zero' (the equation linearised about alpha = 0) or 'periodic_motion' (the variational equation about the forced periodic motion, followed in the parameter)
        """
    @property
    def about_note(self) -> str:
        """
        Why a margin about the motion fell back to alpha = 0 ('' otherwise)
        """
    @property
    def above(self) -> float | None:
        """
        Nearest boundary above the value [the parameter's unit] (None: none within the span)
        """
    @property
    def below(self) -> float | None:
        """
        Nearest boundary below the value [the parameter's unit] (None: none within the span)
        """
    @property
    def distance(self) -> float | None:
        """
        Distance to the nearer boundary [the parameter's unit] (None: none found)
        """
    @property
    def guaranteed(self) -> bool:
        """
        True: rho is monotone in the parameter over the range (b affine in it, db/dp of one sign at every node), so no band was skipped; False: a stepped search (max_rotation_step)
        """
    @property
    def max_rotation_step(self) -> float:
        """
        The stepped search's largest change of rho between samples [half-turns] (0 when guaranteed)
        """
    @property
    def motion_amplitude(self) -> float:
        """
        The motion's max |alpha| at the design value [rad] (0 about alpha = 0)
        """
    @property
    def motion_ends_above(self) -> float | None:
        """
        Where the followed motion is lost above the value before a boundary [the parameter's unit] (None: not lost)
        """
    @property
    def motion_ends_below(self) -> float | None:
        """
        Where the followed motion is lost below the value before a boundary (a fold, or beyond max_amplitude) [the parameter's unit] (None: not lost)
        """
    @property
    def parameter(self) -> str:
        """
        Name of the parameter searched
        """
    @property
    def phi_at_above(self) -> float | None:
        """
        |phi| [-] at the boundary above (1 to the tolerance)
        """
    @property
    def phi_at_below(self) -> float | None:
        """
        |phi| [-] at the boundary below (1 to the tolerance)
        """
    @property
    def rotation_number(self) -> float:
        """
        rho at the design value [half-turns per period]
        """
    @property
    def searched_above(self) -> float:
        """
        Highest value searched [the parameter's unit]
        """
    @property
    def searched_below(self) -> float:
        """
        Lowest value searched [the parameter's unit]
        """
    @property
    def span(self) -> float:
        """
        Searched value +- span [the parameter's unit]
        """
    @property
    def value(self) -> float:
        """
        The design value [the parameter's unit]
        """
class StableBand:
    """
    One stability interval of a parameter: |phi| < 1 and m < rho < m + 1 inside.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def lower(self) -> float:
        """
        Lower end [the parameter's unit] (the range's end where it cuts the band)
        """
    @property
    def rotation_floor(self) -> int:
        """
        m, rho's integer part in the band [-]
        """
    @property
    def rotation_lower(self) -> float:
        """
        rho at the lower end [half-turns per period]
        """
    @property
    def rotation_upper(self) -> float:
        """
        rho at the upper end [half-turns per period]
        """
    @property
    def upper(self) -> float:
        """
        Upper end [the parameter's unit]
        """
    @property
    def width(self) -> float:
        """
        upper - lower [the parameter's unit]
        """
class StableBands:
    """
    Every stable band of a parameter in a range, in increasing order.
    """
    def __getstate__(self) -> tuple:
        ...
    def __len__(self) -> int:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def nearest_stable(self, x: typing.SupportsFloat | typing.SupportsIndex) -> float | None:
        """
        The stable value nearest x [the parameter's unit] (x inside a band; None without bands)
        """
    @property
    def bands(self) -> list[StableBand]:
        """
        The bands (list of StableBand)
        """
    @property
    def evaluations(self) -> int:
        """
        Floquet evaluations the search made [-]
        """
    @property
    def guaranteed(self) -> bool:
        """
        As StabilityMargin.guaranteed
        """
    @property
    def hi(self) -> float:
        """
        Range searched, upper end [the parameter's unit]
        """
    @property
    def lo(self) -> float:
        """
        Range searched, lower end [the parameter's unit]
        """
    @property
    def max_rotation_step(self) -> float:
        """
        As StabilityMargin.max_rotation_step [half-turns]
        """
    @property
    def parameter(self) -> str:
        """
        Name of the parameter
        """
    @property
    def truncated(self) -> bool:
        """
        The search stopped below the hi asked for, at the last value that can be evaluated (hi)
        """
    @property
    def value(self) -> float:
        """
        The design value [the parameter's unit]
        """
class RollYawMargin:
    """
    How far a registry parameter moves before the roll-yaw verdict changes between unstable and not unstable (docs/model.md, "Roll-yaw margins"); None where no boundary lies within the searched span.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def about_note(self) -> str:
        """
        Why the reference fell back to alpha = 0 ('' otherwise)
        """
    @property
    def above(self) -> float | None:
        """
        Nearest boundary above the value [the parameter's unit] (None: none within the span)
        """
    @property
    def below(self) -> float | None:
        """
        Nearest boundary below the value [the parameter's unit] (None: none within the span)
        """
    @property
    def class_above(self) -> str | None:
        """
        The class just past the boundary above (None: no boundary)
        """
    @property
    def class_below(self) -> str | None:
        """
        The class just past the boundary below (None: no boundary)
        """
    @property
    def design_class(self) -> str:
        """
        The roll-yaw class at the design value
        """
    @property
    def distance(self) -> float | None:
        """
        Distance to the nearer boundary [the parameter's unit] (None: none found)
        """
    @property
    def evaluations(self) -> int:
        """
        Roll-yaw Floquet analyses the search made [-]
        """
    @property
    def guaranteed(self) -> bool:
        """
        Always False: a stepped search
        """
    @property
    def max_invariant_step(self) -> float:
        """
        The largest change of the invariants c1, c2 between samples [-]
        """
    @property
    def parameter(self) -> str:
        """
        Name of the parameter searched
        """
    @property
    def reference(self) -> str:
        """
        The pitch motion linearised about: 'periodic_motion' or 'alpha_zero'
        """
    @property
    def reference_ends_above(self) -> float | None:
        """
        Where the periodic reference is lost above the value before a boundary [the parameter's unit] (None: not lost)
        """
    @property
    def reference_ends_below(self) -> float | None:
        """
        Where the periodic reference is lost below the value before a boundary [the parameter's unit] (None: not lost)
        """
    @property
    def searched_above(self) -> float:
        """
        Highest value searched [the parameter's unit]
        """
    @property
    def searched_below(self) -> float:
        """
        Lowest value searched [the parameter's unit]
        """
    @property
    def span(self) -> float:
        """
        Searched value +- span [the parameter's unit]
        """
    @property
    def unresolved_above(self) -> float | None:
        """
        Where the search above ended unresolved [the parameter's unit] (None: resolved)
        """
    @property
    def unresolved_below(self) -> float | None:
        """
        Where the search below ended unresolved: the invariants changed by more than max_invariant_step across the smallest step [the parameter's unit] (None: resolved)
        """
    @property
    def value(self) -> float:
        """
        The design value [the parameter's unit]
        """
class SweepAxis:
    """
    A chart axis: parameter name and values.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, name: str, values: numpy.typing.ArrayLike) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def name(self) -> str:
        """
        Registry parameter name (or a, q; scale factors for a system)
        """
    @property
    def values(self) -> list[float]:
        """
        Values [the parameter's unit]
        """
class GridBound:
    """
    The step grid's bound of one group of points: key (the re-tabulating parameters' values) and bound (max |w_b[j]| over the group's points); docs/distributed.md.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, key: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], bound: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(10)"]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def bound(self) -> typing.Annotated[list[float], "FixedSize(10)"]:
        """
        max |w_b[j]| over the group's points [-]
        """
    @property
    def key(self) -> list[float]:
        """
        Values of the re-tabulating parameters [their units]
        """
class SweepOptions:
    """
    How charts and point lists are computed (the [sweep] options).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, path: typing.Literal['fast', 'cvode'] = 'fast', fast: FastOptions = ..., cvode: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, max_memory_bytes: typing.SupportsInt | typing.SupportsIndex = 4294967296, threads: typing.SupportsInt | typing.SupportsIndex = 0, progress_interval: typing.SupportsFloat | typing.SupportsIndex = 0.2, grid_bounds: collections.abc.Sequence[GridBound] = [], bounds_only: bool = False) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def boundary_tolerance(self) -> float:
        """
        ||phi| - 1| below which a point is on the boundary [-]
        """
    @property
    def bounds_only(self) -> bool:
        """
        Compute only the step-grid bounds, not the points
        """
    @property
    def cvode(self) -> IntegratorOptions:
        """
        CVODE options of the cvode path
        """
    @property
    def fast(self) -> FastOptions:
        """
        Options of the fast path
        """
    @property
    def grid_bounds(self) -> list[GridBound]:
        """
        Step-grid bounds given per group (GridBound list; empty: designed from the points)
        """
    @property
    def max_memory_bytes(self) -> int:
        """
        Memory budget of a chart [bytes]
        """
    @property
    def path(self) -> str:
        """
        'fast' or 'cvode'
        """
    @property
    def progress_interval(self) -> float:
        """
        Seconds between progress calls [s]
        """
    @property
    def threads(self) -> int:
        """
        Threads [-] (0: all cores)
        """
class DipteChartSpec:
    """
    A DiPTE stability chart: a ModelSpec, axes and the sweep options.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, axes: collections.abc.Sequence[SweepAxis] = ..., model: ModelSpec | None = None, path: typing.Literal['fast', 'cvode'] = 'fast', fast: FastOptions = ..., cvode: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, max_memory_bytes: typing.SupportsInt | typing.SupportsIndex = 4294967296, threads: typing.SupportsInt | typing.SupportsIndex = 0, progress_interval: typing.SupportsFloat | typing.SupportsIndex = 0.2, roll_yaw: bool = False, roll_yaw_reference: str = 'periodic_motion') -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def axes(self) -> list[SweepAxis]:
        """
        The chart's axes (SweepAxis list; assigning copies)
        """
    @axes.setter
    def axes(self, value: collections.abc.Sequence[SweepAxis]) -> None:
        ...
    @property
    def model(self) -> ModelSpec:
        """
        The ModelSpec every cell starts from (assigning copies)
        """
    @model.setter
    def model(self, value: ModelSpec) -> None:
        ...
    @property
    def options(self) -> SweepOptions:
        """
        The SweepOptions (assigning copies)
        """
    @options.setter
    def options(self, value: SweepOptions) -> None:
        ...
    @property
    def roll_yaw(self) -> bool:
        """
        The roll-yaw verdict beside pitch's at every cell (false: the pitch chart alone)
        """
    @roll_yaw.setter
    def roll_yaw(self, value: bool) -> None:
        ...
    @property
    def roll_yaw_reference(self) -> str:
        """
        The roll-yaw reference: 'periodic_motion' or 'alpha_zero'
        """
    @roll_yaw_reference.setter
    def roll_yaw_reference(self, value: str) -> None:
        ...
    @property
    def threads(self) -> int:
        """
        Threads [-] (0: all cores)
        """
class MathieuChartSpec:
    """
    A chart of x'' + (a - 2q cos 2t) x = 0.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, axes: collections.abc.Sequence[SweepAxis] = ..., path: typing.Literal['fast', 'cvode'] = 'fast', fast: FastOptions = ..., cvode: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, threads: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
class LyapunovCoefficients:
    """
    I1, I2, k1, k2, k3 by one quadrature.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def I1(self) -> float:
        """
        int rho v^2 dt over one period [kg/(m s)]
        """
    @property
    def I2(self) -> float:
        """
        int s^2 rho^2 v^2 dt [kg^2/(m^4 s)]
        """
    @property
    def k0(self) -> float:
        """
        [1/s]: the gravity gradient's part of int b
        """
    @property
    def k1(self) -> float:
        """
        [1/s]
        """
    @property
    def k2(self) -> float:
        """
        [1/s] (zero for any periodic model)
        """
    @property
    def k3(self) -> float:
        """
        [1/s]
        """
class LyapunovReduction:
    """
    Lyapunov's criterion and the paper's reduction.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def adaptive(self) -> LyapunovCoefficients:
        """
        Coefficients by adaptive Simpson quadrature
        """
    @property
    def admissible(self) -> bool:
        """
        The design C_ma lies in Lyapunov's admissible interval
        """
    @property
    def boole(self) -> LyapunovCoefficients:
        """
        Coefficients by Boole's rule
        """
    @property
    def cma(self) -> float:
        """
        Design C_ma [-]
        """
    @property
    def cma_high(self) -> float:
        """
        Upper end (exclusive) of the admissible C_ma interval [-]
        """
    @property
    def cma_low(self) -> float:
        """
        Lower end of the admissible C_ma interval [-]
        """
    @property
    def damping_sum(self) -> float:
        """
        Design w = C_mq + C_madot [-]
        """
    @property
    def discriminant(self) -> float:
        """
        Delta = k2^2 - 4 k3 (k1 C_ma - 4/T) [1/s^2]
        """
    @property
    def hill_integral(self) -> float:
        """
        int_0^T b dt [1/s]
        """
    @property
    def hypothesis_holds(self) -> bool:
        """
        b(t) >= 0 at every node (the Lemma's hypothesis)
        """
    @property
    def lyapunov_number(self) -> float:
        """
        T int_0^T b dt [-]; Lyapunov needs <= 4
        """
    @property
    def lyapunov_stable(self) -> bool:
        """
        Hypothesis holds and 0 < T int b dt <= 4
        """
    @property
    def min_hill(self) -> float:
        """
        min b(t) [1/s^2]
        """
    @property
    def period(self) -> float:
        """
        T [s]
        """
    @property
    def samples(self) -> int:
        """
        Quadrature nodes [-]
        """
    @property
    def trapezoid(self) -> LyapunovCoefficients:
        """
        Coefficients by the trapezoid rule
        """
    @property
    def w1(self) -> float:
        """
        Lower root in w of the admissible region [-]
        """
    @property
    def w2(self) -> float:
        """
        Upper root in w of the admissible region [-]
        """
class Distribution:
    """
    One uncertain input: a parameter (registry name or 'f107') and its distribution (uniform: low, high; normal: mean, std; lognormal: median, log_std; truncated_normal: mean, std, low, high), in the parameter's unit. Checked against its valid range.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, name: str, distribution: typing.Literal['uniform', 'normal', 'lognormal', 'truncated_normal'], low: typing.SupportsFloat | typing.SupportsIndex = ..., high: typing.SupportsFloat | typing.SupportsIndex = ..., mean: typing.SupportsFloat | typing.SupportsIndex = ..., std: typing.SupportsFloat | typing.SupportsIndex = ..., median: typing.SupportsFloat | typing.SupportsIndex = ..., log_std: typing.SupportsFloat | typing.SupportsIndex = ..., family: str = 'dipte') -> None:
        """
        family 'dipte' (registry parameters and 'f107') or 'mathieu' ('a', 'q') names what may be uncertain
        """
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def distribution(self) -> str:
        """
        'uniform', 'normal', 'lognormal' or 'truncated_normal'
        """
    @property
    def high(self) -> float:
        """
        Upper bound [the parameter's unit] (uniform, truncated_normal)
        """
    @property
    def log_std(self) -> float:
        """
        Standard deviation of ln x [-] (lognormal)
        """
    @property
    def low(self) -> float:
        """
        Lower bound [the parameter's unit] (uniform, truncated_normal)
        """
    @property
    def mean(self) -> float:
        """
        Mean [the parameter's unit] (normal, truncated_normal)
        """
    @property
    def median(self) -> float:
        """
        Median [the parameter's unit] (lognormal)
        """
    @property
    def name(self) -> str:
        """
        Registry parameter name or f107
        """
    @property
    def std(self) -> float:
        """
        Standard deviation [the parameter's unit] (normal, truncated_normal)
        """
class UqOptions:
    """
    How a probability run samples (see dipte.uq).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, method: typing.Literal['sobol', 'mc'] = 'sobol', samples: typing.SupportsInt | typing.SupportsIndex = 4096, scramblings: typing.SupportsInt | typing.SupportsIndex = 16, seed: typing.SupportsInt | typing.SupportsIndex = 20261215, indices: bool = True, confidence: typing.SupportsFloat | typing.SupportsIndex = 0.95, nearest: typing.SupportsInt | typing.SupportsIndex = 10) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def confidence(self) -> float:
        """
        Confidence level of the intervals [-]
        """
    @property
    def indices(self) -> bool:
        """
        Also compute first-order and total Sobol indices
        """
    @property
    def method(self) -> str:
        """
        sobol (scrambled Sobol QMC) or mc (plain Monte Carlo)
        """
    @property
    def nearest(self) -> int:
        """
        Samples nearest the boundary to report [-]
        """
    @property
    def samples(self) -> int:
        """
        Samples [-] (sobol: scramblings x a power of two)
        """
    @property
    def scramblings(self) -> int:
        """
        Independent scramblings (or Monte Carlo batches) for the interval [-]
        """
    @property
    def seed(self) -> int:
        """
        Random seed [-]
        """
class AxisConfig:
    """
    One [[sweep.axes]] entry.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def name(self) -> str:
        """
        Registry parameter name
        """
    @property
    def num(self) -> int:
        """
        Number of values [-]
        """
    @property
    def scale(self) -> str:
        """
        'linear' or 'log'
        """
    @property
    def start(self) -> float:
        """
        First value [the parameter's unit]
        """
    @property
    def stop(self) -> float:
        """
        Last value [the parameter's unit]
        """
class Config:
    """
    A validated dipte configuration (the TOML schema of dipte_sweep).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def override(self, assignment: str) -> Config:
        """
        A copy with one 'section.key=value' override applied.
        """
    def to_toml(self) -> str:
        """
        The configuration as TOML that parses back to it
        """
    @property
    def aero_back_face_flux(self) -> bool:
        """
        Thermal flux on back faces (aero.back_face_flux)
        """
    @property
    def aero_model(self) -> str:
        """
        'coefficients' or 'geometry' (docs/aero.md)
        """
    @property
    def aero_moment_curve(self) -> str:
        """
        The nonlinear model's C_m(alpha) without a geometry: 'linear' or 'plate' (aero.moment_curve)
        """
    @property
    def aero_orbit_samples(self) -> int:
        """
        Points from perigee to apogee where the coefficients are reported [-]
        """
    @property
    def aero_ray_cast_shadows(self) -> bool:
        """
        Ray-cast shadowing of the geometry model (aero.ray_cast_shadows)
        """
    @property
    def aero_vehicle(self) -> str:
        """
        The vehicle file of aero.model = 'geometry'
        """
    @property
    def alpha0_deg(self) -> float:
        """
        Initial angle of attack [deg]
        """
    @property
    def alpha_rate0_deg_s(self) -> float:
        """
        Initial pitch rate alpha' [deg/s]
        """
    @property
    def apogee_km(self) -> float:
        """
        [km]
        """
    @property
    def argument_of_perigee_deg(self) -> float:
        """
        Argument of perigee omega_p [deg] (orbit.argument_of_perigee_deg)
        """
    @property
    def atol(self) -> float:
        """
        CVODE absolute tolerance of pitch runs [rad, rad/s]
        """
    @property
    def axes(self) -> list[AxisConfig]:
        """
        The [[sweep.axes]] entries
        """
    @property
    def boundary_tolerance(self) -> float:
        """
        ||phi| - 1| below which a point is on the boundary [-]
        """
    @property
    def coefficients(self) -> AeroCoefficients:
        """
        C_mq, C_madot, C_ma [-]
        """
    @property
    def csv(self) -> str:
        """
        Chart CSV output path (empty: none)
        """
    @property
    def cvode_atol(self) -> float:
        """
        CVODE absolute tolerance of the Floquet reference [-] (monodromy columns)
        """
    @property
    def cvode_rtol(self) -> float:
        """
        CVODE relative tolerance of the Floquet reference [-]
        """
    @property
    def density_scale(self) -> float:
        """
        [-]
        """
    @property
    def fast(self) -> FastOptions:
        """
        Options of the fast path
        """
    @property
    def fit_samples(self) -> int:
        """
        Samples per orbit for the fit source [-]
        """
    @property
    def fit_sampling(self) -> str:
        """
        'uniform' or 'paper'
        """
    @property
    def forcing(self) -> str:
        """
        'kepler', 'paper' or 'none'
        """
    @property
    def full_cone_deg(self) -> float:
        """
        Pointing requirement, full cone [deg]
        """
    @property
    def given(self) -> dict[str, str]:
        """
        Every key set by the text or an override -> where
        """
    @property
    def gravity_gradient(self) -> bool:
        """
        Whether the gravity-gradient torque is in the model
        """
    @property
    def inclination_deg(self) -> float:
        """
        Orbit inclination i [deg] (orbit.inclination_deg)
        """
    @property
    def interpolation(self) -> str:
        """
        'pchip' or 'linear' (log rho against altitude)
        """
    @property
    def max_memory_mb(self) -> float:
        """
        Memory budget of a chart [MB]
        """
    @property
    def method(self) -> str:
        """
        CVODE method of pitch runs: 'adams' or 'bdf'
        """
    @property
    def mission_drag_coefficient(self) -> float:
        """
        C_D of the decay [-] (mission.drag_coefficient)
        """
    @property
    def mission_f107(self) -> float:
        """
        Constant F10.7 [sfu]; 0: atmosphere.profile throughout (mission.f107)
        """
    @property
    def mission_f107_file(self) -> str:
        """
        F10.7 table file (mission.f107_file; empty: none)
        """
    @property
    def mission_mass_kg(self) -> float:
        """
        Vehicle mass of the decay [kg] (mission.mass_kg)
        """
    @property
    def mission_max_years(self) -> float:
        """
        Longest mission [years] (mission.max_years)
        """
    @property
    def mission_reentry_altitude_km(self) -> float:
        """
        Re-entry altitude [km] (mission.reentry_altitude_km)
        """
    @property
    def mission_rtol(self) -> float:
        """
        Relative tolerance of the decay integration [-] (mission.rtol)
        """
    @property
    def npz(self) -> str:
        """
        Chart .npz output path (empty: none)
        """
    @property
    def orbits(self) -> float:
        """
        Length of pitch runs [orbits]
        """
    @property
    def path(self) -> str:
        """
        Floquet path of charts: 'fast' or 'cvode'
        """
    @property
    def perigee_km(self) -> float:
        """
        [km]
        """
    @property
    def points_per_orbit(self) -> int:
        """
        Output points per orbit of pitch runs [-]
        """
    @property
    def profile(self) -> str:
        """
        Embedded profile name (mean, low, high) or a profile file path
        """
    @property
    def rate_coupling(self) -> bool:
        """
        Whether the orbit's pitch rate enters the damping moment
        """
    @property
    def rtol(self) -> float:
        """
        CVODE relative tolerance of pitch runs [-]
        """
    @property
    def source(self) -> str:
        """
        'exact' or 'fit'
        """
    @property
    def threads(self) -> int:
        """
        Threads [-] (0: all cores)
        """
    @property
    def uq_inputs(self) -> list[Distribution]:
        """
        [[uq.inputs]]: the uncertain inputs (Distribution list)
        """
    @property
    def uq_npz(self) -> str:
        """
        Probability run .npz output path (empty: none)
        """
    @property
    def uq_options(self) -> UqOptions:
        """
        [uq]'s sampling options, checked (UqOptions)
        """
    @property
    def uq_summary(self) -> str:
        """
        Probability run JSON summary path (empty: none)
        """
    @property
    def vehicle(self) -> Vehicle:
        """
        Inertias [kg m^2], reference area [m^2] and length [m]
        """
class MomentCurve:
    """
    C_m(alpha) over the full circle (alpha [rad] from -pi to +pi, C_m [-]), interpolated by a periodic cubic spline (docs/model.md).
    """
    def __getstate__(self) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]]:
        ...
    def __init__(self, alpha: numpy.typing.ArrayLike, moment: numpy.typing.ArrayLike) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def slope(self, alpha: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        dC_m/dalpha [1/rad] at alpha [rad].
        """
    def value(self, alpha: typing.SupportsFloat | typing.SupportsIndex) -> float:
        """
        C_m [-] at alpha [rad].
        """
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        the sample angles [rad]
        """
    @property
    def moment(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        the sampled C_m [-]
        """
class NonlinearPitchHistory:
    """
    A nonlinear pitch history: time [s], alpha [rad, unwrapped], alpha_rate [rad/s] and what the vehicle did.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Angle of attack alpha [rad], unwrapped
        """
    @property
    def alpha_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        alpha' [rad/s]
        """
    @property
    def final_centre(self) -> float:
        """
        centre of alpha's range over the last orbit [rad]
        """
    @property
    def full_turns(self) -> int:
        """
        net full turns relative to the flow [-]
        """
    @property
    def max_abs_alpha(self) -> float:
        """
        max |alpha| [rad]
        """
    @property
    def moment_model(self) -> str:
        """
        'curve' or 'small_angle' (C_m = C_ma alpha)
        """
    @property
    def motion(self) -> str:
        """
        'librates', 'tumbles' or 'other_attitude'
        """
    @property
    def stats(self) -> IntegratorStats:
        """
        CVODE's counters for the run
        """
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Times [s] since apogee
        """
class PeriodicMotion:
    """
    The forced T-periodic motion of the nonlinear pitch equation and the Floquet result of the variational equation about it (docs/model.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        alpha at those times [rad]
        """
    @property
    def alpha0(self) -> float:
        """
        alpha at t = 0 (apogee) on the periodic motion [rad]
        """
    @property
    def alpha_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        alpha' at those times [rad/s]
        """
    @property
    def alpha_rate0(self) -> float:
        """
        alpha' at t = 0 [rad/s]
        """
    @property
    def converged(self) -> bool:
        """
        Newton shooting converged to the tolerance
        """
    @property
    def floquet(self) -> FloquetResult:
        """
        FloquetResult of the variational equation about the motion (phi, class, rho, lambda_D)
        """
    @property
    def iterations(self) -> int:
        """
        Newton iterations [-]
        """
    @property
    def max_abs_alpha(self) -> float:
        """
        max |alpha| over the sampled period [rad]
        """
    @property
    def residual(self) -> float:
        """
        max(|delta alpha|, |delta alpha'| T / (2 pi)) over one period at the last iterate [rad]
        """
    @property
    def steps(self) -> int:
        """
        The fast path's collocation steps a period [-] (0 on the CVODE path)
        """
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        One period's sample times [s]
        """
class ContinuationPoint:
    """
    The periodic motion at one point of a branch.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha0(self) -> float:
        """
        alpha(0) on the motion [rad]
        """
    @property
    def alpha_rate0(self) -> float:
        """
        alpha'(0) [rad/s]
        """
    @property
    def floquet(self) -> FloquetResult:
        """
        FloquetResult about the motion
        """
    @property
    def max_abs_alpha(self) -> float:
        """
        max |alpha| over one period [rad]
        """
    @property
    def parameter(self) -> float:
        """
        the parameter's value [its unit]
        """
class Bifurcation:
    """
    A multiplier through +1 or -1 on a branch of periodic motions.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def after(self) -> int:
        """
        between points after and after + 1 (an index [-])
        """
    @property
    def alpha0(self) -> float:
        """
        alpha(0) there [rad]
        """
    @property
    def kind(self) -> str:
        """
        'fold' (+1, the branch turns back), 'branch_point' (+1, it goes on) or 'period_doubling' (-1)
        """
    @property
    def parameter(self) -> float:
        """
        where [the parameter's unit]
        """
class Continuation:
    """
    A branch of periodic motions (docs/model.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def bifurcations(self) -> list[Bifurcation]:
        """
        Bifurcation list where a multiplier crosses +-1
        """
    @property
    def parameter(self) -> str:
        """
        the registry parameter continued in
        """
    @property
    def points(self) -> list[ContinuationPoint]:
        """
        ContinuationPoint list in the order continuation met them
        """
    @property
    def reached_stop(self) -> bool:
        """
        Whether the branch reached the stop value
        """
    @property
    def stopped(self) -> str:
        """
        why the branch ended
        """
class NonlinearLyapunov:
    """
    The finite-time Lyapunov exponent of a nonlinear run (docs/model.md, "Chaotic motion").
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def end_orbits(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        each orbit's end t_j / T [orbits]
        """
    @property
    def exponent_per_orbit(self) -> float:
        """
        FTLE lambda [1/orbit]
        """
    @property
    def exponent_per_second(self) -> float:
        """
        FTLE lambda / T [1/s]
        """
    @property
    def log_growth(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        ln(|delta(t_j)| / |delta(0)|) of the tangent at those times [-]
        """
    @property
    def orbits(self) -> float:
        """
        run length [orbits]
        """
    @property
    def period(self) -> float:
        """
        orbital period T [s]
        """
    @property
    def stats(self) -> IntegratorStats:
        """
        CVODE's counters
        """
class PredictabilityOptions:
    """
    Initial uncertainty, separation threshold and tolerance ratio of the predictability horizon.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, uncertainty: typing.SupportsFloat | typing.SupportsIndex = 1e-10, threshold: typing.SupportsFloat | typing.SupportsIndex = 1.0, tolerance_ratio: typing.SupportsFloat | typing.SupportsIndex = 100.0, regular_growth: typing.SupportsFloat | typing.SupportsIndex = 1000.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def regular_growth(self) -> float:
        """
        tangent growth per orbit of run beyond which the exponent is clearly positive [-]
        """
    @property
    def threshold(self) -> float:
        """
        separation threshold Delta [rad]
        """
    @property
    def tolerance_ratio(self) -> float:
        """
        the second run at rtol / ratio, atol / ratio [-]
        """
    @property
    def uncertainty(self) -> float:
        """
        initial uncertainty delta_0 [rad]
        """
class Predictability:
    """
    The FTLE of a nonlinear run, the horizon it implies and the horizon measured by two runs at different tolerances.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def beyond_horizon(self) -> bool:
        """
        horizon or separation within the run: the run's own figures are not reproducible
        """
    @property
    def chaotic(self) -> bool:
        """
        the exponent is clearly positive (tangent growth beyond regular_growth x orbits) or the two runs separate within the run
        """
    @property
    def horizon_orbits(self) -> float:
        """
        ln(threshold / uncertainty) / lambda [orbits] (inf when lambda <= 0)
        """
    @property
    def horizon_s(self) -> float:
        """
        the same [s]
        """
    @property
    def lyapunov(self) -> NonlinearLyapunov:
        """
        NonlinearLyapunov of the run
        """
    @property
    def max_separation(self) -> float:
        """
        max |alpha_1 - alpha_2| of those runs [rad]
        """
    @property
    def options(self) -> PredictabilityOptions:
        """
        PredictabilityOptions used
        """
    @property
    def separation_orbits(self) -> float:
        """
        when the runs at rtol and rtol / ratio first differ by more than the threshold [orbits] (inf: never within the run)
        """
class FiveNumberSummary:
    """
    Five-number summary of a sample (quartiles as numpy's linear).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def lower_quartile(self) -> float:
        """
        25 % quantile [the sample's units]
        """
    @property
    def max(self) -> float:
        """
        largest value [the sample's units]
        """
    @property
    def median(self) -> float:
        """
        50 % quantile [the sample's units]
        """
    @property
    def min(self) -> float:
        """
        smallest value [the sample's units]
        """
    @property
    def upper_quartile(self) -> float:
        """
        75 % quantile [the sample's units]
        """
class EnsembleOptions:
    """
    The ensemble's members: alpha0 + i step for i < perturbations, at every rtol.
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, perturbations: typing.SupportsInt | typing.SupportsIndex = 3, perturbation_step: typing.SupportsFloat | typing.SupportsIndex = 1e-09, rtols: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [1e-09, 1e-10, 1e-11, 1e-12]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def perturbation_step(self) -> float:
        """
        step of alpha0 [rad]
        """
    @property
    def perturbations(self) -> int:
        """
        initial angles per tolerance [-]
        """
    @property
    def rtols(self) -> list[float]:
        """
        the tolerances (atol scaled with each) [-]
        """
class NonlinearEnsemble:
    """
    Nonlinear runs over small changes of tolerance and initial angle, and the distribution of their figures.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def alpha0(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        each member's alpha(0) [rad]
        """
    @property
    def final(self) -> FiveNumberSummary:
        """
        FiveNumberSummary of final_alpha [rad]
        """
    @property
    def final_alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        alpha at the end, unwrapped [rad]
        """
    @property
    def full_turns(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        net full turns, signed [-]
        """
    @property
    def max_abs(self) -> FiveNumberSummary:
        """
        FiveNumberSummary of max_abs_alpha [rad]
        """
    @property
    def max_abs_alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        max |alpha| [rad]
        """
    @property
    def options(self) -> EnsembleOptions:
        """
        EnsembleOptions: the members' definition
        """
    @property
    def rtol(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        each member's rtol [-]
        """
    @property
    def steps(self) -> int:
        """
        CVODE steps over all members [-]
        """
    @property
    def tumbling(self) -> int:
        """
        members that tumble [-]
        """
    @property
    def turns(self) -> FiveNumberSummary:
        """
        FiveNumberSummary of full_turns [-]
        """
class NonlinearAssessment:
    """
    A nonlinear run's predictability and, when chaotic, the ensemble that replaces its single-run figures.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def ensemble(self) -> NonlinearEnsemble | None:
        """
        NonlinearEnsemble, or None (a regular run)
        """
    @property
    def predictability(self) -> Predictability:
        """
        Predictability of the run
        """
class AttitudeInitial:
    """
    Where the three-axis motion starts at apogee, against the flow frame: roll, pitch (alpha, about +h), yaw [rad] and their rates [rad/s] (docs/attitude.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, roll: typing.SupportsFloat | typing.SupportsIndex = 0.0, pitch: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw: typing.SupportsFloat | typing.SupportsIndex = 0.0, roll_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, pitch_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, yaw_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def pitch(self) -> float:
        """
        alpha [rad]
        """
    @property
    def pitch_rate(self) -> float:
        """
        alpha' [rad/s]
        """
    @property
    def roll(self) -> float:
        """
        phi [rad]
        """
    @property
    def roll_rate(self) -> float:
        """
        phi' [rad/s]
        """
    @property
    def yaw(self) -> float:
        """
        psi [rad]
        """
    @property
    def yaw_rate(self) -> float:
        """
        psi' [rad/s]
        """
class AttitudeHistory:
    """
    A three-axis history: time [s], quaternion body to perifocal (w, x, y, z), roll, pitch (unwrapped), yaw against the flow frame [rad], body rates [rad/s], sideslip [rad].
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def moment_model(self) -> str:
        """
        'panels' (the geometry's panel model at every step), 'curve' or 'small_angle' (C_m = C_ma alpha)
        """
    @property
    def pitch(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        pitch alpha [rad], unwrapped
        """
    @property
    def quaternion(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (samples, 4) body to perifocal, scalar first [-]
        """
    @property
    def rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        (samples, 3) body rates omega_x, omega_y, omega_z [rad/s]
        """
    @property
    def roll(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        roll phi [rad], unwrapped
        """
    @property
    def sideslip(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        beta = asin(v_y / |v_rel|) [rad]
        """
    @property
    def stats(self) -> IntegratorStats:
        """
        CVODE's counters for the run
        """
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        Times [s] since apogee
        """
    @property
    def yaw(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        yaw psi [rad]
        """
class MissionElements:
    """
    Keplerian elements of one frozen orbit of a mission (SI, rad).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, semi_major_axis: typing.SupportsFloat | typing.SupportsIndex, eccentricity: typing.SupportsFloat | typing.SupportsIndex, inclination: typing.SupportsFloat | typing.SupportsIndex = 0.0, argument_of_perigee: typing.SupportsFloat | typing.SupportsIndex = 0.0, raan: typing.SupportsFloat | typing.SupportsIndex = 0.0, time: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def argument_of_perigee(self) -> float:
        """
        omega_p [rad]
        """
    @property
    def eccentricity(self) -> float:
        """
        e [-]
        """
    @property
    def inclination(self) -> float:
        """
        i [rad]
        """
    @property
    def raan(self) -> float:
        """
        Omega [rad]
        """
    @property
    def semi_major_axis(self) -> float:
        """
        a [m]
        """
    @property
    def time(self) -> float:
        """
        t since deployment [s]
        """
class ElementRates:
    """
    Changes of the elements per orbit (d/dn).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def argument_of_perigee(self) -> float:
        """
        d omega_p/dn [rad per orbit]
        """
    @property
    def eccentricity(self) -> float:
        """
        de/dn [per orbit]
        """
    @property
    def inclination(self) -> float:
        """
        di/dn [rad per orbit]
        """
    @property
    def raan(self) -> float:
        """
        d Omega/dn [rad per orbit]
        """
    @property
    def semi_major_axis(self) -> float:
        """
        da/dn [m per orbit]
        """
    @property
    def time(self) -> float:
        """
        dt/dn = T [s per orbit]
        """
class MissionOptions:
    """
    What a mission run takes beside the model (docs/mission.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __init__(self, drag_coefficient: typing.SupportsFloat | typing.SupportsIndex = 2.2, mass_kg: typing.SupportsFloat | typing.SupportsIndex = 4.0, reentry_altitude_km: typing.SupportsFloat | typing.SupportsIndex = 120.0, max_years: typing.SupportsFloat | typing.SupportsIndex = 25.0, f107: typing.SupportsFloat | typing.SupportsIndex = 0.0, f107_days: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], f107_values: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-10, quadrature_nodes: typing.SupportsInt | typing.SupportsIndex = 0, max_change_per_orbit: typing.SupportsFloat | typing.SupportsIndex = 0.01, fast: FastOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, threads: typing.SupportsInt | typing.SupportsIndex = 0, pitch_epochs_days: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex] = [], pitch_orbits: typing.SupportsFloat | typing.SupportsIndex = 5.0, pitch_alpha0_deg: typing.SupportsFloat | typing.SupportsIndex = 2.0, pitch_alpha_rate0_deg_s: typing.SupportsFloat | typing.SupportsIndex = 0.0, pitch_points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400, pitch_integrator: IntegratorOptions = ..., pitch_curve: MomentCurve | None = None) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    def with_pitch_epochs(self, days: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], orbits: typing.SupportsFloat | typing.SupportsIndex | None = None) -> MissionOptions:
        """
        The same options with the nonlinear pitch at these epochs [d since deployment] (and, when given, this many orbits per run).
        """
    @property
    def drag_coefficient(self) -> float:
        """
        C_D [-]
        """
    @property
    def f107(self) -> float:
        """
        Constant F10.7 [sfu]; 0: the model's profile
        """
    @property
    def f107_days(self) -> list[float]:
        """
        F10.7 table: days [d]
        """
    @property
    def f107_values(self) -> list[float]:
        """
        F10.7 table: values [sfu]
        """
    @property
    def mass_kg(self) -> float:
        """
        m [kg]
        """
    @property
    def max_years(self) -> float:
        """
        [years]
        """
    @property
    def pitch_alpha0_deg(self) -> float:
        """
        alpha(0) of each run [deg]
        """
    @property
    def pitch_alpha_rate0_deg_s(self) -> float:
        """
        alpha'(0) of each run [deg/s]
        """
    @property
    def pitch_curve(self) -> MomentCurve | None:
        """
        C_m(alpha) of the runs (None: C_ma alpha)
        """
    @property
    def pitch_epochs_days(self) -> list[float]:
        """
        Epochs [d since deployment] of the nonlinear pitch runs
        """
    @property
    def pitch_orbits(self) -> float:
        """
        Orbits of each nonlinear pitch run [-]
        """
    @property
    def pitch_points_per_orbit(self) -> int:
        """
        Samples per orbit of each run [-]
        """
    @property
    def reentry_altitude_km(self) -> float:
        """
        [km]
        """
    @property
    def rtol(self) -> float:
        """
        Decay relative tolerance [-]
        """
    @property
    def threads(self) -> int:
        """
        OpenMP threads [-] (0: all)
        """
class MissionResult:
    """
    The engine's mission timeline (see dipte.mission).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def amplification_log10_scale(self) -> float:
        """
        log10 of the product's scale [-]
        """
    @property
    def amplification_matrix(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        """
        The product, scaled to Frobenius norm 1 [-]
        """
    @property
    def apogee_km(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [km]
        """
    @property
    def argument_of_perigee(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        omega_p [rad]
        """
    @property
    def ballistic_coefficient(self) -> float:
        """
        B = C_D S / m [m^2/kg]
        """
    @property
    def class_changes(self) -> list[int]:
        """
        Orbits [-] whose class differs from the previous one's
        """
    @property
    def damped_monodromy(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Phi_D of each orbit [-], shape (orbits, 2, 2)
        """
    @property
    def damped_spectral_radius(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        max |lambda_D| [-] per orbit
        """
    @property
    def day(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Start of each orbit [d]
        """
    @property
    def decay_seconds(self) -> float:
        """
        Wall time of the decay alone [s]
        """
    @property
    def drag_coefficient(self) -> float:
        """
        C_D [-]
        """
    @property
    def eccentricity(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        e [-]
        """
    @property
    def end_apogee_km(self) -> float:
        """
        [km]
        """
    @property
    def end_perigee_km(self) -> float:
        """
        [km]
        """
    @property
    def end_reason(self) -> str:
        """
        reentry, averaging, max_years or f107_table
        """
    @property
    def f107(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        F10.7 [sfu] (empty: the model's profile)
        """
    @property
    def first_stably_stable_orbit(self) -> int:
        """
        The first orbit [-] from which every orbit is stable; -1: the last orbit is not stable
        """
    @property
    def hill_class(self) -> numpy.typing.NDArray[numpy.int8]:
        """
        Hill class [-]: 0 stable, 1 unstable, 2 period doubling, 3 boundary
        """
    @property
    def inclination(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        i [rad]
        """
    @property
    def lifetime_days(self) -> float:
        """
        [d]
        """
    @property
    def log10_amplification(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        log10 [-] of the spectral norm of the product of the damped monodromies so far
        """
    @property
    def mass_kg(self) -> float:
        """
        m [kg]
        """
    @property
    def orbits_flown(self) -> float:
        """
        n at the end [-]
        """
    @property
    def perigee_km(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        [km]
        """
    @property
    def period(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        T [s]
        """
    @property
    def phi(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        tr(Phi_H)/2 [-]
        """
    @property
    def pitch_epoch_days(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Epochs of the nonlinear pitch runs [d since deployment], as asked
        """
    @property
    def pitch_epoch_orbit(self) -> numpy.typing.NDArray[numpy.uint64]:
        """
        The orbit [-] whose frozen elements each run took (the last starting at or before the epoch)
        """
    @property
    def pitch_max_abs_alpha_deg(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        max |alpha| [deg] of each nonlinear pitch run
        """
    @property
    def pitch_motion(self) -> list[str]:
        """
        Each run's motion: librates, tumbles or other_attitude
        """
    @property
    def raan(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        Omega [rad]
        """
    @property
    def rate_evaluations(self) -> int:
        """
        Averaged-rate evaluations [-]
        """
    @property
    def reentered(self) -> bool:
        """
        Whether the vehicle re-entered
        """
    @property
    def rejected_steps(self) -> int:
        """
        Rejected decay steps [-]
        """
    @property
    def rotation_number(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        rho [half-turns per orbit]
        """
    @property
    def seconds(self) -> float:
        """
        Wall time [s]
        """
    @property
    def semi_major_axis(self) -> numpy.typing.NDArray[numpy.float64]:
        """
        a [m]
        """
    @property
    def stable_fraction(self) -> float:
        """
        Share of the mission's time in stable orbits [-]
        """
    @property
    def steps(self) -> int:
        """
        Accepted decay steps [-]
        """
    @property
    def threads(self) -> int:
        """
        Threads used [-]
        """
class RollYawSpectrum:
    """
    The roll-yaw class of a 4 x 4 monodromy (docs/model.md).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def classification(self) -> str:
        """
        'stable', 'neutral', 'unstable', 'asymptotically_stable' or 'boundary'
        """
    @property
    def invariants(self) -> typing.Annotated[list[float], "FixedSize(4)"]:
        """
        (trace, sum of principal 2 x 2 minors, of 3 x 3 minors, det) of the monodromy [-]
        """
    @property
    def multipliers(self) -> typing.Annotated[list[complex], "FixedSize(4)"]:
        """
        The four multipliers, by decreasing modulus [-]
        """
    @property
    def repeated(self) -> int:
        """
        +1 or -1 when that multiplier is repeated, else 0 [-]
        """
    @property
    def spectral_radius(self) -> float:
        """
        max |lambda| [-]
        """
    @property
    def tolerance(self) -> float:
        """
        tau, the invariants' tolerance [-]
        """
class RollYawResult:
    """
    The roll-yaw Floquet analysis about a reference pitch motion.
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def classification(self) -> str:
        """
        the roll-yaw class
        """
    @property
    def damping_integral(self) -> float:
        """
        int_0^T tr A dt [-]
        """
    @property
    def det_error(self) -> float:
        """
        |det M / exp(int tr A) - 1| (Liouville: 0) [-]
        """
    @property
    def error_estimate(self) -> float:
        """
        max entry |M - M_loose| against a run at 100 times the tolerances [-]
        """
    @property
    def invariant_error(self) -> float:
        """
        max |c_k - c_k,loose|: the invariants' change against the looser run [-]
        """
    @property
    def monodromy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
        """
        4 x 4 monodromy of (phi [rad], psi [rad], phi' [rad/s], psi' [rad/s]), in those units
        """
    @property
    def multipliers(self) -> typing.Annotated[list[complex], "FixedSize(4)"]:
        """
        the four multipliers [-]
        """
    @property
    def path(self) -> str:
        """
        'cvode' or 'fast': how the monodromy was computed
        """
    @property
    def period(self) -> float:
        """
        T [s]
        """
    @property
    def reference(self) -> str:
        """
        'periodic_motion' or 'alpha_zero'
        """
    @property
    def reference_alpha0(self) -> float:
        """
        alpha_ref(0) [rad]
        """
    @property
    def reference_alpha_rate0(self) -> float:
        """
        alpha_ref'(0) [rad/s]
        """
    @property
    def reference_label(self) -> str:
        """
        'periodic motion' or 'alpha = 0'
        """
    @property
    def reference_max_abs_alpha(self) -> float:
        """
        max |alpha_ref| [rad]
        """
    @property
    def spectral_radius(self) -> float:
        """
        max |lambda| [-]
        """
    @property
    def spectrum(self) -> RollYawSpectrum:
        """
        RollYawSpectrum: class, multipliers, invariants
        """
    @property
    def stats(self) -> IntegratorStats:
        """
        CVODE's counters (the tight run; zero on the fast path)
        """
    @property
    def steps(self) -> int:
        """
        the fast path's steps a period [-] (0 on the CVODE path)
        """
class RollYawChart:
    """
    The roll-yaw class over a grid of registry parameters (CVODE path).
    """
    def __getstate__(self) -> tuple:
        ...
    def __repr__(self) -> str:
        ...
    def __setstate__(self, state: tuple) -> None:
        ...
    @property
    def axes(self) -> list[SweepAxis]:
        """
        SweepAxis list, the first the slowest
        """
    @property
    def classes(self) -> list[int]:
        """
        per cell [-]: 0 stable, 1 neutral, 2 unstable, 3 asymptotically_stable, 4 boundary, -1 no periodic reference
        """
    @property
    def error_estimate(self) -> list[float]:
        """
        per cell monodromy error estimate [-]
        """
    @property
    def path(self) -> str:
        """
        'fast' or 'cvode'
        """
    @property
    def reference(self) -> str:
        """
        'periodic_motion' or 'alpha_zero'
        """
    @property
    def seconds(self) -> float:
        """
        wall time [s]
        """
    @property
    def spectral_radius(self) -> list[float]:
        """
        per cell max |lambda| [-] (NaN where -1)
        """
    @property
    def steps_per_period(self) -> int:
        """
        the fast path's largest grid over the cells [steps per period] (0 on the CVODE path)
        """
def _signal_at_check(n: typing.SupportsInt | typing.SupportsIndex, signum: typing.SupportsInt | typing.SupportsIndex) -> int:
    """
    For tests: raise signal `signum` at the n-th interruption check from now (0: off); returns the checks counted since the previous call [-].
    """
def assess_nonlinear(model: PitchModel, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, orbits: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400, options: IntegratorOptions = ..., predictability: PredictabilityOptions = ..., ensemble: EnsembleOptions = ..., always_ensemble: bool = False) -> NonlinearAssessment:
    """
    simulate_nonlinear's run judged: its Predictability and, when chaotic (or always_ensemble), the NonlinearEnsemble whose distribution replaces the single run's figures.
    """
def attitude_torque(model: PitchModel, curve: MomentCurve | None, t: typing.SupportsFloat | typing.SupportsIndex, state: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[7, 1]"], geometry: typing.Any = None) -> tuple[typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"], typing.Annotated[numpy.typing.NDArray[numpy.float64], "[3, 1]"]]:
    """
    (gravity, aero): the body-axis torques [N m] at t [s] for the state (q_w, q_x, q_y, q_z [-], omega_x, omega_y, omega_z [rad/s]) of simulate_attitude.
    """
def chart_bytes(cells: typing.SupportsInt | typing.SupportsIndex) -> int:
    """
    Memory [bytes] a chart of `cells` cells takes (what the memory budget is checked against).
    """
@typing.overload
def chart_spec(config: Config) -> DipteChartSpec:
    """
    The DipteChartSpec a configuration describes (model, axes, sweep options).
    """
@typing.overload
def chart_spec(config: Config, model: ModelSpec) -> DipteChartSpec:
    """
    The chart of the configuration over `model`, a model_from_config(config) already made.
    """
def check_choice(key: str, name: str, where: str = '') -> str:
    """
    `name` when it is a name of the choice table `key` (choices()); else InputError naming it, `where` it came from and the valid names.
    """
def check_config(config: Config) -> None:
    """
    The checks that span keys (apogee >= perigee, profile loadable, altitudes inside it).
    """
def check_distributions(inputs: collections.abc.Sequence[Distribution], where: str = 'uq', family: str = 'dipte') -> None:
    """
    InputError unless every distribution is valid and no parameter is named twice.
    """
def check_interrupt(what: str) -> None:
    """
    The engine's interruption check, for Python loops that count as long ones (the test hook of _signal_at_check counts it); on a thread without an engine call it does nothing else.
    """
def check_support(base: ModelSpec, inputs: collections.abc.Sequence[Distribution], fixed: collections.abc.Sequence[tuple[str, typing.SupportsFloat | typing.SupportsIndex]] = [], where: str = 'uq') -> None:
    """
    InputError naming the inputs and their ranges' ends unless every corner of the box of the inputs' sampled ranges (fixed: (parameter, value) pairs held) gives a valid model: apogee >= perigee, a rigid body's inertias, finite weights.
    """
def choices() -> dict[str, list[tuple[str, str]]]:
    """
    Every choice table of the engine (dipte/choice.hpp): {key: [(name, description), ...]} in each table's order, the one source of the names that parse, the configuration, the command line and the stubs accept.
    """
def config_choices() -> dict[str, str]:
    """
    The configuration keys whose values are names of a choice table: {'model.forcing': 'forcing', ...}.
    """
def config_keys() -> list[tuple[str, str]]:
    """
    Every configuration key with its description: [(section.key, text)].
    """
def config_profile(config: Config) -> DensityProfile:
    """
    The density profile a configuration names (embedded or loaded from its file).
    """
def config_vehicle(config: Config) -> aero.GeometryVehicle:
    """
    The vehicle file aero.vehicle names, parsed.
    """
@typing.overload
def continue_periodic_motion(spec: ModelSpec, parameter: str, start: typing.SupportsFloat | typing.SupportsIndex, stop: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, *, step: typing.SupportsFloat | typing.SupportsIndex = 0.02, min_step: typing.SupportsFloat | typing.SupportsIndex = 1e-05, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.1, max_points: typing.SupportsInt | typing.SupportsIndex = 400, max_amplitude: typing.SupportsFloat | typing.SupportsIndex = 1.5707963267948966, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-10, fast_options: FastOptions = ...) -> Continuation:
    """
    Pseudo-arclength continuation of the forced periodic motion in a registry parameter that does not change the orbit, from start to stop (its unit), with folds, branch points and period doublings located; steps in scaled units (alpha [rad], alpha' T / (2 pi) [rad], parameter / |stop - start|), max_amplitude [rad] ends the branch.
    """
@typing.overload
def continue_periodic_motion(system: MathieuSystem, parameter: str, start: typing.SupportsFloat | typing.SupportsIndex, stop: typing.SupportsFloat | typing.SupportsIndex, *, nonlinearity: str = 'sine', forcing: typing.SupportsFloat | typing.SupportsIndex = 0.0, harmonic: typing.SupportsInt | typing.SupportsIndex = 1, step: typing.SupportsFloat | typing.SupportsIndex = 0.02, min_step: typing.SupportsFloat | typing.SupportsIndex = 1e-05, max_step: typing.SupportsFloat | typing.SupportsIndex = 0.1, max_points: typing.SupportsInt | typing.SupportsIndex = 400, max_amplitude: typing.SupportsFloat | typing.SupportsIndex = 1.5707963267948966, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-10, fast_options: FastOptions = ...) -> Continuation:
    """
    The same for the forced oscillator of a Mathieu system, alpha'' = -(a - 2 q cos 2t) s(alpha) + forcing cos(2 harmonic t) (T = pi; s = sin for nonlinearity 'sine', the identity for 'linear'), continued in 'a' or 'q' from start to stop.
    """
def default_config_toml() -> str:
    """
    The full default configuration as commented TOML (it parses back to Config()).
    """
def default_margin_span(parameter: str, spec: ModelSpec) -> float:
    """
    The default margin search span of `parameter` at `spec` [the parameter's unit] (the registry's margin_span; InputError for a parameter without one).
    """
def drag_rates_per_orbit(elements: MissionElements, profile: DensityProfile, density_scale: typing.SupportsFloat | typing.SupportsIndex, ballistic_coefficient: typing.SupportsFloat | typing.SupportsIndex, nodes: typing.SupportsInt | typing.SupportsIndex, co_rotating: bool) -> ElementRates:
    """
    Gauss's equations for the drag a_D = -(1/2) rho |v_rel| v_rel B (B = C_D S / m [m^2/kg]; v_rel = v - omega_E z x r when co_rotating, else v) integrated over one frozen orbit by the trapezoid rule at N uniform times from apogee: the change per orbit of each element.
    """
def ellipj(u: numpy.typing.ArrayLike, m: numpy.typing.ArrayLike) -> tuple[typing.Any, typing.Any, typing.Any]:
    """
    (sn, cn, dn) at argument u and parameter m = k^2 in [0, 1), like scipy.special.ellipj.
    """
def ellipk(m: numpy.typing.ArrayLike) -> typing.Any:
    """
    Complete elliptic integral K(m), parameter m = k^2 in [0, 1).
    """
def evaluate_points_dipte(model: ModelSpec, names: collections.abc.Sequence[str], values: numpy.typing.ArrayLike, options: SweepOptions = ..., progress: typing.Any = None) -> dict:
    """
    Floquet analysis of a DiPTE model at a list of points: values of shape (n, len(names)) over registry parameters and 'f107' (solar activity [sfu], 70-250). Returns a dict of NumPy arrays of length n.
    """
def evaluate_points_mathieu(names: collections.abc.Sequence[str], values: numpy.typing.ArrayLike, options: SweepOptions = ..., progress: typing.Any = None) -> dict:
    """
    Mathieu x'' + (a - 2q cos 2t) x = 0 at a list of points over 'a' and 'q' (one left out is 0).
    """
def fast_path_isa() -> str:
    """
    The instruction set the fast path runs on (avx512, avx2 or baseline; DIPTE_SIMD forces one). Results are bit-identical for every variant.
    """
def fit_basis(t: numpy.typing.ArrayLike, y: numpy.typing.ArrayLike, period: typing.SupportsFloat | typing.SupportsIndex, family: typing.Literal['sn', 'cn', 'dn', 'sncn', 'fourier'] = 'sncn', scaling: typing.Literal['periodic', 'paper'] = 'periodic', target: typing.Literal['linear', 'log'] = 'log', harmonics: typing.SupportsInt | typing.SupportsIndex = 20, m: typing.SupportsFloat | typing.SupportsIndex = 0.19404, search_m: bool = True, m_max: typing.SupportsFloat | typing.SupportsIndex = 0.99, progress: typing.Any = None) -> BasisFit:
    """
    Least-squares elliptic-basis fit of samples y(t) over one period T [s] (docs/model.md); progress(done, total) is called after every least-squares solve (the m search makes about 45).
    """
def five_number_summary(sample: numpy.typing.ArrayLike) -> FiveNumberSummary:
    """
    The five-number summary (min, quartiles, median, max) of a sample; quartiles as numpy.quantile's linear.
    """
def flight_path_angle(eccentricity: numpy.typing.ArrayLike, true_anomaly: numpy.typing.ArrayLike) -> typing.Any:
    """
    Flight-path angle gamma [rad] at eccentricity e [-] and true anomaly nu [rad].
    """
def floquet_cvode(system: PeriodicSystem, options: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08) -> FloquetResult:
    """
    Reference path: CVODE integrates both monodromies over one period.
    """
def floquet_fast(system: PeriodicSystem, options: FastOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08) -> FloquetResult:
    """
    Fast path: 6th-order Magnus on a fixed grid, with a Richardson error estimate; UntrustedEstimateWarning when the estimate is not trusted (error_estimate_trusted).
    """
def forcing_acceleration(forcing: typing.Literal['kepler', 'paper', 'none'], eccentricity: numpy.typing.ArrayLike, true_anomaly: numpy.typing.ArrayLike, true_anomaly_rate: numpy.typing.ArrayLike, true_anomaly_accel: numpy.typing.ArrayLike) -> typing.Any:
    """
    theta'' [rad/s^2] of 'kepler', 'paper' or 'none'
    """
def geometry_keys() -> list[str]:
    """
    The configuration keys aero.model = 'geometry' supplies from the vehicle file (refused when given).
    """
def held_out_times(period: typing.SupportsFloat | typing.SupportsIndex, samples: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Midpoints [s] between `samples` uniform sample times over one period [s].
    """
def hill_spectrum(phi: typing.SupportsFloat | typing.SupportsIndex, period: typing.SupportsFloat | typing.SupportsIndex, boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08) -> HillSpectrum:
    """
    Multipliers and class of Hill's equation from phi = tr(Phi_H)/2 [-], period [s] and boundary tolerance [-].
    """
def integrator_options(config: Config) -> IntegratorOptions:
    """
    The CVODE options of a configuration's pitch runs.
    """
def j2_rates_per_orbit(elements: MissionElements) -> ElementRates:
    """
    J2's secular changes per orbit of omega_p and Omega (and dt/dn = T).
    """
def linear_axis(name: str, start: typing.SupportsFloat | typing.SupportsIndex, stop: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex) -> SweepAxis:
    """
    A SweepAxis of n values [the parameter's unit] evenly spaced from start to stop.
    """
def load_config(path: str) -> Config:
    """
    Reads and checks a configuration file (a relative atmosphere.profile is read from the file's folder).
    """
def log_axis(name: str, start: typing.SupportsFloat | typing.SupportsIndex, stop: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex) -> SweepAxis:
    """
    A SweepAxis of n values [the parameter's unit] evenly spaced in log from start to stop (both > 0).
    """
def lyapunov_reduction(model: PitchModel, samples: typing.SupportsInt | typing.SupportsIndex = 504) -> LyapunovReduction:
    """
    Lyapunov's criterion and the paper's reduction for a model, by quadrature on `samples` nodes [-].
    """
def make_pitch_model(spec: ModelSpec) -> PitchModel:
    """
    The spec's PitchModel (its source built over its orbit).
    """
def make_source(orbit: Orbit, profile: DensityProfile, source: typing.Literal['exact', 'fit'] = 'exact', samples: typing.SupportsInt | typing.SupportsIndex = 502, sampling: typing.Literal['uniform', 'paper'] = 'uniform', co_rotating: bool = True) -> CoefficientSource:
    """
    The coefficient source over an orbit.
    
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
        Where `source` or `sampling` is not one of its names.
    """
def mission_options(config: Config, model: ModelSpec) -> MissionOptions:
    """
    The MissionOptions of a configuration's [mission] and [orbit] keys (the geometry's C_D and mass with aero.model = 'geometry').
    """
def model_from_config(config: Config) -> ModelSpec:
    """
    The ModelSpec the configuration describes (checked, profile loaded): the one way a configuration becomes a model.
    """
def nearest_name(word: str, valid: collections.abc.Sequence[str]) -> str:
    """
    The nearest of `valid` to `word` (edit distance with a bonus for a common prefix), as every 'did you mean' of the engine picks it.
    """
def nonlinear_ensemble(model: PitchModel, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, orbits: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400, options: IntegratorOptions = ..., ensemble: EnsembleOptions = ...) -> NonlinearEnsemble:
    """
    simulate_nonlinear over alpha0 + i step and every rtol of `ensemble` (serially), with the distribution of net full turns, max |alpha| and final alpha.
    """
def nonlinear_lyapunov(model: PitchModel, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, orbits: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, options: IntegratorOptions = ...) -> NonlinearLyapunov:
    """
    The finite-time Lyapunov exponent of simulate_nonlinear's run (alpha0 [rad], alpha_rate0 [rad/s], orbits): the variational equation beside the motion, renormalised every orbit.
    """
def nonlinear_predictability(model: PitchModel, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, orbits: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400, options: IntegratorOptions = ..., predictability: PredictabilityOptions = ...) -> Predictability:
    """
    The FTLE, the predictability horizon ln(threshold / uncertainty) / lambda and the separation time of runs at rtol and rtol / ratio.
    """
def orbit_time_grid(period: typing.SupportsFloat | typing.SupportsIndex, orbits: typing.SupportsFloat | typing.SupportsIndex, points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400, max_memory_bytes: typing.SupportsInt | typing.SupportsIndex = 4294967296) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    """
    Output times [s]: points_per_orbit per orbit [-] over `orbits` orbits of period [s]; refused before allocating when the pitch history on them would need more than max_memory_bytes [B].
    """
def parameter(name: str) -> Parameter:
    """
    The registry entry of a parameter by name (InputError with the valid names otherwise).
    """
def parameters() -> list[Parameter]:
    """
    The parameter registry.
    """
def parameters_markdown() -> str:
    """
    The registry as a Markdown table (docs/parameters.md).
    """
def parse_config(text: str, source: str = 'config') -> Config:
    """
    Parses and checks TOML text; `source` names it in messages.
    """
def periodic_motion(model: PitchModel, curve: MomentCurve | None = None, *, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-10, max_iterations: typing.SupportsInt | typing.SupportsIndex = 30, alpha0: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex = 0.0, points: typing.SupportsInt | typing.SupportsIndex = 400, fast: bool = True, fast_options: FastOptions = ..., integrator: IntegratorOptions = ..., forcing_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> PeriodicMotion:
    """
    The T-periodic motion of the model's nonlinear pitch equation (kepler forcing) by Newton shooting on (alpha(0) [rad], alpha'(0) [rad/s]) from (alpha0, alpha_rate0), to tolerance [rad] (see PeriodicMotion.residual), and the Floquet result about it; without a curve C_m = C_ma alpha. fast: sixth-order Gauss-Legendre collocation on a fixed grid (fast_options: theta [rad per step], min_steps, error_estimate: Richardson from the 2h grid, in floquet.error_estimate); False: CVODE with `integrator`. forcing_scale [-]: the forcing terms (-phi_v'', f_g cos 2 alpha, M_q phi_v') times this factor (1: the model).
    """
def plate_moment_curve(cma: typing.SupportsFloat | typing.SupportsIndex) -> MomentCurve:
    """
    C_m = C_ma sin alpha max(cos alpha, 0) over the full circle (every 0.5 deg): a flat plate behind the centre of mass in free-molecular flow; aero.moment_curve = 'plate'.
    """
def read_f107_file(path: str) -> tuple[numpy.typing.NDArray[numpy.float64], numpy.typing.NDArray[numpy.float64]]:
    """
    A table of F10.7 [sfu] against day [d] from a two-column text file: (days, values).
    """
def require_gas_temperature(kelvin: typing.SupportsFloat | typing.SupportsIndex, what: str) -> None:
    """
    InputError '<what> must be finite and within [min_gas_temperature, max_gas_temperature] K' unless the temperature [K] is (the density profile's check).
    """
def require_molar_mass(kg_per_mol: typing.SupportsFloat | typing.SupportsIndex, what: str, holder: str = 'the value') -> None:
    """
    InputError unless the mean molar mass [kg/mol] is finite and within [min_molar_mass, max_molar_mass) (the density profile's check; a value >= 1 adds '(<holder> is in kg/mol, not g/mol)').
    """
def residual_stats(y: numpy.typing.ArrayLike, f: numpy.typing.ArrayLike) -> ResidualStats:
    """
    Residuals of f against y [unit of y].
    """
def roll_yaw_chart(spec: ModelSpec, axes: collections.abc.Sequence[SweepAxis], curve: MomentCurve | None = None, *, reference: typing.Literal['periodic_motion', 'alpha_zero'] = 'periodic_motion', integrator: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, path: typing.Literal['fast', 'cvode'] = 'fast', fast: FastOptions = ..., threads: typing.SupportsInt | typing.SupportsIndex = 0) -> RollYawChart:
    """
    The roll-yaw class at every cell of a grid over registry axes (SweepAxis list): path 'fast' (the default) or 'cvode'; threads 0: OpenMP's default.
    """
def roll_yaw_floquet(model: PitchModel, curve: MomentCurve | None = None, *, reference: typing.Literal['periodic_motion', 'alpha_zero'] = 'periodic_motion', integrator: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, path: typing.Literal['fast', 'cvode'] = 'cvode', fast: FastOptions = ...) -> RollYawResult:
    """
    Roll-yaw Floquet analysis of the model about the reference pitch motion: 'periodic_motion' (the forced periodic pitch, kepler forcing) or 'alpha_zero' (a comparison only); path 'cvode' (the default) or 'fast' (sixth-order Magnus, Richardson's estimate).
    """
def roll_yaw_margin(spec: ModelSpec, parameter: str, span: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, *, reference: typing.Literal['periodic_motion', 'alpha_zero'] = 'periodic_motion', integrator: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-06, max_invariant_step: typing.SupportsFloat | typing.SupportsIndex = 0.1, min_samples: typing.SupportsInt | typing.SupportsIndex = 16) -> RollYawMargin:
    """
    The roll-yaw margin of the spec's design value of a registry parameter within value +- span [its unit]: the nearest value on each side whose roll-yaw class is unstable (for an unstable design: not unstable), each sample roll_yaw_floquet of the spec (reference, integrator, boundary_tolerance as there); a stepped search (at least min_samples per side, the invariants c1, c2 changing by at most max_invariant_step between samples), boundaries bisected to xtol |value| (xtol at 0). curve: C_m(alpha) of the periodic reference (None: C_ma alpha).
    """
def roll_yaw_margin_span(name: str, spec: ModelSpec) -> float:
    """
    The default roll-yaw margin span of a parameter at a spec [its unit]: the registry's margin span, else 0.3 of I_xx or I_zz, 1 for a lateral derivative.
    """
def roll_yaw_matrix_at(model: PitchModel, t: typing.SupportsFloat | typing.SupportsIndex, alpha: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_rate: typing.SupportsFloat | typing.SupportsIndex = 0.0, alpha_accel: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[4, 4]"]:
    """
    A(t) [1/s^2, 1/s] of x' = A x, x = (phi [rad], psi [rad], phi' [rad/s], psi' [rad/s]), of the model at t [s] about the reference pitch alpha [rad], alpha' [rad/s], alpha'' [rad/s^2]: what both paths integrate.
    """
def roll_yaw_points(spec: ModelSpec, names: collections.abc.Sequence[str], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], curve: MomentCurve | None = None, *, reference: typing.Literal['periodic_motion', 'alpha_zero'] = 'periodic_motion', progress: typing.Any = None) -> dict:
    """
    The roll-yaw verdict (roll_yaw_floquet) at each row of values (n, len(names)) [the parameters' units; names: registry parameters and f107]: a dict of 'classes' (codes of the roll-yaw classes, -1 where no periodic reference exists), 'spectral_radius' [-] per orbit (NaN there), 'reference' and 'note' (why the reference is alpha_zero, '' otherwise). curve: C_m(alpha) of the periodic reference.
    """
def roll_yaw_spectrum(monodromy: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[4, 4]"], error_estimate: typing.SupportsFloat | typing.SupportsIndex, boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, invariant_error: typing.SupportsFloat | typing.SupportsIndex = -1.0) -> RollYawSpectrum:
    """
    The roll-yaw class of a 4 x 4 monodromy whose entries are accurate to error_estimate [-] (and whose invariants to invariant_error [-], when >= 0: tau is then 10 times it).
    """
def run_mission(model: ModelSpec, options: MissionOptions = ..., progress: typing.Any = None) -> MissionResult:
    """
    The decay from deployment to re-entry and the Floquet verdict at every orbit (docs/mission.md).
    """
def sample_exact(orbit: Orbit, profile: DensityProfile, times: numpy.typing.ArrayLike, co_rotating: bool = True) -> OrbitSamples:
    """
    Density [kg/m^3], speed through the air [m/s] (|v_rel| with co_rotating, else v) and anomalies [rad] of the orbit at times [s].
    """
def sample_orbit(orbit: Orbit, profile: DensityProfile, samples: typing.SupportsInt | typing.SupportsIndex = 502, sampling: typing.Literal['uniform', 'paper'] = 'uniform', co_rotating: bool = True) -> OrbitSamples:
    """
    `samples` [-] samples of the orbit over one period (times [s], density [kg/m^3], speed through the air [m/s]: |v_rel| with co_rotating, else v); sampling uniform or paper.
    """
def sampled_range(d: Distribution) -> tuple[float, float]:
    """
    (lowest, highest) value a sample of d can take [the parameter's unit].
    """
def simulate_attitude(model: PitchModel, initial: AttitudeInitial, orbits: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400, options: IntegratorOptions = ..., geometry: typing.Any = None) -> AttitudeHistory:
    """
    Integrates the rigid body's attitude (quaternion, Euler's equations) with CVODE from apogee over `orbits` periods under the exact gravity gradient and the model's aerodynamic derivatives, or with geometry (a GeometryCoupling) the panel model's moment at every step (docs/attitude.md).
    """
def simulate_linear(coefficients: collections.abc.Callable, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, times: numpy.typing.ArrayLike, options: IntegratorOptions = ...) -> PitchHistory:
    """
    alpha'' = d alpha' + k alpha + f for a callable coefficients(t) -> (d, k, f) (slow from Python: for tests and small studies).
    """
def simulate_nonlinear(model: PitchModel, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, orbits: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400, options: IntegratorOptions = ...) -> NonlinearPitchHistory:
    """
    Integrates the nonlinear pitch equation with CVODE from apogee (alpha0 [rad], alpha_rate0 [rad/s]) over `orbits` periods; without a curve C_m = C_ma alpha.
    """
def simulate_pitch(model: PitchModel, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, times: numpy.typing.ArrayLike, options: IntegratorOptions = ...) -> PitchHistory:
    """
    Integrates the pitch equation with CVODE from times[0] (alpha0 [rad], alpha_rate0 [rad/s]).
    """
def solar_profile(f107: typing.SupportsFloat | typing.SupportsIndex, interpolation: typing.Literal['pchip', 'linear'] = 'pchip') -> DensityProfile:
    """
    The density profile at F10.7 = f107 [sfu] in [70, 250]: log density interpolated linearly in F10.7 between the embedded low (70), mean (150) and high (250) profiles at their altitudes.
    """
def solve_kepler(mean_anomaly: typing.SupportsFloat | typing.SupportsIndex, eccentricity: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Eccentric anomaly E [rad] solving E - e sin E = M, to full double precision.
    """
def spec_orbit(spec: ModelSpec) -> Orbit:
    """
    The orbit of a ModelSpec.
    """
@typing.overload
def stability_margin(model: PitchModel, parameter: str, span: typing.SupportsFloat | typing.SupportsIndex, *, xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_rotation_step: typing.SupportsFloat | typing.SupportsIndex = 0.05, min_samples: typing.SupportsInt | typing.SupportsIndex = 64, fast: FastOptions = ...) -> StabilityMargin:
    """
    The ends [the parameter's unit] of the band or instability interval holding the design value of a parameter (registry names: cma, damping_sum, inertia, sigma, density_scale, ...; with a ModelSpec also perigee_km and apogee_km; a and q of a MathieuSystem) within value +- span, from the lifted rotation number rho: bisection on rho's band, guaranteed to skip no band where rho is monotone in the parameter, else a search stepping so that rho changes by at most max_rotation_step [half-turns] between samples (at least min_samples of them); boundaries to xtol |value| (xtol at 0). By the fast path (fast: FastOptions). below, above and distance are None where no boundary lies within the span.
    """
@typing.overload
def stability_margin(spec: ModelSpec, parameter: str, span: typing.SupportsFloat | typing.SupportsIndex, *, xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_rotation_step: typing.SupportsFloat | typing.SupportsIndex = 0.05, min_samples: typing.SupportsInt | typing.SupportsIndex = 64, fast: FastOptions = ...) -> StabilityMargin:
    """
    The ends [the parameter's unit] of the band or instability interval holding the design value of a parameter (registry names: cma, damping_sum, inertia, sigma, density_scale, ...; with a ModelSpec also perigee_km and apogee_km; a and q of a MathieuSystem) within value +- span, from the lifted rotation number rho: bisection on rho's band, guaranteed to skip no band where rho is monotone in the parameter, else a search stepping so that rho changes by at most max_rotation_step [half-turns] between samples (at least min_samples of them); boundaries to xtol |value| (xtol at 0). By the fast path (fast: FastOptions). below, above and distance are None where no boundary lies within the span.
    """
@typing.overload
def stability_margin(system: MathieuSystem, parameter: str, span: typing.SupportsFloat | typing.SupportsIndex, *, xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_rotation_step: typing.SupportsFloat | typing.SupportsIndex = 0.05, min_samples: typing.SupportsInt | typing.SupportsIndex = 64, fast: FastOptions = ...) -> StabilityMargin:
    """
    The ends [the parameter's unit] of the band or instability interval holding the design value of a parameter (registry names: cma, damping_sum, inertia, sigma, density_scale, ...; with a ModelSpec also perigee_km and apogee_km; a and q of a MathieuSystem) within value +- span, from the lifted rotation number rho: bisection on rho's band, guaranteed to skip no band where rho is monotone in the parameter, else a search stepping so that rho changes by at most max_rotation_step [half-turns] between samples (at least min_samples of them); boundaries to xtol |value| (xtol at 0). By the fast path (fast: FastOptions). below, above and distance are None where no boundary lies within the span.
    """
def stability_margin_about_motion(spec: ModelSpec, parameter: str, span: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, *, xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_rotation_step: typing.SupportsFloat | typing.SupportsIndex = 0.05, min_samples: typing.SupportsInt | typing.SupportsIndex = 64, tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-10, fast_options: FastOptions = ..., max_amplitude: typing.SupportsFloat | typing.SupportsIndex = 1.5707963267948966) -> StabilityMargin:
    """
    The margin of the spec's design value of a registry parameter about its forced periodic motion (kepler forcing): the motion followed in the parameter by Newton shooting from each neighbour's state (tolerance [rad], fast_options), the band of the rotation number about it deciding; a stepped search (never guaranteed: rho changes by at most max_rotation_step [half-turns] between samples, at least min_samples of them), boundaries to xtol |value|; a side ends where the motion is lost (motion_ends_below / above: a fold, or max |alpha| beyond max_amplitude [rad]). curve: C_m(alpha) (None: C_ma alpha). Without the kepler forcing or a motion at the design value: the margin about alpha = 0, about = 'alpha_zero' and about_note saying why.
    """
@typing.overload
def stable_bands(model: PitchModel, parameter: str, lo: typing.SupportsFloat | typing.SupportsIndex, hi: typing.SupportsFloat | typing.SupportsIndex, *, xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_rotation_step: typing.SupportsFloat | typing.SupportsIndex = 0.05, min_samples: typing.SupportsInt | typing.SupportsIndex = 64, fast: FastOptions = ...) -> StableBands:
    """
    Every stable band of a parameter in [lo, hi] [the parameter's unit], by the same search as stability_margin (boundaries to xtol max(|lo|, |hi|)).
    """
@typing.overload
def stable_bands(spec: ModelSpec, parameter: str, lo: typing.SupportsFloat | typing.SupportsIndex, hi: typing.SupportsFloat | typing.SupportsIndex, *, xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_rotation_step: typing.SupportsFloat | typing.SupportsIndex = 0.05, min_samples: typing.SupportsInt | typing.SupportsIndex = 64, fast: FastOptions = ...) -> StableBands:
    """
    Every stable band of a parameter in [lo, hi] [the parameter's unit], by the same search as stability_margin (boundaries to xtol max(|lo|, |hi|)).
    """
@typing.overload
def stable_bands(system: MathieuSystem, parameter: str, lo: typing.SupportsFloat | typing.SupportsIndex, hi: typing.SupportsFloat | typing.SupportsIndex, *, xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_rotation_step: typing.SupportsFloat | typing.SupportsIndex = 0.05, min_samples: typing.SupportsInt | typing.SupportsIndex = 64, fast: FastOptions = ...) -> StableBands:
    """
    Every stable band of a parameter in [lo, hi] [the parameter's unit], by the same search as stability_margin (boundaries to xtol max(|lo|, |hi|)).
    """
def summarize_pitch(history: PitchHistory, period: typing.SupportsFloat | typing.SupportsIndex, full_cone: typing.SupportsFloat | typing.SupportsIndex, settle_orbits: typing.SupportsInt | typing.SupportsIndex = 5, perigee_window: typing.SupportsFloat | typing.SupportsIndex = 0.1) -> PitchSummary:
    """
    Per-orbit maxima [rad] and the pointing check of a history over orbits of `period` [s]; full_cone [rad], settle_orbits [orbits], perigee_window [-] of the orbit.
    """
def sweep_dipte(spec: DipteChartSpec, progress: typing.Any = None) -> dict:
    """
    Floquet analysis at every cell of a DiPTE chart; progress(done, total) is called about every spec's progress_interval (0.2 s); Ctrl-C stops it. Returns a dict of NumPy arrays and inputs.
    """
def sweep_mathieu(spec: MathieuChartSpec, progress: typing.Any = None) -> dict:
    """
    A Mathieu stability chart: a dict of NumPy arrays and inputs (progress(done, total) is called now and then).
    """
def sweep_options(config: Config) -> SweepOptions:
    """
    The engine options of [sweep] (SweepOptions).
    """
def sweep_system(system: PeriodicSystem, axes: collections.abc.Sequence[SweepAxis], path: typing.Literal['fast', 'cvode'] = 'fast', fast: FastOptions = ..., cvode: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, threads: typing.SupportsInt | typing.SupportsIndex = 0, progress: typing.Any = None) -> dict:
    """
    A chart of any periodic system (tabulated, series, Meissner, a Python subclass) over 'stiffness_scale' (k -> s_k k) and 'damping_scale' (d -> s_d d); both 1 is the system itself.
    """
def uncertain_parameter(name: str, family: str = 'dipte') -> Parameter:
    """
    The parameter an uncertain input may name: a registry parameter or 'f107' (F10.7 [sfu]).
    """
def uncertain_parameter_names(family: str = 'dipte') -> list[str]:
    """
    Names a probability run accepts as uncertain inputs for a family (dipte or mathieu).
    """
def velocity_direction(eccentricity: numpy.typing.ArrayLike, true_anomaly: numpy.typing.ArrayLike) -> typing.Any:
    """
    phi_v = nu - gamma + pi/2 [rad]
    """
def with_parameter(model: PitchModel, parameter: str, value: typing.SupportsFloat | typing.SupportsIndex) -> PitchModel:
    """
    The model with one registry parameter changed (not the orbit's), forcing none.
    """
__version__: str = '0.1.0'
earth_j2: float = 0.00108262668
earth_mu: float = 398600441500000.0
earth_radius: float = 6378136.3
earth_rotation_rate: float = 7.2921159e-05
hill_class_legend: str = 'hill_class: 0 stable, 1 unstable, 2 period doubling, 3 boundary'
mathieu_fast_options: FastOptions
max_gas_temperature: float = 100000.0
max_molar_mass: float = 1.0
min_gas_temperature: float = 1.0
min_molar_mass: float = 0.001
roll_yaw_class_legend: str = 'roll_yaw_class: 0 stable, 1 neutral, 2 unstable, 3 asymptotically stable, 4 boundary, -1 no periodic reference'
