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
from plasma_fcs.vehicles.builtin import BUILTIN, WING_ALIASES, WING_OF_VEHICLE, choose
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "check_flight",
    "FLIGHT_FIELDS",
    "flight",
    "flight_field",
    "rig_vehicle",
    "settle_vehicle",
    "vehicle_parameters",
]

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


def settle_vehicle(study) -> Vehicle:
    """Put ``study``'s ``aircraft`` and ``wing`` into one spelling, as `Case` does (a built-in's
    name and its reading; a description's or a JSBSim aircraft's `Vehicle` and no reading), and
    return the vehicle. `InputError` if the two name different vehicles."""
    chosen = choose(study.aircraft, wing=study.wing)
    builtin = BUILTIN.get(chosen.name) == chosen
    object.__setattr__(study, "aircraft", chosen.name if builtin else chosen)
    object.__setattr__(study, "wing", WING_OF_VEHICLE.get(chosen.name) if builtin else None)
    return chosen


def vehicle_parameters(values: dict, study) -> dict:
    """``values`` (a study's fields as plain values, ``dataclasses.asdict``) with its vehicle
    JSON-able: a `Vehicle`'s whole record; a built-in rig its wing reading names, left out (said
    by ``wing`` alone, as in the manifests from before the studies flew any vehicle, which then
    still resume)."""
    values = dict(values)
    aircraft = getattr(study, "aircraft", None)
    if isinstance(aircraft, Vehicle):
        values["aircraft"] = aircraft.to_dict()
    elif aircraft is not None and aircraft == WING_ALIASES.get(study.wing):
        values.pop("aircraft", None)
    return values


def rig_vehicle(vehicle: Vehicle) -> Vehicle:
    """``vehicle``, refused unless it is a rig with plasma banks (the envelope and sizing on the
    rig; a free-flight vehicle has its own, `plasma_fcs.studies.envelope_free_flight`)."""
    vehicle.check_supports("plasma", "aircraft")
    if vehicle.kind != "rig":
        vehicle.refuse(
            "aircraft",
            "flies free: its envelope and sizing are trimmed at each airspeed "
            "(plasma_fcs.studies.envelope_free_flight)",
        )
    return vehicle
