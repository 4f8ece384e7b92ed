"""Values of the model with the atmosphere at rest, on every path, for the bit-for-bit check
of test_co_rotation.py (co-rotation off must give the numbers of the engine before the
co-rotating atmosphere existed).

Run as a script with the Python of a build of that engine (commit 434da4b, the last without
co-rotation) to write tests/golden/still_air_bits.json:

    /path/to/that/.venv/bin/python tests/python/still_air_cases.py

The values are stored as float.hex, so that the test compares them exactly.
"""
from __future__ import annotations

import json
from pathlib import Path

import numpy as np

GOLDEN = Path(__file__).resolve().parents[2] / "tests" / "golden" / "still_air_bits.json"
TIMES = np.linspace(0.0, 5600.0, 9)  # [s] after apogee, over one period of the default orbit


def still_air_values(dipte, **off) -> dict[str, list[float]]:
    """name -> values. `off` is what puts the atmosphere at rest ({} on an engine without
    co-rotation, {"co_rotating": False} on one with it)."""
    core = dipte._core
    out: dict[str, list[float]] = {}
    orbit = core.Orbit.from_altitudes_km(700, 200)
    profile = core.DensityProfile.embedded()
    for source in ("exact", "fit"):
        for rate_coupling in (False, True):
            model = dipte.make_model(orbit, profile, source=source, rate_coupling=rate_coupling, **off)
            c = model.at_times(TIMES)
            for name in ("hill", "forcing", "damping", "damping_rate", "stiffness", "gravity_stiffness",
                         "gravity_forcing", "alpha_moment", "pitch_rate_moment"):
                out[f"{source}_rc{int(rate_coupling)}_{name}"] = list(getattr(c, name))
        model = dipte.make_model(orbit, profile, source=source, **off)
        for path, fn in (("fast", core.floquet_fast), ("cvode", core.floquet_cvode)):
            r = fn(core.ModelSystem(model))
            out[f"{source}_{path}_phi_rho"] = [r.phi, r.rotation_number]
        paper = dipte.make_model(orbit, profile, source=source, forcing="paper", gravity_gradient=False, **off)
        out[f"{source}_paper_forcing"] = list(paper.at_times(TIMES).forcing)
    model = dipte.make_model(orbit, profile, **off)
    h = core.simulate_nonlinear(model, np.radians(2.0), 0.0, 1.0, points_per_orbit=8)
    out["nonlinear_alpha"] = list(h.alpha)
    p = core.simulate_pitch(model, np.radians(2.0), 0.0, np.linspace(0.0, model.period, 9))
    out["linear_alpha"] = list(p.alpha)
    spec = core.ModelSpec(**off)
    m = core.stability_margin(spec, "cma", 1.0)
    out["margin_cma"] = [m.below, m.above]
    pts = core.evaluate_points_dipte(spec, ["apogee_km", "cma"], np.array([[650.0, -1.635], [700.0, -3.0]]))
    out["points_phi"] = list(pts["phi"])
    out["points_rho"] = list(pts["rotation_number"])
    return {k: [float(x) for x in v] for k, v in out.items()}


if __name__ == "__main__":
    import dipte

    values = still_air_values(dipte)
    GOLDEN.write_text(json.dumps({k: [x.hex() for x in v] for k, v in values.items()}, indent=1) + "\n")
    print(f"wrote {len(values)} entries to {GOLDEN}")
