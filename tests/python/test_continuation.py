"""Continuation of the forced periodic motion (dipte.nonlinear.continue_periodic_motion). The period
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
from scipy.integrate import solve_ivp
from scipy.optimize import root

import dipte
from dipte import _core


@pytest.fixture(scope="module")
def branch():
    # The atmosphere at rest: the figures of docs/model.md.
    return dipte.nonlinear.continue_periodic_motion(_core.ModelSpec(co_rotating=False), "cma", -1.84, -1.9)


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
        dipte.nonlinear.continue_periodic_motion(_core.ModelSpec(), "apogee_km", 700, 650)
    with pytest.raises(dipte.InputError, match="must differ"):
        dipte.nonlinear.continue_periodic_motion(_core.ModelSpec(), "cma", -1.0, -1.0)
    out = subprocess.run([sys.executable, "-m", "dipte.cli", "continuation", "--parameter", "cmx", "--stop", "1"],
                         capture_output=True, text=True)
    assert out.returncode == 1 and "Traceback" not in out.stderr and "cmx" in out.stderr


# The forced Mathieu pendulum alpha'' = -(a - 2 q cos 2t) sin alpha + eps cos 2t (T = pi),
# continued in a: its reference is written here (solve_ivp on the motion and its variational
# equation, scipy's root on the bifurcation conditions), not the engine's collocation.
Q, EPS = 0.3, 0.05


def mathieu_flow(x, a):
    """(alpha, alpha') at T = pi from x, and the monodromy of the variational equation."""
    def f(t, y):
        k = -(a - 2 * Q * math.cos(2 * t))
        c = math.cos(y[0])
        return [y[1], k * math.sin(y[0]) + EPS * math.cos(2 * t), y[3], k * c * y[2], y[5], k * c * y[4]]

    sol = solve_ivp(f, (0.0, math.pi), [x[0], x[1], 1.0, 0.0, 0.0, 1.0], method="DOP853", rtol=1e-12, atol=1e-14)
    y = sol.y[:, -1]
    return y[:2], np.array([[y[2], y[4]], [y[3], y[5]]])


@pytest.fixture(scope="module")
def mathieu_branches():
    """Up from a = 0.2 through the first instability tongue (period doublings at its edges), and
    down from a = 5 towards the resonance at a = 4, where the softening pendulum's branch folds."""
    system = _core.MathieuSystem(0.2, Q)
    return (dipte.nonlinear.continue_periodic_motion(system, "a", 0.2, 3.0, forcing=EPS),
            dipte.nonlinear.continue_periodic_motion(system, "a", 5.0, 3.0, forcing=EPS))


def reference_crossings(a_values):
    """Natural-parameter continuation of the reference over a_values (Newton on the flow map
    with the variational Jacobian from the previous solution): its crossings of phi = -1 and +1."""
    x = np.zeros(2)
    crossings = {"period_doubling": 0, "plus_one": 0}
    previous = None
    for a in a_values:
        for _ in range(20):
            end, M = mathieu_flow(x, a)
            step = np.linalg.solve(M - np.eye(2), end - x)
            x = x - step
            if np.max(np.abs(step)) < 1e-11:
                break
        phi = 0.5 * np.trace(mathieu_flow(x, a)[1])
        if previous is not None:
            crossings["period_doubling"] += int((previous + 1) * (phi + 1) < 0)
            crossings["plus_one"] += int((previous - 1) * (phi - 1) < 0)
        previous = phi
    return crossings


def test_mathieu_bifurcations_against_scipy(mathieu_branches):
    up, down = mathieu_branches
    assert up.unit == "-" and up.parameter == "a"
    assert [b["kind"] for b in up.bifurcations] == ["period_doubling", "period_doubling"]
    assert [b["kind"] for b in down.bifurcations] == ["fold"]
    assert "turned back" in down.stopped
    for branch in (up, down):
        for b in branch.bifurcations:
            # The engine's point as the start of the reference's root on (alpha(0), alpha'(0), a):
            # periodic, with a multiplier at +1 (tr M = 2: det M = 1, no damping) or -1.
            p = branch.continuation.points[b["after"]]
            sign = -1.0 if b["kind"] == "period_doubling" else 1.0

            def conditions(z):
                end, M = mathieu_flow(z[:2], z[2])
                return [end[0] - z[0], end[1] - z[1], np.trace(M) - 2 * sign]

            sol = root(conditions, [math.radians(b["alpha0_deg"]), p.alpha_rate0, b["parameter"]], method="hybr",
                       options={"xtol": 1e-12})
            assert np.max(np.abs(conditions(sol.x))) < 1e-9, sol.message
            assert b["parameter"] == pytest.approx(sol.x[2], abs=1e-7)
            assert math.radians(b["alpha0_deg"]) == pytest.approx(sol.x[0], abs=1e-6)
    # The fold is the down branch's least a: it turns back there.
    assert down.bifurcations[0]["parameter"] <= down.values.min() + 1e-9
    # None missed: the reference's own natural-parameter continuation crosses -1 twice on the up
    # branch's range, and neither -1 nor +1 from a = 5 to just above the fold.
    assert reference_crossings(np.linspace(0.2, 3.0, 141)) == {"period_doubling": 2, "plus_one": 0}
    fold = down.bifurcations[0]["parameter"]
    assert reference_crossings(np.linspace(5.0, fold + 0.01, 60)) == {"period_doubling": 0, "plus_one": 0}
