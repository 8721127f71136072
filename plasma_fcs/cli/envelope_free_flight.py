"""``envelope`` and ``size`` on a free-flight vehicle (`plasma_fcs.studies.envelope_free_flight`):
trimmed at each airspeed instead of a rig's airspeed x alpha grid, so the rig's flags that mean
nothing in free flight are refused, each in one line saying why and what to use instead."""

from __future__ import annotations

import json
import math

from plasma_fcs.cli.applies import check_speed_range_applies
from plasma_fcs.cli.common import EXIT_OK, given
from plasma_fcs.errors import InputError

__all__ = ["envelope_free_flight", "size_free_flight_command"]

_TRIM = "flies free (it trims its own angle of attack at each airspeed)"
#: envelope's rig flags: (dest, flag, why it does not apply in free flight and what does)
_ENVELOPE_RIG_ONLY = (
    ("alphas", "--alphas", _TRIM + "; give --airspeeds"),
    ("law", "--law", "flies free, where envelope grades the held full command and the modes "
     "(fly a law with montecarlo or sweep --aircraft)"),
    ("target", "--target", "flies free, where envelope grades no closed-loop t63 (fly one with "
     "sweep --aircraft --targets)"),
    ("hold", "--hold", "flies free, where the held command lasts the modes' 6 s"),
)  # fmt: skip
#: size's rig flags
_SIZE_RIG_ONLY = (
    ("alpha", "--alpha", _TRIM + "; give --airspeed"),
    ("alphas", "--alphas", _TRIM + "; give --airspeed"),
    ("airspeeds", "--airspeeds", "flies free, where size answers one airspeed (give --airspeed; "
     "envelope --airspeeds grades several)"),
    ("law", "--law", "flies free, where size flies the held full command (no law)"),
    ("achievable_delta_cz", "--achievable-delta-cz", "flies free, where the answer is a "
     "multiplier on its plasma authority, not the rig's section-data lift increment"),
    ("body_force", "--body-force", "flies free, where the answer is a multiplier on its "
     "plasma authority (its body force per metre times the multiplier)"),
    ("power", "--power", "flies free, where the answer is a multiplier on its plasma authority"),
    ("out", "--out", "flies free, where size answers one airspeed and writes nothing"),
)  # fmt: skip


def _refuse_rig_flags(args, flags) -> None:
    vehicle = args.aircraft_vehicle
    for dest, flag, why in flags:
        if given(args, dest):
            vehicle.refuse(flag, why)
    if given(args, "dynamics") and args.dynamics != "physical":
        vehicle.refuse("--dynamics", "flies free (free flight is the physical dynamics)")


def _free_flight_class(args) -> str | None:
    """``--class`` as given; left out, None: the vehicle's by its weight and kind (the parser's
    default is the rig's Class I)."""
    return args.flight_class if given(args, "flight_class") else None


#: A JSBSim aircraft's default envelope, as fractions of its reference airspeed (the rig's
#: 8:30:2 m/s default is the paper's tunnel regime: a Cessna does not trim below 22 m/s).
REFERENCE_AIRSPEED_FRACTIONS = (0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4)


def default_airspeeds_m_s(vehicle) -> tuple[float, ...]:
    """The envelope's airspeeds when ``--airspeeds`` is left out, m/s: the parser's default on
    the project's own vehicles; on a JSBSim aircraft with plasma retrofitted, 0.6 to 1.4 times
    its reference airspeed (rounded to 1 m/s), inside its own range."""
    from plasma_fcs.runs.case import airspeed_range_m_s
    from plasma_fcs.studies.definitions import parse_range
    from plasma_fcs.studies.envelope import DEFAULT_AIRSPEEDS
    from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle

    if not isinstance(vehicle, JSBSimVehicle):
        return tuple(parse_range(DEFAULT_AIRSPEEDS, "--airspeeds"))
    low, high = airspeed_range_m_s(vehicle)
    speeds = (round(f * vehicle.reference_airspeed_m_s) for f in REFERENCE_AIRSPEED_FRACTIONS)
    return tuple(sorted({float(v) for v in speeds if low < v <= high}))


def envelope_free_flight(args, criteria, execution) -> int:
    """``envelope --aircraft FREE_FLIGHT_VEHICLE``: trim, modes and roll performance graded at
    each airspeed; writes OUT/envelope.csv, envelope.png, summary.json."""
    from pathlib import Path

    from plasma_fcs.studies.definitions import parse_range
    from plasma_fcs.studies.envelope_free_flight import (
        FreeFlightEnvelopeStudy,
        free_flight_envelope,
        write_free_flight_envelope,
    )

    _refuse_rig_flags(args, _ENVELOPE_RIG_ONLY)
    vehicle = args.aircraft_vehicle
    vehicle.check_supports("plasma", "--aircraft")
    check_speed_range_applies(args, _free_flight_class(args), (args.category,))
    speeds = (
        parse_range(args.airspeeds, "--airspeeds")
        if given(args, "airspeeds")
        else default_airspeeds_m_s(vehicle)
    )
    study = FreeFlightEnvelopeStudy(
        vehicle,
        speeds,
        flight_class=_free_flight_class(args),
        category=args.category,
        speed_range=args.speed_range,
        dt_s=args.dt,
        plasma_scaling=args.plasma_scaling,
        **criteria(args),
    )
    table = free_flight_envelope(study, Path(args.out), execution(args))
    summary = write_free_flight_envelope(study, table, Path(args.out))
    if args.json:
        print(json.dumps(summary, allow_nan=False))
        return EXIT_OK
    print(
        f"envelope of {vehicle.name} in free flight: {len(speeds)} airspeeds, "
        f"{study.class_rule}, Category {study.category}, {study.criteria} criteria"
    )
    for speed, rows in table.groupby("airspeed_m_s", sort=False):
        graded = ", ".join(
            f"{r.criterion} {r.level_label}" for r in rows.itertuples() if r.level_label != "-"
        )
        if rows["criterion"].iloc[0] == "trim":
            print(f"  {speed:5g} m/s: no trim ({rows['reason'].iloc[0]})")
            continue
        print(f"  {speed:5g} m/s (trim alpha {rows['trim_alpha_deg'].iloc[0]:.2f} deg): {graded}")
    print(f"written to {args.out}/envelope.csv, envelope.png, summary.json")
    return EXIT_OK


def size_free_flight_command(args, criteria) -> int:
    """``size --aircraft FREE_FLIGHT_VEHICLE``: the multiplier on its plasma authority that
    meets the roll performance's Level in free flight, flown, with the closed form beside it."""
    from plasma_fcs.errors import check_range
    from plasma_fcs.grading.scaling import CriteriaScaling
    from plasma_fcs.runs.simulate_free_flight import ALTITUDE_RANGE_M
    from plasma_fcs.studies.envelope_free_flight import size_free_flight

    _refuse_rig_flags(args, _SIZE_RIG_ONLY)
    for dest in ("resume", "force", "workers", "scheduler"):
        if given(args, dest):
            raise InputError(
                f"--{dest.replace('_', '-')} does not apply to a free-flight size: it answers "
                "one airspeed, flown in this process"
            )
    if args.criterion != "roll_performance":
        args.aircraft_vehicle.refuse(
            "--criterion",
            f"flies free, where size sizes roll_performance only ({args.criterion} is graded by "
            "envelope --aircraft; tau_R and the modes do not grow with the plasma)",
        )
    vehicle = args.aircraft_vehicle
    vehicle.check_supports("plasma", "--aircraft")
    chosen = criteria(args)
    altitude_m = 100.0 if args.altitude is None else args.altitude
    check_range("--altitude", altitude_m, *ALTITUDE_RANGE_M)
    categories = (args.category,) if given(args, "category") else ("A", "B", "C")
    check_speed_range_applies(args, _free_flight_class(args), categories)
    results = [
        size_free_flight(
            vehicle,
            level=args.level,
            airspeed_m_s=args.airspeed,
            altitude_m=altitude_m,
            flight_class=_free_flight_class(args),
            category=category,
            speed_range=args.speed_range,
            plasma_scaling=args.plasma_scaling,
            scaling=CriteriaScaling(chosen["criteria"], vehicle.span_m, chosen["reference_span_m"]),
        )
        for category in categories
    ]
    if args.json:
        out = [result.to_dict() for result in results]
        print(json.dumps(out[0] if len(out) == 1 else out, allow_nan=False))
        return EXIT_OK
    first = results[0]
    print(
        f"size of {vehicle.name} in free flight at {first.airspeed_m_s:g} m/s, "
        f"{altitude_m:g} m: "
        f"{first.class_rule}; today's actuator {vehicle.plasma_body_force_N_per_m:.4g} N/m, "
        f"{vehicle.plasma_power_W_per_m:.4g} W/m, C_mu / C_mu_ref {first.cmu_ratio:.3g} at the "
        f"trim; physical bound x{first.multiplier_bound:.4g} (C_l 2 over a half wing)"
    )
    for result in results:
        print(result.reason)
        k = result.multiplier
        if not math.isfinite(k):
            print(f"  multiplier: none up to the physical bound x{result.multiplier_bound:.4g}")
        else:
            verdict = (
                "a body force reaches it"
                if result.body_force_reachable
                else "NO body force reaches it: beyond the C_mu model's saturation "
                f"(x{k:.4g} times C_mu / C_mu_ref {result.cmu_ratio:.3g} = {k * result.cmu_ratio:.3g} > 4)"
            )
            print(
                f"  multiplier on today's plasma authority: x{k:.4g} (status: {result.status}): "
                f"body force {result.body_force_N_per_m:.4g} N/m, power "
                f"{result.power_W_per_m:.4g} W/m; {verdict}"
            )
        print(
            f"  first-order closed form x{result.multiplier_closed_form:.4g} (a rigid roll "
            f"I p' = k M - D p from the trim: M = {result.moment_Nm:.4g} N m, a = M / I = "
            f"{result.authority_rad_s2:.4g} rad/s^2, tau_R = {result.roll_tau_s:.4g} s; the "
            "verdict uses the flown free flight, with its sideslip, Dutch roll and turn); "
            f"{result.flights} JSBSim flights"
        )
    return EXIT_OK
