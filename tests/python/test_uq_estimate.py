"""A probability run's samples against the same points computed alone (floquet_fast) and against
CVODE at tight tolerances (docs/uq.md, "Point evaluation"; docs/model.md, "Fast path").

A probability run evaluates its samples in one batch, on one step grid designed for the largest
weights of all of them (finer than any sample's own grid); floquet_fast designs a grid for the
point's own weights. The two results differ (not bit for bit); the stated tolerance of a sample
against the point alone is the sum of their two estimates, which holds wherever each is within
its own. The reference is CVODE at rtol 3e-14 (within 1e-10 of CVODE at rtol 1e-13 on these
points, below every estimate compared with it here).

Richardson's estimate (2 |phi_h - phi_2h| / 63) is not a bound: some points have an error above
it, alone as in a batch, at different points on different grids. Measured on 1024 samples of the
DiPTE run below (C_ma in [-5, -0.5], sigma in [-0.3, 0.3]) against the fast path at theta / 8
and 8 x min_steps: 5 samples of the batch and 7 points alone above their estimates (by up to 2.0
and 5.6 times). There the h grid's error is at the level the density profile's C1 breakpoints
leave (about 3e-10), where it no longer shrinks as h^6 (at the first point below it changes sign
between theta 0.20 and 0.35). On the Mathieu run below (smooth, no breakpoints) 2 of 64 points
alone, on their own coarser grids, are above their estimates (1.6 and 2.9 times); every sample
of the batch is within its own."""
from __future__ import annotations

import pytest

from dipte import _core, uq

TIGHT = _core.IntegratorOptions("adams", 3e-14, 3e-16, 10**7)

RUNS = {
    "mathieu": ([uq.distribution("a", "uniform", family="mathieu", low=0.0, high=12.0),
                 uq.distribution("q", "uniform", family="mathieu", low=0.0, high=6.0)], 64),
    "dipte": ([uq.distribution("cma", "uniform", low=-5.0, high=-0.5),
               uq.distribution("sigma", "uniform", low=-0.3, high=0.3)], 32),
}

# The points of RUNS whose floquet_fast alone is further from CVODE than its estimate (a
# regression record: the engine is deterministic, so a change to the grids or the estimate shows).
ALONE_ABOVE_ESTIMATE = {
    "mathieu": [{"a": 4.229786289855838, "q": 5.471555423922837}, {"a": 5.139546493068337, "q": 5.236494901590049}],
    "dipte": [],
}


def _system(family: str, point: dict):
    if family == "mathieu":
        return _core.MathieuSystem(point["a"], point["q"]), _core.mathieu_fast_options
    return _core.ModelSystem(_core.make_pitch_model(_core.ModelSpec().with_values(**point))), _core.FastOptions()


@pytest.mark.parametrize("family", sorted(RUNS))
def test_samples_within_their_estimates_and_the_points_alone(family):
    inputs, n = RUNS[family]
    r = uq.probability_of_stability(inputs, family=family, quiet=True,
                                    options=_core.UqOptions(samples=n, scramblings=2, indices=False))
    take = r.block == 0
    above = []
    for row, phi, estimate in zip(r.samples, r.results["phi"][take], r.results["error_estimate"][take]):
        point = dict(zip(r.names, map(float, row)))
        system, fast = _system(family, point)
        alone = _core.floquet_fast(system, fast)
        ref = _core.floquet_cvode(system, TIGHT).phi
        assert abs(phi - ref) <= estimate, (point, phi - ref, estimate)
        if abs(alone.phi - ref) > alone.error_estimate:
            above.append(point)
            continue
        assert abs(phi - alone.phi) <= estimate + alone.error_estimate, (point, phi - alone.phi)
    assert above == ALONE_ABOVE_ESTIMATE[family]


@pytest.mark.xfail(strict=True, reason="known limit of Richardson's estimate, alone as in a batch (docs/model.md, "
                                       "'Fast path'): about 0.5 % of the DiPTE points have an error above it")
def test_point_alone_within_its_estimate_where_the_breakpoints_limit_the_error():
    system, fast = _system("dipte", {"cma": -4.2062, "sigma": -0.0337})  # the first of the 7 points alone
    alone = _core.floquet_fast(system, fast)
    assert abs(alone.phi - _core.floquet_cvode(system, TIGHT).phi) <= alone.error_estimate
