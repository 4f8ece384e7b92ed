"""
dipte's C++ engine (private: use the dipte package)
"""
from __future__ import annotations
import collections.abc
import numpy
import numpy.typing
import typing
from . import aero
__all__: list[str] = ['AeroCoefficients', 'AffineSystem', 'AxisConfig', 'BasisFit', 'BasisOptions', 'BasisSeries', 'Cancelled', 'CoefficientSource', 'Config', 'ConvergenceError', 'DensityProfile', 'DipteChartSpec', 'Distribution', 'Environment', 'Error', 'ExactSource', 'FastOptions', 'FitSource', 'FittedQuantity', 'FloquetResult', 'GridBound', 'HillSpectrum', 'InputError', 'IntegratorOptions', 'IntegratorStats', 'Jacobi', 'LyapunovCoefficients', 'LyapunovReduction', 'MathieuChartSpec', 'MathieuSystem', 'ModelSpec', 'ModelSystem', 'MomentCurve', 'NonlinearPitchHistory', 'Orbit', 'OrbitSamples', 'OrbitState', 'OrbitStates', 'Parameter', 'PeriodicSpline', 'PeriodicSystem', 'PitchCoefficientArrays', 'PitchHistory', 'PitchModel', 'PitchSummary', 'ResidualStats', 'SeriesSystem', 'SolverError', 'StabilityMargin', 'SweepAxis', 'SweepOptions', 'TabulatedSystem', 'UqOptions', 'Vehicle', 'aero', 'chart_bytes', 'chart_spec', 'check_config', 'check_distributions', 'config_keys', 'config_profile', 'default_config_toml', 'earth_mu', 'earth_radius', 'ellipj', 'ellipk', 'evaluate_points_dipte', 'evaluate_points_mathieu', 'fast_path_isa', 'fit_basis', 'flight_path_angle', 'floquet_cvode', 'floquet_fast', 'forcing_acceleration', 'held_out_times', 'hill_class_legend', 'hill_spectrum', 'integrator_options', 'linear_axis', 'load_config', 'log_axis', 'lyapunov_reduction', 'make_pitch_model', 'mathieu_fast_options', 'model_from_config', 'nearest_name', 'orbit_time_grid', 'parameter', 'parameters', 'parameters_markdown', 'parse_config', 'residual_stats', 'sample_exact', 'sample_orbit', 'simulate_linear', 'simulate_nonlinear', 'simulate_pitch', 'solar_profile', 'solve_kepler', 'spec_orbit', 'stability_margin', 'summarize_pitch', 'sweep_dipte', 'sweep_mathieu', 'sweep_options', 'sweep_system', 'uncertain_parameter', 'uncertain_parameter_names', 'velocity_direction', 'with_parameter']
class Error(RuntimeError):
    pass
class InputError(Error, ValueError):
    pass
class SolverError(Error):
    pass
class ConvergenceError(Error):
    pass
class OrbitState:
    """
    Orbit state at one time (SI units).
    """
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
    def eccentricity(self) -> float:
        """
        e [-]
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
    def embedded(name: str = 'mean', interpolation: str = 'pchip') -> DensityProfile:
        """
        Embedded NRLMSISE-00 profile: 'mean' (F10.7 150), 'low' (70), 'high' (250).
        """
    @staticmethod
    def embedded_names() -> list[str]:
        ...
    @staticmethod
    def from_file(path: str, interpolation: str = 'pchip') -> DensityProfile:
        """
        From a two-column text file: altitude [km], density [kg/m^3].
        """
    @staticmethod
    def from_text(text: str, source: str, interpolation: str = 'pchip') -> DensityProfile:
        ...
    def __init__(self, altitude: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], density: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], interpolation: str = 'pchip', source: str = 'arrays') -> None:
        """
        From arrays: altitude [m] strictly increasing, density [kg/m^3] > 0.
        """
    def __repr__(self) -> str:
        ...
    def density(self, altitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        rho [kg/m^3] at altitude [m] (scalar or array); InputError outside the table.
        """
    def density_derivative(self, altitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        d rho/dh [kg/m^4] at altitude [m] (scalar or array).
        """
    def require_covers(self, low: typing.SupportsFloat | typing.SupportsIndex, high: typing.SupportsFloat | typing.SupportsIndex, what: str) -> None:
        ...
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
    def interpolation(self) -> str:
        ...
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
    def provenance(self) -> list[str]:
        """
        the file's '#' comment lines: model, inputs, version
        """
    @property
    def source(self) -> str:
        ...
class Jacobi:
    """
    sn, cn, dn at one argument
    """
    @property
    def cn(self) -> float:
        ...
    @property
    def dn(self) -> float:
        ...
    @property
    def sn(self) -> float:
        ...
class ResidualStats:
    """
    Residuals of an approximation (data space).
    """
    @property
    def max_abs(self) -> float:
        ...
    @property
    def max_rel(self) -> float:
        ...
    @property
    def rms(self) -> float:
        ...
    @property
    def sum_squares(self) -> float:
        """
        S_r = sum (y - f)^2
        """
class BasisSeries:
    """
    A fitted elliptic or Fourier series.
    """
    def __call__(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        ...
    def __init__(self, family: str, scaling: str, target: str, harmonics: typing.SupportsInt | typing.SupportsIndex, m: typing.SupportsFloat | typing.SupportsIndex, period: typing.SupportsFloat | typing.SupportsIndex, coefficients: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> None:
        ...
    def basis_matrix(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, n]"]:
        """
        The design matrix Z at times t [s] (column 0 is the constant).
        """
    def derivatives(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        df/dt at times t [s]
        """
    def second_derivatives(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        d2f/dt2 at times t [s]
        """
    def values(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        f at times t [s]
        """
    @property
    def coefficients(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def columns(self) -> int:
        ...
    @property
    def family(self) -> str:
        ...
    @property
    def harmonics(self) -> int:
        ...
    @property
    def m(self) -> float:
        """
        elliptic parameter m = k^2
        """
    @property
    def period(self) -> float:
        """
        T [s]
        """
    @property
    def quarter_period(self) -> float:
        """
        K(m)
        """
    @property
    def scaling(self) -> str:
        ...
    @property
    def target(self) -> str:
        ...
class BasisFit:
    """
    A basis fit and its diagnostics.
    """
    @property
    def condition_number(self) -> float:
        """
        cond_2(Z)
        """
    @property
    def fits_evaluated(self) -> int:
        ...
    @property
    def periodicity_defect(self) -> float:
        """
        |f(T) - f(0)|
        """
    @property
    def periodicity_defect_rate(self) -> float:
        """
        |f'(T) - f'(0)|
        """
    @property
    def rank(self) -> int:
        ...
    @property
    def samples(self) -> ResidualStats:
        """
        residuals at the fitting samples
        """
    @property
    def series(self) -> BasisSeries:
        ...
    @property
    def target_sum_squares(self) -> float:
        ...
class PeriodicSpline:
    """
    Periodic cubic spline (baseline).
    """
    def __call__(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        ...
    def __init__(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], y: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], period: typing.SupportsFloat | typing.SupportsIndex, target: str = 'log') -> None:
        ...
    def derivatives(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        df/dt at times t [s]
        """
    def second_derivatives(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        """
        d2f/dt2 at times t [s]
        """
    def values(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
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
        ...
class OrbitSamples:
    """
    Samples over one orbit (SI).
    """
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
        [m/s]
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
    def __init__(self, family: str = 'sncn', scaling: str = 'periodic', target: str = 'log', harmonics: typing.SupportsInt | typing.SupportsIndex = 20, m: typing.SupportsFloat | typing.SupportsIndex = 0.19404, search_m: bool = True, m_max: typing.SupportsFloat | typing.SupportsIndex = 0.99) -> None:
        ...
    @property
    def family(self) -> str:
        ...
    @property
    def harmonics(self) -> int:
        ...
    @property
    def m(self) -> float:
        ...
    @property
    def m_max(self) -> float:
        ...
    @property
    def scaling(self) -> str:
        ...
    @property
    def search_m(self) -> bool:
        ...
    @property
    def target(self) -> str:
        ...
class Environment:
    """
    rho, v, nu and their rates at one time (SI).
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
    def speed(self) -> float:
        """
        [m/s]
        """
    @property
    def speed_rate(self) -> float:
        """
        [m/s^2]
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
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> Environment:
        """
        Environment at t [s] after apogee
        """
    @property
    def name(self) -> str:
        ...
    @property
    def orbit(self) -> Orbit:
        ...
class ExactSource(CoefficientSource):
    """
    Kepler's orbit plus the interpolated density profile.
    """
    def __init__(self, orbit: Orbit, profile: DensityProfile) -> None:
        ...
    @property
    def profile(self) -> DensityProfile:
        ...
class FittedQuantity:
    """
    A fit and its held-out residuals.
    """
    @property
    def fit(self) -> BasisFit:
        ...
    @property
    def held_out(self) -> ResidualStats:
        ...
class FitSource(CoefficientSource):
    """
    Elliptic-basis series of rho(t), v(t) and nu(t) - M(t).
    """
    def __init__(self, orbit: Orbit, profile: DensityProfile, samples: typing.SupportsInt | typing.SupportsIndex = 502, sampling: str = 'uniform', density: BasisOptions = ..., speed: BasisOptions = ..., equation_of_centre: BasisOptions = ...) -> None:
        ...
    @property
    def density(self) -> FittedQuantity:
        ...
    @property
    def equation_of_centre(self) -> FittedQuantity:
        ...
    @property
    def held_out(self) -> OrbitSamples:
        ...
    @property
    def samples(self) -> OrbitSamples:
        ...
    @property
    def speed(self) -> FittedQuantity:
        ...
class Vehicle:
    """
    S_ref [m^2], l_ref [m], J = I_yy [kg m^2] and the inertias I_xx, I_zz [kg m^2] (body x along the flow, y the pitch axis); DiPTE defaults.
    """
    def __init__(self, reference_area: typing.SupportsFloat | typing.SupportsIndex = 0.01, reference_length: typing.SupportsFloat | typing.SupportsIndex = 0.1, inertia: typing.SupportsFloat | typing.SupportsIndex = 0.042, inertia_xx: typing.SupportsFloat | typing.SupportsIndex = 0.006666666666666667, inertia_zz: typing.SupportsFloat | typing.SupportsIndex = 0.042) -> None:
        ...
    def __repr__(self) -> str:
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
    C_mq, C_madot, C_ma [-]; DiPTE defaults.
    """
    def __init__(self, cmq: typing.SupportsFloat | typing.SupportsIndex = -10.0, cmadot: typing.SupportsFloat | typing.SupportsIndex = 0.0, cma: typing.SupportsFloat | typing.SupportsIndex = -1.635) -> None:
        ...
    def __repr__(self) -> str:
        ...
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
    def damping_sum(self) -> float:
        """
        w = C_mq + C_madot [-]
        """
class PitchCoefficientArrays:
    """
    Pitch-equation coefficients at many times.
    """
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
    def __init__(self, source: CoefficientSource, vehicle: Vehicle = ..., coefficients: AeroCoefficients = ..., forcing: str = 'kepler', rate_coupling: bool = False, gravity_gradient: bool = True, density_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0) -> None:
        ...
    def __repr__(self) -> str:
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
        ...
    @property
    def density_scale(self) -> float:
        """
        rho -> density_scale rho [-]
        """
    @property
    def forcing(self) -> str:
        ...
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
        ...
    @property
    def source(self) -> CoefficientSource:
        ...
    @property
    def vehicle(self) -> Vehicle:
        ...
class IntegratorOptions:
    """
    CVODE method, tolerances, step budget.
    """
    def __init__(self, method: str = 'adams', rtol: typing.SupportsFloat | typing.SupportsIndex = 1e-10, atol: typing.SupportsFloat | typing.SupportsIndex = 1e-12, max_steps: typing.SupportsInt | typing.SupportsIndex = 100000) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def atol(self) -> float:
        ...
    @property
    def max_steps(self) -> int:
        ...
    @property
    def method(self) -> str:
        ...
    @property
    def rtol(self) -> float:
        ...
class IntegratorStats:
    """
    CVODE's counters.
    """
    @property
    def error_test_failures(self) -> int:
        ...
    @property
    def nonlinear_convergence_failures(self) -> int:
        ...
    @property
    def nonlinear_iterations(self) -> int:
        ...
    @property
    def rhs_evaluations(self) -> int:
        ...
    @property
    def steps(self) -> int:
        ...
class PitchHistory:
    """
    alpha(t) [rad] and alpha'(t) [rad/s] on the time grid [s].
    """
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def alpha_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def stats(self) -> IntegratorStats:
        ...
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
class PitchSummary:
    """
    Per-orbit maxima [rad] and the pointing check.
    """
    @property
    def max_abs_alpha_at_perigee(self) -> list[float]:
        ...
    @property
    def max_abs_alpha_per_orbit(self) -> list[float]:
        ...
    @property
    def pointing_limit(self) -> float:
        ...
    @property
    def pointing_margin(self) -> float:
        ...
    @property
    def pointing_met(self) -> bool:
        ...
    @property
    def settling_time(self) -> float:
        ...
    @property
    def steady_max_abs_alpha(self) -> float:
        ...
class ModelSpec:
    """
    Everything that defines a DiPTE model: orbit altitudes [km], profile, coefficient source, vehicle, coefficients and the torques included. Read and change parameters by registry name with get/set.
    """
    def __init__(self, apogee_km: typing.SupportsFloat | typing.SupportsIndex = 700.0, perigee_km: typing.SupportsFloat | typing.SupportsIndex = 200.0, profile: DensityProfile = ..., source: str = 'exact', vehicle: Vehicle = ..., coefficients: AeroCoefficients = ..., forcing: str = 'kepler', rate_coupling: bool = False, gravity_gradient: bool = True, density_scale: typing.SupportsFloat | typing.SupportsIndex = 1.0, fit_samples: typing.SupportsInt | typing.SupportsIndex = 502, fit_sampling: str = 'uniform') -> None:
        ...
    def __repr__(self) -> str:
        ...
    def get(self, name: str) -> float:
        """
        A registry parameter's value (in its unit: see parameters()).
        """
    def with_options(self, forcing: str | None = None, gravity_gradient: bool | None = None, source: str | None = None, profile: DensityProfile | None = None, fit_sampling: str | None = None) -> ModelSpec:
        """
        A copy with the forcing ('kepler', 'paper', 'none'), the gravity gradient, the source ('exact', 'fit'), the density profile or the fit's sampling ('uniform', 'paper') changed.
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
    def coefficients(self) -> AeroCoefficients:
        ...
    @property
    def density_scale(self) -> float:
        """
        [-]
        """
    @property
    def fit_samples(self) -> int:
        ...
    @property
    def fit_sampling(self) -> str:
        ...
    @property
    def forcing(self) -> str:
        ...
    @property
    def gravity_gradient(self) -> bool:
        ...
    @property
    def perigee_km(self) -> float:
        """
        [km]
        """
    @property
    def profile(self) -> DensityProfile:
        ...
    @property
    def rate_coupling(self) -> bool:
        ...
    @property
    def source(self) -> str:
        ...
    @property
    def vehicle(self) -> Vehicle:
        ...
class Parameter:
    """
    One entry of the parameter registry.
    """
    def __repr__(self) -> str:
        ...
    @property
    def config_key(self) -> str:
        """
        'section.key', or '' when derived
        """
    @property
    def default(self) -> float:
        ...
    @property
    def description(self) -> str:
        ...
    @property
    def high(self) -> float:
        ...
    @property
    def high_open(self) -> bool:
        ...
    @property
    def label(self) -> str:
        """
        'C_ma [-]' style plot label
        """
    @property
    def low(self) -> float:
        ...
    @property
    def low_open(self) -> bool:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def range_text(self) -> str:
        ...
    @property
    def retabulates(self) -> bool:
        ...
    @property
    def symbol(self) -> str:
        ...
    @property
    def unit(self) -> str:
        ...
class PeriodicSystem:
    """
    T-periodic d(t) [1/s], d'(t) [1/s^2], k(t) [1/s^2] for Floquet analysis. Subclass it in Python with period (property), at(t) -> (d, d_rate, k) and name (property).
    """
    def __init__(self) -> None:
        ...
    def at(self, t: typing.SupportsFloat | typing.SupportsIndex) -> tuple[float, float, float]:
        """
        (d [1/s], d' [1/s^2], k [1/s^2]) at t
        """
    def hill(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        b(t) = -k + d'/2 - d^2/4
        """
    @property
    def breakpoints(self) -> list[float]:
        """
        times in [0, T) where d, d' or k may jump or lose smoothness (a subclass may define them as a property or method): the fast path puts a grid node at each
        """
    @property
    def name(self) -> str:
        ...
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
    def forcing(self, t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
        """
        the forcing f(t) [rad/s^2]
        """
class ModelSystem(AffineSystem):
    """
    The DiPTE pitch model's homogeneous equation as a periodic system.
    """
    def __init__(self, model: PitchModel) -> None:
        ...
    @property
    def model(self) -> PitchModel:
        ...
class MathieuSystem(PeriodicSystem):
    """
    x'' + (a - 2 q cos 2t) x = 0, T = pi
    """
    def __init__(self, a: typing.SupportsFloat | typing.SupportsIndex, q: typing.SupportsFloat | typing.SupportsIndex) -> None:
        ...
    @property
    def a(self) -> float:
        ...
    @property
    def q(self) -> float:
        ...
class TabulatedSystem(PeriodicSystem):
    """
    d and k sampled over one period, periodic cubic splines
    """
    def __init__(self, t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], damping: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], stiffness: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], period: typing.SupportsFloat | typing.SupportsIndex, periodicity_tolerance: typing.SupportsFloat | typing.SupportsIndex = 0.5) -> None:
        ...
class SeriesSystem(PeriodicSystem):
    def __init__(self, damping: BasisSeries, stiffness: BasisSeries) -> None:
        ...
class HillSpectrum:
    def __repr__(self) -> str:
        ...
    @property
    def classification(self) -> str:
        ...
    @property
    def exponent(self) -> float:
        """
        arccosh(|phi|)/T (unstable only)
        """
    @property
    def multipliers(self) -> list[complex]:
        ...
    @property
    def rotation_number(self) -> float:
        """
        per period (stable only)
        """
    @property
    def spectral_radius(self) -> float:
        ...
class FloquetResult:
    """
    Both monodromies and every check (docs/model.md).
    """
    def __repr__(self) -> str:
        ...
    @property
    def asymptotically_stable(self) -> bool:
        ...
    @property
    def damped_det_error(self) -> float:
        ...
    @property
    def damped_monodromy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @property
    def damped_multiplier_error(self) -> float:
        ...
    @property
    def damped_multipliers(self) -> list[complex]:
        ...
    @property
    def damped_spectral_radius(self) -> float:
        ...
    @property
    def damping_integral(self) -> float:
        ...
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
        ...
    @property
    def hill_det_error(self) -> float:
        ...
    @property
    def hill_monodromy(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[2, 2]"]:
        ...
    @property
    def period(self) -> float:
        ...
    @property
    def phi(self) -> float:
        """
        tr(Phi_H)/2
        """
    @property
    def stats(self) -> IntegratorStats:
        ...
class FastOptions:
    """
    Fast-path (Magnus) step grid options.
    """
    def __init__(self, theta: typing.SupportsFloat | typing.SupportsIndex = 0.05, min_steps: typing.SupportsInt | typing.SupportsIndex = 1000, error_estimate: bool = True) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def error_estimate(self) -> bool:
        """
        Richardson estimate of |delta phi| on
        """
    @property
    def min_steps(self) -> int:
        """
        at least this many steps per period
        """
    @property
    def theta(self) -> float:
        """
        max phase advance per step [rad]
        """
class StabilityMargin:
    """
    The nearest Hill boundary |phi| = 1 below and above a design value (None where none lies within the searched span).
    """
    def __repr__(self) -> str:
        ...
    @property
    def above(self) -> float | None:
        ...
    @property
    def below(self) -> float | None:
        ...
    @property
    def distance(self) -> float | None:
        ...
    @property
    def parameter(self) -> str:
        ...
    @property
    def phi_at_above(self) -> float | None:
        ...
    @property
    def phi_at_below(self) -> float | None:
        ...
    @property
    def span(self) -> float:
        ...
    @property
    def value(self) -> float:
        ...
class Cancelled(Error):
    pass
class SweepAxis:
    """
    A chart axis: parameter name and values.
    """
    def __init__(self, name: str, values: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def values(self) -> list[float]:
        ...
class GridBound:
    """
    The step grid's bound of one group of points: key (the re-tabulating parameters' values) and bound (max |w_b[j]| over the group's points); docs/distributed.md.
    """
    def __init__(self, key: collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], bound: typing.Annotated[collections.abc.Sequence[typing.SupportsFloat | typing.SupportsIndex], "FixedSize(10)"]) -> None:
        ...
    def __repr__(self) -> str:
        ...
    @property
    def bound(self) -> typing.Annotated[list[float], "FixedSize(10)"]:
        ...
    @property
    def key(self) -> list[float]:
        ...
class SweepOptions:
    """
    How charts and point lists are computed (the [sweep] options).
    """
    def __init__(self, path: str = 'fast', fast: FastOptions = ..., cvode: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, max_memory_bytes: typing.SupportsInt | typing.SupportsIndex = 4294967296, threads: typing.SupportsInt | typing.SupportsIndex = 0, progress_interval: typing.SupportsFloat | typing.SupportsIndex = 0.2, grid_bounds: collections.abc.Sequence[GridBound] = [], bounds_only: bool = False) -> None:
        ...
    @property
    def boundary_tolerance(self) -> float:
        ...
    @property
    def bounds_only(self) -> bool:
        ...
    @property
    def cvode(self) -> IntegratorOptions:
        ...
    @property
    def fast(self) -> FastOptions:
        ...
    @property
    def grid_bounds(self) -> list[GridBound]:
        ...
    @property
    def max_memory_bytes(self) -> int:
        ...
    @property
    def path(self) -> str:
        ...
    @property
    def progress_interval(self) -> float:
        ...
    @property
    def threads(self) -> int:
        ...
class DipteChartSpec:
    """
    A DiPTE stability chart: a ModelSpec, axes and the sweep options.
    """
    def __init__(self, axes: collections.abc.Sequence[SweepAxis] = ..., model: ModelSpec | None = None, path: str = 'fast', fast: FastOptions = ..., cvode: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, max_memory_bytes: typing.SupportsInt | typing.SupportsIndex = 4294967296, threads: typing.SupportsInt | typing.SupportsIndex = 0, progress_interval: typing.SupportsFloat | typing.SupportsIndex = 0.2) -> None:
        ...
    @property
    def axes(self) -> list[SweepAxis]:
        """
        the chart's axes (a list of SweepAxis; assigning copies)
        """
    @axes.setter
    def axes(self, arg0: collections.abc.Sequence[SweepAxis]) -> None:
        ...
    @property
    def model(self) -> ModelSpec:
        """
        the ModelSpec (assigning copies)
        """
    @model.setter
    def model(self, arg0: ModelSpec) -> None:
        ...
    @property
    def options(self) -> SweepOptions:
        """
        the SweepOptions (assigning copies)
        """
    @options.setter
    def options(self, arg0: SweepOptions) -> None:
        ...
    @property
    def threads(self) -> int:
        ...
class MathieuChartSpec:
    """
    A chart of x'' + (a - 2q cos 2t) x = 0.
    """
    def __init__(self, axes: collections.abc.Sequence[SweepAxis] = ..., path: str = 'fast', fast: FastOptions = ..., cvode: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, threads: typing.SupportsInt | typing.SupportsIndex = 0) -> None:
        ...
class LyapunovCoefficients:
    """
    I1, I2, k1, k2, k3 by one quadrature.
    """
    @property
    def I1(self) -> float:
        ...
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
        ...
    @property
    def k2(self) -> float:
        ...
    @property
    def k3(self) -> float:
        ...
class LyapunovReduction:
    """
    Lyapunov's criterion and the paper's reduction.
    """
    @property
    def adaptive(self) -> LyapunovCoefficients:
        ...
    @property
    def admissible(self) -> bool:
        ...
    @property
    def boole(self) -> LyapunovCoefficients:
        ...
    @property
    def cma(self) -> float:
        ...
    @property
    def cma_high(self) -> float:
        ...
    @property
    def cma_low(self) -> float:
        ...
    @property
    def damping_sum(self) -> float:
        ...
    @property
    def discriminant(self) -> float:
        ...
    @property
    def hill_integral(self) -> float:
        ...
    @property
    def hypothesis_holds(self) -> bool:
        ...
    @property
    def lyapunov_number(self) -> float:
        ...
    @property
    def lyapunov_stable(self) -> bool:
        ...
    @property
    def min_hill(self) -> float:
        ...
    @property
    def period(self) -> float:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def trapezoid(self) -> LyapunovCoefficients:
        ...
    @property
    def w1(self) -> float:
        ...
    @property
    def w2(self) -> float:
        ...
class Distribution:
    """
    One uncertain input: a parameter (registry name or 'f107') and its distribution (uniform: low, high; normal: mean, std; lognormal: median, log_std; truncated_normal: mean, std, low, high), in the parameter's unit. Checked against its valid range.
    """
    def __init__(self, name: str, distribution: str, low: typing.SupportsFloat | typing.SupportsIndex = ..., high: typing.SupportsFloat | typing.SupportsIndex = ..., mean: typing.SupportsFloat | typing.SupportsIndex = ..., std: typing.SupportsFloat | typing.SupportsIndex = ..., median: typing.SupportsFloat | typing.SupportsIndex = ..., log_std: typing.SupportsFloat | typing.SupportsIndex = ..., family: str = 'dipte') -> None:
        """
        family 'dipte' (registry parameters and 'f107') or 'mathieu' ('a', 'q') names what may be uncertain
        """
    def __repr__(self) -> str:
        ...
    @property
    def distribution(self) -> str:
        ...
    @property
    def high(self) -> float:
        ...
    @property
    def log_std(self) -> float:
        ...
    @property
    def low(self) -> float:
        ...
    @property
    def mean(self) -> float:
        ...
    @property
    def median(self) -> float:
        ...
    @property
    def name(self) -> str:
        ...
    @property
    def std(self) -> float:
        ...
class UqOptions:
    """
    How a probability run samples (see dipte.uq).
    """
    def __init__(self, method: str = 'sobol', samples: typing.SupportsInt | typing.SupportsIndex = 4096, scramblings: typing.SupportsInt | typing.SupportsIndex = 16, seed: typing.SupportsInt | typing.SupportsIndex = 20261215, indices: bool = True, confidence: typing.SupportsFloat | typing.SupportsIndex = 0.95, nearest: typing.SupportsInt | typing.SupportsIndex = 10) -> None:
        ...
    @property
    def confidence(self) -> float:
        ...
    @property
    def indices(self) -> bool:
        ...
    @property
    def method(self) -> str:
        ...
    @property
    def nearest(self) -> int:
        ...
    @property
    def samples(self) -> int:
        ...
    @property
    def scramblings(self) -> int:
        ...
    @property
    def seed(self) -> int:
        ...
class AxisConfig:
    """
    One [[sweep.axes]] entry.
    """
    @property
    def name(self) -> str:
        ...
    @property
    def num(self) -> int:
        ...
    @property
    def scale(self) -> str:
        ...
    @property
    def start(self) -> float:
        ...
    @property
    def stop(self) -> float:
        ...
class Config:
    """
    A validated dipte configuration (the TOML schema of dipte_sweep).
    """
    def __init__(self) -> None:
        ...
    def __repr__(self) -> str:
        ...
    def override(self, assignment: str) -> Config:
        """
        A copy with one 'section.key=value' override applied.
        """
    def to_toml(self) -> str:
        ...
    @property
    def alpha0_deg(self) -> float:
        ...
    @property
    def alpha_rate0_deg_s(self) -> float:
        ...
    @property
    def apogee_km(self) -> float:
        """
        [km]
        """
    @property
    def atol(self) -> float:
        ...
    @property
    def axes(self) -> list[AxisConfig]:
        ...
    @property
    def boundary_tolerance(self) -> float:
        ...
    @property
    def coefficients(self) -> AeroCoefficients:
        ...
    @property
    def csv(self) -> str:
        ...
    @property
    def cvode_atol(self) -> float:
        ...
    @property
    def cvode_rtol(self) -> float:
        ...
    @property
    def density_scale(self) -> float:
        """
        [-]
        """
    @property
    def fast(self) -> FastOptions:
        ...
    @property
    def fit_samples(self) -> int:
        ...
    @property
    def fit_sampling(self) -> str:
        ...
    @property
    def forcing(self) -> str:
        ...
    @property
    def full_cone_deg(self) -> float:
        ...
    @property
    def gravity_gradient(self) -> bool:
        ...
    @property
    def interpolation(self) -> str:
        ...
    @property
    def max_memory_mb(self) -> float:
        ...
    @property
    def method(self) -> str:
        ...
    @property
    def npz(self) -> str:
        ...
    @property
    def orbits(self) -> float:
        ...
    @property
    def path(self) -> str:
        ...
    @property
    def perigee_km(self) -> float:
        """
        [km]
        """
    @property
    def points_per_orbit(self) -> int:
        ...
    @property
    def profile(self) -> str:
        ...
    @property
    def rate_coupling(self) -> bool:
        ...
    @property
    def rtol(self) -> float:
        ...
    @property
    def source(self) -> str:
        ...
    @property
    def threads(self) -> int:
        ...
    @property
    def uq_inputs(self) -> list[Distribution]:
        """
        [[uq.inputs]]: the uncertain inputs (Distribution list)
        """
    @property
    def uq_npz(self) -> str:
        ...
    @property
    def uq_options(self) -> UqOptions:
        """
        [uq]'s sampling options, checked (UqOptions)
        """
    @property
    def uq_summary(self) -> str:
        ...
    @property
    def vehicle(self) -> Vehicle:
        ...
class MomentCurve:
    """
    C_m(alpha) over the full circle (alpha [rad] from -pi to +pi, C_m [-]), interpolated by a periodic cubic spline (docs/model.md).
    """
    def __init__(self, alpha: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], moment: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> None:
        ...
    def __repr__(self) -> str:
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
    def __repr__(self) -> str:
        ...
    @property
    def alpha(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
    @property
    def alpha_rate(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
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
        ...
    @property
    def time(self) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
        ...
def chart_bytes(cells: typing.SupportsInt | typing.SupportsIndex) -> int:
    ...
def chart_spec(config: Config) -> DipteChartSpec:
    ...
def check_config(config: Config) -> None:
    """
    The checks that span keys (apogee >= perigee, profile loadable, altitudes inside it).
    """
def check_distributions(inputs: collections.abc.Sequence[Distribution], where: str = 'uq', family: str = 'dipte') -> None:
    """
    InputError unless every distribution is valid and no parameter is named twice.
    """
def config_keys() -> list[tuple[str, str]]:
    ...
def config_profile(config: Config) -> DensityProfile:
    ...
def default_config_toml() -> str:
    ...
def ellipj(u: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> tuple[typing.Any, typing.Any, typing.Any]:
    """
    (sn, cn, dn) at argument u and parameter m = k^2 in [0, 1), like scipy.special.ellipj.
    """
def ellipk(m: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    Complete elliptic integral K(m), parameter m = k^2 in [0, 1).
    """
def evaluate_points_dipte(model: ModelSpec, names: collections.abc.Sequence[str], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], options: SweepOptions = ..., progress: typing.Any = None) -> dict:
    """
    Floquet analysis of a DiPTE model at a list of points: values of shape (n, len(names)) over registry parameters and 'f107' (solar activity [sfu], 70-250). Returns a dict of NumPy arrays of length n.
    """
def evaluate_points_mathieu(names: collections.abc.Sequence[str], values: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], options: SweepOptions = ..., progress: typing.Any = None) -> dict:
    """
    Mathieu x'' + (a - 2q cos 2t) x = 0 at a list of points over 'a' and 'q' (one left out is 0).
    """
def fast_path_isa() -> str:
    """
    The instruction set the fast path runs on (avx512, avx2 or baseline; DIPTE_SIMD forces one). Results are bit-identical for every variant.
    """
def fit_basis(t: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], y: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], period: typing.SupportsFloat | typing.SupportsIndex, family: str = 'sncn', scaling: str = 'periodic', target: str = 'log', harmonics: typing.SupportsInt | typing.SupportsIndex = 20, m: typing.SupportsFloat | typing.SupportsIndex = 0.19404, search_m: bool = True, m_max: typing.SupportsFloat | typing.SupportsIndex = 0.99) -> BasisFit:
    """
    Least-squares elliptic-basis fit of samples y(t) over one period T [s] (docs/model.md).
    """
def flight_path_angle(eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], true_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    ...
def floquet_cvode(system: PeriodicSystem, options: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08) -> FloquetResult:
    """
    Reference path: CVODE integrates both monodromies over one period.
    """
def floquet_fast(system: PeriodicSystem, options: FastOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08) -> FloquetResult:
    """
    Fast path: 4th-order Magnus on a fixed grid, with a Richardson error estimate.
    """
def forcing_acceleration(forcing: str, eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], true_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], true_anomaly_rate: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], true_anomaly_accel: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    theta'' [rad/s^2] of 'kepler', 'paper' or 'none'
    """
def held_out_times(period: typing.SupportsFloat | typing.SupportsIndex, samples: typing.SupportsInt | typing.SupportsIndex) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    ...
def hill_spectrum(phi: typing.SupportsFloat | typing.SupportsIndex, period: typing.SupportsFloat | typing.SupportsIndex, boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08) -> HillSpectrum:
    ...
def integrator_options(config: Config) -> IntegratorOptions:
    ...
def linear_axis(name: str, start: typing.SupportsFloat | typing.SupportsIndex, stop: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex) -> SweepAxis:
    ...
def load_config(path: str) -> Config:
    ...
def log_axis(name: str, start: typing.SupportsFloat | typing.SupportsIndex, stop: typing.SupportsFloat | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex) -> SweepAxis:
    ...
def lyapunov_reduction(model: PitchModel, samples: typing.SupportsInt | typing.SupportsIndex = 504) -> LyapunovReduction:
    ...
def make_pitch_model(spec: ModelSpec) -> PitchModel:
    """
    The spec's PitchModel (its source built over its orbit).
    """
def model_from_config(config: Config) -> ModelSpec:
    """
    The ModelSpec the configuration describes (checked, profile loaded): the one way a configuration becomes a model.
    """
def nearest_name(word: str, valid: collections.abc.Sequence[str]) -> str:
    """
    The nearest of `valid` to `word` (edit distance with a bonus for a common prefix), as every 'did you mean' of the engine picks it.
    """
def orbit_time_grid(period: typing.SupportsFloat | typing.SupportsIndex, orbits: typing.SupportsFloat | typing.SupportsIndex, points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400) -> typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]:
    ...
def parameter(name: str) -> Parameter:
    ...
def parameters() -> list[Parameter]:
    """
    The parameter registry.
    """
def parameters_markdown() -> str:
    """
    The registry as a Markdown table (docs/parameters.md).
    """
def parse_config(text: str, source: str = 'config') -> Config:
    ...
def residual_stats(y: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"], f: typing.Annotated[numpy.typing.ArrayLike, numpy.float64, "[m, 1]"]) -> ResidualStats:
    ...
def sample_exact(orbit: Orbit, profile: DensityProfile, times: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"]) -> OrbitSamples:
    ...
def sample_orbit(orbit: Orbit, profile: DensityProfile, samples: typing.SupportsInt | typing.SupportsIndex = 502, sampling: str = 'uniform') -> OrbitSamples:
    ...
def simulate_linear(coefficients: collections.abc.Callable, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, times: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], options: IntegratorOptions = ...) -> PitchHistory:
    """
    alpha'' = d alpha' + k alpha + f for a callable coefficients(t) -> (d, k, f) (slow from Python: for tests and small studies).
    """
def simulate_nonlinear(model: PitchModel, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, orbits: typing.SupportsFloat | typing.SupportsIndex, curve: MomentCurve | None = None, points_per_orbit: typing.SupportsInt | typing.SupportsIndex = 400, options: IntegratorOptions = ...) -> NonlinearPitchHistory:
    """
    Integrates the nonlinear pitch equation with CVODE from apogee (alpha0 [rad], alpha_rate0 [rad/s]) over `orbits` periods; without a curve C_m = C_ma alpha.
    """
def simulate_pitch(model: PitchModel, alpha0: typing.SupportsFloat | typing.SupportsIndex, alpha_rate0: typing.SupportsFloat | typing.SupportsIndex, times: typing.Annotated[numpy.typing.NDArray[numpy.float64], "[m, 1]"], options: IntegratorOptions = ...) -> PitchHistory:
    """
    Integrates the pitch equation with CVODE from times[0] (alpha0 [rad], alpha_rate0 [rad/s]).
    """
def solar_profile(f107: typing.SupportsFloat | typing.SupportsIndex, interpolation: str = 'pchip') -> DensityProfile:
    """
    The density profile at F10.7 = f107 [sfu] in [70, 250]: log density interpolated linearly in F10.7 between the embedded low (70), mean (150) and high (250) profiles at their altitudes.
    """
def solve_kepler(mean_anomaly: typing.SupportsFloat | typing.SupportsIndex, eccentricity: typing.SupportsFloat | typing.SupportsIndex) -> float:
    """
    Eccentric anomaly E [rad] solving E - e sin E = M, to full double precision.
    """
def spec_orbit(spec: ModelSpec) -> Orbit:
    ...
@typing.overload
def stability_margin(model: PitchModel, parameter: str, span: typing.SupportsFloat | typing.SupportsIndex, steps: typing.SupportsInt | typing.SupportsIndex = 200, fast: FastOptions = ..., xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> StabilityMargin:
    """
    Scans a registry parameter (cma, damping_sum, inertia, sigma, density_scale, ...; with a ModelSpec also perigee_km and apogee_km) over value +- span for the first sign change of |phi| - 1 on each side and bisects it to xtol |value| (xtol at 0), by the fast path (default FastOptions(0.05, 1000, error_estimate=False)); one step grid and table serve every evaluation unless the parameter moves the orbit. below, above and distance are None where no boundary lies within the span.
    """
@typing.overload
def stability_margin(spec: ModelSpec, parameter: str, span: typing.SupportsFloat | typing.SupportsIndex, steps: typing.SupportsInt | typing.SupportsIndex = 200, fast: FastOptions = ..., xtol: typing.SupportsFloat | typing.SupportsIndex = 1e-12) -> StabilityMargin:
    """
    Scans a registry parameter (cma, damping_sum, inertia, sigma, density_scale, ...; with a ModelSpec also perigee_km and apogee_km) over value +- span for the first sign change of |phi| - 1 on each side and bisects it to xtol |value| (xtol at 0), by the fast path (default FastOptions(0.05, 1000, error_estimate=False)); one step grid and table serve every evaluation unless the parameter moves the orbit. below, above and distance are None where no boundary lies within the span.
    """
def summarize_pitch(history: PitchHistory, period: typing.SupportsFloat | typing.SupportsIndex, full_cone: typing.SupportsFloat | typing.SupportsIndex, settle_orbits: typing.SupportsInt | typing.SupportsIndex = 5, perigee_window: typing.SupportsFloat | typing.SupportsIndex = 0.1) -> PitchSummary:
    ...
def sweep_dipte(spec: DipteChartSpec, progress: typing.Any = None) -> dict:
    """
    Floquet analysis at every cell of a DiPTE chart; progress(done, total) is called about every spec's progress_interval (0.2 s); Ctrl-C stops it. Returns a dict of NumPy arrays and inputs.
    """
def sweep_mathieu(spec: MathieuChartSpec, progress: typing.Any = None) -> dict:
    ...
def sweep_options(config: Config) -> SweepOptions:
    """
    The engine options of [sweep] (SweepOptions).
    """
def sweep_system(system: PeriodicSystem, axes: collections.abc.Sequence[SweepAxis], path: str = 'fast', fast: FastOptions = ..., cvode: IntegratorOptions = ..., boundary_tolerance: typing.SupportsFloat | typing.SupportsIndex = 1e-08, threads: typing.SupportsInt | typing.SupportsIndex = 0, progress: typing.Any = None) -> dict:
    """
    A chart of any periodic system (tabulated, series, Meissner, a Python subclass) over 'stiffness_scale' (k -> s_k k) and 'damping_scale' (d -> s_d d); both 1 is the system itself.
    """
def uncertain_parameter(name: str, family: str = 'dipte') -> Parameter:
    """
    The parameter an uncertain input may name: a registry parameter or 'f107' (F10.7 [sfu]).
    """
def uncertain_parameter_names(family: str = 'dipte') -> list[str]:
    ...
def velocity_direction(eccentricity: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], true_anomaly: typing.Annotated[numpy.typing.ArrayLike, numpy.float64]) -> typing.Any:
    """
    phi_v = nu - gamma + pi/2 [rad]
    """
def with_parameter(model: PitchModel, parameter: str, value: typing.SupportsFloat | typing.SupportsIndex) -> PitchModel:
    """
    The model with one registry parameter changed (not the orbit's), forcing none.
    """
__version__: str = '0.1.0'
earth_mu: float = 398600441500000.0
earth_radius: float = 6378136.3
hill_class_legend: str = 'hill_class: 0 stable, 1 unstable, 2 period doubling, 3 boundary'
mathieu_fast_options: FastOptions
