"""The lifted rotation number rho of Hill's equation beta'' + b beta = 0 (docs/model.md,
"Rotation number") on both Floquet paths, against references computed here independently of
the engine:
- b constant (Mathieu at q = 0, T = pi): rho = sqrt(a), 0 for a <= 0;
- Mathieu's bands from scipy's characteristic values a_r(q), b_r(q) (checked first against
  the eigenvalues of the Hill matrices, a second independent computation): rho = r exactly
  on [b_r, a_r], 0 for a <= a_0, r < rho < r + 1 on (a_r, b_(r+1));
- rho's fraction from the Floquet-Hill matrix: a is an eigenvalue of
  diag((nu + 2k)^2) + q (off-diagonals) exactly when rho is |nu + 2k| for some k;
- piecewise-constant b (Meissner): phi from the product of the exact constant-coefficient
  propagators, rho's integer part from the zeros of the exact solution counted over many
  periods (their count is within 2 of N rho after N periods);
- stable_bands over Mathieu's a against the same characteristic values.
"""
from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.special as sp
from scipy.linalg import eigh_tridiagonal

import dipte
from dipte import _core

QS = (1.0, 5.0, 20.0, 50.0)
# The CVODE path at a tight tolerance (the default rtol 1e-10 is looser than the checks).
CVODE = _core.IntegratorOptions("adams", 1e-12, 1e-14, 1_000_000)
CVODE_SWEEP = _core.SweepOptions(path="cvode", cvode=CVODE)
R_MAX = 20  # the highest order of a characteristic value used below


def a_char(r: int, q: float) -> float:
    return float(sp.mathieu_a(r, q))


def b_char(r: int, q: float) -> float:
    return float(sp.mathieu_b(r, q))


def rel(x: float) -> float:
    return max(1.0, abs(x))


def interval_rel_width(r: int, q: float) -> float:
    """Relative width of the instability interval [b_r, a_r] (r >= 1)."""
    return (a_char(r, q) - b_char(r, q)) / rel(a_char(r, q))


def band_rel_width(r: int, q: float) -> float:
    """Relative width of the stable band (a_r, b_(r+1))."""
    return (b_char(r + 1, q) - a_char(r, q)) / rel(a_char(r, q))


def points(a, q, path: str = "fast"):
    """(rho, phi) arrays at Mathieu points (a_i, q), vectorised on the chosen path."""
    a = np.atleast_1d(np.asarray(a, dtype=float))
    values = np.column_stack([a, np.full_like(a, q)])
    out = _core.evaluate_points_mathieu(["a", "q"], values, CVODE_SWEEP if path == "cvode" else _core.SweepOptions())
    return np.asarray(out["rotation_number"]), np.asarray(out["phi"])


def hill_matrix_characteristic(kind: str, r: int, q: float, n: int = 60) -> float:
    """a_r(q) or b_r(q) as an eigenvalue of the (symmetrised) tridiagonal recurrence of the
    Fourier coefficients of ce_r / se_r (DLMF 28.4)."""
    k = np.arange(n, dtype=float)
    off = np.full(n - 1, float(q))
    if kind == "a" and r % 2 == 0:    # ce_2m: cos 2kt; a A0 = q A2 (symmetrised: sqrt 2 q)
        diag, idx = (2 * k) ** 2, r // 2
        off[0] = math.sqrt(2.0) * q
    elif kind == "a":                 # ce_2m+1: cos (2k+1)t
        diag, idx = (2 * k + 1) ** 2, (r - 1) // 2
        diag[0] += q
    elif r % 2 == 1:                  # se_2m+1: sin (2k+1)t
        diag, idx = (2 * k + 1) ** 2, (r - 1) // 2
        diag[0] -= q
    else:                             # se_2m+2: sin (2k+2)t
        diag, idx = (2 * k + 2) ** 2, (r - 2) // 2
    return float(eigh_tridiagonal(diag, off, eigvals_only=True, select="i", select_range=(idx, idx))[0])


def test_scipy_characteristic_values_are_a_valid_reference():
    """scipy's mathieu_a / mathieu_b agree with the Hill-matrix eigenvalues to 1e-12 relative
    for every q and r used here (scipy loses accuracy for large q / r; not in this range)."""
    worst = 0.0
    for q in QS:
        for r in range(R_MAX + 1):
            worst = max(worst, abs(a_char(r, q) - hill_matrix_characteristic("a", r, q)) / rel(a_char(r, q)))
            if r >= 1:
                worst = max(worst, abs(b_char(r, q) - hill_matrix_characteristic("b", r, q)) / rel(b_char(r, q)))
    assert worst < 1e-12, worst


# ---------------------------------------------------------------------------- constant b

CONSTANT_A = np.array([-7.0, -0.3, 0.0, 0.2, 2.0, 7.5, 30.0, 150.7])


@pytest.mark.parametrize("path", ["fast", "cvode"])
def test_constant_b_rotation_is_sqrt_a(path):
    """q = 0: b = a, T = pi, beta turns through sqrt(a) pi per period: rho = sqrt(a) (half-turns),
    0 for a <= 0 (no oscillation: an integer, exactly). 1e-9: far below any band's width here,
    far above the paths' rounding (~1e-13)."""
    rho, phi = points(CONSTANT_A, 0.0, path)
    expected = np.sqrt(np.maximum(CONSTANT_A, 0.0))
    assert np.all(rho[CONSTANT_A <= 0] == 0.0), rho
    np.testing.assert_allclose(rho, expected, rtol=0, atol=1e-9)
    # phi = cos(pi rho) beside it, with the same closed form.
    np.testing.assert_allclose(phi[CONSTANT_A > 0], np.cos(np.pi * expected[CONSTANT_A > 0]), rtol=0, atol=1e-9)


def test_constant_b_single_system_calls():
    """floquet_fast / floquet_cvode on one MathieuSystem give the same rho as the point lists."""
    for a in (0.2, 7.5, 150.7):
        s = _core.MathieuSystem(a, 0.0)
        assert _core.floquet_fast(s).rotation_number == pytest.approx(math.sqrt(a), abs=1e-9)
        assert _core.floquet_cvode(s, CVODE).rotation_number == pytest.approx(math.sqrt(a), abs=1e-9)
    assert _core.floquet_fast(_core.MathieuSystem(-2.0, 0.0)).rotation_number == 0.0
    assert _core.floquet_cvode(_core.MathieuSystem(-2.0, 0.0), CVODE).rotation_number == 0.0
    assert dipte.analyze_point(dipte.floquet.MathieuSystem(2.0, 0.0), "fast").rotation_number == pytest.approx(math.sqrt(2.0), abs=1e-9)


# ------------------------------------------------------------------------ Mathieu's bands

# An instability interval is used where its relative width is >= 1e-5: there |phi| - 1 at
# 20 %..80 % across it is >= 1e-8 (measured), 10^3 times either path's phi error, so the
# reference (|phi| > 1: rho = r exactly) is what any correct engine must return. This keeps
# the narrow intervals at large a: relative widths down to ~1e-5 (q = 1: r <= 4; q = 5: r <= 6;
# q = 20: r <= 9; q = 50: r <= 13).
INTERVAL_MIN_REL_WIDTH = 1e-5
FRACTIONS = np.array([0.2, 0.5, 0.8])


def resolvable_intervals(q: float) -> list[int]:
    return [r for r in range(1, R_MAX + 1) if interval_rel_width(r, q) >= INTERVAL_MIN_REL_WIDTH]


@pytest.mark.parametrize("path", ["fast", "cvode"])
@pytest.mark.parametrize("q", QS)
def test_mathieu_rotation_is_the_order_inside_instability_intervals(q, path):
    """rho == r exactly (an integer) for a in [b_r(q), a_r(q)], rho == 0 for a <= a_0(q)."""
    orders = resolvable_intervals(q)
    assert len(orders) >= 4, orders
    a = np.concatenate([b_char(r, q) + FRACTIONS * (a_char(r, q) - b_char(r, q)) for r in orders])
    expected = np.repeat(np.array(orders, dtype=float), len(FRACTIONS))
    a0 = a_char(0, q)
    below = a0 - np.array([1e-3, 0.1, 1.0, 10.0]) * rel(a0)
    rho, phi = points(np.concatenate([a, below]), q, path)
    got = rho[: len(a)]
    assert np.array_equal(got, expected), [(x, g, e) for x, g, e in zip(a, got, expected) if g != e]
    assert np.all(np.abs(phi[: len(a)]) >= 1)
    # The sign of phi: + for even r (periodic), - for odd r (antiperiodic).
    assert np.array_equal(np.sign(phi[: len(a)]), np.where(expected % 2 == 0, 1.0, -1.0))
    assert np.all(rho[len(a):] == 0.0), rho[len(a):]


# A stable band's integer part is tested where the band is at least 1e-6 wide (relative):
# narrower low bands at large q (q = 50, r <= 2: down to 3e-12) are ill-conditioned for any
# path (phi there is a difference of entries of size 10^9).
BAND_MIN_REL_WIDTH = 1e-6


@pytest.mark.parametrize("path", ["fast", "cvode"])
@pytest.mark.parametrize("q", QS)
def test_mathieu_rotation_lies_between_orders_inside_stable_bands(q, path):
    """r < rho < r + 1 (not an integer) and |phi| < 1 for a in (a_r(q), b_(r+1)(q))."""
    orders = [r for r in range(R_MAX) if band_rel_width(r, q) >= BAND_MIN_REL_WIDTH]
    assert len(orders) >= 10, orders
    a = np.concatenate([a_char(r, q) + FRACTIONS * (b_char(r + 1, q) - a_char(r, q)) for r in orders])
    floor = np.repeat(np.array(orders, dtype=float), len(FRACTIONS))
    rho, phi = points(a, q, path)
    bad = [(x, g, f) for x, g, f in zip(a, rho, floor) if not f < g < f + 1]
    assert not bad, bad
    assert np.all(np.abs(phi) < 1)


def floquet_hill_eigenvalues(nu: float, q: float, n: int = 40) -> np.ndarray:
    """The a for which Mathieu's equation has the Floquet solution e^(i nu t) P(t), P pi-periodic:
    eigenvalues of diag((nu + 2k)^2, k = -n..n) with q on the off-diagonals, in increasing order."""
    k = np.arange(-n, n + 1, dtype=float)
    return eigh_tridiagonal((nu + 2 * k) ** 2, np.full(2 * n, float(q)), eigvals_only=True)


def rotation_of_eigenvalue(j: int, nu: float) -> float:
    """rho at the j-th eigenvalue (0 < nu < 1): at q = 0 the eigenvalues are (nu + 2k)^2 in the
    order nu, 2 - nu, 2 + nu, 4 - nu, ...; they stay simple (a tridiagonal matrix with non-zero
    off-diagonals) and rho, continuous in q and confined to {|nu + 2k|}, keeps its value."""
    return j + nu if j % 2 == 0 else j + 1 - nu


# rho's fraction is checked to 1e-8 where the band is at least 2 % wide (relative): there
# d rho / d phi and the reference's own error (eigenvalues to ~1e-13 absolute) are small.
# In narrower bands the same 1e-8 would test conditioning, not the engine.
FRACTION_MIN_REL_WIDTH = 2e-2
NUS = (0.1, 0.3, 0.5, 0.7, 0.9)


def fraction_cases(q: float):
    a, expected = [], []
    for nu in NUS:
        lam = floquet_hill_eigenvalues(nu, q)
        for j in range(R_MAX):
            rho = rotation_of_eigenvalue(j, nu)
            if band_rel_width(int(rho), q) >= FRACTION_MIN_REL_WIDTH:
                a.append(lam[j])
                expected.append(rho)
    return np.array(a), np.array(expected)


@pytest.mark.parametrize("path", ["fast", "cvode"])
@pytest.mark.parametrize("q", (0.5,) + QS)
def test_mathieu_rotation_fraction_against_floquet_hill_matrix(q, path):
    a, expected = fraction_cases(q)
    assert len(a) >= 40, len(a)
    rho, phi = points(a, q, path)
    err = np.abs(rho - expected)
    assert err.max() <= 1e-8, (a[err.argmax()], rho[err.argmax()], expected[err.argmax()], err.max())
    np.testing.assert_allclose(phi, np.cos(np.pi * expected), rtol=0, atol=1e-8)


@pytest.mark.parametrize("q", QS)
def test_fast_and_cvode_rotation_agree(q):
    """On a grid of a across the well-conditioned bands and the intervals between them: the same
    integer where |phi| > 1 on both (by more than 1e-9), fractions to 1e-8 where |phi| < 1."""
    first = next(r for r in range(R_MAX) if band_rel_width(r, q) >= FRACTION_MIN_REL_WIDTH)
    top = R_MAX - 8
    # A uniform grid, and points inside every resolvable instability interval on the way
    # (they are narrow at small q).
    gaps = [r for r in resolvable_intervals(q) if first < r < top]
    a = np.concatenate([np.linspace(a_char(first, q), b_char(top, q), 120)]
                       + [b_char(r, q) + np.linspace(0.2, 0.8, 4) * (a_char(r, q) - b_char(r, q)) for r in gaps])
    fast, phi_f = points(a, q, "fast")
    cvode, phi_c = points(a, q, "cvode")
    unstable = (np.abs(phi_f) > 1 + 1e-9) & (np.abs(phi_c) > 1 + 1e-9)
    stable = (np.abs(phi_f) < 1 - 1e-9) & (np.abs(phi_c) < 1 - 1e-9)
    assert unstable.sum() >= 4 * len(gaps) >= 8 and stable.sum() >= 100, (unstable.sum(), stable.sum())
    assert np.array_equal(fast[unstable], cvode[unstable])
    assert np.all(fast[unstable] == np.round(fast[unstable]))
    assert np.max(np.abs(fast[stable] - cvode[stable])) <= 1e-8
    assert np.array_equal(np.floor(fast[stable]), np.floor(cvode[stable]))


# ------------------------------------------------------------------ stable_bands on Mathieu

# stable_bands resolves an instability interval as long as |phi| - 1 inside it is well above
# the fast path's phi error: intervals down to a relative width of 1e-6 (|phi| - 1 ~ 3e-11 at
# their middle against a fast-path error estimate ~2e-14, and CVODE agreeing).
BANDS_MIN_REL_WIDTH = 1e-6


@pytest.mark.parametrize("q", QS)
def test_stable_bands_mathieu_against_characteristic_values(q):
    """stable_bands(MathieuSystem(0, q), "a", lo, hi): exactly the bands (a_r, b_(r+1)),
    r = 0..R, ends to 1e-10 relative (the search brackets to 1e-12; scipy is good to 1e-13),
    guaranteed (Mathieu is affine in a with db/da = 1). The range ends halfway into the band
    after the narrowest resolvable instability interval [b_R, a_R], so it holds that interval
    whole; the last band is cut at hi."""
    R = max(r for r in range(1, R_MAX + 1) if interval_rel_width(r, q) >= BANDS_MIN_REL_WIDTH)
    lo = a_char(0, q) - 5.0
    hi = 0.5 * (a_char(R, q) + b_char(R + 1, q))
    sb = dipte.floquet.stable_bands(_core.MathieuSystem(0.0, q), "a", lo, hi)
    assert sb.guaranteed
    assert sb.lo == lo and sb.hi == hi
    got = [(b.rotation_floor, b.lower, b.upper) for b in sb.bands]
    # No band here is narrower than 1e-8 relative (the narrowest, q = 50's band 0, is 3e-12
    # relative: it is not a spurious one; it is listed by r below): a band of width within
    # rounding of the boundary it sits on is an artefact of |phi| - 1's rounding there.
    spurious = [(b.rotation_floor, b.lower, b.upper, b.rotation_lower, b.rotation_upper) for b in sb.bands
                if b.width <= 1e-8 * rel(b.lower) and band_rel_width(b.rotation_floor, q) > 1e-8]
    assert not spurious, f"{len(sb)} bands, expected {R + 1}; spurious: {spurious}"
    assert [g[0] for g in got] == list(range(R + 1)), got
    for r, lower, upper in got:
        assert abs(lower - a_char(r, q)) <= 1e-10 * rel(a_char(r, q)), (r, lower, a_char(r, q))
        expected_upper = hi if r == R else b_char(r + 1, q)
        assert abs(upper - expected_upper) <= 1e-10 * rel(expected_upper), (r, upper, expected_upper)
    for band in sb.bands:
        assert band.rotation_lower == pytest.approx(band.rotation_floor, abs=1e-6)
        if band.rotation_floor < R:
            assert band.rotation_upper == pytest.approx(band.rotation_floor + 1, abs=1e-6)
    # nearest_stable: inside a band itself, else the nearer end of the nearest band.
    mid = b_char(1, q) + 0.3 * (a_char(1, q) - b_char(1, q))  # nearer b_1
    assert sb.nearest_stable(lo + 1.0) == pytest.approx(a_char(0, q), rel=1e-10)
    inside = 0.5 * (a_char(1, q) + b_char(2, q))
    assert sb.nearest_stable(inside) == inside
    assert sb.nearest_stable(mid) == pytest.approx(b_char(1, q), rel=1e-10)


@pytest.mark.parametrize("q", QS)
def test_stability_margin_mathieu(q):
    """The margin of a design a in a stable band is the band's ends; in an instability
    interval, the interval's ends (both to 1e-10 relative), guaranteed."""
    r = 4
    a_band = 0.5 * (a_char(r, q) + b_char(r + 1, q))
    m = dipte.stability_margin(_core.MathieuSystem(a_band, q), "a", 1e3)
    assert m.guaranteed and r < m.rotation_number < r + 1
    assert m.below == pytest.approx(a_char(r, q), rel=1e-10) and m.above == pytest.approx(b_char(r + 1, q), rel=1e-10)
    a_gap = 0.5 * (b_char(r, q) + a_char(r, q))
    m = dipte.stability_margin(_core.MathieuSystem(a_gap, q), "a", 1e3)
    assert m.guaranteed and m.rotation_number == r
    assert m.below == pytest.approx(b_char(r, q), rel=1e-10) and m.above == pytest.approx(a_char(r, q), rel=1e-10)
    # A span too short to reach either end: None on both sides.
    m = dipte.stability_margin(_core.MathieuSystem(a_band, q), "a", 1e-3 * (b_char(r + 1, q) - a_char(r, q)))
    assert m.below is None and m.above is None


# ------------------------------------------------------------------- piecewise-constant b

class Meissner(dipte.floquet.PeriodicSystem):
    """b = b1 on [0, t1), b2 on [t1, T): d = 0, k = -b. The jump is a declared breakpoint
    (the fast path puts a node there; smooth between)."""

    def __init__(self, b1: float, b2: float, t1: float = 1.0, period: float = 2.0):
        super().__init__()
        self.b1, self.b2, self.t1, self._period = b1, b2, t1, period

    period = property(lambda self: self._period)
    name = property(lambda self: "Meissner")
    smooth = property(lambda self: True)
    breakpoints = property(lambda self: [self.t1])

    def at(self, t):
        return 0.0, 0.0, -(self.b1 if (t % self._period) < self.t1 else self.b2)


def propagator(b: np.ndarray, tau: float) -> np.ndarray:
    """Exact (beta, beta') propagator over tau at constant b (arrays of b): shape (n, 2, 2)."""
    b = np.asarray(b, dtype=float)
    w = np.sqrt(np.abs(b))
    osc, hyp = b > 0, b < 0
    c = np.where(osc, np.cos(w * tau), np.where(hyp, np.cosh(w * tau), 1.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        s_over_w = np.where(osc, np.sin(w * tau) / w, np.where(hyp, np.sinh(w * tau) / w, tau))
    ws = np.where(osc, -w * np.sin(w * tau), np.where(hyp, w * np.sinh(w * tau), 0.0))
    return np.stack([np.stack([c, s_over_w], -1), np.stack([ws, c], -1)], -2)


def zeros_on_segment(beta, rate, b, tau):
    """Zeros of the exact solution from (beta, rate) over (0, tau] at constant b (arrays)."""
    w = np.sqrt(np.abs(b))
    out = np.zeros(np.shape(beta))
    osc = b > 0
    if osc.any():  # beta = R sin(psi0 + w t): zeros where psi crosses a multiple of pi
        psi0 = np.arctan2(beta[osc], rate[osc] / w[osc])
        out[osc] = np.floor((psi0 + w[osc] * tau) / np.pi) - np.floor(psi0 / np.pi)
    return out, osc


def meissner_reference(b1: np.ndarray, b2: float, t1: float, period: float, periods: int):
    """(phi, rho) from the exact propagators and the zeros counted over `periods` periods."""
    b1 = np.asarray(b1, dtype=float)
    tau2 = period - t1
    b2v = np.full_like(b1, b2)
    p1, p2 = propagator(b1, t1), propagator(b2v, tau2)
    mono = np.einsum("nij,njk->nik", p2, p1)
    phi = 0.5 * (mono[:, 0, 0] + mono[:, 1, 1])
    beta, rate = np.full_like(b1, 1.0), np.full_like(b1, 0.3)
    zeros = np.zeros_like(b1)
    for _ in range(periods):
        for b, tau, p in ((b1, t1, p1), (b2v, tau2, p2)):
            z, osc = zeros_on_segment(beta, rate, b, tau)
            nb = p[:, 0, 0] * beta + p[:, 0, 1] * rate
            nr = p[:, 1, 0] * beta + p[:, 1, 1] * rate
            # b <= 0: at most one zero (a combination of cosh and sinh, or a line): a sign change.
            z = np.where(osc, z, (np.sign(nb) != np.sign(beta)) & (beta != 0))
            zeros += z
            norm = np.hypot(nb, nr)
            beta, rate = nb / norm, nr / norm
    estimate = zeros / periods  # within 2 / periods of rho
    rho = np.empty_like(b1)
    for i, (ph, est) in enumerate(zip(phi, estimate)):
        if abs(ph) >= 1:  # an integer of phi's parity
            parity = 0 if ph > 0 else 1
            m = 2 * np.round((est - parity) / 2) + parity
            rho[i] = m
        else:  # cos(pi rho) = phi: rho = 2k +- acos(phi) / pi; the one nearest the count
            base = math.acos(ph) / math.pi
            k = np.round(est / 2)
            cands = np.array([2 * k + base, 2 * k - base, 2 * k + 2 - base, 2 * k - 2 + base])
            order = np.argsort(np.abs(cands - est))
            # The count must tell the two nearest candidates apart (else the case is dropped).
            if abs(cands[order[1]] - est) - abs(cands[order[0]] - est) < 4.0 / periods:
                rho[i] = np.nan
            else:
                rho[i] = cands[order[0]]
    return phi, rho


@pytest.mark.parametrize("b2", [3.0, -0.5])
def test_meissner_rotation_against_exact_solution(b2):
    """b = b1 on [0, 1), b2 on [1, 2) (b2 < 0: a segment without oscillation), b1 over several
    bands, against the exact propagators and the zeros counted over 20000 periods: rho's integer
    part exactly where |phi| > 1; phi and rho's fraction to 1e-10 / 1e-8 on the fast path (each
    step has a constant b with the jump a node: exact up to rounding) and to 1e-6 on CVODE,
    which integrates straight through the jump (cpp/src/floquet.cpp, by design: ~4e-7 measured
    at rtol 1e-12)."""
    b1 = np.linspace(-1.0, 60.0, 41)
    phi_ref, rho_ref = meissner_reference(b1, b2, 1.0, 2.0, 20000)
    ok = ~np.isnan(rho_ref)
    assert ok.sum() >= 35, ok.sum()
    assert np.sum(np.abs(phi_ref) < 1) >= 8 and np.sum(np.abs(phi_ref) > 1) >= 8  # both kinds
    for path in ("fast", "cvode"):
        got = [(_core.floquet_fast(Meissner(x, b2)) if path == "fast" else _core.floquet_cvode(Meissner(x, b2), CVODE))
               for x in b1]
        phi = np.array([g.phi for g in got])
        rho = np.array([g.rotation_number for g in got])
        tol = 1e-10 if path == "fast" else 1e-6
        np.testing.assert_allclose(phi, phi_ref, rtol=tol, atol=tol, err_msg=path)
        unstable = ok & (np.abs(phi_ref) > 1 + 1e-9)
        assert np.array_equal(rho[unstable], rho_ref[unstable]), (path, b1[unstable], rho[unstable], rho_ref[unstable])
        stable = ok & (np.abs(phi_ref) < 1 - 1e-9)
        err = np.abs(rho[stable] - rho_ref[stable])
        assert err.max() <= (1e-8 if path == "fast" else 1e-6), (path, b1[stable][err.argmax()], rho[stable][err.argmax()], rho_ref[stable][err.argmax()])


def test_meissner_reference_reduces_to_constant_b():
    """The reference itself: with b1 = b2 = b > 0 it gives the closed form rho = sqrt(b) T / pi,
    phi = cos(sqrt(b) T) (to rounding)."""
    b = np.array([0.7, 3.0, 10.0, 25.0])
    for bi in b:
        phi, rho = meissner_reference(np.array([bi]), bi, 1.0, 2.0, 5000)
        assert rho[0] == pytest.approx(2 * math.sqrt(bi) / math.pi, abs=1e-12)
        assert phi[0] == pytest.approx(math.cos(2 * math.sqrt(bi)), abs=1e-12)
