"""``plasma-fcs qualities``: the flying-qualities page of a JSBSim aircraft across airspeeds."""

from __future__ import annotations

import argparse

from plasma_fcs.cli.common import EXIT_OK, _float
from plasma_fcs.errors import InputError

__all__ = ["add_qualities_command"]


def add_qualities_command(sub) -> None:
    """Register ``qualities`` on the CLI's subparsers."""
    from plasma_fcs.cli.aircraft import add_aircraft_flag

    parser = sub.add_parser(
        "qualities",
        help="a JSBSim aircraft's flying qualities across airspeeds: HTML, Markdown, CSV",
        description="Trim a JSBSim aircraft (a name the jsbsim package ships, or a folder) at "
        "each airspeed of a range, linearise it, grade its lateral and longitudinal modes "
        "against MIL-F-8785C per Category, and write a page (HTML and Markdown), its CSVs and "
        "figures (roots, the Dutch roll and CAP charts with their Level regions, Levels "
        "against airspeed) into a folder. docs/jsbsim-aircraft.md",
    )
    add_aircraft_flag(
        parser,
        kinds=("free_flight",),
        default=None,
        jsbsim_aircraft=True,
        help_text="the JSBSim aircraft: a name the jsbsim package ships (c172x, SGS, T38...) or "
        "a folder holding NAME/NAME.xml (required)",
    )
    parser.add_argument(
        "--airspeeds",
        required=True,
        metavar="A:B:S",
        help="true airspeeds, m/s, LOW:HIGH:STEP inclusive (or one speed), at most 60",
    )
    parser.add_argument(
        "--altitude",
        type=_float,
        default=1000.0,
        metavar="M",
        help="altitude above sea level, m, in [0, 30000] (default 1000)",
    )
    parser.add_argument(
        "--class",
        dest="flight_class",
        default=None,
        choices=("I", "II-L", "II-C", "III", "IV"),
        help="MIL-F-8785C Class (default by the aircraft's weight and kind: IV for a fighter or a "
        "turbine with thrust/weight >= 0.45 up to 30000 kg, else I up to 6000 kg, II-L up to "
        "30000 kg, III above; docs/jsbsim-aircraft.md)",
    )
    parser.add_argument(
        "--cross-check",
        action="store_true",
        help="also fit every mode from the nonlinear response at every speed (about ten "
        "seconds of computing per speed instead of a fraction of one)",
    )
    parser.add_argument("--out", required=True, metavar="DIR", help="the page's folder")
    parser.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    parser.set_defaults(handler=_qualities)


def _qualities(args: argparse.Namespace) -> int:
    from plasma_fcs.errors import check_range
    from plasma_fcs.fdm.aircraft import AIRSPEED_RANGE_M_S, ALTITUDE_RANGE_M
    from plasma_fcs.report.qualities import write_qualities
    from plasma_fcs.studies.qualities import parse_airspeeds, qualities
    from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle

    vehicle = getattr(args, "aircraft_vehicle", None)
    if vehicle is None:
        raise InputError("--aircraft is required: a JSBSim aircraft's name or folder")
    if not isinstance(vehicle, JSBSimVehicle):
        raise InputError(
            f"--aircraft: qualities grades JSBSim aircraft; {vehicle.name} is a built-in "
            "(plasma-fcs modes grades it)"
        )
    speeds = parse_airspeeds(args.airspeeds, "--airspeeds")
    for speed in speeds:
        check_range("--airspeeds", speed, *AIRSPEED_RANGE_M_S)
    altitude = check_range("--altitude", args.altitude, *ALTITUDE_RANGE_M)
    result = qualities(
        vehicle,
        speeds,
        altitude,
        flight_class=args.flight_class,
        cross_check=args.cross_check,
        verbose=args.verbose,
    )
    paths = write_qualities(result, args.out)
    trimmed = len(result.trimmed)
    print(
        f"{vehicle.name}: {trimmed} of {len(speeds)} airspeeds trimmed and graded, Class "
        f"{result.flight_class}; page written to {paths['html']} (and .md, .csv, figures)"
    )
    return EXIT_OK
