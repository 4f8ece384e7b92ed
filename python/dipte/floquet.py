"""Floquet analysis at one design point (SPEC §8) and the stability margin: the distance
in C_ma, in w and in J to the nearest Hill boundary |phi| = 1, by root finding."""
from __future__ import annotations

import math
from dataclasses import dataclass

from . import _core


def analyze_point(model: _core.PitchModel, path: str = "fast", fast=None, cvode=None,
                  boundary_tolerance: float = 1e-8) -> _core.FloquetResult:
    """Both monodromies and every check for the model's coefficients (forcing ignored)."""
    system = _core.ModelSystem(model)
    if path == "fast":
        return _core.floquet_fast(system, fast or _core.FastOptions(), boundary_tolerance)
    if path == "cvode":
        return _core.floquet_cvode(system, cvode or _core.IntegratorOptions("adams", 1e-12, 1e-14),
                                   boundary_tolerance)
    raise _core.InputError(f"Floquet path must be 'fast' or 'cvode', got {path!r}")


def _with(model: _core.PitchModel, parameter: str, value: float) -> _core.PitchModel:
    v, c = model.vehicle, model.coefficients
    if parameter == "cma":
        c = _core.AeroCoefficients(c.cmq, c.cmadot, value)
    elif parameter == "damping_sum":
        c = _core.AeroCoefficients(value - c.cmadot, c.cmadot, c.cma)
    elif parameter == "inertia":
        v = _core.Vehicle(v.reference_area, v.reference_length, value)
    else:
        raise _core.InputError(f"margin parameter must be cma, damping_sum or inertia, got {parameter!r}")
    return _core.PitchModel(model.source, v, c, "none", False)


@dataclass(frozen=True)
class Margin:
    """The nearest Hill boundary along one parameter, on each side of the design value."""

    parameter: str
    value: float         # the design value
    below: float         # boundary value below the design value (nan if none in range)
    above: float         # boundary value above (nan if none in range)
    phi_at_below: float  # |phi| there (1 to the root tolerance)
    phi_at_above: float

    @property
    def distance(self) -> float:
        """Distance to the nearer boundary (nan if neither was found)."""
        d = [abs(x - self.value) for x in (self.below, self.above) if not math.isnan(x)]
        return min(d) if d else float("nan")


def _phi(model, parameter, value, fast):
    return _core.floquet_fast(_core.ModelSystem(_with(model, parameter, value)), fast).phi


def stability_margin(model: _core.PitchModel, parameter: str, span: float, steps: int = 200,
                     fast=None, xtol: float = 1e-12) -> Margin:
    """Scans `parameter` over value +- span in `steps` steps each way for a sign change of
    |phi| - 1, then refines each side's first crossing by bisection to xtol relative:
    the root gives |phi| = 1 to the fast path's accuracy (~1e-8)."""
    fast = fast or _core.FastOptions(error_estimate=False)
    if parameter == "cma":
        value = model.coefficients.cma
    elif parameter == "damping_sum":
        value = model.coefficients.damping_sum
    else:
        value = model.vehicle.inertia
    g = lambda x: abs(_phi(model, parameter, x, fast)) - 1.0
    g0 = g(value)
    found = []
    for direction in (-1.0, 1.0):
        prev_x, prev_g, root = value, g0, float("nan")
        for i in range(1, steps + 1):
            x = value + direction * span * i / steps
            if parameter == "inertia" and x <= 0:
                break
            gx = g(x)
            if (gx > 0) != (prev_g > 0):
                lo, hi, glo = prev_x, x, prev_g
                while abs(hi - lo) > xtol * max(1.0, abs(value)):
                    mid = 0.5 * (lo + hi)
                    gm = g(mid)
                    if (gm > 0) == (glo > 0):
                        lo, glo = mid, gm
                    else:
                        hi = mid
                root = 0.5 * (lo + hi)
                break
            prev_x, prev_g = x, gx
        found.append(root)
    below, above = found
    at = lambda x: float("nan") if math.isnan(x) else abs(_phi(model, parameter, x, fast))
    return Margin(parameter, value, below, above, at(below), at(above))
