"""SIGINT and SIGTERM stop every long loop of every front end promptly (the engine checks
every few milliseconds: interrupt.hpp), with exit code 130 or 143, a one-line message, no
traceback and nothing written."""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

BIN = Path(sys.executable).parent
BIG_CHART = ("sweep.axes=[{name='cma',start=-9.0,stop=-0.1,num=3000,scale='linear'},"
             "{name='damping_sum',start=-40.0,stop=-0.1,num=3000,scale='linear'}]")

# Each runs for minutes; the signal comes when it is well inside its long loop.
CASES = {
    "fit of a million samples": ["dipte", "fit", "--samples", "1000000", "--plot", "fit.png"],
    "chart with a fit source": ["dipte", "sweep", "--set", BIG_CHART, "--set", "model.source='fit'",
                                "--set", "model.fit_samples=300000", "--csv", "c.csv"],
    "chart on the cvode path": ["dipte", "sweep", "--set", BIG_CHART, "--set", "sweep.path='cvode'",
                                "--csv", "c.csv"],
    "floquet with a fit source": ["dipte", "floquet", "--source", "fit", "--set", "model.fit_samples=1000000"],
    "pitch history": ["dipte", "simulate", "--orbits", "20000", "--no-gravity-gradient",
                      "--plot-dir", "plots"],
    "dipte_sweep with a fit source": ["dipte_sweep", "--set", "model.source='fit'", "--set",
                                      "model.fit_samples=300000", "--set", BIG_CHART, "--csv", "c.csv"],
}


@pytest.mark.parametrize("case", list(CASES))
@pytest.mark.parametrize("signum, code, word", [("SIGINT", 130, "interrupted"), ("SIGTERM", 143, "terminated")])
def test_a_signal_stops_a_long_run_at_once(tmp_path, case, signum, code, word):
    cmd = CASES[case]
    exe = shutil.which(cmd[0], path=str(BIN))
    assert exe, f"{cmd[0]} is installed beside the interpreter"
    proc = subprocess.Popen([exe, *cmd[1:], "--quiet"], cwd=tmp_path, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True)
    try:
        time.sleep(1.5)  # inside its long loop by then (set-up takes well under a second)
        assert proc.poll() is None, proc.communicate()[1]
        t0 = time.perf_counter()
        proc.send_signal(getattr(signal, signum))
        _, err = proc.communicate(timeout=20)
        delay = time.perf_counter() - t0
    finally:
        proc.kill()  # a regression must not leave a run going for minutes
    assert proc.returncode == code, err
    assert word in err and "Traceback" not in err, err
    # The engine stops within 0.5 s of being asked (tests/cpp/test_interrupt.cpp measures that);
    # the process exit adds the interpreter's shutdown, hence 1 s here.
    assert delay < 1.0, f"{case}: {delay:.2f} s from the signal to the exit"
    assert os.listdir(tmp_path) == [], "nothing written, nothing left behind"
