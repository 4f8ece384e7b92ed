"""Continuation of the forced periodic motion (dipte.continue_periodic_motion). The period
doubling it locates is checked against an independent shooting written here: scipy's root on
the one-period flow map of simulate_nonlinear with a finite-difference Jacobian (no part of the
engine's shooting, collocation or continuation), whose phi must be -1 there."""
from __future__ import annotations

import json
import math
import subprocess
import sys

import numpy as np
import pytest
from scipy.optimize import root

import dipte
from dipte import _core


@pytest.fixture(scope="module")
def branch():
    # The atmosphere at rest: the figures of docs/model.md.
    return dipte.continue_periodic_motion(_core.ModelSpec(co_rotating=False), "cma", -1.84, -1.9)


def test_branch_and_its_bifurcations(branch):
    kinds = [b["kind"] for b in branch.bifurcations]
    assert kinds.count("period_doubling") == 1 and kinds.count("fold") == 1
    assert branch.values[0] == -1.84 and branch.unit == "-"
    assert branch.values.size == branch.phi.size == branch.max_abs_alpha_deg.size
    # The fold is the branch's extreme C_ma.
    fold = next(b for b in branch.bifurcations if b["kind"] == "fold")
    assert fold["parameter"] <= branch.values.min() + 1e-12
    assert "turned back" in branch.stopped


def test_period_doubling_against_scipy_shooting(branch):
    pd = next(b for b in branch.bifurcations if b["kind"] == "period_doubling")
    model = _core.make_pitch_model(_core.ModelSpec(co_rotating=False).with_values(cma=pd["parameter"]))
    T = model.period
    scale = T / (2 * math.pi)
    tight = _core.IntegratorOptions("adams", 1e-12, 1e-15)

    def flow(x):
        h = dipte.simulate_nonlinear(model, x[0], x[1] / scale, 1.0, points_per_orbit=4, options=tight)
        return np.array([h.alpha[-1], h.alpha_rate[-1] * scale])

    after = pd["after"]
    p = branch.continuation.points[after]
    sol = root(lambda x: flow(x) - x, [p.alpha0, p.alpha_rate0 * scale], method="hybr", options={"xtol": 1e-13})
    assert np.max(np.abs(flow(sol.x) - sol.x)) < 1e-9, sol.message
    h = 1e-5
    jac = np.column_stack([(flow(sol.x + e) - flow(sol.x - e)) / (2 * h) for e in (np.array([h, 0]), np.array([0, h]))])
    phi = 0.5 * np.trace(jac) / math.sqrt(np.linalg.det(jac))
    # Central differences at 1e-5 over a flow integrated at rtol 1e-12: phi to about 1e-5.
    assert phi == pytest.approx(-1.0, abs=1e-4)


def test_cli_json_and_plot(tmp_path):
    png = tmp_path / "branch.png"
    out = subprocess.run([sys.executable, "-m", "dipte.cli", "continuation", "--parameter", "cma", "--start",
                          "-1.84", "--stop", "-1.9", "--set", "atmosphere.co_rotating=false", "--json", "--plot", str(png),
                          "--quiet"],
                         capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    assert data["parameter"] == "cma"
    assert [b["kind"] for b in data["bifurcations"]] == ["period_doubling", "fold"]
    assert png.stat().st_size > 10_000


def test_bad_input():
    with pytest.raises(dipte.InputError, match="changes the orbit"):
        dipte.continue_periodic_motion(_core.ModelSpec(), "apogee_km", 700, 650)
    with pytest.raises(dipte.InputError, match="must differ"):
        dipte.continue_periodic_motion(_core.ModelSpec(), "cma", -1.0, -1.0)
    out = subprocess.run([sys.executable, "-m", "dipte.cli", "continuation", "--parameter", "cmx", "--stop", "1"],
                         capture_output=True, text=True)
    assert out.returncode == 1 and "Traceback" not in out.stderr and "cmx" in out.stderr
