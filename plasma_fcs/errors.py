"""Exceptions the package raises on purpose.

``InputError`` is a user's mistake (a parameter out of range, a malformed file): the CLI turns it
into one line on stderr and exit status 2. ``JSBSimError`` is an error that JSBSim logged or
signalled (a model that does not load, an ERROR record); it carries JSBSim's own messages.
``EnvironmentFailure`` is the machine's fault, not the user's (a full disk, a file-size limit, a
worker process or a Dask scheduler lost): one line on stderr and exit status 1.
"""

from __future__ import annotations

import math

__all__ = [
    "check_choice",
    "check_range",
    "EnvironmentFailure",
    "InputError",
    "JSBSimError",
    "PlasmaFcsError",
]


class PlasmaFcsError(Exception):
    """Base class of the package's exceptions."""


class InputError(PlasmaFcsError, ValueError):
    """A parameter or input file that the package cannot accept."""


class JSBSimError(PlasmaFcsError, RuntimeError):
    """JSBSim failed, or logged an error, while loading or running the model."""


class EnvironmentFailure(PlasmaFcsError, RuntimeError):
    """The environment failed the command: no space left, a file-size limit, a lost worker or
    scheduler. Finished work is kept; the message says how to go on."""


def check_range(
    name: str,
    value: float,
    low: float,
    high: float,
    *,
    low_open: bool = False,
    high_open: bool = False,
) -> float:
    """Return ``value`` as a float if it lies in the allowed range, else raise `InputError`.

    Parameters
    ----------
    name : str
        The parameter's name as the user knows it (e.g. ``"--alpha"`` or ``"alpha_deg"``).
    value : float
        The value to check; NaN and infinities are always rejected.
    low, high : float
        Bounds of the allowed range.
    low_open, high_open : bool
        Whether the bound itself is excluded.

    Examples
    --------
    >>> check_range("dt_s", 0.001, 0.0, 0.05, low_open=True)
    0.001
    """
    interval = f"{'(' if low_open else '['}{low:g}, {high:g}{')' if high_open else ']'}"
    # a text or a truth value is not a number, even where float() would read one ("1.14", True):
    # a quoted number in a TOML file is a typing slip to point out, not to guess through
    if isinstance(value, str | bytes | bool):
        raise InputError(f"{name} must be a number in {interval}, got {value!r}")
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} must be a number in {interval}, got {value!r}") from None
    ok = (
        math.isfinite(number)
        and (number > low if low_open else number >= low)
        and (number < high if high_open else number <= high)
    )
    if not ok:
        raise InputError(f"{name} must be in {interval}, got {value!r}")
    return number


def check_choice(name: str, value, choices):
    """Return ``value`` if it is one of ``choices``, else raise `InputError` naming them.

    Parameters
    ----------
    name : str
        The parameter's keyword (e.g. ``"wing"``); the CLI names its flag instead.
    value
        The value to check.
    choices : sequence
        The allowed values, in the order the message lists them.

    Examples
    --------
    >>> check_choice("wing", "ar10", ("ar3", "ar10"))
    'ar10'
    >>> check_choice("wing", "ar7", ("ar3", "ar10"))
    Traceback (most recent call last):
    ...
    plasma_fcs.errors.InputError: wing must be one of ar3, ar10, got 'ar7'
    """
    try:
        known = value in choices
    except TypeError:  # an unhashable value and a set of choices
        known = False
    if not known:
        raise InputError(f"{name} must be one of {', '.join(map(str, choices))}, got {value!r}")
    return value
