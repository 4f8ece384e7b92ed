"""The rotation number rho in charts (docs/charts.md, "Bands between cells"): its band per
cell, the adjacent cell pairs whose bands differ or hide a stable band, their refinement by
stable_bands (checked by evaluating the points it finds, and against scipy's Mathieu
characteristic values), and files without rho refused rather than read."""
from __future__ import annotations

import numpy as np
import pytest

import dipte
from dipte import _core, uq
from dipte.chart import FIELDS, Chart, rotation_band


def _chart(rho, axes) -> Chart:
    """A chart with the given rho (other fields only of the right shape and dtype)."""
    rho = np.asarray(rho, dtype=float)
    phi = np.where(rho == np.floor(rho), 2.0, np.cos(np.pi * rho))
    return Chart(axes=axes, phi=phi, rotation_number=rho, damped_spectral_radius=np.ones_like(rho),
                 error_estimate=np.zeros_like(rho), hill_class=np.zeros(rho.shape, np.int8),
                 lyapunov=np.zeros(rho.shape, np.uint8), inputs={"kind": "mathieu"})


def test_rotation_band_codes():
    got = rotation_band([0.0, 0.5, 1.0, 1.2, 2.0, 2.999, 7.0, np.nan])
    assert got.tolist() == [0, 1, 2, 3, 4, 5, 14, -1] and got.dtype == np.int64


def test_pairs_of_a_chart_of_known_rho():
    # Axis a (3 cells) x q (4 cells). Along a: column 0 goes 0 -> 2 (both unstable: bands 1
    # and 3 hidden, 0 < rho < 1 and 1 < rho < 2), column 1 0.5 -> 1.5 (stable, stable: the instability interval rho = 1 hidden,
    # no stable band), column 2 the same band twice, column 3 1 -> 4 (bands 2 -> 8: 3, 5, 7).
    rho = np.array([[0.0, 0.5, 0.2, 1.0],
                    [2.0, 1.5, 0.3, 4.0],
                    [2.0, np.nan, 0.7, 4.0]])
    c = _chart(rho, {"a": np.array([0.0, 1.0, 2.0]), "q": np.array([0.0, 1.0, 2.0, 3.0])})
    assert c.bands.tolist() == [[0, 1, 1, 2], [4, 3, 1, 8], [4, -1, 1, 8]]
    assert c.band_boundaries("a").tolist() == [[0, 0], [0, 1], [0, 3]]  # NaN pairs left out
    assert c.hidden_band_counts("a").tolist() == [[2, 0, 0, 3], [0, 0, 0, 0]]
    assert c.hidden_bands("a").tolist() == [[0, 0], [0, 3]]
    assert c.band_boundaries(1).tolist() == [[0, 0], [0, 2], [1, 0], [1, 1], [1, 2], [2, 2]]
    assert c.hidden_band_counts("q").tolist() == [[0, 0, 0], [0, 0, 3], [0, 0, 3]]  # 3 -> 1 hides rho = 1 only
    assert c.hidden_bands("q").tolist() == [[1, 2], [2, 2]]
    with pytest.raises(dipte.InputError, match=r"chart axis 'cma': the chart's axes are \['a', 'q'\]"):
        c.hidden_bands("cma")
    with pytest.raises(dipte.InputError, match="which must be 'hidden' or 'boundaries'"):
        c.refine_bands("a", which="all")


def _assert_stable_inside(refinement, evaluate):
    """Every pair holds at least the bands its cells imply, each inside the pair's segment,
    and the middle of each band is stable, in that band: evaluate(pair, x) -> (class, rho)."""
    assert refinement.pairs and refinement.resolved
    for pair in refinement.pairs:
        assert pair.expected >= 1 and len(pair.bands) >= pair.expected, pair
        for band in pair.bands:
            assert pair.lower <= band.lower < band.upper <= pair.upper, (pair, band)
            hill_class, rho = evaluate(pair, 0.5 * (band.lower + band.upper))
            assert hill_class == 0 and np.floor(rho) == band.rotation_floor, (pair, band, hill_class, rho)
    assert refinement.evaluations == sum(p.result.evaluations for p in refinement.pairs) > 0
    assert refinement.seconds > 0


def test_dipte_chart_hidden_bands_resolved_by_refinement():
    """C_ma in [-6, -1] with the gravity gradient: nine stable bands about 0.01 wide, every
    one between two unstable cells of a 6-cell axis, with different integers rho."""
    model = _core.ModelSpec(co_rotating=False)  # the counts below are the atmosphere at rest's
    chart = dipte.stability_chart([dipte.axis("cma", -6, -1, 6), dipte.axis("damping_sum", -20, -1, 2)], model=model)
    assert np.all(chart.hill_class != 0)  # the grid shows no stable cell at all
    hidden = chart.hidden_bands("cma")
    assert len(hidden) == 10 and np.array_equal(hidden, chart.band_boundaries("cma"))
    assert len(chart.hidden_bands("damping_sum")) == 0
    r = chart.refine_bands("cma", model)
    assert r.guaranteed and r.axis == "cma" and len(r.bands) == 18  # 9 bands, in each column of w

    def evaluate(pair, x):
        p = dipte.chart.evaluate_points(["cma", "damping_sum"], np.array([[x, pair.fixed["damping_sum"]]]), model=model)
        return int(p["hill_class"][0]), float(p["rotation_number"][0])

    _assert_stable_inside(r, evaluate)
    cell, nxt, band = r.bands[0]
    assert cell == (0, 0) and nxt == (1, 0) and band.rotation_floor == 13
    # The chart's own model only: another value of a parameter off the axes, or the switch.
    with pytest.raises(dipte.InputError, match=r"the model is not the chart's: inertia = 0.05 \(the chart's 0.042\)"):
        chart.refine_bands("cma", model.with_values(inertia=0.05))
    with pytest.raises(dipte.InputError, match=r"gravity_gradient = False \(the chart's True\)"):
        chart.refine_bands("cma", _core.ModelSpec(gravity_gradient=False))
    with pytest.raises(dipte.InputError, match="needs the ModelSpec it was made with"):
        chart.refine_bands("cma")


def test_mathieu_chart_hidden_bands_are_scipys_bands():
    from scipy.special import mathieu_a, mathieu_b
    chart = dipte.chart.mathieu_chart([dipte.axis("a", 0, 20, 5), dipte.axis("q", 1, 10, 3)])

    def evaluate(pair, x):
        values = {"a": x, **pair.fixed} if "q" in pair.fixed else {"q": x, **pair.fixed}
        p = dipte.chart.evaluate_points(["a", "q"], np.array([[values["a"], values["q"]]]), family="mathieu")
        return int(p["hill_class"][0]), float(p["rotation_number"][0])

    for axis in ("a", "q"):
        r = chart.refine_bands(axis)
        _assert_stable_inside(r, evaluate)
    r = chart.refine_bands("a")
    assert r.guaranteed  # b = a - 2 q cos 2t is affine in a with slope 1
    for pair in r.pairs:  # band m < rho < m + 1 is (a_m(q), b_(m+1)(q)), cut by the pair's segment
        q = pair.fixed["q"]
        for band in pair.bands:
            m = band.rotation_floor
            assert band.lower == pytest.approx(max(pair.lower, mathieu_a(m, q)), rel=1e-6, abs=1e-9), (q, band)
            assert band.upper == pytest.approx(min(pair.upper, mathieu_b(m + 1, q)), rel=1e-6), (q, band)
    with pytest.raises(dipte.InputError, match="a Mathieu chart takes no model"):
        chart.refine_bands("a", _core.ModelSpec())


def test_files_without_rotation_number_are_refused(tmp_path):
    """A chart or probability file of an older dipte is refused, naming the file and the
    field: no rho is invented for it."""
    chart = dipte.chart.mathieu_chart([dipte.axis("a", 0, 5, 4), dipte.axis("q", 1, 2, 2)])
    chart.save_npz(tmp_path / "new.npz")
    chart.save_csv(tmp_path / "new.csv")
    for read in (Chart.load_npz(tmp_path / "new.npz"), Chart.load_csv(tmp_path / "new.csv")):
        assert np.array_equal(read.rotation_number, chart.rotation_number)
    with np.load(tmp_path / "new.npz") as z:
        arrays = {k: z[k] for k in z.files if k != "rotation_number"}
    np.savez(tmp_path / "old.npz", **arrays)
    with pytest.raises(dipte.InputError, match=r"chart file '.*old.npz' has no array 'rotation_number' \(written "
                                               r"before dipte recorded the rotation number"):
        Chart.load_npz(tmp_path / "old.npz")
    lines = (tmp_path / "new.csv").read_text().splitlines()
    drop = lines[0].split(",").index("rotation_number")
    old = [",".join(v for j, v in enumerate(line.split(",")) if j != drop) if not line.startswith("#") else line
           for line in lines]
    (tmp_path / "old.csv").write_text("\n".join(old) + "\n")
    with pytest.raises(dipte.InputError, match=r"chart file '.*old.csv' has no column 'rotation_number' \(written "
                                               r"before dipte"):
        Chart.load_csv(tmp_path / "old.csv")
    first = next(i for i, line in enumerate(lines) if i and not line.startswith("#"))  # the first cell's row
    (tmp_path / "shuffled.csv").write_text("\n".join(lines[:first] + lines[first + 1:] + lines[first:first + 1]) + "\n")
    with pytest.raises(dipte.InputError, match="shuffled.csv' has axis column 'a' that is no grid axis"):
        Chart.load_csv(tmp_path / "shuffled.csv")
    r = uq.probability_of_stability([uq.distribution("a", "uniform", family="mathieu", low=0.0, high=4.0)],
                                    family="mathieu", fixed={"q": 1.0}, samples=8, scramblings=2, indices=False)
    r.save(npz=tmp_path / "uq.npz")
    assert np.array_equal(uq.UqResult.load_npz(tmp_path / "uq.npz").results["rotation_number"],
                          r.results["rotation_number"])
    with np.load(tmp_path / "uq.npz") as z:
        np.savez(tmp_path / "old-uq.npz", **{k: z[k] for k in z.files if k != "rotation_number"})
    with pytest.raises(dipte.InputError, match=r"probability run file '.*old-uq.npz' has no array 'rotation_number' "
                                               r"\(written before"):
        uq.UqResult.load_npz(tmp_path / "old-uq.npz")
    assert "rotation_number" in FIELDS
