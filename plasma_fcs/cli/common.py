"""Shared pieces of the command line: the one-line-error parser, number parsing, exit codes,
and the flags' defaults read from the dataclasses that own them (`default_of`)."""

from __future__ import annotations

import argparse
import dataclasses

__all__ = [
    "add_airspeed_flags",
    "airspeed_from_flags",
    "default_of",
    "given",
    "range_text",
    "shown",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "EXIT_USAGE",
]

EXIT_OK = 0
EXIT_USAGE = 2
EXIT_INTERRUPTED = 130


def default_of(cls, name: str):
    """The default of field ``name`` of dataclass ``cls``: a flag's default is said there, once.

    Examples
    --------
    >>> from plasma_fcs.runs.case import Case
    >>> default_of(Case, "alpha_deg")
    12.0
    """
    for f in dataclasses.fields(cls):
        if f.name == name:
            if f.default is not dataclasses.MISSING:
                return f.default
            if f.default_factory is not dataclasses.MISSING:
                return f.default_factory()
            raise ValueError(f"{cls.__name__}.{name} has no default")
    raise ValueError(f"{cls.__name__} has no field {name!r}")


def shown(value) -> str:
    """A default as help shows it: numbers in their shortest form (12, 0.001), sequences
    space-separated.

    >>> shown(12.0), shown((1.0, 30.0)), shown("paper")
    ('12', '1 30', 'paper')
    """
    if isinstance(value, (list, tuple)):
        return " ".join(shown(v) for v in value)
    if isinstance(value, float):
        return f"{value:g}"
    return str(value)


def range_text(values) -> str:
    """Evenly spaced values as the START:STOP:STEP text that
    `plasma_fcs.studies.definitions.parse_range` reads back (one value: itself).

    >>> range_text((4.0, 6.0, 8.0))
    '4:8:2'
    """
    values = tuple(float(v) for v in values)
    if len(values) == 1:
        return f"{values[0]:g}"
    step = round(values[1] - values[0], 10)
    if step <= 0 or any(round(b - a, 10) != step for a, b in zip(values, values[1:], strict=False)):
        raise ValueError(f"not evenly spaced: {values}")
    return f"{values[0]:g}:{values[-1]:g}:{step:g}"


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
        return f"{text} (default: {shown(action.default)})"


#: The attribute of the parsed namespace holding the dests of the flags the user gave.
_GIVEN = "_given_flags"


def given(args: argparse.Namespace, dest: str) -> bool:
    """Whether the user gave the flag stored in ``dest`` (as opposed to leaving its default):
    a flag that does not apply is refused only when given.

    >>> from plasma_fcs.cli.main import build_parser
    >>> args = build_parser().parse_args(["simulate", "--alpha=12"])
    >>> given(args, "alpha"), given(args, "target")
    (True, False)
    """
    return dest in getattr(args, _GIVEN, ())


class _Parser(argparse.ArgumentParser):
    """An argparse parser whose errors are one line (no usage dump) and exit status 2, whose
    help shows every default, and which records the flags given (`given`)."""

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", _DefaultsFormatter)
        super().__init__(*args, **kwargs)

    def parse_known_args(self, args=None, namespace=None):
        self._seen = set()
        namespace, rest = super().parse_known_args(args, namespace)
        setattr(namespace, _GIVEN, frozenset(getattr(namespace, _GIVEN, frozenset()) | self._seen))
        return namespace, rest

    def _get_values(self, action, arg_strings):
        # argparse calls this for every argument on the command line, and never for a default
        if action.option_strings:
            getattr(self, "_seen", set()).add(action.dest)
        return super()._get_values(action, arg_strings)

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
    from plasma_fcs.runs.case import AIRSPEED_RANGE_M_S, PLASMA_SCALINGS, Case

    low, high = AIRSPEED_RANGE_M_S
    parser.add_argument(
        "--airspeed",
        type=_float,
        default=None,  # the vehicle's reference airspeed (cli/aircraft.py)
        metavar="M_S",
        help=f"freestream speed, m/s, in [{low:g}, {high:g}] (default: the aircraft's reference "
        "airspeed)",
    )
    parser.add_argument(
        "--plasma-scaling",
        default=default_of(Case, "plasma_scaling"),
        choices=PLASMA_SCALINGS,
        help="plasma authority against airspeed: cmu scales the increment with "
        "the actuator's momentum coefficient (moment about constant, "
        "default); constant keeps the 15 m/s coefficient (moment ~ U^2)",
    )


def airspeed_from_flags(args) -> float:
    """The --airspeed value, checked with the flag's name in the error."""
    from plasma_fcs.errors import check_range
    from plasma_fcs.runs.case import airspeed_range_m_s

    vehicle = getattr(args, "aircraft_vehicle", None)
    check_range("--airspeed", args.airspeed, *airspeed_range_m_s(vehicle))
    return float(args.airspeed)
