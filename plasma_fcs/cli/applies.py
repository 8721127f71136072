"""Flags that do not apply are refused, never ignored.

A flag the user gave (`plasma_fcs.cli.common.given`) that would change nothing is refused with
its reason, in one line (exit status 2): a rig-only setting on a free-flight vehicle (asked of
the vehicle, `plasma_fcs.vehicles.vehicle.Vehicle.check_kind`), a seed of something not
flown, a setting of a law not chosen. A flag left at its default is never refused.
"""

from __future__ import annotations

import argparse

from plasma_fcs.cli.common import given
from plasma_fcs.errors import InputError
from plasma_fcs.vehicles import builtin

__all__ = [
    "check_compare",
    "check_sensor_seed",
    "check_simulate",
    "check_size",
    "check_speed_range_applies",
    "check_study_vehicle",
]


def _vehicle(args: argparse.Namespace):
    return builtin.vehicle(args.aircraft)


def check_simulate(args: argparse.Namespace, turbulence_active: bool) -> None:
    """Refuse the ``simulate`` flags given that the run would ignore.

    Raises
    ------
    InputError
        Naming the flag and why it does not apply.
    """
    vehicle = _vehicle(args)
    if vehicle.kind == "free_flight":
        # free flight trims its own angle of attack and flies the physical dynamics
        if given(args, "alpha"):
            vehicle.refuse("alpha_deg", "flies free (it trims its own angle of attack)")
        if given(args, "dynamics") and args.dynamics != "physical":
            vehicle.refuse("dynamics", "flies free (free flight is the physical dynamics)")
    if given(args, "altitude") and vehicle.kind == "rig":
        vehicle.refuse(
            "--altitude",
            "flies on the roll rig, whose freestream is the tunnel's (it applies to free "
            "flight vehicles)",
        )
    if given(args, "coordination"):
        vehicle.check_kind("free_flight", "coordination")
        if not turbulence_active:
            raise InputError(
                "--coordination needs --turbulence (the turn coordinator flies only with the "
                "turbulence's inner loops)"
            )
    if given(args, "turbulence_seed") and not turbulence_active:
        raise InputError("--turbulence-seed needs --turbulence (it chooses the gust field)")
    if given(args, "hold_band") and args.law != "hold":
        raise InputError(
            f"--hold-band applies to --law hold only (the {args.law} law has no hold band)"
        )


def check_speed_range_applies(
    args: argparse.Namespace, flight_class: str | None, categories
) -> None:
    """Refuse ``--speed-range`` where no graded Category's table has speed ranges.

    Only Classes III and IV, in Categories A and B, have more than one roll-performance row
    (MIL-F-8785C Tables IXb, IXf); anywhere else the speed range given would be silently
    ignored (`plasma_fcs.grading.milspec.check_speed_range`).

    Parameters
    ----------
    args : argparse.Namespace
        The command's arguments (``speed_range``; on a free-flight vehicle,
        ``aircraft_vehicle``).
    flight_class : str or None
        The Class graded; None: a free-flight vehicle's own, by its weight and kind (the
        Class its study will grade, `plasma_fcs.runs.flight_class.vehicle_class`).
    categories : iterable of str
        The Categories the command grades.

    Raises
    ------
    InputError
        A bad Class or Category, or a speed range that no Category graded uses.
    """
    from plasma_fcs.grading.milspec import check_class, check_speed_range

    if args.speed_range is None:
        return
    if flight_class is None:
        from plasma_fcs.runs.flight_class import vehicle_class

        flight_class = vehicle_class(args.aircraft_vehicle).flight_class
    categories = tuple(categories)
    for category in categories:  # a bad Class is named as such, not as a speed range's
        check_class(flight_class, category)
    check_speed_range(flight_class, categories, args.speed_range)


def check_sensor_seed(args: argparse.Namespace, sensors) -> None:
    """Refuse ``--sensor-seed`` given without sensor noise (it seeds only the noise)."""
    if given(args, "sensor_seed") and not (sensors.noise_phi_deg or sensors.noise_p_deg_s):
        raise InputError("--sensor-seed needs --sensor-noise (it seeds the sensor noise)")


def check_size(args: argparse.Namespace) -> None:
    """Refuse ``size`` flags given that the command would ignore: a single point's --airspeed or
    --alpha beside a grid, and --out without a grid (a single point writes nothing)."""
    grid = args.airspeeds is not None or args.alphas is not None
    if grid:
        for dest, flag, axis in (
            ("airspeed", "--airspeed", "--airspeeds"),
            ("alpha", "--alpha", "--alphas"),
        ):
            if given(args, dest):
                raise InputError(
                    f"{flag} sets a single point and does not apply to a grid "
                    f"(--airspeeds/--alphas); give the grid's {axis} instead"
                )
    else:
        for dest in ("out", "resume", "force", "workers", "scheduler"):
            if given(args, dest):
                raise InputError(
                    f"--{dest} applies to a grid only (--airspeeds/--alphas); a single point "
                    "writes nothing and flies in this process"
                )


#: ``compare`` flags that only one of its two studies reads: the laws' line (--targets, --alphas,
#: --hold-band) or the scenario comparison (--scenarios: --runs, --seed).
_LINE_ONLY = {"targets": "--targets", "alphas": "--alphas", "hold_band": "--hold-band"}
_SCENARIOS_ONLY = {"runs": "--runs", "seed": "--seed"}


def check_compare(args: argparse.Namespace) -> None:
    """Refuse the ``compare`` flags given that the chosen study does not read."""
    if args.scenarios:
        for dest, flag in _LINE_ONLY.items():
            if given(args, dest):
                raise InputError(
                    f"{flag} does not apply to --scenarios (the scenarios fly their own cases)"
                )
    else:
        for dest, flag in _SCENARIOS_ONLY.items():
            if given(args, dest):
                raise InputError(f"{flag} applies to --scenarios only")


def check_study_vehicle(args: argparse.Namespace) -> None:
    """Refuse a vehicle without plasma banks; on a free-flight vehicle, refuse the rig's flags given (``--alpha``, ``--alphas``,
    ``--dynamics paper``: the trim sets the angle of attack, and free flight is the physical
    dynamics), and set their defaults to free flight's (the physical dynamics, no alpha line).

    Raises
    ------
    InputError
        Naming the flag and why it does not apply.
    """
    vehicle = args.aircraft_vehicle
    vehicle.check_supports("plasma", "--aircraft")  # a JSBSim aircraft without a retrofit
    if vehicle.kind != "free_flight":
        return
    for dest, flag in (("alpha", "--alpha"), ("alphas", "--alphas")):
        if given(args, dest):
            vehicle.refuse(
                flag,
                "flies free (it trims its own angle of attack at --airspeed; sweep --targets, "
                "or grade airspeeds with envelope --airspeeds)",
            )
    if hasattr(args, "dynamics"):
        if given(args, "dynamics") and args.dynamics != "physical":
            vehicle.refuse("--dynamics", "flies free (free flight is the physical dynamics)")
        args.dynamics = "physical"
    if hasattr(args, "alphas"):
        args.alphas = None  # no alpha line in free flight
