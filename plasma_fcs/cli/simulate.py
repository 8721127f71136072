"""The simulate command: one roll, its flags, and the case, authority and sensors they describe."""

from __future__ import annotations

import argparse
import math
import re

from plasma_fcs import json_out
from plasma_fcs.cli.aircraft import add_aircraft_flag, add_vehicle_alias, add_wing_alias
from plasma_fcs.cli.common import (
    EXIT_OK,
    _float,
    _int,
    add_airspeed_flags,
    airspeed_from_flags,
    default_of,
    shown,
)
from plasma_fcs.errors import InputError
from plasma_fcs.grading.bands import ARRIVAL_BAND, SETTLING_BAND

__all__ = []


def _add_simulate(sub) -> None:
    from plasma_fcs.runs.authority import Authority
    from plasma_fcs.runs.case import ALPHA_RANGE_DEG, DT_RANGE_S, TARGET_RANGE_DEG, Case

    alpha, target, dt = (default_of(Case, name) for name in ("alpha_deg", "target_deg", "dt_s"))
    scale = default_of(Authority, "scale")

    parser = sub.add_parser(
        "simulate",
        help="fly one roll with the law in Python, one law evaluation per JSBSim step",
        description="Fly one roll from wings level at rest on the JSBSim roll rig, with the "
        "paper's bang-bang law in the loop.",
    )
    add_aircraft_flag(
        parser,
        help_text="the vehicle: plasma_wing (the paper's rig, default), plasma_wing_ar10 (the "
        "rig, AR-10 reading), plasma_uav or plasma_uav_tailless (6-DOF free flight from level "
        "trim at --airspeed: physical dynamics; --alpha, --dynamics and --roll-axis do not "
        "apply); docs/vehicles.md",
    )
    add_vehicle_alias(
        parser,
        help_text="the old spelling of --aircraft: rig, the wing on its roll rig (default); "
        "uav, the plasma UAV in 6-DOF free flight (plasma_uav)",
    )
    from plasma_fcs.cli.gusts import add_turbulence_flags

    add_turbulence_flags(parser)
    parser.add_argument(
        "--alpha",
        type=_float,
        default=alpha,
        metavar="DEG",
        help=f"angle of attack, deg, in [{ALPHA_RANGE_DEG[0]:g}, "
        f"{ALPHA_RANGE_DEG[1]:g}] (default {alpha:g})",
    )
    parser.add_argument(
        "--target",
        type=_float,
        default=target,
        metavar="DEG",
        help=f"target bank angle, deg, in [{TARGET_RANGE_DEG[0]:g}, "
        f"{TARGET_RANGE_DEG[1]:g}], not 0 but in turbulence (a wings-level hold; "
        f"default {target:g})",
    )
    parser.add_argument(
        "--duration",
        type=_float,
        default=None,
        metavar="S",
        help="run length, s (default 2 T* + 1 s, long enough to settle)",
    )
    parser.add_argument(
        "--dt",
        type=_float,
        default=dt,
        metavar="S",
        help=f"JSBSim step, s, in (0, {DT_RANGE_S[1]:g}] (default {dt:g})",
    )
    add_airspeed_flags(parser)
    add_wing_alias(parser)
    _add_dynamics_flags(parser)
    parser.add_argument(
        "--authority-scale",
        type=_float,
        default=scale,
        metavar="X",
        help="true plasma moment = X times nominal, X in (0, 1000] (the law still "
        f"assumes nominal; default {scale:g})",
    )
    parser.add_argument(
        "--authority-sine",
        default=None,
        metavar="AMP:HZ",
        help="sinusoidal variation 1 + AMP sin(2 pi HZ t) of the true moment, "
        "AMP in [0, 1), HZ in [0, 1000]",
    )
    parser.add_argument(
        "--altitude",
        type=_float,
        default=None,
        metavar="M",
        help="free flight only: the trim's altitude above sea level, m, in [0, 30000] (JSBSim's "
        "standard atmosphere; 30 km is above every aircraft MIL-F-8785C grades; default 100; "
        "the rig's freestream is the tunnel's, so the rig refuses it)",
    )
    parser.add_argument("--out", default=None, metavar="FILE.csv", help="write the history as CSV")
    parser.add_argument(
        "--plot",
        default=None,
        metavar="FILE.png",
        help="write phi(t) and the phase portrait with the switching curve",
    )
    parser.add_argument("--json", action="store_true", help="print the metrics as one JSON object")
    parser.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    parser.set_defaults(handler=_simulate)


def _add_dynamics_flags(parser) -> None:
    from plasma_fcs.laws.bang_bang import LAW_NAMES
    from plasma_fcs.runs.case import DYNAMICS, ROLL_AXES, Case
    from plasma_fcs.runs.sensors import Sensors

    parser.add_argument(
        "--dynamics",
        default=default_of(Case, "dynamics"),
        choices=DYNAMICS,
        help="paper: phi'' = +-M/I_x, no roll damping (default); physical: strip "
        "theory with roll damping and plasma lag",
    )
    parser.add_argument(
        "--roll-axis",
        default=default_of(Case, "roll_axis"),
        choices=ROLL_AXES,
        help="roll about the freestream, alpha constant (default), or about the "
        "body x-axis, alpha trading into sideslip",
    )
    parser.add_argument(
        "--plasma-lag",
        type=_float,
        default=None,
        metavar="S",
        help="first-order plasma on/off lag, s, in [0, 1] (default 0 for paper "
        "dynamics, 2c/U = 0.04 s for physical)",
    )
    parser.add_argument(
        "--law",
        default=default_of(Case, "law"),
        choices=LAW_NAMES,
        help="paper: the paper's bang-bang law (default); damped: time-optimal for "
        "the damped roll; hold: the paper's law with a hold band; "
        "compensated: time-optimal for the roll as sampled (delay, lag); "
        "adaptive: compensated with an online authority estimate",
    )
    parser.add_argument(
        "--sensor-noise",
        default=None,
        metavar="PHI_DEG:P_DEG_S",
        help="Gaussian sensor noise (standard deviations) on phi, deg, in [0, 10], "
        "and p, deg/s, in [0, 100] (default: none)",
    )
    parser.add_argument(
        "--sensor-delay",
        type=_float,
        default=default_of(Sensors, "delay_s"),
        metavar="S",
        help="sensor delay, s, in [0, 1], whole steps "
        f"(default {shown(default_of(Sensors, 'delay_s'))})",
    )
    parser.add_argument(
        "--sensor-bits",
        type=_int,
        default=default_of(Sensors, "bits"),
        metavar="N",
        help="sensor quantisation bits, 0 (none, default) or in [4, 32]",
    )
    parser.add_argument(
        "--sensor-seed",
        type=_int,
        default=default_of(Sensors, "seed"),
        metavar="N",
        help=f"seed of the sensor noise, in [0, 2147483647] (default {default_of(Sensors, 'seed')})",
    )
    parser.add_argument(
        "--hold-band",
        type=_float,
        default=default_of(Case, "hold_band_deg"),
        metavar="DEG",
        help="half-width of the hold law's band, deg, in (0, 5] "
        f"(default {shown(default_of(Case, 'hold_band_deg'))})",
    )


def _check_png(name: str, path: str | None) -> None:
    if path is not None and not path.lower().endswith(".png"):
        raise InputError(f"{name} must name a .png file, got {path!r}")


def _simulate(args: argparse.Namespace) -> int:
    from plasma_fcs.cli.gusts import turbulence_from_flags
    from plasma_fcs.outputs import OutputFiles
    from plasma_fcs.runs.case import Case
    from plasma_fcs.runs.simulate import simulate

    turbulence = turbulence_from_flags(args)
    if args.vehicle == "uav" and turbulence["turbulence"].active and args.target == 0:
        return _simulate_hold(args, turbulence)
    if args.vehicle == "uav":
        if args.roll_axis != "wind":
            raise InputError("--roll-axis applies to --vehicle rig only (free flight rolls freely)")
        from plasma_fcs.runs.simulate_free_flight import free_flight_case, simulate_uav

        case = free_flight_case(_case_from_flags(Case, args))
        altitude = {} if args.altitude is None else {"altitude_m": _altitude(args)}
    else:
        case = _case_from_flags(Case, args)
    from plasma_fcs.cli.applies import check_simulate

    check_simulate(args, turbulence["turbulence"].active)  # after the ranges: those come first
    _check_png("--plot", args.plot)
    with OutputFiles({"--out": args.out, "--plot": args.plot}) as files:
        result = (
            simulate_uav(case, verbose=args.verbose, **turbulence, **altitude)
            if args.vehicle == "uav"
            else simulate(case, verbose=args.verbose)
        )
        if args.out:
            result.history.to_csv(files.temporary("--out"), index=False)
        if args.plot:
            from plasma_fcs.plot.runs import plot_nominal, save_png

            save_png(plot_nominal(result), files.temporary("--plot"))
        files.commit()
    metrics = result.metrics.to_dict()
    if args.json:
        print(json_out.dumps(metrics))
    else:
        if args.vehicle == "uav":
            print(
                f"roll 0 -> {case.target_deg:g} deg in free flight from level trim at "
                f"{case.airspeed_m_s:g} m/s, {result.history['altitude_m'].iloc[0]:.0f} m (alpha {result.history['alpha_deg'].iloc[0]:.3f} "
                f"deg), dt = {case.dt_s:g} s, plasma lag {case.lag_s:g} s, {case.law} law"
            )
            _say_no_inner_loops(case, turbulence["turbulence"])
        else:
            print(
                f"roll 0 -> {case.target_deg:g} deg at alpha = {case.alpha_deg:g} deg, "
                f"{case.airspeed_m_s:g} m/s, dt = {case.dt_s:g} s, {case.dynamics} dynamics, "
                f"{case.roll_axis}-axis roll, plasma lag {case.lag_s:g} s, {case.law} law, "
                f"{case.wing} wing"
            )
        print(
            f"  plasma scaling {case.plasma_scaling}, "
            f"increment scale g = {result.increment_scale:.4f}"
        )
        print(
            f"  nominal plasma moment M = {result.nominal_moment_Nm:.4f} N m, "
            f"a = M/I_x = {result.authority_rad_s2:.4f} rad/s^2, "
            f"minimum time of the nominal model {result.minimum_time_s:.4f} s"
            + (
                ""
                # free flight has no linear closed form (nan): nothing to set beside it
                if result.minimum_time_s == result.minimum_time_linear_s
                or math.isnan(result.minimum_time_linear_s)
                else f" (linear model's closed form {result.minimum_time_linear_s:.4f} s)"
            )
            + (
                ""
                if math.isinf(result.roll_time_constant_s)
                else f", roll-mode time constant {result.roll_time_constant_s:.4f} s"
            )
        )
        for key, value in metrics.items():
            shown = (
                "n/a" if value is None else (f"{value:.4f}" if isinstance(value, float) else value)
            )
            note = _METRIC_NOTES.get(key)
            print(f"  {key:18s} {shown}" + (f"  ({note})" if note else ""))
    return EXIT_OK


#: Flags a hold at 0 deg in turbulence does not read: it flies the gust study's run
#: (`plasma_fcs.runs.gusts.GustCase`), the plasma UAV with its default plasma lag and the law's
#: default band, at the nominal authority.
_NOT_IN_A_HOLD = (
    "authority_scale",
    "authority_sine",
    "plasma_lag",
    "hold_band",
    "sensor_seed",
    "altitude",
)


def _altitude(args: argparse.Namespace) -> float:
    """``--altitude``, range-checked (`plasma_fcs.runs.simulate_free_flight.ALTITUDE_RANGE_M`)."""
    from plasma_fcs.errors import check_range
    from plasma_fcs.runs.simulate_free_flight import ALTITUDE_RANGE_M

    return check_range("--altitude", args.altitude, *ALTITUDE_RANGE_M)


def _simulate_hold(args: argparse.Namespace, turbulence: dict) -> int:
    """``simulate --vehicle uav --turbulence LEVEL --target 0``: a wings-level hold in
    turbulence (not a roll: there is nothing to roll to), graded by the hold's metrics (RMS and
    peak bank error, over the whole run: no lead-in is left out)."""
    import dataclasses

    import pandas as pd

    from plasma_fcs.cli.applies import check_simulate
    from plasma_fcs.cli.common import given
    from plasma_fcs.outputs import OutputFiles
    from plasma_fcs.runs.gusts import GustCase, fly_gust

    check_simulate(args, True)
    if args.aircraft != "plasma_uav":
        raise InputError(
            f"--target 0 (a hold in turbulence) flies the plasma UAV only, not {getattr(args.aircraft, 'name', args.aircraft)}"
        )
    for dest in _NOT_IN_A_HOLD:
        if given(args, dest):
            flag = "--" + dest.replace("_", "-")
            raise InputError(f"{flag} does not apply to a hold at --target 0 in turbulence")
    if args.plot is not None:
        raise InputError("--plot draws a roll; a hold at --target 0 has none (use --out)")
    duration = 60.0 if args.duration is None else args.duration
    try:
        case = GustCase(
            turbulence=turbulence["turbulence"],
            seed=turbulence["seed"],
            target_deg=0.0,
            control=args.law,
            window_s=duration,
            dt_s=args.dt,
            airspeed_m_s=airspeed_from_flags(args),
            coordination=turbulence["coordination"],
            lead_in_s=0.0,
        )
    except InputError as exc:
        raise InputError(str(exc).replace("window_s", "--duration")) from None
    with OutputFiles({"--out": args.out}) as files:
        run = fly_gust(case)
        if args.out:
            pd.DataFrame(run.columns).to_csv(files.temporary("--out"), index=False)
        files.commit()
    metrics = dataclasses.asdict(run.metrics)
    if args.json:
        print(json_out.dumps(metrics))
        return EXIT_OK
    print(
        f"wings-level hold in {case.turbulence.name} turbulence (gust field {case.seed}) for "
        f"{duration:g} s, free flight from level trim at {case.airspeed_m_s:g} m/s, "
        f"dt = {case.dt_s:g} s, {case.control} law"
    )
    for key, value in metrics.items():
        print(f"  {key:20s} {value:.4f}" if isinstance(value, float) else f"  {key:20s} {value}")
    return EXIT_OK


def _say_no_inner_loops(case, turbulence) -> None:
    """In turbulence, say when no inner loops held the pitch and airspeed (a retrofit)."""
    from plasma_fcs.runs.gusts import NO_INNER_LOOPS
    from plasma_fcs.runs.simulate_free_flight import free_flight_vehicle

    if turbulence.active and not free_flight_vehicle(case).flies_uav_inner_loops:
        print(f"  in {turbulence.name} turbulence with {NO_INNER_LOOPS}")


#: The two times whose bands differ, said beside them: settling can come before arrival.
_METRIC_NOTES = {
    "arrival_time_s": f"first within {ARRIVAL_BAND * 100:g} % of the commanded change",
    "settling_time_s": f"within {SETTLING_BAND * 100:g} % of it from then on",
}


_FLAG_OF_FIELD = {
    "alpha_deg": "--alpha",
    "target_deg": "--target",
    "dt_s": "--dt",
    "duration_s": "--duration",
    "plasma_lag_s": "--plasma-lag",
    "hold_band_deg": "--hold-band",
}


def _authority_from_flags(args: argparse.Namespace):
    from plasma_fcs.runs.authority import Authority

    amplitude, freq = 0.0, 0.0
    if args.authority_sine is not None:
        parts = args.authority_sine.split(":")
        try:
            amplitude, freq = (float(x) for x in parts)
        except ValueError:
            raise InputError(
                f"--authority-sine must be AMP:HZ, e.g. 0.2:1; got {args.authority_sine!r}"
            ) from None
    try:
        return Authority(scale=args.authority_scale, sine_amplitude=amplitude, sine_freq_hz=freq)
    except InputError as exc:
        flag = "--authority-scale" if str(exc).startswith("authority scale") else "--authority-sine"
        raise InputError(f"{flag}: {exc}") from None


def _sensors_from_flags(args: argparse.Namespace):
    from plasma_fcs.runs.sensors import Sensors, parse_noise

    phi, p = (
        (0.0, 0.0)
        if getattr(args, "sensor_noise", None) is None
        else parse_noise(args.sensor_noise)
    )
    try:
        sensors = Sensors(
            noise_phi_deg=phi,
            noise_p_deg_s=p,
            delay_s=getattr(args, "sensor_delay", 0.0),
            bits=getattr(args, "sensor_bits", 0),
            seed=getattr(args, "sensor_seed", 0),
        )
    except InputError as exc:
        raise InputError(re.sub(r"^seed\b", "--sensor-seed", str(exc))) from None
    from plasma_fcs.cli.applies import check_sensor_seed

    check_sensor_seed(args, sensors)
    return sensors


def _case_from_flags(case_type, args: argparse.Namespace):
    """Build a Case from flags, naming the flag (not the field) in any range error."""
    authority = _authority_from_flags(args)
    sensors = _sensors_from_flags(args)
    try:
        return case_type(
            alpha_deg=args.alpha,
            target_deg=args.target,
            dt_s=args.dt,
            duration_s=args.duration,
            authority=authority,
            dynamics=args.dynamics,
            roll_axis=args.roll_axis,
            plasma_lag_s=args.plasma_lag,
            law=args.law,
            hold_band_deg=args.hold_band,
            airspeed_m_s=airspeed_from_flags(args),
            plasma_scaling=args.plasma_scaling,
            aircraft=args.aircraft,
            sensors=sensors,
        )
    except InputError as exc:
        message = str(exc)
        for field, flag in _FLAG_OF_FIELD.items():
            if message.startswith(field):
                message = flag + message[len(field) :]
        raise InputError(message) from None
