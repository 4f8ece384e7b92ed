"""The nonlinear (large-angle) pitch equation from Python (docs/model.md, "Beyond small angles").

The engine integrates and classifies (dipte._core.simulate_nonlinear); this module only turns
a moment curve given in the usual ways into the engine's MomentCurve. Angles in rad.
"""
from __future__ import annotations

import numpy as np

from . import _core


def moment_curve(curve) -> _core.MomentCurve:
    """A MomentCurve from a MomentCurve, an aerodynamic database (anything with ``alpha_deg``
    [deg] and ``moment`` C_m [-], e.g. dipte.aero.aero_database's result) or a pair
    (alpha [rad], C_m [-]). The angles must run from -180 to +180 deg."""
    if isinstance(curve, _core.MomentCurve):
        return curve
    if hasattr(curve, "alpha_deg") and hasattr(curve, "moment"):
        alpha = np.radians(np.asarray(curve.alpha_deg, dtype=float))
        return _core.MomentCurve(alpha, np.asarray(curve.moment, dtype=float))
    try:
        alpha, moment = curve
    except (TypeError, ValueError):
        raise _core.InputError("moment curve must be a MomentCurve, an aerodynamic database (alpha_deg, moment) "
                               f"or a pair (alpha [rad], C_m [-]); got {type(curve).__name__}") from None
    return _core.MomentCurve(np.asarray(alpha, dtype=float), np.asarray(moment, dtype=float))


def simulate_nonlinear(model: _core.PitchModel, alpha0: float, alpha_rate0: float, orbits: float,
                       curve=None, points_per_orbit: int = 400,
                       options: _core.IntegratorOptions | None = None) -> _core.NonlinearPitchHistory:
    """Integrates J psi'' = q S l C_m(alpha) + damping + M_gg (alpha = psi - phi_v) with CVODE from
    apogee: alpha0 [rad], alpha_rate0 [rad/s], over `orbits` orbital periods [-] with
    `points_per_orbit` samples per orbit. `curve`: C_m(alpha) over the full circle (see
    moment_curve); None uses C_m = C_ma alpha (the result's moment_model says which).
    The model's forcing must be 'kepler'. The result has time [s], alpha [rad, unwrapped],
    alpha_rate [rad/s], motion ('librates', 'tumbles', 'other_attitude'), full_turns,
    max_abs_alpha [rad], final_centre [rad] and CVODE's stats."""
    return _core.simulate_nonlinear(model, alpha0, alpha_rate0, orbits,
                                    None if curve is None else moment_curve(curve), points_per_orbit,
                                    options or _core.IntegratorOptions())
