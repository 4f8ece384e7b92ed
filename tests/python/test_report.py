"""`dipte analyze`: the report from the installed package at reduced resolution;
results.json traced to the engine; the page in headless Chromium; bad input and Ctrl-C."""
from __future__ import annotations

import json
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import cli
from dipte import report as report_module
from dipte.fit import PAPER_CHOICE

from spec_reference import Reference


@pytest.fixture
def quick_report(default_quick_report):
    """(Report, folder) of the default quick report (conftest.py: one per test process)."""
    return default_quick_report


def test_outputs_exist(quick_report):
    rep, out = quick_report
    assert (out / "report.html").stat().st_size > 100_000
    for name, path in rep.figure_files.items():
        assert path.parent == out and path.stat().st_size > 10_000, name
        assert path.stat().st_mode & 0o777 == 0o644, name  # an ordinary file, not mkstemp's 0600
    assert not list(out.glob(".dipte-partial-*"))
    json.loads((out / "results.json").read_text())


def test_results_trace_to_the_engine(quick_report, golden):
    rep, out = quick_report
    R = json.loads((out / "results.json").read_text())
    value, tol = golden("dipte_period_s")
    assert abs(R["orbit"]["period"]["value"] - value) <= tol and R["orbit"]["period"]["unit"] == "s"
    # The verdict's model: aerodynamics and gravity gradient (period doubling, |phi| ~ 10^2);
    # the paper's aerodynamics-only model beside it (with the co-rotating atmosphere just past the
    # period-doubling boundary, phi = -1.0435; stable, 0.98689, in the atmosphere at rest).
    assert R["floquet"]["error_estimate_trusted"] is True and R["charts"]["cma_w"]["error_estimate_trusted"] is True
    model = dipte.make_model(forcing="none")
    assert R["floquet"]["phi"]["value"] == dipte.analyze_point(model).phi
    assert R["floquet"]["hill_class"] == "period_doubling"
    # The independent value: Hill's monodromy from the formulas' b(t) (spec_reference.py, RK4
    # Richardson-extrapolated, bound err). Measured: 3e-11 (design point) and 9e-11
    # (aerodynamics only) of max(1, |phi|) apart; 1e-8 leaves room for the fast path's error
    # elsewhere (2.5e-9 at density_scale 0.5) and is 10^9 times tighter than "|phi| > 10".
    for phi, ref in ((R["floquet"]["phi"]["value"], Reference()),
                     (R["floquet"]["aerodynamics_only"]["phi"]["value"], Reference(gravity_gradient=False))):
        X, err = ref.hill_monodromy()
        assert phi == pytest.approx(np.trace(X) / 2, abs=1e-8 * max(1.0, abs(phi)) + err)
    assert R["floquet"]["model"] == "aerodynamics and gravity gradient"
    aero = dipte.analyze_point(dipte.make_model(forcing="none", gravity_gradient=False))
    assert R["floquet"]["aerodynamics_only"]["phi"]["value"] == aero.phi
    assert R["floquet"]["aerodynamics_only"]["hill_class"] == aero.hill.classification == "period_doubling"
    # The margins' roots lie on the boundary: |phi| = 1 to 1e-9 (where there is one).
    found = 0
    for p, m in R["floquet"]["margins"].items():
        for side in ("phi_at_below", "phi_at_above"):
            if m[side]["value"] is not None:
                assert abs(m[side]["value"] - 1) < 1e-9, (p, side)
                found += 1
    assert found >= 3
    assert R["floquet"]["margins"]["cma"]["above"]["value"] > -1.635
    assert R["floquet"]["cma_for_hill_stability"]["value"] < -1.635
    # Lyapunov's interval at the design w equals the engine's and lies inside the exact
    # first stable band (its condition is sufficient, not necessary).
    ly = R["lyapunov"]
    direct_ly = dipte.floquet.lyapunov_reduction(dipte.make_model(gravity_gradient=False))
    assert ly["cma_low"]["value"] == direct_ly.cma_low and ly["cma_high"]["value"] == direct_ly.cma_high
    assert ly["first_stable_band_low"]["value"] < ly["cma_low"]["value"] < ly["cma_high"]["value"] <= 0
    assert ly["lyapunov_number"]["value"] > 4 and not ly["lyapunov_stable"]  # the design point is outside it
    # The pitch run (quick: 5 orbits) equals a direct run.
    direct = dipte.run_pitch(dipte.make_model(), orbits=5.0)
    assert R["pitch"]["exact_kepler"]["final_alpha"]["value"] == pytest.approx(direct.alpha_deg[-1], abs=1e-12)
    # The fit table equals the fit module's.
    rows = dipte.fit.density_fit_table(dipte.Orbit.from_altitudes_km(700, 200), dipte.orbit.DensityProfile.embedded(),
                                   harmonics=(5, 10))
    assert [r["held_out_max_rel"]["value"] for r in R["fit_table"]] == [r.held_out_max_rel for r in rows]
    # Every number carries a unit.
    def walk(node):
        if isinstance(node, dict):
            if "value" in node:
                assert "unit" in node
            for v in node.values():
                walk(v)
        elif isinstance(node, list):
            for v in node:
                walk(v)
    walk(R)


def test_three_axes_section(quick_report):
    """The verdict for all three axes with their margins, the (k_R, k_Y) chart with the design
    point and the three-axis run, every number a {value, unit} object traced to the engine."""
    rep, out = quick_report
    R = json.loads((out / "results.json").read_text())
    t = R["three_axes"]
    spec = dipte._core.model_from_config(dipte.Config())
    v = spec.vehicle
    assert t["roll_yaw"]["classification"] == "neutral" and t["roll_yaw"]["repeated_multiplier"] == 1
    assert t["roll_yaw"]["spectral_radius"]["unit"] == "per orbit"
    assert t["pitch"]["hill_class"] == R["floquet"]["hill_class"]
    assert t["pitch"]["margins"]["cma"]["distance"] == R["floquet"]["margins"]["cma"]["distance"]
    assert set(t["roll_yaw_margins"]) == {"inertia_zz"}  # quick: the cheapest (floquet.ROLL_YAW_QUICK_PARAMETERS)
    zz = t["roll_yaw_margins"]["inertia_zz"]
    assert zz["design_class"] == "neutral" and zz["above"]["unit"] == "kg m^2"
    assert zz["above"]["value"] - v.inertia_zz <= 2e-3 * v.inertia_zz  # the knife edge
    assert t["inertia_ratios"]["k_roll"]["value"] == pytest.approx((v.inertia - v.inertia_zz) / v.inertia_xx)
    assert t["inertia_ratios"]["k_yaw"]["value"] == pytest.approx((v.inertia - v.inertia_xx) / v.inertia_zz)
    assert t["roll_yaw_chart"]["cells"]["value"] == 16  # quick: 4 x 4
    assert t["attitude"]["moment_model"] == "small_angle" and t["attitude"]["max_abs_roll"]["unit"] == "deg"
    assert {"roll_yaw_chart", "attitude_history"} <= set(rep.figure_files)
    page = (out / "report.html").read_text()
    assert 'id="three_axes"' in page and "k_R" in page


def test_paper_vs_dipte_rows(quick_report):
    rep, _ = quick_report
    rows = {r["item"]: r["number"]["value"] for r in rep.results["paper_vs_dipte"]}
    assert len(rows) == 14
    assert rows["the whole model"] < -1  # period doubling with the gravity gradient
    assert rows["theta(nu) (Eq. theta)"] == pytest.approx(3.0, abs=0.1)
    assert rows["sn-only basis"] > 1
    assert rows["3-D surfaces in C_mq, C_madot"] is None  # a statement of the model, not a measurement
    assert rows["k_2"] != 0.0  # the paper's non-periodic fit
    # The engine's k2 of that fit is int b's term in w, (A s / 2) [rho_fit v]_0^T with v the
    # inertial speed (the paper's still air): the closed form of int d'/2 over a period.
    spec = dipte._core.model_from_config(dipte.Config())  # the fixture's
    orbit = dipte._core.spec_orbit(spec)
    T = orbit.period
    H = max(r["harmonics"] for r in rep.results["fit_table"])
    samples = dipte.orbit.sample_orbit(orbit, spec.profile)
    sn = dipte.fit.fit_basis(samples.time, samples.density, T, harmonics=H, **PAPER_CHOICE).series
    A = spec.vehicle.reference_area * spec.vehicle.reference_length**2 / (4 * spec.vehicle.inertia)
    rho_v = [sn.values(np.array([t]))[0] * orbit.state(t).speed for t in (0.0, T)]
    assert rows["k_2"] == pytest.approx(0.5 * A * spec.density_scale * (rho_v[1] - rho_v[0]), rel=1e-9)
    assert rows["speed (Eq. sp)"] > 0.01


def test_inputs_toml_reproduces_the_run(quick_report):
    _, out = quick_report
    config = dipte.load_config(str(out / "inputs.toml"))
    assert config.to_toml() == dipte.Config().to_toml()


def test_report_html_is_self_contained(quick_report):
    rep, out = quick_report
    page = (out / "report.html").read_text()
    assert not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", page)
    assert page.count("<img ") == len(rep.figure_files)
    assert page.count('src="data:image/png;base64,') == len(rep.figure_files)
    # The linear model's reach is flagged exactly when a run exceeds it.
    beyond = rep.results["pitch"]["beyond_small_angles"]
    assert ("Beyond small angles" in page) == bool(beyond)
    # The numbers on the page come from results.json (rounded to the page's digits).
    assert f"phi = {report_module._number(rep.results['floquet']['phi']['value'])}" in page
    # A damped spectral radius just below 1 (the aerodynamics-only model's) reads apart from 1.
    radii = re.findall(r"max \|lambda_D\| =\s*([-0-9.e]+) per orbit", page)
    assert len(radii) >= 2 and all(float(r) != 1.0 for r in radii), radii


def test_report_renders_in_headless_chromium(quick_report):
    _, out = quick_report
    browser = shutil.which("chromium") or shutil.which("chromium-browser")
    assert browser, "chromium is installed by scripts/setup.sh"
    proc = subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                           "--virtual-time-budget=10000", "--dump-dom", (out / "report.html").as_uri()],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-2000:]
    images = re.search(r'data-images="([^"]*)"', proc.stdout)
    resources = re.search(r'data-resources="([^"]*)"', proc.stdout)
    assert images and resources, "the page's load probe ran"
    sizes = images.group(1).split()
    assert len(sizes) == len(quick_report[0].figure_files)
    for s in sizes:  # every figure decoded and is shown at a non-zero size
        loaded, natural, shown = s.split(":")
        assert loaded == "ok" and all(int(x) > 0 for x in natural.split("x") + shown.split("x")), s
    assert resources.group(1) == "0", "the page made network requests"
    # Every link resolves: the table of contents names every section, each by an anchor the
    # page has (the probe looked each one up in the rendered document).
    links = re.search(r'data-links="([^"]*)"', proc.stdout).group(1).split()
    sections = re.findall(r'<section id="([^"]+)"><h2>', (out / "report.html").read_text())
    assert len(sections) >= 10 and [link.split(":", 1)[1] for link in links] == [f"#{s}" for s in sections]
    assert all(link.startswith("ok:") for link in links), [link for link in links if not link.startswith("ok:")]


def _tables(page: str) -> list:
    """Every <table> of the page as (header cells, data rows), tags stripped."""
    import html
    strip = lambda cell: html.unescape(re.sub(r"<[^>]+>", " ", cell)).strip()
    tables = []
    for table in re.findall(r"<table>(.*?)</table>", page, flags=re.S):
        rows = re.findall(r"<tr>(.*?)</tr>", table, flags=re.S)
        head = [strip(c) for c in re.findall(r"<th>(.*?)</th>", rows[0], flags=re.S)]
        body = [[strip(c) for c in re.findall(r"<td>(.*?)</td>", r, flags=re.S)] for r in rows[1:]]
        tables.append((head, body))
    return tables


NUMBER = re.compile(r"^[-+]?(\d[\d,]*)(\.\d+)?(e[-+]?\d+)?$")


def _significant_digits(text: str) -> int:
    m = NUMBER.match(text)
    digits = (m.group(1).replace(",", "") + (m.group(2) or "")[1:]).lstrip("0")
    return len(digits.rstrip("0")) if m.group(2) is None and m.group(3) is None else len(digits)


def test_every_table_column_has_units_and_numbers_are_rounded(quick_report):
    """A number in a table has its unit in its column's header ('[unit]') or in the row's unit
    column; it shows at most the page's 4 significant digits, except a stability boundary,
    which shows enough to tell it apart from the design point (two digits of the distance)."""
    rep, out = quick_report
    tables = _tables((out / "report.html").read_text())
    assert len(tables) >= 7
    checked = 0
    for head, body in tables:
        unit_column = "unit" in head
        for row in body:
            assert len(row) == len(head), (head, row)
            for name, cell in zip(head, row):
                if not NUMBER.match(cell) or name in ("harmonics H [-]",):
                    continue
                assert unit_column or re.search(r"\[[^\]]+\]", name), (head, name, cell)
                near_one = row[0].replace(" ", "_") in report_module.NEAR_ONE
                if "," not in cell and "boundary" not in name and not near_one:
                    assert _significant_digits(cell) <= report_module.DIGITS, (name, cell)
                checked += 1
    assert checked > 100
    # The margins' boundaries are shown closer to their values than 5 % of their distance from
    # the design point (so that a boundary reads apart from the design value beside it).
    margins = next(body for head, body in tables if "boundary below" in head)
    found = 0
    for row in margins:
        m = rep.results["floquet"]["margins"][row[0]]
        for cell, side in ((row[2], "below"), (row[3], "above")):
            if m[side]["value"] is not None:
                assert abs(float(cell.replace(",", "")) - m[side]["value"]) <= 0.05 * m["distance"]["value"], (row, side)
                found += 1
    assert found >= 3


def test_number_formatting():
    n = report_module._number
    assert [n(700.0), n(-10.0), n(0.19404), n(6828.13), n(-128.4575)] == ["700", "-10", "0.194", "6828", "-128.5"]
    assert [n(1.5034e12), n(2.35e-18), n(9.99e-4), n(1234567.0), n(0.0)] == ["1.503e12", "2.35e-18", "9.99e-4",
                                                                            "1.235e6", "0"]
    assert n(-1.63482, 6) == "-1.63482"
    # Enough digits to resolve a boundary 2e-4 from the design point at -1.635: 6.
    assert report_module._digits_to_resolve({"value": -1.6348}, {"value": 2e-4}) == 6
    assert report_module._digits_to_resolve({"value": 0.0367}, {"value": 0.005}) == report_module.DIGITS
    # A multiplier just inside the unit circle is not shown as 1.
    radius = {"value": 0.9999947, "unit": "per orbit"}
    assert report_module._fmt(radius) == "1 per orbit"
    assert report_module._fmt(radius, near_one=True) == "0.9999947 per orbit"
    assert report_module._fmt({"value": -128.4575, "unit": "-"}, near_one=True) == "-128.5"


def test_unwritable_outdir_fails_before_computing(tmp_path, capsys):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    # Before computing: the engine made no interruption check (the test hook counts them;
    # any model evaluation, fit or chart makes many).
    dipte._core._signal_at_check(sys.maxsize, signal.SIGINT)  # counting only
    try:
        assert cli.main(["analyze", "--quick", "--quiet", "-o", str(blocker / "report")]) == 1
    finally:
        checks = dipte._core._signal_at_check(0, 0)
    assert checks == 0
    assert "cannot write the report" in capsys.readouterr().err


def test_bad_config_names_the_key(tmp_path, capsys):
    f = tmp_path / "bad.toml"
    f.write_text("[pitch]\norbit = 50\n")
    assert cli.main(["analyze", str(f), "-o", str(tmp_path / "r")]) == 1
    assert "unknown key 'pitch.orbit'; did you mean 'pitch.orbits'?" in capsys.readouterr().err
    f.write_text("[vehicle]\ninertia_kg_m2 = 0.0\n")
    assert cli.main(["analyze", str(f), "-o", str(tmp_path / "r")]) == 1
    assert "vehicle.inertia_kg_m2 = 0 is out of range" in capsys.readouterr().err
    assert not (tmp_path / "r" / "report.html").exists()


def test_interrupted_run_leaves_no_half_written_report(tmp_path, monkeypatch, default_quick_results):
    """Ctrl-C while the report's files are being written (at its third figure, some files already
    staged): nothing published, and an earlier report in the folder left as it was. The computed
    results are the shared quick run's (conftest.py), so that only the render is repeated; a
    signal during the computation is test_a_signal_during_a_real_run_leaves_no_report's."""
    from dipte import plots
    out = tmp_path / "r"
    saved = []
    save = plots.save_figure

    def save_until_the_third(fig, path):
        saved.append(path)
        if len(saved) % 3 == 0:
            raise KeyboardInterrupt
        return save(fig, path)

    monkeypatch.setattr(report_module, "compute", lambda config, quick, quiet: default_quick_results)
    monkeypatch.setattr(plots, "save_figure", save_until_the_third)
    with pytest.raises(KeyboardInterrupt):
        dipte.analyze(dipte.Config(), out, quick=True)
    assert len(saved) == 3 and all(".dipte-partial-" in str(p) for p in saved)
    assert not out.exists()  # nothing published, and the folder it made is gone
    # Into a folder that already holds a report: the earlier files stay as they were.
    out.mkdir()
    (out / "report.html").write_text("earlier")
    with pytest.raises(KeyboardInterrupt):
        dipte.analyze(dipte.Config(), out, quick=True)
    assert len(saved) == 6
    assert [p.name for p in out.iterdir()] == ["report.html"] and (out / "report.html").read_text() == "earlier"


@pytest.mark.parametrize("signum, code, word", [("SIGINT", 130, "interrupted"), ("SIGTERM", 143, "terminated")])
def test_a_signal_during_a_real_run_leaves_no_report(tmp_path, signum, code, word):
    """SIGINT or SIGTERM to `dipte analyze` mid-run: exit 130 or 143, a message, nothing
    published and nothing left behind (not even the output folder it made)."""
    import os
    import signal
    import sys
    out = tmp_path / "r"
    proc = subprocess.Popen([sys.executable, "-m", "dipte.cli", "analyze", "--quick", "-o", str(out)],
                            stderr=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    # Wait for the pitch stage (figures are already staged by then), then signal.
    seen = ""
    while "[4/" not in seen:  # the stage count is the report's (11 with the three axes)
        line = proc.stderr.readline()
        assert line, f"analyze ended before the pitch stage: {seen}"
        seen += line
    try:
        os.kill(proc.pid, getattr(signal, signum))
        _, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == code, (proc.returncode, err)
    assert f"{word}; nothing written" in err
    assert not out.exists() and not list(tmp_path.glob("**/.dipte-partial-*"))


def test_verdict_names_an_unstable_or_undamped_design_point():
    """The one-line verdict says what the design point is before how robust it is."""
    class Point:
        def __init__(self, cls, phi, radius):
            self.hill = type("H", (), {"classification": cls})()
            self.phi, self.damped_spectral_radius, self.asymptotically_stable = phi, radius, radius < 1
    v = report_module._verdict
    assert v(Point("period_doubling", -2.3, 4.4), 0.3, 0.3, False, 0.036).startswith(
        "unstable at the design point (period_doubling, phi = -2.3): the nearest stability boundary is 3.6 % away")
    assert v(Point("boundary", 1.0, 1.0), 0, 0, False, None).startswith("on the stability boundary (phi = 1)")
    assert v(Point("stable", 0.5, 1.01), 1, 1, True, None).startswith("bounded but not damped (max |lambda_D| = 1.01")
    assert v(Point("stable", 0.5, 0.9), 1, 1, True, 0.2).startswith("robust")
    assert v(Point("stable", 0.5, 0.9), 0.5, 1, True, 0.002).startswith("fragile: the nearest stability boundary is 0.2 %")


def test_report_honours_the_density_scale_and_fit_samples():
    """At density_scale = 2 the report's design-point phi is the chart cell's (one model), and
    the fit table uses the configured samples."""
    config = dipte.Config().override("atmosphere.density_scale=2").override("model.fit_samples=256")
    results = dipte.report.compute(config, quick=True)
    phi = results.numbers["floquet"]["phi"]["value"]
    spec = dipte.config.model_from_config(config)
    cell = dipte.stability_chart([dipte.chart.SweepAxis("cma", [-1.635]), dipte.chart.SweepAxis("damping_sum", [-10.0])],
                                 model=spec).phi[0, 0]
    assert phi == pytest.approx(cell, rel=2e-8)
    # The independent value: Hill's monodromy of the formulas with the density doubled.
    X, err = Reference(density_scale=2.0).hill_monodromy()
    assert phi == pytest.approx(np.trace(X) / 2, abs=1e-8 * max(1.0, abs(phi)) + err)
    assert results.numbers["design_point"]["density_scale"]["value"] == 2.0
    unscaled = dipte.analyze_point(dipte.make_model(forcing="none")).phi
    assert abs(phi - unscaled) > 1e-3 * abs(unscaled)
    rows = dipte.fit.density_fit_table(dipte.Orbit.from_altitudes_km(700, 200), dipte.orbit.DensityProfile.embedded(),
                                   harmonics=(5, 10), samples=256)
    assert [r["held_out_max_rel"]["value"] for r in results.numbers["fit_table"]] == [r.held_out_max_rel for r in rows]


def test_a_second_analyze_into_the_same_folder_is_refused(tmp_path, monkeypatch):
    """While one run holds the folder, another fails at once and touches nothing."""
    out = tmp_path / "r"
    out.mkdir()
    lock = report_module._lock_folder(out)
    try:
        with pytest.raises(OSError, match="another dipte analyze is writing"):
            dipte.analyze(dipte.Config(), out, quick=True)
    finally:
        lock.close()
    assert [p.name for p in out.iterdir()] == [".dipte-lock"]


def test_json_output_is_standard(capsys, monkeypatch):
    """--json prints null where a figure is not a number (RFC 8259 has no NaN)."""
    import json as json_module
    # The roll-yaw margins' searches (about 30 s of CPU at the defaults) are not this test's: one
    # parameter at the quick settings (their output: test_roll_yaw_three_axes.py).
    monkeypatch.setattr(cli, "roll_yaw_margins", lambda spec, curve: dipte.floquet.roll_yaw_margins(
        spec, curve, ("inertia_zz",), quick=True))
    assert cli.main(["floquet", "--json", "--margins"]) == 0
    text = capsys.readouterr().out
    assert "NaN" not in text
    out = json_module.loads(text)
    # Period doubling (phi = -128.46): rho is the odd integer 7 of its instability interval.
    assert out["rotation_number"] == {"value": 7.0, "unit": "half-turns per orbit"}
    assert out["margin_damping_sum"]["distance"] == {"value": None, "unit": "-"}  # no boundary within w +- 50
    assert out["margin_inertia"]["searched_span"]["unit"] == "kg m^2"  # the parameter's unit
    # The margins are about the forced periodic motion, which moves with the parameter: never
    # guaranteed (docs/model.md, "Margins about the periodic motion"); about alpha = 0 the C_ma
    # search is (rho is monotone in C_ma there).
    assert out["margin_cma"]["about"] == "periodic_motion" and out["margin_cma"]["guaranteed"] is False
    assert cli.main(["floquet", "--json", "--margins", "--margins-about", "alpha0"]) == 0
    out = json_module.loads(capsys.readouterr().out)
    assert out["margin_cma"]["about"] == "alpha_zero"
    assert out["margin_cma"]["guaranteed"] is True and out["margin_damping_sum"]["guaranteed"] is False


def test_a_closed_pipe_ends_quietly():
    import subprocess
    import sys
    # 10 MB of output into `head -n 1`: far more than a pipe holds, so the writer meets the
    # closed pipe (a main() that prints that much stands in for a long --json listing).
    code = ("import dipte.cli as c; c.main = lambda argv=None: [print('x' * 99) for _ in range(100000)] and 0; "
            "c.entry()")
    run = subprocess.run(f'{sys.executable} -c "{code}" | head -n 1; echo "status ${{PIPESTATUS[0]}}"', shell=True,
                         executable="/bin/bash", capture_output=True, text=True)
    assert run.stderr == "", run.stderr
    assert run.stdout.splitlines() == ["x" * 99, "status 141"]


def test_inputs_toml_reproduces_a_custom_profile_run_from_another_folder(tmp_path):
    """A run on a profile file given by a relative path: inputs.toml names a copy beside it
    (by a path relative to its own folder) and says quick mode; with the report folder moved
    and rerun from another working folder it gives the same numbers."""
    import sys
    here, elsewhere = tmp_path / "here", tmp_path / "elsewhere"
    here.mkdir(), elsewhere.mkdir()
    profile = dipte.orbit.DensityProfile.embedded("high")
    rows = "\n".join(f"{h / 1e3:.1f} {r!r}" for h, r in zip(profile.altitudes, profile.densities))
    (here / "my_profile.txt").write_text("# test profile: the embedded 'high' table\n" + rows + "\n")
    run = lambda cwd, *argv: subprocess.run([sys.executable, "-m", "dipte.cli", "analyze", "--quick", "--quiet",
                                             *argv], cwd=cwd, capture_output=True, text=True)
    first = run(here, "--set", "atmosphere.profile=my_profile.txt", "-o", "out")
    assert first.returncode == 0, first.stderr
    out = here / "out"
    inputs = (out / "inputs.toml").read_text()
    assert "--quick" in inputs.splitlines()[1] and (out / "profile-my_profile.txt").exists()
    assert (out / "profile-my_profile.txt").read_text() == (here / "my_profile.txt").read_text()
    assert 'profile = "profile-my_profile.txt"' in inputs  # relative: the folder can move
    (here / "my_profile.txt").unlink()  # the copy alone must be enough
    moved = tmp_path / "moved" / "report"
    moved.parent.mkdir()
    out.rename(moved)
    second = run(elsewhere, "../moved/report/inputs.toml", "-o", "again")  # a relative path to it, too
    assert second.returncode == 0, second.stderr
    a = json.loads((moved / "results.json").read_text())
    b = json.loads((elsewhere / "again" / "results.json").read_text())
    assert a["atmosphere"].pop("source") == "my_profile.txt"
    assert b["atmosphere"].pop("source") == "../moved/report/profile-my_profile.txt"
    assert b["meta"]["quick"] is True
    # Everything but the run times is the same: the same inputs through the same engine.
    drop = lambda node: ({k: drop(v) for k, v in node.items() if k != "seconds"} if isinstance(node, dict)
                         else [drop(v) for v in node] if isinstance(node, list) else node)
    assert drop(a) == drop(b)
