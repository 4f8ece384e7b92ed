"""Over the mission (docs/mission.md): the orbit's decay by drag from deployment to re-entry
and the Floquet verdict at every orbit.

``dipte.mission(config)`` runs the engine (``_core.run_mission``: the averaged decay with
error control, then every orbit's fast Floquet evaluation in parallel, GIL released, Ctrl-C
stops it) and returns a :class:`Mission` with its arrays against days.
"""
from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import numpy as np

from ._core import (
    Config, MissionOptions, MissionResult, load_config, mission_options, model_from_config, run_mission,
)
from ._export import Variable, dataframe, dataset, html_table, number
from ._files import atomic_write_bytes, finite_or_none, write_npz
from .chart import CLASS_NAMES, _Progress  # the Hill class names by code, as charts hold them

__all__ = ["mission", "Mission", "MissionOptions", "MissionResult", "options_from_config", "COLUMNS", "SUMMARY"]

#: The per-orbit arrays, in the order of the CSV's columns, with their units.
COLUMNS = {
    "orbit": "-", "day": "d", "perigee_km": "km", "apogee_km": "km", "semi_major_axis": "m", "eccentricity": "-",
    "inclination_deg": "deg", "argument_of_perigee_deg": "deg", "raan_deg": "deg", "period": "s", "f107": "sfu",
    "phi": "-", "rotation_number": "half-turns per orbit", "damped_spectral_radius": "per orbit",
    "hill_class": "0 stable, 1 unstable, 2 period doubling, 3 boundary", "log10_amplification": "-",
}

#: The mission's scalars (summary, JSON, the .npz's `summary`).
SUMMARY = ("lifetime_days", "orbits_flown", "end_reason", "reentered", "end_perigee_km", "end_apogee_km",
           "stable_fraction", "first_stably_stable_orbit", "first_stably_stable_day", "class_changes",
           "class_change_days", "drag_coefficient", "mass_kg", "ballistic_coefficient", "steps",
           "rejected_steps", "rate_evaluations", "seconds", "decay_seconds", "threads")


class Mission:
    """A mission's timeline: per orbit and the summary.

    Per orbit k (arrays of length ``orbits``, at the orbit's start) ``day`` [d], ``perigee_km``,
    ``apogee_km``, ``semi_major_axis`` [m], ``eccentricity``, ``inclination_deg``,
    ``argument_of_perigee_deg``, ``raan_deg``, ``period`` [s], ``f107`` [sfu] (NaN where the
    model's own profile was used), ``phi``, ``rotation_number``, ``damped_spectral_radius``,
    ``hill_class``, ``damped_monodromy`` (orbits x 2 x 2) and ``log10_amplification`` (the
    spectral norm of the product of the damped monodromies so far); and the summary:
    ``lifetime_days``, ``end_reason`` (reentry, averaging, max_years or f107_table),
    ``reentered``, ``stable_fraction`` (of the time), ``class_changes`` (orbits),
    ``first_stably_stable_orbit`` (None when the last orbit is not stable) and its day. With
    pitch epochs (``dipte.mission(..., pitch_epochs_days=[...])``), per epoch
    ``pitch_epoch_days`` [d], ``pitch_epoch_orbit`` (the orbit whose frozen elements the run
    took), ``pitch_max_abs_alpha_deg`` (max |alpha| of the nonlinear pitch run [deg]) and
    ``pitch_motion`` (librates, tumbles or other_attitude); empty without.

    Parameters
    ----------
    result : MissionResult
        The engine's result (dipte._core.mission).
    inputs : dict, optional
        What made it (for the files and exports).
    """

    def __init__(self, result: "MissionResult", inputs: dict | None = None):
        self._r = result
        self.inputs = dict(inputs or {})
        self.day = result.day
        self.perigee_km, self.apogee_km = result.perigee_km, result.apogee_km
        self.semi_major_axis, self.eccentricity = result.semi_major_axis, result.eccentricity
        self.inclination_deg = np.degrees(result.inclination)
        self.argument_of_perigee_deg = np.degrees(result.argument_of_perigee)
        self.raan_deg = np.degrees(result.raan)
        self.period = result.period
        f107 = result.f107
        self.f107 = f107 if f107.size else np.full(self.day.size, np.nan)
        self.phi, self.rotation_number = result.phi, result.rotation_number
        self.damped_spectral_radius = result.damped_spectral_radius
        self.hill_class = result.hill_class
        self.damped_monodromy = result.damped_monodromy
        self.log10_amplification = result.log10_amplification
        self.amplification_matrix = np.asarray(result.amplification_matrix)
        self.amplification_log10_scale = result.amplification_log10_scale
        for name in ("lifetime_days", "orbits_flown", "end_reason", "reentered", "end_perigee_km", "end_apogee_km",
                     "stable_fraction", "drag_coefficient", "mass_kg", "ballistic_coefficient", "steps",
                     "rejected_steps", "rate_evaluations", "seconds", "decay_seconds", "threads"):
            setattr(self, name, getattr(result, name))
        self.pitch_epoch_days = result.pitch_epoch_days
        self.pitch_epoch_orbit = np.asarray(result.pitch_epoch_orbit, dtype=np.int64)
        self.pitch_max_abs_alpha_deg = result.pitch_max_abs_alpha_deg
        self.pitch_motion = list(result.pitch_motion)
        self.class_changes = np.asarray(result.class_changes, dtype=np.int64)
        first = result.first_stably_stable_orbit
        self.first_stably_stable_orbit = None if first < 0 else int(first)

    @property
    def orbits(self) -> int:
        """Orbits evaluated [-] (each that starts before the end)."""
        return int(self.day.size)

    @property
    def orbit(self) -> np.ndarray:
        """The orbit index k [-] of each row."""
        return np.arange(self.orbits)

    @property
    def first_stably_stable_day(self) -> float | None:
        """The day [d] from which every orbit is stable (None: the last orbit is not)."""
        k = self.first_stably_stable_orbit
        return None if k is None else float(self.day[k])

    @property
    def class_change_days(self) -> np.ndarray:
        """The days [d] of the orbits whose class differs from the previous orbit's."""
        return self.day[self.class_changes]

    @property
    def amplification(self) -> np.ndarray:
        """The linear amplification from deployment after each orbit [-].

        10^log10_amplification; inf where it exceeds double range: use log10_amplification.
        """
        with np.errstate(over="ignore"):
            return np.power(10.0, self.log10_amplification)

    def class_name(self, k: int) -> str:
        """The Hill class of orbit k by name (stable, unstable, period_doubling, boundary).

        Parameters
        ----------
        k : int
            The orbit's index [-].

        Returns
        -------
        str
            The class's name.
        """
        return CLASS_NAMES[int(self.hill_class[k])]

    @property
    def summary(self) -> dict:
        """The mission's figures as plain Python values (JSON-ready)."""
        out = {}
        for name in SUMMARY:
            v = getattr(self, name)
            out[name] = v.tolist() if isinstance(v, np.ndarray) else v
        out["orbits"] = self.orbits
        out["class_fractions"] = {n: float(np.mean(self.hill_class == i)) if self.orbits else 0.0
                                  for i, n in enumerate(CLASS_NAMES)}
        out["max_log10_amplification"] = float(np.max(self.log10_amplification)) if self.orbits else 0.0
        out["final_log10_amplification"] = float(self.log10_amplification[-1]) if self.orbits else 0.0
        out["pitch_epochs"] = [{"day": float(d), "orbit": int(k), "max_abs_alpha_deg": float(a), "motion": m}
                               for d, k, a, m in zip(self.pitch_epoch_days, self.pitch_epoch_orbit,
                                                     self.pitch_max_abs_alpha_deg, self.pitch_motion)]
        return out

    def __repr__(self) -> str:
        first = self.first_stably_stable_day
        stays = "never stays stable" if first is None else f"stable from day {first:.1f}"
        ended = {"reentry": "re-entered", "averaging": "re-entered (averaging limit)",
                 "max_years": "not re-entered by the maximum mission length",
                 "f107_table": "stopped at the F10.7 table's last day"}.get(self.end_reason, self.end_reason)
        return (f"Mission({self.orbits} orbits, {self.lifetime_days:.1f} days, {ended}; stable "
                f"{100 * self.stable_fraction:.1f} % of the time, {len(self.class_changes)} class changes, {stays})")

    def _repr_html_(self) -> str:
        s = self.summary
        first = self.first_stably_stable_day
        rows = [("orbits", number(self.orbits)), ("lifetime", number(self.lifetime_days, "d")),
                ("end", self.end_reason), ("stable share of the time", f"{100 * self.stable_fraction:.1f} %"),
                ("class changes", number(len(self.class_changes))),
                ("stable from", "never stays stable" if first is None else number(first, "d")),
                ("final log10 amplification", number(s["final_log10_amplification"])),
                ("time", number(self.seconds, "s"))]
        return html_table("Mission", rows)

    def _variables(self) -> tuple:
        """The coordinates (orbit, and day beside it) and the per-orbit arrays as the exports
        name them (the CSV's columns, each named with its unit)."""
        cols = self.columns()
        orbit = ("orbit",)
        coords = [Variable("orbit", orbit, cols["orbit"], "-", "orbit index k"),
                  Variable("day", orbit, cols["day"], "d", "days since deployment at the orbit's start")]
        variables = []
        for name, unit in COLUMNS.items():
            if name in ("orbit", "day"):
                continue
            if name == "hill_class":
                variables.append(Variable(name, orbit, cols[name], "-", "the Hill class code",
                                          {"flag_values": np.arange(len(CLASS_NAMES), dtype=np.int8),
                                           "flag_meanings": " ".join(CLASS_NAMES)}))
            else:
                variables.append(Variable(name, orbit, cols[name], unit))
        return coords, variables

    def _scalars(self) -> dict:
        """The inputs and the summary's scalars: the exports' attrs."""
        return {**self.inputs, **{k: v for k, v in self.summary.items() if not isinstance(v, (list, tuple, dict))}}

    def to_xarray(self):
        """The timeline as an xarray Dataset.

        Needs xarray (pip install 'dipte[xarray]').

        Returns
        -------
        xarray.Dataset
            Dimension `orbit` with `day` [d] beside it, one variable per CSV column (COLUMNS, named
            with its unit: `perigee_km`, `semi_major_axis_m`, `period_s`, `f107_sfu`, ...;
            hill_class with CF flag attributes) and `damped_monodromy` over (orbit, row, column);
            attrs: the inputs and the summary's scalars.
        """
        coords, variables = self._variables()
        ds = dataset(coords, variables, self._scalars())
        ds["damped_monodromy"] = (("orbit", "row", "column"), np.asarray(self.damped_monodromy),
                                  {"units": "-", "long_name": "the damped monodromy of the orbit"})
        return ds

    def to_dataframe(self):
        """The timeline as a pandas DataFrame, one row per orbit (index `orbit`).

        Needs pandas (pip install 'dipte[xarray]').

        Returns
        -------
        pandas.DataFrame
            The CSV's columns named as to_xarray names them; attrs: the inputs, the summary's
            scalars and "units".
        """
        (orbit, day), variables = self._variables()
        return dataframe([orbit], variables, self._scalars(), columns=[day])

    def columns(self) -> dict:
        """The per-orbit arrays by CSV column name.

        Returns
        -------
        dict
            Column name -> array.
        """
        return {name: (self.orbit if name == "orbit" else getattr(self, name)) for name in COLUMNS}

    def save_csv(self, path) -> Path:
        """One row per orbit (columns: COLUMNS), then '#' lines with the summary and the inputs.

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
        cols = self.columns()
        writer.writerow(list(cols))
        text.write(f"# units: {json.dumps(COLUMNS)}\n")
        text.write(f"# summary: {json.dumps(finite_or_none(self.summary))}\n")
        for k, v in self.inputs.items():
            text.write(f"# {k} = {v}\n")
        for row in zip(*cols.values()):
            writer.writerow([int(x) if isinstance(x, (int, np.integer)) else repr(float(x)) for x in row])
        return atomic_write_bytes(path, text.getvalue().encode())

    def save_npz(self, path) -> Path:
        """Every per-orbit array, the damped monodromies, the product and the summary.

        Also the pitch epochs' arrays (``pitch_epoch_days``, ``pitch_epoch_orbit``,
        ``pitch_max_abs_alpha_deg``; empty without epochs).

        The summary as JSON text in `summary`.

        Parameters
        ----------
        path : str or os.PathLike
            The file written (atomically).

        Returns
        -------
        pathlib.Path
            The path written.
        """
        arrays = dict(self.columns())
        arrays["damped_monodromy"] = self.damped_monodromy
        arrays["amplification_matrix"] = self.amplification_matrix
        arrays["amplification_log10_scale"] = np.float64(self.amplification_log10_scale)
        arrays["pitch_epoch_days"] = np.asarray(self.pitch_epoch_days, dtype=float)
        arrays["pitch_epoch_orbit"] = self.pitch_epoch_orbit
        arrays["pitch_max_abs_alpha_deg"] = np.asarray(self.pitch_max_abs_alpha_deg, dtype=float)
        arrays["summary"] = np.array(json.dumps(finite_or_none(self.summary)))
        arrays["inputs"] = np.array(json.dumps({k: str(v) for k, v in self.inputs.items()}))
        return write_npz(path, arrays)

    def plot(self, path=None, *, ax=None, **kwargs):
        """The timeline figure (dipte.plots.plot_mission).

        Parameters
        ----------
        path : str or os.PathLike, optional
            Where the figure is written (only when given one).
        ax : sequence of matplotlib.axes.Axes, optional
            Three Axes drawn into.
        **kwargs
            To the orbits' scatter points.

        Returns
        -------
        numpy.ndarray of matplotlib.axes.Axes
            Its three Axes.
        """
        from .plots import plot_mission
        return plot_mission(self, path, ax=ax, **kwargs)


def options_from_config(config, model=None) -> "MissionOptions":
    """The MissionOptions of a configuration's [mission] and [orbit] keys.

    Parameters
    ----------
    config : Config
        The configuration.
    model : ModelSpec, optional
        The model (default the configuration's).

    Returns
    -------
    MissionOptions
        The options, for dipte._core.mission.
    """
    model = model if model is not None else model_from_config(config)
    return mission_options(config, model)


def mission(config=None, quiet: bool = True, progress=None, model=None, options=None,
            pitch_epochs_days=None, pitch_orbits: float | None = None) -> Mission:
    """The mission of a configuration: its decay from deployment, orbit by orbit.

    Until perigee falls below mission.reentry_altitude_km (or mission.max_years pass), with
    phi, rho, the class, max |lambda_D| and the amplification at every orbit.

    Parameters
    ----------
    config : Config or str or os.PathLike, optional
        A Config, a path to a TOML file, or None for the embedded defaults.
    quiet : bool
        No progress on stderr.
    progress : callable, optional
        progress(done, total) in orbits, called instead of the progress shown on stderr.
    model : ModelSpec, optional
        Replaces the model the configuration gives.
    options : MissionOptions, optional
        Replace the mission options the configuration gives.
    pitch_epochs_days : sequence of float, optional
        Epochs [d since deployment] at which the nonlinear pitch is simulated on the frozen orbit
        flown then (docs/mission.md, "The nonlinear pitch at chosen epochs"); each within the
        mission (an InputError naming the day and the mission's length otherwise). Replaces the
        options' epochs.
    pitch_orbits : float, optional
        Orbits of each nonlinear pitch run [-] (default the options', 5).

    Returns
    -------
    Mission
        Arrays against days since deployment.

    Examples
    --------
    >>> import dipte
    >>> m = dipte.mission()
    """
    if config is None:
        config = Config()
    elif isinstance(config, (str, Path)):
        config = load_config(str(config))
    model = model if model is not None else model_from_config(config)
    options = options if options is not None else mission_options(config, model)
    if pitch_epochs_days is not None or pitch_orbits is not None:
        days = options.pitch_epochs_days if pitch_epochs_days is None else [float(d) for d in pitch_epochs_days]
        options = options.with_pitch_epochs(days, pitch_orbits)
    bar = None
    if progress is None:
        bar = progress = _Progress("dipte mission", quiet, unit="orbits")
    try:
        result = run_mission(model, options, progress)
    finally:
        if bar is not None:
            bar.close()
    inputs = {}
    inputs.update({"drag_coefficient": options.drag_coefficient, "mass_kg": options.mass_kg,
                   "inclination_deg": model.inclination_deg, "argument_of_perigee_deg": model.argument_of_perigee_deg,
                   "reentry_altitude_km": options.reentry_altitude_km, "max_years": options.max_years,
                   "f107": options.f107, "apogee_km": model.apogee_km, "perigee_km": model.perigee_km,
                   "profile": model.profile.source})
    return Mission(result, inputs)
