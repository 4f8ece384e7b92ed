#!/usr/bin/env python3
"""Stability margins from the rotation number (dipte/margin.hpp) against a peer, one core:

 (1) the guaranteed C_ma margin at the default point (gravity gradient on, span +-1, the
     report's), xtol 1e-12: median of --repeat runs (target <= 10 ms);
 (2) stable_bands over a wide C_ma range (the report's: cma0 - 100 max(1, |cma0|) .. cma0),
     median of --repeat runs, with its band count and Floquet evaluations;
 (3) the peer doing the same root finding: scipy solve_ivp DOP853 on the Hill system
     beta'' + b(t) beta = 0 (b(t) from the engine's coefficients, PitchModel.at_times) for
     phi, brentq on |phi| - 1 for both C_ma boundaries, at matched accuracy: the loosest
     rtol of 1e-10 ... 1e-13 (atol rtol / 100) whose roots are within 1e-10 (relative) of
     the reference. The peer is
     given brackets of +-1e-3 around the reference roots (it is spared the search for them,
     which the engine's time includes): the ratio favours the peer;
 (4) the accuracy of each against one tight reference: CVODE (Adams, rtol 1e-12, atol 1e-14)
     and brentq to 1e-15.

OMP_NUM_THREADS=1 is set before dipte is imported. The machine may be shared: the load
average is printed beside the figures.

    .venv/bin/python benchmarks/bench_margin.py [--repeat 7]
"""
from __future__ import annotations

import os

os.environ["OMP_NUM_THREADS"] = "1"

import argparse  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402
from scipy.optimize import brentq  # noqa: E402

import dipte  # noqa: E402
from dipte import _core  # noqa: E402

SPEC = _core.model_from_config(_core.Config()).with_options(forcing="none")
CMA0 = SPEC.get("cma")
TIGHT = _core.IntegratorOptions("adams", 1e-12, 1e-14, 1_000_000)
BOUND = 1e-10  # matched accuracy: relative error of the roots against the reference


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return time.perf_counter() - t0, out


def median_time(fn, repeat):
    runs = [timed(fn) for _ in range(repeat)]
    return statistics.median(t for t, _ in runs), runs[0][1]


def cvode_root(x):
    """The tight reference: CVODE rtol 1e-12 and brentq to 1e-15 around x."""
    def g(c):
        model = _core.make_pitch_model(SPEC.with_values(cma=c))
        return abs(_core.floquet_cvode(_core.ModelSystem(model), TIGHT).phi) - 1
    return brentq(g, x - 1e-6, x + 1e-6, xtol=1e-15, rtol=1e-15)


def dop853_phi(cma, rtol):
    model = _core.make_pitch_model(SPEC.with_values(cma=cma))

    def rhs(t, y):
        b = model.at_times(np.array([t])).hill[0]
        return [y[1], -b * y[0], y[3], -b * y[2]]
    r = solve_ivp(rhs, (0.0, model.period), [1.0, 0.0, 0.0, 1.0], method="DOP853", rtol=rtol, atol=rtol * 1e-2)
    if not r.success:
        raise RuntimeError(r.message)
    return 0.5 * (r.y[0, -1] + r.y[3, -1])


def peer_margin(brackets, rtol=1e-10):
    """Both boundaries by brentq on DOP853's phi (xtol 1e-12 relative, the engine's)."""
    evaluations = [0]

    def g(c):
        evaluations[0] += 1
        return abs(dop853_phi(c, rtol)) - 1
    roots = [brentq(g, lo, hi, xtol=1e-12 * abs(CMA0), rtol=1e-15) for lo, hi in brackets]
    return roots, evaluations[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=7)
    args = ap.parse_args()
    load = open("/proc/loadavg").read().split()[:3]
    print(f"dipte {_core.__version__}, kernel {dipte.floquet.fast_path_isa()}, OMP_NUM_THREADS=1, medians of {args.repeat}; "
          f"load average {' '.join(load)}")

    # (1) The guaranteed margin.
    t_margin, m = median_time(lambda: dipte.stability_margin(SPEC, "cma", 1.0), args.repeat)
    assert m.guaranteed
    print(f"(1) C_ma margin at the default point (+-1, xtol 1e-12, guaranteed {m.guaranteed}): "
          f"{t_margin * 1e3:.2f} ms   (target <= 10 ms); below {m.below:.13f}, above {m.above:.13f}, rho {m.rotation_number:g}")

    # (2) Every stable band over the report's wide C_ma range.
    lo = CMA0 - 100.0 * max(1.0, abs(CMA0))
    t_bands, sb = median_time(lambda: dipte.floquet.stable_bands(SPEC, "cma", lo, CMA0), args.repeat)
    widths = [b.width for b in sb.bands]
    print(f"(2) stable_bands C_ma in [{lo:g}, {CMA0:g}]: {t_bands * 1e3:.1f} ms, {len(sb)} bands "
          f"(narrowest {min(widths):.2e}), {sb.evaluations} evaluations ({t_bands / sb.evaluations * 1e6:.1f} us each), "
          f"guaranteed {sb.guaranteed}; nearest stable C_ma {sb.nearest_stable(CMA0):.12f}")

    # (4, first) The tight reference roots.
    t_ref, ref = timed(lambda: [cvode_root(m.below), cvode_root(m.above)])
    print(f"    reference (CVODE rtol 1e-12 + brentq 1e-15, {t_ref:.1f} s): below {ref[0]:.13f}, above {ref[1]:.13f}")

    # (3) The peer, at matched accuracy: the loosest rtol whose roots are within BOUND of the
    # reference (the engine's margin is, see (4)).
    brackets = [(r - 1e-3, r + 1e-3) for r in ref]

    def rel_err(got):
        return max(abs(g - r) / abs(r) for g, r in zip(got, ref))
    tried = []
    for rtol in (1e-10, 1e-11, 1e-12, 1e-13):
        peer, _ = peer_margin(brackets, rtol)
        tried.append(f"rtol {rtol:g}: {rel_err(peer):.1e}")
        if rel_err(peer) <= BOUND:
            break
    t_peer, (peer, evaluations) = median_time(lambda: peer_margin(brackets, rtol), args.repeat)
    print(f"(3) scipy DOP853 + brentq (bracket +-1e-3 given), errors tried: {'; '.join(tried)}")
    print(f"    at rtol {rtol:g}: {t_peer:.2f} s for both ends ({evaluations} phi evaluations, "
          f"{t_peer / evaluations * 1e3:.0f} ms each); ratio peer / dipte {t_peer / t_margin:,.0f} "
          f"(at matched accuracy <= {BOUND:g}: {'yes' if rel_err(peer) <= BOUND else 'no, the peer is less accurate'})")

    # (4) Accuracy against the reference.
    # stable_bands' range ends at cma0: its nearest stable value is the margin's lower end.
    bands_err = abs(sb.nearest_stable(CMA0) - ref[0]) / abs(ref[0])
    print(f"(4) max relative error against the reference: dipte margin {rel_err([m.below, m.above]):.1e}, "
          f"stable_bands (lower end) {bands_err:.1e}, scipy peer {rel_err(peer):.1e}")


if __name__ == "__main__":
    main()
