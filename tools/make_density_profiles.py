#!/usr/bin/env python3
"""Regenerate the embedded density profiles in data/ from NRLMSISE-00 (maintainers only).

Every solar and geomagnetic index is passed explicitly, so pymsis downloads nothing.
pymsis is not a runtime dependency of dipte: `pip install pymsis` to run this script.

    python tools/make_density_profiles.py            # writes data/density_nrlmsise00_*.txt
"""
from __future__ import annotations

import argparse
import os
import tempfile
from pathlib import Path

import numpy as np
import pymsis

EPOCH = "2010-06-21T12:00"
AP = 4.0
ALTITUDES_KM = np.arange(100.0, 1000.0 + 1e-9, 2.0)
# name in the file, F10.7 (= 81-day mean F10.7a), [sfu]
CASES = {"070": 70.0, "150": 150.0, "250": 250.0}


def profile(f107: float) -> np.ndarray:
    out = pymsis.calculate(np.datetime64(EPOCH), 0.0, 0.0, ALTITUDES_KM,
                           f107s=[f107], f107as=[f107], aps=[[AP] * 7], version=0)
    rho = np.asarray(out[..., pymsis.Variable.MASS_DENSITY], dtype=float).reshape(-1)
    if rho.shape != ALTITUDES_KM.shape or not np.all(np.isfinite(rho) & (rho > 0)):
        raise RuntimeError(f"pymsis returned an unusable profile for F10.7 = {f107}")
    return rho


def write(path: Path, f107: float, rho: np.ndarray) -> None:
    header = [
        "dipte density profile: total mass density versus geodetic altitude",
        "model: NRLMSISE-00 (pymsis version=0, total mass density incl. anomalous oxygen)",
        f"generator: tools/make_density_profiles.py with pymsis {pymsis.__version__}",
        f"epoch: {EPOCH} UT, latitude 0 deg, longitude 0 deg",
        f"solar: F10.7 = {f107:g} sfu, F10.7a (81-day) = {f107:g} sfu",
        f"geomagnetic: Ap = {AP:g} in all seven slots",
        "precision: pymsis computes in float32 (about 7 significant digits)",
        "columns: altitude [km], density [kg/m^3]",
    ]
    lines = [f"# {h}" for h in header]
    lines.append("altitude_km density_kg_m3")
    lines += [f"{h:.1f} {r:.7e}" for h, r in zip(ALTITUDES_KM, rho)]
    # Atomic write: never leave a half-written profile behind.
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name, suffix=".tmp")
    with os.fdopen(fd, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, path)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path(__file__).resolve().parents[1] / "data")
    args = parser.parse_args()
    for name, f107 in CASES.items():
        path = args.out / f"density_nrlmsise00_f107_{name}.txt"
        rho = profile(f107)
        write(path, f107, rho)
        print(f"{path}: {rho.size} rows, rho(200 km) = {rho[50]:.4e} kg/m^3, "
              f"rho(700 km) = {rho[300]:.4e} kg/m^3")


if __name__ == "__main__":
    main()
