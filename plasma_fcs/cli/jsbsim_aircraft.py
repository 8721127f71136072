"""``plasma-fcs trim`` and ``plasma-fcs modes`` for a JSBSim aircraft (``--aircraft c172x``, or a
folder): printing and JSON only; the work is `plasma_fcs.runs.aircraft`'s."""

from __future__ import annotations

import argparse
import json
import math

from plasma_fcs.cli.common import EXIT_OK
from plasma_fcs.errors import InputError, check_range

__all__ = ["modes_jsbsim", "trim_jsbsim"]

#: The default altitude of a JSBSim aircraft's trim, m (clear of the ground for every shipped one).
DEFAULT_ALTITUDE_M = 1000.0


def _conditions(args: argparse.Namespace, vehicle):
    from plasma_fcs.fdm.aircraft import AIRSPEED_RANGE_M_S, ALTITUDE_RANGE_M, FLIGHT_PATH_RANGE_DEG

    if getattr(args, "sweep", None) is not None or getattr(args, "plot", None) is not None:
        raise InputError(
            f"--sweep and --plot: the trim envelope is the plasma UAVs'; for {vehicle.name} "
            "trim one --airspeed at a time"
        )
    airspeed = check_range("--airspeed", args.airspeed, *AIRSPEED_RANGE_M_S)
    altitude = DEFAULT_ALTITUDE_M if args.altitude is None else args.altitude
    altitude = check_range("--altitude", altitude, *ALTITUDE_RANGE_M)
    gamma = 0.0 if args.flight_path_deg is None else args.flight_path_deg
    gamma = check_range("--flight-path-deg", gamma, *FLIGHT_PATH_RANGE_DEG)
    if gamma and not vehicle.engines:
        raise InputError(
            f"--flight-path-deg: {vehicle.name} has no engine: its flight path at an airspeed is "
            "its glide angle, which the trim finds (leave --flight-path-deg out)"
        )
    return airspeed, altitude, gamma


def _trimmed(args, vehicle):
    from plasma_fcs.runs.aircraft import trim_aircraft

    airspeed, altitude, gamma = _conditions(args, vehicle)
    return trim_aircraft(vehicle, airspeed, altitude, gamma, verbose=args.verbose)


def trim_jsbsim(args: argparse.Namespace, vehicle) -> int:
    """Trim and print (or JSON) the state and its controls."""
    _, point = _trimmed(args, vehicle)
    if args.json:
        print(json.dumps(point.to_dict(), allow_nan=False))
        return EXIT_OK
    print(
        f"{vehicle.name} trimmed at {point.airspeed_m_s:.3f} m/s true airspeed, "
        f"{point.altitude_m:.1f} m (FGTrim, {point.mode} trim):"
    )
    throttle = f"{point.throttle:9.4f}" if vehicle.engines else "      n/a (no engine)"
    print(
        f"  alpha        {point.alpha_deg:9.4f} deg\n"
        f"  theta        {point.theta_deg:9.4f} deg\n"
        f"  flight path  {point.flight_path_deg:9.4f} deg\n"
        f"  bank         {point.phi_deg:9.4f} deg, sideslip {point.beta_deg:.4f} deg\n"
        f"  elevator     {point.elevator_deg:9.4f} deg, pitch trim {point.pitch_trim:.4f}\n"
        f"  aileron      {point.aileron_deg:9.4f} deg ({point.aileron:.4f})\n"
        f"  rudder       {point.rudder_deg:9.4f} deg ({point.rudder:.4f})\n"
        f"  throttle     {throttle}\n"
        f"  residuals    u-dot {point.udot_m_s2:.2e} m/s^2, w-dot {point.wdot_m_s2:.2e} m/s^2, "
        f"q-dot {point.qdot_rad_s2:.2e} rad/s^2"
    )
    if point.assumed_zero:
        print(
            "  held at 0 (read by the model, defined only by FlightGear): "
            + ", ".join(point.assumed_zero)
        )
    return EXIT_OK


def modes_jsbsim(args: argparse.Namespace, vehicle) -> int:
    """Trim, linearise, cross-check and grade; print (or JSON) the modes and their Levels."""
    from plasma_fcs.grading.milspec import CATEGORIES
    from plasma_fcs.runs.aircraft import aircraft_modes, grade_aircraft
    from plasma_fcs.runs.flight_class import vehicle_class

    aircraft, point = _trimmed(args, vehicle)
    result = aircraft_modes(aircraft)
    weight_kg = point.weight_N / 9.80665
    rule = vehicle_class(vehicle, args.flight_class, weight_kg)
    flight_class, said = rule.flight_class, rule.reason
    grades = [
        dict(c.to_dict(), category=cat, level=c.level_label)
        for cat in CATEGORIES
        for c in grade_aircraft(result, flight_class, cat)
    ]
    m = result.modes
    if args.json:
        out = dict(m.to_dict(), trim=point.to_dict(), n_alpha_g_per_rad=result.n_alpha_g_per_rad)
        out["nonlinear"] = [c.to_dict() for c in result.checks]
        out["flight_class"] = flight_class
        out["class_rule"] = said
        out["milspec"] = grades
        print(json.dumps(out, allow_nan=False))
        return EXIT_OK
    print(
        f"{vehicle.name} at {point.airspeed_m_s:.2f} m/s, {point.altitude_m:.0f} m, alpha "
        f"{point.alpha_deg:.3f} deg ({point.mode} trim; the linearisation's roots, Prony fits of "
        "the nonlinear response in brackets)"
    )
    fits = {}
    for c in result.checks:
        fits.setdefault(c.mode, []).append(c)
    for c in result.checks:
        print(
            f"  {c.mode:13s} {c.linear.real:9.4f} {c.linear.imag:+9.4f}i 1/s  "
            f"[{c.fitted.real:9.4f} {c.fitted.imag:+9.4f}i, {c.relative_error:6.2%}]"
        )
    if math.isfinite(m.roll_tau_s):
        print(f"  tau_R = {m.roll_tau_s:.4f} s, spiral root {m.spiral_root_1_s:.5f} 1/s")
    else:
        rs = m.roll_spiral
        print(
            f"  roll and spiral coalesced: roll-spiral zeta {rs.zeta:.4f}, omega "
            f"{rs.omega_rad_s:.4f} rad/s"
        )
    if m.short_period is None:
        print(
            "  short period split into two real roots: "
            + ", ".join(f"{r:.4f}" for r in m.short_period_roots)
            + " 1/s"
        )
    print(
        f"  n/alpha {result.n_alpha_g_per_rad:.3f} g/rad; |phi/beta|_d "
        f"{m.dutch_roll_phi_beta if m.dutch_roll_phi_beta is not None else float('nan'):.3f}"
    )
    print(f"MIL-F-8785C, Class {flight_class} ({said}):")
    for g in grades:
        value = "n/a" if g["value"] is None else f"{g['value']:.4g} {g['unit']}"
        print(
            f"  Cat {g['category']} {g['criterion']:24s} {value:>20s}  Level {g['level']:8s} "
            f"{g['reference']}"
        )
    return EXIT_OK
