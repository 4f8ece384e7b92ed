"""The `dipte` command line. Exit codes: 0 done, 1 error, 2 usage."""
from __future__ import annotations

import argparse
import json
import sys

from . import DensityProfile, Error, Orbit, orbit_summary


def _profile(spec: str, interpolation: str) -> DensityProfile:
    if spec in DensityProfile.embedded_names():
        return DensityProfile.embedded(spec, interpolation)
    return DensityProfile.from_file(spec, interpolation)


def _cmd_orbit(args: argparse.Namespace) -> int:
    orbit = Orbit.from_altitudes_km(args.apogee_km, args.perigee_km)
    summary = orbit_summary(orbit, _profile(args.profile, args.interpolation))
    if args.json:
        print(json.dumps(summary.as_dict(), indent=2))
    else:
        print(summary.format())
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="dipte",
        description="Pitch stability of satellites in low, eccentric Earth orbits.")
    parser.add_argument("--version", action="version", version=f"dipte {__import__('dipte').__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("orbit", help="orbit and atmosphere figures of one orbit",
                       description="Orbit and atmosphere figures: period, eccentricity, "
                                   "semi-major axis, speeds, altitudes and densities at "
                                   "apogee and perigee.")
    p.add_argument("--apogee-km", type=float, default=700.0, help="apogee altitude [km] (default 700)")
    p.add_argument("--perigee-km", type=float, default=200.0, help="perigee altitude [km] (default 200)")
    p.add_argument("--profile", default="mean",
                   help="density profile: an embedded name (mean, low, high) or a two-column "
                        "file of altitude [km] and density [kg/m^3] (default mean)")
    p.add_argument("--interpolation", choices=["pchip", "linear"], default="pchip",
                   help="interpolation of log density in altitude (default pchip)")
    p.add_argument("--json", action="store_true", help="print JSON instead of text")
    p.set_defaults(func=_cmd_orbit)
    return parser


def main(argv: list[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)  # exits with 2 on a usage error
    try:
        return args.func(args)
    except Error as exc:
        print(f"dipte {args.command}: error: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:
        print(f"dipte {args.command}: error: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
