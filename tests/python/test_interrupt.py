"""SIGINT and SIGTERM stop every long loop of every front end at the interruption check where
they arrive (interrupt.hpp), with exit code 130 or 143, a one-line message, no traceback and
nothing written.

Deterministic: the signal is raised by the engine's test hook at a chosen interruption check
(dipte._core._signal_at_check(n, signum)), not after a wall-clock time, and the commands run
in this process (cli.main), so the result does not depend on the machine's load and the tests
can run beside others. dipte_sweep (a C++ executable without the hook) gets its signal once it
has reported progress, i.e. once it is inside its long loop, and no time is measured. How soon
a signal stops a run in wall time is measured, not tested (docs/cli.md, "Exit codes")."""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from dipte import _core, cli

BIN = Path(sys.executable).parent
BIG_CHART = ("sweep.axes=[{name='cma',start=-9.0,stop=-0.1,num=3000,scale='linear'},"
             "{name='damping_sum',start=-40.0,stop=-0.1,num=3000,scale='linear'}]")
SIGNALS = [(signal.SIGINT, 130, "interrupted"), (signal.SIGTERM, 143, "terminated")]

# Each would run for minutes; the n-th checks below are well inside its long loop (the set-up
# of each makes a few checks at most before it).
CASES = {
    "fit of a million samples": ["fit", "--samples", "1000000", "--plot", "fit.png"],
    "chart with a fit source": ["sweep", "--set", BIG_CHART, "--set", "model.source='fit'",
                                "--set", "model.fit_samples=300000", "--csv", "c.csv"],
    "chart on the cvode path": ["sweep", "--set", BIG_CHART, "--set", "sweep.path='cvode'", "--csv", "c.csv"],
    "floquet with a fit source": ["floquet", "--source", "fit", "--set", "model.fit_samples=1000000"],
    "pitch history": ["simulate", "--orbits", "20000", "--no-gravity-gradient", "--plot-dir", "plots"],
    "nonlinear pitch history": ["simulate", "--nonlinear", "--orbits", "20000", "--plot-dir", "plots"],
    "continuation": ["continuation", "--parameter", "cma", "--stop", "-0.1", "--max-points", "100000",
                     "--plot", "b.png"],
    "mission": ["mission", "--csv", "m.csv"],
    "analyze": ["analyze", "-o", "report"],
}


def _main(tmp_path: Path, capsys, argv) -> tuple:
    """cli.main(argv) in tmp_path: (exit code, stderr)."""
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        code = cli.main([*argv, "--quiet"])
    finally:
        os.chdir(cwd)
    return code, capsys.readouterr().err


def _stopped_at(n: int, signum, tmp_path: Path, capsys, argv) -> tuple:
    """The command stopped by `signum` raised at its n-th interruption check; (code, stderr,
    checks counted: n when the signal came)."""
    _core._signal_at_check(n, signum)
    try:
        code, err = _main(tmp_path, capsys, argv)
    finally:
        checks = _core._signal_at_check(0, 0)
    return code, err, checks


def _checks(tmp_path: Path, capsys, argv) -> int:
    """The interruption checks a whole run makes."""
    _core._signal_at_check(sys.maxsize, signal.SIGINT)  # counting only
    try:
        code, err = _main(tmp_path, capsys, argv)
    finally:
        checks = _core._signal_at_check(0, 0)
    assert code == 0, err
    return checks


def _expect_stopped(code, err, checks, n, expected, word, where):
    assert code == expected, f"{where}: {err}"
    assert checks >= n, f"{where}: the signal came at check {n}"
    assert word in err and "Traceback" not in err and err.count("\n") == 1, f"{where}: {err}"


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("signum, code, word", SIGNALS)
def test_a_signal_stops_a_long_run_at_any_check(tmp_path, capsys, case, signum, code, word):
    for n in (1, 40):
        got, err, checks = _stopped_at(n, signum, tmp_path, capsys, CASES[case])
        _expect_stopped(got, err, checks, n, code, word, f"{case}, check {n}")
        assert os.listdir(tmp_path) == [], f"{case}, check {n}: nothing written, nothing left behind"


UQ = ("[uq]\nsamples = {samples}\nindices = {indices}\nscramblings = 4\n"
      "[[uq.inputs]]\nname = 'cma'\ndistribution = 'truncated_normal'\nmean = -2.0\nstd = 0.3\nlow = -3.0\nhigh = -1.0\n"
      "[[uq.inputs]]\nname = 'sigma'\ndistribution = 'uniform'\nlow = 0.2\nhigh = 0.4\n")


@pytest.mark.parametrize("signum, code, word", SIGNALS)
def test_uq_stops_in_its_estimates_and_in_its_store(tmp_path, capsys, signum, code, word):
    # The estimates after the sampling (convergence, indices, rank correlations, the nearest
    # samples) and the store's writing check too: a whole run's checks counted, then the run
    # stopped at each of its last ones (the estimates come last) and at checks spread over it.
    pytest.importorskip("scipy")
    config = tmp_path / "uq.toml"
    config.write_text(UQ.format(samples=4096, indices="true"))
    out = tmp_path / "out"
    out.mkdir()
    one = ["--set", "sweep.threads=1"]  # the same checks in every run (none are timed)
    for argv in (["uq", str(config), *one, "--npz", str(out / "u.npz"), "--json-summary", str(out / "u.json")],
                 ["uq", str(config), *one, "--zarr", str(out / "u.zarr"), "--chunk", "1024"]):
        total = _checks(out, capsys, argv)
        shutil.rmtree(out)
        out.mkdir()
        for n in sorted({1, total // 4, total // 2, total - 12, total - 4, total - 1, total}):
            got, err, checks = _stopped_at(n, signum, out, capsys, argv)
            _expect_stopped(got, err, checks, n, code, word, f"{argv[2:]}, check {n} of {total}")
            left = os.listdir(out)
            if "--zarr" in argv:
                # An interrupted store is kept to be resumed (docs/distributed.md): nothing else.
                assert left in ([], ["u.zarr"]), left
                shutil.rmtree(out / "u.zarr", ignore_errors=True)
            else:
                assert left == [], f"check {n} of {total}: nothing written"


@pytest.mark.parametrize("signum, code, word", SIGNALS)
def test_dipte_sweep_stops_inside_its_long_loop(tmp_path, signum, code, word):
    # The C++ front end: the signal is sent once it has reported progress (it is in its loop by
    # then); it must exit with 130 or 143, say so in one line and leave nothing.
    exe = shutil.which("dipte_sweep", path=str(BIN))
    assert exe, "dipte_sweep is installed beside the interpreter"
    # A fit source of the default size: its fit is done before the first progress line (a
    # 300000-sample fit took 40 CPU s there and tested nothing more).
    with subprocess.Popen([exe, "--set", "model.source='fit'", "--set",
                           BIG_CHART, "--csv", "c.csv"], cwd=tmp_path, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True) as proc:
        try:
            first = proc.stderr.readline()  # the first progress line: inside the loop
            assert first, "dipte_sweep reports its progress on stderr"
            proc.send_signal(signum)
            err = first + proc.stderr.read()
            proc.wait()
        finally:
            proc.kill()  # a regression must not leave a run going for minutes
    assert proc.returncode == code, err
    assert word in err and "Traceback" not in err, err
    assert os.listdir(tmp_path) == [], "nothing written, nothing left behind"


# --- the console script: a signal while it imports dipte, and its exit ------------------------

# A launcher like pip's (`from dipte.cli import entry`), named `dipte` as the console script is,
# that raises the signal when dipte's own import reaches its engine module (dipte._core): at a
# chosen point of `import dipte`, not after a wall-clock time.
LAUNCHER = """import signal, sys
class RaiseAtCore:
    def find_spec(self, name, path=None, target=None):
        if name == "dipte._core":
            sys.meta_path.remove(self)
            signal.raise_signal({signum})
        return None
sys.meta_path.insert(0, RaiseAtCore())
from dipte.cli import entry
print("imported", file=sys.stderr)
sys.exit(entry())
"""


@pytest.mark.parametrize("signum, code, word", SIGNALS)
def test_a_signal_while_the_console_script_imports_dipte_ends_it_in_one_line(tmp_path, signum, code, word):
    launcher = tmp_path / "bin" / "dipte"
    launcher.parent.mkdir()
    launcher.write_text(LAUNCHER.format(signum=int(signum)))
    run = subprocess.run([sys.executable, str(launcher), "sweep", "--set", BIG_CHART, "--csv", "c.csv"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == code, run.stderr
    assert run.stderr == f"dipte: {word} while starting; nothing written\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bin"], "nothing written"


def test_importing_dipte_in_a_program_leaves_its_signal_handlers_alone():
    # dipte is imported here by pytest's process, which is no console script.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    assert signal.getsignal(signal.SIGTERM) in (signal.SIG_DFL, None)
    code = ("import signal, dipte; print(signal.getsignal(signal.SIGINT) is signal.default_int_handler, "
            "signal.getsignal(signal.SIGTERM) == signal.SIG_DFL)")
    assert subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=300).stdout.split() == ["True", "True"]


@pytest.mark.parametrize("signum, code, word", SIGNALS)
def test_the_console_script_exits_at_once_when_interrupted(tmp_path, signum, code, word):
    # entry() as the console script runs it, stopped at the 40th check of a pitch history:
    # the exit code and one line, and no interpreter teardown after it (os._exit: a line
    # registered with atexit is not printed; a normal exit would print it).
    script = (f"import atexit, sys; from dipte import _core; from dipte.cli import entry; "
              f"atexit.register(lambda: print('teardown', file=sys.stderr)); "
              f"_core._signal_at_check(40, {int(signum)}); "
              f"sys.argv = ['dipte'] + {CASES['pitch history']!r}; entry()")
    run = subprocess.run([sys.executable, "-c", script], cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert run.returncode == code, run.stderr
    assert run.stderr == f"dipte simulate: {word}; nothing written\n"
    assert os.listdir(tmp_path) == []
