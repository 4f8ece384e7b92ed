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

from ._core import (
    DipteChartSpec, FastOptions, InputError, MathieuChartSpec, MathieuSystem, ModelSpec, SweepAxis, SweepOptions,
    evaluate_points_dipte, evaluate_points_mathieu, hill_class_legend, linear_axis, log_axis, mathieu_fast_options,
    roll_yaw_class_legend,
    choices, nearest_name, parameter, parameters, stable_bands, sweep_dipte, sweep_mathieu, uncertain_parameter_names,
    chart_spec, sweep_system,  # re-exported: dipte.chart is their place in the API
)
from ._export import Variable, attrs, dataframe, dataset, html_table, number, pandas, span, unit_name
from ._files import NpzReader, atomic_write_bytes, finite_or_none, write_npz

#: The Hill classes by their integer code in Chart.hill_class and in chart files (docs/charts.md):
#: 0 stable, 1 unstable, 2 period doubling, 3 boundary.
CLASS_NAMES = tuple(name for name, _ in choices()["stability_class"])

#: Chart arrays, in the order files hold them (the CSV's columns after the axes).
FIELDS = ("phi", "rotation_number", "damped_spectral_radius", "error_estimate", "hill_class", "lyapunov")
#: The NumPy dtype kinds of the fields in a chart or points file ('f' float, 'i'/'u' integer).
FIELD_KINDS = {"phi": "f", "rotation_number": "f", "damped_spectral_radius": "f", "error_estimate": "f",
               "hill_class": "iu", "lyapunov": "iub"}
#: The fields' dtypes as the engine returns them (and the chart files and Zarr stores hold them).
FIELD_DTYPES = {"phi": "f8", "rotation_number": "f8", "damped_spectral_radius": "f8", "error_estimate": "f8",
                "hill_class": "i1", "lyapunov": "u1"}
#: The fields' units and meanings (docs/charts.md, "Fields per cell"), for the exports.
FIELD_UNITS = {"phi": ("-", "tr(Phi_H) / 2 of the Hill monodromy over one period"),
               "rotation_number": ("half-turns per period", "the lifted rotation number rho"),
               "damped_spectral_radius": ("per period", "max |lambda_D| of the damped monodromy"),
               "error_estimate": ("-", "the fast path's estimate of the error of phi (nan: not computed)"),
               "hill_class": ("-", "the Hill class code"),
               "lyapunov": ("-", "1 where Lyapunov's sufficient criterion holds")}
#: The integer fields' codes, as CF flag attributes in the exports.
FIELD_FLAGS = {"hill_class": {"flag_values": np.arange(len(CLASS_NAMES), dtype=np.int8),
                              "flag_meanings": " ".join(CLASS_NAMES)},
               "lyapunov": {"flag_values": np.array([0, 1], dtype=np.uint8), "flag_meanings": "fails holds"}}
#: The roll-yaw classes by their integer code in Chart.roll_yaw_class (-1: no periodic reference).
ROLL_YAW_CLASS_NAMES = tuple(name for name, _ in choices()["roll_yaw_class"])
#: A chart's roll-yaw arrays (stability_chart(..., roll_yaw=True); None otherwise), after FIELDS in files.
ROLL_YAW_FIELDS = ("roll_yaw_class", "roll_yaw_spectral_radius", "roll_yaw_error_estimate")
FIELD_KINDS.update({"roll_yaw_class": "i", "roll_yaw_spectral_radius": "f", "roll_yaw_error_estimate": "f"})
FIELD_DTYPES.update({"roll_yaw_class": "i1", "roll_yaw_spectral_radius": "f8", "roll_yaw_error_estimate": "f8"})
FIELD_UNITS.update({
    "roll_yaw_class": ("-", "the roll-yaw class code (-1: no periodic reference)"),
    "roll_yaw_spectral_radius": ("per period", "max |lambda| of the 4 x 4 roll-yaw monodromy (nan: no reference)"),
    "roll_yaw_error_estimate": ("-", "the roll-yaw monodromy's error estimate (nan: no reference)")})
FIELD_FLAGS["roll_yaw_class"] = {"flag_values": np.arange(-1, len(ROLL_YAW_CLASS_NAMES), dtype=np.int8),
                                 "flag_meanings": " ".join(("no_reference",) + ROLL_YAW_CLASS_NAMES)}
#: Why a file or store without rotation_number is refused rather than read (docs/charts.md).
OLD_FILE_HINT = "written before dipte recorded the rotation number rho, which phi alone cannot give: compute it again"


def missing_fields(result, what: str) -> None:
    """InputError naming `what` and the fields of FIELDS that the mapping `result` lacks.

    E.g. an engine= of a probability run, a file or store of an older dipte.

    Parameters
    ----------
    result : mapping
        The arrays by field name.
    what : str
        What `result` is, for the message.

    Raises
    ------
    InputError
        Where a field is missing (with OLD_FILE_HINT where it is rotation_number alone).
    """
    missing = [k for k in FIELDS if k not in result]
    if missing:
        hint = f" ({OLD_FILE_HINT})" if missing == ["rotation_number"] else ""
        raise InputError(f"{what} has no {', '.join(repr(k) for k in missing)}{hint}")


def rotation_band(rotation_number) -> np.ndarray:
    """rho's band [-] per value (docs/model.md, "Rotation number").

    2 m where rho = m (an instability interval, |phi| >= 1), 2 m + 1 where m < rho < m + 1 (a
    stable band); -1 where rho is NaN (no result). Two values whose bands differ have a Hill
    boundary between them; every odd band strictly between two bands is a stable band that
    lies between the two values.

    Parameters
    ----------
    rotation_number : array_like
        rho [half-turns per period].

    Returns
    -------
    numpy.ndarray
        int64, the shape of the input.
    """
    rho = np.asarray(rotation_number, dtype=float)
    floor = np.floor(rho)
    with np.errstate(invalid="ignore"):
        band = 2 * floor + (rho != floor)
    return np.where(np.isfinite(rho), band, -1).astype(np.int64)


@dataclass
class Chart:
    """A chart: axes and one array per field (FIELDS).

    rho's bands between cells: bands, band_boundaries, hidden_bands, refine_bands
    (docs/charts.md, "Bands between cells").

    Parameters
    ----------
    axes : dict
        name -> values [the parameter's unit], C order, last axis fastest.
    phi : numpy.ndarray
        tr(Phi_H) / 2 [-] per cell.
    rotation_number : numpy.ndarray
        The lifted rotation number rho [half-turns per period] per cell.
    damped_spectral_radius : numpy.ndarray
        max |lambda_D| [per period] per cell.
    error_estimate : numpy.ndarray
        The fast path's estimate of the error of phi [-] (nan: not computed).
    hill_class : numpy.ndarray
        The Hill class code per cell (CLASS_NAMES).
    lyapunov : numpy.ndarray
        1 where Lyapunov's sufficient criterion holds.
    inputs : dict
        The inputs that made it.
    seconds : float
        Wall time [s].
    steps_per_period : int
        The engine's steps per period [-].
    threads : int
        The engine's threads [-].
    error_estimate_trusted : bool
        False where the coefficients are not known to be smooth between listed breakpoints (a
        Python system without smooth = True): error_estimate may then be far below the actual
        error.
    roll_yaw_class : numpy.ndarray, optional
        With roll_yaw=True: the roll-yaw class code per cell (ROLL_YAW_CLASS_NAMES, -1 no
        periodic reference); None otherwise.
    roll_yaw_spectral_radius : numpy.ndarray, optional
        max |lambda| of the 4 x 4 roll-yaw monodromy [per period] (nan where -1).
    roll_yaw_error_estimate : numpy.ndarray, optional
        Its monodromy's error estimate [-] (nan where -1).
    """

    axes: dict
    phi: np.ndarray
    #: The lifted rotation number rho [half-turns per period] of each cell (docs/model.md).
    rotation_number: np.ndarray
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
    #: With roll_yaw=True (else None): the roll-yaw class code per cell (ROLL_YAW_CLASS_NAMES; -1 no
    #: periodic reference), max |lambda| of the 4 x 4 monodromy [per period] and its error estimate [-].
    roll_yaw_class: np.ndarray | None = None
    roll_yaw_spectral_radius: np.ndarray | None = None
    roll_yaw_error_estimate: np.ndarray | None = None

    @classmethod
    def from_result(cls, result: dict) -> "Chart":
        """A Chart from the engine's result dict (arrays, axes, inputs, timing).

        Parameters
        ----------
        result : dict
            What _core.sweep_dipte or _core.sweep_mathieu returned.

        Returns
        -------
        Chart
            The chart.
        """
        return cls(axes={name: np.asarray(values) for name, values in result["axes"]},
                   **{k: result[k] for k in FIELDS}, inputs=dict(result["inputs"]),
                   seconds=result["seconds"], steps_per_period=result["steps_per_period"],
                   threads=result["threads"], error_estimate_trusted=bool(result["error_estimate_trusted"]),
                   **{k: result[k] for k in ROLL_YAW_FIELDS if k in result})

    @property
    def fields(self) -> tuple:
        """The chart's arrays' names: FIELDS, then ROLL_YAW_FIELDS when it has them."""
        return FIELDS + (ROLL_YAW_FIELDS if self.roll_yaw_class is not None else ())

    def roll_yaw_fraction(self, name: str) -> float:
        """Share of cells in roll-yaw class `name` [-] (0 to 1; 'no_reference' for code -1).

        Parameters
        ----------
        name : str
            A name of ROLL_YAW_CLASS_NAMES, or no_reference.

        Returns
        -------
        float
            The share [-].

        Raises
        ------
        InputError
            Where the chart has no roll-yaw fields or the name is unknown.
        """
        if self.roll_yaw_class is None:
            raise InputError("this chart has no roll-yaw fields (compute it with roll_yaw=True)")
        names = ("no_reference",) + ROLL_YAW_CLASS_NAMES
        if name not in names:
            raise InputError(f"roll-yaw class must be one of {', '.join(names)}, got {name!r}")
        return float(np.mean(self.roll_yaw_class == names.index(name) - 1))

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

    def _repr_html_(self) -> str:
        rows = [(f"axis {n}", span(v, _axis_unit(n))) for n, v in self.axes.items()]
        rows += [("cells", number(self.cells))]
        rows += [(f"{name} share", f"{100 * self.fraction(name):.1f} %") for name in CLASS_NAMES]
        rows += [("Lyapunov share", f"{100 * self.lyapunov_fraction:.1f} %"),
                 ("max error estimate", number(float(np.nanmax(self.error_estimate)) if
                                               np.any(np.isfinite(self.error_estimate)) else None)),
                 ("error estimate trusted", number(self.error_estimate_trusted))]
        if np.isfinite(self.seconds):
            rows.append(("time", f"{self.seconds:.3g} s on {self.threads} threads"))
        return html_table("Chart", rows)

    def _variables(self) -> tuple:
        """The coordinates (one per axis) and the fields, as the exports name them."""
        coords = [Variable(n, (unit_name(n, _axis_unit(n)),), values, _axis_unit(n), _axis_label(n), {"parameter": n})
                  for n, values in self.axes.items()]
        dims = tuple(c.name for c in coords)
        fields = [Variable(k, dims, getattr(self, k), FIELD_UNITS[k][0], FIELD_UNITS[k][1], FIELD_FLAGS.get(k))
                  for k in self.fields]
        return coords, fields

    def _export_inputs(self) -> dict:
        return {**self.inputs, "seconds": self.seconds, "steps_per_period": self.steps_per_period,
                "threads": self.threads, "error_estimate_trusted": self.error_estimate_trusted}

    def to_xarray(self):
        """The chart as an xarray Dataset.

        Needs xarray (pip install 'dipte[xarray]').

        Returns
        -------
        xarray.Dataset
            One dimension per axis, named with its unit (`cma`, `inertia_kg_m2`, `apogee_km`;
            attrs: units, label, the registry parameter), one variable per field (FIELDS, attrs:
            units; hill_class and lyapunov with CF flag attributes) and the inputs as attrs.
        """
        coords, fields = self._variables()
        return dataset(coords, fields, self._export_inputs())

    def to_dataframe(self):
        """The chart as a pandas DataFrame, one row per cell.

        Needs pandas (pip install 'dipte[xarray]').

        Returns
        -------
        pandas.DataFrame
            A MultiIndex over the axes (named as to_xarray names them, C order like the CSV), one
            column per field; attrs: the inputs and "units".
        """
        coords, fields = self._variables()
        return dataframe(coords, fields, self._export_inputs())

    @property
    def cells(self) -> int:
        """Number of cells [-]."""
        return int(self.phi.size)

    @property
    def lyapunov_fraction(self) -> float:
        """Share of cells where Lyapunov's criterion holds [-] (0 to 1)."""
        return float(self.lyapunov.mean())

    def fraction(self, name: str) -> float:
        """Share of cells in Hill class `name` [-] (0 to 1).

        Parameters
        ----------
        name : str
            stable, unstable, period_doubling or boundary.

        Returns
        -------
        float
            The share [-].
        """
        return float(np.mean(self.hill_class == CLASS_NAMES.index(name)))

    def save_npz(self, path) -> Path:
        """NumPy .npz: every field, the axes as axis_<name>, inputs as JSON text.

        Parameters
        ----------
        path : str or os.PathLike
            The file written (atomically).

        Returns
        -------
        pathlib.Path
            The path written.
        """
        arrays = {k: getattr(self, k) for k in self.fields}
        arrays.update({f"axis_{n}": v for n, v in self.axes.items()})
        arrays["axis_names"] = np.array(list(self.axes))
        # Typed: numbers as JSON numbers (null when not finite), switches as true/false.
        arrays["inputs_json"] = np.array(json.dumps(finite_or_none(self.inputs), allow_nan=False))
        return write_npz(path, arrays)

    def save_csv(self, path) -> Path:
        """CSV as the C++ writer makes it.

        The header row, then '#' comment lines (what the hill_class codes mean, the inputs as
        'key = value'), then one row per cell, one column per axis and per field.
        numpy.genfromtxt(names=True) and pandas.read_csv(comment="#") read it as it is.

        Parameters
        ----------
        path : str or os.PathLike
            The file written (atomically).

        Returns
        -------
        pathlib.Path
            The path written.
        """
        text = io.StringIO()
        writer = csv.writer(text, lineterminator="\n")
        names = list(self.axes)
        writer.writerow(names + list(self.fields))
        text.write(f"# {hill_class_legend}\n")
        if self.roll_yaw_class is not None:
            text.write(f"# {roll_yaw_class_legend}\n")
        for k, v in self.inputs.items():
            text.write(f"# {k} = {input_text(v)}\n")
        grids = np.meshgrid(*[self.axes[n] for n in names], indexing="ij")
        cols = [g.ravel() for g in grids] + [getattr(self, k).ravel() for k in self.fields]
        for row in zip(*cols):
            writer.writerow([repr(float(x)) if isinstance(x, (float, np.floating)) else int(x) for x in row])
        return atomic_write_bytes(path, text.getvalue().encode())

    @classmethod
    def load_npz(cls, path) -> "Chart":
        """A Chart read back from a .npz that save_npz or dipte_sweep wrote.

        Parameters
        ----------
        path : str or os.PathLike or file
            A path or a binary file object.

        Returns
        -------
        Chart
            The chart.

        Raises
        ------
        InputError
            For anything else, naming the file and the array.
        """
        with NpzReader(path, "chart") as z:
            names = known_names(z, "axis_names", z.array("axis_names", "U", ndim=1))
            axes = {n: z.array(f"axis_{n}", "f", ndim=1, itemsize=8) for n in names}
            for n, a in axes.items():
                z.finite(f"axis_{n}", a)
            shape = tuple(len(a) for a in axes.values())
            fields = read_fields(z, shape)
            inputs = z.json("inputs_json")
        # (Files written before the inputs were typed hold "true" and "false" as strings.)
        return cls(axes=axes, **fields, inputs=inputs,
                   error_estimate_trusted=inputs.get("error_estimate_trusted") in (True, "true"))

    @classmethod
    def load_csv(cls, path) -> "Chart":
        """A Chart read back from a CSV that save_csv or dipte_sweep wrote.

        The header row, the '#' lines (the inputs, numbers and true/false typed as their text
        reads), one row per cell in C order. The shape is taken from the axis columns (each axis's
        values are those of its first run of cells; an axis that repeats a value in a row reads as
        the same cells over a shorter axis and more rows of the others).

        Parameters
        ----------
        path : str or os.PathLike
            The file.

        Returns
        -------
        Chart
            The chart.

        Raises
        ------
        InputError
            For anything else, naming the file, the line or the column.
        """
        import re
        name = str(path)

        def error(text):
            return InputError(f"chart file '{name}' {text}")

        try:
            lines = Path(path).read_text().splitlines()
        except (OSError, UnicodeDecodeError) as exc:
            raise error(f"cannot be read ({type(exc).__name__}: {exc})") from None
        if not lines:
            raise error("is empty")
        header = next(csv.reader([lines[0]]))
        missing = [k for k in FIELDS if k not in header]
        if missing:
            hint = f" ({OLD_FILE_HINT})" if missing == ["rotation_number"] else " (not a chart file dipte wrote?)"
            raise error(f"has no column {', '.join(repr(k) for k in missing)}{hint}")
        names = [h for h in header if h not in FIELDS + ROLL_YAW_FIELDS]
        inputs, rows = {}, []
        for number, line in enumerate(lines[1:], start=2):
            if line.startswith("#"):
                if " = " in line:
                    key, text = line[2:].split(" = ", 1)
                    inputs[key] = (text == "true" if text in ("true", "false") else int(text)
                                   if re.fullmatch(r"[-+]?\d+", text) else _number_or_text(text))
                continue
            row = next(csv.reader([line]), [])
            if len(row) != len(header):
                raise error(f"line {number} has {len(row)} values, the header {len(header)}")
            try:
                rows.append([float(x) for x in row])
            except ValueError:
                raise error(f"line {number} holds a value that is not a number: {line!r}") from None
        table = np.array(rows, dtype=float).reshape(len(rows), len(header))
        column = {h: table[:, j] for j, h in enumerate(header)}
        axes = _grid_axes(error, names, [column[n] for n in names])
        shape = tuple(len(v) for v in axes.values())
        fields = {}
        present = [k for k in ROLL_YAW_FIELDS if k in header]
        if present and len(present) != len(ROLL_YAW_FIELDS):
            raise error(f"has the roll-yaw column(s) {present} without the others of {list(ROLL_YAW_FIELDS)}")
        for k in FIELDS + tuple(present):
            values = column[k]
            if FIELD_DTYPES[k][0] in "iu" and not np.array_equal(values, np.round(values)):
                raise error(f"has a column '{k}' that is not integer")
            fields[k] = values.astype(FIELD_DTYPES[k]).reshape(shape)
        return cls(axes=axes, **fields, inputs=inputs,
                   error_estimate_trusted=inputs.get("error_estimate_trusted") is True)

    # --- rho's bands ---------------------------------------------------------------------

    @property
    def bands(self) -> np.ndarray:
        """rho's band per cell [-].

        rotation_band: 2 m where rho = m, an instability interval; 2 m + 1 where m < rho < m + 1,
        a stable band; -1 where rho is NaN.
        """
        return rotation_band(self.rotation_number)

    def axis_index(self, axis) -> int:
        """The position [-] of an axis given by name or position.

        Parameters
        ----------
        axis : str or int
            The axis, by name or position.

        Returns
        -------
        int
            Its position [-].

        Raises
        ------
        InputError
            Naming the axes, where there is no such axis.
        """
        names = list(self.axes)
        if isinstance(axis, (int, np.integer)) and not isinstance(axis, bool) and -len(names) <= axis < len(names):
            return int(axis) % len(names)
        if axis in names:
            return names.index(axis)
        raise InputError(f"chart axis {axis!r}: the chart's axes are {names} (a name or a position)")

    def _pair_bands(self, axis) -> tuple:
        """(axis position, band of each pair's first cell, band of its second) along `axis`."""
        k = self.axis_index(axis)
        b = self.bands
        n = b.shape[k]
        return k, np.take(b, np.arange(n - 1), axis=k), np.take(b, np.arange(1, n), axis=k)

    def _pairs(self, mask) -> np.ndarray:
        return np.argwhere(mask).astype(np.int64).reshape(-1, self.phi.ndim)

    def band_boundaries(self, axis) -> np.ndarray:
        """The adjacent cell pairs along `axis` whose bands differ.

        At least one Hill boundary lies between the two cells. Pairs with a NaN rho are left out.

        Parameters
        ----------
        axis : str or int
            The axis, by name or position.

        Returns
        -------
        numpy.ndarray
            int64 (pairs, axes): each row the index of a pair's first cell, the second one further
            along the axis; C order.
        """
        _, first, second = self._pair_bands(axis)
        return self._pairs((first != second) & (first >= 0) & (second >= 0))

    def hidden_band_counts(self, axis) -> np.ndarray:
        """For each adjacent pair along `axis`, how many stable bands lie between the two cells.

        Those that neither cell is in [-], the odd bands strictly between theirs (rho is continuous
        along the segment, so it passes through every band between). Both cells unstable with
        different integers rho hide at least one; 0 where rho is NaN.

        Parameters
        ----------
        axis : str or int
            The axis, by name or position.

        Returns
        -------
        numpy.ndarray
            The counts [-], the chart's shape with one less along the axis.
        """
        _, first, second = self._pair_bands(axis)
        lo, hi = np.minimum(first, second), np.maximum(first, second)
        return np.where((lo >= 0) & (hi > lo), hi // 2 - (lo + 1) // 2, 0)

    def hidden_bands(self, axis) -> np.ndarray:
        """The adjacent cell pairs along `axis` with a stable band between them that the grid does not show.

        hidden_band_counts > 0: e.g. both cells unstable with different integers rho.

        Parameters
        ----------
        axis : str or int
            The axis, by name or position.

        Returns
        -------
        numpy.ndarray
            The pairs, as band_boundaries lists them.
        """
        return self._pairs(self.hidden_band_counts(axis) > 0)

    def refine_bands(self, axis, model=None, which: str = "hidden", xtol: float = 1e-12,
                     max_rotation_step: float = 0.05, min_samples: int = 64) -> "BandRefinement":
        """Resolves the stable bands between adjacent cells along `axis`.

        For each pair of `which`, _core.stable_bands over the axis's parameter from one cell's
        value to the other's, the other axes at the pair's values; the fast path with the chart's
        fast options (also for a chart of the CVODE path).

        Cost: per pair, the evaluations of stable_bands (BandRefinement.evaluations and .seconds
        give the totals): where rho is monotone in the parameter (C_ma, sigma; `guaranteed`) about
        2 + 2 log2(cell width / (xtol |value|)) / 8 rounds of 8 lanes per boundary, e.g. 1554
        evaluations (0.04 s) for the 18 boundaries of C_ma in [-6, -1]; elsewhere at least
        min_samples more. A DiPTE pair costs about what a few hundred chart cells do.

        Parameters
        ----------
        axis : str or int
            The axis, by name or position.
        model : ModelSpec, optional
            The ModelSpec the chart was made with (a DiPTE chart; checked against the chart's
            inputs), None for a Mathieu chart (MathieuSystem(a, q)).
        which : str
            "hidden": hidden_bands; "boundaries": band_boundaries.
        xtol : float
            As stable_bands takes it [-].
        max_rotation_step : float
            As stable_bands takes it [half-turns].
        min_samples : int
            As stable_bands takes it [-].

        Returns
        -------
        BandRefinement
            The pairs and the bands found between their cells.
        """
        return refine_bands(self, axis, model, which, xtol, max_rotation_step, min_samples)


@dataclass
class RefinedPair:
    """One adjacent cell pair of a chart and the stable bands found between its cells.

    Parameters
    ----------
    cell : tuple of int
        The pair's first cell (its index).
    next_cell : tuple of int
        The second cell (one further along the axis).
    lower, upper : float
        The axis's parameter from `lower` to `upper` [the parameter's unit] (the two cells'
        values).
    fixed : dict
        The other axes' values of the pair [their units].
    expected : int
        Stable bands the two cells' bands imply lie between them [-] (Chart.hidden_band_counts).
    result : StableBands
        What _core.stable_bands found over [lower, upper].
    """

    #: The pair's first cell (its index) and second cell (one further along the axis).
    cell: tuple
    next_cell: tuple
    #: The axis's parameter from `lower` to `upper` [the parameter's unit] (the two cells' values).
    lower: float
    upper: float
    #: The other axes' values of the pair [their units].
    fixed: dict
    #: Stable bands the two cells' bands imply lie between them [-] (Chart.hidden_band_counts).
    expected: int
    #: What _core.stable_bands found over [lower, upper].
    result: object

    @property
    def bands(self) -> list:
        """The stable bands found between the cells (StableBand: lower, upper, rotation_floor, ...)."""
        return list(self.result.bands)

    @property
    def resolved(self) -> bool:
        """True when the search found at least the `expected` bands."""
        return len(self.result.bands) >= self.expected


@dataclass
class BandRefinement:
    """Chart.refine_bands's answer: the stable bands between adjacent cells along one axis.

    Parameters
    ----------
    axis : str
        The axis refined (its name).
    pairs : list of RefinedPair
        The pairs and the bands found between their cells.
    evaluations : int
        Floquet evaluations of every search together [-].
    seconds : float
        Wall time of the searches [s].
    """

    #: The axis refined (its name).
    axis: str
    pairs: list
    #: Floquet evaluations of every search together [-].
    evaluations: int = 0
    #: Wall time of the searches [s].
    seconds: float = 0.0

    @property
    def bands(self) -> list:
        """(cell, next cell, StableBand) for every band found, pair by pair in C order."""
        return [(pair.cell, pair.next_cell, band) for pair in self.pairs for band in pair.result.bands]

    @property
    def guaranteed(self) -> bool:
        """True when every search was guaranteed (rho monotone in the parameter: no band missed)."""
        return all(pair.result.guaranteed for pair in self.pairs)

    @property
    def resolved(self) -> bool:
        """True when every pair's search found at least the bands its cells imply."""
        return all(pair.resolved for pair in self.pairs)

    def __repr__(self) -> str:
        return (f"BandRefinement({self.axis}: {len(self.bands)} stable bands between {len(self.pairs)} cell pairs, "
                f"{self.evaluations} evaluations, {self.seconds:.3f} s, "
                f"{'guaranteed' if self.guaranteed else 'not guaranteed'})")

    def _repr_html_(self) -> str:
        rows = [("axis", f"{self.axis} [{_axis_unit(self.axis)}]"), ("cell pairs", number(len(self.pairs))),
                ("stable bands found", number(len(self.bands))), ("resolved", number(self.resolved)),
                ("guaranteed", number(self.guaranteed)), ("evaluations", number(self.evaluations)),
                ("time", number(self.seconds, "s"))]
        return html_table("BandRefinement", rows)

    def to_dataframe(self):
        """The stable bands found as a pandas DataFrame, one row per band (index `band`).

        Needs pandas (pip install 'dipte[xarray]').

        Returns
        -------
        pandas.DataFrame
            The pair's cells (`cell`, `next_cell`, index tuples), the band's ends `lower` and
            `upper` and the pair's value of each other axis (all named with their units, e.g.
            `lower_kg_m2` for an inertia axis), and the band's rotation_floor.
        """
        pd = pandas()
        unit = _axis_unit(self.axis)
        rows = []
        for pair in self.pairs:
            for b in pair.result.bands:
                row = {"cell": pair.cell, "next_cell": pair.next_cell, unit_name("lower", unit): b.lower,
                       unit_name("upper", unit): b.upper, "rotation_floor": int(b.rotation_floor)}
                row.update({unit_name(n, _axis_unit(n)): v for n, v in pair.fixed.items()})
                rows.append(row)
        frame = pd.DataFrame(rows, index=pd.RangeIndex(len(rows), name="band"))
        frame.attrs.update(attrs({"axis": self.axis, "unit": unit, "evaluations": self.evaluations,
                                  "seconds": self.seconds, "guaranteed": self.guaranteed, "resolved": self.resolved}))
        return frame


#: ModelSpec switches a DiPTE chart records in its inputs, checked by refine_bands.
_CHECKED_SWITCHES = ("gravity_gradient", "co_rotating", "source")


def _check_model(chart, model) -> None:
    """InputError when `model` is not the model of the DiPTE chart: a registry parameter (not
    an axis) or a switch of its inputs with another value."""
    if not isinstance(model, ModelSpec):
        raise InputError(f"refine_bands: a DiPTE chart needs the ModelSpec it was made with as model=, "
                         f"got {type(model).__name__}")
    differ = []
    for p in parameters():
        if p.name in chart.inputs and p.name not in chart.axes and chart.inputs[p.name] is not None:
            if float(chart.inputs[p.name]) != model.get(p.name):
                differ.append(f"{p.name} = {model.get(p.name):g} (the chart's {float(chart.inputs[p.name]):g})")
    for k in _CHECKED_SWITCHES:
        if k in chart.inputs and chart.inputs[k] != getattr(model, k):
            differ.append(f"{k} = {getattr(model, k)} (the chart's {chart.inputs[k]})")
    if differ:
        raise InputError("refine_bands: the model is not the chart's: " + "; ".join(differ))


def _fast_options(inputs: dict) -> FastOptions:
    """The chart's fast-path options (its inputs fast_theta, fast_min_steps, fast_error_estimate)."""
    defaults = FastOptions()
    return FastOptions(theta=float(inputs.get("fast_theta", defaults.theta)),
                       min_steps=int(inputs.get("fast_min_steps", defaults.min_steps)),
                       error_estimate=inputs.get("fast_error_estimate", True) in (True, "true"))


def refine_bands(chart: Chart, axis, model=None, which: str = "hidden", xtol: float = 1e-12,
                 max_rotation_step: float = 0.05, min_samples: int = 64) -> BandRefinement:
    """Resolves the stable bands between adjacent cells of `chart` along `axis`.

    The function behind Chart.refine_bands, whose docstring says what is done and at what cost.

    Parameters
    ----------
    chart : Chart
        The chart refined.
    axis : str or int
        The axis (its name or index).
    model : ModelSpec, optional
        The ModelSpec the chart was made with (a DiPTE chart); None for a Mathieu chart.
    which : str
        "hidden" (the pairs of Chart.hidden_bands) or "boundaries" (Chart.band_boundaries).
    xtol : float
        Relative tolerance on a band's edges [-], as _core.stable_bands takes it.
    max_rotation_step : float
        Largest step in rho between samples [half-turns], as stable_bands takes it.
    min_samples : int
        Fewest samples per pair [-], as stable_bands takes it.

    Returns
    -------
    BandRefinement
        The pairs and the bands found between their cells, with the evaluations and seconds.

    Raises
    ------
    InputError
        Where `which` is neither "hidden" nor "boundaries", or the model does not match the chart.

    Examples
    --------
    >>> import dipte
    >>> from dipte.chart import refine_bands
    >>> chart = dipte.stability_chart([dipte.axis("cma", -6.0, -1.0, 11)])
    >>> refined = refine_bands(chart, "cma", model=dipte.ModelSpec())
    """
    k = chart.axis_index(axis)
    name = list(chart.axes)[k]
    if which == "hidden":
        pairs = chart.hidden_bands(k)
    elif which == "boundaries":
        pairs = chart.band_boundaries(k)
    else:
        raise InputError(f"refine_bands: which must be 'hidden' or 'boundaries', got {which!r}")
    kind = chart.inputs.get("kind", "dipte")
    if kind == "mathieu":
        if model is not None:
            raise InputError("refine_bands: a Mathieu chart takes no model (its parameters are a and q)")
    else:
        _check_model(chart, model)
    counts = chart.hidden_band_counts(k)
    fast = _fast_options(chart.inputs)
    start = time.perf_counter()
    out = BandRefinement(axis=name, pairs=[])
    for cell in (tuple(int(i) for i in row) for row in pairs):
        nxt = cell[:k] + (cell[k] + 1,) + cell[k + 1:]
        fixed = {n: float(chart.axes[n][cell[j]]) for j, n in enumerate(chart.axes) if j != k}
        x0, x1 = float(chart.axes[name][cell[k]]), float(chart.axes[name][nxt[k]])
        lo, hi = min(x0, x1), max(x0, x1)
        if kind == "mathieu":
            values = {"a": float(chart.inputs.get("a", 0.0)), "q": float(chart.inputs.get("q", 0.0)), **fixed}
            family = MathieuSystem(values["a"], values["q"])
        else:
            family = model.with_values(**fixed) if fixed else model
        result = stable_bands(family, name, lo, hi, xtol=xtol, max_rotation_step=max_rotation_step,
                              min_samples=min_samples, fast=fast)
        out.evaluations += int(result.evaluations)
        out.pairs.append(RefinedPair(cell=cell, next_cell=nxt, lower=lo, upper=hi, fixed=fixed,
                                     expected=int(counts[cell]), result=result))
    out.seconds = time.perf_counter() - start
    return out


def input_text(value) -> str:
    """A chart input as the engine writes it in CSV comment lines.

    true/false, integers in full, a number in the shortest of 6 to 17 significant digits that
    reads back to it.

    Parameters
    ----------
    value : bool or int or float or str
        The input.

    Returns
    -------
    str
        Its text.
    """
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


def _number_or_text(text: str):
    try:
        return float(text)
    except ValueError:
        return text


#: The values a chart's integer fields may hold (docs/charts.md): the Hill class codes, and
#: Lyapunov's criterion as 0 or 1.
FIELD_VALUES = {"hill_class": tuple(range(len(CLASS_NAMES))), "lyapunov": (0, 1),
                "roll_yaw_class": tuple(range(-1, len(ROLL_YAW_CLASS_NAMES)))}


def read_fields(z, shape) -> dict:
    """Every field of FIELDS from an NpzReader `z`, each of `shape`.

    The float fields float64 (a narrower float would have lost digits), the integer ones of an
    integer kind holding only FIELD_VALUES (then as FIELD_DTYPES); a file without
    rotation_number (an older dipte's) is refused with OLD_FILE_HINT.

    Parameters
    ----------
    z : NpzReader
        The file.
    shape : tuple of int
        Every field's shape.

    Returns
    -------
    dict
        Field name -> array.
    """
    fields = {}
    for k in FIELDS:
        floating = FIELD_DTYPES[k] == "f8"
        a = z.array(k, FIELD_KINDS[k], shape=shape, missing=OLD_FILE_HINT if k == "rotation_number" else None,
                    itemsize=8 if floating else None)
        if not floating:
            z.values(k, a, FIELD_VALUES[k])
            a = a.astype(FIELD_DTYPES[k])
        fields[k] = a
    present = [k for k in ROLL_YAW_FIELDS if z.has(k)]
    if present and len(present) != len(ROLL_YAW_FIELDS):
        raise z.error(f"has the roll-yaw array(s) {present} without the others of {list(ROLL_YAW_FIELDS)}")
    for k in present:
        floating = FIELD_DTYPES[k] == "f8"
        a = z.array(k, FIELD_KINDS[k], shape=shape, itemsize=8 if floating else None)
        if not floating:
            z.values(k, a, FIELD_VALUES[k])
            a = a.astype(FIELD_DTYPES[k])
        fields[k] = a
    return fields


def known_names(z, key: str, names) -> list:
    """The parameter names of array `key` of an NpzReader `z`.

    A chart's axes, a probability run's inputs: each a name the engine knows and none twice.

    Parameters
    ----------
    z : NpzReader
        The file.
    key : str
        The array's name.
    names : array_like
        The array's values, the names read.

    Returns
    -------
    list of str
        The names.

    Raises
    ------
    InputError
        Naming the first that is not known, with the nearest known one, or one given twice.
    """
    known = set(uncertain_parameter_names("dipte")) | set(uncertain_parameter_names("mathieu"))
    names = [str(n) for n in names]
    for n in names:
        if n not in known:
            hint = f"; did you mean '{nearest_name(n, sorted(known))}'?"
            raise z.error(f"has array '{key}' naming '{n}', which is no parameter{hint}")
        if names.count(n) > 1:
            raise z.error(f"has array '{key}' naming '{n}' twice")
    return names


def _grid_axes(error, names, columns) -> dict:
    """The axes of a C-order grid from its axis columns (last axis fastest): each axis the
    shortest run that repeats over the rows, the first axis whatever is left."""
    rows = len(columns[0]) if columns else 1
    axes, stride = {}, 1
    if not columns and error is not None:
        raise error("has no axis column")
    for k in range(len(names) - 1, -1, -1):
        col = columns[k]
        sizes = [rows // stride] if k == 0 else range(1, rows // stride + 1)
        for n in sizes:
            if rows % (n * stride) == 0:
                block = col.reshape(-1, n, stride)
                if np.array_equal(block, np.broadcast_to(block[:1, :, :1], block.shape)):
                    break
        else:
            raise error(f"has axis column '{names[k]}' that is no grid axis (cells not in C order?)")
        axes[names[k]] = block[0, :, 0].copy()
        stride *= n
    if stride != rows:
        raise error(f"has {rows} cells, not the {stride} of its axes")
    return dict(reversed(list(axes.items())))


def _axis_unit(name: str) -> str:
    """The registry unit of a chart axis; '-' for the axes of other systems (Mathieu's a, q)."""
    try:
        return parameter(name).unit
    except InputError:
        return "-"


def _axis_label(name: str) -> str:
    """The registry label of a chart axis; the name for the axes of other systems."""
    try:
        return parameter(name).label
    except InputError:
        return name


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


def axis(name: str, start: float, stop: float, n: int, scale: str = "linear") -> SweepAxis:
    """An axis of n values from start to stop, 'linear' or 'log' spaced.

    Parameters
    ----------
    name : str
        The registry parameter swept (dipte.model.parameters(); 'a' or 'q' for a Mathieu chart).
    start, stop : float
        The first and last value [the parameter's unit].
    n : int
        Number of values [-].
    scale : str
        'linear' or 'log' spacing.

    Returns
    -------
    SweepAxis
        The axis, for stability_chart, mathieu_chart or a DipteChartSpec.

    Raises
    ------
    InputError
        Where scale is neither 'linear' nor 'log'.

    Examples
    --------
    >>> import dipte
    >>> ax = dipte.axis("cma", -6.0, -1.0, 51)
    >>> ax = dipte.axis("density_scale", 0.1, 10.0, 21, scale="log")
    """
    if scale == "linear":
        return linear_axis(name, start, stop, n)
    if scale == "log":
        return log_axis(name, start, stop, n)
    raise InputError(f"axis '{name}': scale must be 'linear' or 'log', got {scale!r}")


def run_sweep(sweep, spec, label: str = "chart", quiet: bool = True) -> Chart:
    """Runs `sweep` on a spec with progress on stderr unless quiet.

    Ctrl-C stops it (KeyboardInterrupt).

    Parameters
    ----------
    sweep : callable
        _core.sweep_dipte or _core.sweep_mathieu.
    spec : DipteChartSpec or MathieuChartSpec
        What it sweeps.
    label : str
        The progress line's name.
    quiet : bool
        No progress on stderr.

    Returns
    -------
    Chart
        The chart.
    """
    progress = _Progress(label, quiet)
    try:
        return Chart.from_result(sweep(spec, progress))
    finally:
        progress.close()


#: Keyword arguments of stability_chart that define the model (those of ModelSpec).
MODEL_KEYS = ("apogee_km", "perigee_km", "profile", "source", "vehicle", "coefficients", "forcing",
              "rate_coupling", "gravity_gradient", "density_scale", "fit_samples", "fit_sampling",
              "inclination_deg", "argument_of_perigee_deg", "co_rotating")


def stability_chart(axes=None, quiet: bool = True, model=None, **options) -> Chart:
    """A DiPTE chart: the Floquet analysis of the pitch equation on a grid of parameters.

    Parameters
    ----------
    axes : list of SweepAxis, optional
        Axes over any registry parameter (dipte.model.parameters(); default C_ma in [-10, 0] x w in
        [-50, 0], 101 x 101).
    quiet : bool
        No progress on stderr.
    model : ModelSpec, optional
        The model; or give the keyword arguments of ModelSpec instead (below).
    **options
        The model's keywords (those of ModelSpec: apogee_km, perigee_km, profile, source, vehicle,
        coefficients, gravity_gradient, density_scale, fit_samples, fit_sampling, inclination_deg,
        argument_of_perigee_deg, co_rotating) and the sweep's: path, fast, cvode,
        boundary_tolerance, max_memory_bytes, threads; roll_yaw=True for the roll-yaw verdict
        beside pitch's at every cell (Chart.roll_yaw_class and the other ROLL_YAW_FIELDS; on the
        same path and threads; registry axes only) and roll_yaw_reference ('periodic_motion', the
        default, or 'alpha_zero').

    Returns
    -------
    Chart
        One array per field (FIELDS) over the axes, with the inputs and timing.

    Raises
    ------
    InputError
        Where the model is given both as model= and as keywords, or an option is not valid.

    Examples
    --------
    >>> import dipte
    >>> chart = dipte.stability_chart([dipte.axis("cma", -6.0, -1.0, 11), dipte.axis("damping_sum", -20.0, 0.0, 5)])
    >>> chart.shape
    (11, 5)
    >>> share = chart.fraction("stable")
    """
    model_options = {k: options.pop(k) for k in list(options) if k in MODEL_KEYS}
    if model is not None and model_options:
        raise InputError(f"stability_chart: give the model as model= or as keywords, not both "
                         f"(got model= and {sorted(model_options)})")
    model = model if model is not None else ModelSpec(**model_options)
    if axes is not None:
        options["axes"] = list(axes)
    return run_sweep(sweep_dipte, DipteChartSpec(model=model, **options), "stability chart", quiet)


def mathieu_chart(axes=None, quiet: bool = True, **spec) -> Chart:
    """A Mathieu chart over axes 'a' and 'q' (default a in [0, 20] x q in [0, 10]).

    Parameters
    ----------
    axes : list of SweepAxis, optional
        The axes over 'a' and 'q'.
    quiet : bool
        No progress on stderr.
    **spec
        The other fields of MathieuChartSpec.

    Returns
    -------
    Chart
        One array per field (FIELDS) over the axes.

    Examples
    --------
    >>> import dipte
    >>> chart = dipte.chart.mathieu_chart([dipte.axis("a", 0.0, 5.0, 21), dipte.axis("q", 0.0, 2.0, 11)])
    >>> chart.shape
    (21, 11)
    """
    if axes is not None:
        spec["axes"] = list(axes)
    return run_sweep(sweep_mathieu, MathieuChartSpec(**spec), "Mathieu chart", quiet)


def evaluate_points(names, values, model=None, family: str = "dipte", options=None, progress=None,
                    quiet: bool = True, **sweep) -> dict:
    """The Floquet analysis at a list of points (not a grid).

    The same numbers as a chart's cells (docs/uq.md, "Point evaluation").

    Parameters
    ----------
    names : list of str
        One parameter per column of `values` (family "dipte": registry parameters and f107,
        solar activity [sfu]; "mathieu": a and q); the others at the model's values (default:
        the DiPTE case).
    values : array_like
        The points, shape (n, len(names)) [the parameters' units].
    model : ModelSpec, optional
        The model (family "dipte" only; default the DiPTE case).
    family : str
        "dipte" or "mathieu".
    options : SweepOptions, optional
        The sweep's options; or give its fields as keywords (below).
    progress : callable, optional
        progress(done, total), called instead of the progress shown on stderr.
    quiet : bool
        No progress on stderr.
    **sweep
        The fields of SweepOptions (path, fast, cvode, boundary_tolerance, max_memory_bytes,
        threads, progress_interval).

    Returns
    -------
    dict
        Arrays of length n (FIELDS: phi, rotation_number, damped_spectral_radius,
        error_estimate, hill_class, lyapunov) with names, values, inputs, tabulations,
        steps_per_period, seconds and threads.

    Raises
    ------
    InputError
        Where options= and keywords are both given, the family is unknown, or the Mathieu family
        is given a model.

    Examples
    --------
    >>> import dipte
    >>> points = dipte.chart.evaluate_points(["cma", "damping_sum"], [[-3.0, -10.0], [-5.0, -20.0]])
    >>> points["hill_class"].shape
    (2,)
    """
    if options is not None and sweep:
        raise InputError(f"evaluate_points: give options= or its fields as keywords, not both (got {sorted(sweep)})")
    if options is None:
        if family == "mathieu":
            sweep.setdefault("fast", mathieu_fast_options)
        options = SweepOptions(**sweep)
    shown = _Progress("points", quiet, unit="points")
    callback = progress if progress is not None else shown
    try:
        if family == "dipte":
            return evaluate_points_dipte(model if model is not None else ModelSpec(), list(names),
                                         values, options, callback)
        if family == "mathieu":
            if model is not None:
                raise InputError("evaluate_points: the Mathieu family takes no model (its parameters are a and q)")
            return evaluate_points_mathieu(list(names), values, options, callback)
        raise InputError(f"evaluate_points: family must be 'dipte' or 'mathieu', got {family!r}")
    finally:
        shown.close()
