"""The `dipte` command line. Exit codes: 0 done, 1 error, 2 usage."""
from __future__ import annotations

import argparse
import json
import sys

from . import DensityProfile, Error, Orbit, orbit_summary
from .fit import density_fit_table, format_fit_table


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


def _cmd_fit(args: argparse.Namespace) -> int:
    orbit = Orbit.from_altitudes_km(args.apogee_km, args.perigee_km)
    profile = _profile(args.profile, args.interpolation)
    if args.plot:
        from .plots import plot_density_fit  # matplotlib only when asked for
        path = plot_density_fit(orbit, profile, args.plot, harmonics=max(args.harmonics),
                                samples=args.samples)
        print(f"wrote {path}", file=sys.stderr)
    rows = density_fit_table(orbit, profile, harmonics=args.harmonics, samples=args.samples,
                             sampling=args.sampling)
    if args.json:
        print(json.dumps([r.as_dict() for r in rows], indent=2))
    else:
        print(f"Density fits over one orbit: {args.samples} samples ({args.sampling}), "
              f"held-out errors at the {args.samples} midpoints against the exact source")
        print(format_fit_table(rows))
    return 0


def _add_orbit_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--apogee-km", type=float, default=700.0, help="apogee altitude [km] (default 700)")
    p.add_argument("--perigee-km", type=float, default=200.0, help="perigee altitude [km] (default 200)")
    p.add_argument("--profile", default="mean",
                   help="density profile: an embedded name (mean, low, high) or a two-column "
                        "file of altitude [km] and density [kg/m^3] (default mean)")
    p.add_argument("--interpolation", choices=["pchip", "linear"], default="pchip",
                   help="interpolation of log density in altitude (default pchip)")
    p.add_argument("--json", action="store_true", help="print JSON instead of text")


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
    _add_orbit_options(p)
    p.set_defaults(func=_cmd_orbit)

    p = sub.add_parser("fit", help="elliptic-basis fits of the density over one orbit",
                       description="Comparison table of density fits over one orbit (SPEC §4): "
                                   "every basis family for each H, the paper's choice (sn, "
                                   "m = 0.19404, paper scaling), the best m, Fourier and the "
                                   "periodic spline; S_r at the samples and errors at held-out "
                                   "midpoints against the exact source.")
    _add_orbit_options(p)
    p.add_argument("--harmonics", type=int, nargs="+", default=[5, 10, 20],
                   help="numbers of harmonics H (default 5 10 20)")
    p.add_argument("--samples", type=int, default=502, help="samples per orbit N (default 502)")
    p.add_argument("--sampling", choices=["uniform", "paper"], default="uniform",
                   help="uniform in time from Kepler (default) or the paper's altitude sampling")
    p.add_argument("--plot", metavar="PNG", help="also write the density-fit figure to this file")
    p.set_defaults(func=_cmd_fit)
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
