"""Probability of stability (docs/uq.md): estimates against closed forms (Mathieu band edges
from scipy.special, Sobol indices of functions with known indices), QMC against plain Monte
Carlo on the DiPTE case, files, and bad input through the API, the configuration and the CLI."""
from __future__ import annotations

import json
import math
import sys

import numpy as np
import pytest
import scipy.special
import scipy.stats

import dipte
from dipte import _core, cli, uq

# --- known answers ----------------------------------------------------------------------------


def mathieu_stable_fraction(q: float, low: float, high: float) -> float:
    """Share of a in [low, high] where x'' + (a - 2q cos 2t) x = 0 is stable, q > 0: the
    stability bands are (a_r(q), b_{r+1}(q)), r = 0, 1, ... (scipy.special.mathieu_a/_b)."""
    stable, r = 0.0, 0
    while True:
        lo, hi = scipy.special.mathieu_a(r, q), scipy.special.mathieu_b(r + 1, q)
        if lo >= high:
            return stable / (high - low)
        stable += max(0.0, min(hi, high) - max(lo, low))
        r += 1


@pytest.mark.parametrize("method", ["sobol", "mc"])
def test_mathieu_uniform_a_interval_contains_the_band_edges_answer(method):
    # q = 1, a uniform on [0, 10]: the exact share from the band edges is 0.76560. A 95 %
    # interval holds it 95 % of the time, so one seed proves little: over 8 seeds at least 6
    # intervals must hold it (with true coverage 95 %, 5 or fewer happen with probability
    # 0.006). The mean error of the 8 runs: Monte Carlo within 4 of its standard errors,
    # 4 sqrt(P (1 - P) / 8192) / sqrt(8) = 0.0066; Sobol within 0.0015 (its runs scatter by
    # 0.0005, so the mean by 0.0002), small enough that misclassifying the narrowest band,
    # (b_3, a_3) = 0.0031 of the share, would fail it.
    exact = mathieu_stable_fraction(1.0, 0.0, 10.0)
    held, errors = 0, []
    for seed in range(8):
        r = uq.probability_of_stability([uq.distribution("a", "uniform", family="mathieu", low=0.0, high=10.0)],
                                        family="mathieu", fixed={"q": 1.0}, method=method, samples=16 * 512,
                                        seed=seed, indices=False)
        p = r.probability["hill_stable"]
        held += p["low"] <= exact <= p["high"]
        errors.append(p["estimate"] - exact)
        assert p["high"] - p["low"] < 0.03
        # Undamped: never asymptotically stable (|multipliers| = 1 at best).
        assert r.probability["asymptotically_stable"]["estimate"] == 0
    assert held >= 6, (held, errors)
    assert abs(np.mean(errors)) < (0.0015 if method == "sobol" else 0.0066), errors
    assert r.summary["fixed"] == {"q": 1.0}
    # Every sample kept with its result: the engine's phi at each a is the point evaluation's.
    a = r.values[:, 0]
    direct = dipte.chart.evaluate_points(["a", "q"], np.column_stack([a, np.ones_like(a)]), family="mathieu")
    np.testing.assert_array_equal(r.results["phi"], direct["phi"])
    np.testing.assert_array_equal(r.results["rotation_number"], direct["rotation_number"])


def test_sobol_estimator_on_ishigami():
    # Ishigami f = sin x1 + 7 sin^2 x2 + 0.1 x3^4 sin x1 on [-pi, pi]^3; closed-form variances
    # (Ishigami and Homma 1990): V1 = b pi^4/5 + b^2 pi^8/50 + 1/2, V2 = a^2/8, V3 = 0,
    # V13 = 8 b^2 pi^8 / 225, with a = 7, b = 0.1.
    a, b = 7.0, 0.1
    V1 = b * math.pi ** 4 / 5 + b ** 2 * math.pi ** 8 / 50 + 0.5
    V2, V13 = a * a / 8, 8 * b ** 2 * math.pi ** 8 / 225
    V = V1 + V2 + V13
    first = [V1 / V, V2 / V, 0.0]
    total = [(V1 + V13) / V, V2 / V, V13 / V]
    options = _core.UqOptions(samples=16 * 2048, seed=5)
    unit, replica = uq.unit_samples(6, options)
    x = -math.pi + 2 * math.pi * unit

    def f(z):
        return np.sin(z[:, 0]) + a * np.sin(z[:, 1]) ** 2 + b * z[:, 2] ** 4 * np.sin(z[:, 0])

    A, B = x[:, :3], x[:, 3:]
    f_ab = []
    for i in range(3):
        ab = A.copy()
        ab[:, i] = B[:, i]
        f_ab.append(f(ab))
    rows = uq.sobol_indices(f(A), f(B), np.array(f_ab), replica, 0.99)
    for i in range(3):
        for key, exact in (("first", first[i]), ("total", total[i])):
            est, lo, hi = rows[i][key]
            # The 99 % interval holds the exact index, and the estimate is within 0.01
            # (measured over 10 seeds: errors at most 0.0027 and 0.7 interval half-widths).
            assert lo <= exact <= hi, (i, key, rows[i][key], exact)
            assert abs(est - exact) < 0.01, (i, key, est, exact)


def test_indices_of_indicators_through_the_run():
    # Indicators with indices in closed form, x1, x2, x3 uniform on [0, 1] (the names are
    # labels only; a closed-form evaluate stands in for the engine):
    #   Y1 = 1[x1 + x2 > 1]: E[Y1 | x1] = x1, V = 1/4, so S1 = S2 = (1/12)/(1/4) = 1/3,
    #        ST1 = ST2 = 1 - 1/3 = 2/3, x3 inert (S3 = ST3 = 0 exactly);
    #   Y2 = 1[x1 > 0.3] 1[x3 > 0.6], p = 0.7, q = 0.4 (thresholds off the dyadic grid, where
    #        Sobol nets would integrate exactly): V = pq (1 - pq), V1 = q^2 p (1 - p),
    #        V3 = p^2 q (1 - q), S1 = V1 / V = 1/6, S3 = V3 / V = 7/12, ST1 = 1 - S3, ST3 = 1 - S1
    #        (two inputs: V = V1 + V3 + V13), x2 inert.
    # Measured over 20 seeds: errors at most 0.0097 and 0.83 of the 99 % half-width.
    names = ["cma", "damping_sum", "cmq"]
    inputs = [uq.distribution(n, "uniform", low=0.0, high=1.0) for n in names]

    def evaluate(_, v):
        y1 = v[:, 0] + v[:, 1] > 1
        y2 = (v[:, 0] > 0.3) & (v[:, 2] > 0.6)
        n = len(v)
        return {"phi": np.where(y1, 0.0, 2.0), "rotation_number": np.where(y1, 0.5, 0.0),
                "damped_spectral_radius": np.where(y2, 0.5, 2.0),
                "error_estimate": np.zeros(n), "hill_class": np.where(y1, 0, 1).astype(np.int8),
                "lyapunov": np.zeros(n, np.uint8)}

    r = uq.run(inputs, _core.UqOptions(samples=16 * 1024, seed=3, confidence=0.99), evaluate)
    p, q = 0.7, 0.4
    V, V1, V3 = p * q * (1 - p * q), q * q * p * (1 - p), p * p * q * (1 - q)
    exact = {"hill_stable": ([1 / 3, 1 / 3, 0], [2 / 3, 2 / 3, 0]),
             "asymptotically_stable": ([V1 / V, 0, V3 / V], [1 - V3 / V, 0, 1 - V1 / V])}
    for outcome, (s1, st) in exact.items():
        for i, name in enumerate(names):
            got = r.summary["sobol_indices"][name][outcome]
            for key, value in (("first", s1[i]), ("total", st[i])):
                est, lo, hi = got[key]
                if value == 0:
                    # An inert input: f(AB_i) = f(A) at every sample, so both estimators give 0 exactly.
                    assert est == 0 and lo == 0 and hi == 0, (outcome, name, key, got[key])
                else:
                    assert lo <= value <= hi and abs(est - value) < 0.03, (outcome, name, key, got[key], value)
    assert r.probability["hill_stable"]["low"] <= 0.5 <= r.probability["hill_stable"]["high"]
    assert r.probability["asymptotically_stable"]["low"] <= p * q <= r.probability["asymptotically_stable"]["high"]


def test_wilson_interval_against_its_formula():
    # Wilson (1927) score interval solved as the quadratic |p_hat - p| = z sqrt(p (1 - p) / n).
    k, n, conf = 7, 40, 0.95
    z = scipy.stats.norm.ppf(0.975)
    p_hat = k / n
    a, b, c = 1 + z * z / n, -(2 * p_hat + z * z / n), p_hat * p_hat
    roots = sorted(np.roots([a, b, c]).real)
    np.testing.assert_allclose(uq.wilson_interval(k, n, conf), roots, rtol=1e-12)


# --- QMC against plain Monte Carlo on the DiPTE case -------------------------------------------

DIPTE_INPUTS = [uq.distribution("cma", "uniform", low=-5.0, high=-0.5),
                uq.distribution("sigma", "uniform", low=-0.3, high=0.3)]


def test_qmc_beats_monte_carlo_on_the_dipte_case():
    # The DiPTE model (gravity gradient on) with C_ma and sigma uncertain: P(Hill stable) about
    # 0.43. Plain Monte Carlo's standard error is known exactly, sqrt(P (1 - P) / N); scrambled
    # Sobol's is measured, (1) from the spread of the 16 scramblings of each run (pooled over 4
    # seeds: 60 degrees of freedom, so its relative sampling error is about 9 %), and (2) from
    # the errors of 8 runs against a 2^17-sample reference. Measured while writing the test:
    # QMC standard error / MC standard error = 0.42 at N = 16384. Asserting 0.7 leaves a
    # factor 1.7, about 7 sampling errors of (1): not a coin flip.
    n = 16 * 1024
    ref = uq.probability_of_stability(DIPTE_INPUTS, samples=16 * 8192, indices=False, seed=999)
    p = ref.probability["hill_stable"]["estimate"]
    assert 0.3 < p < 0.6
    mc_se = math.sqrt(p * (1 - p) / n)
    t = scipy.stats.t.ppf(0.975, 15)
    se, errors, mc_errors = [], [], []
    for seed in range(8):
        q = uq.probability_of_stability(DIPTE_INPUTS, samples=n, indices=False, seed=seed).probability["hill_stable"]
        se.append((q["high"] - q["low"]) / (2 * t))
        errors.append(q["estimate"] - p)
        m = uq.probability_of_stability(DIPTE_INPUTS, samples=n, indices=False, seed=seed, method="mc")
        mc_errors.append(m.probability["hill_stable"]["estimate"] - p)
    qmc_se = math.sqrt(np.mean(np.square(se[:4])))
    assert qmc_se < 0.7 * mc_se, (qmc_se, mc_se)
    # (2): the same against the reference, whose own error (about 3e-4) is small beside both.
    assert math.sqrt(np.mean(np.square(errors))) < 0.75 * mc_se
    # Each method's interval is honest: errors of the size it states (8 runs: within a factor
    # 2 either way covers the sampling error of an 8-run RMSE, about 25 %, several times).
    assert 0.5 < math.sqrt(np.mean(np.square(errors))) / qmc_se < 2
    assert 0.5 < math.sqrt(np.mean(np.square(mc_errors))) / mc_se < 2


def test_convergence_record_and_intervals_narrow():
    r = uq.probability_of_stability(DIPTE_INPUTS, samples=16 * 256, indices=False, seed=1)
    rows = r.summary["convergence"]
    assert [row["samples"] for row in rows] == [16 * 2 ** k for k in range(2, 9)]
    widths = [row["hill_stable"][2] - row["hill_stable"][1] for row in rows]
    assert widths[-1] < widths[0] / 4  # 64 times the samples: at least the Monte Carlo factor 8 / 2
    assert rows[-1]["hill_stable"][0] == r.probability["hill_stable"]["estimate"]


# --- the run's records ----------------------------------------------------------------------


def test_every_sample_kept_files_round_trip_and_threads_agree(tmp_path):
    inputs = DIPTE_INPUTS + [uq.distribution("inertia", "truncated_normal", mean=0.042, std=0.005, low=0.03, high=0.055)]
    r1 = uq.probability_of_stability(inputs, samples=16 * 16, seed=4, threads=1)
    r2 = uq.probability_of_stability(inputs, samples=16 * 16, seed=4, threads=2)
    for k in uq.FIELDS:
        np.testing.assert_array_equal(r1.results[k], r2.results[k])
    d = len(inputs)
    assert len(r1.values) == 256 * (d + 2)  # A, B and one AB_i per input
    assert r1.summary["evaluations"] == 256 * (d + 2)
    assert np.all((r1.values[:, 2] >= 0.03) & (r1.values[:, 2] <= 0.055))
    assert r1.summary["seed"] == 4 and r1.summary["method"] == "sobol"
    assert len(r1.summary["nearest_boundary"]["hill"]) == 10
    near = r1.summary["nearest_boundary"]["hill"][0]
    dist = np.abs(np.abs(r1.results["phi"][r1.block == 0]) - 1)
    assert abs(abs(near["phi"]) - 1) == dist.min()
    # The DiPTE model's coefficients are smooth between the profile's nodes: trusted, and said.
    assert r1.summary["error_estimate_trusted"] is True and near["error_estimate_trusted"] is True
    npz, js = tmp_path / "s.npz", tmp_path / "s.json"
    r1.save(npz=npz, json_path=js)
    back = uq.UqResult.load_npz(npz)
    np.testing.assert_array_equal(back.values, r1.values)
    for k in uq.FIELDS:  # rotation_number among them, bit for bit and of its dtype
        np.testing.assert_array_equal(back.results[k], r1.results[k])
        assert back.results[k].dtype == r1.results[k].dtype, k
    assert near["rotation_number"] == r1.results["rotation_number"][near["sample"]]
    assert json.loads(js.read_text())["probability"]["hill_stable"]["estimate"] == \
        r1.probability["hill_stable"]["estimate"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["s.json", "s.npz"]  # no temporary left


def test_solar_activity_samples_each_have_their_profile():
    # f107 re-tabulates: one tabulation per distinct value (plain Monte Carlo: all distinct).
    r = uq.probability_of_stability([uq.distribution("f107", "uniform", low=70.0, high=250.0),
                                     uq.distribution("cma", "uniform", low=-3.0, high=-1.0)],
                                    method="mc", samples=24, indices=False, seed=2)
    assert r.summary["tabulations"] == 24
    # A sample's phi is the model's with that sample's profile, built independently.
    i = 5
    f107, cma = r.samples[i]
    spec = _core.ModelSpec(profile=_core.solar_profile(float(f107)))
    one = dipte.chart.evaluate_points(["cma"], np.array([cma]), model=spec)
    assert one["phi"][0] == r.results["phi"][i]
    assert one["rotation_number"][0] == r.results["rotation_number"][i]


# --- bad input ---------------------------------------------------------------------------------


@pytest.mark.parametrize("kwargs, message", [
    (dict(name="inertia", distribution="normal", mean=0.04, std=0.01),
     r"normal distribution takes every real value, which leaves the valid range of inertia \(J \[kg m\^2\], > 0\)"),
    (dict(name="sigma", distribution="uniform", low=-1.5, high=0.5), r"leaves the valid range of sigma .* at -1.5"),
    (dict(name="f107", distribution="truncated_normal", mean=150, std=40, low=60, high=250), r"at 60"),
    (dict(name="cma", distribution="uniform", low=-1, high=-3), r"low = -1 must be below high = -3"),
    (dict(name="cmaa", distribution="uniform", low=-3, high=-1), r"did you mean 'cma'"),
    (dict(name="cma", distribution="gauss", mean=0, std=1), r"did you mean 'normal'"),
    (dict(name="cma", distribution="normal", mean=0), r"needs std"),
    (dict(name="cma", distribution="uniform", low=-3, high=-1, std=1), r"takes no std"),
    (dict(name="density_scale", distribution="lognormal", median=-1, log_std=0.1), r"median = -1 must be > 0"),
    (dict(name="sigma", distribution="lognormal", median=0.5, log_std=0.1), r"lognormal .* which leaves"),
])
def test_bad_distributions_through_the_api(kwargs, message):
    with pytest.raises(dipte.InputError, match=message):
        uq.distribution(**kwargs)


def test_bad_runs_through_the_api():
    with pytest.raises(dipte.InputError, match="scramblings .16. x a power of two"):
        uq.probability_of_stability(DIPTE_INPUTS, samples=1000)
    for batches in (0, 1, 65):  # Monte Carlo's convergence batches: 2..samples
        with pytest.raises(dipte.InputError, match=f"scramblings = {batches} must be >= 2 and at most samples = 64"):
            uq.probability_of_stability(DIPTE_INPUTS, samples=64, method="mc", scramblings=batches)
    with pytest.raises(dipte.InputError, match="'cma' has two distributions"):
        uq.probability_of_stability(DIPTE_INPUTS + DIPTE_INPUTS[:1], samples=32)
    with pytest.raises(dipte.InputError, match="no uncertain inputs"):
        uq.probability_of_stability([], samples=32)
    with pytest.raises(dipte.InputError, match=r"\['cma'\] both fixed and uncertain"):
        uq.probability_of_stability(DIPTE_INPUTS, samples=32, fixed={"cma": -1.0})
    with pytest.raises(dipte.InputError, match="confidence = 1.5"):
        uq.probability_of_stability(DIPTE_INPUTS, samples=32, confidence=1.5)
    with pytest.raises(dipte.InputError, match="unknown uncertain parameter 'cma' of the mathieu model"):
        uq.probability_of_stability(DIPTE_INPUTS, family="mathieu", samples=32)
    # An engine= that returns no rotation number (an older one's results) is refused, not filled in.
    def old_engine(names, values, progress):
        out = dipte.chart.evaluate_points(names, values)
        del out["rotation_number"]
        return out
    with pytest.raises(dipte.InputError, match=r"uq: the engine's result has no 'rotation_number' \(written before"):
        uq.probability_of_stability(DIPTE_INPUTS, samples=32, indices=False, engine=old_engine)
    # f107 replaces an embedded profile only.
    spec = _core.ModelSpec(profile=_core.DensityProfile.embedded("mean").__class__(
        list(_core.DensityProfile.embedded("mean").altitudes), list(_core.DensityProfile.embedded("mean").densities),
        source="my-profile.txt"))
    with pytest.raises(dipte.InputError, match="the model's profile is 'my-profile.txt'"):
        uq.probability_of_stability([uq.distribution("f107", "uniform", low=70.0, high=100.0)], model=spec,
                                    samples=32, indices=False)


def test_missing_scipy_names_the_extra(monkeypatch):
    monkeypatch.setitem(sys.modules, "scipy", None)  # import scipy now raises ImportError
    monkeypatch.setitem(sys.modules, "scipy.stats", None)
    with pytest.raises(ImportError, match=r"pip install 'dipte\[uq\]'"):
        uq.probability_of_stability(DIPTE_INPUTS, samples=32)


UQ_CONFIG = """
[uq]
samples = 64
indices = false
[[uq.inputs]]
name = "cma"
distribution = "uniform"
low = -5.0
high = -0.5
[[uq.inputs]]
name = "sigma"
distribution = "truncated_normal"
mean = 0.0
std = 0.2
low = -0.3
high = 0.3
"""


def test_configuration_round_trips_and_runs():
    c = _core.parse_config(UQ_CONFIG, "uq.toml")
    assert [d.name for d in c.uq_inputs] == ["cma", "sigma"]
    assert c.uq_options.samples == 64
    back = _core.parse_config(c.to_toml(), "again")
    assert [repr(d) for d in back.uq_inputs] == [repr(d) for d in c.uq_inputs]
    r = uq.from_config(c)
    direct = uq.probability_of_stability(list(c.uq_inputs), samples=64, indices=False)
    np.testing.assert_array_equal(r.results["phi"], direct.results["phi"])


@pytest.mark.parametrize("text, message", [
    ('[[uq.inputs]]\nname = "cma"\ndistribution = "uniform"\nlow = -1.0\nhigh = -3.0\n',
     r"uq.toml, line 1: uq.inputs: uniform distribution of 'cma': low = -1 must be below high = -3"),
    ('[[uq.inputs]]\nname = "cma"\ndistribution = "uniform"\nlo = -1.0\n', r"line 4: unknown key 'uq.inputs.lo'; did you mean 'uq.inputs.low'"),
    ('[[uq.inputs]]\nname = "J"\ndistribution = "uniform"\nlow = 0.01\nhigh = 0.05\n', r"unknown uncertain parameter 'J'"),
    ('[[uq.inputs]]\ndistribution = "uniform"\n', r"lacks 'name'"),
    ('[uq]\nmethod = "qmc"\n', r"uq.method = 'qmc' is not one of sobol, mc"),
    ('[uq]\nsampels = 3\n', r"did you mean 'uq.samples'"),
    ('[uq]\nconfidence = 1.0\n', r"uq.confidence = 1 is out of range"),
])
def test_bad_configurations(text, message):
    with pytest.raises(dipte.InputError, match=message):
        _core.parse_config(text, "uq.toml")


def test_configuration_checks_across_keys():
    c = _core.parse_config(UQ_CONFIG.replace("samples = 64", "samples = 100"), "uq.toml")
    with pytest.raises(dipte.InputError, match=r"\[uq\]: samples = 100 must be scramblings"):
        _core.check_config(c)
    c = _core.parse_config(UQ_CONFIG.replace('name = "cma"', 'name = "f107"').replace("low = -5.0", "low = 70.0")
                           .replace("high = -0.5", "high = 90.0"), "uq.toml").override("atmosphere.profile=/some/file.txt")
    with pytest.raises(dipte.InputError, match="not an embedded profile|is a file"):
        _core.check_config(c)


def test_cli_runs_writes_and_reports_errors(tmp_path, capsys):
    cfg = tmp_path / "uq.toml"
    cfg.write_text(UQ_CONFIG)
    npz, summary, plots = tmp_path / "out" / "s.npz", tmp_path / "out" / "s.json", tmp_path / "plots"
    code = cli.main(["uq", str(cfg), "--quiet", "--npz", str(npz), "--json-summary", str(summary),
                     "--plot-dir", str(plots), "--json", "--set", "uq.seed=7"])
    out = capsys.readouterr().out
    assert code == 0
    data = json.loads(out)
    assert data["seed"] == {"value": 7, "unit": "-"}  # --json: every number a quantity (docs/cli.md)
    assert 0 <= data["probability"]["hill_stable"]["estimate"]["value"] <= 1
    assert npz.exists() and summary.exists()
    assert sorted(p.name for p in plots.iterdir()) == ["uq_convergence.png", "uq_inputs.png"]
    # Errors: exit 1 and a message naming the key, before anything is computed or written.
    assert cli.main(["uq", str(cfg), "--quiet", "--set", "uq.samples=100"]) == 1
    assert "samples = 100 must be scramblings (16) x a power of two" in capsys.readouterr().err
    bad = tmp_path / "bad.toml"
    bad.write_text(UQ_CONFIG.replace('distribution = "uniform"', 'distribution = "uniformm"'))
    assert cli.main(["uq", str(bad), "--quiet"]) == 1
    assert "did you mean 'uniform'" in capsys.readouterr().err
    assert cli.main(["uq", "--quiet"]) == 1  # the defaults have no uncertain inputs
    assert "no uncertain inputs" in capsys.readouterr().err
    assert cli.main(["uq", str(cfg), "--quiet", "--npz", str(tmp_path / "x"), "--json-summary", str(tmp_path / "x")]) == 2
    assert "same file" in capsys.readouterr().err


def test_point_evaluation_equals_the_chart_bit_for_bit():
    # The public point API on a chart's cells (shuffled) gives the chart's numbers exactly,
    # for any thread count: one evaluator serves both.
    chart = dipte.stability_chart([dipte.axis("cma", -4, -1, 5), dipte.axis("sigma", -0.3, 0.3, 4)])
    cma, sigma = np.meshgrid(chart.axes["cma"], chart.axes["sigma"], indexing="ij")
    order = np.random.default_rng(0).permutation(cma.size)
    values = np.column_stack([cma.ravel()[order], sigma.ravel()[order]])
    for threads in (1, 2):
        p = dipte.chart.evaluate_points(["cma", "sigma"], values, threads=threads)
        for k in uq.FIELDS:
            np.testing.assert_array_equal(p[k], getattr(chart, k).ravel()[order])
    with pytest.raises(dipte.InputError, match=r"values must be an array of shape \(n, 2\)"):
        dipte.chart.evaluate_points(["cma", "sigma"], np.zeros((3, 3)))
    with pytest.raises(dipte.InputError, match="point 1 parameter 'sigma': sigma = 2 is out of range"):
        dipte.chart.evaluate_points(["cma", "sigma"], np.array([[-1.0, 0.0], [-1.0, 2.0]]))


# --- the whole support checked before sampling ---------------------------------------------------

def _never(names, values, progress=None):
    raise AssertionError("the engine was called: the support should have been refused before sampling")


@pytest.mark.parametrize("inputs, fixed, message", [
    # J = 0.042 and I_xx = 0.02/3 kg m^2 (the default vehicle): I_zz = 0.06 gives |I_zz - I_xx| > J.
    ([uq.distribution("inertia_zz", "uniform", low=0.038, high=0.06)], {},
     r"^uq: the uncertain inputs' samples reach inertia_zz = 0.06 \(the high end of its uniform range \[0.038, 0.06\]\), "
     r"where inertias J = 0.042, I_xx = 0.00666\d*, I_zz = 0.06 kg m\^2 are not those of a rigid body"),
    # A fixed I_xx is applied as the samples' are: J <= I_xx + I_zz fails at I_zz's low end.
    ([uq.distribution("inertia_zz", "uniform", low=0.02, high=0.04)], {"inertia_xx": 0.001},
     r"reach inertia_zz = 0.02 \(the low end of its uniform range \[0.02, 0.04\]\), where inertias J = 0.042, "
     r"I_xx = 0.001, I_zz = 0.02 kg m\^2 are not those of a rigid body"),
    # Both altitudes uncertain: the corner of the lowest apogee and the highest perigee.
    ([uq.distribution("perigee_km", "uniform", low=200.0, high=400.0),
      uq.distribution("apogee_km", "uniform", low=300.0, high=800.0)], {},
     r"reach perigee_km = 400 \(the high end .*\), apogee_km = 300 \(the low end .*\), where apogee_km = 300 is below "
     r"perigee_km = 400"),
    # J scaled down to 1e-300 (I_xx and I_zz with it): the weights overflow, and the message names J.
    ([uq.distribution("inertia", "uniform", low=1e-300, high=0.05)], {},
     r"reach inertia = 1e-300 \(the low end .*\), where the aerodynamic weights overflow: A s = S_ref l_ref\^2 s / "
     r"\(4 J\) = 2.5e\+295 1/kg from S_ref = 0.01 m\^2, l_ref = 0.1 m, J = 1e-300 kg m\^2"),
    # A lognormal I_zz reaches exp(+-8.21 log_std) times its median: at the low end J > I_xx + I_zz.
    ([uq.distribution("inertia_zz", "lognormal", median=0.042, log_std=0.05)], {},
     r"reach inertia_zz = 0.02786\d* \(the low end of its lognormal range \[0.02786\d*, 0.06331\d*\]\), where inertias "
     r"J = 0.042, I_xx = 0.00666\d*, I_zz = 0.02786\d* kg m\^2 are not those of a rigid body"),
])
def test_support_refused_before_sampling(inputs, fixed, message):
    with pytest.raises(dipte.InputError, match=message):
        uq.probability_of_stability(inputs, fixed=fixed, samples=64, scramblings=2, indices=False, engine=_never)


def test_support_inside_the_rules_runs():
    """Ranges whose every corner is a valid model pass the check and run (the corners are the
    extremes: the rigid-body rule is linear in the inertias)."""
    r = uq.probability_of_stability([uq.distribution("inertia_zz", "uniform", low=0.036, high=0.048),
                                     uq.distribution("apogee_km", "uniform", low=300.0, high=800.0)],
                                    samples=64, scramblings=2, indices=False)
    assert r.values[:, 0].min() >= 0.036 and r.values[:, 0].max() <= 0.048
    # An independent check of the boundary used: at I_zz = 0.048 |I_zz - I_xx| = 0.0413 <= J = 0.042.
    assert abs(0.048 - 0.02 / 3) <= 0.042 <= 0.048 + 0.02 / 3


def test_sampled_range_is_the_sampler_s():
    """The engine's bound on a normal quantile is scipy's at the sampler's extreme unit value,
    2^-53, and no unit value of either method lies outside [2^-53, 1 - 2^-53]."""
    assert _core.sampled_range(uq.distribution("cma", "normal", mean=0.0, std=1.0)) == pytest.approx(
        (scipy.special.ndtri(2.0 ** -53), -scipy.special.ndtri(2.0 ** -53)), rel=1e-15)
    lo, hi = _core.sampled_range(uq.distribution("inertia", "lognormal", median=2.0, log_std=0.5))
    assert lo == pytest.approx(2.0 * math.exp(0.5 * scipy.special.ndtri(2.0 ** -53)), rel=1e-14)
    assert hi == pytest.approx(2.0 * math.exp(-0.5 * scipy.special.ndtri(2.0 ** -53)), rel=1e-14)
    for method in ("sobol", "mc"):
        u, _ = uq.unit_samples(3, _core.UqOptions(method=method, samples=4096, scramblings=2, seed=1))
        assert u.min() >= 2.0 ** -53 and u.max() <= 1 - 2.0 ** -53


def test_support_of_the_configuration(tmp_path, capsys):
    """The same check on a configuration's [uq] section: `dipte config --check` and `dipte uq`
    refuse it at once, naming the input and the end of its range."""
    text = '[[uq.inputs]]\nname = "inertia_zz"\ndistribution = "uniform"\nlow = 0.038\nhigh = 0.06\n'
    with pytest.raises(dipte.InputError, match=r"^uq.inputs: the uncertain inputs' samples reach inertia_zz = 0.06"):
        _core.check_config(_core.parse_config(text, "uq.toml"))
    (tmp_path / "uq.toml").write_text(text)
    assert cli.main(["uq", str(tmp_path / "uq.toml"), "--quiet"]) == 1
    assert "dipte uq: error: uq.inputs: the uncertain inputs' samples reach inertia_zz = 0.06" in capsys.readouterr().err


@pytest.mark.parametrize("value, shown", [("nan", "nan"), ("inf", "inf"), ("-inf", "-inf")])
def test_non_finite_field_named_with_its_value(value, shown):
    text = f'[[uq.inputs]]\nname = "cma"\ndistribution = "uniform"\nlow = {value}\nhigh = -1.0\n'
    with pytest.raises(dipte.InputError, match=rf"^uq.toml, line 4: uq.inputs.low = {shown} must be a "
                                               r"finite number \(input 'cma'\)$"):
        _core.parse_config(text, "uq.toml")


def test_overflowing_weights_name_the_inputs():
    """J = 1e-300 kg m^2 (a rigid body, each inertia > 0) makes A = S l^2 / (4 J) infinite: the
    error names J and the other factors, not "weight 2 of b is -inf"."""
    config = _core.Config()
    for key in ("inertia_kg_m2", "inertia_xx_kg_m2", "inertia_zz_kg_m2"):
        config = config.override(f"vehicle.{key}=1e-300")
    with pytest.raises(dipte.InputError, match=r"the aerodynamic weights overflow: .*J = 1e-300 kg m\^2") as info:
        dipte.chart.evaluate_points(["cma"], np.array([[-2.0]]), _core.model_from_config(config))
    assert "weight 2 of b" not in str(info.value)
