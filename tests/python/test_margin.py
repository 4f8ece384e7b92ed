"""Stability margins and stable bands (dipte/margin.hpp, docs/model.md "Stability regions") on
the DiPTE model with the gravity gradient, against references computed here:
- a brute-force scan of phi (>= 10^5 points over each margin's range, finer where a band or
  instability interval in the range is narrow), the first sign change of |phi| - 1 on each
  side of the design value refined by nested grids and a final secant;
- CVODE (rtol 1e-12) and brentq at the default point;
- the report's results.json (quick mode) against stable_bands / stability_margin over the
  report's spans; quick (xtol 1e-8) against full (xtol 1e-12) tolerance;
- bad input.
"""
from __future__ import annotations

import json

import numpy as np
import pytest
from scipy.optimize import brentq

import dipte
from dipte import _core

SPEC = _core.model_from_config(_core.Config()).with_options(forcing="none")
CMA0, SIGMA0 = SPEC.get("cma"), SPEC.get("sigma")
# The spans the report searches (python/dipte/report.py, step 5); checked against
# results.json's searched_span below, so a change there shows here.
REPORT_SPANS = {"cma": 1.0, "damping_sum": 50.0, "inertia": 0.3 * SPEC.get("inertia"), "sigma": 0.5,
                "apogee_km": 300.0}
SPANS = {"cma": REPORT_SPANS["cma"], "sigma": REPORT_SPANS["sigma"]}
CVODE = _core.IntegratorOptions("adams", 1e-12, 1e-14, 1_000_000)
# Brute force against the engine: both on the fast path, on different step grids (the scan's
# grid is designed for its point list); their roots differ by ~1e-11 relative (measured: the
# fast path's phi error at |phi| = 1 over d phi / d p). 1e-9 is 100x that, and 10^5 times
# smaller than the narrowest band in the ranges (a skipped band moves a margin by >= 1e-4).
ROOT_RTOL = 1e-9
MIN_SCAN = 100_000


def _points():
    rng = np.random.default_rng(20261222)
    random = [(float(rng.uniform(-12.0, -0.3)), float(rng.uniform(-0.9, 0.9))) for _ in range(20)]
    return [(CMA0, SIGMA0)] + random


POINTS = _points()


def _evaluate(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(phi, rho) at rows of (cma, sigma), the fast path, in chunks (memory)."""
    phi, rho = [], []
    for start in range(0, len(rows), 1_000_000):
        out = _core.evaluate_points_dipte(SPEC, ["cma", "sigma"], rows[start:start + 1_000_000])
        phi.append(np.asarray(out["phi"]))
        rho.append(np.asarray(out["rotation_number"]))
    return np.concatenate(phi), np.concatenate(rho)


def _rows(point, parameter, x):
    cma, sigma = point
    x = np.asarray(x, dtype=float)
    if parameter == "cma":
        return np.column_stack([x, np.full_like(x, sigma)])
    return np.column_stack([np.full_like(x, cma), x])


def _first_change(x: np.ndarray, f: np.ndarray, s0: float):
    """x ordered from the design value outwards, f = |phi| - 1 there: the bracket (x_i-1, x_i)
    around the first sign change from s0, or None."""
    changed = np.flatnonzero(np.sign(f) != s0)
    if len(changed) == 0:
        return None
    i = int(changed[0])
    assert i >= 1
    return x[i - 1], x[i]


def brute_force_margins(cases):
    """cases: (point, parameter, engine margin). Returns, per case, (below, above, scan step,
    the narrowest interval in the range) from the scan alone (the engine only gave the range
    searched and, through stable_bands, how narrow its intervals are: the scan's resolution)."""
    scans, meta = [], []
    for point, parameter, m in cases:
        lo, hi, v = m.searched_below, m.searched_above, m.value
        bands = dipte.floquet.stable_bands(SPEC.with_values(cma=point[0], sigma=point[1]), parameter, lo, hi)
        ends = np.array([lo] + [e for b in bands.bands for e in (b.lower, b.upper)] + [hi])
        widths = np.diff(ends)
        widths = widths[widths > 0]
        narrowest = float(widths.min())
        n = max(MIN_SCAN, int(np.ceil(8 * (hi - lo) / narrowest)))  # >= 8 points per interval
        assert n <= 3_000_000, (point, parameter, narrowest)
        n_below = max(2, int(np.ceil(n * (v - lo) / (hi - lo)))) if v > lo else 0
        n_above = max(2, int(np.ceil(n * (hi - v) / (hi - lo)))) if hi > v else 0
        below = np.linspace(v, lo, n_below + 1) if n_below else np.array([v])  # outwards
        above = np.linspace(v, hi, n_above + 1) if n_above else np.array([v])
        step = max((v - lo) / max(n_below, 1), (hi - v) / max(n_above, 1))
        scans += [below, above]
        meta.append((point, parameter, step, narrowest))
    sizes = [len(s) for s in scans]
    rows = np.concatenate([_rows(meta[k // 2][0], meta[k // 2][1], s) for k, s in enumerate(scans)])
    phi, _ = _evaluate(rows)
    f = np.abs(phi) - 1
    offsets = np.concatenate([[0], np.cumsum(sizes)])
    brackets = []
    for k, s in enumerate(scans):
        fk = f[offsets[k]:offsets[k + 1]]
        brackets.append(_first_change(s, fk, np.sign(fk[0])))
    # Refine every bracket together: two rounds of 2000 sub-intervals, then a secant.
    for _ in range(2):
        live = [k for k, b in enumerate(brackets) if b is not None]
        subs = [np.linspace(brackets[k][0], brackets[k][1], 2001) for k in live]
        if not live:
            break
        rows = np.concatenate([_rows(meta[k // 2][0], meta[k // 2][1], s) for k, s in zip(live, subs)])
        fr = np.abs(_evaluate(rows)[0]) - 1
        for j, (k, s) in enumerate(zip(live, subs)):
            fs = fr[j * 2001:(j + 1) * 2001]
            brackets[k] = _first_change(s, fs, np.sign(fs[0]))
            assert brackets[k] is not None
    live = [k for k, b in enumerate(brackets) if b is not None]
    roots = [None] * len(scans)
    if live:
        rows = np.concatenate([_rows(meta[k // 2][0], meta[k // 2][1], np.array(brackets[k])) for k in live])
        fr = np.abs(_evaluate(rows)[0]) - 1
        for j, k in enumerate(live):
            (x0, x1), (f0, f1) = brackets[k], fr[2 * j:2 * j + 2]
            roots[k] = x0 - f0 * (x1 - x0) / (f1 - f0)
    return [(roots[2 * c], roots[2 * c + 1], meta[c][2], meta[c][3]) for c in range(len(cases))]


@pytest.fixture(scope="module")
def margins_and_scans():
    cases = []
    for point in POINTS:
        design = SPEC.with_values(cma=point[0], sigma=point[1])
        for parameter, span in SPANS.items():
            cases.append((point, parameter, dipte.stability_margin(design, parameter, span)))
    return cases, brute_force_margins(cases)


def test_default_point_margin_and_rotation():
    """The documented figures at the default point (gravity gradient on): phi = -128.4575,
    rho = 7, C_ma margin below -1.87324, above -1.44936; sigma: no boundary within +- 0.5. These
    are the atmosphere at rest's (co-rotating: phi = -69.2176, C_ma margin -2.02149 / -1.56397)."""
    SPEC = _core.model_from_config(_core.Config().override("atmosphere.co_rotating=false")).with_options(forcing="none")
    point = dipte.analyze_point(_core.make_pitch_model(SPEC), "fast")
    assert point.phi == pytest.approx(-128.4575, abs=5e-5) and point.rotation_number == 7.0
    m = dipte.stability_margin(SPEC, "cma", 1.0)
    assert m.guaranteed and m.rotation_number == 7.0 and m.value == CMA0
    assert m.below == pytest.approx(-1.87324, abs=5e-6) and m.above == pytest.approx(-1.44936, abs=5e-6)
    assert m.distance == pytest.approx(min(CMA0 - m.below, m.above - CMA0), rel=1e-12)
    assert abs(m.phi_at_below - 1) < 1e-9 and abs(m.phi_at_above - 1) < 1e-9
    s = dipte.stability_margin(SPEC, "sigma", 0.5)
    assert s.guaranteed and s.below is None and s.above is None
    assert s.searched_below == pytest.approx(SIGMA0 - 0.5, abs=1e-15)
    # sigma <= 1: the valid end, found by bisection to the search's tolerance (xtol |sigma0|).
    assert 1.0 - 1e-12 * SIGMA0 <= s.searched_above <= 1.0


def test_default_point_margin_against_cvode():
    """The C_ma margin's ends are roots of |phi| - 1 on the CVODE path (rtol 1e-12), by brentq,
    to 1e-9 relative (measured: 9e-12 and 2e-12)."""
    m = dipte.stability_margin(SPEC, "cma", 1.0)

    def g(cma):
        model = _core.make_pitch_model(SPEC.with_values(cma=cma))
        return abs(_core.floquet_cvode(_core.ModelSystem(model), CVODE).phi) - 1

    for x in (m.below, m.above):
        root = brentq(g, x - 1e-6, x + 1e-6, xtol=1e-15, rtol=1e-15)
        assert abs(x - root) <= ROOT_RTOL * abs(root), (x, root)


def test_scan_resolves_every_interval(margins_and_scans):
    """The precondition of the brute force: every band and instability interval in each range
    holds at least 8 scan points (stable_bands gives their widths)."""
    cases, scans = margins_and_scans
    for (point, parameter, m), (_, _, step, narrowest) in zip(cases, scans):
        assert narrowest >= 8 * step * (1 - 1e-9), (point, parameter, narrowest, step)


@pytest.mark.parametrize("parameter", list(SPANS))
def test_margin_equals_brute_force_scan(margins_and_scans, parameter):
    """At the default point and 20 random points (C_ma in [-12, -0.3], sigma in [-0.9, 0.9]):
    the margin's ends are the first sign changes of |phi| - 1 either side of the design value,
    to 1e-9 relative, and None exactly where the scan finds none; guaranteed (b is affine in
    C_ma and in sigma with db/dp of one sign)."""
    cases, scans = margins_and_scans
    found = 0
    for (point, p, m), (below, above, step, _) in zip(cases, scans):
        if p != parameter:
            continue
        assert m.guaranteed, (point, p)
        for side, got, ref in (("below", m.below, below), ("above", m.above, above)):
            if ref is None:
                assert got is None, (point, p, side, got)
                continue
            found += 1
            assert got is not None, (point, p, side, ref)
            assert abs(got - ref) <= ROOT_RTOL * max(1.0, abs(ref)), (point, p, side, got, ref, step)
    # Most margins have both ends within the span (the test would be vacuous otherwise).
    assert found >= 25, found


def test_margin_rotation_number_is_the_design_points(margins_and_scans):
    """The margin's rotation_number is rho at the design value on the point-list path."""
    cases, _ = margins_and_scans
    rows = np.array([point for point, p, _ in cases])
    _, rho = _evaluate(rows)
    for (point, p, m), r in zip(cases, rho):
        assert m.rotation_number == pytest.approx(r, abs=1e-9), (point, p)


# ------------------------------------------------------------------------------ the report

@pytest.fixture(scope="module")
def quick_results(default_quick_report):
    """results.json of the default quick report (conftest.py: one per test process, shared with
    test_report.py, which checks the rest of the report)."""
    _, out = default_quick_report
    return json.loads((out / "results.json").read_text())


def report_need_ranges():
    """The ranges a quick report lists stable bands over (python/dipte/report.py, `_needs`: C_ma
    to 10 max(1, |C_ma|) on the stiffer side, 100 in a full report)."""
    J0, apogee0 = SPEC.get("inertia"), SPEC.get("apogee_km")
    return {"cma": (CMA0 - 10.0 * max(1.0, abs(CMA0)), CMA0), "sigma": (-1.0, 1.0),
            "inertia": (0.5 * J0, 2.0 * J0),
            "apogee_km": (max(SPEC.get("perigee_km") + 50.0, apogee0 - 300.0), apogee0 + 300.0)}


def test_report_margins_equal_engine(quick_results):
    """results.json's margins are stability_margin over the report's spans at its quick xtol
    (1e-8): equal, not approximately (the same calls)."""
    F = quick_results["floquet"]
    assert set(F["margins"]) == set(REPORT_SPANS)
    for p, span in REPORT_SPANS.items():
        r = F["margins"][p]
        assert r["searched_span"]["value"] == pytest.approx(span, rel=1e-15), p
        m = dipte.stability_margin(SPEC, p, span, xtol=1e-8)
        assert r["below"]["value"] == m.below and r["above"]["value"] == m.above, p
        assert r["distance"]["value"] == m.distance, p
        assert r["rotation_number"]["value"] == m.rotation_number and r["guaranteed"] == m.guaranteed, p


def test_report_needs_equal_stable_bands(quick_results):
    """results.json's needs are stable_bands over the report's ranges (quick xtol 1e-8), and
    cma_for_hill_stability is stable_bands(cma0 - 10 max(1, |cma0|), cma0).nearest_stable(cma0)."""
    F = quick_results["floquet"]
    ranges = report_need_ranges()
    assert set(F["needs"]) == set(ranges)
    design = {"cma": CMA0, "sigma": SIGMA0, "inertia": SPEC.get("inertia"), "apogee_km": SPEC.get("apogee_km")}
    for p, (lo, hi) in ranges.items():
        r = F["needs"][p]
        assert [x["value"] for x in r["range"]] == pytest.approx([lo, hi], rel=1e-15), p
        bands = dipte.floquet.stable_bands(SPEC, p, lo, hi, xtol=1e-8)
        assert r["design_value"]["value"] == design[p], p
        assert r["nearest_stable"]["value"] == bands.nearest_stable(design[p]), p
        assert r["bands"] == len(bands) and r["guaranteed"] == bands.guaranteed, p
        assert r["band_ends"] == [[b.lower, b.upper] for b in bands.bands], p
    stiff = dipte.floquet.stable_bands(SPEC, "cma", *ranges["cma"], xtol=1e-8)
    assert F["cma_for_hill_stability"]["value"] == stiff.nearest_stable(CMA0) < CMA0
    # C_ma and sigma are guaranteed (b affine in them, db/dp one-signed at every node).
    assert F["needs"]["cma"]["guaranteed"] and F["needs"]["sigma"]["guaranteed"]


def test_quick_and_full_tolerance_find_the_same_boundaries():
    """The report's quick xtol (1e-8) and the full 1e-12 give the same boundaries to 1e-8
    relative: the same search, looser brackets."""
    for p, span in REPORT_SPANS.items():
        quick = dipte.stability_margin(SPEC, p, span, xtol=1e-8)
        full = dipte.stability_margin(SPEC, p, span, xtol=1e-12)
        for a, b in ((quick.below, full.below), (quick.above, full.above)):
            assert (a is None) == (b is None), p
            if a is not None:
                assert abs(a - b) <= 1e-8 * max(1.0, abs(b)), (p, a, b)
    stiff_span = 100.0 * max(1.0, abs(CMA0))
    quick = dipte.floquet.stable_bands(SPEC, "cma", CMA0 - stiff_span, CMA0, xtol=1e-8)
    full = dipte.floquet.stable_bands(SPEC, "cma", CMA0 - stiff_span, CMA0, xtol=1e-12)
    assert len(quick) == len(full) > 10 and quick.guaranteed and full.guaranteed
    for q, f in zip(quick.bands, full.bands):
        assert q.rotation_floor == f.rotation_floor
        assert abs(q.lower - f.lower) <= 1e-8 * abs(f.lower) and abs(q.upper - f.upper) <= 1e-8 * max(1.0, abs(f.upper))
    assert quick.evaluations < full.evaluations  # looser brackets, fewer evaluations


# ---------------------------------------------------------------------------- bad input

@pytest.mark.parametrize("call, words", [
    (lambda: dipte.floquet.stable_bands(SPEC, "cma", -1.0, -2.0), ["lo < hi", "lo = -1", "hi = -2"]),
    (lambda: dipte.floquet.stable_bands(SPEC, "cma", -1.5, -1.5), ["lo < hi", "-1.5"]),
    (lambda: dipte.floquet.stable_bands(_core.MathieuSystem(0.0, 1.0), "a", 2.0, 1.0), ["lo < hi", "lo = 2", "hi = 1"]),
    (lambda: dipte.floquet.stable_bands(SPEC, "bogus", -2.0, -1.0), ["unknown parameter", "bogus"]),
    (lambda: dipte.floquet.stable_bands(_core.MathieuSystem(0.0, 1.0), "cma", 1.0, 2.0), ["unknown parameter", "cma"]),
    (lambda: dipte.floquet.stable_bands(SPEC, "cma", -2.0, -1.0, xtol=0.0), ["xtol", "got 0"]),
    (lambda: dipte.floquet.stable_bands(SPEC, "cma", -2.0, -1.0, xtol=-1e-9), ["xtol", "-1e-09"]),
    (lambda: dipte.floquet.stable_bands(SPEC, "cma", -2.0, -1.0, max_rotation_step=0.0), ["max_rotation_step", "got 0"]),
    (lambda: dipte.floquet.stable_bands(SPEC, "cma", -2.0, -1.0, max_rotation_step=-0.5), ["max_rotation_step", "-0.5"]),
    (lambda: dipte.floquet.stable_bands(SPEC, "sigma", -2.0, 0.5), ["sigma", "-2", "out of range"]),
    (lambda: dipte.stability_margin(SPEC, "cma", 0.0), ["span", "got 0"]),
    (lambda: dipte.stability_margin(SPEC, "cma", -1.0), ["span", "-1"]),
    (lambda: dipte.stability_margin(_core.MathieuSystem(1.0, 1.0), "a", -3.0), ["span", "-3"]),
    (lambda: dipte.stability_margin(SPEC, "bogus", 1.0), ["unknown parameter", "bogus"]),
])
def test_bad_input_is_an_input_error_naming_the_value(call, words):
    with pytest.raises(dipte.InputError) as info:
        call()
    for w in words:
        assert w in str(info.value), (w, str(info.value))
