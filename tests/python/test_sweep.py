"""Stability charts (docs/model.md): threads, paths, layers and executables agree; files; bad
input; progress, the GIL and Ctrl-C."""
from __future__ import annotations

import os
import json
import shutil
import signal
import subprocess
import sys
import threading
from pathlib import Path

import numpy as np
import pytest

import dipte
from dipte import cli
from dipte.chart import FIELDS

def read_csv(path):
    """A chart CSV as a structured array (its '#' lines are comments after the header)."""
    return np.genfromtxt(path, delimiter=",", names=True)


SMALL = [dipte.axis("cma", -6, -0.5, 24), dipte.axis("damping_sum", -40, -1, 9)]


def test_identical_for_one_and_two_threads():
    a = dipte.stability_chart(SMALL, threads=1)
    b = dipte.stability_chart(SMALL, threads=2)
    for k in FIELDS:
        assert np.array_equal(getattr(a, k), getattr(b, k), equal_nan=True), k
    assert a.shape == (24, 9) and b.threads == 2


def test_every_kernel_instruction_set_gives_the_same_chart():
    """DIPTE_SIMD forces the kernel's instruction set for a process: the chart's bits must
    not depend on it (so they do not depend on the CPU either), and a bad value is an error."""
    code = ("import sys, dipte; c = dipte.stability_chart([dipte.axis('cma', -6, -0.5, 24), "
            "dipte.axis('damping_sum', -40, -1, 9)]); print(dipte.floquet.fast_path_isa()); "
            "sys.stdout.buffer.write(c.phi.tobytes() + c.damped_spectral_radius.tobytes())")
    outputs = {}
    for isa in ("baseline", "avx2", "avx512"):
        run = subprocess.run([sys.executable, "-c", code], capture_output=True, env={**os.environ, "DIPTE_SIMD": isa})
        if run.returncode != 0:
            assert b"not supported by this CPU or build" in run.stderr, run.stderr[-500:]
            continue
        name, data = run.stdout.split(b"\n", 1)
        assert name.decode() == isa
        outputs[isa] = data
    assert "baseline" in outputs
    here = dipte.stability_chart(SMALL)
    assert all(v == here.phi.tobytes() + here.damped_spectral_radius.tobytes() for v in outputs.values()), list(outputs)
    bad = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         env={**os.environ, "DIPTE_SIMD": "sse9"})
    assert bad.returncode != 0 and "DIPTE_SIMD=sse9: expected baseline, avx2 or avx512" in bad.stderr


@pytest.mark.parametrize("co_rotating", [False, True], ids=["air at rest", "co-rotating"])
def test_fast_path_against_cvode_on_random_cells(co_rotating):
    rng = np.random.default_rng(7)
    cma = np.sort(rng.uniform(-10, 0, 4))
    w = np.sort(rng.uniform(-50, 0, 3))
    axes = [dipte.chart.SweepAxis("cma", list(cma)), dipte.chart.SweepAxis("damping_sum", list(w))]
    fast = dipte.stability_chart(axes, co_rotating=co_rotating)
    ref = dipte.stability_chart(axes, path="cvode", co_rotating=co_rotating)
    assert np.max(np.abs(fast.phi - ref.phi) / np.maximum(1, np.abs(ref.phi))) < 1e-7
    assert np.array_equal(fast.hill_class, ref.hill_class)
    assert np.isnan(ref.error_estimate).all()
    if not co_rotating:
        # The estimate below 1e-7 relative with the still air's coefficients. Not asserted
        # co-rotating: one of these cells, C_ma = -7.75 and w = -49.7, has 1.003e-7 for a reported
        # phi within 4.3e-10 of the CVODE path; the estimate is Richardson's of the h grid's phi
        # before extrapolation, which converges there like h^6 (error ratios 45 and 74 on halving
        # theta): a larger h-grid error, not a loss of order.
        assert (fast.error_estimate < 1e-7 * np.maximum(1, np.abs(fast.phi))).all()


def test_mathieu_chart_classes_match_scipy():
    from scipy.special import mathieu_a, mathieu_b
    q = 1.0
    a0, b1, a1 = mathieu_a(0, q), mathieu_b(1, q), mathieu_a(1, q)
    axes = [dipte.chart.SweepAxis("a", [a0 - 0.05, 0.5 * (a0 + b1), 0.5 * (b1 + a1), a1 + 0.5]), dipte.chart.SweepAxis("q", [q])]
    chart = dipte.chart.mathieu_chart(axes)
    # Below a_0 unstable; between a_0 and b_1 stable; between b_1 and a_1 unstable (period
    # doubling: phi < -1); just above a_1 stable again.
    assert [int(c) for c in chart.hill_class.ravel()] == [1, 0, 2, 0]


def test_files_roundtrip_and_match_dipte_sweep(tmp_path):
    exe = shutil.which("dipte_sweep", path=str(Path(sys.executable).parent)) or shutil.which("dipte_sweep")
    assert exe, "dipte_sweep is installed beside the Python package"
    cfg = tmp_path / "chart.toml"
    cfg.write_text('[coefficients]\ncma = -2.0\n[sweep]\nthreads = 2\n'
                   '[[sweep.axes]]\nname = "cma"\nstart = -6.0\nstop = -0.5\nnum = 13\nscale = "linear"\n'
                   '[[sweep.axes]]\nname = "inertia"\nstart = 0.02\nstop = 0.1\nnum = 5\nscale = "log"\n')
    proc = subprocess.run([exe, str(cfg), "--npz", str(tmp_path / "c.npz"), "--csv", str(tmp_path / "c.csv"),
                           "--quiet"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    ours = dipte.chart.Chart.from_result(dipte._core.sweep_dipte(dipte.chart.chart_spec(dipte.load_config(str(cfg)))))
    theirs = dipte.chart.Chart.load_npz(tmp_path / "c.npz")
    from_csv = dipte.chart.Chart.load_csv(tmp_path / "c.csv")
    # rho spans several integers and bands here (the check below could fail on a constant).
    assert len(np.unique(np.floor(ours.rotation_number))) > 3 and len(np.unique(ours.bands)) > 3
    for k in FIELDS:  # rotation_number included: the C++ writers' files hold it
        for read in (theirs, from_csv):
            assert getattr(read, k).dtype == getattr(ours, k).dtype, k
            assert np.array_equal(getattr(ours, k), getattr(read, k), equal_nan=True), k  # bit for bit
    assert theirs.axes["inertia"][2] == pytest.approx(np.sqrt(0.02 * 0.1), rel=1e-14)
    for name, values in ours.axes.items():
        assert np.array_equal(from_csv.axes[name], values) and np.array_equal(theirs.axes[name], values), name
    assert from_csv.inputs == theirs.inputs == ours.inputs  # typed from the CSV's text, the same values
    csv = read_csv(tmp_path / "c.csv")
    assert np.array_equal(csv["phi"], ours.phi.ravel())
    assert np.array_equal(csv["rotation_number"], ours.rotation_number.ravel())
    # Python's own writers read back to the same arrays.
    ours.save_npz(tmp_path / "p.npz")
    again = dipte.chart.Chart.load_npz(tmp_path / "p.npz")
    assert again.inputs == ours.inputs
    ours.save_csv(tmp_path / "p.csv")
    assert (tmp_path / "p.csv").read_text().splitlines()[0] == (tmp_path / "c.csv").read_text().splitlines()[0]
    for read in (again, dipte.chart.Chart.load_csv(tmp_path / "p.csv")):
        for k in FIELDS:
            assert np.array_equal(getattr(read, k), getattr(ours, k), equal_nan=True), k
    assert np.array_equal(read_csv(tmp_path / "p.csv")["phi"], ours.phi.ravel())
    # The inputs are typed JSON in both writers' files: numbers as numbers (the configured
    # C_ma exactly), switches as booleans, names as strings; the CSV comment lines agree.
    for name in ("c.npz", "p.npz"):
        with np.load(tmp_path / name) as z:
            inputs = json.loads(str(z["inputs_json"]))
        assert inputs["cma"] == -2.0 and isinstance(inputs["cma"], float), name
        assert inputs["inertia"] == 0.042 and inputs["fast_min_steps"] == ours.inputs["fast_min_steps"], name
        assert isinstance(inputs["fast_min_steps"], int) and inputs["gravity_gradient"] is True, name
        assert inputs["kind"] == "dipte" and inputs["path"] == "fast", name
        assert inputs == theirs.inputs == ours.inputs, name
    cpp_comments = [l for l in (tmp_path / "c.csv").read_text().splitlines() if l.startswith("# ")]
    assert cpp_comments == [l for l in (tmp_path / "p.csv").read_text().splitlines() if l.startswith("# ")]
    assert "# cma = -2" in cpp_comments and "# gravity_gradient = true" in cpp_comments


def test_dipte_sweep_exit_codes(tmp_path):
    exe = shutil.which("dipte_sweep", path=str(Path(sys.executable).parent))
    run = lambda *a: subprocess.run([exe, *a], capture_output=True, text=True, cwd=tmp_path)
    assert run("--help").returncode == 0 and "inertia_kg_m2" in run("--help").stdout
    assert run("--bogus").returncode == 2
    bad = tmp_path / "bad.toml"
    bad.write_text("[orbit]\napogee = 700\n")
    p = run(str(bad))
    assert p.returncode == 1 and "did you mean 'orbit.apogee_km'?" in p.stderr
    p = run("--npz", "/nonexistent-dir/x.npz")
    assert p.returncode == 1 and "cannot write" in p.stderr
    assert not list(tmp_path.glob("dipte-chart.*"))


def test_progress_and_gil_release():
    """A progress call per block (progress_interval 0), monotone, with the right total; and the
    GIL released while the cells run: a Python thread woken by the first progress call gets
    its work done before the last one. The interpreter's switch interval is raised for the
    run, so that thread cannot take the GIL from the progress callbacks themselves (a Python
    thread holding the GIL is then never asked to drop it): only a sweep that releases the
    GIL lets it run. No clock is read."""
    calls = []
    go, done, seen = threading.Event(), threading.Event(), []

    def worker():
        go.wait()
        sum(range(1000))  # Python bytecode: needs the GIL
        done.set()

    def progress(n, total):
        calls.append((n, total))
        go.set()
        seen.append(done.is_set())

    axes = [dipte.axis("cma", -10, 0, 200), dipte.axis("damping_sum", -50, 0, 40)]
    spec = dipte.chart.DipteChartSpec(axes=axes, fast=dipte.floquet.FastOptions(0.05, 2000, True), progress_interval=0.0)
    th = threading.Thread(target=worker)
    interval = sys.getswitchinterval()
    th.start()
    sys.setswitchinterval(1000.0)
    try:
        dipte._core.sweep_dipte(spec, progress)
    finally:
        sys.setswitchinterval(interval)
        go.set()
        th.join()
    assert len(calls) >= 10 and all(t == 200 * 40 for _, t in calls)
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))
    assert not seen[0] and seen[-1], "the worker thread ran while the sweep's cells were computed"


def test_a_signal_stops_a_sweep_at_the_next_check():
    """The test hook raises SIGINT at the n-th interruption check of a chart; the chart stops
    there (KeyboardInterrupt), making no more than a block per thread of further checks,
    far fewer than the whole chart makes (counted first)."""
    axes = [dipte.axis("cma", -10, 0, 60), dipte.axis("damping_sum", -50, 0, 60)]
    fast = dipte.floquet.FastOptions(0.05, 2000, True)
    signum, exc = signal.SIGINT, KeyboardInterrupt
    dipte._core._signal_at_check(sys.maxsize, signum)  # counting only
    try:
        chart = dipte.stability_chart(axes, fast=fast)
    finally:
        total = dipte._core._signal_at_check(0, 0)
    assert chart.phi.shape == (60, 60) and total > 100
    n = total // 3
    dipte._core._signal_at_check(n, signum)
    try:
        with pytest.raises(exc):
            dipte.stability_chart(axes, fast=fast)
    finally:
        made = dipte._core._signal_at_check(0, 0)
    assert n <= made <= n + 8 * (os.cpu_count() or 1), (n, made, total)


def test_bad_charts():
    with pytest.raises(dipte.InputError, match="axis 'cma' is empty"):
        dipte.stability_chart([dipte.chart.SweepAxis("cma", []), dipte.axis("damping_sum", -1, 0, 3)])
    with pytest.raises(dipte.InputError, match="axis 'cma' start must be finite"):
        dipte.axis("cma", float("inf"), 0, 3)
    with pytest.raises(dipte.InputError, match="unknown parameter 'cmx'; did you mean 'cma'"):
        dipte.stability_chart([dipte.axis("cmx", -1, 0, 3)])
    with pytest.raises(dipte.InputError, match="above the limit max_memory_bytes"):
        dipte.stability_chart([dipte.axis("cma", -1, 0, 100000), dipte.axis("damping_sum", -1, 0, 100000)])
    with pytest.raises(dipte.InputError, match="logarithmic axis 'inertia'"):
        dipte.axis("inertia", 0.0, 1.0, 3, "log")


def test_config_errors_and_default(tmp_path, capsys):
    assert cli.main(["config"]) == 0
    text = capsys.readouterr().out
    assert dipte.config.parse_config(text).to_toml() == dipte.Config().to_toml()
    f = tmp_path / "c.toml"
    for body, message in [
        ("[orbit]\napogee = 700\n", "line 2: unknown key 'orbit.apogee'; did you mean 'orbit.apogee_km'?"),
        ("[vehicle]\ninertia_kg_m2 = \"heavy\"\n", "vehicle.inertia_kg_m2 must be a number"),
        ("[sweep]\nthreads = -1\n", "sweep.threads = -1 is out of range"),
        ("[orbit\n", "line 1, column"),
    ]:
        f.write_text(body)
        assert cli.main(["config", "--check", str(f)]) == 1
        assert message in capsys.readouterr().err


def test_sweep_and_floquet_cli(tmp_path, capsys):
    assert cli.main(["sweep", "--set", "sweep.axes=[{name='cma',start=-3.0,stop=-1.0,num=5,scale='linear'},"
                     "{name='damping_sum',start=-20.0,stop=-1.0,num=4,scale='linear'}]",
                     "--npz", str(tmp_path / "s.npz"), "--plot", str(tmp_path / "s.png"), "--quiet"]) == 0
    assert "20 cells" in capsys.readouterr().out
    assert (tmp_path / "s.png").stat().st_size > 10_000
    assert cli.main(["floquet", "--json"]) == 0
    # The default vehicle with the gravity gradient: period doubling, |phi| of order 10^2.
    assert '"hill_class": "period_doubling"' in capsys.readouterr().out
    # The paper's aerodynamics-only model is stable in the atmosphere at rest (co-rotating: just
    # past the period-doubling boundary, phi = -1.0435).
    assert cli.main(["floquet", "--json", "--no-gravity-gradient", "--no-co-rotation"]) == 0
    assert '"hill_class": "stable"' in capsys.readouterr().out


def test_progress_bar_on_a_terminal_and_lines_in_a_log():
    import io
    from dipte.chart import _Progress

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    tty = Terminal()
    p = _Progress("chart", False, tty)
    p(50, 100)
    p(100, 100)
    p.close()
    text = tty.getvalue()
    assert text.startswith("\rchart [" + "#" * 15 + "-" * 15 + "]  50.0 % of 100 cells") and text.endswith("\n")
    assert "[" + "#" * 30 + "] 100.0 %" in text
    log = io.StringIO()
    p = _Progress("chart", False, log)
    p(10, 100)                 # within 5 s of the start: nothing, so a short run writes no line
    assert log.getvalue() == ""
    p.last_line -= 5.0
    p(20, 100)
    assert log.getvalue().startswith("chart [######") and log.getvalue().endswith("left\n")
    p.close()
    quiet = Terminal()
    q = _Progress("chart", True, quiet)
    q(1, 2)
    q.close()
    assert quiet.getvalue() == ""


def test_error_estimate_against_a_finer_grid():
    """The chart's error estimate, 2 |phi_h - phi_2h| / 63 + a rounding floor (detail/magnus.hpp),
    is Richardson's estimate of phi_h's error; the chart reports phi extrapolated from both
    grids. Against the same chart on a much finer grid (theta / 16 or less: its own error is
    ~1e7x smaller), at each chart's defaults: phi_h's error (the chart with the estimate off)
    sits within [0.3, 1] times the estimate on the smooth Mathieu chart (measured 0.35-0.68:
    an upper bound, and not a loose one); the reported phi's error is within the estimate in
    at least 99 % of the cells and within twice it in all (measured at most 0.36 DiPTE, 1.18
    Mathieu in 1 of 339 cells), and at least 10x below phi_h's (measured 35x DiPTE, 165x
    Mathieu)."""
    finer = dipte.floquet.FastOptions(0.0125, 4000, False)
    dipte_axes = [dipte.axis("cma", -10, -0.01, 80), dipte.axis("damping_sum", -50, 0, 2)]
    mathieu_axes = [dipte.axis("a", 0, 20, 30), dipte.axis("q", 0, 10, 30)]
    for chart_of, axes, defaults in ((dipte.stability_chart, dipte_axes, dipte.floquet.FastOptions()),
                                     (dipte.chart.mathieu_chart, mathieu_axes, dipte.floquet.FastOptions(0.2, 16))):
        chart, ref = chart_of(axes), chart_of(axes, fast=finer)
        plain = chart_of(axes, fast=dipte.floquet.FastOptions(defaults.theta, defaults.min_steps, False))
        err, est, plain_err = np.abs(chart.phi - ref.phi), chart.error_estimate, np.abs(plain.phi - ref.phi)
        seen = err > 1e-11  # below this the reference's own error and rounding dominate
        assert seen.sum() > 100
        ratio = err[seen] / est[seen]
        assert ratio.max() <= 2 and np.mean(ratio > 1) <= 0.01
        assert err.max() * 10 <= plain_err.max()
        if chart_of is dipte.chart.mathieu_chart:
            assert chart.inputs["fast_theta"] == defaults.theta  # the Mathieu chart's own defaults
            plain_ratio = plain_err[plain_err > 1e-11] / est[plain_err > 1e-11]
            assert plain_ratio.max() <= 1 and plain_ratio.min() >= 0.3


@pytest.mark.parametrize("signum, code", [("SIGINT", 130), ("SIGTERM", 143)])
def test_dipte_sweep_stops_on_signals_and_writes_nothing(tmp_path, signum, code):
    """dipte_sweep on a chart over the apogee (one short group per orbit, minutes in all): a
    signal sent once it has reported progress stops it, with the conventional exit code and no
    output files. stderr is a terminal (a pty) so that the first progress call prints at once:
    that line, not a sleep, says the sweep is running. (How soon the engine stops after a
    signal is tests/cpp/test_interrupt.cpp's subject.)"""
    import pty
    exe = shutil.which("dipte_sweep", path=str(Path(sys.executable).parent))
    assert exe, "dipte_sweep is installed beside the interpreter"
    config = tmp_path / "c.toml"
    config.write_text("[sweep]\nthreads = 1\nmin_steps = 20000\n[[sweep.axes]]\nname = 'apogee_km'\nstart = 300.0\n"
                      "stop = 900.0\nnum = 2000\nscale = 'linear'\n[[sweep.axes]]\nname = 'cma'\nstart = -3.0\n"
                      "stop = -1.0\nnum = 16\nscale = 'linear'\n")
    master, slave = pty.openpty()
    proc = subprocess.Popen([exe, str(config), "--csv", str(tmp_path / "c.csv"), "--npz", str(tmp_path / "c.npz")],
                            stdout=subprocess.DEVNULL, stderr=slave)
    os.close(slave)
    err = b""
    try:
        while b"dipte_sweep [" not in err:
            try:
                chunk = os.read(master, 4096)
            except OSError:  # EIO: the child closed the terminal (it exited)
                chunk = b""
            assert chunk, (proc.wait(), err)
            err += chunk
        assert proc.poll() is None
        proc.send_signal(getattr(signal, signum))
        proc.wait(timeout=60)  # a hang guard, not a measurement
    finally:
        proc.kill()  # a regression must not leave a sweep running for minutes
        os.close(master)
    assert proc.returncode == code, (proc.returncode, err)
    assert not (tmp_path / "c.csv").exists() and not (tmp_path / "c.npz").exists()


def test_dipte_sweep_takes_output_paths_as_paths(tmp_path):
    """--csv/--npz values are paths, not TOML (a quote or a backslash stays in the name); the
    same file for both is refused; probing the folder creates and removes nothing."""
    exe = shutil.which("dipte_sweep", path=str(Path(sys.executable).parent))
    odd = tmp_path / 'a"b\\c.csv'
    (odd.parent / (odd.name + ".probe")).write_text("the user's")  # what the old probe overwrote and removed
    axes = "sweep.axes=[{name='cma',start=-2.0,stop=-1.0,num=2,scale='linear'}]"
    run = subprocess.run([exe, "--set", axes, "--quiet", "--csv", str(odd), "--npz", str(tmp_path / "c.npz")],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert odd.exists() and (odd.parent / (odd.name + ".probe")).read_text() == "the user's"
    same = subprocess.run([exe, "--quiet", "--csv", str(tmp_path / "keep.csv"), "--npz",
                           str(tmp_path / "." / "keep.csv")], capture_output=True, text=True)
    assert same.returncode == 2 and "are the same file" in same.stderr  # a usage error
    assert not (tmp_path / "keep.csv").exists()


def test_dipte_sweep_version_and_option_forms(tmp_path):
    """CLI11: --version, --opt=value beside --opt value, --set and --threads in command-line
    order, no abbreviations, usage errors exit 2."""
    exe = shutil.which("dipte_sweep", path=str(Path(sys.executable).parent))
    run = lambda *a: subprocess.run([exe, *a], capture_output=True, text=True, cwd=tmp_path)
    p = run("--version")
    assert p.returncode == 0 and p.stdout.strip() == f"dipte_sweep {dipte.__version__}"
    threads = lambda p: [line for line in p.stdout.splitlines() if line.startswith("threads =")]
    assert threads(run("--threads=3", "--set", "sweep.threads=1", "--print-config")) == ["threads = 1  # OpenMP threads, 0 for all"]
    assert threads(run("--set=sweep.threads=1", "--threads", "3", "--print-config"))[0].startswith("threads = 3")
    axes = "sweep.axes=[{name='cma',start=-2.0,stop=-1.0,num=2,scale='linear'}]"
    p = run(f"--set={axes}", "--quiet", f"--csv={tmp_path / 'a.csv'}", "--npz", str(tmp_path / "a.npz"))
    assert p.returncode == 0, p.stderr
    assert np.array_equal(dipte.chart.Chart.load_npz(tmp_path / "a.npz").axes["cma"], [-2.0, -1.0])
    assert read_csv(tmp_path / "a.csv")["cma"].tolist() == [-2.0, -1.0]
    for argv, message in [(["--thread", "2"], "--thread; did you mean '--threads'?"), (["--set"], "--set"),
                          (["a.toml", "b.toml"], "b.toml"), (["--quiet=yes"], "quiet"),
                          (["--print-conf"], "did you mean '--print-config'?")]:
        p = run(*argv)
        assert p.returncode == 2 and message in p.stderr and "(see --help)" in p.stderr, (argv, p.stderr)
    assert not list(tmp_path.glob("dipte-chart.*"))


def test_chart_files_as_docs_charts_md_reads_them(tmp_path):
    """The documented hill_class codes are the engine's classes, and both writers' CSV reads
    with numpy.genfromtxt(names=True) as docs/charts.md shows (and with pandas if installed)."""
    chart = dipte.stability_chart([dipte.axis("cma", -3, -0.5, 24), dipte.axis("inertia", 0.02, 0.06, 4)],
                                  gravity_gradient=False)
    T = dipte.Orbit.from_altitudes_km(700, 200).period
    codes = {"stable": 0, "unstable": 1, "period_doubling": 2, "boundary": 3}   # as documented
    for phi, code in zip(chart.phi.ravel(), chart.hill_class.ravel()):
        assert codes[dipte.floquet.hill_spectrum(phi, T).classification] == code
    assert {0, 1, 2} <= set(chart.hill_class.ravel().tolist())  # the chart spans several classes
    exe = shutil.which("dipte_sweep", path=str(Path(sys.executable).parent))
    axes = "sweep.axes=[{name='cma',start=-3.0,stop=-0.5,num=24,scale='linear'},{name='inertia',start=0.02,stop=0.06,num=4,scale='linear'}]"
    assert subprocess.run([exe, "--set", axes, "--set", "model.gravity_gradient=false", "--quiet", "--csv",
                           str(tmp_path / "cpp.csv")]).returncode == 0
    chart.save_csv(tmp_path / "py.csv")
    for name in ("cpp.csv", "py.csv"):
        path = tmp_path / name
        lines = path.read_text().splitlines()
        assert lines[1] == "# hill_class: 0 stable, 1 unstable, 2 period doubling, 3 boundary", name
        cells = np.genfromtxt(path, delimiter=",", names=True)  # as it is: the header row comes first
        assert cells.dtype.names == ("cma", "inertia", "phi", "rotation_number", "damped_spectral_radius",
                                     "error_estimate", "hill_class", "lyapunov")
        assert np.array_equal(cells["rotation_number"], chart.rotation_number.ravel()), name
        assert np.array_equal(cells["phi"], chart.phi.ravel()), name          # 17 digits: the same doubles
        assert np.array_equal(cells["hill_class"], chart.hill_class.ravel()), name
        assert np.array_equal(cells["inertia"], np.tile(chart.axes["inertia"], 24)), name  # last axis fastest
        try:
            import pandas
        except ImportError:
            continue
        frame = pandas.read_csv(path, comment="#")
        assert np.array_equal(frame["phi"].to_numpy(), chart.phi.ravel()), name
