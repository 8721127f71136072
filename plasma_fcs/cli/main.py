"""The ``plasma-fcs`` command line: a thin layer over the package.

Every failure prints one line on stderr: exit status 2 for a user's mistake, 1 for an
environment's failure (`plasma_fcs.cli.errors`); nothing is left behind (outputs are written
through `plasma_fcs.outputs.OutputFiles`).
"""

from __future__ import annotations

import argparse
import math
import os
from collections.abc import Sequence

from plasma_fcs import json_out
from plasma_fcs.cli.common import EXIT_OK, _float, _int, _Parser, add_airspeed_flags, add_wing_flag, airspeed_from_flags
from plasma_fcs.cli.gusts import add_gust_command
from plasma_fcs.cli.envelope import add_envelope_commands
from plasma_fcs.cli.free_flight import add_free_flight_commands
from plasma_fcs.cli.studies import add_scheduler_timeout, add_study_commands
from plasma_fcs.errors import InputError

__all__ = ["build_parser", "main"]


def _add_simulate(sub) -> None:
    from plasma_fcs.runs.case import ALPHA_RANGE_DEG, DT_RANGE_S, TARGET_RANGE_DEG

    parser = sub.add_parser(
        "simulate", help="fly one roll with the law in Python, one law evaluation per JSBSim step",
        description="Fly one roll from wings level at rest on the JSBSim roll rig, with the "
                    "paper's bang-bang law in the loop.")
    parser.add_argument("--vehicle", default="rig", choices=("rig", "uav"),
                        help="rig: the wing on its roll rig (default); uav: the plasma UAV in "
                             "6-DOF free flight from level trim at --airspeed (physical dynamics; "
                             "--alpha, --dynamics and --roll-axis do not apply)")
    from plasma_fcs.cli.gusts import add_turbulence_flags
    add_turbulence_flags(parser)
    parser.add_argument("--alpha", type=_float, default=12.0, metavar="DEG",
                        help=f"angle of attack, deg, in [{ALPHA_RANGE_DEG[0]:g}, "
                             f"{ALPHA_RANGE_DEG[1]:g}] (default 12)")
    parser.add_argument("--target", type=_float, default=10.0, metavar="DEG",
                        help=f"target bank angle, deg, in [{TARGET_RANGE_DEG[0]:g}, "
                             f"{TARGET_RANGE_DEG[1]:g}], not 0 (default 10)")
    parser.add_argument("--duration", type=_float, default=None, metavar="S",
                        help="run length, s (default 2 T* + 1 s, long enough to settle)")
    parser.add_argument("--dt", type=_float, default=0.001, metavar="S",
                        help=f"JSBSim step, s, in (0, {DT_RANGE_S[1]:g}] (default 0.001)")
    add_airspeed_flags(parser)
    add_wing_flag(parser)
    _add_dynamics_flags(parser)
    parser.add_argument("--authority-scale", type=_float, default=1.0, metavar="X",
                        help="true plasma moment = X times nominal, X in (0, 1000] (the law still "
                             "assumes nominal; default 1)")
    parser.add_argument("--authority-sine", default=None, metavar="AMP:HZ",
                        help="sinusoidal variation 1 + AMP sin(2 pi HZ t) of the true moment, "
                             "AMP in [0, 1), HZ in [0, 1000]")
    parser.add_argument("--out", default=None, metavar="FILE.csv", help="write the history as CSV")
    parser.add_argument("--plot", default=None, metavar="FILE.png",
                        help="write phi(t) and the phase portrait with the switching curve")
    parser.add_argument("--json", action="store_true", help="print the metrics as one JSON object")
    parser.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    parser.set_defaults(handler=_simulate)


def _add_dynamics_flags(parser) -> None:
    from plasma_fcs.runs.case import DYNAMICS, ROLL_AXES
    from plasma_fcs.laws.bang_bang import LAW_NAMES

    parser.add_argument("--dynamics", default="paper", choices=DYNAMICS,
                        help="paper: phi'' = +-M/I_x, no roll damping (default); physical: strip "
                             "theory with roll damping and plasma lag")
    parser.add_argument("--roll-axis", default="wind", choices=ROLL_AXES,
                        help="roll about the freestream, alpha constant (default), or about the "
                             "body x-axis, alpha trading into sideslip")
    parser.add_argument("--plasma-lag", type=_float, default=None, metavar="S",
                        help="first-order plasma on/off lag, s, in [0, 1] (default 0 for paper "
                             "dynamics, 2c/U = 0.04 s for physical)")
    parser.add_argument("--law", default="paper", choices=LAW_NAMES,
                        help="paper: the paper's bang-bang law (default); damped: time-optimal for "
                             "the damped roll; hold: the paper's law with a hold band; "
                             "compensated: time-optimal for the roll as sampled (delay, lag); "
                             "adaptive: compensated with an online authority estimate")
    parser.add_argument("--sensor-noise", default=None, metavar="PHI_DEG:P_DEG_S",
                        help="Gaussian sensor noise (standard deviations) on phi, deg, in [0, 10], "
                             "and p, deg/s, in [0, 100] (default: none)")
    parser.add_argument("--sensor-delay", type=_float, default=0.0, metavar="S",
                        help="sensor delay, s, in [0, 1], whole steps (default 0)")
    parser.add_argument("--sensor-bits", type=_int, default=0, metavar="N",
                        help="sensor quantisation bits, 0 (none, default) or in [4, 32]")
    parser.add_argument("--sensor-seed", type=_int, default=0, metavar="N",
                        help="seed of the sensor noise, in [0, 2147483647] (default 0)")
    parser.add_argument("--hold-band", type=_float, default=0.05, metavar="DEG",
                        help="half-width of the hold law's band, deg, in (0, 5] (default 0.05)")


def _check_png(name: str, path: str | None) -> None:
    if path is not None and not path.lower().endswith(".png"):
        raise InputError(f"{name} must name a .png file, got {path!r}")


def _simulate(args: argparse.Namespace) -> int:
    from plasma_fcs.runs.case import Case
    from plasma_fcs.outputs import OutputFiles
    from plasma_fcs.runs.simulate import simulate
    from plasma_fcs.cli.gusts import turbulence_from_flags
    turbulence = turbulence_from_flags(args)
    if args.vehicle == "uav":
        if args.roll_axis != "wind":
            raise InputError("--roll-axis applies to --vehicle rig only (free flight rolls freely)")
        if args.wing != "ar3":
            raise InputError("--wing applies to --vehicle rig only (the UAV's wing is the AR-3 "
                             "reading, tools/build_uav.py)")
        from plasma_fcs.runs.simulate_free_flight import free_flight_case, simulate_uav
        case = free_flight_case(_case_from_flags(Case, args))
    else:
        case = _case_from_flags(Case, args)
    _check_png("--plot", args.plot)
    with OutputFiles({"--out": args.out, "--plot": args.plot}) as files:
        result = (simulate_uav(case, verbose=args.verbose, **turbulence)
                  if args.vehicle == "uav" else simulate(case, verbose=args.verbose))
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
            print(f"roll 0 -> {case.target_deg:g} deg in free flight from level trim at "
                  f"{case.airspeed_m_s:g} m/s (alpha {result.history['alpha_deg'].iloc[0]:.3f} "
                  f"deg), dt = {case.dt_s:g} s, plasma lag {case.lag_s:g} s, {case.law} law")
        else:
            print(f"roll 0 -> {case.target_deg:g} deg at alpha = {case.alpha_deg:g} deg, "
                  f"{case.airspeed_m_s:g} m/s, dt = {case.dt_s:g} s, {case.dynamics} dynamics, "
                  f"{case.roll_axis}-axis roll, plasma lag {case.lag_s:g} s, {case.law} law, "
                  f"{case.wing} wing")
        print(f"  plasma scaling {case.plasma_scaling}, "
              f"increment scale g = {result.increment_scale:.4f}")
        print(f"  nominal plasma moment M = {result.nominal_moment_Nm:.4f} N m, "
              f"a = M/I_x = {result.authority_rad_s2:.4f} rad/s^2, "
              f"minimum time of the nominal model {result.minimum_time_s:.4f} s"
              + ("" if result.minimum_time_s == result.minimum_time_linear_s else
                 f" (linear model's closed form {result.minimum_time_linear_s:.4f} s)")
              + ("" if math.isinf(result.roll_time_constant_s) else
                 f", roll-mode time constant {result.roll_time_constant_s:.4f} s"))
        for key, value in metrics.items():
            shown = "n/a" if value is None else (f"{value:.4f}" if isinstance(value, float) else value)
            print(f"  {key:18s} {shown}")
    return EXIT_OK


_FLAG_OF_FIELD = {"alpha_deg": "--alpha", "target_deg": "--target", "dt_s": "--dt",
                  "duration_s": "--duration", "plasma_lag_s": "--plasma-lag",
                  "hold_band_deg": "--hold-band"}


def _authority_from_flags(args: argparse.Namespace):
    from plasma_fcs.runs.authority import Authority

    amplitude, freq = 0.0, 0.0
    if args.authority_sine is not None:
        parts = args.authority_sine.split(":")
        try:
            amplitude, freq = (float(x) for x in parts)
        except ValueError:
            raise InputError(f"--authority-sine must be AMP:HZ, e.g. 0.2:1; got "
                             f"{args.authority_sine!r}") from None
    try:
        return Authority(scale=args.authority_scale, sine_amplitude=amplitude, sine_freq_hz=freq)
    except InputError as exc:
        flag = "--authority-scale" if str(exc).startswith("authority scale") else "--authority-sine"
        raise InputError(f"{flag}: {exc}") from None


def _sensors_from_flags(args: argparse.Namespace):
    from plasma_fcs.runs.sensors import Sensors, parse_noise

    phi, p = (0.0, 0.0) if getattr(args, "sensor_noise", None) is None else parse_noise(
        args.sensor_noise)
    try:
        return Sensors(noise_phi_deg=phi, noise_p_deg_s=p, delay_s=getattr(args, "sensor_delay", 0.0),
                       bits=getattr(args, "sensor_bits", 0), seed=getattr(args, "sensor_seed", 0))
    except InputError as exc:
        raise InputError(str(exc).replace("--seed", "--sensor-seed")) from None


def _case_from_flags(case_type, args: argparse.Namespace):
    """Build a Case from flags, naming the flag (not the field) in any range error."""
    authority = _authority_from_flags(args)
    sensors = _sensors_from_flags(args)
    try:
        return case_type(alpha_deg=args.alpha, target_deg=args.target, dt_s=args.dt,
                         duration_s=args.duration, authority=authority, dynamics=args.dynamics,
                         roll_axis=args.roll_axis, plasma_lag_s=args.plasma_lag, law=args.law,
                         hold_band_deg=args.hold_band, airspeed_m_s=airspeed_from_flags(args),
                         plasma_scaling=args.plasma_scaling, wing=args.wing, sensors=sensors)
    except InputError as exc:
        message = str(exc)
        for field, flag in _FLAG_OF_FIELD.items():
            if message.startswith(field):
                message = flag + message[len(field):]
        raise InputError(message) from None


def _add_script(sub) -> None:
    parser = sub.add_parser(
        "script", help="run a packaged JSBSim script (the XML law, no Python in the loop)",
        description="Run one of the packaged JSBSim <runscript> files at its own dt, exactly as "
                    "the stock jsbsim runner would, and write its CSV output.")
    parser.add_argument("name", metavar="NAME", nargs="?",
                        help="script name, e.g. roll_10deg (see --list)")
    parser.add_argument("--out", default=".", metavar="DIR",
                        help="existing folder for the CSV output (default: the current folder)")
    parser.add_argument("--list", action="store_true", help="list the packaged scripts")
    parser.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    parser.set_defaults(handler=_script)


def _script(args: argparse.Namespace) -> int:
    from pathlib import Path

    from plasma_fcs.vehicles.resources import script_file, script_names
    from plasma_fcs.fdm.scripts import run_script

    if args.list:
        print("\n".join(script_names()))
        return EXIT_OK
    if args.name is None:
        raise InputError(f"NAME is required, one of {', '.join(script_names())}")
    script = script_file(args.name)
    out = Path(args.out)
    if not out.is_dir():
        raise InputError(f"--out must be an existing folder, got {args.out!r}")
    if not os.access(out, os.W_OK):
        raise InputError(f"--out: cannot write to {args.out!r}")
    for path in run_script(script, out, verbose=args.verbose):
        print(path)
    return EXIT_OK


def _categories(category: str) -> tuple[str, ...]:
    """--category: one Category, or all of them."""
    from plasma_fcs.grading.milspec import CATEGORIES

    if category == "all":
        return CATEGORIES
    if category not in CATEGORIES:
        raise InputError(f"--category must be one of {', '.join(CATEGORIES)}, all; got "
                         f"{category!r}")
    return (category,)


def _add_class_flags(parser, category_default: str) -> None:
    """--class, --category and --speed-range: which MIL-F-8785C rows apply."""
    from plasma_fcs.grading.milspec import CATEGORIES, CLASSES

    choices = ", ".join(CATEGORIES) + " or all"
    parser.add_argument("--class", dest="flight_class", default="I", metavar="CLASS",
                        help=f"MIL-F-8785C airplane Class, one of {', '.join(CLASSES)} (default I)")
    parser.add_argument("--category", default=category_default, metavar="CAT",
                        help=f"Flight Phase Category, {choices} (default {category_default})")
    parser.add_argument("--speed-range", default=None, metavar="RANGE",
                        help="Class III (L, M, H) or IV (VL, L, M, H) speed range, Categories A, "
                             "B (default: none; needed by Classes III and IV)")


def _add_check(sub) -> None:
    parser = sub.add_parser(
        "check", help="evaluate a time history against MIL-F-8785C roll criteria",
        description="Evaluate any roll time history (a plasma-fcs history, a JSBSim script CSV, "
                    "your own simulation or flight-test data) with columns time_s, phi_deg, "
                    "p_deg_s, u (and target_deg for the paper's t63) against MIL-F-8785C. The "
                    "held command is the first segment of constant non-zero u.")
    parser.add_argument("--history", default=None, metavar="FILE.csv",
                        help="the time history (required unless --vehicle uav)")
    parser.add_argument("--vehicle", default=None, choices=("uav",),
                        help="instead of a history: trim the plasma UAV at --airspeed and grade "
                             "its linearised modes (Tables VI, VII, VIII, 3.3.1.4) and its roll "
                             "under a held full plasma command in free flight (--category may "
                             "then be all)")
    parser.add_argument("--airspeed", type=_float, default=15.0, metavar="M_S",
                        help="with --vehicle uav: the trim airspeed, m/s (default 15)")
    _add_class_flags(parser, category_default="A")
    parser.add_argument("--json", action="store_true",
                        help="print a JSON list of {criterion, category, value, unit, level, "
                             "beyond_level_3, limits, reference, reason}")
    parser.set_defaults(handler=_check)


def _check(args: argparse.Namespace) -> int:
    import numpy as np

    from plasma_fcs.grading.flying_qualities import evaluate
    from plasma_fcs.grading.history_file import read_history
    from plasma_fcs.grading.milspec import check_class, check_speed_range

    if args.vehicle == "uav":
        if args.history is not None:
            raise InputError("--history and --vehicle uav exclude each other")
        from plasma_fcs.cli.free_flight import check_uav
        return check_uav(args)
    categories = _categories(args.category)
    for category in categories:
        check_class(args.flight_class, category)
    if args.history is None:
        raise InputError("--history FILE.csv is required (or --vehicle uav)")
    check_speed_range(args.flight_class, categories, args.speed_range)
    frame = read_history(args.history)  # local, bounded, only the needed columns
    with np.errstate(all="ignore"):  # crafted data may overflow: the criteria say so, not numpy
        results = {category: evaluate(frame, args.flight_class, category, args.speed_range)
                   for category in categories}
    if args.json:
        print(json_out.dumps([{**c.to_dict(), "category": category}
                              for category, criteria in results.items() for c in criteria]))
        return EXIT_OK
    for category, criteria in results.items():
        print(f"MIL-F-8785C roll criteria, Class {args.flight_class}, Category {category}: "
              f"{args.history}")
        for c in criteria:
            value = "n/a" if c.value is None else f"{c.value:.4g} {c.unit}".strip()
            print(f"  {c.criterion:22s} {value:>12s}  Level {c.level_label:8s} {c.reference}")
            print(f"  {'':22s} {c.reason}")
    return EXIT_OK


def _add_report(sub) -> None:
    parser = sub.add_parser(
        "report", help="the main job: the paper's whole study and a MIL-F-8785C report",
        description="Fly the paper's studies (nominal, Monte Carlo, sweeps, disturbances, command "
                    "series) in parallel, check its claims R1-R5, evaluate MIL-F-8785C roll "
                    "criteria, and write OUT/index.html, OUT/report.md, figures and CSV tables.")
    parser.add_argument("--out", default="report", metavar="DIR",
                        help="output folder (default ./report; created if missing)")
    _add_class_flags(parser, category_default="all")
    parser.add_argument("--runs", type=_int, default=100, metavar="N",
                        help="Monte Carlo runs, and runs per sweep point (default 100)")
    parser.add_argument("--seed", type=_int, default=0, metavar="K",
                        help="seed of the Monte Carlo and the sweep, >= 0 (default 0)")
    parser.add_argument("--workers", type=_int, default=None, metavar="N",
                        help="worker processes (default: all cores)")
    parser.add_argument("--scheduler", default=None, metavar="ADDRESS",
                        help="run the studies on an existing Dask scheduler, e.g. "
                             "tcp://127.0.0.1:8786 (default: local worker processes)")
    add_scheduler_timeout(parser)
    parser.add_argument("--resume", action="store_true",
                        help="reuse the finished runs in OUT/studies")
    parser.add_argument("--force", action="store_true",
                        help="write into a folder that is not empty (only the report's own "
                             "files and study folders are replaced)")
    parser.add_argument("--json", action="store_true",
                        help="print the R1-R5 and MIL-F-8785C tables as one JSON object (and no "
                             "progress on stderr)")
    parser.set_defaults(handler=_report)


def _report(args: argparse.Namespace) -> int:
    from plasma_fcs.execution.campaign import Execution
    from plasma_fcs.grading.milspec import check_class, check_speed_range
    from plasma_fcs.report.data import ReportOptions
    from plasma_fcs.report.build import build_report

    categories = _categories(args.category)
    for category in categories:
        check_class(args.flight_class, category)
    check_speed_range(args.flight_class, categories, args.speed_range)
    options = ReportOptions(flight_class=args.flight_class, categories=tuple(categories),
                            speed_range=args.speed_range, runs=args.runs, seed=args.seed,
                            force=args.force,
                            execution=Execution(workers=args.workers, scheduler=args.scheduler,
                                                resume=args.resume,
                                                progress=False if args.json else None,
                                                scheduler_timeout_s=args.scheduler_timeout))
    summary = build_report(args.out, options)
    if args.json:
        print(json_out.dumps(summary))
    else:
        for row in summary["claims"]:
            print(f"{row['claim']}: {row['holds']:<10s} {row['measured']}")
        for row in summary["milspec"]:
            value = "n/a" if row["value"] is None else f"{row['value']:.4g} {row['unit']}"
            print(f"{row['dynamics']:8s} Class {row['class']} Cat {row['category']} "
                  f"{row['criterion']:22s} {value:>12s}  Level {row['level']}")
        print(f"report written to {args.out}/index.html and {args.out}/report.md")
    return EXIT_OK


def build_parser() -> argparse.ArgumentParser:
    """The ``plasma-fcs`` argument parser."""
    from plasma_fcs.version import VERSION as __version__

    parser = _Parser(prog="plasma-fcs",
                     description="Plasma-actuator roll control of a NACA 0015 wing on JSBSim.")
    parser.add_argument("--version", action="version", version=f"plasma-fcs {__version__}",
                        help="print the version and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    _add_simulate(sub)
    _add_script(sub)
    add_study_commands(sub)
    add_envelope_commands(sub)
    _add_check(sub)
    _add_report(sub)
    add_free_flight_commands(sub)
    add_gust_command(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; return the exit status (`plasma_fcs.cli.errors` says which and why)."""
    from plasma_fcs.cli.errors import exit_unless_stuck, guarded, install_stop_signals

    parser = build_parser()
    args = parser.parse_args(argv)
    # A kill is an interrupt: unwinding removes the reserved temporary outputs (outputs.py).
    install_stop_signals()
    return exit_unless_stuck(guarded(args.command, lambda: args.handler(args)))
