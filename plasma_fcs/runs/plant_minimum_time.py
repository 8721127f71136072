"""The rest-to-rest minimum time of the plant as JSBSim flies it, found numerically.

`plasma_fcs.grading.metrics.minimum_time_damped_s` is the closed form for the LINEAR damped roll
phi'' = -phi'/tau + a u. The physical dynamics are not linear: each strip sees alpha + p y / U
through the C_z tables, so while the wing rolls the plasma strips of the lowered wing lose angle
of attack and the plasma increment falls with it (and near stall the damping changes too). The
real minimum time is therefore longer than the closed form (0 -> 30 deg at 12 deg: about 1.8 %).

Method. For a second-order plant with a bounded command the rest-to-rest minimum is bang-bang
with one switch: full command for t1, full opposite command until the rate is zero again. In
wind-axis roll with no plasma lag the roll moment depends on the roll rate and the command only
(not on phi or t), so the braking arc from any rate p is a piece of ONE braking run started from
the highest rate: its distance and time to stop from p, D(p) and T(p), are read off that run.
Two JSBSim flights therefore suffice: an accelerating arc from rest (full command until phi
passes the target), and a braking arc from the rate reached there. The switch time t1 solves
phi_acc(t1) + D(p_acc(t1)) = |dphi| (brentq on the flown arcs, linearly interpolated between
steps), and T_min = t1 + T(p_acc(t1)). The closed form is kept as the cross-check.

Scope: wind-axis roll (in body-axis roll the moment depends on phi as well), no plasma lag (a lag
adds a state, and the minimum of a third-order plant can need two switches), the nominal
authority. With a lag the lag-free minimum is a lower bound on the lagged plant's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from plasma_fcs.fdm.rig import Rig
from plasma_fcs.grading.metrics import minimum_time_damped_s
from plasma_fcs.vehicles.builtin import DEFAULT

__all__ = ["BRAKE_TAU_LIMIT", "plant_minimum_time", "PlantMinimumTime", "SWITCH_XTOL_S"]

#: Braking from the highest rate stops within this many roll time constants (the linear braking
#: time is tau ln(2) at most); beyond it the plant does not stop (a stalled, autorotating wing).
BRAKE_TAU_LIMIT = 20.0
#: Root-finder tolerance on the switch time, s: far below a step.
SWITCH_XTOL_S = 1e-9


@dataclass(frozen=True)
class PlantMinimumTime:
    """The plant's numerical rest-to-rest minimum time, with its closed-form cross-check.

    Attributes
    ----------
    time_s : float
        Minimum time of the plant as flown on JSBSim, s (NaN where the plant cannot stop).
    switch_time_s : float
        Time of the one switch, s.
    linear_time_s : float
        The linear model's closed form, `metrics.minimum_time_damped_s` with the model's own a
        and tau (the double integrator's T* without damping), s.
    """

    time_s: float
    switch_time_s: float
    linear_time_s: float

    @property
    def excess_over_linear(self) -> float:
        """time_s / linear_time_s - 1: how much longer the real plant needs."""
        return self.time_s / self.linear_time_s - 1.0


def _interp(t: float, time: np.ndarray, values: np.ndarray) -> float:
    return float(np.interp(t, time, values))


def plant_minimum_time(
    change_rad: float,
    *,
    alpha_deg: float,
    airspeed_m_s: float = DEFAULT.reference_airspeed_m_s,
    plasma_scaling: str = "cmu",
    dynamics: str = "physical",
    dt_s: float = 0.001,
    rig: Rig | None = None,
) -> PlantMinimumTime:
    """Rest-to-rest minimum time of the JSBSim plant for a bank-angle change, s.

    Parameters
    ----------
    change_rad : float
        Bank-angle change, rad (the sign does not matter: the wing is symmetric).
    alpha_deg, airspeed_m_s, plasma_scaling, dynamics, dt_s
        The plant, as for `plasma_fcs.fdm.rig.Rig` (wind-axis roll, no plasma lag).
    rig : Rig, optional
        A rig of that configuration to fly (default: a fresh one); its authority is set to the
        nominal one.

    Returns
    -------
    PlantMinimumTime

    Examples
    --------
    >>> result = plant_minimum_time(0.5236, alpha_deg=12.0)    # doctest: +SKIP
    >>> round(result.time_s, 2), round(result.linear_time_s, 2)  # doctest: +SKIP
    (8.98, 8.82)
    """
    if rig is None:
        rig = Rig(
            alpha_deg=alpha_deg,
            airspeed_m_s=airspeed_m_s,
            dt_s=dt_s,
            dynamics=dynamics,
            plasma_scaling=plasma_scaling,
        )
    distance = abs(float(change_rad))
    a = rig.nominal_authority_rad_s2
    tau = rig.roll_time_constant_s() if dynamics == "physical" else math.inf
    linear = minimum_time_damped_s(distance, a, tau if tau > 0 else math.inf)
    rig.set_authority()
    # accelerating arc: full command from rest until phi passes the target
    steps = int(math.ceil(1.2 * linear / rig.dt_s)) + 2
    accelerate = rig.hold(1.0, steps)
    time, phi, p = accelerate.time_s, accelerate.phi_rad, accelerate.p_rad_s
    while phi[-1] < distance and time[-1] < 10 * linear + 10.0:
        more = rig.continue_hold(1.0, steps)
        time, phi, p = (
            np.concatenate([time, more.time_s]),
            np.concatenate([phi, more.phi_rad]),
            np.concatenate([p, more.p_rad_s]),
        )
    end = int(np.searchsorted(phi, distance)) + 1
    if end > len(phi) or p[:end].min() < 0.0:
        return PlantMinimumTime(math.nan, math.nan, linear)
    time, phi, p = time[:end], phi[:end], p[:end]
    # braking arc from the highest rate reached: D(p) and T(p) for every lower rate
    brake_steps = (
        int(math.ceil(BRAKE_TAU_LIMIT * (tau if 0 < tau < math.inf else linear) / rig.dt_s)) + 2
    )
    brake = rig.hold(-1.0, brake_steps, initial_rate_rad_s=float(p.max()))
    stop = np.flatnonzero(brake.p_rad_s <= 0.0)
    if stop.size == 0:
        return PlantMinimumTime(math.nan, math.nan, linear)
    k = int(stop[0])
    # the stop, interpolated between the two steps around p = 0
    f = brake.p_rad_s[k - 1] / (brake.p_rad_s[k - 1] - brake.p_rad_s[k])
    t_stop = brake.time_s[k - 1] + f * (brake.time_s[k] - brake.time_s[k - 1])
    phi_stop = brake.phi_rad[k - 1] + f * (brake.phi_rad[k] - brake.phi_rad[k - 1])
    # rates fall along the braking run: reversed, they rise, as np.interp needs
    rate = brake.p_rad_s[:k][::-1]
    brake_time = (t_stop - brake.time_s[:k])[::-1]
    brake_distance = (phi_stop - brake.phi_rad[:k])[::-1]

    def short_of_target(t1: float) -> float:
        rate_1 = _interp(t1, time, p)
        return _interp(t1, time, phi) + float(np.interp(rate_1, rate, brake_distance)) - distance

    # imported here: scipy.optimize is half a second of every command's start otherwise
    from scipy.optimize import brentq

    t1 = brentq(short_of_target, 0.0, float(time[-1]), xtol=SWITCH_XTOL_S)
    t_min = t1 + float(np.interp(_interp(t1, time, p), rate, brake_time))
    return PlantMinimumTime(t_min, t1, linear)
