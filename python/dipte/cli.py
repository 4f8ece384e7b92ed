"""The `dipte` command line. Exit codes: 0 done, 1 error, 2 usage.

One convention for every subcommand (docs/cli.md, "The convention every subcommand follows"):
an optional CONFIG (a TOML configuration; without it the embedded defaults), `--set
SECTION.KEY=VALUE` overrides applied after it in command-line order, `--quiet` (nothing on
stderr but errors and warnings), `--json` (standard JSON on stdout instead of text, every
number as {"value", "unit"} as in results.json: quantities()), `--threads N` wherever work
runs in parallel, output options named by their format and taking PATH (`--plot-dir DIR`
where several figures are written), no abbreviated options, and a "did you mean" for an
unknown option or choice only when one is close (SUGGESTION_CUTOFF). A subcommand gets the
common options from `add_command`; its own options that stand for a configuration key are
declared with `add_config_option`, so that `--apogee-km 800` is `--set orbit.apogee_km=800.0`.
Renamed spellings (RENAMED) keep working for one release, with a warning on stderr.
"""
from __future__ import annotations

import argparse
import difflib
import functools
import json
import math
import os
import re
import sys
import warnings

import numpy as np

from ._core import (
    chart_spec, check_config, Config, config_choices, config_keys, config_profile, default_config_toml,
    EnsembleOptions, Error, InputError, integrator_options, IntegratorOptions, load_config, make_pitch_model,
    MissionOptions,
    model_from_config, Orbit, parameter, parameters, require_gas_temperature,
    require_molar_mass, stability_margin, sweep_dipte, sweep_options, UntrustedEstimateWarning,
    aero as engine_aero, choices as choice_tables,
)
from ._files import check_output, finite_or_none, os_reason
from ._signals import _stop as _import_stop, end_of_import
from .aero import DEFAULT_FLOW, DEFAULT_SURFACE, aero_database, load_vehicle, make_panel_aero, mesh_vehicle
from .attitude import attitude_run
from .chart import CLASS_NAMES, _Progress, run_sweep
from .distributed import RunStats, add_scheduler_option, add_store_options, chart as distributed_chart, connect, describe
from .fit import density_fit_table, format_fit_table
from .floquet import (analyze_point, format_roll_yaw, format_roll_yaw_margin, margin_span, roll_yaw_margins,
                      roll_yaw_point)
from .nonlinear import continue_periodic_motion, nonlinear_verdict, stability_margin_about_motion
from .pitch import SMALL_ANGLE_DEG, run_pitch
from .report import analyze, q
from .summary import orbit_summary
from .timeline import mission
from .uq import format_summary, from_config


def _json(node, as_quantities: bool = True) -> str:
    """Standard JSON (RFC 8259 has no NaN): what --json prints, every number a quantity (quantities()).

    as_quantities=False: the node as it is (`dipte config --json`: the configuration, not a result)."""
    node = quantities(node) if as_quantities else node
    return json.dumps(finite_or_none(node), indent=2, allow_nan=False, default=float)


#: The units that end a result's field names (longest first), as `--json` moves them into
#: {"value": ..., "unit": ...}: 'perigee_speed_m_s': 7.9e3 is 'perigee_speed': {"value": 7.9e3, "unit": "m/s"}.
SUFFIX_UNITS = (
    ("_half_turns_per_orbit", "half-turns per orbit"), ("_kg_m3", "kg/m^3"), ("_kg_m2", "kg m^2"),
    ("_kg_mol", "kg/mol"), ("_deg_s", "deg/s"), ("_m_s", "m/s"), ("_per_orbit", "per orbit"), ("_per_s", "1/s"),
    ("_km", "km"), ("_m2", "m^2"), ("_deg", "deg"), ("_rad", "rad"), ("_kg", "kg"), ("_k", "K"), ("_m", "m"),
    ("_s", "s"), ("_days", "days"), ("_day", "days"), ("_years", "years"), ("_orbits", "orbits"),
)

#: Field names that are a unit without a suffix: name -> (name in the JSON, unit).
NAMED_UNITS = {"seconds": ("seconds", "s"), "us_per_cell": ("time_per_cell", "us"),
               "decay_seconds": ("decay_seconds", "s"), "orbits": ("orbits", "orbits"),
               "points_per_orbit": ("points_per_orbit", "-"), "ballistic_coefficient": ("ballistic_coefficient", "m^2/kg"),
               "sum_squares": ("sum_squares", "(kg/m^3)^2"), "held_out_rms": ("held_out_rms", "kg/m^3"),
               "alpha_deg_first": ("alpha_first", "deg"), "alpha_deg_last": ("alpha_last", "deg")}


@functools.lru_cache(maxsize=1)
def _parameter_units() -> dict:
    """Registry parameter name -> unit (docs/parameters.md): the unit of a field named after a parameter."""
    return {par.name: par.unit for par in parameters()}


def _is_number(x) -> bool:
    return x is None or (isinstance(x, (int, float, np.integer, np.floating)) and not isinstance(x, (bool, np.bool_)))


def _numeric(x) -> bool:
    """A number, or a (nested) list of numbers with at least one number in it."""
    if isinstance(x, (list, tuple, np.ndarray)):
        items = list(x)
        return bool(items) and all(_numeric(i) or i is None for i in items) and any(_numeric(i) for i in items)
    return _is_number(x) and x is not None


def quantities(node, unit: str | None = None):
    """A result with every number as {"value": ..., "unit": ...}, as results.json holds them.

    A field whose name ends in a unit (SUFFIX_UNITS, NAMED_UNITS) loses the suffix and gets
    that unit (two fields that would get one name keep their full names); a field named after
    a registry parameter ('inertia') gets the parameter's unit; any other number gets unit "-"
    (dimensionless, or a count). A null field with
    a unit suffix is a quantity with value null (a figure that does not exist). Booleans,
    names, paths and nodes that already are quantities are left as they are.

    Parameters
    ----------
    node : dict or list or float or int or str or bool or None
        The result, as the library's as_dict(), summary or numbers() give it.
    unit : str, optional
        The unit of `node` itself when it is a number (from its field's name).

    Returns
    -------
    dict or list or float or int or str or bool or None
        The same structure, every number a quantity.

    Examples
    --------
    >>> quantities({"period_s": 5615.2, "stable": True, "rho": 0.5})
    {'period': {'value': 5615.2, 'unit': 's'}, 'stable': True, 'rho': {'value': 0.5, 'unit': '-'}}
    """
    if isinstance(node, dict):
        if set(node) >= {"value", "unit"}:
            return node
        fields = {}
        for key, value in node.items():
            name, field_unit = str(key), None
            if name in NAMED_UNITS:
                name, field_unit = NAMED_UNITS[name]
            else:
                for suffix, u in SUFFIX_UNITS:
                    if name.endswith(suffix) and len(name) > len(suffix):
                        name, field_unit = name[: -len(suffix)], u
                        break
            if field_unit is None and name in _parameter_units():  # 'inertia': the registry's kg m^2
                field_unit = _parameter_units()[name]
            if field_unit is not None and not (value is None or _numeric(value)):
                name, field_unit = str(key), None  # a name or a table under a unit-like field name
            fields[key] = (name, field_unit)
        names = [name for name, _ in fields.values()]
        out = {}
        for key, value in node.items():
            name, field_unit = fields[key]
            if names.count(name) > 1:  # one figure in two units ('ftle_per_orbit', 'ftle_per_s'): both named in full
                name = str(key)
            out[name] = (q(value, field_unit) if value is None and field_unit is not None
                         else quantities(value, field_unit))
        return out
    if _numeric(node):
        return q(node.tolist() if isinstance(node, np.ndarray) else node, unit or "-")
    if isinstance(node, (list, tuple)):
        return [quantities(item) for item in node]
    return node


# ---- the convention every subcommand follows -------------------------------------------

#: How alike a mistyped name must be to a valid one to be offered (difflib's ratio, 0..1):
#: 0.6 offers 'analyze' for 'analyse' and '--apogee-km' for '--apog', not 'config' for 'nosuch'.
SUGGESTION_CUTOFF = 0.6


def _did_you_mean(word: str, valid) -> str:
    """'; did you mean 'x'?' for the one close match of `word` among `valid`, or '' when none is close.

    Options are compared without their leading dashes (every option shares them); a word that
    begins exactly one valid name (an abbreviation, which the parser refuses) is offered that name.
    """
    valid = sorted(set(valid))
    bare = {v.lstrip("-"): v for v in valid}
    stem = word.lstrip("-")
    prefixed = [v for b, v in bare.items() if stem and b.startswith(stem)]
    close = prefixed if len(prefixed) == 1 else [
        bare[b] for b in difflib.get_close_matches(stem, list(bare), n=1, cutoff=SUGGESTION_CUTOFF)]
    return f"; did you mean '{close[0]}'?" if close else ""


#: Spellings renamed to follow the convention (docs/cli.md, "Renamed options"): still accepted
#: for one release, with a warning on stderr. subcommand -> {old spelling: new spelling}.
RENAMED = {
    "analyze": {"--output": "--output-dir"},
    "uq": {"--summary": "--json-summary"},
    "aero": {"VEHICLE": "--vehicle"},  # the positional vehicle file or mesh, before CONFIG
}


class _DeprecatedSpelling(argparse.Action):
    """An old spelling of an option: warns on stderr, then does what the new spelling does."""

    def __init__(self, option_strings, dest, target, **kwargs):
        self.target = target
        super().__init__(option_strings, argparse.SUPPRESS, nargs=target.nargs, type=target.type,
                         choices=target.choices, metavar=target.metavar, help=argparse.SUPPRESS)

    def __call__(self, parser, namespace, values, option_string=None):
        new = self.target.option_strings[-1]
        print(f"{parser.prog}: warning: {option_string} is deprecated and will be removed in the next "
              f"release: use {new}", file=sys.stderr)
        self.target(parser, namespace, values, new)


def add_renamed_options(p: argparse.ArgumentParser, command: str) -> None:
    """Accept the old spellings of `command`'s renamed options (RENAMED), each with a warning.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser, its new options already added.
    command : str
        The subcommand's name, a key of RENAMED.
    """
    for old, new in RENAMED.get(command, {}).items():
        if old.startswith("--"):
            p.add_argument(old, action=_DeprecatedSpelling, target=p._option_string_actions[new])


class Parser(argparse.ArgumentParser):
    """argparse without abbreviated options, whose usage errors suggest a close option or choice.

    allow_abbrev=False: `--plot` never stands for `--plot-dir`. The suggestion is offered only
    for a close match (SUGGESTION_CUTOFF).

    Parameters
    ----------
    *args, **kwargs
        argparse.ArgumentParser's (allow_abbrev is always False).
    """

    def __init__(self, *args, **kwargs):
        kwargs["allow_abbrev"] = False
        super().__init__(*args, **kwargs)

    def parse_known_args(self, args=None, namespace=None):
        """Parse, reporting unknown options with a suggestion (usage error, exit 2).

        Unknown options are reported by the parser that knows the valid ones (the
        subcommand's), not by the top-level parser after it.

        Parameters
        ----------
        args : list of str, optional
            The arguments (default sys.argv[1:]).
        namespace : argparse.Namespace, optional
            Where to store them.

        Returns
        -------
        tuple
            (namespace, []): no unknown argument is left over.
        """
        namespace, extras = super().parse_known_args(args, namespace)
        if extras:
            options = [o for o, a in self._option_string_actions.items()
                       if o.startswith("--") and a.help is not argparse.SUPPRESS]
            first = next((e for e in extras if e.startswith("-")), None)
            hint = _did_you_mean(first.split("=", 1)[0], options) if first else ""
            self.error(f"unrecognized arguments: {' '.join(extras)}{hint}")
        return namespace, extras

    def error(self, message):
        """Print the usage and `message` with a suggestion for an invalid choice, and exit 2.

        Parameters
        ----------
        message : str
            argparse's message.

        Raises
        ------
        SystemExit
            Always, with code 2.
        """
        # Python quotes the choices in this message up to 3.12.7 and not after: both parse.
        choice = re.search(r"invalid choice: '(.*?)' \(choose from (.*)\)", message)
        if choice:
            valid = [c.strip().strip("'") for c in choice.group(2).split(",")]
            message += _did_you_mean(choice.group(1), valid)
        super().error(message)


def _toml_value(value) -> str:
    """A command-line value as the TOML text of an override."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # round-trips; 'inf' and 'nan' are TOML too (and refused by the checks)
    if isinstance(value, int):
        return str(value)
    return json.dumps(str(value))  # a TOML basic string: JSON's escapes are TOML's


class _ConfigOverride(argparse.Action):
    """Appends 'key=value' to the --set list, so that the option applies in command-line order."""

    def __init__(self, option_strings, dest, key, value=None, **kwargs):
        self.key, self.value = key, value
        super().__init__(option_strings, "set", **kwargs)

    def __call__(self, parser, namespace, values, option_string=None):
        value = self.value if self.nargs == 0 else values
        namespace.set = list(namespace.set or []) + [f"{self.key}={_toml_value(value)}"]


def _config_default(key: str):
    """The embedded default of configuration key 'section.key' (from the engine's Config)."""
    for par in parameters():
        if par.config_key == key:
            return par.default
    section, _, name = key.partition(".")
    config = Config()
    # 'aero.vehicle' is Config.aero_vehicle (Config.vehicle is the [vehicle] section's).
    return getattr(config, f"{section}_{name}") if hasattr(config, f"{section}_{name}") else getattr(config, name)


def choice_names(table: str) -> list[str]:
    """The names of one of the engine's choice tables, in its order.

    Parameters
    ----------
    table : str
        The table: 'forcing', 'sweep_path', ... (see dipte._core.choices()).

    Returns
    -------
    list of str
        Its names.
    """
    return [name for name, _ in choice_tables()[table]]


def add_config_option(p: argparse.ArgumentParser, option: str, key: str, help: str, type=None,
                      flag=None, metavar=None) -> None:
    """Add an option that stands for a configuration key, as a --set override in order.

    Its default is the configuration's, shown in the help; a key that takes a name of a choice
    table (dipte._core.config_choices()) takes its names.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser.
    option : str
        The option, e.g. '--apogee-km'.
    key : str
        The configuration key, 'section.key'.
    help : str
        What it is, without the default (added here).
    type : callable, optional
        The value's type (float, int; default str).
    flag : bool, optional
        True or False: an option without a value that sets the key to that value.
    metavar : str, optional
        The value's name in the help (default: the option's, upper case).
    """
    if flag is not None:
        p.add_argument(option, action=_ConfigOverride, key=key, value=flag, nargs=0,
                       help=f"{help} (same as --set {key}={_toml_value(flag)})")
        return
    default = _config_default(key)
    table = config_choices().get(key)
    choices = choice_names(table) if table else None
    if table:  # each name with its description, from the table
        help = f"{help}: " + "; ".join(f"{name}: {text}" for name, text in choice_tables()[table])
    shown = f"{default:g}" if isinstance(default, float) else str(default) if default != "" else "none"
    metavar = metavar or (None if choices else option.lstrip("-").replace("-", "_").upper())
    p.add_argument(option, action=_ConfigOverride, key=key, type=type, choices=choices, metavar=metavar,
                   help=f"{help} (default {shown}; same as --set {key}=...)")


def add_common_options(p: argparse.ArgumentParser) -> None:
    """Add [CONFIG], --set, --quiet and --json: what every subcommand takes.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser.
    """
    _add_config_options(p)
    p.add_argument("--json", action="store_true", help="print standard JSON instead of text")


def _add_config_options(p: argparse.ArgumentParser) -> None:
    """[CONFIG], --set and --quiet: the common options but --json (the name subcommands written
    before the convention call; new ones get all four from add_command)."""
    p.add_argument("config", nargs="?", metavar="CONFIG",
                   help="TOML configuration (default: the embedded DiPTE defaults; see `dipte config`)")
    p.add_argument("--set", action="append", metavar="SECTION.KEY=VALUE",
                   help="override one configuration key, after CONFIG and in order (repeatable; "
                        "VALUE in TOML syntax; see `dipte config --keys`)")
    p.add_argument("--quiet", action="store_true", help="nothing on stderr but errors and warnings")


def add_command(sub, name: str, func, help: str, description: str) -> argparse.ArgumentParser:
    """Add a subcommand that follows the convention: its parser with the common options.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The `dipte` parser's subcommands.
    name : str
        The subcommand.
    func : callable
        func(args) -> exit code runs it; its configuration is config_from_args(args).
    help : str
        One line for `dipte --help`.
    description : str
        The paragraph of `dipte NAME --help`.

    Returns
    -------
    argparse.ArgumentParser
        The subcommand's parser (a Parser), to add its own options to.
    """
    p = sub.add_parser(name, help=help, description=description)
    add_common_options(p)
    p.set_defaults(func=func)
    return p


def add_threads_option(p: argparse.ArgumentParser) -> None:
    """--threads N, the same on every subcommand that runs parallel work: sweep.threads.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The subcommand's parser.
    """
    add_config_option(p, "--threads", "sweep.threads", type=int, metavar="N",
                      help="OpenMP threads for the parallel work (chart cells, samples, orbits, angles, a "
                           "geometry's aerodynamic tables), 0 for all")


#: The file types an image option (--plot, --plot-pressure) writes, by extension.
IMAGE_EXTENSIONS = (".png", ".pdf", ".svg", ".jpg", ".jpeg")


def _check_image(path: str | None, option: str) -> None:
    """InputError unless `path` (given to `option`) names an image file, by its extension."""
    if path and os.path.splitext(path)[1].lower() not in IMAGE_EXTENSIONS:
        raise InputError(f"{option} '{path}': name an image file (.png, .pdf, .svg, .jpg)")


def config_from_args(args: argparse.Namespace):
    """The configuration of a command line: CONFIG (or the defaults) with every override in order.

    The --set overrides and the options that stand for a key apply in command-line order.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (config, set).

    Returns
    -------
    dipte.Config
        The effective configuration.
    """
    config = load_config(args.config) if args.config else Config()
    for assignment in args.set or []:
        config = config.override(assignment)
    return config


def note(args: argparse.Namespace, message: str) -> None:
    """Print a message for people on stderr ("wrote x.png"), unless --quiet.

    Parameters
    ----------
    args : argparse.Namespace
        The parsed command line (quiet).
    message : str
        The message.
    """
    if not args.quiet:
        print(message, file=sys.stderr)


# ---- the subcommands ----------------------------------------------------------------------

def _orbit_and_profile(config):
    return Orbit.from_altitudes_km(config.apogee_km, config.perigee_km), config_profile(config)


def _cmd_orbit(args: argparse.Namespace) -> int:
    summary = orbit_summary(*_orbit_and_profile(config_from_args(args)))
    if args.json:
        print(_json(summary.as_dict()))
    else:
        print(summary.format())
    return 0


def _cmd_fit(args: argparse.Namespace) -> int:
    config = config_from_args(args)
    if args.plot:
        _check_image(args.plot, "--plot")
        _check_writable(args.plot, "--plot")
    orbit, profile = _orbit_and_profile(config)
    bars: dict[str, _Progress] = {}

    def progress(label: str, done: int, total: int) -> None:
        if label not in bars:
            for bar in bars.values():
                bar.close()
            bars[label] = _Progress(label, args.quiet, unit="solves")
        bars[label](done, total)
    try:
        rows = density_fit_table(orbit, profile, harmonics=args.harmonics, samples=config.fit_samples,
                                 sampling=config.fit_sampling, progress=progress)
    finally:
        for bar in bars.values():
            bar.close()
    if args.plot:  # after the table: an interrupted run writes nothing
        from .plots import plot_density_fit  # matplotlib only when asked for
        plot_density_fit(orbit, profile, args.plot, harmonics=max(args.harmonics), samples=config.fit_samples)
        note(args, f"wrote {args.plot}")
    if args.json:
        print(_json([r.as_dict() for r in rows]))
    else:
        print(f"Density fits over one orbit: {config.fit_samples} samples ({config.fit_sampling}), "
              f"held-out errors at the {config.fit_samples} midpoints against the exact source")
        print(format_fit_table(rows))
    return 0


def _cmd_floquet(args: argparse.Namespace) -> int:
    config = config_from_args(args)
    spec = model_from_config(config).with_options(forcing="none")  # Floquet: homogeneous
    model = make_pitch_model(spec)
    vehicle, coefficients = spec.vehicle, spec.coefficients
    sweep = sweep_options(config)  # [sweep]: a point is computed as a chart's cell
    r = analyze_point(model, config.path, fast=sweep.fast, cvode=sweep.cvode,
                      boundary_tolerance=sweep.boundary_tolerance)
    out = {
        "path": config.path, "phi": r.phi, "hill_class": r.hill.classification,
        "hill_multipliers": [[m.real, m.imag] for m in r.hill.multipliers],
        "rotation_number_half_turns_per_orbit": r.rotation_number, "exponent_per_s": r.hill.exponent,
        "damped_spectral_radius_per_orbit": r.damped_spectral_radius,
        "asymptotically_stable": r.asymptotically_stable,
        "damping_integral": r.damping_integral, "hill_det_error": r.hill_det_error,
        "damped_det_error": r.damped_det_error, "error_estimate": r.error_estimate,
        "error_estimate_trusted": r.error_estimate_trusted,
    }
    if config.path == "fast" and config.fast.error_estimate and not r.error_estimate_trusted:
        print(UNTRUSTED_NOTE, file=sys.stderr)
    out["roll_yaw"] = roll_yaw_point(model_from_config(config), config.aero_moment_curve)
    if args.margins:
        given = {"cma": args.cma_span, "damping_sum": args.damping_span, "inertia": args.inertia_span}
        spans = {p: margin_span(p, spec) if span is None else span for p, span in given.items()}
        forced = model_from_config(config)  # with its forcing: the periodic motion's
        for p, span in spans.items():
            if args.margins_about == "motion":
                mg = stability_margin_about_motion(forced, p, span, config.aero_moment_curve)
            else:
                mg = stability_margin(model, p, span)
            unit = parameter(p).unit  # the margins are in the parameter's unit
            out[f"margin_{p}"] = {"below": q(mg.below, unit), "above": q(mg.above, unit),
                                  "distance": q(mg.distance, unit), "searched_span": q(span, unit),
                                  "guaranteed": mg.guaranteed,
                                  "max_rotation_step": q(mg.max_rotation_step, "half-turns"), "about": mg.about,
                                  "about_note": mg.about_note,
                                  "motion_max_abs_alpha": q(math.degrees(mg.motion_amplitude), "deg"),
                                  "motion_ends_below": q(mg.motion_ends_below, unit),
                                  "motion_ends_above": q(mg.motion_ends_above, unit)}
        out["roll_yaw_margins"] = roll_yaw_margins(model_from_config(config), config.aero_moment_curve)
    if args.json:
        print(_json(out))
        return 0
    print(f"Floquet analysis ({config.path} path), C_ma = {coefficients.cma:g}, "
          f"w = {coefficients.damping_sum:g}, J = {vehicle.inertia:g} kg m^2")
    print(f"  phi = tr(Phi_H)/2 = {r.phi:.12f}: {r.hill.classification}")
    print(f"  rotation number rho = {r.rotation_number:.6f} half-turns per orbit "
          f"({'band ' + str(int(r.rotation_number)) + ' < rho < ' + str(int(r.rotation_number) + 1) if r.hill.classification == 'stable' else 'an instability interval: rho is an integer'})")
    if r.hill.classification != "stable":
        print(f"  growth exponent {r.hill.exponent:.4e} 1/s")
    print(f"  damped spectral radius max|lambda_D| = {r.damped_spectral_radius:.10f} per orbit "
          f"({'asymptotically stable' if r.asymptotically_stable else 'not asymptotically stable'})")
    print(f"  checks: |det Phi_H - 1| = {r.hill_det_error:.1e}, det Phi_D vs exp(int d): "
          f"{r.damped_det_error:.1e}, error estimate {r.error_estimate:.1e}"
          f"{'' if r.error_estimate_trusted or config.path != 'fast' else ' (not trusted)'}")
    print(format_roll_yaw(out["roll_yaw"]))
    for p in ("cma", "damping_sum", "inertia"):
        if f"margin_{p}" in out:
            m = {k: v["value"] if isinstance(v, dict) else v for k, v in out[f"margin_{p}"].items()}
            side = lambda x: "none" if x is None else f"{x:.8g}"
            how = ("guaranteed: no band skipped" if m["guaranteed"] else
                   f"not guaranteed: stepped, rho changing by <= {m['max_rotation_step']:g} between samples")
            about = (f"about the periodic motion, max |alpha| {m['motion_max_abs_alpha']:.3g} deg"
                     if m["about"] == "periodic_motion" else "about alpha = 0")
            if m["distance"] is None:
                print(f"  margin in {p} ({about}): no boundary within +- {m['searched_span']:g} of the design value "
                      f"({how})")
            else:
                print(f"  margin in {p} ({about}): boundary below at {side(m['below'])}, above at "
                      f"{side(m['above'])} (distance {m['distance']:.4g}; searched +- {m['searched_span']:g}; {how})")
            for end, where in (("motion_ends_below", "below"), ("motion_ends_above", "above")):
                if m[end] is not None:
                    print(f"    the periodic motion is lost {where} the design value at {p} = {m[end]:.8g} "
                          "(a fold: no motion near alpha = 0 beyond)")
            if m["about_note"]:
                print(f"    {m['about_note']}")
    for m in out.get("roll_yaw_margins", {}).values():
        print(format_roll_yaw_margin(m))
    return 0


def _cmd_continuation(args: argparse.Namespace) -> int:
    config = config_from_args(args)
    spec = model_from_config(config)
    par = parameter(args.parameter)
    unit = "" if par.unit == "-" else " " + par.unit
    start = spec.get(args.parameter) if args.start is None else args.start
    _check_image(args.plot, "--plot")
    if args.plot:
        _check_writable(args.plot, "--plot")
    note(args, f"continuing the periodic motion in {args.parameter} from {start:g} to {args.stop:g}{unit} ...")
    branch = continue_periodic_motion(spec, args.parameter, start, args.stop, config.aero_moment_curve,
                                      max_points=args.max_points)
    if args.plot:
        branch.plot(args.plot)
        note(args, f"wrote {args.plot}")
    if args.json:
        out = quantities(branch.to_dict())
        for node in [*out.get("bifurcations", []), out.get("points", {})]:  # in the parameter's unit
            if isinstance(node.get("parameter"), dict):
                node["parameter"]["unit"] = par.unit
        print(_json(out))
        return 0
    v, amplitude, phi = branch.values, branch.max_abs_alpha_deg, branch.phi
    print(f"Periodic motion continued in {args.parameter} [{par.unit}] ({config.aero_moment_curve} moment curve): "
          f"{v.size} points from {v[0]:.6g} to {v[-1]:.6g}; {branch.stopped}")
    print(f"  at the start: max |alpha| {amplitude[0]:.4g} deg, phi about it {phi[0]:.6g}; "
          f"largest max |alpha| on the branch {amplitude.max():.4g} deg")
    if not branch.bifurcations:
        print("  no multiplier crosses +1 or -1 on the branch")
    for b in branch.bifurcations:
        print(f"  {b['kind'].replace('_', ' ')} at {args.parameter} = {b['parameter']:.8g}{unit} "
              f"(alpha(0) {b['alpha0_deg']:.3g} deg)")
    return 0


def _cmd_sweep(args: argparse.Namespace) -> int:
    config = config_from_args(args)
    # The command line's paths, else the configuration's [output] (as dipte_sweep).
    csv_path, npz_path = args.csv or config.csv, args.npz or config.npz
    _distinct_outputs([("--csv" if args.csv else "output.csv", csv_path),
                       ("--npz" if args.npz else "output.npz", npz_path), ("--plot", args.plot), ("--zarr", args.zarr)])
    spec = chart_spec(config)
    if args.plot:
        if len(spec.axes) != 2:
            raise InputError(f"--plot draws a 2-D chart; this one has {len(spec.axes)} axes")
    _check_image(args.plot, "--plot")
    for option, path in (("--csv" if args.csv else "output.csv", csv_path),
                         ("--npz" if args.npz else "output.npz", npz_path), ("--plot", args.plot)):
        if path:
            _check_writable(path, option)
    with connect(args.scheduler, args.scheduler_timeout, quiet=True) as client:
        if client is None and args.zarr is None and args.chunk is None:
            chart = run_sweep(sweep_dipte, spec, "dipte sweep", args.quiet)
        else:  # in chunks (docs/distributed.md), bit for bit the chart above
            chart = distributed_chart(config, client=client, zarr=args.zarr, chunk=args.chunk, quiet=args.quiet)
            note(args, describe(chart.stats) + (f"; wrote {args.zarr}" if args.zarr else ""))
    if args.zarr and (csv_path or npz_path or args.plot):
        chart = chart.load()  # the other outputs from the whole chart in memory
    written = [args.zarr] if args.zarr else []
    if csv_path:
        written.append(str(chart.save_csv(csv_path)))
    if npz_path:
        written.append(str(chart.save_npz(npz_path)))
    if args.plot:
        from .plots import plot_chart
        c = spec.model.coefficients  # the model's (with aero.model = "geometry", the vehicle's)
        dp = (c.cma, c.damping_sum) if list(chart.axes)[:2] == ["cma", "damping_sum"] else None
        plot_chart(chart, args.plot, design_point=dp)
        written.append(args.plot)
    if args.json:
        print(_json({"cells": chart.cells, "seconds": chart.seconds, "threads": chart.threads,
                     "us_per_cell": 1e6 * chart.seconds / chart.cells,
                     "fractions": {name: chart.fraction(name) for name in CLASS_NAMES},
                     "lyapunov_fraction": chart.lyapunov_fraction,
                     "error_estimate_trusted": chart.error_estimate_trusted, "written": written}))
    else:
        print(f"{chart.cells} cells in {chart.seconds:.2f} s ({1e6 * chart.seconds / chart.cells:.2f} us per cell, "
              f"{chart.threads} threads); stable {100 * chart.fraction('stable'):.1f} %, "
              f"Lyapunov region {100 * chart.lyapunov_fraction:.2f} %")
    if not chart.error_estimate_trusted and chart.inputs.get("fast_error_estimate") is True:
        print(UNTRUSTED_NOTE, file=sys.stderr)
    return 0


#: What the CLI prints (on stderr) where an error estimate is not trusted; the API issues
#: UntrustedEstimateWarning instead, which main() leaves to this note.
UNTRUSTED_NOTE = ("warning: the coefficients are not known to be smooth between listed breakpoints: the error "
                  "estimate may be far below the actual error; check with sweep.path = \"cvode\"")


#: The figures of `dipte uq --plot-dir`.
UQ_PLOTS = ("uq_convergence.png", "uq_inputs.png")


def _cmd_uq(args: argparse.Namespace) -> int:
    config = config_from_args(args)
    npz_path, summary_path = args.npz or config.uq_npz, args.json_summary or config.uq_summary
    _distinct_outputs([("--npz" if args.npz else "uq.npz", npz_path),
                       ("--json-summary" if args.json_summary else "uq.summary", summary_path),
                       ("--plot-dir", args.plot_dir, UQ_PLOTS), ("--zarr", args.zarr)])
    for option, path in (("--npz" if args.npz else "uq.npz", npz_path),
                         ("--json-summary" if args.json_summary else "uq.summary", summary_path)):
        if path:
            _check_writable(path, option)
    if args.plot_dir:
        for name in UQ_PLOTS:
            _check_writable(os.path.join(args.plot_dir, name), "--plot-dir")
    stats = RunStats()
    with connect(args.scheduler, args.scheduler_timeout, quiet=True) as client:
        result = from_config(config, quiet=args.quiet, client=client, zarr=args.zarr, chunk=args.chunk, stats=stats,
                             roll_yaw=args.roll_yaw)
    if stats.chunks:  # in chunks (docs/distributed.md)
        note(args, describe(stats) + (f"; wrote {args.zarr}" if args.zarr else ""))
    result.save(npz=npz_path or None, json_path=summary_path or None)
    if args.plot_dir:
        from .plots import plot_uq_convergence, plot_uq_inputs
        for plot, name in zip((plot_uq_convergence, plot_uq_inputs), UQ_PLOTS):
            path = os.path.join(args.plot_dir, name)
            plot(result, path)
            note(args, f"wrote {path}")
    if args.json:
        print(_json(result.summary))
    else:
        print(format_summary(result.summary))
    if result.summary["error_estimate_trusted"] is False:
        print(UNTRUSTED_NOTE, file=sys.stderr)
    return 0


def format_mission(m) -> str:
    """The text `dipte mission` prints: the mission's figures in a few lines.

    Parameters
    ----------
    m : dipte.timeline.Mission
        The mission.

    Returns
    -------
    str
        The lines, without a final newline.
    """
    s = m.summary
    first = m.first_stably_stable_day
    lines = [
        f"mission: {m.orbits} orbits in {m.lifetime_days:.2f} days ({m.lifetime_days / 365.25:.3f} years); "
        f"ended by {m.end_reason} at perigee {m.end_perigee_km:.2f} km, apogee {m.end_apogee_km:.2f} km"
        + ("" if m.reentered else " (the vehicle has not re-entered)"),
        f"  drag: C_D = {m.drag_coefficient:g}, m = {m.mass_kg:g} kg, B = C_D S / m = {m.ballistic_coefficient:.6g} m^2/kg",
        f"  stable {100 * m.stable_fraction:.2f} % of the time; {len(m.class_changes)} class changes"
        + (f" (first at day {m.class_change_days[0]:.2f})" if len(m.class_changes) else ""),
        "  first epoch from which it stays stable: "
        + ("none (the last orbit is not stable)" if first is None
           else f"day {first:.2f} (orbit {m.first_stably_stable_orbit})"),
        f"  amplification from deployment: 10^{s['final_log10_amplification']:.4g} at the end, "
        f"at most 10^{s['max_log10_amplification']:.4g}",
        f"  {m.steps} decay steps ({m.rejected_steps} rejected, {m.rate_evaluations} rate evaluations) in "
        f"{m.decay_seconds:.3f} s; {m.seconds:.2f} s in all on {m.threads} threads",
    ]
    for e in s["pitch_epochs"]:
        lines.append(f"  nonlinear pitch at day {e['day']:g} (orbit {e['orbit']}, {m.perigee_km[e['orbit']]:.2f} x "
                     f"{m.apogee_km[e['orbit']]:.2f} km): max |alpha| {e['max_abs_alpha_deg']:.4g} deg, {e['motion']}")
    return "\n".join(lines)


def _days_list(text: str, option: str) -> list:
    """The days [d] of a comma-separated list given to `option`; InputError naming the item otherwise."""
    days = []
    for item in text.split(","):
        try:
            day = float(item)
        except ValueError:
            day = math.nan
        if not math.isfinite(day):
            raise InputError(f"{option} '{text}': '{item.strip()}' is not a finite number of days (DAYS,... since "
                             "deployment)")
        days.append(day)
    return days


def _cmd_mission(args: argparse.Namespace) -> int:
    config = config_from_args(args)
    named = [("--csv", args.csv), ("--npz", args.npz), ("--plot", args.plot)]
    _distinct_outputs(named)
    _check_image(args.plot, "--plot")
    for option, path in named:
        if path:
            _check_writable(path, option)
    epochs = _days_list(args.pitch_epochs, "--pitch-epochs") if args.pitch_epochs is not None else None
    m = mission(config, quiet=args.quiet, pitch_epochs_days=epochs, pitch_orbits=args.pitch_orbits)
    written = []
    if args.csv:
        written.append(str(m.save_csv(args.csv)))
    if args.npz:
        written.append(str(m.save_npz(args.npz)))
    if args.plot:
        m.plot(args.plot)
        written.append(args.plot)
    for path in written:
        note(args, f"wrote {path}")
    if args.json:
        print(_json({**m.summary, "written": written}))
    else:
        print(format_mission(m))
    return 0


def _vehicle_given_as_config(path: str) -> bool:
    """Whether the CONFIG of `dipte aero` is a vehicle file or mesh (the old spelling
    `dipte aero VEHICLE`): a mesh, or a TOML file with none of the configuration's sections."""
    ext = os.path.splitext(path)[1].lower()
    if ext in (".obj", ".stl"):
        return True
    try:
        import tomllib
        with open(path, "rb") as f:
            tables = set(tomllib.load(f))
    except (ImportError, OSError, ValueError):
        return False  # load_config reports it
    sections = {key.partition(".")[0] for key, _ in config_keys()}
    return ext == ".toml" and not tables & sections


def _cmd_aero(args: argparse.Namespace) -> int:
    if args.config and _vehicle_given_as_config(args.config):
        print(f"dipte aero: warning: the vehicle as the positional argument is deprecated and will be removed in "
              f"the next release: use --vehicle {args.config}", file=sys.stderr)
        args.set = [f"aero.vehicle={_toml_value(args.config)}"] + list(args.set or [])
        args.config = None
    config = config_from_args(args)
    vehicle_path = config.aero_vehicle
    if not vehicle_path:
        raise UsageError("no vehicle: name a vehicle file or mesh with --vehicle PATH (or aero.vehicle in CONFIG)")
    ext = os.path.splitext(vehicle_path)[1].lower()
    mesh_only = [name for name, value in (("--scale", args.scale != 1.0), ("--mass-kg", args.mass_kg is not None),
                                          ("--inertia-kg-m2", args.inertia_kg_m2 is not None),
                                          ("--open-mesh", args.open_mesh)) if value]
    # The flow options get the density profile's checks, naming the option, before any reading.
    if args.temperature_k is not None:
        require_gas_temperature(args.temperature_k, "--temperature-k")
    if args.molar_mass_kg_mol is not None:
        require_molar_mass(args.molar_mass_kg_mol, "--molar-mass-kg-mol", "the option")
    if ext in (".obj", ".stl"):
        vehicle = mesh_vehicle(vehicle_path, scale=args.scale, center_of_mass=args.center_of_mass_m,
                                    mass=args.mass_kg, inertia=args.inertia_kg_m2, open_mesh=args.open_mesh,
                                    center_of_mass_outside=args.center_of_mass_outside,
                                    **{k: v for k, v in (("reference_area", args.reference_area_m2),
                                                         ("reference_length", args.reference_length_m)) if v is not None})
    elif ext == ".toml":
        if mesh_only:
            raise Error(f"{', '.join(mesh_only)}: only for a mesh file (.obj, .stl); a vehicle file gives its own")
        vehicle = load_vehicle(vehicle_path)
        vehicle.center_of_mass_outside = vehicle.center_of_mass_outside or args.center_of_mass_outside
        if args.reference_area_m2 is not None:
            vehicle.reference_area = args.reference_area_m2
        if args.reference_length_m is not None:
            vehicle.reference_length = args.reference_length_m
    else:
        raise Error(f"vehicle '{vehicle_path}': expected a vehicle file (.toml) or a mesh (.obj, .stl)")
    if args.center_of_mass_m is not None and not vehicle.center_of_mass_outside:
        engine_aero.require_center_of_mass_inside(vehicle.mesh, np.asarray(args.center_of_mass_m, dtype=float),
                                                 "--center-of-mass-m")
    _distinct_outputs([("--npz", args.npz), ("--csv", args.csv), ("--plot", args.plot),
                       ("--plot-pressure", args.plot_pressure)])
    _check_image(args.plot, "--plot")
    _check_image(args.plot_pressure, "--plot-pressure")
    for option, path in (("--npz", args.npz), ("--csv", args.csv), ("--plot", args.plot),
                         ("--plot-pressure", args.plot_pressure)):
        if path:
            _check_writable(path, option)
    # A step divides 360 when 360 / step is a whole number up to rounding (0.1 is not exact
    # in binary: 360 % 0.1 is 0.0999...).
    steps = round(360 / args.alpha_step_deg) if args.alpha_step_deg > 0 else 0
    if steps < 1 or abs(steps * args.alpha_step_deg - 360) > 1e-9 * 360:
        raise Error(f"--alpha-step-deg {args.alpha_step_deg:g}: expected a step > 0 that divides 360")
    alpha = np.linspace(-180.0, 180.0, steps + 1)
    flow = dict(speed=args.speed_m_s, temperature=args.temperature_k, molar_mass=args.molar_mass_kg_mol)
    surface = dict(model=args.model, energy_accommodation=args.energy_accommodation,
                   normal_accommodation=args.normal_accommodation,
                   tangential_accommodation=args.tangential_accommodation, wall_temperature=args.wall_temperature_k)
    common = dict(flow=flow, surface=surface, center_of_mass=args.center_of_mass_m if ext == ".toml" else None,
                  ray_cast_shadows=config.aero_ray_cast_shadows, back_face_flux=config.aero_back_face_flux)
    if not args.quiet:
        print(f"dipte aero: {len(vehicle.mesh)} triangles, {alpha.size} angles", file=sys.stderr)
    db = aero_database(vehicle, alpha, threads=config.threads, **common)
    if args.npz:
        db.save_npz(args.npz)
    if args.csv:
        db.save_csv(args.csv)
    if args.plot or args.plot_pressure:
        from .plots import plot_aero_curve, plot_panel_pressure
        if args.plot:
            plot_aero_curve(db, args.plot)
        if args.plot_pressure:
            plot_panel_pressure(make_panel_aero(vehicle, **common), args.pressure_alpha_deg, args.plot_pressure)
    if args.json:
        print(_json(db.summary()))
        return 0
    i = db.inputs
    print(f"{i['source']}: {i['triangles']} triangles, S = {i['reference_area_m2']:g} m^2, "
          f"l = {i['reference_length_m']:g} m, centre of mass {i['center_of_mass_m']} m")
    print(f"flow: V = {i['speed_m_s']:g} m/s, T = {i['temperature_k']:g} K, M = {i['molar_mass_kg_mol']:g} kg/mol, "
          f"speed ratio s = {i['speed_ratio']:.4f}; surface {i['gas_surface_model']}, "
          f"alpha_E = {i['energy_accommodation']:g}, T_w = {i['wall_temperature_k']:g} K; "
          f"shadows {'ray cast' if i['ray_cast_shadows'] else 'off'}")
    print(f"C_ma(0) = {db.cma:.6g} /rad, C_mq(0) = {db.cmq:.6g}, C_madot = 0 (free-molecular), "
          f"{db.alpha_deg.size} angles in {db.seconds:.3f} s")
    d = db.lateral
    print(f"lateral (docs/attitude.md's axes, alpha = 0): C_lbeta = {d['clbeta']:.6g} /rad, "
          f"C_nbeta = {d['cnbeta']:.6g} /rad, C_lp = {d['clp']:.6g}, C_lr = {d['clr']:.6g}, "
          f"C_np = {d['cnp']:.6g}, C_nr = {d['cnr']:.6g}")
    for t in db.trims:
        print(f"  trim alpha = {t['alpha_deg']:9.4f} deg  C_ma = {t['cma']:10.5g} /rad  C_mq = {t['cmq']:10.5g}  "
              f"{'stable' if t['stable'] else 'unstable'}")
    if vehicle.mass is not None:
        v = vehicle.pitch_vehicle()
        print(f"pitch model vehicle: J = {v.inertia:.6g} kg m^2, I_xx = {v.inertia_xx:.6g}, I_zz = {v.inertia_zz:.6g}")
    return 0


def _check_writable(path: str, option: str | None = None) -> None:
    """Fails before any computation if `path` cannot be written: a folder, a device, a FIFO
    (check_output), or no writable folder to hold it. Creates nothing: the folders of an
    output are made when it is written, so a run that fails or is interrupted leaves none."""
    import tempfile
    check_output(path, option)
    folder = os.path.dirname(os.path.abspath(path))
    existing = folder
    while not os.path.lexists(existing):
        existing = os.path.dirname(existing)
    what = f"{option} '{path}'" if option else f"'{path}'"
    if not os.path.isdir(existing):
        kind = "a symbolic link to a missing target" if os.path.islink(existing) else "not a folder"
        raise OSError(f"cannot write {what}: '{existing}' is {kind}")
    try:
        if existing == folder:
            with tempfile.NamedTemporaryFile(dir=folder):
                pass
        elif not os.access(existing, os.W_OK | os.X_OK):
            raise PermissionError(13, "Permission denied")
    except OSError as exc:
        raise OSError(f"cannot write {what}: folder '{existing}': {os_reason(exc)}") from None


class UsageError(Exception):
    """A usage error found after parsing (two options naming one file): exit 2."""


def _distinct_outputs(outputs) -> None:
    """UsageError naming both options when two outputs of one command are the same file, by
    resolved path (symbolic links, '.', '..', relative or absolute) and, for files that
    exist, by device and inode (hard links). outputs: (option, path or None) pairs; a
    folder option lists its files as (option, folder, names)."""
    entries = []
    for item in outputs:
        option, path = item[0], item[1]
        if not path:
            continue
        entries.append((option, str(path)))
        for name in (item[2] if len(item) > 2 else ()):
            entries.append((f"{option} ({name})", os.path.join(str(path), name)))

    def same(a: str, b: str) -> bool:
        if os.path.realpath(a) == os.path.realpath(b):
            return True
        try:
            return os.path.samefile(a, b)
        except OSError:
            return False
    for i, (option_a, a) in enumerate(entries):
        for option_b, b in entries[i + 1:]:
            if option_a.split(" (")[0] != option_b.split(" (")[0] and same(a, b):
                raise UsageError(f"{option_a} '{a}' and {option_b} '{b}' are the same file: name two different paths")


def _cmd_config(args: argparse.Namespace) -> int:
    if args.keys:
        keys = config_keys()
        if args.json:
            print(_json({key: help_text for key, help_text in keys}, as_quantities=False))
        else:
            for key, help_text in keys:
                print(f"{key:30s} {help_text}")
        return 0
    config = config_from_args(args)
    if args.check:
        check_config(config)
        chart_spec(config)  # the chart's axes and size, as dipte sweep checks them before computing
        if args.json:
            print(_json({"config": args.config, "valid": True}))
        else:
            print(f"{args.config or 'the defaults'}{' with --set' if args.set else ''}: valid")
        if args.verbose and not args.json:
            print(config.to_toml())
        return 0
    effective = (args.config or args.set) and not args.default
    text = config.to_toml() if effective else default_config_toml()
    if args.json:
        try:
            import tomllib
        except ImportError:  # Python < 3.11
            raise OSError("dipte config --json needs Python 3.11 or later (tomllib)") from None
        print(_json(tomllib.loads(text), as_quantities=False))
    else:
        print(text, end="")
    return 0


def _cmd_analyze(args: argparse.Namespace) -> int:
    config = config_from_args(args)
    with connect(args.scheduler, args.scheduler_timeout, quiet=True):  # the report's charts on the cluster (docs/distributed.md)
        report = analyze(config, args.output_dir, quick=args.quick, quiet=args.quiet)
    f = report.results["floquet"]
    if args.json:
        print(_json({"report": str(report.html), "outdir": str(report.outdir), "seconds": report.seconds,
                     "figures": {k: str(v) for k, v in report.figure_files.items()},
                     "hill_class": f["hill_class"], "phi": f["phi"],
                     "damped_spectral_radius": f["damped_spectral_radius"],
                     "verdict": report.results["sensitivity"]["verdict"]}))
        return 0
    print(f"wrote {report.html} ({len(report.figure_files)} figures, results.json, inputs.toml) in {report.seconds:.1f} s")
    print(f"design point: {f['hill_class']}, phi = {f['phi']['value']:.6f}, "
          f"max |lambda_D| = {f['damped_spectral_radius']['value']:.7f} per orbit")
    g = report.results.get("geometry")
    if g is not None:  # aero.model = "geometry": where the coefficients came from and how they vary
        def pct(node):
            return "none" if node["value"] is None else f"{100 * node['value']:.2f} %"
        print(f"geometry: C_ma = {g['cma']['value']:.6g} /rad, C_mq = {g['cmq']['value']:.6g} at perigee "
              f"(V = {g['perigee_speed']['value']:.1f} m/s, T = {g['temperature']['value']:.1f} K, "
              f"M = {1e3 * g['molar_mass']['value']:.3f} g/mol, s = {g['speed_ratio']['value']:.4f}; "
              f"T and M from {g['flow_origin']}); to apogee C_ma changes by {pct(g['cma_variation'])}, "
              f"C_mq by {pct(g['cmq_variation'])}, C_D by {pct(g['cd_variation'])}")
    print(f"verdict: {report.results['sensitivity']['verdict']}")
    return 0


def _cmd_simulate(args: argparse.Namespace) -> int:
    if args.axes == 3:
        return _simulate_attitude(args)
    if args.plot is not None:
        raise UsageError("--plot writes the three-axis figure: use it with --axes 3 (--plot-dir for pitch)")
    config = config_from_args(args)
    if args.plot_dir:
        for name in ("pitch_history.png", "phase_plane.png") + (("nonlinear_pitch.png",) if args.nonlinear else ()):
            _check_writable(os.path.join(args.plot_dir, name), "--plot-dir")
    spec = model_from_config(config)
    options = integrator_options(config)
    if args.max_steps is not None:
        options = IntegratorOptions(options.method, options.rtol, options.atol, args.max_steps)

    def run(source, forcing, label):
        model = make_pitch_model(spec.with_options(source=source, forcing=forcing))
        return run_pitch(model, config.alpha0_deg, config.alpha_rate0_deg_s, config.orbits,
                         config.points_per_orbit, options, config.full_cone_deg, label=label)

    source, forcing = config.source, config.forcing
    runs = [run(source, forcing, f"{source}, {forcing} forcing")]
    if args.compare:
        other_source = "fit" if source == "exact" else "exact"
        other_forcing = "paper" if forcing != "paper" else "kepler"
        runs += [run(other_source, forcing, f"{other_source}, {forcing} forcing"),
                 run(source, other_forcing, f"{source}, {other_forcing} forcing"),
                 run(source, "none", f"{source}, homogeneous")]
    nonlinear = judged = None
    if args.nonlinear:
        ensemble = EnsembleOptions(perturbations=args.ensemble_perturbations)
        judged = nonlinear_verdict(spec, config.alpha0_deg, config.alpha_rate0_deg_s, config.orbits,
                                    config.points_per_orbit, options, moment_curve=config.aero_moment_curve,
                                    ensemble=ensemble, always_ensemble=args.always_ensemble)
        nonlinear = judged.run
    if args.plot_dir:
        from .plots import plot_nonlinear_history, plot_phase_plane, plot_pitch_history
        from pathlib import Path
        out = Path(args.plot_dir)
        for p in (out / "pitch_history.png", out / "phase_plane.png"):
            (plot_pitch_history if p.stem == "pitch_history" else plot_phase_plane)(runs, p)
            note(args, f"wrote {p}")
        if nonlinear is not None:
            p = out / "nonlinear_pitch.png"
            plot_nonlinear_history(nonlinear, p, linear=runs[0])
            note(args, f"wrote {p}")
    if args.json:
        linear = [dict(label=r.label, inputs=r.inputs, **r.numbers()) for r in runs]
        print(_json(linear if nonlinear is None else
                    {"linear": linear, "nonlinear": dict(label=nonlinear.label, inputs=nonlinear.inputs,
                                                         **_nonlinear_json(judged))}))
        return 0
    for r in runs:
        f = r.numbers()
        beyond = _beyond_small_angles(r)
        # Beyond the linear model's range the angles run to 1e100 deg and more: 4 significant
        # digits in e-notation, not 120 digits of a number that is not the vehicle's motion.
        deg = (lambda x: f"{x:.3e}") if beyond else (lambda x: f"{x:.4f}")
        print(f"{r.label}: {config.orbits:g} orbits from alpha0 = {config.alpha0_deg:g} deg at apogee")
        print(f"  final alpha {deg(f['final_alpha_deg'])} deg; max |alpha| over the last "
              f"{r.inputs['settle_orbits']} orbits {deg(f['steady_max_abs_alpha_deg'])} deg")
        if beyond:
            print(f"  beyond the linear model's range: {beyond}; these angles are not the vehicle's "
                  "motion (the nonlinear equation: --nonlinear)")
        verdict = "met" if f["pointing_met"] else "NOT met"
        print(f"  pointing ({config.full_cone_deg:g} deg full cone, |alpha| <= "
              f"{f['pointing_limit_deg']:g} deg): {verdict}, margin {deg(f['pointing_margin_deg'])} deg")
        print(f"  CVODE {r.inputs['method']}: {f['cvode_steps']} steps, "
              f"{f['cvode_rhs_evaluations']} right-hand sides")
    if nonlinear is not None:
        _print_nonlinear(judged, config.orbits)
    return 0


def _beyond_small_angles(run) -> str:
    """Where a linear run leaves the linear model's range (|alpha| > SMALL_ANGLE_DEG, or an
    angle that overflowed), in words; '' while it stays inside."""
    import numpy as np
    alpha = np.abs(run.alpha_deg)
    out = ~(alpha <= SMALL_ANGLE_DEG)  # nan and inf too
    if not out.any():
        return ""
    first = int(np.argmax(out))
    finite = alpha[np.isfinite(alpha)]
    peak = (f"max |alpha| {np.max(finite):.3e} deg" if finite.size == alpha.size else
            f"it overflows (non-finite) from {run.orbits[int(np.argmax(~np.isfinite(alpha)))]:.4g} orbits")
    return f"|alpha| > {SMALL_ANGLE_DEG:g} deg from {run.orbits[first]:.4g} orbits, {peak}"


def _simulate_attitude(args: argparse.Namespace) -> int:
    """`dipte simulate --axes 3`: the nonlinear three-axis attitude run (docs/attitude.md)."""
    for option in ("compare", "nonlinear", "always_ensemble"):
        if getattr(args, option):
            raise UsageError(f"--{option.replace('_', '-')} is a pitch option (--axes 1); --axes 3 runs the "
                             "three-axis simulation alone")
    if args.plot_dir:
        raise UsageError("--plot-dir writes the pitch figures (--axes 1); with --axes 3 use --plot PATH")
    for option, value in (("--roll0-deg", args.roll0_deg), ("--yaw0-deg", args.yaw0_deg)):
        if not math.isfinite(value):
            raise InputError(f"{option} = {value}: expected a finite angle [deg]")
    if not abs(args.yaw0_deg) < 90:
        raise InputError(f"--yaw0-deg = {args.yaw0_deg:g}: expected |yaw| < 90 deg (the pitch-yaw-roll "
                               "angles are singular at 90 deg yaw)")
    config = config_from_args(args)
    if args.plot:
        _check_image(args.plot, "--plot")
        _check_writable(args.plot, "--plot")
    spec = model_from_config(config)
    options = integrator_options(config)
    if args.max_steps is not None:
        options = IntegratorOptions(options.method, options.rtol, options.atol, args.max_steps)
    run = attitude_run(spec, config.orbits, args.roll0_deg, config.alpha0_deg, args.yaw0_deg,
                       config.alpha_rate0_deg_s, config.points_per_orbit, options,
                       moment_curve=config.aero_moment_curve)
    if args.plot:
        run.plot(args.plot)
        note(args, f"wrote {args.plot}")
    f = run.numbers()
    if args.json:
        print(_json({"label": run.label, "inputs": run.inputs, **f}))
        return 0
    i = run.inputs
    print(f"{run.label}: {config.orbits:g} orbits from roll {i['roll0_deg']:g}, pitch {i['pitch0_deg']:g}, "
          f"yaw {i['yaw0_deg']:g} deg at apogee")
    print(f"  max |roll| {f['max_abs_roll_deg']:.6g} deg, max |pitch| {f['max_abs_pitch_deg']:.6g} deg, "
          f"max |yaw| {f['max_abs_yaw_deg']:.6g} deg")
    print(f"  final roll {f['final_roll_deg']:.6g} deg, pitch {f['final_pitch_deg']:.6g} deg, "
          f"yaw {f['final_yaw_deg']:.6g} deg")
    print(f"  CVODE {i['method']}: {f['cvode_steps']} steps")
    return 0


def _nonlinear_json(verdict) -> dict:
    """The nonlinear entry of `simulate --json`: the verdict's figures, with the single run's
    own (motion, turns, max |alpha|) at the top level only when the run ends within its
    predictability horizon."""
    v = verdict.numbers()
    single = v.pop("single_run", None)
    out = {"moment_model": verdict.run.history.moment_model, "cvode_steps": int(verdict.run.history.stats.steps)}
    return {**out, **(single or {}), "predictability": v}


def _print_nonlinear(verdict, orbits: float) -> None:
    """The nonlinear run's lines of `dipte simulate`: FTLE and horizon, then the single run's
    figures when the run ends within its horizon, and the ensemble's distribution when it is
    chaotic."""
    run, f = verdict.run, verdict.numbers()
    print(f"{run.label} (kepler forcing, exact gravity gradient): {orbits:g} orbits from the same state")
    horizon = "infinite (FTLE <= 0)" if f["horizon_orbits"] is None else \
        f"{f['horizon_orbits']:.3g} orbits = {f['horizon_s']:.4g} s"
    separation = f"at {f['separation_orbits']:.3g} orbits" if f["separation_orbits"] is not None else \
        f"never within the run (max {f['max_separation_deg']:.3g} deg)"
    print(f"  FTLE {f['ftle_per_orbit']:.4g} /orbit = {f['ftle_per_s']:.4g} /s over {f['orbits']:g} orbits; "
          f"predictability horizon ln({f['threshold_rad']:g} rad / {f['uncertainty_rad']:g} rad) / FTLE: {horizon}")
    print(f"  runs at rtol {f['rtol']:g} and {f['fine_rtol']:g} separate by > {f['threshold_rad']:g} rad: {separation}")
    if f["beyond_horizon"]:
        print("  chaotic, and the run is longer than its horizon: one run's turn count and max |alpha| are not "
              "reproducible; the ensemble's distribution instead")
    else:
        s = f["single_run"]
        what = "chaotic, but the run ends within its horizon" if f["chaotic"] else \
            f"regular (FTLE ~ 0 against ln(N)/N = {f['regular_scale_per_orbit']:.3g} /orbit)"
        print(f"  {what}: {run.describe()}; final alpha (unwrapped) {s['final_alpha_deg']:.4f} deg, last orbit "
              f"centred at {s['final_centre_deg']:.4f} deg")
    e = f["ensemble"]
    if e is not None:
        t, a = e["full_turns"], e["max_abs_alpha_deg"]
        print(f"  ensemble of {e['runs']} runs (alpha0 + i * {e['perturbation_step_rad']:g} rad, i < "
              f"{e['perturbations']}, at rtol {', '.join(f'{x:g}' for x in e['rtols'])}): {e['tumbling']} tumble")
        print(f"    net full turns: min {t['min']:g}, quartiles {t['lower_quartile']:g} / {t['median']:g} / "
              f"{t['upper_quartile']:g}, max {t['max']:g}")
        print(f"    max |alpha| [deg]: min {a['min']:.4g}, quartiles {a['lower_quartile']:.4g} / {a['median']:.4g} / "
              f"{a['upper_quartile']:.4g}, max {a['max']:.4g}")
    steps = f"{run.history.stats.steps} steps for the run"
    if e is not None:
        steps += f", {e['cvode_steps']} for the ensemble"
    print(f"  CVODE {run.inputs['method']}: {steps}")


def _add_registry_options(p: argparse.ArgumentParser, sections: tuple[str, ...]) -> None:
    """--<key> for every registry parameter whose configuration key is in one of `sections`
    (names, units, ranges, descriptions and defaults from the registry)."""
    for par in parameters():
        section, _, key = par.config_key.partition(".")
        if section in sections:
            add_config_option(p, "--" + key.replace("_", "-"), par.config_key, type=float,
                              help=f"{par.label}, {par.range_text}: {par.description}")


def _add_vehicle_options(p: argparse.ArgumentParser) -> None:
    """The registry's [vehicle] and [coefficients] options, the gravity-gradient switch and the source."""
    _add_registry_options(p, ("vehicle", "coefficients"))
    add_config_option(p, "--no-gravity-gradient", "model.gravity_gradient", flag=False,
                      help="leave out the gravity-gradient torque (the paper's aerodynamics-only model)")
    add_config_option(p, "--source", "model.source", help="coefficient source")


def _add_orbit_options(p: argparse.ArgumentParser) -> None:
    """The registry's [orbit] options, the co-rotation switch, the profile and its interpolation."""
    _add_registry_options(p, ("orbit",))
    add_config_option(p, "--no-co-rotation", "atmosphere.co_rotating", flag=False,
                      help="the atmosphere at rest (the paper's), not turning with the Earth")
    add_config_option(p, "--profile", "atmosphere.profile",
                      help="density profile: an embedded name (mean, low, high) or a file of altitude [km] "
                           "and density [kg/m^3] (optionally temperature [K] and molar mass [kg/mol])")
    add_config_option(p, "--interpolation", "atmosphere.interpolation",
                      help="interpolation of log density in altitude")


def _add_orbit_command(sub) -> None:
    """`dipte orbit`: the orbit and atmosphere figures."""
    p = add_command(sub, "orbit", _cmd_orbit, "orbit and atmosphere figures of one orbit",
                    "Orbit and atmosphere figures: period, eccentricity, semi-major axis, speeds, "
                    "altitudes and densities at apogee and perigee.")
    _add_orbit_options(p)


def _add_fit_command(sub) -> None:
    """`dipte fit`: the density-fit comparison table."""
    p = add_command(sub, "fit", _cmd_fit, "elliptic-basis fits of the density over one orbit",
                    "Comparison table of density fits over one orbit (docs/model.md): every basis family "
                    "for each H, the paper's choice (sn, m = 0.19404, paper scaling), the best m, Fourier "
                    "and the periodic spline; S_r at the samples and errors at held-out midpoints against "
                    "the exact source.")
    _add_orbit_options(p)
    p.add_argument("--harmonics", type=int, nargs="+", default=[5, 10, 20],
                   help="numbers of harmonics H (default 5 10 20)")
    add_config_option(p, "--samples", "model.fit_samples", type=int, help="samples per orbit N")
    add_config_option(p, "--sampling", "model.fit_sampling", help="how the orbit is sampled")
    p.add_argument("--plot", metavar="PATH", help="also write the density-fit figure to this image file")


def _add_attitude_options(p: argparse.ArgumentParser) -> None:
    """--axes and the options of the three-axis run (`dipte simulate --axes 3`)."""
    p.add_argument("--axes", type=int, choices=[1, 3], default=1,
                   help="1: the pitch history (default); 3: the nonlinear three-axis attitude (quaternion, exact "
                        "gravity gradient, the aerodynamic derivatives with the sideslip; docs/attitude.md)")
    p.add_argument("--roll0-deg", type=float, default=0.0, help="with --axes 3: initial roll [deg]")
    p.add_argument("--yaw0-deg", type=float, default=0.0, help="with --axes 3: initial yaw [deg] (|yaw| < 90)")
    p.add_argument("--plot", metavar="PATH", default=None,
                   help="with --axes 3: write the roll, pitch, yaw and body-rate history to this image file")


def _add_simulate_command(sub) -> None:
    """`dipte simulate`: the pitch history (or the three-axis attitude)."""
    p = add_command(sub, "simulate", _cmd_simulate, "pitch history with CVODE (docs/model.md)",
                    "Integrates alpha'' = d alpha' + k alpha + theta'' from apogee and checks the "
                    "pointing requirement.")
    _add_orbit_options(p)
    _add_vehicle_options(p)
    add_config_option(p, "--forcing", "model.forcing",
                      help="forcing theta''")
    add_config_option(p, "--rate-coupling", "model.rate_coupling", flag=True, help="add the M_q phi_v' forcing term")
    add_config_option(p, "--orbits", "pitch.orbits", type=float, help="orbits to integrate")
    add_config_option(p, "--alpha0-deg", "pitch.alpha0_deg", type=float, help="initial alpha [deg]")
    add_config_option(p, "--alpha-rate0-deg-s", "pitch.alpha_rate0_deg_s", type=float, help="initial alpha' [deg/s]")
    add_config_option(p, "--points-per-orbit", "pitch.points_per_orbit", type=int, help="output points per orbit")
    add_config_option(p, "--full-cone-deg", "pitch.full_cone_deg", type=float, help="pointing requirement, full cone [deg]")
    add_config_option(p, "--method", "pitch.method", help="CVODE method")
    add_config_option(p, "--rtol", "pitch.rtol", type=float, help="relative tolerance")
    add_config_option(p, "--atol", "pitch.atol", type=float, help="absolute tolerance [rad]")
    p.add_argument("--max-steps", type=int, default=None,
                   help=f"CVODE step budget between output times (default {IntegratorOptions().max_steps})")
    p.add_argument("--compare", action="store_true",
                   help="also run the other source, the other forcing and the homogeneous case")
    p.add_argument("--nonlinear", action="store_true",
                   help="also integrate the nonlinear pitch equation (exact gravity gradient, C_m(alpha) from the "
                        "geometry with aero.model = geometry, else C_ma alpha), its finite-time Lyapunov exponent and "
                        "predictability horizon, and say whether the vehicle librates, tumbles or settles elsewhere "
                        "(for a chaotic motion: over an ensemble of nearby runs; docs/model.md)")
    p.add_argument("--ensemble-perturbations", type=int, default=3, metavar="N",
                   help="with --nonlinear: initial angles alpha0 + i * 1e-9 rad (i < N) of the ensemble, each at "
                        "rtol 1e-9, 1e-10, 1e-11 and 1e-12, run when the motion is chaotic (default 3: 12 runs)")
    p.add_argument("--always-ensemble", action="store_true",
                   help="with --nonlinear: run the ensemble for a regular motion too")
    p.add_argument("--plot-dir", metavar="DIR",
                   help="write pitch_history.png and phase_plane.png (and nonlinear_pitch.png) here")
    _add_attitude_options(p)
    add_threads_option(p)

def _add_floquet_command(sub) -> None:
    """`dipte floquet`: Floquet analysis at one design point and the margins."""
    p = add_command(sub, "floquet", _cmd_floquet, "Floquet analysis at one design point (docs/model.md)",
                    "Hill and damped monodromies, class, multipliers and checks at one design point; with "
                    "--margins the distance in C_ma, w and J to the nearest |phi| = 1 boundary, by root finding.")
    _add_orbit_options(p)
    _add_vehicle_options(p)
    add_config_option(p, "--path", "sweep.path", help="the Floquet path (cvode at sweep.cvode_rtol)")
    p.add_argument("--margins", action="store_true", help="also find the stability margins")
    p.add_argument("--margins-about", choices=("motion", "alpha0"), default="motion",
                   help="whose multipliers the margins use: the forced periodic motion's, followed in the parameter "
                        "(default; alpha = 0 where the forcing is not kepler or no motion exists), or alpha0: "
                        "the equation linearised about alpha = 0")
    for option, name in (("--cma-span", "cma"), ("--damping-span", "damping_sum"), ("--inertia-span", "inertia")):
        par = parameter(name)
        unit = "" if par.unit == "-" else f" [{par.unit}]"
        default = f"{par.margin_span:g} {par.symbol}" if par.margin_span_relative else f"{par.margin_span:g}"
        p.add_argument(option, type=float, default=None,
                       help=f"margin search range in {par.symbol}{unit} (default +-{default}, as the report's)")
    add_threads_option(p)


def _add_continuation_command(sub) -> None:
    """`dipte continuation`: the forced periodic motion followed in a parameter."""
    p = add_command(sub, "continuation", _cmd_continuation,
                    "the forced periodic motion followed in a parameter (docs/model.md)",
                    "Pseudo-arclength continuation of the forced periodic motion (the nonlinear pitch equation, "
                    "kepler forcing) in a model parameter that does not change the orbit, from its configured "
                    "value (or --start) to --stop: the motion's amplitude and phi about it along the branch, and "
                    "where a multiplier crosses +1 (fold, branch point) or -1 (period doubling).")
    p.add_argument("--parameter", required=True, metavar="NAME",
                   help="registry parameter (cma, damping_sum, inertia, sigma, ...; see docs/parameters.md)")
    p.add_argument("--start", type=float, help="start value [the parameter's unit] (default: the configured one)")
    p.add_argument("--stop", type=float, required=True, help="stop value [the parameter's unit]")
    p.add_argument("--max-points", type=int, default=400, help="most points on the branch (default 400)")
    p.add_argument("--plot", metavar="PATH",
                   help="write the branch figure (amplitude and phi against the parameter) to this image file")
    add_threads_option(p)


def _add_sweep_command(sub) -> None:
    """`dipte sweep`: a stability chart."""
    p = add_command(sub, "sweep", _cmd_sweep, "stability chart from a TOML configuration (docs/model.md)",
                    "The same chart as dipte_sweep, from Python: the configuration's [[sweep.axes]] "
                    "(default C_ma x w, 101 x 101). Per cell: phi, rotation_number (rho, half-turns per orbit), "
                    "damped_spectral_radius, error_estimate, "
                    "hill_class (0 stable, 1 unstable, 2 period doubling, 3 boundary) and lyapunov (1: "
                    "Lyapunov's criterion holds); the file formats are in docs/charts.md.")
    p.add_argument("--csv", metavar="PATH", help="write the chart as CSV (default: the configuration's output.csv)")
    p.add_argument("--npz", metavar="PATH",
                   help="write the chart as NumPy .npz (default: the configuration's output.npz)")
    p.add_argument("--plot", metavar="PATH", help="write the chart figure (2-D charts) to this image file")
    add_threads_option(p)
    add_scheduler_option(p)
    add_store_options(p, "chart")


def _add_uq_command(sub) -> None:
    """`dipte uq`: the probability of stability under uncertain inputs."""
    p = add_command(sub, "uq", _cmd_uq, "probability of stability under uncertain inputs (docs/uq.md)",
                    "P(Hill stable) and P(asymptotically stable) with confidence intervals over the "
                    "configuration's [[uq.inputs]] distributions, by scrambled Sobol QMC or plain Monte Carlo "
                    "([uq] method); a convergence record, Sobol indices, rank correlations and the samples "
                    "nearest the boundaries. Needs scipy (pip install 'dipte[uq]').")
    p.add_argument("--npz", metavar="PATH",
                   help="write every sample and its result as NumPy .npz (default: the configuration's uq.npz)")
    p.add_argument("--json-summary", metavar="PATH",
                   help="write the summary as a JSON file (default: the configuration's uq.summary)")
    p.add_argument("--plot-dir", metavar="DIR", help="write uq_convergence.png and uq_inputs.png here")
    add_threads_option(p)
    p.add_argument("--roll-yaw", action="store_true",
                   help="also the roll-yaw verdict of every sample and P(roll-yaw stable), P(all axes stable) "
                        "(a CVODE run per sample, on this machine: tens of ms each)")
    add_scheduler_option(p)
    add_store_options(p, "samples and their results")
    add_renamed_options(p, "uq")


def _add_mission_command(sub) -> None:
    """`dipte mission`: the orbit decay and the verdict at every orbit."""
    p = add_command(sub, "mission", _cmd_mission, "orbit decay to re-entry and the verdict at every orbit (docs/mission.md)",
                    "The orbit decays by drag (Gauss's equations averaged over each orbit, J2's secular rates, "
                    "integrated in the orbit count with error control) from deployment until perigee falls below "
                    "mission.reentry_altitude_km or mission.max_years pass; the Floquet verdict (phi, rho, class, "
                    "max |lambda_D|) is evaluated at every orbit, with the linear amplification from deployment. "
                    "Prints the lifetime, the stable fraction, the class changes and the first epoch from which it "
                    "stays stable.")
    p.add_argument("--csv", metavar="PATH", help="write one row per orbit as CSV")
    p.add_argument("--npz", metavar="PATH", help="write the timeline as NumPy .npz")
    p.add_argument("--plot", metavar="PATH", help="write the timeline figure to this image file")
    p.add_argument("--pitch-epochs", metavar="DAYS,...",
                   help="also simulate the nonlinear pitch (from [pitch]'s alpha0_deg, alpha_rate0_deg_s) on the "
                        "frozen orbit flown at each of these days since deployment: max |alpha| per epoch")
    p.add_argument("--pitch-orbits", type=float, metavar="N",
                   help=f"orbits of each nonlinear pitch run (default {MissionOptions().pitch_orbits:g})")
    add_threads_option(p)


def _add_analyze_command(sub) -> None:
    """`dipte analyze`: the whole report."""
    p = add_command(sub, "analyze", _cmd_analyze, "the whole DiPTE stability report (the main job)",
                    "Orbit, fits, moments, pitch histories, Floquet result with margins, charts, sensitivity "
                    "and the paper-vs-dipte table, written to OUTDIR as report.html (self-contained), PNG "
                    "figures, results.json and inputs.toml.")
    p.add_argument("-o", "--output-dir", default="dipte-report", metavar="DIR",
                   help="write the report here (default ./dipte-report)")
    p.add_argument("--quick", action="store_true", help="reduced resolution (seconds; for tests)")
    add_threads_option(p)
    add_scheduler_option(p)
    add_renamed_options(p, "analyze")


def _add_aero_flow_options(p: argparse.ArgumentParser) -> None:
    """The gas-surface and flow options of `dipte aero`, their defaults the engine's."""
    s, f = DEFAULT_SURFACE, DEFAULT_FLOW
    p.add_argument("--model", choices=choice_names("gas_surface_model"),
                   help=f"gas-surface interaction (default {s['model']})")
    p.add_argument("--energy-accommodation", type=float,
                   help=f"alpha_E, Sentman (default {s['energy_accommodation']:g})")
    p.add_argument("--normal-accommodation", type=float,
                   help=f"sigma_n, Schaaf-Chambre (default {s['normal_accommodation']:g})")
    p.add_argument("--tangential-accommodation", type=float,
                   help=f"sigma_t, Schaaf-Chambre (default {s['tangential_accommodation']:g})")
    p.add_argument("--wall-temperature-k", type=float, help=f"T_w [K] (default {s['wall_temperature']:g})")
    p.add_argument("--speed-m-s", type=float, help=f"V [m/s] (default {f['speed']:g})")
    p.add_argument("--temperature-k", type=float,
                   help=f"atmospheric temperature T [K] (default {f['temperature']:g})")
    p.add_argument("--molar-mass-kg-mol", type=float, help=f"mean molar mass [kg/mol] (default {f['molar_mass']:g})")


def _add_aero_command(sub) -> None:
    """`dipte aero`: free-molecular coefficients from a geometry (the vehicle: --vehicle or aero.vehicle)."""
    p = add_command(sub, "aero", _cmd_aero, "free-molecular aerodynamic coefficients from the geometry (docs/aero.md)",
                    "C_D, C_L, C_m over alpha = -180..180 deg, trims, C_ma = dC_m/dalpha [1/rad] "
                    "and C_mq from a vehicle file (boxes, plates, rear panels: see "
                    "data/vehicle_3u_rear_panels.toml) or an OBJ/STL mesh in body axes (x along "
                    "the flow at alpha = 0, y the pitch axis): --vehicle, else the configuration's aero.vehicle. "
                    "Flow and surface options override the vehicle file's, which override the defaults.")
    add_config_option(p, "--vehicle", "aero.vehicle", metavar="PATH",
                      help="vehicle file (.toml) or mesh (.obj, .stl)")
    p.add_argument("--scale", type=float, default=1.0, help="mesh: metres per file unit (default 1; 0.001 for mm)")
    p.add_argument("--center-of-mass-m", type=float, nargs=3, metavar=("X", "Y", "Z"),
                   help="moment reference [m] (default: the vehicle's centre of mass; a mesh's enclosed centroid)")
    p.add_argument("--center-of-mass-outside", action="store_true",
                   help="the centre of mass may lie outside the mesh's bounding box (refused otherwise)")
    p.add_argument("--open-mesh", action="store_true",
                   help="mesh: the surface may be open or wound inconsistently (refused otherwise); then "
                        "--center-of-mass-m is needed, and --mass-kg only with --inertia-kg-m2")
    p.add_argument("--mass-kg", type=float, help="mesh: mass [kg] of a uniform solid (gives the inertias)")
    p.add_argument("--inertia-kg-m2", type=float, nargs=3, metavar=("IXX", "IYY", "IZZ"),
                   help="mesh: principal inertias [kg m^2] (with --mass-kg and --center-of-mass-m)")
    p.add_argument("--reference-area-m2", type=float, help="S [m^2] (default: the vehicle's, else 0.01)")
    p.add_argument("--reference-length-m", type=float, help="l [m] (default: the vehicle's, else 0.1)")
    _add_aero_flow_options(p)
    p.add_argument("--alpha-step-deg", type=float, default=1.0, help="angle step [deg] dividing 360 (default 1: 361 angles)")
    add_config_option(p, "--no-shadows", "aero.ray_cast_shadows", flag=False, help="no ray-cast shadowing")
    add_config_option(p, "--no-back-face-flux", "aero.back_face_flux", flag=False,
                      help="panels facing away from the flow receive nothing (default: their thermal flux)")
    add_threads_option(p)
    p.add_argument("--npz", metavar="PATH", help="write the aerodynamic database as NumPy .npz")
    p.add_argument("--csv", metavar="PATH", help="write the aerodynamic database as CSV")
    p.add_argument("--plot", metavar="PATH", help="write the C_m, C_D, C_L figure to this image file")
    p.add_argument("--plot-pressure", metavar="PATH", help="write the panels coloured by pressure to this image file")
    p.add_argument("--pressure-alpha-deg", type=float, default=20.0,
                   help="alpha [deg] of --plot-pressure (default 20)")


def _add_config_command(sub) -> None:
    """`dipte config`: the configuration schema, defaults and checks."""
    p = add_command(sub, "config", _cmd_config, "the TOML configuration schema",
                    "Prints the full default configuration with comments (units, ranges), or the effective "
                    "configuration of CONFIG and --set; --keys lists every key; --check validates.")
    p.add_argument("--default", action="store_true",
                   help="print the default configuration with comments (the action without CONFIG or --set)")
    p.add_argument("--keys", action="store_true", help="list every key with its unit and range")
    p.add_argument("--check", action="store_true",
                   help="validate CONFIG with the --set overrides, as every command does before computing")
    p.add_argument("--verbose", action="store_true", help="with --check, print the effective configuration")


def build_parser() -> argparse.ArgumentParser:
    """The `dipte` parser: each subcommand from its _add_<name>_command.

    Returns
    -------
    Parser
        The parser; tools/make_cli_reference.py writes docs/cli.md from it.
    """
    parser = Parser(prog="dipte", description="Pitch stability of satellites in low, eccentric Earth orbits.")
    parser.add_argument("--version", action="version", version=f"dipte {__import__('dipte').__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for add in (_add_orbit_command, _add_fit_command, _add_simulate_command, _add_floquet_command,
                _add_continuation_command, _add_sweep_command, _add_uq_command, _add_mission_command,
                _add_analyze_command, _add_aero_command, _add_config_command):
        add(sub)
    return parser


class Terminated(BaseException):
    """SIGTERM, raised where Python checks for signals (also inside the engine's long loops)."""


def _on_sigterm(signum, frame):
    import signal
    signal.signal(signal.SIGTERM, signal.SIG_IGN)  # a second one must not interrupt the clean-up
    raise Terminated()


def main(argv: list[str] | None = None) -> int:
    """Run `dipte` on a command line.

    On a signal nothing is written and staged files are removed.

    Parameters
    ----------
    argv : list of str, optional
        The arguments after `dipte` (default sys.argv[1:]).

    Returns
    -------
    int
        The exit code: 0 done, 1 error, 2 usage, 130 interrupted (SIGINT), 143 terminated (SIGTERM).

    Raises
    ------
    SystemExit
        With code 2 on a usage error the parser finds, and 0 after --help or --version.
    """
    import signal
    import threading
    # Signal handlers can only be set from the main thread (main() may run elsewhere, e.g. in tests).
    # Set before the parser is built, so that a signal from here on is reported in one line.
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _on_sigterm) if main_thread else None
    if previous is _import_stop:  # the console script's handler while importing: the default after main
        previous = signal.SIG_DFL
    end_of_import()  # SIGINT raises KeyboardInterrupt again
    command = "dipte"
    if main_thread and hasattr(signal, "SIGXFSZ"):
        # Past a file-size limit (ulimit -f) a write fails with EFBIG, reported naming the file,
        # instead of the signal ending the process with its temporary file left behind (Python
        # ignores SIGXFSZ from its start; said here for an embedding that does not).
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
    try:
        parser = build_parser()
        args = parser.parse_args(argv)  # exits with 2 on a usage error
        command = f"dipte {args.command}"
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", UntrustedEstimateWarning)  # the commands print UNTRUSTED_NOTE
            return args.func(args)
    except UsageError as exc:
        print(f"{command}: error: {exc}", file=sys.stderr)
        return 2
    except Error as exc:
        print(f"{command}: error: {exc}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        raise  # `dipte ... | head`: entry() ends quietly
    except OSError as exc:
        print(f"{command}: error: {exc}", file=sys.stderr)
        return 1
    except ImportError as exc:  # an optional dependency (scipy for dipte uq): the message names the extra
        print(f"{command}: error: {exc}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{command}: interrupted; nothing written", file=sys.stderr)
        return 130
    except Terminated:
        print(f"{command}: terminated; nothing written", file=sys.stderr)
        return 143
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def entry() -> None:
    """Run the console script: main(), then exit with its code.

    A closed pipe (`dipte ... | head`) ends quietly, and a signal ends the process at once.

    Raises
    ------
    SystemExit
        Always, with main()'s exit code (141 on a closed pipe).
    """
    try:
        code = main()
        sys.stdout.flush()
    except BrokenPipeError:
        # Python would complain once more while flushing stdout at exit: point it at devnull.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        code = 141  # 128 + SIGPIPE, as a shell reports it
    if code in (130, 143):
        # Interrupted: main() has removed what it staged and said so, and nothing is left to
        # write. The interpreter's own exit (its last garbage collection over the millions of
        # objects of a large run, the modules' teardown) would take another 0.4 s or more on
        # a loaded machine; skipped.
        sys.stderr.flush()
        os._exit(code)
    sys.exit(code)


if __name__ == "__main__":
    entry()
