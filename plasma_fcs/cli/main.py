"""The ``plasma-fcs`` command line: a thin layer over the package.

Every failure prints one line on stderr: exit status 2 for a user's mistake, 1 for an
environment's failure (`plasma_fcs.cli.errors`); nothing is left behind (outputs are written
through `plasma_fcs.outputs.OutputFiles`).
"""

from __future__ import annotations

import argparse
import atexit
import gc
import os
import sys
from collections.abc import Sequence

from plasma_fcs import json_out
from plasma_fcs.cli.build_aircraft import add_build_aircraft_command
from plasma_fcs.cli.common import (
    EXIT_OK,
    _float,
    _int,
    _Parser,
    given,
)
from plasma_fcs.cli.envelope import add_envelope_commands
from plasma_fcs.cli.free_flight import add_free_flight_commands
from plasma_fcs.cli.gusts import add_gust_command
from plasma_fcs.cli.qualities import add_qualities_command
from plasma_fcs.cli.simulate import _add_simulate
from plasma_fcs.cli.studies import add_scheduler_timeout, add_study_commands
from plasma_fcs.errors import InputError, check_choice

__all__ = ["build_parser", "main", "report_lines"]


def _add_script(sub) -> None:
    parser = sub.add_parser(
        "script",
        help="run a packaged JSBSim script (the XML law, no Python in the loop)",
        description="Run one of the packaged JSBSim <runscript> files at its own dt, exactly as "
        "the stock jsbsim runner would, and write its CSV output.",
    )
    parser.add_argument(
        "name", metavar="NAME", nargs="?", help="script name, e.g. roll_10deg (see --list)"
    )
    parser.add_argument(
        "--out",
        default=".",
        metavar="DIR",
        help="existing folder for the CSV output (default: the current folder)",
    )
    parser.add_argument("--list", action="store_true", help="list the packaged scripts")
    parser.add_argument("--verbose", action="store_true", help="show JSBSim's own console output")
    parser.set_defaults(handler=_script)


def _script(args: argparse.Namespace) -> int:
    from pathlib import Path

    from plasma_fcs.fdm.scripts import run_script
    from plasma_fcs.vehicles.resources import script_file, script_names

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
    return (check_choice("--category", category, (*CATEGORIES, "all")),)


def _add_class_flags(parser, category_default: str, vehicle_class: bool = False) -> None:
    """--class, --category and --speed-range: which MIL-F-8785C rows apply (``vehicle_class``:
    the command also grades a free-flight vehicle, whose Class left out is its own)."""
    from plasma_fcs.grading.milspec import CATEGORIES, CLASSES

    choices = ", ".join(CATEGORIES) + " or all"
    own = "; a free-flight vehicle's by its weight and kind" if vehicle_class else ""
    parser.add_argument(
        "--class",
        dest="flight_class",
        default="I",
        metavar="CLASS",
        help=f"MIL-F-8785C airplane Class, one of {', '.join(CLASSES)} (default I{own})",
    )
    parser.add_argument(
        "--category",
        default=category_default,
        metavar="CAT",
        help=f"Flight Phase Category, {choices} (default {category_default})",
    )
    parser.add_argument(
        "--speed-range",
        default=None,
        metavar="RANGE",
        help="Class III (L, M, H) or IV (VL, L, M, H) speed range, Categories A, "
        "B (default: none; needed by Classes III and IV)",
    )


def _add_check(sub) -> None:
    parser = sub.add_parser(
        "check",
        help="evaluate a time history against MIL-F-8785C roll criteria",
        description="Evaluate any roll time history (a plasma-fcs history, a JSBSim script CSV, "
        "your own simulation or flight-test data) with columns time_s, phi_deg, "
        "p_deg_s, u (and target_deg for the paper's t63) against MIL-F-8785C. The "
        "held command is the first segment of constant non-zero u.",
    )
    parser.add_argument(
        "--history",
        default=None,
        metavar="FILE.csv",
        help="the time history (required unless --vehicle uav)",
    )
    from plasma_fcs.cli.aircraft import add_aircraft_flag

    add_aircraft_flag(
        parser,
        kinds=("free_flight",),
        default=None,
        help_text="instead of a history: grade this free-flight vehicle (plasma_uav or "
        "plasma_uav_tailless) as --vehicle uav does",
    )
    parser.add_argument(
        "--vehicle",
        default=None,
        choices=("uav",),
        help="instead of a history: trim the plasma UAV at --airspeed and grade "
        "its linearised modes (Tables VI, VII, VIII, 3.3.1.4) and its roll "
        "under a held full plasma command in free flight (--category may "
        "then be all)",
    )
    parser.add_argument(
        "--airspeed",
        type=_float,
        default=None,  # the vehicle's reference airspeed (cli/aircraft.py)
        metavar="M_S",
        help="with a free-flight aircraft: the trim airspeed, m/s (default: its reference airspeed)",
    )
    _add_class_flags(parser, category_default="A", vehicle_class=True)
    from plasma_fcs.cli.criteria import add_criteria_flags

    add_criteria_flags(parser, span_flag=True)
    parser.add_argument(
        "--json",
        action="store_true",
        help="print a JSON list of {criterion, category, value, unit, level, "
        "beyond_level_3, limits, reference, reason, scaling}",
    )
    parser.set_defaults(handler=_check)


def _check(args: argparse.Namespace) -> int:
    import numpy as np

    from plasma_fcs.grading.flying_qualities import evaluate
    from plasma_fcs.grading.history_file import read_history, validate_history
    from plasma_fcs.grading.milspec import check_class, check_speed_range

    if args.vehicle == "uav":
        if args.history is not None:
            # the flag the user gave: --aircraft sets args.vehicle too (resolve_aircraft)
            flag = "--vehicle uav" if given(args, "vehicle") else "--aircraft"
            name = args.aircraft_vehicle.name  # resolve_aircraft's, for either flag
            raise InputError(
                f"--history and {flag} exclude each other (a history is graded as it is; the "
                f"vehicle {name!r} would be trimmed and flown)"
            )
        from plasma_fcs.cli.free_flight import check_uav

        return check_uav(args)
    categories = _categories(args.category)
    for category in categories:
        check_class(args.flight_class, category)
    if args.history is None:
        raise InputError("--history FILE.csv is required (or --vehicle uav)")
    check_speed_range(args.flight_class, categories, args.speed_range)
    from plasma_fcs.cli.criteria import scaling_from_args

    scaling = scaling_from_args(args)
    frame = read_history(args.history, "--history")  # local, bounded, only the needed columns
    frame = validate_history(frame, f"--history {args.history!r}")  # the file in any refusal
    with np.errstate(all="ignore"):  # crafted data may overflow: the criteria say so, not numpy
        results = {
            category: evaluate(frame, args.flight_class, category, args.speed_range, scaling)
            for category in categories
        }
    if args.json:
        print(
            json_out.dumps(
                [
                    {**c.to_dict(), "category": category, "scaling": scaling.to_dict()}
                    for category, criteria in results.items()
                    for c in criteria
                ]
            )
        )
        return EXIT_OK
    for category, criteria in results.items():
        print(
            f"MIL-F-8785C roll criteria, Class {args.flight_class}, Category {category}: "
            f"{args.history}; {scaling.describe()}"
        )
        for c in criteria:
            value = "n/a" if c.value is None else f"{c.value:.4g} {c.unit}".strip()
            print(f"  {c.criterion:22s} {value:>12s}  Level {c.level_label:8s} {c.reference}")
            print(f"  {'':22s} {c.reason}")
    return EXIT_OK


def _add_report(sub) -> None:
    from plasma_fcs.studies.sizes import (
        DEFAULT_GUST_SEEDS,
        DEFAULT_RUNS,
        DEFAULT_SCENARIO_RUNS,
        DEFAULT_SWEEP_RUNS,
        FULL_GUST_SEEDS,
        FULL_RUNS,
    )

    parser = sub.add_parser(
        "report",
        help="the main job: the paper's whole study and a MIL-F-8785C report",
        description="Fly the paper's studies (nominal, Monte Carlo, sweeps, disturbances, command "
        "series) in parallel, check its claims R1-R5 and evaluate the MIL-F-8785C roll "
        "criteria for the paper's and the physical dynamics; then go beyond the paper: the "
        "physical dynamics (roll damping, plasma lag), the laws compared on them and on the "
        "same cases (compensated and adaptive laws), the airspeed scaling and the wing's "
        "aspect ratio, the flying-qualities envelope and the plasma sizing, and the plasma "
        "UAV in free flight (trim, modes, Levels) and in turbulence. Write OUT/index.html, "
        "OUT/report.md, figures and CSV tables.",
    )
    parser.add_argument(
        "--out",
        default="report",
        metavar="DIR",
        help="output folder (default ./report; created if missing)",
    )
    _add_class_flags(parser, category_default="all")
    parser.add_argument(
        "--runs",
        type=_int,
        default=None,
        metavar="N",
        help=f"Monte Carlo runs, runs per sweep point and per law scenario, all three (default "
        f"{DEFAULT_RUNS}, {DEFAULT_SWEEP_RUNS} and {DEFAULT_SCENARIO_RUNS}; {FULL_RUNS} each "
        "with --full)",
    )
    parser.add_argument(
        "--gust-seeds",
        type=_int,
        default=None,
        metavar="K",
        help=f"gust fields per point of the turbulence section (default {DEFAULT_GUST_SEEDS}; "
        f"{FULL_GUST_SEEDS} with --full)",
    )
    parser.add_argument(
        "--full",
        action="store_true",
        help=f"the full sizes: {FULL_RUNS} runs and {FULL_GUST_SEEDS} gust fields, for what --runs "
        "and --gust-seeds leave unset, and every gust intensity and the whole W20 grid "
        "(docs/report-sizes.md)",
    )
    parser.add_argument(
        "--seed",
        type=_int,
        default=0,
        metavar="K",
        help="seed of the Monte Carlo and the sweep, >= 0 (default 0)",
    )
    parser.add_argument(
        "--workers",
        type=_int,
        default=None,
        metavar="N",
        help="worker processes (default: all cores)",
    )
    parser.add_argument(
        "--scheduler",
        default=None,
        metavar="ADDRESS",
        help="run the studies on an existing Dask scheduler, e.g. "
        "tcp://127.0.0.1:8786 (default: local worker processes)",
    )
    add_scheduler_timeout(parser)
    parser.add_argument(
        "--resume", action="store_true", help="reuse the finished runs in OUT/studies"
    )
    parser.add_argument(
        "--force",
        action="store_true",
        help="write into a folder that is not empty (only the report's own "
        "files and study folders are replaced)",
    )
    parser.add_argument(
        "--json",
        action="store_true",
        help="print the R1-R5 and MIL-F-8785C tables as one JSON object (and no "
        "progress on stderr)",
    )
    parser.add_argument(
        "--criteria",
        default="unscaled",
        choices=("unscaled", "froude"),
        help="which criteria the verdicts use: MIL-F-8785C as written (unscaled, default) or "
        "Froude-scaled to the 3 m wing; the tables show both columns",
    )
    parser.add_argument(
        "--reference-span",
        type=_float,
        default=None,
        metavar="M",
        help="span of the Froude reference airplane, m, for the froude column "
        "(default 11, a Cessna 172)",
    )
    parser.set_defaults(handler=_report)


def _report(args: argparse.Namespace) -> int:
    from plasma_fcs.execution.campaign import Execution
    from plasma_fcs.grading.milspec import check_class, check_speed_range
    from plasma_fcs.report.build import build_report
    from plasma_fcs.report.data import ReportOptions

    categories = _categories(args.category)
    for category in categories:
        check_class(args.flight_class, category)
    check_speed_range(args.flight_class, categories, args.speed_range)
    options = ReportOptions(
        flight_class=args.flight_class,
        categories=tuple(categories),
        speed_range=args.speed_range,
        runs=args.runs,
        gust_seeds=args.gust_seeds,
        full=args.full,
        seed=args.seed,
        force=args.force,
        criteria=args.criteria,
        **({} if args.reference_span is None else {"reference_span_m": args.reference_span}),
        execution=Execution(
            workers=args.workers,
            scheduler=args.scheduler,
            resume=args.resume,
            progress=False if args.json else None,
            scheduler_timeout_s=args.scheduler_timeout,
        ),
    )
    summary = build_report(args.out, options)
    if args.json:
        print(json_out.dumps(summary))
    else:
        print("\n".join(report_lines(summary, args.out)))
    return EXIT_OK


def report_lines(summary: dict, out: str) -> list[str]:
    """What ``plasma-fcs report`` prints: the claims, each MIL-F-8785C criterion in the page's
    own words (`plasma_fcs.report.tables.milspec_cell`), and where the report was written."""
    from plasma_fcs.report.tables import milspec_cell

    lines = [f"{row['claim']}: {row['holds']:<10s} {row['measured']}" for row in summary["claims"]]
    lines += [
        f"{row['dynamics']:8s} Class {row['class']} Cat {row['category']} "
        f"{row['criterion']:22s} {milspec_cell(row)}"
        for row in summary["milspec"]
    ]
    lines.append(f"report written to {out}/index.html and {out}/report.md")
    return lines


#: The commands each builder registers. Only the command being run has its parser built: a
#: builder imports its command's modules (the studies', with pandas and JSBSim: about a second of
#: every refusal's start), and one command's flags never need another's. ``--help``, a leading
#: option and an unknown command build them all (tests/test_cli.py checks this table against what
#: the builders register).
_BUILDERS = (
    (("simulate",), _add_simulate),
    (("script",), _add_script),
    (("montecarlo", "sweep", "disturbance", "series", "compare"), add_study_commands),
    (("envelope", "size"), add_envelope_commands),
    (("check",), _add_check),
    (("report",), _add_report),
    (("trim", "modes"), add_free_flight_commands),
    (("gusts",), add_gust_command),
    (("qualities",), add_qualities_command),
    (("build-aircraft",), add_build_aircraft_command),
)
COMMANDS = tuple(name for names, _ in _BUILDERS for name in names)


def build_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The ``plasma-fcs`` argument parser: every command's, or with ``command`` that one's in
    full and the others' names alone (a command line that runs ``command`` parses the same)."""
    from plasma_fcs.version import VERSION as __version__

    parser = _Parser(
        prog="plasma-fcs", description="Plasma-actuator roll control of a NACA 0015 wing on JSBSim."
    )
    parser.add_argument(
        "--version",
        action="version",
        version=f"plasma-fcs {__version__}",
        help="print the version and exit",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True
    for names, builder in _BUILDERS:
        if command is None or command in names:
            builder(sub)
        else:  # never parsed: the command line runs another command
            for name in names:
                sub.add_parser(name)
    return parser


def _no_collection_at_exit() -> None:
    """At the interpreter's exit, skip the cycle collector's last passes: the process's memory
    goes back to the system at once anyway (issue 22: after a report they took 0.4-0.6 s of
    wall, beside 0.05 s without them, measured from the parent on a ``report --resume``).

    Everything a command writes is whole on disk before `main` returns; the exit handlers
    after this one and the flush of stdout and stderr still run. What is left unfinalised is
    only objects in reference cycles, which hold no output of ours."""
    gc.disable()
    gc.freeze()


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; return the exit status (`plasma_fcs.cli.errors` says which and why)."""
    from plasma_fcs.cli.errors import exit_unless_stuck, guarded, install_stop_signals

    atexit.unregister(_no_collection_at_exit)  # once, however often main is called in a process
    atexit.register(_no_collection_at_exit)

    argv = sys.argv[1:] if argv is None else list(argv)
    # the command is the first word (the top level has no option that takes a value)
    parser = build_parser(argv[0] if argv and argv[0] in COMMANDS else None)
    args, extras = parser.parse_known_args(argv)
    if extras:  # named by the command, as its other errors are ("plasma-fcs modes: error: ...")
        sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
        sub.choices[args.command].error(f"unrecognized arguments: {' '.join(extras)}")
    # A kill is an interrupt: unwinding removes the reserved temporary outputs (outputs.py).
    install_stop_signals()
    # a study, the report, a grid: a stop keeps the finished runs (a single size point keeps none)
    resumable = hasattr(args, "resume") and not (
        args.command == "size" and args.airspeeds is None and args.alphas is None
    )
    return exit_unless_stuck(guarded(args.command, lambda: _run(args), resumable=resumable))


def _run(args: argparse.Namespace) -> int:
    from plasma_fcs.cli.aircraft import resolve_aircraft

    resolve_aircraft(args)  # --aircraft and its aliases, once, before the command
    return args.handler(args)
