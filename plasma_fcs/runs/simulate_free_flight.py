"""One roll of the plasma UAV in free flight (``plasma-fcs simulate --vehicle uav``).

The same case, law and metrics as a rig run (`plasma_fcs.runs.simulate`), flown from level trim at the
case's airspeed instead of on the rig: elevator and throttle held at trim, the plasma under the
law. The case's angle of attack does not apply (the trim sets it); its dynamics are the physical
ones (strip theory with roll damping: free flight has no undamped counterpart), so its default
plasma lag is 2 c / U as on the rig's physical dynamics.
"""

from __future__ import annotations

import dataclasses
import math

from plasma_fcs.errors import check_range
from plasma_fcs.fdm.aircraft import ALTITUDE_RANGE_M
from plasma_fcs.fdm.free_flight import FreeFlight
from plasma_fcs.fdm.history import history_frame
from plasma_fcs.grading.metrics import minimum_time_damped_s, step_metrics
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import RunResult, fly_trace
from plasma_fcs.vehicles.builtin import plasma_uav
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "ALTITUDE_RANGE_M",
    "DEFAULT_ALTITUDE_M",
    "free_flight_case",
    "free_flight_vehicle",
    "simulate_uav",
]

#: The trim altitude of a free-flight run, m: `FreeFlight`'s default (clear of the ground, in the
#: sea-level air the paper's tunnel data were taken in, within 1 % of its density).
DEFAULT_ALTITUDE_M = 100.0


def free_flight_case(case: Case) -> Case:
    """The case as free flight flies it: physical dynamics, wind-axis roll."""
    return dataclasses.replace(case, dynamics="physical", roll_axis="wind")


def free_flight_vehicle(case: Case) -> Vehicle:
    """The vehicle a free-flight run of ``case`` flies: the case's own when it flies free; a rig
    case (the default `Case`, plasma_wing) flies the plasma UAV, as it always did."""
    chosen = case.vehicle
    return chosen if chosen.kind == "free_flight" else plasma_uav


def simulate_uav(
    case: Case,
    *,
    verbose: bool = False,
    turbulence=None,
    seed: int = 0,
    coordination: bool = True,
    altitude_m: float = DEFAULT_ALTITUDE_M,
) -> RunResult:
    """Fly ``case`` on its trimmed free-flight vehicle (`free_flight_vehicle`) and return its
    `RunResult`.

    ``altitude_m`` is the trim's altitude above sea level, m, in `ALTITUDE_RANGE_M` (JSBSim's
    standard atmosphere; default 100 m, `plasma_fcs.fdm.free_flight.FreeFlight`'s): the run
    starts from the level trim at the case's true airspeed there.

    The history has the rig's columns (alpha_deg is the UAV's own angle of attack, recorded) and
    theta_deg, psi_deg, beta_deg, altitude_m, airspeed_m_s; in turbulence also the gusts,
    u_gust_m_s, v_gust_m_s, w_gust_m_s (north, east, down) and p_gust_rad_s (body roll).

    With a ``turbulence`` (`plasma_fcs.runs.turbulence.Turbulence`, active) the UAV flies in JSBSim's
    MIL-F-8785C gusts of field ``seed`` with its inner loops on (pitch and airspeed holds, and the
    rudder turn coordinator when ``coordination``; `plasma_fcs.runs.gusts`); without, the elevator and
    throttle stay at trim, as in issue 12. A JSBSim aircraft with plasma retrofitted flies the
    gusts without them, as the gust study does (`Vehicle.flies_uav_inner_loops`: the UAV's gains
    are not its own).

    Examples
    --------
    >>> result = simulate_uav(Case(target_deg=10.0))            # doctest: +SKIP
    >>> "beta_deg" in result.history.columns                     # doctest: +SKIP
    True
    """
    case = free_flight_case(case)
    flown = free_flight_vehicle(case)
    altitude = check_range("altitude_m", altitude_m, *ALTITUDE_RANGE_M)
    vehicle = FreeFlight(
        aircraft=flown,
        altitude_m=altitude,
        airspeed_m_s=case.airspeed_m_s,
        dt_s=case.dt_s,
        plasma_lag_s=case.lag_s,
        plasma_scaling=case.plasma_scaling,
        verbose=verbose,
    )
    # the nominal numbers of the trim, read before the flight moves away from it
    authority = vehicle.nominal_authority_rad_s2
    moment = vehicle.nominal_moment_Nm
    scale = vehicle.increment_scale
    tau = vehicle.roll_time_constant_s()
    if turbulence is not None and turbulence.active:
        vehicle.set_turbulence(turbulence.w20_fps, turbulence.severity, seed)
        # the UAV's gains fly only the vehicles they were designed for (elevator and throttle
        # at the trim's otherwise)
        vehicle.set_autopilot(flown.flies_uav_inner_loops, coordination)
    history = history_frame(fly_trace(vehicle, case), vehicle.trim.alpha_deg)
    t_min = minimum_time_damped_s(case.target_rad, authority, tau) if tau > 0 else math.nan
    return RunResult(
        case=case,
        history=history,
        metrics=step_metrics(history, flown.plasma_power_W, flown.plasma_power_right_W),
        authority_rad_s2=authority,
        nominal_moment_Nm=moment,
        minimum_time_s=t_min,
        roll_time_constant_s=tau,
        increment_scale=scale,
    )
