"""The CLI of free flight in turbulence: ``--turbulence`` on free-flight runs and ``plasma-fcs gusts``."""

from __future__ import annotations

import json

from plasma_fcs.cli.common import EXIT_OK, _float, _int, default_of, given, shown
from plasma_fcs.errors import InputError

__all__ = ["add_gust_command", "add_turbulence_flags", "turbulence_from_flags"]


def _on_off(text: str) -> bool:
    if text not in ("on", "off"):
        raise InputError(f"--coordination must be on or off, got {text!r}")
    return text == "on"


def add_turbulence_flags(parser) -> None:
    """--turbulence, --turbulence-seed and --coordination (free flight only)."""
    parser.add_argument(
        "--turbulence",
        default="none",
        metavar="LEVEL",
        help="free flight only: MIL-F-8785C turbulence, none (default), light, "
        "moderate, severe (wind at 20 ft 15, 30, 45 kt) or the wind speed at "
        "20 ft in kt, in [0, 90]; turns on the pitch and airspeed holds",
    )
    parser.add_argument(
        "--turbulence-seed",
        type=_int,
        default=0,
        metavar="N",
        help="gust field, in [0, 2147483646] (default 0)",
    )
    parser.add_argument(
        "--coordination",
        default="on",
        metavar="on|off",
        help="rudder turn coordinator with the turbulence's inner loops (default on)",
    )


def refuse_coordination_without_loops(args) -> None:
    """``--coordination on`` given for a vehicle that flies none of the UAV's inner loops (a
    JSBSim aircraft with plasma retrofitted: its rudder stays at the trim's) is refused, not
    ignored."""
    vehicle = getattr(args, "aircraft_vehicle", None)
    if (
        given(args, "coordination")
        and _on_off(args.coordination)
        and vehicle is not None
        and not vehicle.flies_uav_inner_loops
    ):
        raise InputError(
            f"--coordination on: {vehicle.name} flies none of the UAV's inner loops (their "
            "gains are not this aircraft's: its elevator, throttle and rudder stay at the "
            "trim's); leave --coordination out or give off"
        )


def turbulence_from_flags(args) -> dict:
    """The keyword arguments of `simulate_uav` from the flags; checks them for the rig too."""
    from plasma_fcs.errors import check_range
    from plasma_fcs.runs.turbulence import parse_turbulence

    turbulence = parse_turbulence(args.turbulence)
    coordination = _on_off(args.coordination)
    refuse_coordination_without_loops(args)
    check_range("--turbulence-seed", args.turbulence_seed, 0, 2**31 - 2)
    if turbulence.active and getattr(args, "vehicle", "uav") != "uav":
        raise InputError(
            "--turbulence applies to --vehicle uav only (the rig's freestream is steady)"
        )
    return {
        "turbulence": turbulence,
        "seed": int(args.turbulence_seed),
        "coordination": coordination,
    }


def add_gust_command(sub) -> None:
    from plasma_fcs.runs.gusts import CONTROLS
    from plasma_fcs.studies.gusts import GustStudy

    def default(name):
        return default_of(GustStudy, name)

    levels = ",".join(default("levels"))

    parser = sub.add_parser(
        "gusts",
        help="bank holds of the plasma UAV in MIL-F-8785C turbulence, Monte Carlo over seeds",
        description="Wings-level and bank holds of the plasma UAV in JSBSim's MIL-F-8785C "
        "turbulence, plasma against no roll control, the largest intensity at which "
        "plasma alone holds the bank (|error| <= 5 deg, RMS <= 2 deg for the window), "
        "and a command series in gusts; parallel, seeded, resumable.",
    )
    parser.add_argument(
        "--out",
        required=True,
        metavar="DIR",
        help="output folder (created if missing; its parent must exist)",
    )
    from plasma_fcs.cli.aircraft import add_aircraft_flag
    from plasma_fcs.vehicles.builtin import plasma_uav

    # any free-flight vehicle with plasma banks: a rig, or an aircraft without plasma, is
    # refused in one line (plasma_fcs.runs.gusts.check_gust_vehicle)
    add_aircraft_flag(
        parser,
        kinds=("free_flight",),
        default=plasma_uav,
        jsbsim_aircraft=True,
        help_text="the free-flight vehicle with plasma banks: plasma_uav (default), "
        "plasma_uav_tailless, an airframe description FILE.toml (docs/airframes.md), or a "
        "JSBSim aircraft with --plasma FILE.toml (flown without the UAV's inner loops: "
        "elevator and throttle at the trim's); a rig or an aircraft without plasma is refused",
    )
    parser.add_argument(
        "--turbulence",
        default=levels,
        metavar="LEVELS",
        help="intensities of the holds, comma-separated: light, moderate, severe "
        f"or W20 in kt (default {levels})",
    )
    parser.add_argument(
        "--law",
        default=default("law"),
        choices=CONTROLS[:-1],
        help=f"the plasma law (default {default('law')}); no roll control is flown beside it",
    )
    parser.add_argument(
        "--bank",
        type=_float,
        default=default("bank_deg"),
        metavar="DEG",
        help=f"bank angle of the bank hold, deg, in [-45, 45] (default {shown(default('bank_deg'))})",
    )
    parser.add_argument(
        "--seeds",
        type=_int,
        default=default("seeds"),
        metavar="N",
        help=f"gust fields per point (default {default('seeds')})",
    )
    parser.add_argument(
        "--seed",
        type=_int,
        default=default("seed"),
        metavar="K",
        help=f"first gust field (default {default('seed')})",
    )
    parser.add_argument(
        "--limit-grid",
        default=",".join(f"{w:g}" for w in default("limit_grid_kt")),
        metavar="KT,KT,...",
        help="wind speeds at 20 ft of the limit search, kt",
    )
    parser.add_argument(
        "--series",
        default=default("series"),
        metavar="T:DEG,...",
        help=f"command series flown in gusts (default {default('series')})",
    )
    parser.add_argument(
        "--series-turbulence",
        default=default("series_level"),
        metavar="LEVEL",
        help=f"intensity of the series (default {default('series_level')})",
    )
    parser.add_argument(
        "--window",
        type=_float,
        default=default("window_s"),
        metavar="S",
        help=f"evaluation window after a 10 s lead-in, s (default {shown(default('window_s'))})",
    )
    coordination = "on" if default("coordination") else "off"
    parser.add_argument(
        "--coordination",
        default=coordination,
        metavar="on|off",
        help=f"rudder turn coordinator, one of the UAV's inner loops (default {coordination}); "
        "a JSBSim aircraft with plasma retrofitted flies none: its elevator, throttle and rudder "
        "stay at the trim's",
    )
    parser.add_argument(
        "--dt", type=_float, default=default("dt_s"), metavar="S", help="JSBSim step, s"
    )
    parser.add_argument(
        "--airspeed",
        type=_float,
        default=None,  # the aircraft's (cli/aircraft.py writes it)
        metavar="M_S",
        help="trim airspeed, m/s (default the aircraft's reference airspeed: "
        f"{shown(plasma_uav.reference_airspeed_m_s)} for plasma_uav)",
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
        help="run on an existing Dask distributed scheduler",
    )
    parser.add_argument(
        "--resume",
        action="store_true",
        help="continue the study in --out, flying only the missing runs",
    )
    parser.add_argument(
        "--force",
        action="store_true",
        help="replace the study already in --out (its finished runs are deleted)",
    )
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(handler=_gusts)


def _grid(text: str) -> tuple[float, ...]:
    try:
        return tuple(float(x) for x in str(text).split(","))
    except ValueError:
        raise InputError(
            f"--limit-grid must be wind speeds in kt separated by commas, got {text!r}"
        ) from None


def _gusts(args) -> int:
    from plasma_fcs.execution.campaign import Execution
    from plasma_fcs.studies.gusts import GustStudy, run_gust_study, write_gust_outputs

    levels = tuple(x.strip() for x in str(args.turbulence).split(",") if x.strip())
    refuse_coordination_without_loops(args)
    try:
        study = GustStudy(
            levels=levels,
            bank_deg=args.bank,
            law=args.law,
            seeds=args.seeds,
            seed=args.seed,
            limit_grid_kt=_grid(args.limit_grid),
            series=args.series,
            series_level=args.series_turbulence,
            window_s=args.window,
            dt_s=args.dt,
            airspeed_m_s=args.airspeed,
            coordination=_on_off(args.coordination),
            aircraft=args.aircraft_vehicle,  # the Vehicle --aircraft resolved, as a value
        )
    except InputError as exc:
        message = str(exc)
        for field, flag in (
            ("target_deg", "--bank"),
            ("window_s", "--window"),
            ("dt_s", "--dt"),
            ("airspeed_m_s", "--airspeed"),
            ("w20_kt", "--limit-grid"),
        ):
            message = message.replace(field, flag)
        raise InputError(message) from None
    execution = Execution(
        workers=args.workers,
        scheduler=args.scheduler,
        resume=args.resume,
        force=args.force,
        progress=False if args.json else None,
    )
    result = run_gust_study(study, args.out, execution)
    summary = write_gust_outputs(result, args.out)
    if args.json:
        print(json.dumps(summary, allow_nan=False))
    else:
        _print_summary(summary, args)
    return EXIT_OK


def _shown(value, spec: str) -> str:
    """``value`` formatted by ``spec``, or "n/a" where the summary has none (a diverged run's
    statistics: null in summary.json, NaN in the tables).

    >>> _shown(1.234, ".2f"), _shown(None, ".2f"), _shown(float("nan"), ".0f")
    ('1.23', 'n/a', 'n/a')
    """
    if value is None or (isinstance(value, float) and value != value):
        return "n/a"
    return format(value, spec)


def _print_summary(summary: dict, args) -> None:
    print(summary["verdict"])
    loops = summary["inner_loops"]
    if not loops["flown"]:
        print(loops["note"])
    for row in summary["holds"]:
        line = (
            f"  {row['turbulence']:>9s} bank {row['target_deg']:>4g} deg "
            f"{row['control']:>11s}: RMS error {_shown(row['rms_error_median_deg'], '.2f')} deg "
            f"(p10-p90 {_shown(row['rms_error_p10_deg'], '.2f')}-"
            f"{_shown(row['rms_error_p90_deg'], '.2f')}), "
            f"peak {_shown(row['peak_error_median_deg'], '.2f')} deg, "
            f"duty {_shown(row['duty_mean'], '.2f')}, "
            f"{_shown(row['plasma_energy_mean_J'], '.0f')} J, "
            f"{_shown(row['switches_per_s_mean'], '.1f')} switches/s, "
            f"{_shown(100 * row['hold_fraction'], '.0f')} % hold"
        )
        if not loops["flown"]:  # nothing held them: how far they drifted
            line += (
                f", airspeed drift {_shown(row['airspeed_error_max_m_s'], '.1f')} m/s, "
                f"pitch drift {_shown(row['pitch_error_max_deg'], '.1f')} deg (max)"
            )
        if row["diverged_runs"]:
            line += f", {row['diverged_runs']} of {row['seeds']} runs diverged"
        print(line)
    limit, series = summary["intensity_limit"], summary["series"]
    if limit.get("seeds"):
        print(
            f"intensity limit: wings level held in every gust field up to W20 "
            f"{_shown(limit['median_kt'], 'g')} kt (median over {limit['seeds']} seeds, "
            f"{_shown(limit['min_kt'], 'g')}-{_shown(limit['max_kt'], 'g')} kt)"
        )
    where = f"series {args.series} in {args.series_turbulence} turbulence"
    if series["diverged_runs"]:
        print(f"{where}: {series['diverged_runs']} run(s) diverged, no statistics")
    elif series["rms_error_median_deg"] is not None:
        print(
            f"{where}: RMS error {_shown(series['rms_error_median_deg'], '.2f')} deg (median), "
            f"peak {_shown(series['peak_error_max_deg'], '.2f')} deg (max)"
        )
    print(f"written to {args.out}")
