"""The ``plasma-fcs`` command line: a thin layer over the package.

Every failure a user can cause prints one line on stderr and exits with status 2; nothing is
left behind (outputs are written through `plasma_fcs.outputs.OutputFiles`).
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Sequence

from .errors import InputError, PlasmaFcsError

EXIT_OK = 0
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130


class _Parser(argparse.ArgumentParser):
    """An argparse parser whose errors are one line (no usage dump) and exit status 2."""

    def error(self, message: str):  # noqa: D401 - argparse's signature
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def _float(text: str) -> float:
    """Parse a float; NaN and infinities pass through to the range checks that reject them."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def _add_simulate(sub) -> None:
    from .case import ALPHA_RANGE_DEG, DT_RANGE_S, TARGET_RANGE_DEG

    parser = sub.add_parser(
        "simulate", help="fly one roll with the law in Python, one law evaluation per JSBSim step",
        description="Fly one roll from wings level at rest on the JSBSim roll rig, with the "
                    "paper's bang-bang law in the loop.")
    parser.add_argument("--alpha", type=_float, default=12.0, metavar="DEG",
                        help=f"angle of attack, deg, in [{ALPHA_RANGE_DEG[0]:g}, "
                             f"{ALPHA_RANGE_DEG[1]:g}] (default 12)")
    parser.add_argument("--target", type=_float, default=10.0, metavar="DEG",
                        help=f"target bank angle, deg, in [{TARGET_RANGE_DEG[0]:g}, "
                             f"{TARGET_RANGE_DEG[1]:g}], not 0 (default 10)")
    parser.add_argument("--duration", type=_float, default=None, metavar="S",
                        help="run length, s (default 2 T* + 1 s, long enough to settle)")
    parser.add_argument("--dt", type=_float, default=0.001, metavar="S",
                        help=f"JSBSim step, s, in (0, {DT_RANGE_S[1]:g}] (default 0.001)")
    parser.add_argument("--out", default=None, metavar="FILE.csv", help="write the history as CSV")
    parser.add_argument("--plot", default=None, metavar="FILE.png",
                        help="write phi(t) and the phase portrait with the switching curve")
    parser.add_argument("--json", action="store_true", help="print the metrics as one JSON object")
    parser.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    parser.set_defaults(handler=_simulate)


def _check_png(name: str, path: str | None) -> None:
    if path is not None and not path.lower().endswith(".png"):
        raise InputError(f"{name} must name a .png file, got {path!r}")


def _simulate(args: argparse.Namespace) -> int:
    from .case import Case
    from .outputs import OutputFiles
    from .simulate import simulate
    case = _case_from_flags(Case, args)
    _check_png("--plot", args.plot)
    with OutputFiles({"--out": args.out, "--plot": args.plot}) as files:
        result = simulate(case, verbose=args.verbose)
        if args.out:
            result.history.to_csv(files.temporary("--out"), index=False)
        if args.plot:
            from .plots import plot_nominal
            plot_nominal(result, files.temporary("--plot"))
        files.commit()
    metrics = result.metrics.to_dict()
    if args.json:
        print(json.dumps(metrics, allow_nan=False))
    else:
        print(f"roll 0 -> {case.target_deg:g} deg at alpha = {case.alpha_deg:g} deg, "
              f"{case.airspeed_m_s:g} m/s, dt = {case.dt_s:g} s")
        print(f"  nominal plasma moment M = {result.nominal_moment_Nm:.4f} N m, "
              f"a = M/I_x = {result.authority_rad_s2:.4f} rad/s^2, "
              f"minimum time T* = {result.minimum_time_s:.4f} s")
        for key, value in metrics.items():
            shown = "n/a" if value is None else (f"{value:.4f}" if isinstance(value, float) else value)
            print(f"  {key:18s} {shown}")
    return EXIT_OK


_FLAG_OF_FIELD = {"alpha_deg": "--alpha", "target_deg": "--target", "dt_s": "--dt",
                  "duration_s": "--duration"}


def _case_from_flags(case_type, args: argparse.Namespace):
    """Build a Case from flags, naming the flag (not the field) in any range error."""
    try:
        return case_type(alpha_deg=args.alpha, target_deg=args.target, dt_s=args.dt,
                         duration_s=args.duration)
    except InputError as exc:
        message = str(exc)
        for field, flag in _FLAG_OF_FIELD.items():
            if message.startswith(field):
                message = flag + message[len(field):]
        raise InputError(message) from None


def _add_script(sub) -> None:
    parser = sub.add_parser(
        "script", help="run a packaged JSBSim script (the XML law, no Python in the loop)",
        description="Run one of the packaged JSBSim <runscript> files at its own dt, exactly as "
                    "the stock jsbsim runner would, and write its CSV output.")
    parser.add_argument("name", metavar="NAME", nargs="?",
                        help="script name, e.g. roll_10deg (see --list)")
    parser.add_argument("--out", default=".", metavar="DIR",
                        help="existing folder for the CSV output (default: the current folder)")
    parser.add_argument("--list", action="store_true", help="list the packaged scripts")
    parser.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    parser.set_defaults(handler=_script)


def _script(args: argparse.Namespace) -> int:
    from pathlib import Path

    from .resources import script_file, script_names
    from .rig import run_script

    if args.list:
        print("\n".join(script_names()))
        return EXIT_OK
    if args.name is None:
        raise InputError(f"NAME is required, one of {', '.join(script_names())}")
    script = script_file(args.name)
    out = Path(args.out)
    if not out.is_dir():
        raise InputError(f"--out must be an existing folder, got {args.out!r}")
    for path in run_script(script, out, verbose=args.verbose):
        print(path)
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    """The ``plasma-fcs`` argument parser."""
    parser = _Parser(prog="plasma-fcs",
                     description="Plasma-actuator roll control of a NACA 0015 wing on JSBSim.")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    _add_simulate(sub)
    _add_script(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; return the exit status."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        return args.handler(args)
    except PlasmaFcsError as exc:
        print(f"plasma-fcs {args.command}: error: {exc}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        print(f"plasma-fcs {args.command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
