#!/usr/bin/env python3
"""How soon SIGINT and SIGTERM stop every long command, in wall time (docs/cli.md, "Exit
codes"): each command is started in an empty directory, given time to reach its long stage (a
progress line on stderr, or a fixed delay after it), signalled, and timed from the signal to
its exit. Checked on every run: the exit code (130 for SIGINT, 143 for SIGTERM), a one-line
message without a traceback, and that nothing is left in the directory (an interrupted Zarr
store is kept to be resumed, docs/distributed.md: the store alone is allowed). A measurement,
not a test: the figures depend on the machine's load, which is printed with every row (the
tests stop each loop at its n-th interruption check instead, tests/python/test_interrupt.py).

    .venv/bin/python benchmarks/bench_signal_exit.py [--repeat 3] [--only aero uq] [--signals INT TERM]
    .venv/bin/python benchmarks/bench_signal_exit.py --where --only aero --repeat 1 --signals INT

--where finds where a slow stop spends its time: the Python commands run under a launcher
that dumps every thread's Python stack on SIGUSR1 (faulthandler), sent every 0.1 s from the
signal to the exit; the stacks are printed after the row (the innermost Python frame names
the engine call or the numpy call that is not checking).

The table: per command and signal, the median of --repeat runs of signal-to-exit [s], the
slowest run, the median from the signal to the one-line message [s] (the rest is the
interpreter's exit), whether every run passed the checks, and the 1-minute load average at
its start.
The row "import" signals `dipte` while it is still importing (before the CLI's handlers).
`dipte analyze` is the report (there is no separate report command): it is signalled in its
charts, after 4 s.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

BIN = Path(sys.executable).parent
ROOT = Path(__file__).resolve().parents[1]

BIG_CHART = ("sweep.axes=[{name='cma',start=-9.0,stop=-0.1,num=3000,scale='linear'},"
             "{name='damping_sum',start=-40.0,stop=-0.1,num=3000,scale='linear'}]")
UQ_TOML = ("[uq]\nsamples = {samples}\nindices = false\nscramblings = 4\n"
           "[[uq.inputs]]\nname = 'cma'\ndistribution = 'truncated_normal'\nmean = -2.0\nstd = 0.3\n"
           "low = -3.0\nhigh = -1.0\n"
           "[[uq.inputs]]\nname = 'sigma'\ndistribution = 'uniform'\nlow = 0.2\nhigh = 0.4\n")
# A box of 600 x 600 squares a face: 12 * 600^2 = 4,320,000 triangles, built from the vehicle file.
BOX_TOML = "[[box]]\nsize_m = [0.34, 0.1, 0.1]\nmass_kg = 3.6\ndivisions = {divisions}\n"


def _dipte_sweep() -> str:
    """The C++ front end: installed beside the interpreter, else in a CMake build tree."""
    found = shutil.which("dipte_sweep", path=str(BIN))
    if found:
        return found
    for build in sorted(ROOT.glob("build/*")):
        for exe in build.rglob("dipte_sweep"):
            if exe.is_file() and os.access(exe, os.X_OK):
                return str(exe)
    sys.exit("dipte_sweep not found beside the interpreter or under build/")


def commands(divisions: int, uq_samples: int) -> dict:
    """name -> (argv, files to write in the run's directory first, regex of the stderr line after
    which the long stage runs (None: none), seconds to wait after it (or after the start))."""
    dipte = [str(BIN / "dipte")]
    uq = {"uq.toml": UQ_TOML.format(samples=uq_samples)}
    box = {"box.toml": BOX_TOML.format(divisions=divisions)}
    return {
        # Signalled at 0.4 s: inside `import dipte` (about 1 s on a loaded machine; its own code
        # runs from about 0.1 s, the interpreter's start-up before), before the CLI's handlers.
        "import (dipte sweep at 0.4 s)": (dipte + ["sweep", "--set", BIG_CHART, "--csv", "c.csv"], {}, None, 0.4),
        "analyze": (dipte + ["analyze", "-o", "report"], {}, None, 4.0),
        "floquet --margins": (dipte + ["floquet", "--margins", "--source", "fit", "--set", "model.fit_samples=1000000"],
                              {}, None, 3.0),
        "sweep --npz": (dipte + ["sweep", "--set", BIG_CHART, "--npz", "c.npz"], {}, r"\d+ ?/ ?\d+|%", 0.5),
        "sweep --zarr": (dipte + ["sweep", "--set", BIG_CHART, "--zarr", "c.zarr"], {}, r"\d+ ?/ ?\d+|%", 0.5),
        "dipte_sweep": ([_dipte_sweep(), "--set", "model.source='fit'", "--set", "model.fit_samples=300000",
                         "--set", BIG_CHART, "--csv", "c.csv"], {}, r".", 0.5),
        f"uq {uq_samples:,} --npz": (dipte + ["uq", "uq.toml", "--npz", "u.npz", "--summary", "u.json"], uq, None, 5.0),
        f"uq {uq_samples:,} --zarr": (dipte + ["uq", "uq.toml", "--zarr", "u.zarr"], uq, None, 5.0),
        f"aero, building {12 * divisions ** 2:,} triangles": (
            dipte + ["aero", "box.toml", "--alpha-step-deg", "1", "--npz", "a.npz"], box, None, 2.5),
        f"aero, curve of {12 * divisions ** 2:,} triangles": (
            dipte + ["aero", "box.toml", "--alpha-step-deg", "1", "--npz", "a.npz"], box, r"triangles, \d+ angles", 1.0),
        "mission": (dipte + ["mission", "--csv", "m.csv"], {}, None, 3.0),
        "simulate": (dipte + ["simulate", "--orbits", "20000", "--no-gravity-gradient", "--plot-dir", "plots"],
                     {}, None, 3.0),
        "simulate --axes 3": (dipte + ["simulate", "--axes", "3", "--orbits", "20000", "--plot", "a.png"], {}, None, 3.0),
        "continuation": (dipte + ["continuation", "--parameter", "cma", "--stop", "-0.1", "--max-points", "100000",
                                  "--plot", "b.png"], {}, None, 1.6),  # done in 3.5 s in all
    }


class _Stderr(threading.Thread):
    """Reads a process's stderr into lines; `ready` is set at the first line matching `pattern`."""

    def __init__(self, stream, pattern):
        super().__init__(daemon=True)
        self.stream, self.pattern, self.lines, self.ready = stream, pattern, [], threading.Event()
        self.times = []  # time.perf_counter() at each line

    def run(self):
        for line in iter(self.stream.readline, ""):
            self.times.append(time.perf_counter())
            self.lines.append(line)
            if self.pattern is not None and re.search(self.pattern, line):
                self.ready.set()
        self.ready.set()  # the process ended (it will be reported as having finished early)


WHERE = ("import faulthandler, signal, sys; faulthandler.register(signal.SIGUSR1, all_threads=True); "
         "sys.argv[0] = 'dipte'; from dipte.cli import entry; entry()")


def run_once(argv, files, pattern, delay, signum, where=False, timeout_s=120.0) -> dict:
    """One run: the seconds from the signal to the exit and the checks' outcome (with `where`,
    the Python stacks dumped every 0.1 s after the signal, in "stacks")."""
    if where and argv[0] == str(BIN / "dipte"):
        argv = [sys.executable, "-c", WHERE, *argv[1:]]
    expected = {signal.SIGINT: (130, "interrupted"), signal.SIGTERM: (143, "terminated")}[signum]
    with tempfile.TemporaryDirectory(prefix="dipte-signal-") as tmp:
        work = Path(tmp) / "run"
        work.mkdir()
        for name, text in files.items():
            (work / name).write_text(text)
        before = set(os.listdir(work))
        proc = subprocess.Popen(argv, cwd=work, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        reader = _Stderr(proc.stderr, pattern)
        reader.start()
        try:
            if pattern is not None:
                reader.ready.wait(timeout_s)
            time.sleep(delay)
            if proc.poll() is not None:
                return {"seconds": float("nan"), "ok": False, "why": f"finished before the signal ({proc.returncode})",
                        "err": "".join(reader.lines)[-400:]}
            lines_before = len(reader.lines)
            sent = time.perf_counter()
            proc.send_signal(signum)
            try:
                if where and argv[0] == sys.executable:
                    while proc.poll() is None and time.perf_counter() - sent < timeout_s:
                        time.sleep(0.1)
                        if proc.poll() is None:
                            proc.send_signal(signal.SIGUSR1)
                proc.wait(timeout_s)
            except subprocess.TimeoutExpired:
                return {"seconds": float("inf"), "ok": False, "why": "did not stop", "err": ""}
            seconds = time.perf_counter() - sent
        finally:
            proc.kill()
            proc.wait()
            reader.join(5)
        after = "".join(reader.lines[lines_before:])
        said = [t for t, line in zip(reader.times[lines_before:], reader.lines[lines_before:]) if expected[1] in line]
        to_message = said[0] - sent if said else float("nan")
        left = sorted(set(os.listdir(work)) - before)
        if "--zarr" in argv and left in (["c.zarr"], ["u.zarr"]):
            left = []  # kept to be resumed (docs/distributed.md)
        if where:
            stacks = re.findall(r"(?:Current thread|Thread) [^\n]*\n(?:  [^\n]*\n)+", after)
            after = re.sub(r"(?:Current thread|Thread) [^\n]*\n(?:  [^\n]*\n)+\n?", "", after)
        why = []
        if proc.returncode != expected[0]:
            why.append(f"exit {proc.returncode}, expected {expected[0]}")
        last = after.strip().splitlines()[-1:] or [""]
        if "Traceback" in after or expected[1] not in last[0]:
            why.append(f"message {after.strip()[-300:]!r}")
        if left:
            why.append(f"left behind {left}")
        return {"seconds": seconds, "to_message": to_message, "ok": not why, "why": "; ".join(why), "err": after,
                "stacks": stacks if where else []}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--only", nargs="*", default=None, help="commands whose names contain one of these words")
    p.add_argument("--signals", nargs="+", default=["INT", "TERM"], choices=["INT", "TERM"])
    p.add_argument("--divisions", type=int, default=600, help="squares per box edge for dipte aero (12 d^2 triangles)")
    p.add_argument("--uq-samples", type=int, default=4_194_304)
    p.add_argument("--where", action="store_true", help="print the Python stacks between the signal and the exit")
    args = p.parse_args()
    rows = []
    print(f"{'command':40s} {'signal':7s} {'median s':>9s} {'max s':>7s} {'message s':>9s} {'checks':>7s} "
          f"{'load 1m':>8s}", flush=True)
    for name, (argv, files, pattern, delay) in commands(args.divisions, args.uq_samples).items():
        if args.only and not any(w in name for w in args.only):
            continue
        for sig in args.signals:
            signum = getattr(signal, "SIG" + sig)
            load = os.getloadavg()[0]
            runs = [run_once(argv, files, pattern, delay, signum, args.where) for _ in range(args.repeat)]
            times = [r["seconds"] for r in runs]
            ok = all(r["ok"] for r in runs)
            message = statistics.median(r.get("to_message", float("nan")) for r in runs)
            row = (name, "SIG" + sig, statistics.median(times), max(times), message, "ok" if ok else "FAILED", load)
            rows.append(row)
            print(f"{row[0]:40s} {row[1]:7s} {row[2]:9.3f} {row[3]:7.3f} {row[4]:9.3f} {row[5]:>7s} {row[6]:8.2f}",
                  flush=True)
            for r in runs:
                if not r["ok"]:
                    print(f"    {r['why']}\n    stderr after the signal:\n{r['err'][:2000]}", flush=True)
                for i, stack in enumerate(r.get("stacks", [])):
                    print(f"    stack {0.1 * (i + 1):.1f} s after the signal:\n" + stack, flush=True)
    print(f"load average at the end: {' '.join(f'{x:.2f}' for x in os.getloadavg())} on {os.cpu_count()} CPUs")
    return 0 if all(r[5] == "ok" for r in rows) else 1


if __name__ == "__main__":
    sys.exit(main())
