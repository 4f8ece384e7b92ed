"""The forced periodic motion (dipte.nonlinear.periodic_motion) against an independent shooting written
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
    motion = dipte.nonlinear.periodic_motion(model, fast=fast)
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
    fast = dipte.nonlinear.periodic_motion(model)
    tight = dipte.nonlinear.periodic_motion(model, fast=False, integrator=_core.IntegratorOptions("adams", 1e-13, 1e-16, 1000000))
    assert fast.steps > 0 and fast.floquet.error_estimate_trusted
    assert abs(fast.floquet.phi - tight.floquet.phi) <= fast.floquet.error_estimate
    assert fast.floquet.rotation_number == tight.floquet.rotation_number
    assert fast.alpha0 == pytest.approx(tight.alpha0, abs=1e-10)
    assert np.max(np.abs(fast.alpha - tight.alpha)) < 1e-9


def test_periodic_motion_bad_input():
    with pytest.raises(dipte.InputError, match="kepler forcing"):
        dipte.nonlinear.periodic_motion(_core.make_pitch_model(_core.ModelSpec(forcing="none")))
    with pytest.raises(dipte.InputError, match="tolerance"):
        dipte.nonlinear.periodic_motion(_core.make_pitch_model(_core.ModelSpec()), tolerance=0.0)


def test_small_forcing_multipliers_tend_to_those_about_alpha_zero():
    """With the forcing scaled by eps the motion is O(eps), and the variational stiffness about
    it differs from alpha = 0's by O(eps^2): k_g cos 2 alpha - 2 eps f_g sin 2 alpha with
    C_m = C_ma alpha (the damping does not depend on alpha). So phi(eps) - phi_0 ~ c eps^2,
    phi_0 the linear model's about alpha = 0 (a different code path: the Floquet fast path of the
    homogeneous affine system)."""
    spec = _core.ModelSpec(co_rotating=False).with_values(cma=-100.0)
    model = _core.make_pitch_model(spec)
    phi0 = dipte.analyze_point(_core.make_pitch_model(spec.with_options(forcing="none"))).phi
    eps = [0.4, 0.2, 0.1, 0.05]
    motions = [dipte.nonlinear.periodic_motion(model, forcing_scale=x) for x in eps]
    assert all(m.converged for m in motions)
    deviation = np.array([m.floquet.phi - phi0 for m in motions])
    errors = np.array([m.floquet.error_estimate for m in motions])
    assert np.all(np.abs(deviation) > 100 * errors)  # resolved far above the fast path's error
    # The amplitude is linear in eps, the multipliers' deviation quadratic.
    amplitude = np.array([m.max_abs_alpha for m in motions])
    assert np.allclose(amplitude[:-1] / amplitude[1:], 2.0, rtol=0.05)
    order = np.log2(deviation[:-1] / deviation[1:])
    assert np.all(np.abs(order - 2.0) < 0.1), order
    # And the scaled deviation settles, c(eps) = c + O(eps^2): measured 2e-5 relative between
    # eps = 0.2 and 0.1; at 0.05 phi's own error (1e-10 on either side) is 1e-4 of c eps^2.
    c = deviation / np.square(eps)
    assert np.max(np.abs(c[1:] / c[-1] - 1)) < 1e-3
    with pytest.raises(dipte.InputError, match="forcing_scale"):
        dipte.nonlinear.periodic_motion(model, forcing_scale=float("nan"))


def _phi_about_motion(spec, cma):
    motion = dipte.nonlinear.periodic_motion(dipte.model.make_pitch_model(spec.with_values(cma=cma)))
    return motion.floquet.phi, math.degrees(motion.max_abs_alpha)


def test_margin_about_the_motion_lies_where_phi_about_it_crosses_one():
    """The C_ma margin about the forced periodic motion at the defaults: at each boundary phi
    about the motion (the point computation, itself checked against scipy shooting in
    test_periodic_motion_reference.py) passes through -1 or +1, with the small motion on both
    sides; a consistency check of the margin search against the point, not an independent
    reference. Without the forcing there is no motion and the margin is the one about alpha = 0."""
    spec = dipte.ModelSpec()
    m = dipte.nonlinear.stability_margin_about_motion(spec, "cma", 1.0)
    assert m.about == "periodic_motion" and not m.guaranteed
    assert m.below is not None and m.above is not None and m.below < spec.coefficients.cma < m.above
    for x in (m.below, m.above):
        (phi_in, amp_in), (phi_out, amp_out) = (_phi_about_motion(spec, x + s * 1e-6) for s in (1, -1))
        assert (abs(phi_in) - 1) * (abs(phi_out) - 1) < 0, (x, phi_in, phi_out)
        assert amp_in < 30 and abs(amp_in - amp_out) < 0.1, (x, amp_in, amp_out)
    still = dipte.nonlinear.stability_margin_about_motion(spec.with_options(forcing="none"), "cma", 1.0)
    alpha_zero = dipte.stability_margin(spec.with_options(forcing="none"), "cma", 1.0)
    assert still.about == "alpha_zero" and still.about_note
    assert (still.below, still.above) == (alpha_zero.below, alpha_zero.above)
