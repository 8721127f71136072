"""The envelope and sizing commands of the CLI: ``plasma-fcs envelope`` and ``plasma-fcs size``."""

from __future__ import annotations

import json
import math

from plasma_fcs.cli.common import EXIT_OK, _float, _int, default_of, shown
from plasma_fcs.cli.criteria import add_criteria_flags, scaling_from_args

__all__ = ["add_envelope_commands"]


def _add_common(parser, study: type) -> None:
    """The flags envelope and size share; ``study``: the dataclass whose defaults they show."""
    from plasma_fcs.cli.aircraft import add_aircraft_flag, add_wing_alias
    from plasma_fcs.laws.bang_bang import LAW_NAMES
    from plasma_fcs.runs.case import DYNAMICS, PLASMA_SCALINGS

    dynamics_default = default_of(study, "dynamics")
    # why the two commands' defaults differ (docs/envelope-sizing.md says the same)
    why = (
        "the paper's own model, as on simulate and the studies; physical adds the roll "
        "damping that decides tau_R and roll performance"
        if dynamics_default == "paper"
        else "the paper's dynamics have no roll damping, so no multiplier gives them a tau_R, "
        "and their roll-performance answer leaves out the damping the plasma must beat"
    )
    add_aircraft_flag(
        parser,
        jsbsim_aircraft=True,
        help_text="the vehicle: a rig (plasma_wing, default; plasma_wing_ar10; a rig description "
        "FILE.toml) over the airspeed x alpha grid, or a free-flight vehicle with plasma "
        "(plasma_uav, plasma_uav_tailless, a UAV description FILE.toml, a JSBSim aircraft with "
        "plasma banks) trimmed at each airspeed (docs/envelope-sizing.md)",
    )
    add_wing_alias(parser)
    parser.add_argument(
        "--plasma-scaling",
        default=default_of(study, "plasma_scaling"),
        choices=PLASMA_SCALINGS,
        help="plasma authority against airspeed: cmu scales the increment with "
        "the actuator's momentum coefficient (moment about constant, "
        "default); constant keeps the 15 m/s coefficient (moment ~ U^2)",
    )
    parser.add_argument(
        "--dynamics",
        default=dynamics_default,
        choices=DYNAMICS,
        help=f"paper (no roll damping) or physical (strip theory with roll "
        f"damping); default {dynamics_default}: {why}",
    )
    parser.add_argument(
        "--law",
        default=default_of(study, "law"),
        choices=LAW_NAMES,
        help=f"closed-loop law (t63): {', '.join(LAW_NAMES[:-1])} or {LAW_NAMES[-1]} "
        f"(default {default_of(study, 'law')})",
    )
    parser.add_argument(
        "--class",
        dest="flight_class",
        default=default_of(study, "flight_class"),
        metavar="CLASS",
        help=f"MIL-F-8785C airplane Class (default {default_of(study, 'flight_class')} on a rig; "
        "a free-flight vehicle's by its weight and kind, docs/jsbsim-aircraft.md)",
    )
    parser.add_argument(
        "--category",
        default=default_of(study, "category"),
        metavar="CAT",
        help=f"Flight Phase Category, A, B or C (default {default_of(study, 'category')})",
    )
    parser.add_argument(
        "--speed-range",
        default=None,
        metavar="RANGE",
        help="Class III (L, M, H) or IV (VL, L, M, H) speed range",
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
        help="continue the study in --out, flying only the missing points",
    )
    parser.add_argument(
        "--force",
        action="store_true",
        help="replace the study already in --out (its finished points are deleted)",
    )
    parser.add_argument(
        "--json",
        action="store_true",
        help="print the summary as one JSON object (and no progress line)",
    )
    add_criteria_flags(parser)


def _criteria(args) -> dict:
    """``criteria`` and ``reference_span_m`` of the study (the flags checked: a reference span
    without --criteria froude is refused)."""
    scaling = scaling_from_args(args, args.aircraft_vehicle.span_m)
    return {"criteria": scaling.kind, "reference_span_m": scaling.reference_span_m}


def add_envelope_commands(sub) -> None:
    """Register ``envelope`` and ``size`` on the CLI's sub-parsers."""
    from plasma_fcs.studies.envelope import (
        DEFAULT_AIRSPEEDS,
        DEFAULT_ALPHAS,
        EnvelopeStudy,
    )
    from plasma_fcs.studies.sizing import SizingProblem

    env = sub.add_parser(
        "envelope",
        help="MIL-F-8785C roll Levels over an airspeed x alpha grid",
        description="Fly the held full command and the closed loop at every point of an "
        "airspeed x alpha grid and grade tau_R, roll performance, roll-rate "
        "oscillation and the paper's t63; write OUT/envelope.csv, OUT/envelope.png "
        "(a Level map per criterion and the combined worst Level, the stall boundary "
        "drawn) and OUT/summary.json. Stall is flagged, autorotation not graded.",
    )
    env.add_argument("--out", required=True, metavar="DIR", help="output folder")
    env.add_argument(
        "--airspeeds",
        default=DEFAULT_AIRSPEEDS,
        metavar="START:STOP:STEP",
        help=f"airspeeds, m/s, in [5, 40] (default {DEFAULT_AIRSPEEDS}; a JSBSim aircraft "
        "with plasma retrofitted: 0.6 to 1.4 times its reference airspeed, in its own range)",
    )
    env.add_argument(
        "--alphas",
        default=DEFAULT_ALPHAS,
        metavar="START:STOP:STEP",
        help=f"angles of attack, deg, in [1, 30] (default {DEFAULT_ALPHAS})",
    )
    env.add_argument(
        "--target",
        type=_float,
        default=default_of(EnvelopeStudy, "target_deg"),
        metavar="DEG",
        help="closed-loop command for t63, deg "
        f"(default {shown(default_of(EnvelopeStudy, 'target_deg'))})",
    )
    env.add_argument(
        "--hold",
        type=_float,
        default=default_of(EnvelopeStudy, "hold_s"),
        metavar="S",
        help="held-command length, s, in [0.5, 120] "
        f"(default {shown(default_of(EnvelopeStudy, 'hold_s'))})",
    )
    env.add_argument(
        "--dt",
        type=_float,
        default=default_of(EnvelopeStudy, "dt_s"),
        metavar="S",
        help="JSBSim step, s",
    )
    _add_common(env, EnvelopeStudy)
    env.set_defaults(handler=_envelope)

    size = sub.add_parser(
        "size",
        help="how much more plasma authority a Level needs",
        description="Find the smallest multiplier on today's plasma authority at which the "
        "criterion reaches the Level, by a bracketing root finder on the flown JSBSim "
        "response; report the lift increment dC_z and momentum coefficient C_mu it "
        "means, or why no multiplier reaches it. With --airspeeds/--alphas, a map "
        "over the grid (OUT/sizing.csv, OUT/sizing.png).",
    )
    level = default_of(SizingProblem, "level")
    size.add_argument(
        "--level", type=_int, default=level, metavar="N", help=f"1, 2 or 3 (default {level})"
    )
    size.add_argument(
        "--criterion",
        default=default_of(SizingProblem, "criterion"),
        help="roll_performance (default), tau_R, roll_rate_oscillation or paper_t63 (Level 3 only)",
    )
    airspeed, alpha = (default_of(SizingProblem, f) for f in ("airspeed_m_s", "alpha_deg"))
    size.add_argument(
        "--airspeed",
        type=_float,
        default=None,  # the vehicle's reference airspeed (cli/aircraft.py)
        metavar="M_S",
        help="airspeed of a single point, m/s (default: the aircraft's reference airspeed)",
    )
    size.add_argument(
        "--altitude",
        type=_float,
        default=None,
        metavar="M",
        help="free flight only: the trim's altitude above sea level, m, in [0, 30000] "
        "(default 100; the rig's freestream is the tunnel's, so the rig refuses it)",
    )
    size.add_argument(
        "--alpha",
        type=_float,
        default=alpha,
        metavar="DEG",
        help=f"angle of attack of a single point, deg (default {shown(alpha)})",
    )
    size.add_argument(
        "--airspeeds",
        default=None,
        metavar="START:STOP:STEP",
        help="a grid of airspeeds, m/s (with --out)",
    )
    size.add_argument(
        "--alphas",
        default=None,
        metavar="START:STOP:STEP",
        help="a grid of angles of attack, deg (with --out)",
    )
    size.add_argument(
        "--achievable-delta-cz",
        type=_float,
        default=None,
        metavar="DCZ",
        help="strip lift increment taken as achievable by DBD actuators "
        "(default 0.1, see plasma_fcs.studies.sizing)",
    )
    force = default_of(SizingProblem, "paper_body_force_N_per_m")
    size.add_argument(
        "--body-force",
        type=_float,
        default=force,
        metavar="N_PER_M",
        help="body force per metre of span of the paper's actuator as measured in the tunnel, "
        f"N/m (default {force:.4g}: rho u^2 theta of its 6-8 m/s jet, theta 1 mm assumed, the "
        "19 electrodes in series counted as adding; plasma_fcs.vehicles.dbd)",
    )
    power = default_of(SizingProblem, "paper_power_W_per_m")
    size.add_argument(
        "--power",
        type=_float,
        default=power,
        metavar="W_PER_M",
        help=f"its electrical power per metre of span, W/m (default {power:g}: the paper's "
        "180 W over the tunnel model's 0.2 m of plasma)",
    )
    size.add_argument(
        "--out",
        default=None,
        metavar="DIR",
        help="output folder of a grid (required with --airspeeds/--alphas)",
    )
    _add_common(size, SizingProblem)
    size.set_defaults(handler=_size)


def _execution(args):
    from plasma_fcs.execution.campaign import Execution

    return Execution(
        workers=args.workers,
        scheduler=args.scheduler,
        resume=args.resume,
        force=args.force,
        progress=False if args.json else None,
    )


def _envelope(args) -> int:
    from plasma_fcs.studies.definitions import parse_range
    from plasma_fcs.studies.envelope import EnvelopeStudy, run_envelope, write_envelope

    if args.aircraft_vehicle.kind == "free_flight":
        from plasma_fcs.cli.envelope_free_flight import envelope_free_flight

        return envelope_free_flight(args, _criteria, _execution)
    from plasma_fcs.cli.applies import check_speed_range_applies

    check_speed_range_applies(args, args.flight_class, (args.category,))
    study = EnvelopeStudy(
        airspeeds_m_s=parse_range(args.airspeeds, "--airspeeds"),
        alphas_deg=parse_range(args.alphas, "--alphas"),
        dynamics=args.dynamics,
        law=args.law,
        flight_class=args.flight_class,
        category=args.category,
        speed_range=args.speed_range,
        target_deg=args.target,
        hold_s=args.hold,
        dt_s=args.dt,
        plasma_scaling=args.plasma_scaling,
        aircraft=args.aircraft_vehicle,
        **_criteria(args),
    )
    result = run_envelope(study, args.out, _execution(args))
    summary = write_envelope(result, args.out)
    if args.json:
        print(json.dumps(summary, allow_nan=False))
        return EXIT_OK
    print(
        f"envelope: {summary['points']} points, {study.dynamics} dynamics, {study.law} law, "
        f"Class {study.flight_class} Category {study.category}, {study.criteria} criteria; "
        "stall at "
        f"{result.stall_alpha_deg:g} deg (plasma on {result.stall_alpha_plasma_deg:g} deg)"
    )
    for name, counts in summary["levels"].items():
        shown = ", ".join(
            f"Level {k}: {v}" if k[0].isdigit() else f"{k}: {v}" for k, v in counts.items()
        )
        print(f"  {name:22s} {shown}")
    combined = ", ".join(f"{k}: {v}" for k, v in summary["combined_levels"].items() if v)
    print(f"  {'combined (worst)':22s} {combined}")
    print(f"written to {args.out}/envelope.csv, envelope.png, summary.json")
    return EXIT_OK


def _size(args) -> int:
    from plasma_fcs.cli.applies import check_size, check_speed_range_applies
    from plasma_fcs.errors import InputError
    from plasma_fcs.studies.definitions import parse_range
    from plasma_fcs.studies.sizing import ACHIEVABLE_DELTA_CZ, SizingProblem, size_point
    from plasma_fcs.studies.sizing_map import SizingStudy, run_sizing

    if args.aircraft_vehicle.kind == "free_flight":
        from plasma_fcs.cli.envelope_free_flight import size_free_flight_command

        return size_free_flight_command(args, _criteria)
    if args.altitude is not None:
        args.aircraft_vehicle.refuse(
            "--altitude", "flies on the roll rig, whose freestream is the tunnel's"
        )
    check_size(args)
    check_speed_range_applies(args, args.flight_class, (args.category,))
    achievable = (
        ACHIEVABLE_DELTA_CZ if args.achievable_delta_cz is None else args.achievable_delta_cz
    )
    problem = SizingProblem(
        level=args.level,
        criterion=args.criterion,
        airspeed_m_s=args.airspeed,
        alpha_deg=args.alpha,
        dynamics=args.dynamics,
        law=args.law,
        flight_class=args.flight_class,
        category=args.category,
        speed_range=args.speed_range,
        achievable_delta_cz=achievable,
        plasma_scaling=args.plasma_scaling,
        aircraft=args.aircraft_vehicle,
        paper_body_force_N_per_m=args.body_force,
        paper_power_W_per_m=args.power,
        **_criteria(args),
    )
    if args.airspeeds is None and args.alphas is None:
        result = size_point(problem).to_dict()
        if args.json:
            print(json.dumps(result, allow_nan=False))
            return EXIT_OK
        print(result["reason"])
        k = result["multiplier"]
        if k is not None:
            print(f"  multiplier          {k:.4g} (status: {result['status']})")
            _print_physical(result)
            print(
                f"  strip lift increment dC_z: today {result['delta_cz_today']:.4f}, required "
                f"{result['delta_cz_required']:.4f} (tunnel-data terms "
                f"{result['delta_cz_table_required']:.4f})"
            )
            print(
                f"  momentum coefficient C_mu: today {100 * result['cmu_today']:.3f} % "
                f"(the R1-calibrated body force), required {100 * result['cmu_required']:.3f} % "
                f"({result['cmu_ratio_required']:.3g} x the 15 m/s data's; "
                + ("within" if result["within_cmu_saturation"] else "BEYOND")
                + " the model's C_mu saturation)"
            )
            print(
                f"  achievable (dC_z = {achievable:g}): x{result['achievable_multiplier']:.3g};"
                f" required / achievable = {result['multiplier_over_achievable']:.3g}"
            )
        print(f"  {result['flights']} JSBSim flights")
        return EXIT_OK
    if args.out is None:
        raise InputError("--out is required with --airspeeds / --alphas (the map's folder)")
    speeds = (
        parse_range(args.airspeeds, "--airspeeds")
        if args.airspeeds is not None
        else (args.airspeed,)
    )
    alphas = parse_range(args.alphas, "--alphas") if args.alphas is not None else (args.alpha,)
    study = SizingStudy(problem, speeds, alphas)
    grid = run_sizing(study, args.out, _execution(args))
    from pathlib import Path

    from plasma_fcs.outputs import OutputFiles
    from plasma_fcs.studies.results import json_records

    out = Path(args.out)
    targets = {n: out / n for n in ("sizing.csv", "sizing.png", "summary.json")}
    counts = {
        s: int((grid.table["status"] == s).sum()) for s in ("already met", "sized", "unreachable")
    }
    summary = {
        "kind": "sizing",
        "level": problem.level,
        "criterion": problem.criterion,
        "dynamics": problem.dynamics,
        "criteria": problem.criteria,
        "reference_span_m": problem.reference_span_m,
        "scaling": problem.scaling().to_dict(),
        "achievable_delta_cz": achievable,
        "points": len(grid.table),
        "status": counts,
        "rows": json_records(grid.table),
    }
    with OutputFiles(targets) as files:
        grid.table.to_csv(files.temporary("sizing.csv"), index=False)
        grid.figure().savefig(files.temporary("sizing.png"), format="png", dpi=110)
        files.temporary("summary.json").write_text(
            json.dumps(summary, indent=2, allow_nan=False) + "\n"
        )
        files.commit()
    if args.json:
        print(json.dumps(summary, allow_nan=False))
        return EXIT_OK
    print(
        f"Level {problem.level} {problem.criterion}, {problem.dynamics} dynamics, "
        f"{len(grid.table)} points: " + ", ".join(f"{k}: {v}" for k, v in counts.items())
    )
    for _, row in grid.table.iterrows():
        k = row["multiplier"]
        shown = "-" if not math.isfinite(k) else f"x{k:.3g}"
        force = row["body_force_required_N_per_m"]
        newtons = "" if not math.isfinite(force) else f"  {force:.3g} N/m"
        note = "  (extrapolated)" if row["table_note"].startswith("extrapolated") else ""
        print(
            f"  {row['airspeed_m_s']:5g} m/s {row['alpha_deg']:5g} deg  {row['status']:12s} "
            f"{shown:>9s}{newtons}{note}"
        )
    print(f"written to {args.out}/sizing.csv, sizing.png, summary.json")
    return EXIT_OK


def _print_physical(result: dict) -> None:
    """The single point's answer in body force, power, and the closed form beside it."""
    k, closed = result["multiplier"], result["multiplier_closed_form"]
    if closed is not None and result["dynamics"] == "paper":
        print(
            f"  closed form x{closed:.4g} (no roll damping: phi = k M t^2 / 2 I, exact but for "
            "the time step; the verdict uses the flown answer)"
        )
    elif closed is not None:
        print(
            f"  first-order closed form x{closed:.4g} against the strip model's x{k:.4g} (a "
            "rigid roll I p' = k M - D p; the verdict uses the flown strip model, whose rising "
            "wing loses angle of attack on its plasma strips, alpha - p y / U, and whose plasma "
            "lags)"
        )
    if result["criteria"] == "froude":
        print(
            f"  limit {result['limit']:.4g} (Froude-scaled from {result['limit_unscaled']:.4g}, "
            f"b = {result['span_m']:g} m, b_ref = {result['reference_span_m']:g} m)"
        )
    print(
        f"  body force per metre of span: paper's actuator "
        f"{result['body_force_tunnel_N_per_m']:.3g} N/m (estimated), calibrated to R1 "
        f"{result['body_force_today_N_per_m']:.3g} N/m, required "
        f"{result['body_force_required_N_per_m']:.3g} N/m; per electrode (19 in series) "
        f"{result['body_force_per_electrode_required_N_per_m']:.3g} N/m, "
        f"{result['placement']}"
    )
    print(
        f"  power of one bank: today {result['power_today_W']:.4g} W, required "
        f"{result['power_required_W']:.4g} W (power per metre proportional to body force, assumed)"
    )
    print(f"  required increment in tunnel terms: {result['table_note']}")
