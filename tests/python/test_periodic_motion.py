"""The forced periodic motion (dipte.periodic_motion) against an independent shooting written
here: scipy.optimize.root on the one-period flow map of simulate_nonlinear (no variational
equation, no part of the engine's Newton iteration), and the monodromy about the motion
against that flow map's finite-difference Jacobian."""
from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import root

import dipte
from dipte import _core


# Well-conditioned cases (|phi| ~ 0.1 and 1.4): at the default C_ma (phi = -128) the flow
# map's Jacobian spans eight orders of magnitude and a finite-difference phi is not a reference.
@pytest.mark.parametrize("fast", [True, False], ids=["fast", "cvode"])
@pytest.mark.parametrize("cma", [-100.0, -80.0])
def test_periodic_motion_against_scipy_shooting(cma, fast):
    model = _core.make_pitch_model(_core.ModelSpec().with_values(cma=cma))  # gravity gradient, kepler forcing
    motion = dipte.periodic_motion(model, fast=fast)
    assert motion.converged
    T = model.period
    scale = T / (2 * math.pi)  # alpha' [rad/s] to rad per orbit-radian, as the engine's tolerance
    tight = _core.IntegratorOptions("adams", 1e-12, 1e-15)

    def flow(x):
        h = dipte.simulate_nonlinear(model, x[0], x[1] / scale, 1.0, points_per_orbit=4, options=tight)
        return np.array([h.alpha[-1], h.alpha_rate[-1] * scale])

    sol = root(lambda x: flow(x) - x, [0.0, 0.0], method="hybr", options={"xtol": 1e-12})
    # Judged by its residual: near period doubling (phi = -128) the flow map's Jacobian has
    # entries of 1e8 and MINPACK may stop for lack of progress at the solution itself.
    assert np.max(np.abs(flow(sol.x) - sol.x)) < 1e-9, sol.message
    # The periodic state to the flow's integration error (rtol 1e-12 over a period).
    assert motion.alpha0 == pytest.approx(sol.x[0], abs=1e-8)
    assert motion.alpha_rate0 * scale == pytest.approx(sol.x[1], abs=1e-8)
    # Central differences at h = 1e-5 rad: truncation O(h^2), the flow's error / h ~ 1e-7.
    h = 1e-5
    jac = np.column_stack([(flow(sol.x + e) - flow(sol.x - e)) / (2 * h) for e in (np.array([h, 0]), np.array([0, h]))])
    M = np.array(motion.floquet.damped_monodromy) * np.array([[1, 1 / scale], [scale, 1]])  # the same scaling
    assert np.all(np.abs(M - jac) < 1e-5 * np.max(np.abs(jac)))
    phi = 0.5 * np.trace(jac) / math.sqrt(np.linalg.det(jac))
    assert motion.floquet.phi == pytest.approx(phi, rel=1e-5, abs=1e-5)
    # About the motion the multipliers differ from those about alpha = 0, a little.
    about_zero = dipte.analyze_point(_core.make_pitch_model(_core.ModelSpec(forcing="none").with_values(cma=cma)))
    assert motion.floquet.phi != about_zero.phi
    assert abs(motion.floquet.phi - about_zero.phi) < 0.01 * max(1.0, abs(about_zero.phi))


def test_fast_path_error_estimate_bounds_its_error():
    """The fast path's Richardson estimate against the CVODE path at tight tolerances (a
    regression of one path against another: both integrate the engine's model)."""
    model = _core.make_pitch_model(_core.ModelSpec())
    fast = dipte.periodic_motion(model)
    tight = dipte.periodic_motion(model, fast=False, integrator=_core.IntegratorOptions("adams", 1e-13, 1e-16, 1000000))
    assert fast.steps > 0 and fast.floquet.error_estimate_trusted
    assert abs(fast.floquet.phi - tight.floquet.phi) <= fast.floquet.error_estimate
    assert fast.floquet.rotation_number == tight.floquet.rotation_number
    assert fast.alpha0 == pytest.approx(tight.alpha0, abs=1e-10)
    assert np.max(np.abs(fast.alpha - tight.alpha)) < 1e-9


def test_periodic_motion_bad_input():
    with pytest.raises(dipte.InputError, match="kepler forcing"):
        dipte.periodic_motion(_core.make_pitch_model(_core.ModelSpec(forcing="none")))
    with pytest.raises(dipte.InputError, match="tolerance"):
        dipte.periodic_motion(_core.make_pitch_model(_core.ModelSpec()), tolerance=0.0)
