"""Shared fixtures: golden values read from tests/golden/values.txt (also read by GoogleTest)."""
from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _read_golden() -> dict[str, tuple[float, float]]:
    table = {}
    for line in (ROOT / "tests" / "golden" / "values.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        name, value, tol = line.split()[:3]
        table[name] = (float(value), float(tol))
    return table


GOLDEN = _read_golden()


@pytest.fixture
def golden():
    """golden(name) -> (value, absolute tolerance)."""
    return GOLDEN.__getitem__


@pytest.fixture
def dipte_orbit():
    import dipte
    return dipte.Orbit.from_altitudes_km(700, 200)
