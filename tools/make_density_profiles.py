#!/usr/bin/env python3
"""Regenerate the embedded density profiles in data/ from NRLMSISE-00 (maintainers only).

Each profile has four columns: altitude [km], total mass density [kg/m^3], neutral temperature [K]
and mean molar mass [kg/mol] (rho N_A over the sum of the species' number densities).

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


# The species NRLMSISE-00 gives number densities of, with the masses it sums them with for its
# total mass density (msis00: integer mass numbers times 1.66e-24 g): the check rho = sum n_i m_i
# that no species is missing. Anomalous oxygen is atomic oxygen.
SPECIES_MASS_NUMBER = {"N2": 28, "O2": 32, "O": 16, "HE": 4, "H": 1, "AR": 40, "N": 14, "ANOMALOUS_O": 16}
MSIS_AMU_KG = 1.66e-27  # [kg], NRLMSISE-00's atomic mass unit
AVOGADRO = 6.02214076e23  # [1/mol], exact (2019 SI)
# pymsis computes in float32 (rho and each n_i rounded to about 6e-8 relative): 1e-5 is far above
# that rounding and far below a missed species (He alone is percent-level above 500 km).
SPECIES_TOLERANCE = 1e-5


def profile(f107: float) -> tuple:
    """rho [kg/m^3], T [K] and M [kg/mol] at ALTITUDES_KM for F10.7 = f107 [sfu]."""
    out = pymsis.calculate(np.datetime64(EPOCH), 0.0, 0.0, ALTITUDES_KM,
                           f107s=[f107], f107as=[f107], aps=[[AP] * 7], version=0)
    out = np.asarray(out, dtype=float).reshape(ALTITUDES_KM.size, -1)
    rho = out[:, pymsis.Variable.MASS_DENSITY]
    temperature = out[:, pymsis.Variable.TEMPERATURE]
    # Number densities [1/m^3]; NRLMSISE-00 has no NO (pymsis gives NaN for it), so only these.
    n = np.stack([out[:, getattr(pymsis.Variable, name)] for name in SPECIES_MASS_NUMBER], axis=1)
    if not (np.all(np.isfinite(rho) & (rho > 0)) and np.all(np.isfinite(temperature) & (temperature > 0))
            and np.all(np.isfinite(n) & (n >= 0))):
        raise RuntimeError(f"pymsis returned an unusable profile for F10.7 = {f107}")
    total = n.sum(axis=1)
    molar_mass = rho * AVOGADRO / total  # [kg/mol]: mean mass per particle times N_A
    from_species = n @ (np.array(list(SPECIES_MASS_NUMBER.values())) * MSIS_AMU_KG * AVOGADRO) / total
    worst = np.max(np.abs(molar_mass / from_species - 1))
    if worst > SPECIES_TOLERANCE:
        raise RuntimeError(f"F10.7 = {f107}: rho / sum(n_i) differs from the species' mean molar mass by "
                           f"{worst:.2e} relative (above {SPECIES_TOLERANCE:g})")
    return rho, temperature, molar_mass


def write(path: Path, f107: float, rho: np.ndarray, temperature: np.ndarray, molar_mass: np.ndarray) -> None:
    header = [
        "dipte density profile: total mass density versus geodetic altitude",
        "model: NRLMSISE-00 (pymsis version=0, total mass density incl. anomalous oxygen)",
        f"generator: tools/make_density_profiles.py with pymsis {pymsis.__version__}",
        f"epoch: {EPOCH} UT, latitude 0 deg, longitude 0 deg",
        f"solar: F10.7 = {f107:g} sfu, F10.7a (81-day) = {f107:g} sfu",
        f"geomagnetic: Ap = {AP:g} in all seven slots",
        "precision: pymsis computes in float32 (about 7 significant digits)",
        "temperature: NRLMSISE-00 neutral temperature",
        "molar mass: rho N_A / sum of the species' number densities (N2, O2, O, He, H, Ar, N, anomalous O)",
        "columns: altitude [km], density [kg/m^3], temperature [K], mean molar mass [kg/mol]",
    ]
    lines = [f"# {h}" for h in header]
    lines.append("altitude_km density_kg_m3 temperature_K molar_mass_kg_mol")
    lines += [f"{h:.1f} {r:.7e} {t:.4f} {m:.7e}" for h, r, t, m in zip(ALTITUDES_KM, rho, temperature, molar_mass)]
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
        rho, temperature, molar_mass = profile(f107)
        write(path, f107, rho, temperature, molar_mass)
        print(f"{path}: {rho.size} rows, rho(200 km) = {rho[50]:.4e} kg/m^3, "
              f"rho(700 km) = {rho[300]:.4e} kg/m^3, T(700 km) = {temperature[300]:.1f} K, "
              f"M(200 km) = {molar_mass[50] * 1e3:.3f} g/mol")


if __name__ == "__main__":
    main()
