"""The flight a study flies, said once: its fields' defaults and their checks are `Case`'s own.

Every study flies `Case`s, and most fix some of a case's fields for all their runs (``alpha_deg``,
``airspeed_m_s``, ``dt_s``, ``dynamics``, ``law``, ``wing``, ...). A study declares each such
field with `flight_field`, whose default is the value that field takes in a default `Case` (so a
default changed in `Case`, or in the default vehicle, changes in every study); `flight` gives the `Case` keywords a study fixes, and
`check_flight` validates them by building the case, with `Case`'s own checks and messages.

Examples
--------
>>> from dataclasses import dataclass
>>> @dataclass(frozen=True)
... class Study:
...     runs: int = 3
...     alpha_deg: float = flight_field("alpha_deg")
...     wing: str = flight_field("wing")
>>> flight(Study(alpha_deg=8.0))
{'alpha_deg': 8.0, 'wing': 'ar3'}
>>> check_flight(Study(wing="ar7"))
Traceback (most recent call last):
...
plasma_fcs.errors.InputError: wing must be one of ar3, ar10, got 'ar7'
"""

from __future__ import annotations

import dataclasses

from plasma_fcs.runs.case import Case

__all__ = ["check_flight", "FLIGHT_FIELDS", "flight", "flight_field"]

#: The `Case` fields a study may fix for all its runs (a run's length and its true authority
#: are the study's own business: drawn, varied or left to the case).
FLIGHT_FIELDS = tuple(
    f.name for f in dataclasses.fields(Case) if f.name not in ("duration_s", "authority")
)
#: The value each field takes in a default `Case`: where `Case` leaves a field to the vehicle
#: (``airspeed_m_s``: its reference airspeed; ``wing``: its reading), the default vehicle's.
_DEFAULT_CASE = Case()
_DEFAULTS = {name: getattr(_DEFAULT_CASE, name) for name in FLIGHT_FIELDS}


def flight_field(name: str, default=dataclasses.MISSING):
    """A study's dataclass field for the `Case` field ``name``, with `Case`'s default (or
    ``default``, where a study flies another one, e.g. the sizing's physical dynamics)."""
    if name not in FLIGHT_FIELDS:
        raise ValueError(f"{name!r} is not a flight field; one of {', '.join(FLIGHT_FIELDS)}")
    return dataclasses.field(default=_DEFAULTS[name] if default is dataclasses.MISSING else default)


def flight(study, **changes) -> dict:
    """The `Case` keywords ``study`` fixes (the flight fields it has), updated with ``changes``."""
    names = {f.name for f in dataclasses.fields(study)}
    values = {name: getattr(study, name) for name in FLIGHT_FIELDS if name in names}
    values.update(changes)
    return values


def check_flight(study, **changes) -> Case:
    """The case of ``study``'s flight (with ``changes``), which validates it; `InputError` names
    the field and its allowed range as `Case` does."""
    return Case(**flight(study, **changes))
