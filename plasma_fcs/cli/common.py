"""Shared pieces of the command line: the one-line-error parser, number parsing, exit codes."""

from __future__ import annotations

import argparse

__all__ = [
    "add_airspeed_flags",
    "airspeed_from_flags",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "EXIT_USAGE",
]

EXIT_OK = 0
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130


class _DefaultsFormatter(argparse.HelpFormatter):
    """Help that shows every flag's default: "(default: X)" unless the text already says it."""

    def _get_help_string(self, action):
        text = action.help or ""
        if (
            "default" in text
            or action.default in (None, False, argparse.SUPPRESS)
            or not action.option_strings
        ):
            return text
        default = (
            " ".join(str(v) for v in action.default)
            if isinstance(action.default, (list, tuple))
            else action.default
        )
        return f"{text} (default: {default})"


class _Parser(argparse.ArgumentParser):
    """An argparse parser whose errors are one line (no usage dump) and exit status 2, and whose
    help shows every default."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _DefaultsFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str):  # noqa: D401 - argparse's signature
        self.exit(EXIT_USAGE, f"{self.prog}: error: {message}\n")


def _float(text: str) -> float:
    """Parse a float; NaN and infinities pass through to the range checks that reject them."""
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None


def _int(text: str) -> int:
    try:
        return int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not an integer: {text!r}") from None


def add_airspeed_flags(parser) -> None:
    """--airspeed and --plasma-scaling: the freestream of a run or of every run of a study."""
    from plasma_fcs.runs.case import AIRSPEED_RANGE_M_S, PLASMA_SCALINGS

    low, high = AIRSPEED_RANGE_M_S
    parser.add_argument(
        "--airspeed",
        type=_float,
        default=None,  # the vehicle's reference airspeed (cli/aircraft.py)
        metavar="M_S",
        help=f"freestream speed, m/s, in [{low:g}, {high:g}] (default 15, the paper's)",
    )
    parser.add_argument(
        "--plasma-scaling",
        default="cmu",
        choices=PLASMA_SCALINGS,
        help="plasma authority against airspeed: cmu scales the increment with "
        "the actuator's momentum coefficient (moment about constant, "
        "default); constant keeps the 15 m/s coefficient (moment ~ U^2)",
    )


def airspeed_from_flags(args) -> float:
    """The --airspeed value, checked with the flag's name in the error."""
    from plasma_fcs.errors import check_range
    from plasma_fcs.runs.case import AIRSPEED_RANGE_M_S

    check_range("--airspeed", args.airspeed, *AIRSPEED_RANGE_M_S)
    return float(args.airspeed)
