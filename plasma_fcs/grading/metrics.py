"""Response metrics: pure functions of a history DataFrame (no simulation here).

Times measured on the history's time grid are linearly interpolated between samples, so they are
good to a fraction of a step; the bands and fractions below are the definitions, named once.
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass

import numpy as np
import pandas as pd

from plasma_fcs.grading.bands import ARRIVAL_BAND, SETTLING_BAND

__all__ = [
    "after_arrival",
    "AFTER_ARRIVAL_DELAY_S",
    "ARRIVAL_BAND",
    "first_crossing_time",
    "minimum_time_damped_s",
    "minimum_time_s",
    "minimum_time_trajectory_rad",
    "PHASE_POINTS",
    "PLASMA_POWER_W",
    "response_change",
    "ResponseChange",
    "SETTLING_BAND",
    "step_metrics",
    "step_metrics_arrays",
    "StepMetrics",
    "T63_FRACTION",
]

#: The paper's figure of merit: fraction of the commanded change that defines t63.
T63_FRACTION = 0.632
#: Electrical power of one plasma bank while on, W (the paper: 22 kV, 180 W, 4.7 kHz): the
#: default of the metrics; a vehicle's own is `Vehicle.plasma_power_W`, which the runs pass.
PLASMA_POWER_W = 180.0


@dataclass(frozen=True)
class StepMetrics:
    """Metrics of one roll from rest to a constant target.

    Attributes
    ----------
    t63_s : float
        First time phi reaches 63.2 % of the commanded change, s (the paper's "roll-mode time
        constant"; NaN if never).
    arrival_time_s : float
        First time phi comes within 0.1 % of the commanded change of the target, s (NaN if never).
    overshoot_pct : float
        Largest excursion beyond the target, % of the commanded change (0 if none).
    settling_time_s : float
        Time from which phi stays within 2 % of the commanded change of the target, s (NaN if it
        has not settled by the end of the history).
    switches : int
        Number of changes of the applied command u (the last row's command is never applied).
    plasma_on_s : float
        Time with a bank on, s.
    plasma_energy_J : float
        Electrical energy, J: the power of one side's banks (the vehicle's, default 180 W)
        times the time with plasma on (the law fires one side at a time).
    final_error_deg : float
        phi - phi_T at the end of the history, deg.
    """

    t63_s: float
    arrival_time_s: float
    overshoot_pct: float
    settling_time_s: float
    switches: int
    plasma_on_s: float
    plasma_energy_J: float
    final_error_deg: float

    def to_dict(self) -> dict[str, float | int | None]:
        """The metrics as a JSON-ready dict, NaN as None."""
        return {
            k: (None if isinstance(v, float) and math.isnan(v) else v)
            for k, v in asdict(self).items()
        }


def first_crossing_time(time_s: np.ndarray, values: np.ndarray, level: float) -> float:
    """First time ``values`` reaches ``level`` from below, linearly interpolated; NaN if never.

    Examples
    --------
    >>> first_crossing_time(np.array([0.0, 1.0, 2.0]), np.array([0.0, 0.5, 1.0]), 0.75)
    1.5
    """
    above = np.flatnonzero(values >= level)
    if above.size == 0:
        return math.nan
    k = int(above[0])
    if k == 0 or values[k] == level:  # exactly on a sample: that sample's time, no round-off
        return float(time_s[k])
    v0, v1 = values[k - 1], values[k]
    return float(time_s[k - 1] + (level - v0) / (v1 - v0) * (time_s[k] - time_s[k - 1]))


def _progress(phi: np.ndarray, target: float) -> np.ndarray:
    return (phi - phi[0]) / (target - phi[0])


def _on_time(time: np.ndarray, u: np.ndarray) -> float:
    return float(np.sum(np.diff(time)[u[:-1] != 0.0]))


def step_metrics(
    history: pd.DataFrame,
    plasma_power_W: float = PLASMA_POWER_W,
    plasma_power_right_W: float | None = None,
) -> StepMetrics:
    """Compute `StepMetrics` for a roll to the (constant) target of ``history``.

    Parameters
    ----------
    history : pandas.DataFrame
        With columns ``time_s, phi_deg, target_deg, u``; the target of the first row is used.
    plasma_power_W : float
        Electrical power while one side's banks are on, W (the vehicle's
        `~plasma_fcs.vehicles.vehicle.Vehicle.plasma_power_W`; default the paper's 180 W); with
        banks that differ by side, the left's (a positive command ``u``).
    plasma_power_right_W : float or None
        The right side's (a negative ``u``), W; None: the same as the left.

    Examples
    --------
    >>> import pandas as pd
    >>> ramp = pd.DataFrame({"time_s": [0.0, 1.0, 2.0, 3.0], "phi_deg": [0.0, 5.0, 10.0, 10.0],
    ...                      "target_deg": 10.0, "u": [1.0, 1.0, 0.0, 0.0]})
    >>> step_metrics(ramp).overshoot_pct
    0.0
    """
    return step_metrics_arrays(
        history["time_s"].to_numpy(),
        history["phi_deg"].to_numpy(),
        float(history["target_deg"].iloc[0]),
        history["u"].to_numpy(),
        plasma_power_W,
        plasma_power_right_W,
    )


def step_metrics_arrays(
    time: np.ndarray,
    phi_deg: np.ndarray,
    target_deg: float,
    u: np.ndarray,
    plasma_power_W: float = PLASMA_POWER_W,
    plasma_power_right_W: float | None = None,
) -> StepMetrics:
    """`step_metrics` on plain arrays (s, deg, deg, -, W): what the study workers call."""
    ratio = _progress(phi_deg, target_deg)
    out_of_band = np.flatnonzero(np.abs(ratio - 1.0) > SETTLING_BAND)
    if out_of_band.size == 0:
        settling = float(time[0])
    elif out_of_band[-1] == len(time) - 1:
        settling = math.nan
    else:
        settling = float(time[out_of_band[-1] + 1])
    on_s = _on_time(time, u)
    if plasma_power_right_W is None:
        energy = plasma_power_W * on_s
    else:  # each side's power times its own time on: the left bank on is a positive command
        left_s = float(np.sum(np.diff(time)[u[:-1] > 0.0]))
        energy = plasma_power_W * left_s + plasma_power_right_W * (on_s - left_s)
    return StepMetrics(
        t63_s=first_crossing_time(time, ratio, T63_FRACTION),
        arrival_time_s=first_crossing_time(time, ratio, 1.0 - ARRIVAL_BAND),
        overshoot_pct=float(max(0.0, ratio.max() - 1.0) * 100.0),
        settling_time_s=settling,
        switches=int(np.count_nonzero(np.diff(u[:-1]))),  # the last row's command is not applied
        plasma_on_s=on_s,
        plasma_energy_J=energy,
        final_error_deg=float(phi_deg[-1] - target_deg),
    )


def minimum_time_s(change_rad: float, authority_rad_s2: float) -> float:
    """Rest-to-rest minimum time of the double integrator, T* = 2 sqrt(|dphi| / a), s."""
    return 2.0 * math.sqrt(abs(change_rad) / authority_rad_s2)


def minimum_time_damped_s(change_rad: float, authority_rad_s2: float, tau_s: float) -> float:
    """Rest-to-rest minimum time of the damped roll phi'' = -phi'/tau + a u, |u| <= 1, s.

    One switch: full command for t1, then full opposite command for t2 until the rate is zero.
    Integrating both arcs in closed form gives t2 = tau ln(2 - exp(-t1/tau)) and the distance
    |dphi| = a tau (t1 - t2); t1 is found by bisection (the distance grows with t1). Without
    damping (tau infinite) or with a divergent roll mode (tau <= 0) it returns the double
    integrator's T* = 2 sqrt(|dphi| / a).

    Examples
    --------
    >>> round(minimum_time_damped_s(0.1, 0.1, 1e9), 6)    # tau -> inf: 2 sqrt(dphi / a)
    2.0
    """
    distance, a, tau = abs(change_rad), authority_rad_s2, tau_s
    if not math.isfinite(tau) or tau <= 0:
        return minimum_time_s(change_rad, a)

    def second(t1: float) -> float:
        # tau ln(2 - exp(-x)) as tau log1p(-expm1(-x)): t1 - t2 is a small difference of
        # nearly equal times when tau is long, and ln / exp lose it to rounding
        return tau * math.log1p(-math.expm1(-t1 / tau))

    low, high = 0.0, distance / (a * tau) + 10 * tau  # at high the distance exceeds |dphi|
    for _ in range(200):
        mid = 0.5 * (low + high)
        if a * tau * (mid - second(mid)) < distance:
            low = mid
        else:
            high = mid
    t1 = 0.5 * (low + high)
    return t1 + second(t1)


def minimum_time_trajectory_rad(
    time_s: np.ndarray, change_rad: float, authority_rad_s2: float
) -> np.ndarray:
    """The analytic rest-to-rest minimum-time bank angle phi*(t) of the double integrator, rad.

    Accelerate at a to the midpoint, decelerate at -a, arrive at T* and stay.
    """
    a = authority_rad_s2 * math.copysign(1.0, change_rad)
    t_star = minimum_time_s(change_rad, authority_rad_s2)
    t = np.clip(np.asarray(time_s, dtype=float), 0.0, t_star)
    first = 0.5 * a * t**2
    second = change_rad - 0.5 * a * (t_star - t) ** 2
    return np.where(t <= 0.5 * t_star, first, second)


#: Points kept per phase line when measuring the distance between two of them.
PHASE_POINTS = 2000


@dataclass(frozen=True)
class ResponseChange:
    """How much a perturbed roll differs from the nominal one (the paper's R4 figures).

    Attributes
    ----------
    max_dphi_pct : float
        Largest |phi_perturbed(t) - phi_nominal(t)| over the common time, % of the commanded change.
    max_dphase_pct : float
        Largest distance between the two phase lines, in the plane (phi / dphi, p / p_peak) with
        dphi the commanded change and p_peak the nominal peak roll rate, %: for each point of
        either line, the distance to the nearest point of the other (a Hausdorff distance). It
        measures how far the phase line moves, not how the rate differs at equal bank angle (which
        is ill-conditioned near the target, where p varies as sqrt(phi_T - phi)).
    arrival_change_s : float
        Perturbed minus nominal arrival time, s.
    """

    max_dphi_pct: float
    max_dphase_pct: float
    arrival_change_s: float


def _phase_points(history: pd.DataFrame, change_deg: float, peak_deg_s: float) -> np.ndarray:
    step = max(1, len(history) // PHASE_POINTS)
    return np.column_stack(
        [
            history["phi_deg"].to_numpy()[::step] / change_deg,
            history["p_deg_s"].to_numpy()[::step] / peak_deg_s,
        ]
    )


def _directed_distance(a: np.ndarray, b: np.ndarray) -> float:
    """max over points of a of the distance to the nearest point of b (exact: every pair, in
    blocks of a's points; at `PHASE_POINTS` points a line, 4 million pairs, a few tens of ms,
    where importing scipy's k-d tree alone took longer)."""
    if not (np.isfinite(a).all() and np.isfinite(b).all()):
        raise ValueError("the phase lines must be finite")  # as the k-d tree refused them
    nearest = np.empty(len(a))
    for start in range(0, len(a), 256):
        block = a[start : start + 256]
        dx = block[:, 0, None] - b[None, :, 0]
        dy = block[:, 1, None] - b[None, :, 1]
        nearest[start : start + len(block)] = (dx * dx + dy * dy).min(axis=1)
    return float(np.sqrt(nearest.max()))


def response_change(nominal: pd.DataFrame, perturbed: pd.DataFrame) -> ResponseChange:
    """Compare a perturbed history with the nominal one (same case, same time grid).

    Examples
    --------
    >>> import pandas as pd
    >>> h = pd.DataFrame({"time_s": [0.0, 1.0, 2.0], "phi_deg": [0.0, 5.0, 10.0],
    ...                   "p_deg_s": [0.0, 5.0, 0.0], "target_deg": 10.0, "u": 0.0})
    >>> response_change(h, h).max_dphi_pct
    0.0
    """
    rows = min(len(nominal), len(perturbed))
    change = abs(float(nominal["target_deg"].iloc[0]) - float(nominal["phi_deg"].iloc[0]))
    dphi = np.abs(perturbed["phi_deg"].to_numpy()[:rows] - nominal["phi_deg"].to_numpy()[:rows])
    peak = float(np.max(np.abs(nominal["p_deg_s"].to_numpy())))
    a = _phase_points(nominal, change, peak)
    b = _phase_points(perturbed, change, peak)
    return ResponseChange(
        max_dphi_pct=float(dphi.max() / change * 100.0),
        max_dphase_pct=100.0 * max(_directed_distance(a, b), _directed_distance(b, a)),
        arrival_change_s=step_metrics(perturbed).arrival_time_s
        - step_metrics(nominal).arrival_time_s,
    )


#: After arrival, the actuator activity and residual error are measured from this long after it.
AFTER_ARRIVAL_DELAY_S = 0.5


def after_arrival(
    time: np.ndarray, phi_deg: np.ndarray, target_deg: float, u: np.ndarray, arrival_time_s: float
) -> tuple[float, float]:
    """(switches per second, max |phi - phi_T| in deg) from 0.5 s after arrival to the end.

    NaN for both when the roll never arrives or the record ends before that window opens.
    """
    if math.isnan(arrival_time_s):
        return math.nan, math.nan
    window = time >= arrival_time_s + AFTER_ARRIVAL_DELAY_S
    if window.sum() < 2:
        return math.nan, math.nan
    span = float(time[window][-1] - time[window][0])
    switches = int(np.count_nonzero(np.diff(u[window])))
    return switches / span, float(np.max(np.abs(phi_deg[window] - target_deg)))
