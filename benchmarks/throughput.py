"""Steps per second: bare JSBSim stepping vs the closed loop with each Python law.

Both run on the same model in the same process, interleaved: each repeat times bare stepping,
then every law, then bare stepping again, and a law's ratio in that repeat is its steps/s over
the mean bare steps/s of the two bare runs around it (a slow drift of the machine's load cancels
to first order). The answer is the median of the repeats' ratios, printed with their spread
(lowest-highest) and the load average at the start and the end: the machines are shared, and a
ratio whose spread straddles a target does not meet it. The times are the process's CPU time,
not the wall clock (on a shared machine the wall clock counts the time other processes held the
core). The ratio of each law is printed on a line of its own::

    python benchmarks/throughput.py [--steps N] [--repeats R] [--vehicle rig|uav]
                                    [--laws NAME,...] [--turbulence LEVEL]
                                    [--aircraft NAME|FILE.toml] [--damped]

``--aircraft`` flies another vehicle of the chosen kind: a built-in name or an airframe
description (built on the fly, as ``plasma-fcs --aircraft FILE.toml`` does; issue 19: a built
UAV keeps closed_loop/bare >= 0.85; "bare" is the same built model stepped with no Python law).
``--vehicle uav`` measures the same on the free-flight UAV, trimmed at 15 m/s, whose loop also
records theta, psi, beta, alpha, altitude and airspeed. ``--turbulence light`` (issue 13) flies
both in JSBSim's MIL-F-8785C turbulence with the JSBSim inner loops on, and times bare stepping in
still air too: target closed_loop/bare_still_air >= 0.85 (turbulence, inner loops, the Python law
and the history together cost at most 15 % of a still-air JSBSim step).

``--damped`` flies the damped roll: the rig in its physical dynamics (the UAV has no other) with
the vehicle's default plasma lag at 15 m/s, and the compensated and adaptive laws built on that
roll mode (its tau, the rig's I_x / -L_p or the UAV's linearisation, and the lag), as the
physical-dynamics cases and the gust runs build them (`plasma_fcs.runs.simulate.law_for`); without
it they are built for the paper's dynamics (the lattice), whatever the vehicle. The law
``adaptive_general`` is the adaptive law through its general ``__call__`` (no hot-loop form),
for a ratio of the two in the same run.

Targets: closed_loop/bare >= 0.85 for the paper law (the Python law, three property reads, one
write and the history recording cost at most 15 % of a JSBSim step), >= 0.80 for the compensated
law (issue 9: its prediction and candidate search cost at most 5 % more).

What bounds the ratio: the Python side of a step is a fixed cost (on the UAV about 1.9 us: the
law, nine property reads, one write and ten stores into the history), so a cheaper model step
lowers the ratio while it raises the steps per second.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import time

import numpy as np

from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.laws.adaptive import AdaptiveLaw, adaptive_law
from plasma_fcs.laws.bang_bang import damped_law, hold_law, paper_law
from plasma_fcs.laws.compensated import compensated_law
from plasma_fcs.runs.turbulence import parse_turbulence
from plasma_fcs.vehicles.builtin import plasma_uav, plasma_wing


class _GeneralAdaptive(AdaptiveLaw):
    """The adaptive law flown through its general ``__call__``: no hot-loop form (the door then
    calls the law itself, with no wrapper's call in between)."""

    def reset(self) -> None:
        super().reset()
        self.fast_call = None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=200_000)
    parser.add_argument("--repeats", type=int, default=7)
    parser.add_argument("--vehicle", choices=("rig", "uav"), default="rig")
    parser.add_argument(
        "--turbulence",
        default=None,
        metavar="LEVEL",
        help="uav only: fly both in MIL-F-8785C turbulence with the inner loops on "
        "(light, moderate, severe or W20 in kt), and also time bare stepping "
        "in still air",
    )
    parser.add_argument("--aircraft", default=None, metavar="NAME|FILE.toml")
    parser.add_argument(
        "--damped",
        action="store_true",
        help="the damped roll: the rig's physical dynamics with the plasma lag, and the "
        "compensated and adaptive laws built on that roll mode",
    )
    parser.add_argument(
        "--laws",
        default="paper,hold,damped,compensated,adaptive",
        metavar="NAME,...",
        help="the laws to time, comma-separated (default all five; adaptive_general: the "
        "adaptive law's general path)",
    )
    args = parser.parse_args()
    if args.repeats < 1 or args.steps < 1:
        parser.error("--steps and --repeats must be at least 1")
    aircraft = None
    if args.aircraft is not None:
        from plasma_fcs.vehicles.resources import vehicle_of

        aircraft = vehicle_of(args.aircraft)

    calm_rig = None
    lag = 0.0
    if args.damped:
        default = plasma_uav if args.vehicle == "uav" else plasma_wing
        lag = (aircraft or default).default_plasma_lag_s(15.0)
    if args.vehicle == "uav":
        bare_rig = FreeFlight(airspeed_m_s=15.0, dt_s=0.001, aircraft=aircraft, plasma_lag_s=lag)
        loop_rig = FreeFlight(airspeed_m_s=15.0, dt_s=0.001, aircraft=aircraft, plasma_lag_s=lag)
        if args.turbulence is not None:
            turbulence = parse_turbulence(args.turbulence)
            calm_rig = FreeFlight(airspeed_m_s=15.0, dt_s=0.001, aircraft=aircraft)
            for vehicle in (bare_rig, loop_rig):
                vehicle.set_turbulence(turbulence.w20_fps, turbulence.severity, 1)
                vehicle.set_autopilot(True)
    else:
        dynamics = "physical" if args.damped else "paper"
        bare_rig, loop_rig = (
            Rig(
                alpha_deg=12.0,
                airspeed_m_s=15.0,
                dt_s=0.001,
                aircraft=aircraft,
                dynamics=dynamics,
                plasma_lag_s=lag,
            )
            for _ in range(2)
        )
    a = loop_rig.nominal_authority_rad_s2
    # the laws' model of the roll: the lattice, or the damped roll mode with the lag
    tau = loop_rig.roll_time_constant_s() if args.damped else math.inf
    factories = {
        "paper": lambda: paper_law(a),
        "hold": lambda: hold_law(a, math.radians(0.05)),
        "damped": lambda: damped_law(a, 0.2),
        "compensated": lambda: compensated_law(a, 0.001, tau, lag),
        "adaptive": lambda: adaptive_law(a, 0.001, tau, lag),
        "adaptive_general": lambda: _GeneralAdaptive(a, 0.001, tau, lag),
    }
    names = [name.strip() for name in args.laws.split(",") if name.strip()]
    unknown = sorted(set(names) - set(factories))
    if unknown or not names:
        parser.error(f"--laws takes names from {', '.join(factories)}; got {args.laws!r}")
    laws = {name: factories[name]() for name in names}
    targets = np.full(args.steps + 1, math.radians(10.0))

    def bare_time(rig) -> float:
        rig.start(1.0)
        t0 = time.process_time()
        rig.step_bare(args.steps)
        return time.process_time() - t0

    load_start = os.getloadavg()[0]
    bare, calm, closed = [], [], {name: [] for name in laws}
    ratios = {name: [] for name in laws}
    calm_ratios = {name: [] for name in laws}
    for _ in range(args.repeats):
        calm_before = bare_time(calm_rig) if calm_rig is not None else None
        before = bare_time(bare_rig)
        times = {}
        for name, law in laws.items():
            t0 = time.process_time()
            loop_rig.fly(law, targets)
            times[name] = time.process_time() - t0
        after = bare_time(bare_rig)
        bare += [before, after]
        around = 0.5 * (before + after)
        if calm_rig is not None:
            calm_after = bare_time(calm_rig)
            calm += [calm_before, calm_after]
            calm_around = 0.5 * (calm_before + calm_after)
        for name, elapsed in times.items():
            closed[name].append(elapsed)
            ratios[name].append(around / elapsed)
            if calm_rig is not None:
                calm_ratios[name].append(calm_around / elapsed)
    load_end = os.getloadavg()[0]

    def spread(values: list[float]) -> str:
        return f"{statistics.median(values):.3f} (spread {min(values):.3f}-{max(values):.3f})"

    bare_rate = args.steps / statistics.median(bare)
    print(
        f"{args.repeats} interleaved repeats of {args.steps:,} steps; load average "
        f"{load_start:.2f} at the start, {load_end:.2f} at the end"
    )
    print(f"bare JSBSim stepping: {bare_rate:,.0f} steps/s ({1e6 / bare_rate:.2f} us/step, median)")
    for name, times in closed.items():
        rate = args.steps / statistics.median(times)
        print(f"closed loop ({name} law, history): {rate:,.0f} steps/s ({1e6 / rate:.2f} us/step)")
        print(f"{args.vehicle} {name}: closed_loop/bare = {spread(ratios[name])}")
        if calm:
            print(
                f"{args.vehicle} {name} in turbulence: closed_loop/bare_still_air = "
                f"{spread(calm_ratios[name])}"
            )
    if calm:
        print(
            f"turbulence and inner loops: bare/bare_still_air = "
            f"{statistics.median(calm) / statistics.median(bare):.3f}"
        )


if __name__ == "__main__":
    main()
