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
same text. Every command that computes takes an optional CONFIG file (TOML, see
`dipte config`) and `--set KEY=VALUE` overrides; the keys are in
[parameters.md](parameters.md) and `dipte config --keys`. `dipte_sweep`, the standalone C++
executable, is described in [charts.md](charts.md).

## Exit codes

| code | meaning |
| --- | --- |
| 0 | done |
| 1 | an error: bad input (the message names the value, where it came from and what was expected), a solver failure or a failed write |
| 2 | a usage error: an unknown option, choice, subcommand or key (answered with the nearest valid one) |
| 130 | interrupted (SIGINT, Ctrl-C) |
| 143 | terminated (SIGTERM, e.g. from `timeout` or a batch scheduler) |

After a signal nothing is written and no staged file is left behind (an interrupted Zarr store
stays, to be resumed); every long command stops within about half a second
(`benchmarks/bench_signal_exit.py` measures each, see [getting_started.md](getting_started.md)).
"""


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
    parts = [HEADER, "## dipte\n", "```text\n" + parser.format_help().rstrip() + "\n```\n"]
    for name, sub in subcommands(parser).items():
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
