"""Roll flying qualities of a time history against MIL-F-8785C: pure functions, no simulation.

Each quantity keeps its own name, because two different things are both called "roll-mode time
constant":

* ``paper_t63`` - the paper's figure: time for the closed-loop bank angle to reach 63.2 % of the
  commanded change, against the 10 s Level 3 bound the paper quotes (it is not the spec's tau_R,
  so no Level 1 or 2 is claimed from it);
* ``tau_R`` - MIL-F-8785C's roll-mode time constant (3.3.1.2, Table VII): the first-order time
  constant of the roll-rate response to a held full command, from a least-squares fit of
  p(t) = K (1 - exp(-(t - t_d) / tau)) (3.1.12 asks for the equivalent classical system). With no
  roll damping the rate grows without levelling off and no finite tau_R exists: reported as
  unbounded, beyond Level 3;
* ``roll_performance`` - time to the table's bank-angle change under the held full command
  (3.3.4, Tables IXa/IXb/IXf);
* ``roll_rate_oscillation`` - first minimum over first peak of the roll rate (3.3.2.2).

The held command is the history's first segment of constant, non-zero u, timed from its start.
A criterion the history cannot support is reported with value and level None and a reason that
starts with "not evaluated".
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field
from functools import cache

import numpy as np
import pandas as pd

from plasma_fcs.grading import milspec
from plasma_fcs.grading.history_file import REQUIRED_COLUMNS, validate_history
from plasma_fcs.grading.metrics import T63_FRACTION, first_crossing_time
from plasma_fcs.grading.scaling import UNSCALED, CriteriaScaling

__all__ = [
    "Criterion",
    "decimate_log",
    "evaluate",
    "FIT_BLOCK_GROWTH",
    "FIT_LOG_TAU_TOL",
    "fit_rate_response",
    "held_segment",
    "MAX_FIT_SPAN_S",
    "paper_t63",
    "PAPER_T63_BOUND_S",
    "PAPER_T63_REFERENCE",
    "RateFit",
    "REQUIRED_COLUMNS",
    "roll_performance",
    "roll_rate_oscillation",
    "tau_r",
    "UNBOUNDED_TAU_FACTOR",
    "unwrapped_phi_deg",
    "validate_history",
]

#: A fitted tau this many times longer than the held segment cannot be told from a ramp.
UNBOUNDED_TAU_FACTOR = 20.0
#: Block widening of the fit's decimated record (`decimate_log`): each block spans 1 % of the time
#: elapsed, which keeps tau_R within 1e-5 of the full-record fit on the physical held command.
FIT_BLOCK_GROWTH = 0.01
#: Brent tolerance on ln(tau): 1e-7, far inside the 1e-3 the Levels need.
FIT_LOG_TAU_TOL = 1e-7
#: MIL-F-8785C Table VII, Level 3 roll-mode time constant, s: the bound the paper compares its
#: t63 with (its own figure of merit, not the spec's tau_R).
PAPER_T63_BOUND_S = 10.0
PAPER_T63_REFERENCE = (
    "the paper's figure of merit, compared as the paper does with "
    "MIL-F-8785C 3.3.1.2, Table VII (p. 23), Level 3: 10 s"
)


@dataclass(frozen=True)
class Criterion:
    """One evaluated criterion (the JSON object of ``plasma-fcs check --json``)."""

    criterion: str
    value: float | None
    unit: str
    level: int | None
    limits: dict = field(default_factory=dict)
    reference: str = ""
    reason: str = ""

    def to_dict(self) -> dict:
        """The JSON object: the fields, and ``beyond_level_3`` (true when evaluated and worse
        than Level 3; ``level`` is then null, as it is when not evaluated)."""
        return {**asdict(self), "beyond_level_3": self.beyond_level_3}

    @property
    def beyond_level_3(self) -> bool:
        """Evaluated, and worse than Level 3 (``level`` is None)."""
        return self.level is None and not self.reason.startswith("not evaluated")

    @property
    def level_label(self) -> str:
        """The Level for people: "1", "2", "3", "beyond 3", or "-" when not evaluated."""
        if self.level is not None:
            return str(self.level)
        return "-" if self.reason.startswith("not evaluated") else "beyond 3"


#: Longest record the roll-rate fit accepts, s (a day: far beyond any held command).
MAX_FIT_SPAN_S = 86400.0


@dataclass(frozen=True)
class RateFit:
    """Least-squares fit of p(t) = K (1 - exp(-(t - t_d) / tau)) to a held-command response.

    Attributes
    ----------
    tau_s, delay_s : float
        Time constant and equivalent delay, s (tau_s is inf when unbounded).
    gain_deg_s : float
        Steady roll rate K, deg/s (inf when unbounded).
    r_squared : float
        Fit quality, 1 - SSE / SST.
    unbounded : bool
        True when the best tau is beyond `UNBOUNDED_TAU_FACTOR` times the record: a ramp.
    """

    tau_s: float
    delay_s: float
    gain_deg_s: float
    r_squared: float
    unbounded: bool


def unwrapped_phi_deg(history: pd.DataFrame) -> np.ndarray:
    """The bank angle without the Euler angle's jumps at +-180 deg, deg (exact where none)."""
    phi = history["phi_deg"].to_numpy()
    turns = np.concatenate(([0.0], np.cumsum(-np.round(np.diff(phi) / 360.0))))
    return phi + 360.0 * turns


def held_segment(history: pd.DataFrame) -> tuple[int, int] | None:
    """Rows [start, end) of the first run of constant, non-zero u; None if u is never non-zero."""
    u = history["u"].to_numpy()
    nonzero = np.flatnonzero(u != 0.0)
    if nonzero.size == 0:
        return None
    start = int(nonzero[0])
    change = np.flatnonzero(u[start:] != u[start])
    end = start + int(change[0]) if change.size else len(u)
    # include the row where the command changes: the state it reached under the held command
    return start, min(end + 1, len(u))


def decimate_log(
    time_s: np.ndarray, values: np.ndarray, growth: float | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Block means of a record in blocks that widen with time: (time, value, weight).

    Samples are kept one by one while a block of ``growth`` times the elapsed time would be
    narrower than the sampling step; after that each block spans ``growth`` of the time elapsed
    at its start. A first-order response changes on the scale of the time since the step, so
    the weighted least squares over the block means (weight = samples per block) stays that of
    the full record to second order in ``growth``, with about ``ln(n) / growth`` blocks instead
    of ``n`` samples. ``time_s`` starts at 0 and increases.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 40.0005, 0.001)
    >>> tm, ym, w = decimate_log(t, 1.0 - np.exp(-t / 0.2))
    >>> len(t), len(tm), int(w.sum())
    (40001, 703, 40001)
    """
    growth = FIT_BLOCK_GROWTH if growth is None else growth
    t = np.asarray(time_s, float)
    y = np.asarray(values, float)
    step = float(np.min(np.diff(t)))
    fine_until = step / growth
    late = t > fine_until
    ids = np.arange(len(t))
    first_late = int(np.count_nonzero(~late))
    ids[late] = first_late + np.floor(np.log(t[late] / fine_until) / math.log1p(growth)).astype(int)
    starts = np.flatnonzero(np.diff(ids, prepend=-1))
    weight = np.diff(np.append(starts, len(t))).astype(float)
    return np.add.reduceat(t, starts) / weight, np.add.reduceat(y, starts) / weight, weight


def fit_rate_response(time_s: np.ndarray, rate_deg_s: np.ndarray) -> RateFit:
    """Fit K (1 - exp(-(t - t_d)/tau)) (zero before t_d) to a roll-rate record from t = 0.

    Variable projection: K is solved in closed form for each (tau, t_d), tau by bounded Brent
    search in log space (`scipy.optimize.minimize_scalar`), t_d over a grid and then by bounded
    Brent search around the best grid point. The sums run over the record's log-spaced block
    means (`decimate_log`: about 700 points for 40 s at 1 ms), weighted by the samples in each
    block; they are element-wise numpy sums, never BLAS calls, so a busy machine or a threaded
    BLAS does not slow them. ``rate_deg_s`` is the rate in the commanded direction.

    Examples
    --------
    >>> import numpy as np
    >>> t = np.arange(0.0, 4.0, 0.001)
    >>> rate = np.where(t > 0.08, 30.0 * -np.expm1(-(t - 0.08) / 0.5), 0.0)
    >>> fit = fit_rate_response(t, rate)
    >>> round(fit.tau_s, 3), round(fit.delay_s, 3), round(fit.gain_deg_s, 2)
    (0.5, 0.08, 30.0)
    """
    from scipy.optimize import minimize_scalar  # here: `check` and the CLI start faster

    t = np.asarray(time_s, float) - float(time_s[0])
    y = np.asarray(rate_deg_s, float)
    span = float(t[-1])
    step = float(np.min(np.diff(t)))
    total = float(np.sum((y - y.mean()) ** 2)) or 1e-300
    tau_max = 10 * UNBOUNDED_TAU_FACTOR * span
    tb, yb, weight = decimate_log(t, y)

    def sse(tau: float, lag: np.ndarray) -> float:
        # lag = -max(t - t_d, 0) once per delay, weight * basis once for both sums (issue 22):
        # the same operations on the same numbers as before, bit for bit
        basis = -np.expm1(lag / tau)
        weighted = weight * basis
        norm = float((weighted * basis).sum())
        gain = float((weighted * yb).sum()) / norm if norm > 0 else 0.0
        return float((weight * (yb - gain * basis) ** 2).sum())

    if not (0.0 < step and span < MAX_FIT_SPAN_S and np.isfinite(y).all()):
        # a crafted record (time beyond any flight, non-finite rates): no fit, and the
        # criteria report the non-finite numbers (json_out) instead of an overflow
        nan = math.nan
        return RateFit(tau_s=nan, delay_s=nan, gain_deg_s=nan, r_squared=nan, unbounded=False)
    low, high = math.log(step), math.log(tau_max)

    @cache  # the grid's best delay and the final one: searched once
    def best_tau(delay: float) -> tuple[float, float]:
        lag = -np.maximum(tb - delay, 0.0)
        found = minimize_scalar(
            lambda x: sse(math.exp(x), lag),
            method="bounded",
            bounds=(low, high),
            options={"xatol": FIT_LOG_TAU_TOL},
        )
        return float(found.fun), math.exp(float(found.x))

    delays = np.linspace(0.0, min(0.25 * span, 0.5), 26)
    best = int(np.argmin([best_tau(d)[0] for d in delays]))
    width = float(delays[1] - delays[0])
    found = minimize_scalar(
        lambda d: best_tau(d)[0],
        method="bounded",
        bounds=(max(0.0, float(delays[best]) - width), float(delays[best]) + width),
        options={"xatol": step / 100},
    )
    delay = float(found.x)
    if best_tau(delay)[0] > best_tau(float(delays[best]))[0]:  # Brent's end points are open
        delay = float(delays[best])
    _, tau = best_tau(delay)
    # R^2 over the full record: the block means drop the within-block scatter
    basis = -np.expm1(-np.maximum(t - delay, 0.0) / tau)
    gain = float(np.sum(basis * y)) / max(float(np.sum(basis * basis)), 1e-300)
    err = float(np.sum((y - gain * basis) ** 2))
    unbounded = tau > UNBOUNDED_TAU_FACTOR * span
    return RateFit(
        tau_s=math.inf if unbounded else tau,
        delay_s=delay,
        gain_deg_s=math.inf if unbounded else gain,
        r_squared=1 - err / total,
        unbounded=unbounded,
    )


def _limits(requirement: milspec.Requirement) -> dict:
    limits = {
        f"level_{i}": v for i, v in enumerate(requirement.limits, start=1) if math.isfinite(v)
    }
    limits["sense"] = "no greater than" if requirement.sense == "max" else "at least"
    if requirement.bank_change_deg is not None:
        limits["bank_change_deg"] = requirement.bank_change_deg
    return limits


def paper_t63(history: pd.DataFrame, scaling: CriteriaScaling = UNSCALED) -> Criterion:
    """The paper's t63 of a closed-loop history with a target_deg column; ``scaling`` scales
    its 10 s bound (a time) as the Table VII limits it comes from."""
    bound = scaling.limit(PAPER_T63_BOUND_S, "s")
    limits = {"level_3": bound, "sense": "no greater than"}
    reference = _paper_reference(scaling)
    if "target_deg" not in history.columns:
        return Criterion(
            "paper_t63",
            None,
            "s",
            None,
            limits,
            reference,
            "not evaluated: the history has no target_deg column",
        )
    phi = history["phi_deg"].to_numpy()
    change = float(history["target_deg"].iloc[0]) - phi[0]
    if change == 0:
        return Criterion(
            "paper_t63",
            None,
            "s",
            None,
            limits,
            reference,
            "not evaluated: the target equals the initial bank angle",
        )
    t63 = first_crossing_time(
        history["time_s"].to_numpy() - history["time_s"].iloc[0],
        (phi - phi[0]) / change,
        T63_FRACTION,
    )
    if math.isnan(t63):
        duration = float(history["time_s"].iloc[-1] - history["time_s"].iloc[0])
        if duration < bound:
            reason = (
                f"not evaluated: 63.2 % of the commanded change is not reached within the "
                f"{duration:.3g} s record, shorter than the {bound:.4g} s bound"
            )
        else:
            reason = (
                f"63.2 % of the commanded change not reached within {bound:.4g} s: beyond Level 3"
            )
        return Criterion("paper_t63", None, "s", None, limits, reference, reason)
    level = 3 if t63 <= bound else None
    return Criterion(
        "paper_t63",
        t63,
        "s",
        level,
        limits,
        reference,
        "closed-loop bank angle to 63.2 % of the commanded change; the paper's figure,"
        f" not tau_R, so only its {bound:.4g} s Level 3 comparison is made",
    )


def _paper_reference(scaling: CriteriaScaling) -> str:
    if scaling.kind == "unscaled":
        return PAPER_T63_REFERENCE
    return f"{PAPER_T63_REFERENCE}; {scaling.describe()}"


def tau_r(
    history: pd.DataFrame,
    flight_class: str,
    category: str,
    fit: RateFit | None = None,
    scaling: CriteriaScaling = UNSCALED,
) -> tuple[Criterion, RateFit | None]:
    """MIL-F-8785C tau_R from a first-order fit to the held-command roll rate.

    ``fit``, when given, is the fit of this history's held segment from an earlier call (the fit
    does not depend on Class or Category; only the limits do). ``scaling``: the limits as written
    or Froude-scaled (`plasma_fcs.grading.scaling`)."""
    requirement = scaling.apply(milspec.roll_mode_time_constant(flight_class, category))
    limits, ref = _limits(requirement), requirement.reference
    segment = held_segment(history)
    if segment is None:
        return Criterion(
            "tau_R", None, "s", None, limits, ref, "not evaluated: the command u is never non-zero"
        ), None
    start, end = segment
    if end - start < 5:
        return Criterion(
            "tau_R",
            None,
            "s",
            None,
            limits,
            ref,
            "not evaluated: the held command lasts fewer than 5 samples",
        ), None
    time = history["time_s"].to_numpy()[start:end]
    direction = math.copysign(1.0, history["u"].iloc[start])
    if fit is None:
        fit = fit_rate_response(time, direction * history["p_deg_s"].to_numpy()[start:end])
    held = time[-1] - time[0]
    if fit.unbounded:
        return Criterion(
            "tau_R",
            None,
            "s",
            None,
            limits,
            ref,
            f"unbounded: over the {held:.3g} s of held command the roll rate grows "
            "without levelling off (no roll damping), so the roll mode has no finite "
            "first-order time constant; beyond Level 3",
        ), fit
    return Criterion(
        "tau_R",
        fit.tau_s,
        "s",
        requirement.level(fit.tau_s),
        limits,
        ref,
        f"least-squares fit of K(1 - exp(-(t - t_d)/tau)) to the roll rate over "
        f"{held:.3g} s of held command: K = {fit.gain_deg_s:.4g} deg/s, "
        f"t_d = {fit.delay_s:.3g} s, R^2 = {fit.r_squared:.6f}",
    ), fit


def roll_performance(
    history: pd.DataFrame,
    flight_class: str,
    category: str,
    speed_range: str | None = None,
    scaling: CriteriaScaling = UNSCALED,
) -> Criterion:
    """Time to the table's bank-angle change under the held full command (``scaling``: the
    times as written or Froude-scaled; the bank change is an angle, unchanged)."""
    requirement = scaling.apply(milspec.roll_performance(flight_class, category, speed_range))
    limits, ref = _limits(requirement), requirement.reference
    bank = requirement.bank_change_deg
    segment = held_segment(history)
    if segment is None:
        return Criterion(
            "roll_performance",
            None,
            "s",
            None,
            limits,
            ref,
            "not evaluated: the command u is never non-zero",
        )
    start, end = segment
    u0 = float(history["u"].iloc[start])
    if abs(u0) != 1.0:
        return Criterion(
            "roll_performance",
            None,
            "s",
            None,
            limits,
            ref,
            f"not evaluated: the held command is {u0:g}, not a full command (+-1)",
        )
    time = history["time_s"].to_numpy()[start:end] - history["time_s"].iloc[start]
    phi = unwrapped_phi_deg(history)[start:end]
    reached = first_crossing_time(time, math.copysign(1.0, u0) * (phi - phi[0]), bank)
    if math.isnan(reached):
        if time[-1] > requirement.limits[2]:
            return Criterion(
                "roll_performance",
                None,
                "s",
                None,
                limits,
                ref,
                f"{bank:g} deg not reached in {time[-1]:.3g} s of held full command "
                f"(Level 3 allows {requirement.limits[2]:g} s): beyond Level 3",
            )
        return Criterion(
            "roll_performance",
            None,
            "s",
            None,
            limits,
            ref,
            f"not evaluated: the held command ends after {time[-1]:.3g} s, before "
            f"{bank:g} deg and before the Level 3 time",
        )
    return Criterion(
        "roll_performance",
        reached,
        "s",
        requirement.level(reached),
        limits,
        ref,
        f"time to a {bank:g} deg bank change from the start of the held "
        f"{'left-bank (+)' if u0 > 0 else 'right-bank (-)'} command",
    )


def roll_rate_oscillation(
    history: pd.DataFrame, category: str, scaling: CriteriaScaling = UNSCALED
) -> Criterion:
    """First minimum over first peak of the roll rate under the held command (3.3.2.2); a ratio,
    so ``scaling`` leaves its limits unchanged (the reference still names it)."""
    requirement = scaling.apply(milspec.roll_rate_oscillation(category))
    limits, ref = _limits(requirement), requirement.reference
    segment = held_segment(history)
    if segment is None:
        return Criterion(
            "roll_rate_oscillation",
            None,
            "-",
            None,
            limits,
            ref,
            "not evaluated: the command u is never non-zero",
        )
    start, end = segment
    direction = math.copysign(1.0, history["u"].iloc[start])
    rate = direction * history["p_deg_s"].to_numpy()[start:end]
    phi = unwrapped_phi_deg(history)[start:end]
    phi = direction * (phi - phi[0])
    if phi[-1] < 0:
        return Criterion(
            "roll_rate_oscillation",
            None,
            "-",
            None,
            limits,
            ref,
            "the bank angle changes against the commanded direction: beyond Level 3",
        )
    interior = np.flatnonzero((rate[1:-1] > rate[:-2]) & (rate[1:-1] >= rate[2:])) + 1
    if interior.size == 0:
        return Criterion(
            "roll_rate_oscillation",
            None,
            "-",
            1,
            limits,
            ref,
            "the roll rate has no peak under the held command: no oscillation",
        )
    peak = int(interior[0])
    if rate[peak] <= 0:
        return Criterion(
            "roll_rate_oscillation",
            None,
            "-",
            None,
            limits,
            ref,
            "not evaluated: the roll rate's first peak is not in the commanded direction",
        )
    after = rate[peak:]
    minima = np.flatnonzero((after[1:-1] < after[:-2]) & (after[1:-1] <= after[2:])) + 1
    if minima.size == 0:
        return Criterion(
            "roll_rate_oscillation",
            None,
            "-",
            1,
            limits,
            ref,
            "the roll rate peaks but has no minimum after it within the record",
        )
    ratio = float(after[int(minima[0])] / rate[peak])
    return Criterion(
        "roll_rate_oscillation",
        ratio,
        "-",
        requirement.level(ratio),
        limits,
        ref,
        "roll rate at the first minimum after the first peak over the first-peak rate",
    )


def evaluate(
    history: pd.DataFrame,
    flight_class: str,
    category: str,
    speed_range: str | None = None,
    scaling: CriteriaScaling = UNSCALED,
) -> list[Criterion]:
    """All four criteria for one history, Class and Category.

    Parameters
    ----------
    history : pandas.DataFrame or run result
        Columns ``time_s, phi_deg, p_deg_s, u`` (and ``target_deg`` for paper_t63): a
        plasma-fcs history, a JSBSim script CSV or any roll record; a run's result (the
        `plasma_fcs.runs.simulate.RunResult` of ``simulate``) stands for its ``history``.
    flight_class, category : str
        MIL-F-8785C Class (I, II-L, II-C, III, IV) and Flight Phase Category (A, B, C).
    speed_range : str or None
        Classes III and IV, Categories A and B.
    scaling : CriteriaScaling
        The limits as written (default) or Froude-scaled to the aircraft's span
        (`plasma_fcs.grading.scaling`); each Criterion's limits carry the values applied.

    Returns
    -------
    list of Criterion
        paper_t63, tau_R, roll_performance, roll_rate_oscillation.

    Examples
    --------
    >>> import numpy as np, pandas as pd
    >>> t = np.arange(0.0, 4.0, 0.001)
    >>> rate = 60.0 * -np.expm1(-t / 0.8)  # a first-order roll mode, tau = 0.8 s
    >>> phi = 60.0 * (t - 0.8 * -np.expm1(-t / 0.8))
    >>> history = pd.DataFrame({"time_s": t, "phi_deg": phi, "p_deg_s": rate, "u": 1.0})
    >>> tau = evaluate(history, "I", "A")[1]
    >>> round(tau.value, 3), tau.level, tau.beyond_level_3
    (0.8, 1, False)
    """
    milspec.check_class(flight_class, category)
    history = validate_history(history)
    return [
        paper_t63(history, scaling),
        tau_r(history, flight_class, category, scaling=scaling)[0],
        roll_performance(history, flight_class, category, speed_range, scaling),
        roll_rate_oscillation(history, category, scaling),
    ]
