"""The free-flight commands: ``plasma-fcs trim`` and ``plasma-fcs modes`` (the UAV, 6 DOF)."""

from __future__ import annotations

import argparse
import json
import math

from plasma_fcs.cli.common import EXIT_OK, _float, given
from plasma_fcs.cli.criteria import add_criteria_flags, scaling_from_args
from plasma_fcs.errors import InputError

__all__ = ["add_free_flight_commands", "check_uav"]


def _add_airspeed(parser) -> None:
    from plasma_fcs.runs.free_flight import AIRSPEED_RANGE_M_S

    low, high = AIRSPEED_RANGE_M_S
    parser.add_argument(
        "--airspeed",
        type=_float,
        default=None,  # the vehicle's reference airspeed (cli/aircraft.py)
        metavar="M_S",
        help=f"trim airspeed, m/s, in [{low:g}, {high:g}] on the plasma UAVs, any a JSBSim "
        "aircraft trims at (default: the aircraft's reference airspeed)",
    )


def _add_free_flight_aircraft(parser) -> None:
    from plasma_fcs.cli.aircraft import add_aircraft_flag
    from plasma_fcs.vehicles.builtin import plasma_uav

    add_aircraft_flag(parser, kinds=("free_flight",), default=plasma_uav, jsbsim_aircraft=True)
    parser.add_argument(
        "--altitude",
        type=_float,
        default=None,
        metavar="M",
        help="trim altitude above sea level, m, in [0, 30000] (default 100 m for the plasma "
        "UAVs, 1000 m for a JSBSim aircraft)",
    )
    parser.add_argument(
        "--flight-path-deg",
        type=_float,
        default=None,
        metavar="DEG",
        help="flight-path angle of the trim, deg, in [-30, 30] (default 0: level; JSBSim "
        "aircraft with an engine only: a glider's is its glide angle, found by the trim)",
    )


def _span_m(args: argparse.Namespace) -> float:
    """The span of the free-flight vehicle the flags name, m."""
    from plasma_fcs.vehicles.resources import vehicle_of

    return vehicle_of(args.aircraft or "plasma_uav").span_m


def _label(aircraft) -> str:
    """How the output names the vehicle: the plasma UAV as it always did, others by name."""
    name = getattr(aircraft, "name", aircraft)
    return "plasma UAV" if name == "plasma_uav" else name


def _airspeed(value: float, flag: str = "--airspeed") -> float:
    from plasma_fcs.errors import check_range
    from plasma_fcs.runs.free_flight import AIRSPEED_RANGE_M_S

    return check_range(flag, value, *AIRSPEED_RANGE_M_S)


def _given_airspeed(args) -> float:
    """``--airspeed`` checked against the vehicle's own range (the UAVs' 5-40 m/s; a JSBSim
    aircraft with plasma retrofitted, whatever its trim takes: a c172x at 50 m/s was refused);
    where it was left out (the aircraft's reference airspeed), the refusal says so instead of
    quoting a value never typed."""
    from plasma_fcs.errors import check_range
    from plasma_fcs.runs.case import airspeed_range_m_s

    low, high = airspeed_range_m_s(getattr(args, "aircraft_vehicle", None))
    try:
        return check_range("--airspeed", args.airspeed, low, high)
    except InputError:
        if not getattr(args, "airspeed_defaulted", False):
            raise
        raise InputError(
            f"--airspeed must be in [{low:g}, {high:g}] m/s here; left out, it is the "
            f"aircraft's reference airspeed, {args.airspeed:.4g} m/s: give --airspeed"
        ) from None


def _sweep_speeds(text: str) -> list[float]:
    from plasma_fcs.studies.definitions import parse_range

    if len(str(text).split(":")) != 3:
        raise InputError(f"--sweep must be LOW:HIGH:STEP in m/s, e.g. 10:30:2; got {text!r}")
    speeds = list(parse_range(text, "--sweep"))  # the one range parser: bounded, finite
    for v in speeds:
        _airspeed(v, "--sweep")
    return speeds


def add_free_flight_commands(sub) -> None:
    """Register ``trim`` and ``modes`` on the CLI's subparsers."""
    trim = sub.add_parser(
        "trim",
        help="trim the plasma UAV in level flight with JSBSim's FGTrim",
        description="Trim the plasma UAV (aircraft/plasma_uav) in level flight at an airspeed "
        "with JSBSim's own trim (longitudinal: alpha, pitch trim, throttle), and "
        "print alpha, theta, elevator, throttle and the residual accelerations.",
    )
    _add_airspeed(trim)
    _add_free_flight_aircraft(trim)
    trim.add_argument(
        "--sweep",
        default=None,
        metavar="LOW:HIGH:STEP",
        help="trim at every airspeed of the range, m/s; a table (and --plot)",
    )
    trim.add_argument(
        "--plot",
        default=None,
        metavar="FILE.png",
        help="with --sweep: write the trim envelope figure",
    )
    trim.add_argument("--json", action="store_true", help="print the result as JSON")
    trim.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    trim.set_defaults(handler=_trim)
    modes = sub.add_parser(
        "modes",
        help="the plasma UAV's modes from JSBSim's linearisation, cross-checked",
        description="Trim the UAV, linearise it with JSBSim's FGLinearization, and report roll "
        "subsidence, spiral, Dutch roll, short period and phugoid, with the "
        "nonlinear cross-checks (roll: a held-and-released plasma command; Dutch "
        "roll: a rudder doublet) and the MIL-F-8785C Levels, Class I.",
    )
    _add_airspeed(modes)
    _add_free_flight_aircraft(modes)
    modes.add_argument(
        "--class",
        dest="flight_class",
        default=None,
        choices=("I", "II-L", "II-C", "III", "IV"),
        help="MIL-F-8785C Class (default: I for the plasma UAVs; for a JSBSim aircraft by its "
        "weight and kind: IV for a fighter or a turbine with thrust/weight >= 0.45 up to "
        "30000 kg, else I up to 6000 kg, II-L up to 30000 kg, III above; "
        "docs/jsbsim-aircraft.md)",
    )
    add_criteria_flags(modes)
    modes.add_argument("--json", action="store_true", help="print the result as JSON")
    modes.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    modes.set_defaults(handler=_modes)


def _jsbsim(args: argparse.Namespace):
    """The JSBSim aircraft ``--aircraft`` chose, or None for the plasma UAVs (which take no
    flight-path angle and fly at 100 m unless told)."""
    from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle

    vehicle = getattr(args, "aircraft_vehicle", None)
    if isinstance(vehicle, JSBSimVehicle):
        return vehicle
    if args.flight_path_deg not in (None, 0.0):
        raise InputError(
            f"--flight-path-deg: the {_label(args.aircraft)} is trimmed in level flight only "
            "(it applies to JSBSim aircraft)"
        )
    return None


def _uav_altitude(args: argparse.Namespace) -> float:
    from plasma_fcs.errors import check_range

    return 100.0 if args.altitude is None else check_range("--altitude", args.altitude, 0, 30000)


def _trim(args: argparse.Namespace) -> int:
    from plasma_fcs.runs.free_flight import trim_sweep, uav

    vehicle = _jsbsim(args)
    if vehicle is not None:
        from plasma_fcs.cli.jsbsim_aircraft import trim_jsbsim

        return trim_jsbsim(args, vehicle)

    if args.plot is not None and args.sweep is None:
        raise InputError("--plot needs --sweep (it draws the trim envelope)")
    if args.plot is not None and not args.plot.lower().endswith(".png"):
        raise InputError(f"--plot must name a .png file, got {args.plot!r}")
    if args.sweep is None:
        point = uav(
            _airspeed(args.airspeed),
            aircraft=args.aircraft,
            verbose=args.verbose,
            altitude_m=_uav_altitude(args),
        ).trim
        if args.json:
            print(json.dumps(point.to_dict(), allow_nan=False))
            return EXIT_OK
        print(
            f"{_label(args.aircraft)} trimmed in level flight at {point.airspeed_m_s:.3f} m/s (FGTrim):"
        )
        print(
            f"  alpha     {point.alpha_deg:9.4f} deg\n  theta     {point.theta_deg:9.4f} deg\n"
            f"  elevator  {point.elevator_deg:9.4f} deg (+ trailing edge down)\n"
            f"  throttle  {point.throttle:9.4f}\n"
            f"  residuals u-dot {point.udot_m_s2:.2e} m/s^2, w-dot {point.wdot_m_s2:.2e} m/s^2, "
            f"q-dot {point.qdot_rad_s2:.2e} rad/s^2"
        )
        return EXIT_OK
    from plasma_fcs.outputs import OutputFiles

    speeds = _sweep_speeds(args.sweep)
    with OutputFiles({"--plot": args.plot}) as files:
        table = trim_sweep(
            speeds, aircraft=args.aircraft, verbose=args.verbose, altitude_m=_uav_altitude(args)
        )
        if args.plot and not table["trimmed"].any():
            raise InputError(
                f"--plot: no airspeed of --sweep {args.sweep} trims, so there is no envelope to "
                "draw; sweep faster airspeeds (trim without --plot says why each point fails)"
            )
        if args.plot:
            from plasma_fcs.plot.free_flight import plot_trim_envelope
            from plasma_fcs.plot.runs import save_png

            save_png(plot_trim_envelope(table), files.temporary("--plot"))
        files.commit()
    if args.json:
        print(table.to_json(orient="records"))
        return EXIT_OK
    print(
        f"{'V m/s':>6s} {'alpha deg':>10s} {'elev deg':>9s} {'throttle':>9s} "
        f"{'|u-dot|':>9s} {'|w-dot|':>9s} {'|q-dot|':>9s}"
    )
    for row in table.to_dict("records"):
        if row["trimmed"]:
            print(
                f"{row['airspeed_m_s']:6.1f} {row['alpha_deg']:10.3f} {row['elevator_deg']:9.3f} "
                f"{row['throttle']:9.3f} {abs(row['udot_m_s2']):9.1e} "
                f"{abs(row['wdot_m_s2']):9.1e} {abs(row['qdot_rad_s2']):9.1e}"
            )
        else:
            reason = row["reason"].replace("airspeed_m_s", "airspeed")  # no flag: a sweep's point
            print(f"{row['airspeed_m_s']:6.1f}  no trim: {reason}")
    if args.plot:
        print(f"trim envelope figure written to {args.plot}")
    return EXIT_OK


def _modes(args: argparse.Namespace) -> int:
    from plasma_fcs.grading.milspec import CATEGORIES
    from plasma_fcs.runs.free_flight import grade_modes, modes_check

    vehicle = _jsbsim(args)
    if vehicle is not None:
        from plasma_fcs.cli.jsbsim_aircraft import modes_jsbsim

        if args.criteria != "unscaled" or args.reference_span is not None:
            # a JSBSim aircraft is graded as the piloted aircraft it models: the limits as written
            raise InputError(
                "--criteria froude applies to the plasma vehicles; a JSBSim aircraft is graded "
                "against MIL-F-8785C as written (--criteria unscaled)"
            )
        return modes_jsbsim(args, vehicle)
    if args.flight_class is not None and args.flight_class != "I":
        raise InputError("--class: the plasma UAVs are graded as Class I (small, light)")
    scaling = scaling_from_args(args, _span_m(args))
    check = modes_check(
        _airspeed(args.airspeed),
        aircraft=args.aircraft,
        verbose=args.verbose,
        altitude_m=_uav_altitude(args),
    )
    grades = [
        dict(c.to_dict(), category=cat, level=c.level_label)
        for cat in CATEGORIES
        for c in grade_modes(check.linear, "I", cat, scaling)
    ]
    if args.json:
        out = dict(check.to_dict(), milspec=grades, scaling=scaling.to_dict())
        print(json.dumps(out, allow_nan=False))
        return EXIT_OK
    lin, t = check.linear, check.trim
    dr, fit = lin.dutch_roll, check.fitted_dutch_roll
    print(
        f"{_label(args.aircraft)} at {t.airspeed_m_s:.2f} m/s, alpha {t.alpha_deg:.3f} deg "
        "(FGLinearization at the FGTrim state; nonlinear fits in brackets)"
    )
    print(f"  roll subsidence  tau_R = {lin.roll_tau_s:.4f} s  [{check.fitted_roll_tau_s:.4f} s]")
    fitted_t2 = math.log(2) / abs(check.fitted_spiral_root_1_s)
    if math.isfinite(lin.spiral_time_to_double_s):
        print(
            f"  spiral           divergent, time to double {lin.spiral_time_to_double_s:.2f} s "
            f"[{fitted_t2:.2f} s]"
        )
    else:
        print(
            f"  spiral           convergent, time to half {lin.spiral_time_to_half_s:.2f} s "
            f"[{fitted_t2:.2f} s]"
        )
    if dr is not None:
        print(
            f"  Dutch roll       zeta_d = {dr.zeta:.4f} [{fit.zeta:.4f}], omega_nd = "
            f"{dr.omega_rad_s:.4f} [{fit.omega_rad_s:.4f}] rad/s, zeta_d omega_nd = "
            f"{dr.zeta_omega_rad_s:.4f} [{fit.zeta_omega_rad_s:.4f}] rad/s"
        )
    for name, osc in (("short period", lin.short_period), ("phugoid", lin.phugoid)):
        if osc is not None:
            print(f"  {name:16s} zeta = {osc.zeta:.4f}, omega_n = {osc.omega_rad_s:.4f} rad/s")
    print(f"MIL-F-8785C, Class I, {scaling.describe()}:")
    for g in grades:
        value = "n/a" if g["value"] is None else f"{g['value']:.4g} {g['unit']}"
        print(
            f"  Cat {g['category']} {g['criterion']:24s} {value:>14s}  Level {g['level']:8s} "
            f"{g['reference']}"
        )
    return EXIT_OK


def check_uav(args: argparse.Namespace) -> int:
    """``plasma-fcs check --vehicle uav``: the UAV's lateral-directional grading, one Category or
    all of them."""
    from plasma_fcs.grading.milspec import (
        CATEGORIES,
        check_class,
        check_speed_range,
        roll_performance,
    )
    from plasma_fcs.runs.flight_class import vehicle_class
    from plasma_fcs.runs.free_flight import grade_free_flight, uav

    categories = CATEGORIES if args.category == "all" else (args.category,)
    # --class left out: the vehicle's own Class by its weight and kind, as modes, envelope and
    # size grade it (the parser's default I is a history's; a T-38 retrofit is Class IV, the
    # plasma UAVs are I)
    rule = vehicle_class(
        args.aircraft_vehicle, args.flight_class if given(args, "flight_class") else None
    )
    flight_class = rule.flight_class
    for category in categories:
        check_class(flight_class, category)
        # a Class III or IV table without its speed range: refused before the vehicle is flown
        roll_performance(flight_class, category, args.speed_range)
    # given, it is graded (Classes III and IV, Categories A and B) or refused, never ignored
    check_speed_range(flight_class, categories, args.speed_range)
    if args.span is not None:
        raise InputError("--span applies only with --history (the aircraft's span is known)")
    scaling = scaling_from_args(args, _span_m(args))
    vehicle = uav(_given_airspeed(args), aircraft=args.aircraft)
    table = grade_free_flight(
        vehicle, flight_class, categories, scaling, speed_range=args.speed_range
    )
    if args.json:
        print(
            json.dumps(
                [
                    {
                        k: (None if isinstance(v, float) and math.isnan(v) else v)
                        for k, v in row.items()
                    }
                    for row in table.to_dict("records")
                ],
                allow_nan=False,
            )
        )
        return EXIT_OK
    print(
        f"MIL-F-8785C lateral-directional criteria, {rule}, Category "
        f"{', '.join(categories)}: the {_label(args.aircraft)} in free flight at "
        f"{args.airspeed:g} m/s; {scaling.describe()}"
    )
    for row in table.to_dict("records"):
        value = (
            "n/a"
            if row["value"] is None
            or (isinstance(row["value"], float) and math.isnan(row["value"]))
            else f"{row['value']:.4g} {row['unit']}".strip()
        )
        print(
            f"  Cat {row['category']} {row['criterion']:24s} {value:>12s}  Level "
            f"{row['level']:8s} {row['reference']}"
        )
        print(f"  {'':30s} {row['reason']}")
    return EXIT_OK
