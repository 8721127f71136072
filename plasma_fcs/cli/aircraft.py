"""``--aircraft``: the one flag that chooses a vehicle, and its two old spellings.

``--aircraft NAME`` takes a built-in vehicle's name (`plasma_fcs.vehicles.builtin.NAMES`, as
far as the command flies that kind of vehicle) or an airframe description, a path ending in
``.toml`` (built on the fly and cached by its content, `plasma_fcs.vehicles.resources.vehicle_of`;
``compare`` flies the built-in rigs only and refuses one). The flags of before stay as aliases:

* ``--vehicle rig|uav`` names the kind: ``rig`` the roll rig (plasma_wing, or plasma_wing_ar10
  with ``--wing ar10``), ``uav`` free flight (plasma_uav);
* ``--wing ar3|ar10`` names the rig's reading of the tunnel data: ``ar10`` is plasma_wing_ar10,
  ``ar3`` the reading every other built-in flies (plasma_wing when nothing else is given).

Flags that name different vehicles are refused, in one line naming both (exit status 2). The
parser declares the aliases without defaults so that a flag given can be told from one left out;
`resolve_aircraft` (called once by `plasma_fcs.cli.main` before a command runs) then writes the
chosen vehicle's name into ``args.aircraft`` and its old spellings into ``args.vehicle`` and
``args.wing``, so that a command reads whichever it needs.
"""

from __future__ import annotations

import argparse

from plasma_fcs.errors import InputError
from plasma_fcs.vehicles import builtin
from plasma_fcs.vehicles.resources import vehicle_of
from plasma_fcs.vehicles.vehicle import KINDS, Vehicle

__all__ = [
    "add_aircraft_flag",
    "add_rig_aircraft_flags",
    "add_vehicle_alias",
    "add_wing_alias",
    "resolve_aircraft",
]

#: The kind of vehicle each ``--vehicle`` choice names.
_KIND_OF_ALIAS = {"rig": "rig", "uav": "free_flight"}
#: The attribute where the parser keeps the kinds and the default of this command's --aircraft.
_SPEC = "_aircraft_spec"


def add_aircraft_flag(
    parser: argparse.ArgumentParser,
    *,
    kinds: tuple[str, ...] = KINDS,
    default: Vehicle | None = builtin.DEFAULT,
    help_text: str | None = None,
    jsbsim_aircraft: bool = False,
) -> None:
    """Declare ``--aircraft`` on ``parser``: the built-ins of ``kinds``; ``default`` if none is
    given (None: no vehicle unless a flag names one). ``jsbsim_aircraft``: the command also flies
    any JSBSim aircraft (a name the jsbsim wheel ships, or a folder;
    `plasma_fcs.vehicles.jsbsim_vehicle`)."""
    names = tuple(n for n, v in builtin.BUILTIN.items() if v.kind in kinds)
    said = "" if default is None else f" (default {default.name})"
    more = (
        ", a JSBSim aircraft the jsbsim package ships (c172x, SGS, T38...) or a folder "
        "holding one; docs/jsbsim-aircraft.md"
        if jsbsim_aircraft
        else "; docs/vehicles.md"
    )
    parser.add_argument(
        "--aircraft",
        default=None,
        # no choices: a description or a JSBSim aircraft is a path or a name; `_chosen` checks it
        metavar="NAME|FILE.toml" if not jsbsim_aircraft else "NAME|FILE.toml|FOLDER",
        help=help_text
        or f"the vehicle: {', '.join(names)}{said}, or an airframe description FILE.toml "
        f"(docs/airframes.md){more}",
    )
    parser.add_argument(
        "--plasma",
        dest="plasma_file",
        default=None,
        metavar="FILE.toml",
        help="retrofit the plasma banks of FILE.toml onto the JSBSim aircraft --aircraft names "
        "(a name the jsbsim package ships or a folder; a copy is flown, the aircraft's files "
        "are never touched); refused on a vehicle that has banks of its own; "
        "docs/plasma-retrofit.md",
    )
    parser.set_defaults(
        **{_SPEC: (tuple(kinds), None if default is None else default.name, jsbsim_aircraft)}
    )


def add_vehicle_alias(parser: argparse.ArgumentParser, choices=tuple(_KIND_OF_ALIAS), help_text=""):
    """Declare the old ``--vehicle`` (an alias of ``--aircraft``, no default of its own)."""
    parser.add_argument("--vehicle", default=None, choices=choices, help=help_text)


def add_wing_alias(parser: argparse.ArgumentParser) -> None:
    """Declare the old ``--wing`` (an alias of ``--aircraft``, no default of its own)."""
    parser.add_argument(
        "--wing",
        default=None,
        choices=tuple(builtin.WING_ALIASES),
        help="the old spelling of --aircraft for the rig: ar3, the AR-3 tunnel model's "
        "coefficients as measured, the paper's reading (plasma_wing, default); ar10: "
        "converted to the AR-10 simulation wing by Helmbold's slope (5.16 /rad, roll damping "
        "1.5 times stronger; plasma_wing_ar10)",
    )


def add_rig_aircraft_flags(parser: argparse.ArgumentParser) -> None:
    """``--aircraft`` among the built-in rigs, and its old spelling ``--wing`` (``compare``: the
    plant's minimum time it compares the laws against is the rig's)."""
    add_aircraft_flag(parser, kinds=("rig",))
    add_wing_alias(parser)
    parser.set_defaults(_builtin_only=True)


def _named(
    aircraft: str, kinds: tuple[str, ...], jsbsim_aircraft: bool, toml: bool = True
) -> Vehicle:
    """The vehicle ``--aircraft`` names: a built-in of ``kinds``, or (where the command flies
    them) a JSBSim aircraft; ``toml``: the command also flies descriptions (said in a refusal)."""
    names = tuple(n for n, v in builtin.BUILTIN.items() if v.kind in kinds)
    if aircraft in builtin.BUILTIN or not jsbsim_aircraft:
        if aircraft not in builtin.BUILTIN:
            also = ", or an airframe description FILE.toml (docs/airframes.md)" if toml else ""
            raise InputError(
                f"--aircraft must be one of {', '.join(names)}{also}; got {aircraft!r}"
            )
        return builtin.vehicle(aircraft)
    from plasma_fcs.vehicles.resources import any_vehicle

    return any_vehicle(aircraft)


def _chosen(
    args: argparse.Namespace,
    kinds: tuple[str, ...],
    default: str | None,
    jsbsim_aircraft: bool = False,
) -> Vehicle | None:
    aircraft = getattr(args, "aircraft", None)
    alias = getattr(args, "vehicle", None)
    wing = getattr(args, "wing", None)
    chosen = None
    if aircraft is not None:
        builtin_only = getattr(args, "_builtin_only", False)
        if aircraft.endswith(".toml"):
            if builtin_only:
                raise InputError(
                    f"--aircraft {aircraft}: this command flies the built-in rigs only "
                    "(plasma_wing, plasma_wing_ar10); simulate, the studies, envelope, size, "
                    "check, trim and modes fly a description"
                )
            chosen = vehicle_of(aircraft)
        else:
            # --plasma retrofits onto a JSBSim aircraft, whichever vehicles the command flies
            retrofitting = getattr(args, "plasma_file", None) is not None
            chosen = _named(aircraft, kinds, jsbsim_aircraft or retrofitting, toml=not builtin_only)
    said = f"--aircraft {aircraft}"
    if alias is not None:
        kind = _KIND_OF_ALIAS[alias]
        if chosen is None:
            chosen = builtin.BUILTIN[builtin.VEHICLE_ALIASES[alias]]
            said = f"--vehicle {alias}"
            if wing is not None and kind == "rig":  # --vehicle rig --wing ar10: the AR-10 rig
                chosen = builtin.BUILTIN[builtin.WING_ALIASES[wing]]
        elif chosen.kind != kind:
            flies = "flies on the roll rig" if chosen.kind == "rig" else "flies free"
            means = "is the roll rig" if kind == "rig" else "is free flight"
            raise InputError(
                f"{said} and --vehicle {alias} contradict each other: {chosen.name} {flies}, "
                f"--vehicle {alias} {means}"
            )
    if wing is not None:
        if chosen is None:
            chosen = builtin.BUILTIN[builtin.WING_ALIASES[wing]]
        elif builtin.WING_OF_VEHICLE.get(chosen.name) != wing:
            raise InputError(
                f"{said} and --wing {wing} contradict each other: --wing {wing} is "
                f"{builtin.WING_ALIASES[wing]}, not {chosen.name}"
            )
    if chosen is None:
        if default is None:
            if getattr(args, "plasma_file", None) is not None:
                raise InputError(
                    "--plasma: it retrofits banks onto the JSBSim aircraft --aircraft names, "
                    "and none is named"
                )
            return None
        chosen = builtin.vehicle(default)
    chosen = _retrofitted(args, chosen, said if aircraft is not None else None, kinds)
    if chosen.kind not in kinds:
        raise InputError(
            f"{said}: this command flies {' or '.join(k.replace('_', ' ') for k in kinds)} "
            f"vehicles, and {chosen.name} flies {chosen.kind.replace('_', ' ')}"
        )
    return chosen


def _retrofitted(
    args: argparse.Namespace, chosen: Vehicle, said: str | None, kinds: tuple[str, ...]
) -> Vehicle:
    """``chosen`` with the banks of ``--plasma`` retrofitted (a JSBSim aircraft), or refused
    (a vehicle with banks of its own, or a command that flies no free-flight vehicle: before
    anything is written); ``chosen`` itself without ``--plasma``."""
    path = getattr(args, "plasma_file", None)
    if path is None:
        return chosen
    from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle

    if "free_flight" not in kinds:
        raise InputError(
            f"--plasma {path}: this command flies the roll rig, and a retrofitted aircraft flies "
            "free (simulate, trim, modes, check, qualities, size, envelope, gusts, montecarlo, "
            "sweep, disturbance and series fly one)"
        )

    if not isinstance(chosen, JSBSimVehicle) or chosen.plasma:
        named = f"{said} is" if said else f"the default vehicle, {chosen.name}, is"
        raise InputError(
            f"--plasma {path}: {named} a vehicle with plasma banks of its own (its "
            "description's); --plasma retrofits banks onto a JSBSim aircraft (--aircraft c172x, "
            "or a folder holding one)"
        )
    from plasma_fcs.vehicles.retrofit import retrofit

    try:
        return retrofit(chosen, path).vehicle
    except InputError as error:  # the library's keyword "plasma" is this flag
        words = str(error)
        if words.startswith("plasma: "):
            raise InputError(f"--plasma {path}: {words[len('plasma: ') :]}") from None
        raise


def resolve_aircraft(args: argparse.Namespace) -> Vehicle | None:
    """The vehicle the flags choose (None for a command without ``--aircraft``, or without a
    default vehicle when no flag names one).

    Writes its name into ``args.aircraft`` and its old spellings into ``args.vehicle`` (rig or
    uav) and ``args.wing`` (ar3 or ar10), where the command has those flags, and its reference
    airspeed into ``args.airspeed`` where ``--airspeed`` was left out (the default vehicle's
    on a command that names none).

    Raises
    ------
    InputError
        For flags that name different vehicles, one line naming both flags.

    Examples
    --------
    >>> from plasma_fcs.cli.main import build_parser
    >>> args = build_parser().parse_args(["simulate", "--wing", "ar10"])
    >>> resolve_aircraft(args).name, args.aircraft, args.vehicle
    ('plasma_wing_ar10', 'plasma_wing_ar10', 'rig')
    """
    spec = getattr(args, _SPEC, None)
    chosen = None if spec is None else _chosen(args, *spec)
    if getattr(args, "airspeed", False) is None:  # --airspeed's default is the vehicle's
        args.airspeed = (chosen or builtin.DEFAULT).reference_airspeed_m_s
        args.airspeed_defaulted = True  # a refusal of it must say it was not given
    if chosen is None:
        return None
    # a built-in by its name; a description's or a JSBSim aircraft's vehicle as it is (its
    # JSBSim root is its own), and the record itself in every case
    args.aircraft = chosen.name if builtin.BUILTIN.get(chosen.name) == chosen else chosen
    args.aircraft_vehicle = chosen
    if hasattr(args, "vehicle"):
        args.vehicle = "rig" if chosen.kind == "rig" else "uav"
    if hasattr(args, "wing"):
        args.wing = builtin.WING_OF_VEHICLE.get(chosen.name)
    return chosen
