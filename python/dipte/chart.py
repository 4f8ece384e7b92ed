"""Stability charts (docs/model.md) from Python: run, save, load. The engine does the work
(dipte._core.sweep_dipte / sweep_mathieu, GIL released, Ctrl-C stops it); this module
records the inputs beside the arrays and writes files atomically."""
from __future__ import annotations

import csv
import io
import json
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from . import _core
from ._files import NpzReader, atomic_write_bytes, finite_or_none, write_npz

#: The Hill classes by their integer code in Chart.hill_class and in chart files (docs/charts.md):
#: 0 stable, 1 unstable, 2 period doubling, 3 boundary.
CLASS_NAMES = ("stable", "unstable", "period_doubling", "boundary")

#: Chart arrays, in the order files hold them.
FIELDS = ("phi", "damped_spectral_radius", "error_estimate", "hill_class", "lyapunov")
#: The NumPy dtype kinds of the fields in a chart or points file ('f' float, 'i'/'u' integer).
FIELD_KINDS = {"phi": "f", "damped_spectral_radius": "f", "error_estimate": "f", "hill_class": "iu", "lyapunov": "iub"}


@dataclass
class Chart:
    """A chart: axes (name -> values, C order, last axis fastest) and one array per field."""

    axes: dict
    phi: np.ndarray
    damped_spectral_radius: np.ndarray
    error_estimate: np.ndarray
    hill_class: np.ndarray
    lyapunov: np.ndarray
    inputs: dict = field(default_factory=dict)
    seconds: float = float("nan")
    steps_per_period: int = 0
    threads: int = 0
    #: False where the coefficients are not known to be smooth between listed breakpoints (a
    #: Python system without smooth = True): error_estimate may then be far below the actual error.
    error_estimate_trusted: bool = False

    @classmethod
    def from_result(cls, result: dict) -> "Chart":
        """A Chart from the engine's result dict (arrays, axes, inputs, timing)."""
        return cls(axes={name: np.asarray(values) for name, values in result["axes"]},
                   **{k: result[k] for k in FIELDS}, inputs=dict(result["inputs"]),
                   seconds=result["seconds"], steps_per_period=result["steps_per_period"],
                   threads=result["threads"], error_estimate_trusted=bool(result["error_estimate_trusted"]))

    @property
    def shape(self) -> tuple:
        """Cells along each axis, in the axes' order [-]."""
        return self.phi.shape

    def __repr__(self) -> str:
        axes = " x ".join(f"{n} [{_axis_unit(n)}] {v[0]:g}..{v[-1]:g} ({len(v)})" if len(v) else f"{n} (0)"
                          for n, v in self.axes.items())
        shares = ", ".join(f"{name} {100 * self.fraction(name):.1f} %" for name in CLASS_NAMES
                           if self.fraction(name) > 0)
        timing = (f", {self.seconds:.2f} s on {self.threads} threads" if np.isfinite(self.seconds) else "")
        return f"Chart({axes}: {self.cells} cells; {shares}{timing})"

    @property
    def cells(self) -> int:
        """Number of cells [-]."""
        return int(self.phi.size)

    @property
    def lyapunov_fraction(self) -> float:
        """Share of cells where Lyapunov's criterion holds [-] (0 to 1)."""
        return float(self.lyapunov.mean())

    def fraction(self, name: str) -> float:
        """Share of cells in Hill class `name` (stable, unstable, period_doubling, boundary)."""
        return float(np.mean(self.hill_class == CLASS_NAMES.index(name)))

    def save_npz(self, path) -> Path:
        """NumPy .npz: every field, the axes as axis_<name>, inputs as JSON text."""
        arrays = {k: getattr(self, k) for k in FIELDS}
        arrays.update({f"axis_{n}": v for n, v in self.axes.items()})
        arrays["axis_names"] = np.array(list(self.axes))
        # Typed: numbers as JSON numbers (null when not finite), switches as true/false.
        arrays["inputs_json"] = np.array(json.dumps(finite_or_none(self.inputs), allow_nan=False))
        return write_npz(path, arrays)

    def save_csv(self, path) -> Path:
        """CSV as the C++ writer makes it: the header row, then '#' comment lines (what the
        hill_class codes mean, the inputs as 'key = value'), then one row per cell, one column
        per axis and per field. numpy.genfromtxt(names=True) and pandas.read_csv(comment="#")
        read it as it is."""
        text = io.StringIO()
        writer = csv.writer(text, lineterminator="\n")
        names = list(self.axes)
        writer.writerow(names + ["phi", "damped_spectral_radius", "error_estimate", "hill_class", "lyapunov"])
        text.write(f"# {_core.hill_class_legend}\n")
        for k, v in self.inputs.items():
            text.write(f"# {k} = {input_text(v)}\n")
        grids = np.meshgrid(*[self.axes[n] for n in names], indexing="ij")
        cols = [g.ravel() for g in grids] + [getattr(self, k).ravel() for k in FIELDS]
        for row in zip(*cols):
            writer.writerow([repr(float(x)) if isinstance(x, (float, np.floating)) else int(x) for x in row])
        return atomic_write_bytes(path, text.getvalue().encode())

    @classmethod
    def load_npz(cls, path) -> "Chart":
        """A Chart read back from a .npz that save_npz or dipte_sweep wrote (a path or a binary
        file object); InputError for anything else, naming the file and the array."""
        with NpzReader(path, "chart") as z:
            names = [str(n) for n in z.array("axis_names", "U", ndim=1)]
            axes = {n: z.array(f"axis_{n}", "f", ndim=1) for n in names}
            shape = tuple(len(a) for a in axes.values())
            fields = {k: z.array(k, FIELD_KINDS[k], shape=shape) for k in FIELDS}
            inputs = z.json("inputs_json")
        # (Files written before the inputs were typed hold "true" and "false" as strings.)
        return cls(axes=axes, **fields, inputs=inputs,
                   error_estimate_trusted=inputs.get("error_estimate_trusted") in (True, "true"))


def input_text(value) -> str:
    """A chart input as the engine writes it in CSV comment lines: true/false, integers in
    full, a number in the shortest of 6 to 17 significant digits that reads back to it."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        if not math.isfinite(value):
            return "nan" if math.isnan(value) else ("inf" if value > 0 else "-inf")
        for digits in range(6, 18):
            text = f"{value:.{digits}g}"
            if float(text) == value:
                return text
    return str(value)


def _axis_unit(name: str) -> str:
    """The registry unit of a chart axis; '-' for the axes of other systems (Mathieu's a, q)."""
    try:
        return _core.parameter(name).unit
    except _core.InputError:
        return "-"


class _Progress:
    """Progress of a chart on stderr: a bar redrawn in place on a terminal, a plain line
    every 5 s otherwise (logs stay readable); nothing when quiet. Called by the engine
    about every 0.2 s with (done, total) cells (or another `unit`); returns None (never cancels)."""

    width = 30  # characters of the bar

    def __init__(self, label: str, quiet: bool, stream=None, unit: str = "cells"):
        self.label, self.quiet, self.start, self.unit = label, quiet, time.perf_counter(), unit
        self.stream = stream or sys.stderr
        self.tty = getattr(self.stream, "isatty", lambda: False)()
        self.last_line = self.start
        self.drawn = False

    def __call__(self, done: int, total: int) -> None:
        if self.quiet:
            return
        now = time.perf_counter()
        if not self.tty and now - self.last_line < 5.0:
            return
        self.last_line = now
        elapsed = now - self.start
        rate = done / elapsed if elapsed > 0 else 0
        left = f"about {(total - done) / rate:.0f} s left" if rate > 0 else "starting"
        fill = int(self.width * done / total) if total else self.width
        bar = "#" * fill + "-" * (self.width - fill)
        text = f"{self.label} [{bar}] {100 * done / total:5.1f} % of {total:,} {self.unit}, {elapsed:.1f} s, {left}"
        self.stream.write(("\r" + text + " ") if self.tty else (text + "\n"))
        self.stream.flush()
        self.drawn = True

    def close(self) -> None:
        if self.drawn and self.tty:
            self.stream.write("\n")
            self.stream.flush()


def axis(name: str, start: float, stop: float, n: int, scale: str = "linear") -> _core.SweepAxis:
    """An axis of n values from start to stop, 'linear' or 'log' spaced."""
    if scale == "linear":
        return _core.linear_axis(name, start, stop, n)
    if scale == "log":
        return _core.log_axis(name, start, stop, n)
    raise _core.InputError(f"axis '{name}': scale must be 'linear' or 'log', got {scale!r}")


def run_sweep(sweep, spec, label: str = "chart", quiet: bool = True) -> Chart:
    """Runs `sweep` (_core.sweep_dipte or _core.sweep_mathieu) on a spec with progress on
    stderr unless quiet; Ctrl-C stops it (KeyboardInterrupt)."""
    progress = _Progress(label, quiet)
    try:
        return Chart.from_result(sweep(spec, progress))
    finally:
        progress.close()


#: Keyword arguments of stability_chart that define the model (those of ModelSpec).
MODEL_KEYS = ("apogee_km", "perigee_km", "profile", "source", "vehicle", "coefficients", "forcing",
              "rate_coupling", "gravity_gradient", "density_scale", "fit_samples", "fit_sampling")


def stability_chart(axes=None, quiet: bool = True, model=None, **options) -> Chart:
    """A DiPTE chart. axes: SweepAxis list over any registry parameter (dipte.parameters();
    default C_ma in [-10, 0] x w in [-50, 0], 101 x 101). The model: a ModelSpec, or the
    keyword arguments of ModelSpec (apogee_km, perigee_km, profile, source, vehicle,
    coefficients, gravity_gradient, density_scale, fit_samples, fit_sampling); the sweep:
    path, fast, cvode, boundary_tolerance, max_memory_bytes, threads."""
    model_options = {k: options.pop(k) for k in list(options) if k in MODEL_KEYS}
    if model is not None and model_options:
        raise _core.InputError(f"stability_chart: give the model as model= or as keywords, not both "
                               f"(got model= and {sorted(model_options)})")
    model = model if model is not None else _core.ModelSpec(**model_options)
    if axes is not None:
        options["axes"] = list(axes)
    return run_sweep(_core.sweep_dipte, _core.DipteChartSpec(model=model, **options), "stability chart", quiet)


def mathieu_chart(axes=None, quiet: bool = True, **spec) -> Chart:
    """A Mathieu chart over axes 'a' and 'q' (default a in [0, 20] x q in [0, 10])."""
    if axes is not None:
        spec["axes"] = list(axes)
    return run_sweep(_core.sweep_mathieu, _core.MathieuChartSpec(**spec), "Mathieu chart", quiet)


def evaluate_points(names, values, model=None, family: str = "dipte", options=None, progress=None,
                    quiet: bool = True, **sweep) -> dict:
    """The Floquet analysis at a list of points (not a grid): values of shape (n, len(names)),
    one column per parameter (family "dipte": registry parameters and f107, solar activity
    [sfu]; "mathieu": a and q), the others at the model's values (default: the DiPTE case).
    options: a SweepOptions, or its fields as keywords (path, fast, cvode, boundary_tolerance,
    max_memory_bytes, threads, progress_interval). Returns a dict of arrays of length n
    (phi, damped_spectral_radius, error_estimate, hill_class, lyapunov) with names, values,
    inputs, tabulations, steps_per_period, seconds and threads; the same numbers as a chart's
    cells (docs/uq.md, "Point evaluation"). Progress on stderr unless quiet (or progress(done, total))."""
    if options is not None and sweep:
        raise _core.InputError(f"evaluate_points: give options= or its fields as keywords, not both (got {sorted(sweep)})")
    if options is None:
        if family == "mathieu":
            sweep.setdefault("fast", _core.mathieu_fast_options)
        options = _core.SweepOptions(**sweep)
    shown = _Progress("points", quiet, unit="points")
    callback = progress if progress is not None else shown
    try:
        if family == "dipte":
            return _core.evaluate_points_dipte(model if model is not None else _core.ModelSpec(), list(names),
                                               values, options, callback)
        if family == "mathieu":
            if model is not None:
                raise _core.InputError("evaluate_points: the Mathieu family takes no model (its parameters are a and q)")
            return _core.evaluate_points_mathieu(list(names), values, options, callback)
        raise _core.InputError(f"evaluate_points: family must be 'dipte' or 'mathieu', got {family!r}")
    finally:
        shown.close()
