"""Floquet analysis at one design point (docs/model.md), the stability margin (the ends of the
band or instability interval holding a design value) and every stable band of a parameter in a
range, both from the lifted rotation number (docs/model.md, "Stability regions")."""
from __future__ import annotations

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


# The ends of the band or instability interval holding the model's (spec's, Mathieu system's)
# value of a parameter, by the engine (dipte/margin.hpp): stability_margin(model, parameter,
# span, *, xtol=1e-12, max_rotation_step=0.05, min_samples=64, fast=FastOptions()); `below`,
# `above` and `distance` are None where no boundary lies within span, `guaranteed` says whether
# the search could have skipped a band.
stability_margin = _core.stability_margin
# Every stable band of a parameter in [lo, hi]: stable_bands(spec, parameter, lo, hi, *, ...).
stable_bands = _core.stable_bands
