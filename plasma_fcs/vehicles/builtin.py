"""The built-in vehicles, as values of `Vehicle`, and the lookup by name.

Adding a vehicle touches this one module: write its `Vehicle` value below, add it to `BUILTIN`,
and put its JSBSim files under ``aircraft/<model>/`` (a rig vehicle flies the rig's property
catalogue, a free-flight one the UAV's). Nothing else in the package names an aircraft: the
command line's ``--aircraft`` choices, `plasma_fcs.runs.case.Case`'s ``aircraft`` field, the
door (`plasma_fcs.fdm`) and the model data all read `BUILTIN`.

The reference numbers: the paper's wing is a NACA 0015 of 3 m span and 0.3 m chord, its tunnel
data taken at 15 m/s; the AR-10 reading and the UAV share that wing (aircraft XML,
``<wingspan>`` 9.8425 ft, ``<chord>`` 0.98425 ft).
"""

from __future__ import annotations

from dataclasses import replace

from plasma_fcs.errors import InputError
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "BUILTIN",
    "choose",
    "DEFAULT",
    "NAMES",
    "plasma_uav",
    "plasma_uav_tailless",
    "plasma_wing",
    "plasma_wing_ar10",
    "REFERENCE_AIRSPEED_M_S",
    "VEHICLE_ALIASES",
    "vehicle",
    "WING_ALIASES",
    "WING_OF_VEHICLE",
]

#: The paper's case: its tunnel data were taken at 15 m/s.
REFERENCE_AIRSPEED_M_S = 15.0
#: The paper's wing, m (every built-in flies it).
_SPAN_M = 3.0
_CHORD_M = 0.3

#: The paper's rig: the NACA 0015 wing on its roll rig, the AR-3 tunnel model's coefficients as
#: measured (the paper-faithful reading, the default).
plasma_wing = Vehicle(
    name="plasma_wing",
    model="plasma_wing",
    initial_condition="plasma_wing/rig_wings_level",
    kind="rig",
    reference_airspeed_m_s=REFERENCE_AIRSPEED_M_S,
    span_m=_SPAN_M,
    chord_m=_CHORD_M,
    plasma=True,
    sensors=True,
    tail=False,
    description="the paper's wing on its roll rig, AR-3 tunnel coefficients as measured",
)
#: The same rig with the tunnel data converted to the AR-10 simulation wing by Helmbold's slope
#: (tools/build_aircraft.py); it flies plasma_wing's systems and initial condition.
plasma_wing_ar10 = replace(
    plasma_wing,
    name="plasma_wing_ar10",
    model="plasma_wing_ar10",
    description="the roll rig with the tunnel data converted to AR 10 (Helmbold)",
)
#: The plasma UAV in 6-DOF free flight (tools/build_uav.py): boom, horizontal tail with
#: elevator, vertical tail with rudder; no sensor system.
plasma_uav = Vehicle(
    name="plasma_uav",
    model="plasma_uav",
    initial_condition="plasma_uav/uav_level_15",
    kind="free_flight",
    reference_airspeed_m_s=REFERENCE_AIRSPEED_M_S,
    span_m=_SPAN_M,
    chord_m=_CHORD_M,
    plasma=True,
    sensors=False,
    tail=True,
    description="the plasma UAV in 6-DOF free flight",
)
#: The same UAV with its tail's lateral-directional contribution removed.
plasma_uav_tailless = replace(
    plasma_uav,
    name="plasma_uav_tailless",
    model="plasma_uav_tailless",
    initial_condition="plasma_uav_tailless/uav_level_15",
    tail=False,
    description="the plasma UAV without its tail's lateral-directional part",
)

#: Every built-in vehicle, by name.
BUILTIN = {v.name: v for v in (plasma_wing, plasma_wing_ar10, plasma_uav, plasma_uav_tailless)}
#: Their names, as ``--aircraft`` takes them.
NAMES = tuple(BUILTIN)
#: The default vehicle: the paper's rig.
DEFAULT = plasma_wing
#: The old ``--vehicle`` choices (``rig``, ``uav``) and the vehicle each means.
VEHICLE_ALIASES = {"rig": plasma_wing.name, "uav": plasma_uav.name}
#: The old ``wing`` readings of the tunnel data (``ar3``, ``ar10``) and the vehicle each means.
WING_ALIASES = {"ar3": plasma_wing.name, "ar10": plasma_wing_ar10.name}
#: The wing reading each built-in flies under the old ``wing`` name: ar10 for plasma_wing_ar10,
#: ar3 for the others (the UAVs always carried the default reading's name in a `Case`).
WING_OF_VEHICLE = {name: "ar10" if name == plasma_wing_ar10.name else "ar3" for name in NAMES}


def vehicle(name: str | Vehicle) -> Vehicle:
    """The built-in vehicle called ``name`` (a `Vehicle` is returned as it is).

    Raises
    ------
    InputError
        If there is no such vehicle; the message lists the names.

    Examples
    --------
    >>> vehicle("plasma_uav").kind
    'free_flight'
    >>> vehicle("plasma_wing").span_m
    3.0
    """
    if isinstance(name, Vehicle):
        return name
    try:
        return BUILTIN[name]
    except (KeyError, TypeError):
        raise InputError(f"aircraft must be one of {', '.join(NAMES)}, got {name!r}") from None


def choose(
    aircraft: str | Vehicle | None = None,
    *,
    wing: str | None = None,
    tail: bool | None = None,
    default: Vehicle = DEFAULT,
) -> Vehicle:
    """The vehicle named by ``aircraft`` or by one of its old aliases, refusing a contradiction.

    Parameters
    ----------
    aircraft : str or Vehicle, optional
        A built-in name or a `Vehicle`.
    wing : {"ar3", "ar10"}, optional
        The rig's old spelling: ``"ar3"`` is plasma_wing, ``"ar10"`` plasma_wing_ar10.
    tail : bool, optional
        The free flight's old spelling: True is plasma_uav, False plasma_uav_tailless.
    default : Vehicle
        The vehicle when nothing is given.

    Raises
    ------
    InputError
        For an unknown name, or two spellings that name different vehicles (both keywords named).

    Examples
    --------
    >>> choose(wing="ar10").name
    'plasma_wing_ar10'
    >>> choose("plasma_wing", wing="ar10")
    Traceback (most recent call last):
    ...
    plasma_fcs.errors.InputError: aircraft and wing disagree: aircraft='plasma_wing' is not wing='ar10' (plasma_wing_ar10)
    """
    named = []
    if aircraft is not None:
        named.append(("aircraft", aircraft, vehicle(aircraft)))
    if wing is not None:
        if wing not in WING_ALIASES:
            raise InputError(f"wing must be one of {', '.join(WING_ALIASES)}, got {wing!r}")
        named.append(("wing", wing, BUILTIN[WING_ALIASES[wing]]))
    if tail is not None:
        if not isinstance(tail, bool):
            raise InputError(f"tail must be True or False, got {tail!r}")
        named.append(("tail", tail, plasma_uav if tail else plasma_uav_tailless))
    if not named:
        return default
    first_key, first_value, chosen = named[0]
    for key, value, other in named[1:]:
        # a tail is a capability: any vehicle with (or without) one agrees with tail=True (False);
        # a wing reading agrees with the vehicle that flies it (`WING_OF_VEHICLE`)
        agrees = (
            chosen.tail == value
            if key == "tail"
            else WING_OF_VEHICLE.get(chosen.name) == value
            if key == "wing"
            else other == chosen
        )
        if not agrees:
            if isinstance(first_value, Vehicle):
                first_value = first_value.name
            raise InputError(
                f"{first_key} and {key} disagree: {first_key}={first_value!r} is not "
                f"{key}={value!r} ({other.name})"
            )
    return chosen
