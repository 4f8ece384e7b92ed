"""Prints README.md's headline table (the section "The default design point") from a run at the
embedded defaults, so that every figure in it is one the code computes now.

    .venv/bin/python tools/readme_headline.py            # the table, as README.md shows it
    .venv/bin/python tools/readme_headline.py --check    # exit 1 when README.md differs

tests/python/test_readme_snippets.py runs the check. The figures are those of the report's
Floquet section (`dipte analyze`, results.json): the fast path at the defaults, the margins
from the rotation number with the report's spans, the forced periodic motion's multipliers.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

BEGIN, END = "<!-- headline: begin -->\n", "<!-- headline: end -->\n"
README = Path(__file__).resolve().parents[1] / "README.md"


def _margin(m, digits: int) -> str:
    return " and ".join("none" if x is None else f"{x:.{digits}g}" for x in (m.below, m.above))


def headline() -> str:
    import dipte
    from dipte import _core

    spec = dipte.config.model_from_config(dipte.Config())
    physical = spec.with_options(forcing="none")                          # the verdict's model
    aero_only = spec.with_options(forcing="none", gravity_gradient=False)  # the paper's model
    r = dipte.analyze_point(_core.make_pitch_model(physical))
    a = dipte.analyze_point(_core.make_pitch_model(aero_only))
    motion = dipte.nonlinear.periodic_motion(_core.make_pitch_model(spec.with_options(forcing="kepler", source="exact")))
    f = motion.floquet
    J = spec.vehicle.inertia
    cma = dipte.stability_margin(physical, "cma", 1.0)
    cma_motion = dipte.nonlinear.stability_margin_about_motion(spec, "cma", 1.0)
    inertia_motion = dipte.nonlinear.stability_margin_about_motion(spec, "inertia", 0.3 * J)
    cma_aero = dipte.stability_margin(aero_only, "cma", 1.0)
    inertia = dipte.stability_margin(physical, "inertia", 0.3 * J)
    apogee = dipte.stability_margin(physical, "apogee_km", 300.0)
    c, v = spec.coefficients, spec.vehicle
    kind = lambda m: "guaranteed" if m.guaranteed else "stepped search"
    rows = [
        f"At the embedded defaults ({spec.apogee_km:g} km x {spec.perigee_km:g} km, inclination "
        f"{spec.inclination_deg:g} deg, the atmosphere",
        f"turning with the Earth; J = {v.inertia:g} kg m^2, sigma = {v.sigma:.4f}, w = {c.damping_sum:g}, "
        f"C_ma = {c.cma:g}). The margins about the forced periodic motion are those of",
        "`dipte floquet --margins` and the report, those about alpha = 0 the Hill equation's",
        "(`--margins-about alpha0`); `.venv/bin/python tools/readme_headline.py` prints this table:",
        "",
        "| | with the gravity gradient (the verdict) | aerodynamics only (the paper's model) |",
        "| --- | --- | --- |",
        f"| Hill class, phi | {r.hill.classification.replace('_', ' ')}, {r.phi:.6g} | "
        f"{a.hill.classification.replace('_', ' ')}, {a.phi:.6g} |",
        f"| rotation number [half-turns per orbit] | {r.rotation_number:.6g} | {a.rotation_number:.6g} |",
        f"| about the forced periodic motion (decides the verdict) | {f.hill.classification.replace('_', ' ')}, "
        f"phi {f.phi:.5g} (max \\|alpha\\| {np.degrees(motion.max_abs_alpha):.2g} deg) | |",
        f"| damped spectral radius [per orbit] | {r.damped_spectral_radius:.5g} | {a.damped_spectral_radius:.5g} |",
        f"| margin in C_ma about the periodic motion ({kind(cma_motion)}) | boundaries at {_margin(cma_motion, 6)} | |",
        f"| margin in J about the periodic motion ({kind(inertia_motion)}) | boundaries at {_margin(inertia_motion, 5)} "
        "kg m^2 | |",
        f"| margin in C_ma about alpha = 0 ({kind(cma)}) | boundaries at {_margin(cma, 6)} | {_margin(cma_aero, 6)} |",
        f"| margin in J about alpha = 0 ({kind(inertia)}) | boundaries at {_margin(inertia, 5)} kg m^2 | |",
        f"| margin in apogee about alpha = 0 ({kind(apogee)}) | boundaries at {_margin(apogee, 5)} km | |",
    ]
    return "\n".join(rows) + "\n"


def readme_table() -> str:
    text = README.read_text()
    return text[text.index(BEGIN) + len(BEGIN):text.index(END)]


if __name__ == "__main__":
    table = headline()
    if "--check" in sys.argv[1:]:
        if table != readme_table():
            print("README.md's headline table differs from the run:\n" + table, file=sys.stderr)
            sys.exit(1)
    else:
        print(table, end="")
