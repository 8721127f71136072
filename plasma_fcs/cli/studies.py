"""The study commands of the CLI: montecarlo, sweep, disturbance, series, compare."""

from __future__ import annotations

import re

from plasma_fcs import json_out
from plasma_fcs.cli.common import (
    EXIT_OK,
    _float,
    _int,
    add_airspeed_flags,
    add_wing_flag,
    airspeed_from_flags,
)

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


def _study_parser(sub, name: str, help_text: str, description: str):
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
        default=0.001,
        metavar="S",
        help="JSBSim step, s, in (0, 0.05] (default 0.001)",
    )
    add_airspeed_flags(parser)
    add_wing_flag(parser)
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
    """The study's freestream from --airspeed and --plasma-scaling (fields of every study)."""
    return {
        "airspeed_m_s": airspeed_from_flags(args),
        "plasma_scaling": args.plasma_scaling,
        "wing": args.wing,
    }


def _add_law_flags(parser) -> None:
    """--law and the sensor flags, as on simulate."""
    from plasma_fcs.laws.bang_bang import LAW_NAMES

    parser.add_argument(
        "--law", default="paper", choices=LAW_NAMES, help="the law flown (default paper)"
    )
    parser.add_argument(
        "--sensor-noise",
        default=None,
        metavar="PHI_DEG:P_DEG_S",
        help="Gaussian sensor noise on phi, deg, and p, deg/s (default: none); "
        "each run's noise is seeded from (--seed, run)",
    )
    parser.add_argument(
        "--sensor-delay",
        type=_float,
        default=0.0,
        metavar="S",
        help="sensor delay, s, in [0, 1] (default 0)",
    )
    parser.add_argument(
        "--sensor-bits",
        type=_int,
        default=0,
        metavar="N",
        help="sensor quantisation bits, 0 (none) or in [4, 32]",
    )
    parser.add_argument(
        "--sensor-seed",
        type=_int,
        default=0,
        metavar="N",
        help="seed of the sensor noise, in [0, 2147483647] (default 0)",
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
    return {"law": args.law, "sensors": sensors}


def add_study_commands(sub) -> None:
    mc = _study_parser(
        sub,
        "montecarlo",
        "R2: Monte Carlo over the plasma moment",
        "Fly the nominal roll N times with the true plasma moment drawn uniformly "
        "in [1 - S, 1 + S] x nominal (the law assumes nominal).",
    )
    mc.add_argument(
        "--runs",
        type=_int,
        default=100,
        metavar="N",
        help="random runs, in [1, 1e7]; a nominal run is flown besides, and the "
        "progress counts it (default 100)",
    )
    mc.add_argument(
        "--spread",
        type=_float,
        default=0.2,
        metavar="S",
        help="moment drawn in [1 - S, 1 + S] x nominal, S in [0, 1) (default 0.2)",
    )
    mc.add_argument(
        "--seed",
        type=_int,
        default=0,
        metavar="K",
        help="seed, >= 0; run i draws from (K, i) (default 0)",
    )
    mc.add_argument(
        "--alpha",
        type=_float,
        default=12.0,
        metavar="DEG",
        help="angle of attack, deg (default 12)",
    )
    mc.add_argument(
        "--target",
        type=_float,
        default=10.0,
        metavar="DEG",
        help="target bank angle, deg (default 10)",
    )
    _history_flag(mc)
    mc.add_argument(
        "--history-stride",
        type=_int,
        default=10,
        metavar="N",
        help="keep every N-th history sample in the histories file (0: none; "
        "default 10, i.e. 100 Hz at dt = 1 ms)",
    )
    _add_law_flags(mc)
    mc.set_defaults(handler=_montecarlo)

    sweep = _study_parser(
        sub,
        "sweep",
        "R3: t63 against target and angle of attack",
        "Monte Carlo t63 (the paper's 'roll-mode time constant') for targets at "
        "alpha = 12 deg and for a 10 deg target over alpha (Fig. MC2).",
    )
    sweep.add_argument(
        "--targets",
        default="10:90:10",
        metavar="START:STOP:STEP",
        help="targets at alpha = 12 deg, deg (default 10:90:10)",
    )
    sweep.add_argument(
        "--alphas",
        default="4:24:2",
        metavar="START:STOP:STEP",
        help="angles of attack for a 10 deg target, deg (default 4:24:2)",
    )
    sweep.add_argument(
        "--runs",
        type=_int,
        default=100,
        metavar="N",
        help="random runs per point; each point flies a nominal run besides (default 100)",
    )
    sweep.add_argument(
        "--spread",
        type=_float,
        default=0.2,
        metavar="S",
        help="moment drawn in [1 - S, 1 + S] x nominal, S in [0, 1) (default 0.2)",
    )
    sweep.add_argument("--seed", type=_int, default=0, metavar="K", help="seed, >= 0 (default 0)")
    _add_law_flags(sweep)
    sweep.set_defaults(handler=_sweep)

    dist = _study_parser(
        sub,
        "disturbance",
        "R4: sinusoidal variation of the plasma moment",
        "Fly the nominal roll with the true moment varied as 1 + A sin(2 pi f t) "
        "and compare with the nominal run.",
    )
    dist.add_argument(
        "--freq",
        type=_float,
        nargs="+",
        default=[1.0, 30.0],
        metavar="HZ",
        help="frequencies, Hz (default 1 30)",
    )
    dist.add_argument(
        "--amplitude", type=_float, default=0.2, metavar="A", help="A in (0, 1) (default 0.2)"
    )
    dist.add_argument(
        "--alpha",
        type=_float,
        default=12.0,
        metavar="DEG",
        help="angle of attack, deg (default 12)",
    )
    dist.add_argument(
        "--target",
        type=_float,
        default=10.0,
        metavar="DEG",
        help="target bank angle, deg (default 10)",
    )
    _history_flag(dist)
    _add_law_flags(dist)
    dist.set_defaults(handler=_disturbance)

    series = _study_parser(
        sub,
        "series",
        "R5: a series of roll commands",
        "Fly a series of roll commands, nominal and with a sinusoidal variation "
        "of the moment, and report each command's tracking delay.",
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
        default=0.2,
        metavar="A",
        help="variation amplitude for the perturbed run, in [0, 1) (0: nominal only; default 0.2)",
    )
    series.add_argument(
        "--freq",
        type=_float,
        default=1.0,
        metavar="HZ",
        help="variation frequency, Hz, in (0, 1000] (default 1)",
    )
    series.add_argument(
        "--alpha",
        type=_float,
        default=12.0,
        metavar="DEG",
        help="angle of attack, deg (default 12)",
    )
    _history_flag(series)
    _add_law_flags(series)
    series.set_defaults(handler=_series)
    _add_compare(sub)


def _add_compare(sub) -> None:
    compare = _study_parser(
        sub,
        "compare",
        "laws on the physical dynamics (roll damping)",
        "Fly each law (paper, damped, hold) on the physical dynamics, with "
        "the plasma lag at 0 and at its default, and compare arrival time "
        "with the plant's own minimum time (found numerically on JSBSim).",
    )
    compare.add_argument(
        "--targets",
        default="10:90:10",
        metavar="START:STOP:STEP",
        help="targets at alpha = 12 deg, deg (default 10:90:10)",
    )
    compare.add_argument(
        "--alphas",
        default="4:24:2",
        metavar="START:STOP:STEP",
        help="angles of attack for a 10 deg target, deg (default 4:24:2)",
    )
    compare.add_argument(
        "--hold-band",
        type=_float,
        default=0.05,
        metavar="DEG",
        help="the hold law's band, deg (default 0.05)",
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
        default=100,
        metavar="N",
        help="with --scenarios: Monte Carlo runs per law (default 100)",
    )
    compare.add_argument(
        "--seed",
        type=_int,
        default=0,
        metavar="K",
        help="with --scenarios: seed of the draws and the noise (default 0)",
    )
    compare.set_defaults(handler=_compare)


def _compare(args):
    from plasma_fcs.studies.definitions import LawComparisonStudy, parse_range

    if args.scenarios:
        from plasma_fcs.studies.law_scenarios import ScenarioComparisonStudy

        return _run_study(
            args, ScenarioComparisonStudy(runs=args.runs, seed=args.seed, dt_s=args.dt)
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
            **_flow(args),
            **_law_kwargs(args),
        ),
    )


def _sweep(args):
    from plasma_fcs.studies.definitions import SweepStudy, parse_range

    return _run_study(
        args,
        SweepStudy(
            targets_deg=parse_range(args.targets, "--targets"),
            alphas_deg=parse_range(args.alphas, "--alphas"),
            runs=args.runs,
            spread=args.spread,
            seed=args.seed,
            dt_s=args.dt,
            **_flow(args),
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
            CommandSeries.parse(args.commands),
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
        print(_describe(summary))
        print(f"written to {args.out}")
    return EXIT_OK


def _num(value, spec: str = ".3f", width: int = 0) -> str:
    """A number for a summary line; '-' for a missing one (NaN and infinities are None in JSON)."""
    text = "-" if value is None else format(value, spec)
    return f"{text:>{width}s}" if width else text


def _describe(summary: dict) -> str:
    """A short human-readable account of a study summary."""
    kind = summary["kind"]
    if kind == "montecarlo":
        lines = [
            f"Monte Carlo: {summary['runs']} runs, spread {summary['spread']:g}, "
            f"seed {summary['seed']}"
        ]
        lines.append(
            f"  {'metric':16s} {'nominal':>9s} {'mean':>9s} {'std':>9s} {'min':>9s} "
            f"{'p95':>9s} {'max':>9s}"
        )
        for name, stats in summary["summary"].items():
            nominal = summary["nominal"][name]
            cells = [nominal] + [stats.get(k) for k in ("mean", "std", "min", "p95", "max")]
            lines.append(f"  {name:16s} " + " ".join(_num(v, ".4g", 9) for v in cells))
        return "\n".join(lines)
    if kind == "sweep":
        lines = [
            f"t63 (paper's roll-mode time constant), {summary['runs_per_point']} runs per "
            f"point; MIL-F-8785C Level 3 bound {summary['level3_t63_s']:g} s",
            f"  {'alpha':>6s} {'target':>7s} {'mean':>8s} {'min':>8s} {'max':>8s}  < 10 s",
        ]
        for p in summary["points"]:
            lines.append(
                f"  {p['alpha_deg']:6g} {p['target_deg']:7g} {_num(p['t63_mean_s'], '.3f', 8)} "
                f"{_num(p['t63_min_s'], '.3f', 8)} {_num(p['t63_max_s'], '.3f', 8)}  "
                f"{'yes' if p['below_level3'] else 'NO'}"
            )
        return "\n".join(lines)
    if kind == "scenarios":
        lines = [
            f"every law on the same cases (worst run; {summary['runs']} Monte Carlo runs)",
            f"  {'scenario':14s} {'law':>11s} {'overshoot %':>11s} {'arr/T_min':>9s} "
            f"{'sw/s after':>10s} {'err deg':>8s} {'energy J':>9s}",
        ]
        for r in summary["rows"]:
            lines.append(
                f"  {r['scenario']:14s} {r['law']:>11s} "
                f"{_num(r['overshoot_pct'], '.4f', 11)} "
                f"{_num(r['arrival_over_minimum'], '.4f', 9)} "
                f"{_num(r['switch_rate_after_arrival_hz'], '.2f', 10)} "
                f"{_num(r['error_after_arrival_deg'], '.4f', 8)} "
                f"{_num(r['plasma_energy_J'], '.1f', 9)}"
            )
        return "\n".join(lines)
    if kind == "laws":
        lines = [
            "laws on the physical dynamics: arrival / minimum time (T_min of the plant, found "
            "numerically on JSBSim; '-' where the plant cannot stop)",
            f"  {'alpha':>6s} {'target':>7s} {'law':>7s} {'lag s':>6s} {'T_min s':>8s} "
            f"{'arr/T_min':>9s} {'sw/s after':>10s} {'err deg':>8s}",
        ]
        for r in summary["runs"]:
            cells = [
                r["minimum_time_s"],
                r["arrival_over_minimum"],
                r["switch_rate_after_arrival_hz"],
                r["error_after_arrival_deg"],
            ]
            shown = [_num(v) for v in cells]
            lines.append(
                f"  {r['alpha_deg']:6g} {r['target_deg']:7g} {r['law']:>7s} "
                f"{r['plasma_lag_s']:6.3f} {shown[0]:>8s} {shown[1]:>9s} {shown[2]:>10s} "
                f"{shown[3]:>8s}"
            )
        return "\n".join(lines)
    if kind == "disturbance":
        lines = [
            f"+-{100 * summary['amplitude']:g} % sinusoidal plasma moment against nominal",
            f"  {'f [Hz]':>7s} {'max dphi %':>11s} {'phase %':>8s} {'d arrival s':>12s}",
        ]
        for f in summary["frequencies"]:
            lines.append(
                f"  {f['freq_hz']:7g} {_num(f['max_dphi_pct'], '.3f', 11)} "
                f"{_num(f['max_dphase_pct'], '.3f', 8)} "
                f"{_num(f['arrival_change_s'], '.4f', 12)}"
            )
        return "\n".join(lines)
    lines = [
        f"tracking delay (excess over the time-optimal response), bound "
        f"{summary['delay_bound_s']:g} s: max |delay| = {_num(summary['max_abs_delay_s'])} s"
    ]
    for c in summary["commands"]:
        delay = "superseded" if c["delay_s"] is None else f"{c['delay_s']:+.3f} s"
        lines.append(
            f"  {c['label']:18s} t = {c['command_time_s']:6g} s -> "
            f"{c['target_deg']:6g} deg: {delay}"
        )
    return "\n".join(lines)
