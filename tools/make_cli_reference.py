"""Writes docs/cli.md, the command-line reference, from `dipte`'s own argument parser, so that
the page cannot disagree with `dipte COMMAND --help`.

    .venv/bin/python tools/make_cli_reference.py          # rewrite docs/cli.md
    .venv/bin/python tools/make_cli_reference.py --check  # exit 1 when docs/cli.md is stale

tests/python/test_cli_reference.py runs the check."""
from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

PAGE = Path(__file__).resolve().parents[1] / "docs" / "cli.md"
WIDTH = 100  # [characters] argparse wraps help texts to the terminal's width: fixed here

HEADER = """# Command-line reference

Generated from the parser by `tools/make_cli_reference.py`; `dipte COMMAND --help` prints the
same text. `dipte_sweep`, the standalone C++ executable, is described in
[charts.md](charts.md).

## The convention every subcommand follows

- **Configuration.** Every command takes an optional CONFIG file (TOML, see `dipte config`;
  without it the embedded defaults) and `--set SECTION.KEY=VALUE` overrides, applied after
  CONFIG in command-line order; the keys are in [parameters.md](parameters.md) and
  `dipte config --keys`. An option that stands for a key (`--apogee-km 800`) is the same as
  its `--set` (`--set orbit.apogee_km=800.0`) and says so in its help.
- **Threads.** `--threads N` (the key `sweep.threads`, 0 for all cores), with the same help,
  on every command that runs parallel work (chart cells, samples, orbits, angles, or a
  geometry's aerodynamic tables with `aero.model = "geometry"`):
  {threaded}.
- **Outputs.** An option that writes a file takes its PATH and is named by the format:
  `--csv PATH`, `--npz PATH`, `--zarr PATH` (a Zarr store), `--plot PATH` (one figure, an
  image file: .png, .pdf, .svg, .jpg). A command that writes a second file of one format
  names it by format and content (`--plot-pressure PATH`, `--json-summary PATH`). A command
  that writes several figures at once takes `--plot-dir DIR`; `dipte analyze` writes its
  report to `--output-dir DIR`. `--json` (no value) prints JSON on stdout instead of text.
- **JSON.** `--json` prints standard JSON (null where a figure is not a number) with every
  number of a result as `{"value": ..., "unit": ...}`, as the report's results.json holds
  them: `"period": {"value": 5615.19, "unit": "s"}`, not `"period_s": 5615.19`. The unit is
  `"-"` for a dimensionless number or a count; a figure that does not exist is
  `{"value": null, "unit": ...}`. Booleans, names and paths are plain. A figure given in two
  units keeps both full names (`ftle_per_orbit`, `ftle_per_s`). `dipte config --json` prints
  the configuration itself (its keys say their units, as in the TOML), not a result.
- **Messages.** `--quiet`: nothing on stderr but errors and warnings. Options are never
  abbreviated (`--plot` is not `--plot-dir`). A mistyped subcommand, option or choice is
  answered with the one valid name close to it (`analyse`: did you mean `analyze`?), and
  with nothing when none is close (difflib's ratio below 0.6, `dipte.cli.SUGGESTION_CUTOFF`);
  an unknown configuration key or parameter name gets the engine's nearest name.

## Renamed options

Renamed to follow the convention; the old spellings still work in this release, with a
warning on stderr, and will be removed in the next.

{renamed}

## Exit codes

| code | meaning |
| --- | --- |
| 0 | done |
| 1 | an error: bad input (the message names the value, where it came from and what was expected), a solver failure or a failed write |
| 2 | a usage error: an unknown option, choice, subcommand or key (answered with a close valid one, if any) |
| 130 | interrupted (SIGINT, Ctrl-C) |
| 143 | terminated (SIGTERM, e.g. from `timeout` or a batch scheduler) |

After a signal nothing is written and no staged file is left behind (an interrupted Zarr store
stays, to be resumed); every long command stops within about half a second
(`benchmarks/bench_signal_exit.py` measures each, see [getting_started.md](getting_started.md)).
"""


def renamed_table() -> str:
    """The table of renamed spellings, from dipte.cli.RENAMED."""
    from dipte.cli import RENAMED
    rows = ["| command | old spelling | new spelling |", "| --- | --- | --- |"]
    for command, names in RENAMED.items():
        for old, new in names.items():
            if old.isupper():  # a positional argument, now an option
                old, new = f"dipte {command} {old}", f"dipte {command} {new} {old}"
            rows.append(f"| `dipte {command}` | `{old}` | `{new}` |")
    return "\n".join(rows)


def subcommands(parser: argparse.ArgumentParser) -> dict[str, argparse.ArgumentParser]:
    """name -> parser of every subcommand, in the order `dipte --help` lists them."""
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            return dict(action.choices.items())
    raise RuntimeError("dipte's parser has no subcommands")


def reference() -> str:
    """The page's Markdown text."""
    os.environ["COLUMNS"] = str(WIDTH)
    from dipte.cli import build_parser
    parser = build_parser()
    commands = subcommands(parser)
    threaded = [f"`{name}`" for name, sub in commands.items() if "--threads" in sub._option_string_actions]
    header = HEADER.replace("{renamed}", renamed_table()).replace(
        "{threaded}", ", ".join(threaded[:-1]) + " and " + threaded[-1])
    parts = [header, "## dipte\n", "```text\n" + parser.format_help().rstrip() + "\n```\n"]
    for name, sub in commands.items():
        parts += [f"## dipte {name}\n", "```text\n" + sub.format_help().rstrip() + "\n```\n"]
    return "\n".join(parts)


def main() -> int:
    check = "--check" in sys.argv[1:]
    text = reference()
    if check:
        if not PAGE.exists() or PAGE.read_text() != text:
            print(f"{PAGE} is stale: run .venv/bin/python tools/make_cli_reference.py", file=sys.stderr)
            return 1
        return 0
    PAGE.write_text(text)
    print(f"wrote {PAGE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
