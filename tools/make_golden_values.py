"""The independent golden values of tests/golden/values.txt (the `*_reference` lines), from the
model's formulas (docs/model.md) with numpy and scipy only: tests/python/spec_reference.py for
the orbit, the profile's PCHIP, the moments and the forcing; numpy's SVD least squares for
the Fourier fit; a fixed-step RK4 (Richardson-extrapolated) for the pitch runs. The engine is
not imported.

    .venv/bin/python tools/make_golden_values.py

prints the lines, each with its error estimate; the tolerances in values.txt are the engine's
stated accuracy at the settings the tests use, well above these estimates."""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "python"))
from spec_reference import Reference, fourier_fit  # noqa: E402


def final_alpha(ref: Reference, orbits: int, steps_per_orbit: int) -> float:
    """alpha(orbits T) from 2 deg at apogee, RK4 one orbit at a time (the coefficients are
    T-periodic, so one orbit's propagator serves every orbit)."""
    P = ref._product(ref._propagators(0.0, ref.period, steps_per_orbit, hill=False))
    y = np.array([math.radians(2), 0.0, 1.0])
    for _ in range(orbits):
        y = P @ y
    return float(y[0])


def main() -> None:
    fit_ref = Reference()
    a0, sr = fourier_fit(fit_ref)
    print(f"fit_fourier10_log_a0_reference           {float(a0)!r}")
    print(f"fit_fourier10_log_sum_squares_reference  {sr!r}")
    for forcing, key in (("kepler", "pitch_kepler_final_alpha_rad_reference"),
                         ("none", "pitch_homogeneous_final_alpha_rad_reference")):
        ref = Reference(forcing=forcing, gravity_gradient=False, co_rotating=False)
        coarse, fine = final_alpha(ref, 50, 1 << 14), final_alpha(ref, 50, 1 << 15)
        best = (16 * fine - coarse) / 15
        print(f"{key}  {best!r}  (Richardson change {abs(fine - coarse) / 15:.2e} rad)")


if __name__ == "__main__":
    main()
