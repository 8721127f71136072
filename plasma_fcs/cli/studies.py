"""The study commands of the CLI: montecarlo, sweep, disturbance, series, compare."""

from __future__ import annotations

import re

from plasma_fcs import json_out
from plasma_fcs.cli.aircraft import add_aircraft_flag, add_rig_aircraft_flags, add_wing_alias
from plasma_fcs.cli.common import (
    EXIT_OK,
    _float,
    _int,
    add_airspeed_flags,
    airspeed_from_flags,
    default_of,
    range_text,
    shown,
)
from plasma_fcs.cli.study_text import describe
from plasma_fcs.runs.sensors import Sensors
from plasma_fcs.studies.definitions import (
    DisturbanceStudy,
    LawComparisonStudy,
    MonteCarloStudy,
    SeriesStudy,
    SweepStudy,
)
from plasma_fcs.studies.law_scenarios import ScenarioComparisonStudy

__all__ = ["add_scheduler_timeout", "add_study_commands"]


def _history_flag(parser) -> None:
    """--history-format: only on the studies that write a histories file."""
    parser.add_argument(
        "--history-format",
        default="auto",
        choices=("auto", "csv", "parquet"),
        help="histories file format (auto: Parquet when pyarrow is installed, "
        "else CSV; default auto)",
    )


def _study_parser(
    sub, name: str, help_text: str, description: str, study: type, any_vehicle: bool = True
):
    """A study command's parser with the flags every study has; ``study``: the dataclass whose
    defaults its flags show; ``any_vehicle``: its ``--aircraft`` takes any vehicle with plasma
    (a rig, a description, a free-flight vehicle, a JSBSim aircraft with plasma), else the
    built-in rigs only (compare: the plant's minimum time is the rig's)."""
    parser = sub.add_parser(name, help=help_text, description=description)
    parser.add_argument(
        "--out",
        required=True,
        metavar="DIR",
        help="output folder (created if missing; its parent must exist)",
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
        help="run on an existing Dask distributed scheduler, e.g. "
        "tcp://127.0.0.1:8786 (needs plasma-fcs[cluster])",
    )
    add_scheduler_timeout(parser)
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
    parser.add_argument(
        "--json",
        action="store_true",
        help="print the summary as one JSON object (and no progress line)",
    )
    parser.add_argument(
        "--dt",
        type=_float,
        default=default_of(study, "dt_s"),
        metavar="S",
        help=f"JSBSim step, s, in (0, 0.05] (default {shown(default_of(study, 'dt_s'))})",
    )
    add_airspeed_flags(parser)
    if any_vehicle:
        add_aircraft_flag(
            parser,
            jsbsim_aircraft=True,
            help_text="the vehicle: a built-in (plasma_wing, default; plasma_wing_ar10, "
            "plasma_uav, plasma_uav_tailless), an airframe description FILE.toml "
            "(docs/airframes.md), or a JSBSim aircraft with plasma banks; a free-flight vehicle "
            "rolls from its level trim (docs/studies.md)",
        )
        add_wing_alias(parser)
    else:
        add_rig_aircraft_flags(parser)
    return parser


def add_scheduler_timeout(parser) -> None:
    """--scheduler-timeout: how long to wait for a Dask scheduler and its first worker."""
    from plasma_fcs.execution.cluster import SCHEDULER_TIMEOUT_S

    parser.add_argument(
        "--scheduler-timeout",
        type=_float,
        default=SCHEDULER_TIMEOUT_S,
        metavar="S",
        help="wait at most S s for the scheduler, its first worker "
        f"and a test run there (default {SCHEDULER_TIMEOUT_S:g})",
    )


def _flow(args) -> dict:
    """The study's freestream from --airspeed and --plasma-scaling (fields of every study), and
    its vehicle: the one --aircraft (or --wing) chose, as a value (compare: its --wing)."""
    if args.handler is _compare:
        return {
            "airspeed_m_s": airspeed_from_flags(args),
            "plasma_scaling": args.plasma_scaling,
            "wing": args.wing,
        }
    from plasma_fcs.cli.applies import check_study_vehicle

    check_study_vehicle(args)  # first: a vehicle without plasma, before its default airspeed
    return {
        "airspeed_m_s": airspeed_from_flags(args),
        "plasma_scaling": args.plasma_scaling,
        "aircraft": args.aircraft_vehicle,
    }


def _add_law_flags(parser, study: type) -> None:
    """--law and the sensor flags, as on simulate."""
    from plasma_fcs.laws.bang_bang import LAW_NAMES

    law = default_of(study, "law")
    parser.add_argument(
        "--law", default=law, choices=LAW_NAMES, help=f"the law flown (default {law})"
    )
    parser.add_argument(
        "--sensor-noise",
        default=None,
        metavar="PHI_DEG:P_DEG_S",
        help="Gaussian sensor noise on phi, deg, and p, deg/s (default: none); "
        "each run's noise is seeded from (--seed, run), a sweep's from (--seed, point, run)",
    )
    parser.add_argument(
        "--sensor-delay",
        type=_float,
        default=default_of(Sensors, "delay_s"),
        metavar="S",
        help=f"sensor delay, s, in [0, 1] (default {shown(default_of(Sensors, 'delay_s'))})",
    )
    parser.add_argument(
        "--sensor-bits",
        type=_int,
        default=default_of(Sensors, "bits"),
        metavar="N",
        help="sensor quantisation bits, 0 (none) or in [4, 32]",
    )
    parser.add_argument(
        "--sensor-seed",
        type=_int,
        default=default_of(Sensors, "seed"),
        metavar="N",
        help=f"seed of the sensor noise, in [0, 2147483647] (default {default_of(Sensors, 'seed')})",
    )


def _law_kwargs(args) -> dict:
    from plasma_fcs.errors import InputError
    from plasma_fcs.runs.sensors import Sensors, parse_noise

    phi, p = (0.0, 0.0) if args.sensor_noise is None else parse_noise(args.sensor_noise)
    try:
        sensors = Sensors(
            noise_phi_deg=phi,
            noise_p_deg_s=p,
            delay_s=args.sensor_delay,
            bits=args.sensor_bits,
            seed=args.sensor_seed,
        )
    except InputError as exc:
        raise InputError(re.sub(r"^seed\b", "--sensor-seed", str(exc))) from None
    from plasma_fcs.cli.applies import check_sensor_seed

    check_sensor_seed(args, sensors)
    return {"law": args.law, "sensors": sensors}


def _add_point_flags(parser, study: type) -> None:
    """--alpha (and --target, where the study has one): the point every run flies."""
    alpha = default_of(study, "alpha_deg")
    parser.add_argument(
        "--alpha",
        type=_float,
        default=alpha,
        metavar="DEG",
        help=f"angle of attack, deg (default {shown(alpha)})",
    )
    if any(f == "target_deg" for f in study.__dataclass_fields__):
        target = default_of(study, "target_deg")
        parser.add_argument(
            "--target",
            type=_float,
            default=target,
            metavar="DEG",
            help=f"target bank angle, deg (default {shown(target)})",
        )


def _add_line_flags(parser, study: type) -> None:
    """--targets and --alphas of a two-line study (sweep, compare)."""
    alpha = shown(default_of(study, "target_alpha_deg"))
    target = shown(default_of(study, "alpha_target_deg"))
    targets = range_text(default_of(study, "targets_deg"))
    alphas = range_text(default_of(study, "alphas_deg"))
    parser.add_argument(
        "--targets",
        default=targets,
        metavar="START:STOP:STEP",
        help=f"targets at alpha = {alpha} deg, deg (default {targets})",
    )
    parser.add_argument(
        "--alphas",
        default=alphas,
        metavar="START:STOP:STEP",
        help=f"angles of attack for a {target} deg target, deg (default {alphas})",
    )


def add_study_commands(sub) -> None:
    mc = _study_parser(
        sub,
        "montecarlo",
        "R2: Monte Carlo over the plasma moment",
        "Fly the nominal roll N times with the true plasma moment drawn uniformly "
        "in [1 - S, 1 + S] x nominal (the law assumes nominal).",
        MonteCarloStudy,
    )

    def mc_default(name):
        return default_of(MonteCarloStudy, name)

    mc.add_argument(
        "--runs",
        type=_int,
        default=mc_default("runs"),
        metavar="N",
        help="random runs, in [1, 1e7]; a nominal run is flown besides, and the "
        f"progress counts it (default {mc_default('runs')})",
    )
    mc.add_argument(
        "--spread",
        type=_float,
        default=mc_default("spread"),
        metavar="S",
        help=f"moment drawn in [1 - S, 1 + S] x nominal, S in [0, 1) "
        f"(default {shown(mc_default('spread'))})",
    )
    mc.add_argument(
        "--seed",
        type=_int,
        default=mc_default("seed"),
        metavar="K",
        help=f"seed, >= 0; run i draws from (K, i) (default {mc_default('seed')})",
    )
    _add_point_flags(mc, MonteCarloStudy)
    _history_flag(mc)
    mc.add_argument(
        "--history-stride",
        type=_int,
        default=mc_default("history_stride"),
        metavar="N",
        help="keep every N-th history sample in the histories file (0: none; "
        f"default {mc_default('history_stride')}, i.e. 100 Hz at dt = 1 ms)",
    )
    _add_law_flags(mc, MonteCarloStudy)
    from plasma_fcs.runs.case import DYNAMICS

    dynamics = mc_default("dynamics")
    mc.add_argument(
        "--dynamics",
        default=dynamics,
        choices=DYNAMICS,
        help="paper (no roll damping, the paper's R2) or physical (strip-theory roll damping "
        f"and the plasma lag) (default {dynamics})",
    )
    mc.set_defaults(handler=_montecarlo)

    sweep = _study_parser(
        sub,
        "sweep",
        "R3: t63 against target and angle of attack",
        "Monte Carlo t63 (the paper's 'roll-mode time constant') for targets at "
        "alpha = 12 deg and for a 10 deg target over alpha (Fig. MC2).",
        SweepStudy,
    )
    _add_line_flags(sweep, SweepStudy)
    sweep.add_argument(
        "--runs",
        type=_int,
        default=default_of(SweepStudy, "runs"),
        metavar="N",
        help="random runs per point; each point flies a nominal run besides "
        f"(default {default_of(SweepStudy, 'runs')})",
    )
    sweep.add_argument(
        "--spread",
        type=_float,
        default=default_of(SweepStudy, "spread"),
        metavar="S",
        help="moment drawn in [1 - S, 1 + S] x nominal, S in [0, 1) "
        f"(default {shown(default_of(SweepStudy, 'spread'))})",
    )
    sweep.add_argument(
        "--seed",
        type=_int,
        default=default_of(SweepStudy, "seed"),
        metavar="K",
        help=f"seed, >= 0 (default {default_of(SweepStudy, 'seed')})",
    )
    _add_law_flags(sweep, SweepStudy)
    sweep.set_defaults(handler=_sweep)

    dist = _study_parser(
        sub,
        "disturbance",
        "R4: sinusoidal variation of the plasma moment",
        "Fly the nominal roll with the true moment varied as 1 + A sin(2 pi f t) "
        "and compare with the nominal run.",
        DisturbanceStudy,
    )
    freqs = list(default_of(DisturbanceStudy, "freqs_hz"))
    dist.add_argument(
        "--freq",
        type=_float,
        nargs="+",
        default=freqs,
        metavar="HZ",
        help=f"frequencies, Hz (default {shown(freqs)})",
    )
    amplitude = default_of(DisturbanceStudy, "amplitude")
    dist.add_argument(
        "--amplitude",
        type=_float,
        default=amplitude,
        metavar="A",
        help=f"A in (0, 1) (default {shown(amplitude)})",
    )
    _add_point_flags(dist, DisturbanceStudy)
    _history_flag(dist)
    _add_law_flags(dist, DisturbanceStudy)
    dist.set_defaults(handler=_disturbance)

    series = _study_parser(
        sub,
        "series",
        "R5: a series of roll commands",
        "Fly a series of roll commands, nominal and with a sinusoidal variation "
        "of the moment, and report each command's tracking delay.",
        SeriesStudy,
    )
    series.add_argument(
        "--commands",
        default="0:10,3:-20,6:30,9:0",
        metavar="T:DEG,...",
        help="TIME:TARGET pairs, s:deg (default 0:10,3:-20,6:30,9:0)",
    )
    series.add_argument(
        "--amplitude",
        type=_float,
        default=default_of(SeriesStudy, "amplitude"),
        metavar="A",
        help="variation amplitude for the perturbed run, in [0, 1) (0: nominal only; "
        f"default {shown(default_of(SeriesStudy, 'amplitude'))})",
    )
    series.add_argument(
        "--freq",
        type=_float,
        default=default_of(SeriesStudy, "freq_hz"),
        metavar="HZ",
        help="variation frequency, Hz, in (0, 1000] "
        f"(default {shown(default_of(SeriesStudy, 'freq_hz'))})",
    )
    _add_point_flags(series, SeriesStudy)
    _history_flag(series)
    _add_law_flags(series, SeriesStudy)
    series.set_defaults(handler=_series)
    _add_compare(sub)


def _add_compare(sub) -> None:
    compare = _study_parser(
        sub,
        "compare",
        "laws on the physical dynamics (roll damping)",
        f"Fly each law ({', '.join(default_of(LawComparisonStudy, 'laws'))}) on the physical "
        "dynamics, with the plasma lag at 0 and at its default, and compare arrival time "
        "with the plant's own minimum time (found numerically on JSBSim); with --scenarios, "
        "every law on the same cases. It takes no --law and no sensor flags: it flies the "
        "laws it compares, and its scenarios set the sensor noise.",
        LawComparisonStudy,
        any_vehicle=False,
    )
    _add_line_flags(compare, LawComparisonStudy)
    band = default_of(LawComparisonStudy, "hold_band_deg")
    compare.add_argument(
        "--hold-band",
        type=_float,
        default=band,
        metavar="DEG",
        help=f"the hold law's band, deg (default {shown(band)})",
    )
    compare.add_argument(
        "--scenarios",
        action="store_true",
        help="instead: every law on the same cases at alpha 12 deg, 10 deg - "
        "nominal, Monte Carlo +-20 %%, 1 Hz and 30 Hz +-20 %%, physical "
        "dynamics with lag, sensor noise 0.05 deg / 0.2 deg/s",
    )
    compare.add_argument(
        "--runs",
        type=_int,
        default=default_of(ScenarioComparisonStudy, "runs"),
        metavar="N",
        help="with --scenarios: Monte Carlo runs per law "
        f"(default {default_of(ScenarioComparisonStudy, 'runs')})",
    )
    compare.add_argument(
        "--seed",
        type=_int,
        default=default_of(ScenarioComparisonStudy, "seed"),
        metavar="K",
        help="with --scenarios: seed of the draws and the noise "
        f"(default {default_of(ScenarioComparisonStudy, 'seed')})",
    )
    compare.set_defaults(handler=_compare)


def _compare(args):
    from plasma_fcs.cli.applies import check_compare
    from plasma_fcs.studies.definitions import LawComparisonStudy, parse_range

    check_compare(args)
    if args.scenarios:
        from plasma_fcs.studies.law_scenarios import ScenarioComparisonStudy

        return _run_study(
            args,
            ScenarioComparisonStudy(runs=args.runs, seed=args.seed, dt_s=args.dt, **_flow(args)),
        )
    return _run_study(
        args,
        LawComparisonStudy(
            targets_deg=parse_range(args.targets, "--targets"),
            alphas_deg=parse_range(args.alphas, "--alphas"),
            hold_band_deg=args.hold_band,
            dt_s=args.dt,
            **_flow(args),
        ),
    )


def _montecarlo(args):
    from plasma_fcs.studies.definitions import MonteCarloStudy

    flow = _flow(args)  # first: a free-flight vehicle flies the physical dynamics
    return _run_study(
        args,
        MonteCarloStudy(
            runs=args.runs,
            spread=args.spread,
            seed=args.seed,
            alpha_deg=args.alpha,
            target_deg=args.target,
            dt_s=args.dt,
            history_stride=args.history_stride,
            dynamics=args.dynamics,
            **flow,
            **_law_kwargs(args),
        ),
    )


def _sweep(args):
    from plasma_fcs.studies.definitions import SweepStudy, parse_range

    flow = _flow(args)  # first: a free-flight vehicle clears --alphas' default line
    return _run_study(
        args,
        SweepStudy(
            targets_deg=parse_range(args.targets, "--targets"),
            alphas_deg=() if args.alphas is None else parse_range(args.alphas, "--alphas"),
            runs=args.runs,
            spread=args.spread,
            seed=args.seed,
            dt_s=args.dt,
            **flow,
            **_law_kwargs(args),
        ),
    )


def _disturbance(args):
    from plasma_fcs.studies.definitions import DisturbanceStudy

    return _run_study(
        args,
        DisturbanceStudy(
            freqs_hz=tuple(args.freq),
            amplitude=args.amplitude,
            alpha_deg=args.alpha,
            target_deg=args.target,
            dt_s=args.dt,
            **_flow(args),
            **_law_kwargs(args),
        ),
    )


def _series(args):
    from plasma_fcs.runs.series import CommandSeries
    from plasma_fcs.studies.definitions import SeriesStudy

    return _run_study(
        args,
        SeriesStudy(
            CommandSeries.parse(args.commands, name="--commands"),
            amplitude=args.amplitude,
            freq_hz=args.freq,
            alpha_deg=args.alpha,
            dt_s=args.dt,
            **_flow(args),
            **_law_kwargs(args),
        ),
    )


def _run_study(args, study) -> int:
    from plasma_fcs.execution.campaign import Execution
    from plasma_fcs.studies.results import (
        _history_format,
        check_output_targets,
        run_study,
        write_outputs,
    )

    history_format = getattr(args, "history_format", "auto")  # sweep, compare: no histories
    _history_format(history_format)  # fail before flying anything
    check_output_targets(study, args.out)
    execution = Execution(
        workers=args.workers,
        scheduler=args.scheduler,
        resume=args.resume,
        force=args.force,
        progress=False if args.json else None,
        scheduler_timeout_s=args.scheduler_timeout,
    )
    result = run_study(study, args.out, execution)
    summary = write_outputs(result, args.out, history_format)
    if args.json:
        print(json_out.dumps(summary))
    else:
        print(describe(summary))
        print(f"written to {args.out}")
    return EXIT_OK
