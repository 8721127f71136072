"""A series of roll commands flown in one run, and how well each one is tracked.

Tracking delay, defined. The paper says the series is tracked "with less than 0.5 s time delay"
without saying delay of what. A bang-bang wing cannot reach a new bank angle instantly: even the
best possible response, the time-optimal one, needs T_min(state) to get there. So the delay of
command i is measured against that best response, from the same state:

    delay_i = (t_arrival,i - t_i) - (T_min(e_i, p_i) - sqrt(2 band_i / a))

* t_i is the command time; e_i = phi(t_i) - phi_T,i and p_i = p(t_i) are the state at that instant
  (the first history row at or after t_i);
* t_arrival,i is the first time after t_i that phi enters the arrival band |phi - phi_T,i| <=
  band_i, band_i = 0.1 % of |e_i| (the same band as `metrics.ARRIVAL_BAND`);
* T_min is the minimum time of the nominal double integrator (authority a = M / I_x, the law's own
  model) from (e_i, p_i) to rest at the target, and T_min - sqrt(2 band_i / a) is when that ideal
  response enters the same band (on its final arc the distance left is a tau^2 / 2).

The delay is therefore the extra time the flown response takes over the ideal one: a few
milliseconds for the nominal model, and slightly negative when the sampled law's one-step lag
makes the wing overshoot into the band sooner; larger when the true authority differs from the
law's. A command that the next command supersedes before the wing arrives is reported as not
reached (delay NaN).

For comparison the table also gives t50_s, the classical "delay time" of a step response (time
to half the step, Ogata): for a bang-bang roll it is T_min / 2 from rest, which exceeds 0.5 s for
any step larger than about 4.4 deg at alpha = 12 deg - under that reading the paper's claim holds
only for small steps.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from plasma_fcs.errors import InputError, check_range
from plasma_fcs.grading.bands import ARRIVAL_BAND
from plasma_fcs.runs.case import TARGET_RANGE_DEG
from plasma_fcs.units import RAD_PER_DEG

if TYPE_CHECKING:
    import pandas as pd

__all__ = [
    "CommandSeries",
    "minimum_time_from_state_s",
    "PAPER_DELAY_BOUND_S",
    "series_duration_s",
    "SERIES_SETTLE_MARGIN_S",
    "tracking",
]

#: The paper's bound on the tracking delay of a command series (R5), s.
PAPER_DELAY_BOUND_S = 0.5


@dataclass(frozen=True)
class CommandSeries:
    """Roll commands: target ``targets_deg[i]`` from time ``times_s[i]`` on.

    Parameters
    ----------
    times_s : tuple of float
        Command times, s: the first is 0, then strictly increasing.
    targets_deg : tuple of float
        Commanded bank angles, deg, each in [-90, 90] and different from the one before.

    Examples
    --------
    >>> CommandSeries.parse("0:10,3:-20").targets_deg
    (10.0, -20.0)
    """

    times_s: tuple[float, ...]
    targets_deg: tuple[float, ...]

    def __post_init__(self) -> None:
        times = tuple(float(t) for t in self.times_s)
        targets = tuple(float(x) for x in self.targets_deg)
        object.__setattr__(self, "times_s", times)
        object.__setattr__(self, "targets_deg", targets)
        if not times or len(times) != len(targets):
            raise InputError("commands must be one or more TIME:TARGET pairs")
        for t in times:
            check_range("command time_s", t, 0.0, 3600.0)
        for x in targets:
            check_range("command target_deg", x, *TARGET_RANGE_DEG)
        if times[0] != 0.0:
            raise InputError(f"commands must start at time 0, got {times[0]:g}")
        if any(b <= a for a, b in zip(times, times[1:])):
            raise InputError("command times must be strictly increasing")
        if targets[0] == 0.0 or any(b == a for a, b in zip(targets, targets[1:])):
            raise InputError("each command must change the target (the first must not be 0)")

    @classmethod
    def parse(cls, text: str, *, name: str = "series") -> CommandSeries:
        """Parse ``"T0:X0,T1:X1,..."`` (seconds : degrees)."""
        times, targets = [], []
        for item in str(text).split(","):
            parts = item.split(":")
            if len(parts) != 2:
                raise InputError(
                    f"{name} must be TIME:TARGET pairs separated by commas, "
                    f"e.g. 0:10,3:-20; got {text!r}"
                )
            try:
                times.append(float(parts[0]))
                targets.append(float(parts[1]))
            except ValueError:
                raise InputError(f"{name}: not a number in {item!r}") from None
        try:
            return cls(tuple(times), tuple(targets))
        except InputError as exc:
            raise InputError(f"{name}: {exc}") from None

    def targets_rad_at(self, time_s: np.ndarray) -> np.ndarray:
        """The commanded bank angle at each time, rad: the latest command with t_i <= t."""
        index = np.searchsorted(np.asarray(self.times_s), np.asarray(time_s), side="right") - 1
        return np.asarray(self.targets_deg)[np.maximum(index, 0)] * RAD_PER_DEG


#: Time to settle after the last command, beyond the largest rest-to-rest minimum time, s.
SERIES_SETTLE_MARGIN_S = 1.0


def series_duration_s(series: CommandSeries, authority_rad_s2: float) -> float:
    """A run length that lets the last command settle: its time + the largest step's T* + 1 s."""
    steps = np.abs(np.diff((0.0,) + series.targets_deg)) * RAD_PER_DEG
    longest = 2.0 * math.sqrt(float(steps.max()) / authority_rad_s2)
    return series.times_s[-1] + longest + SERIES_SETTLE_MARGIN_S


def minimum_time_from_state_s(error_rad: float, p_rad_s: float, authority_rad_s2: float) -> float:
    """Minimum time for the double integrator to reach rest at the target, s.

    For e'' = u a, |u| <= 1, from error e and rate p: with the switching function
    s = e + p |p| / (2a), the first arc is u = -sign(s), and

        T = p/a + 2 sqrt(e/a + p^2/(2a^2))    if s > 0,
        T = -p/a + 2 sqrt(-e/a + p^2/(2a^2))  if s < 0,
        T = |p| / a                           if s = 0.

    Examples
    --------
    >>> round(minimum_time_from_state_s(-0.1, 0.0, 0.1), 12)   # rest to rest: 2 sqrt(dphi / a)
    2.0
    """
    a = authority_rad_s2
    s = error_rad + p_rad_s * abs(p_rad_s) / (2 * a)
    if s > 0:
        return p_rad_s / a + 2 * math.sqrt(error_rad / a + p_rad_s**2 / (2 * a * a))
    if s < 0:
        return -p_rad_s / a + 2 * math.sqrt(-error_rad / a + p_rad_s**2 / (2 * a * a))
    return abs(p_rad_s) / a


def tracking(history: pd.DataFrame, series: CommandSeries, authority_rad_s2: float) -> pd.DataFrame:
    """Tracking of each command of ``series`` in ``history``, as defined in the module note.

    Returns
    -------
    pandas.DataFrame
        One row per command: ``command_time_s, target_deg, start_phi_deg, start_p_deg_s,
        reached, arrival_time_s, response_time_s, ideal_response_time_s, delay_s, t50_s``.
    """
    # here, not at the top: a series is parsed (by the CLI too) without pandas and the metrics
    import pandas as pd

    from plasma_fcs.grading.metrics import first_crossing_time

    time = history["time_s"].to_numpy()
    phi = history["phi_deg"].to_numpy() * RAD_PER_DEG
    p = history["p_deg_s"].to_numpy() * RAD_PER_DEG
    starts = np.searchsorted(time, series.times_s, side="left")
    rows = []
    for i, (t_cmd, target_deg) in enumerate(zip(series.times_s, series.targets_deg)):
        k = int(starts[i])
        end = int(starts[i + 1]) if i + 1 < len(starts) else len(time)
        target = target_deg * RAD_PER_DEG
        row = {
            "command_time_s": t_cmd,
            "target_deg": target_deg,
            "start_phi_deg": math.nan,
            "start_p_deg_s": math.nan,
            "reached": False,
            "arrival_time_s": math.nan,
            "response_time_s": math.nan,
            "ideal_response_time_s": math.nan,
            "delay_s": math.nan,
            "t50_s": math.nan,
        }
        if k < len(time):
            error, rate = phi[k] - target, p[k]
            band = ARRIVAL_BAND * abs(error)
            closeness = -np.abs(phi[k:end] - target)  # reaches -band from below on arrival
            arrival = first_crossing_time(time[k:end], closeness, -band)
            ideal = minimum_time_from_state_s(error, rate, authority_rad_s2) - math.sqrt(
                2 * band / authority_rad_s2
            )
            halfway = first_crossing_time(time[k:end], (phi[k:end] - phi[k]) / -error, 0.5)
            row.update(
                start_phi_deg=phi[k] / RAD_PER_DEG,
                start_p_deg_s=rate / RAD_PER_DEG,
                ideal_response_time_s=ideal,
                t50_s=halfway - time[k],
            )
            if not math.isnan(arrival):
                response = arrival - time[k]
                row.update(
                    reached=True,
                    arrival_time_s=arrival,
                    response_time_s=response,
                    delay_s=response - ideal,
                )
        rows.append(row)
    return pd.DataFrame(rows)
