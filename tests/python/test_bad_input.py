"""Bad input gets a dipte error that names the value, never a silent wrong result, a
traceback from deeper down or a wrapped-around number."""
from __future__ import annotations

import re
import signal
import sys
from pathlib import Path

import numpy as np
import pytest

import dipte


def test_unbound_orbit_is_refused():
    with pytest.raises(dipte.InputError, match="bound orbit needs e < 1"):
        dipte.Orbit.from_altitudes_km(1e30, 200)


def test_hill_spectrum_needs_a_positive_period():
    with pytest.raises(dipte.InputError, match="period T must be > 0, got -1"):
        dipte.floquet.hill_spectrum(2.0, period=-1)


def test_chart_bytes_does_not_wrap_around():
    with pytest.raises(dipte.InputError, match="more bytes than a size_t counts"):
        dipte._core.chart_bytes(2**62)


def test_progress_must_be_callable():
    with pytest.raises(dipte.InputError, match="progress must be a callable"):
        dipte._core.sweep_mathieu(dipte.chart.MathieuChartSpec(axes=[dipte.chart.SweepAxis("a", [1.0]),
                                                               dipte.chart.SweepAxis("q", [0.0])]), progress=3)


def test_absurd_step_counts_are_refused_before_any_allocation():
    with pytest.raises(dipte.InputError, match="steps per period"):
        dipte.analyze_point(dipte.floquet.MathieuSystem(1.0, 0.5), "fast", fast=dipte.floquet.FastOptions(theta=1e-30))


@pytest.mark.parametrize("path, message", [("/tmp", "is a directory, not a file"),
                                           ("/dev/zero", "is larger than 1 MiB")])
def test_configuration_files(path, message):
    with pytest.raises(dipte.InputError, match=message):
        dipte.load_config(path)


def test_nul_bytes_in_paths_and_overrides():
    with pytest.raises(dipte.InputError, match=r"contains a NUL byte"):
        dipte.load_config("/etc/hostname\0.toml")
    with pytest.raises(dipte.InputError, match=r"NUL byte"):
        dipte.Config().override("atmosphere.profile=a\0b")
    with pytest.raises(dipte.InputError, match=r"contains a NUL byte"):
        dipte.orbit.DensityProfile.from_file("/etc/hostname\0x")


def test_latin1_and_bom_profiles(tmp_path):
    """A Latin-1 comment is kept readable (its byte as \\xNN), a Latin-1 cell is an error that
    names it, and a UTF-8 byte-order mark before the first row is accepted."""
    good = tmp_path / "latin1.txt"
    good.write_bytes(b"# measured at M\xfcnchen\n200 2.5e-10\n700 6.2e-14\n")
    p = dipte.orbit.DensityProfile.from_file(str(good))
    assert p.provenance == ["measured at M\\xfcnchen"]
    bad = tmp_path / "bad.txt"
    bad.write_bytes(b"200 2.5e-10\n700 6.2e\xb014\n")
    with pytest.raises(dipte.InputError, match=r"line 2: density '6.2e\\xb014' is not a number"):
        dipte.orbit.DensityProfile.from_file(str(bad))
    bom = tmp_path / "bom.txt"
    bom.write_bytes(b"\xef\xbb\xbf200 2.5e-10\n700 6.2e-14\n")
    assert dipte.orbit.DensityProfile.from_file(str(bom)).min_altitude == 200e3


def test_long_lines_are_cut_in_messages(tmp_path):
    f = tmp_path / "long.txt"
    f.write_text("200 2.5e-10 " + "x" * 1_000_000 + "\n")
    with pytest.raises(dipte.InputError) as info:
        dipte.orbit.DensityProfile.from_file(str(f))
    assert len(str(info.value)) < 500 and "bytes)" in str(info.value)


def test_memory_limits_hold_before_allocation():
    """Axes of 1e8 values each are refused before they exist; the step tables count against
    the limit too (one cell at theta 5e-7 asked for gigabytes)."""
    import subprocess
    import sys
    code = (
        "import dipte\n"
        "c = dipte.Config().override(\"sweep.axes=[{name='cma',start=-1.0,stop=0.0,num=100000000,scale='linear'},"
        "{name='damping_sum',start=-1.0,stop=0.0,num=100000000,scale='linear'}]\")\n"
        "try:\n"
        "    dipte.chart.chart_spec(c)\n"
        "except dipte.InputError as e:\n"
        "    print('refused:', e)\n"
        "c = dipte.Config().override('sweep.max_memory_mb=1').override('sweep.theta=5.2e-7')\n"
        "c = c.override(\"sweep.axes=[{name='cma',start=-1.0,stop=-1.0,num=1,scale='linear'}]\")\n"
        "try:\n"
        "    dipte._core.sweep_dipte(dipte.chart.chart_spec(c))\n"
        "except dipte.InputError as e:\n"
        "    print('refused:', e)\n"
        # VmHWM, this process's own peak since its exec: ru_maxrss keeps the peak of the image it
        # replaced (a forked pytest worker that ran large tests before, 557 MiB in one CI run).
        "hwm = [l for l in open('/proc/self/status') if l.startswith('VmHWM:')][0]\n"
        "print('peak', int(hwm.split()[1]) // 1024)\n")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    lines = run.stdout.splitlines()
    assert run.returncode == 0, run.stderr
    assert "above sweep.max_memory_mb" in lines[0]
    assert "within the memory limit" in lines[1]
    assert int(lines[2].split()[1]) < 300, lines  # MiB: the interpreter, numpy and the engine


def test_importing_plots_leaves_the_backend_alone():
    import subprocess
    import sys
    code = ("import matplotlib; matplotlib.use('svg'); import dipte.plots, dipte.report; "
            "print(matplotlib.get_backend())")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "svg"


def test_override_takes_one_value():
    with pytest.raises(dipte.InputError, match="one TOML value, with nothing after it"):
        dipte.Config().override("orbit.apogee_km=800.0\n[z]")


def test_dipte_sweep_command_honours_output_and_checks_plot(tmp_path):
    from dipte import cli
    axes = "sweep.axes=[{name='cma',start=-2.0,stop=-1.0,num=2,scale='linear'},{name='damping_sum',start=-2.0,stop=-1.0,num=2,scale='linear'}]"
    out = tmp_path / "from_config.csv"
    assert cli.main(["sweep", "--set", axes, "--set", f"output.csv={out}", "--quiet"]) == 0
    assert out.exists()
    same = tmp_path / "same"
    assert cli.main(["sweep", "--set", axes, "--csv", str(same), "--npz", str(same), "--quiet"]) == 2  # usage
    assert cli.main(["sweep", "--set", axes, "--plot", str(tmp_path / "chart"), "--quiet"]) == 1
    assert cli.main(["sweep", "--set", axes, "--csv", str(tmp_path), "--quiet"]) == 1
    assert not same.exists() and not (tmp_path / "chart").exists()


def test_npz_readers_refuse_what_dipte_did_not_write(tmp_path):
    """Every .npz reader gives an InputError naming the file and the array for a file that is
    not what dipte wrote (tests/fuzz/fuzz_npz.py fuzzes them; its first finding is here)."""
    import io
    import zipfile

    import numpy as np
    from dipte import aero, uq
    corpus = Path(__file__).resolve().parents[1] / "fuzz" / "corpus" / "npz"
    chart = (corpus / "chart.npz").read_bytes()
    assert dipte.chart.Chart.load_npz(io.BytesIO(chart)).phi.shape == (3, 2)  # the seed itself reads
    member = io.BytesIO()
    with zipfile.ZipFile(member, "w") as z:
        z.writestr("axis_names", b"not an array")  # np.load hands such a member back as bytes
    cases = [
        (dipte.chart.Chart.load_npz, member.getvalue(), "has a member 'axis_names' that is not an array"),
        (dipte.chart.Chart.load_npz, chart[: len(chart) // 2], "cannot be read as a .npz file"),
        (dipte.chart.Chart.load_npz, (corpus / "aero.npz").read_bytes(), "has no array 'axis_names'"),
        (aero.AeroDatabase.load_npz, chart, "aerodynamic database file"),
        (uq.UqResult.load_npz, b"plain text", "cannot be read as a .npz file"),
    ]
    for read, data, message in cases:
        with pytest.raises(dipte.InputError, match=re.escape(message)):
            read(io.BytesIO(data))
    bad_shape = tmp_path / "shape.npz"
    with np.load(corpus / "chart.npz") as z:
        arrays = {k: z[k] for k in z.files}
    arrays["phi"] = arrays["phi"][:2]
    np.savez(bad_shape, **arrays)
    with pytest.raises(dipte.InputError, match=r"shape.npz' has array 'phi' of shape \(2, 2\), expected \(3, 2\)"):
        dipte.chart.Chart.load_npz(bad_shape)


def test_probability_runs_too_large_are_refused_before_sampling():
    """1e9 Sobol samples of two inputs would be tens of GB: refused at once, naming the limit."""
    from dipte import uq
    inputs = [uq.distribution("a", "uniform", family="mathieu", low=0.0, high=4.0),
              uq.distribution("q", "uniform", family="mathieu", low=0.0, high=2.0)]
    # At once: the engine made no interruption check (the test hook counts them; sampling and
    # every evaluation make them).
    dipte._core._signal_at_check(sys.maxsize, signal.SIGINT)  # counting only
    try:
        with pytest.raises(dipte.InputError, match=r"uq: 1,073,741,824 samples of 2 inputs with Sobol indices need about "
                                                   r"[\d,]+ MiB, above the limit of 4,096 MiB"):
            uq.probability_of_stability(inputs, family="mathieu", samples=2**30, scramblings=2, seed=1)
    finally:
        checks = dipte._core._signal_at_check(0, 0)
    assert checks == 0
    assert uq.run_bytes(1000, 2, False) == 1000 * 64 + dipte._core.chart_bytes(1000)


@pytest.mark.parametrize("value, what", [("2e5", "text '2e5'"), ([2e5, "3e5"], "text"),
                                         (np.array([2e5 + 1j]), "complex numbers"), (True, "booleans"),
                                         (np.array([2e5], dtype=object), "values")])
def test_numbers_must_be_real_numbers(value, what):
    """Strings are not parsed and complex input is not cut to its real part (NumPy's forcecast
    would do both, with at most a warning): every array argument says what it got."""
    profile = dipte.orbit.DensityProfile.embedded()
    orbit = dipte.Orbit.from_altitudes_km(700, 200)
    series = dipte.fit.fit_basis(np.linspace(0, 5000, 64, endpoint=False), np.ones(64) + 0.1, 5000.0,
                             family="fourier", harmonics=3, search_m=False).series
    calls = [lambda v: profile.density(v), lambda v: profile.density_derivative(v),
             lambda v: dipte._core.sample_exact(orbit, profile, v), lambda v: series.values(v),
             lambda v: dipte.fit.fit_basis(v, [1.0, 2.0], 5000.0), lambda v: dipte._core.residual_stats(v, [1.0]),
             lambda v: dipte._core.evaluate_points_mathieu(["a"], v), lambda v: dipte._core.ellipk(v),
             lambda v: dipte._core.flight_path_angle(v, 0.0), lambda v: dipte._core.MathieuSystem(1.0, 0.5).hill(v),
             lambda v: dipte._core.PeriodicSpline(v, [1.0, 2.0], 5000.0),
             lambda v: dipte._core.TabulatedSystem(v, [0.0, 0.0], [1.0, 1.0], 2.0),
             lambda v: dipte._core.MomentCurve(v, [0.0, 0.0]),
             lambda v: dipte.orbit.DensityProfile(v, [1e-10, 1e-13]), lambda v: dipte.chart.SweepAxis("cma", v)]
    for call in calls:
        with pytest.raises(dipte.InputError, match=re.escape(f"expected real numbers (floats or integers), got {what}")):
            call(value)
    assert profile.density(200000) == profile.density(2e5)  # integers are numbers


# An axis whose third value leaves its parameter's range, on the second axis: every entry point
# that takes a sweep axis names that axis and that value (the configuration file's case is in
# the corpus, tests/bad_inputs/config_axis_value_out_of_range.toml).
BAD_SECOND_AXIS = ("sweep.axes=[{name='cma',start=-2.0,stop=-1.0,num=3,scale='linear'},"
                   "{name='sigma',start=0.2,stop=1.5,num=4,scale='linear'}]")
BAD_VALUE = "sigma = 1.0666666666666667 is out of range (sigma [-], in [-1, 1])"
FROM_CONFIG = f"sweep.axes[1] ('sigma' from 0.2 to 1.5, linear), value 2 of 4: {BAD_VALUE}"


def test_a_bad_axis_value_is_named_by_its_axis_through_set(tmp_path, capsys):
    import os
    import subprocess
    from dipte import cli
    for command in ("sweep", "config"):
        argv = [command, "--set", BAD_SECOND_AXIS] + (["--check"] if command == "config" else ["--csv", "c.csv"])
        cwd = os.getcwd()
        os.chdir(tmp_path)
        try:
            assert cli.main([*argv, "--quiet"] if command == "sweep" else argv) == 1
        finally:
            os.chdir(cwd)
        assert capsys.readouterr().err == f"dipte {command}: error: {FROM_CONFIG}\n"
    exe = Path(sys.executable).parent / "dipte_sweep"
    run = subprocess.run([str(exe), "--set", BAD_SECOND_AXIS, "--csv", "c.csv", "--quiet"], cwd=tmp_path,
                         capture_output=True, text=True, timeout=60)
    assert run.returncode == 1 and FROM_CONFIG in run.stderr and "Traceback" not in run.stderr, run.stderr
    assert os.listdir(tmp_path) == []


def test_a_bad_axis_value_is_named_by_its_axis_in_the_chart_api():
    axes = [dipte.axis("cma", -2.0, -1.0, 3), dipte.axis("sigma", 0.2, 1.5, 4)]
    with pytest.raises(dipte.InputError) as info:
        dipte.stability_chart(axes=axes)
    assert str(info.value) == f"axis 'sigma' value 2: {BAD_VALUE}"
