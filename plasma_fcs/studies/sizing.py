"""Actuator sizing: how much more plasma authority a MIL-F-8785C Level needs.

The question is answered on the flown JSBSim response, not on a formula: the multiplier k on
today's plasma authority (the rig's ``plasma/authority-scale``, which scales the moment in the paper
dynamics and the plasma strips' lift increment in the physical ones) is varied, the wing is flown
at each trial k, and a bracketing root finder (`scipy.optimize.brentq`) finds the k at which the
criterion sits exactly on the Level's limit.

* **roll performance**: the margin is phi_k(T_L) / dphi - 1, the bank reached at the Level's time
  T_L under the held full command over the table's bank change; it is continuous and grows with k,
  and its root is the k at which the roll-performance time equals T_L.
* **tau_R, roll-rate oscillation, paper t63**: the margin is the criterion's distance to its limit,
  relative (a criterion with no value that misses the Level counts -1, one that meets it +1).

A criterion already met at k = 1 is reported as "already met", with the smallest multiplier that
still meets it (below 1: the margin; met down to `MIN_MULTIPLIER`: independent of the plasma).
A criterion that `MAX_MULTIPLIER` does not reach is "unreachable", with the limiting number.
Grids and the ``size()`` API are in `plasma_fcs.studies.sizing_map`.

What k means physically: the plasma strips of a bank must produce k times today's lift increment.
Today's effective strip increment is read from the flown rig, dC_z = M / (qbar S b k_strip) (the
moment M the law assumes, k_strip the strip-theory factor of the XML), and the tunnel-data
equivalent is that over the calibration factor. The model's plasma increment is linear in the
momentum coefficient up to a saturation (plasma_wing.xml: dC = dC(15 m/s) g, g = min(r, 4),
r = C_mu / C_mu(15 m/s)), so the momentum coefficient needed is k times today's,
C_mu = k C_mu,today = k r C_mu(15 m/s), and the model can give it only while k g <= 4
(``within_cmu_saturation``). The absolute C_mu,today = F' / (qbar c), the body force and the power
are in `plasma_fcs.studies.sizing_physics` (F' estimated from the paper's own numbers in
`plasma_fcs.vehicles.dbd`, overridable), with the first-order closed form beside the flown answer.

The Level's limits are MIL-F-8785C's as written (``criteria="unscaled"``, the default: it keeps
the answers comparable with the paper's own use of the table) or Froude-scaled to the wing's
span against ``reference_span_m`` (``criteria="froude"``, `plasma_fcs.grading.scaling`).
"""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass
from functools import lru_cache

import numpy as np
import pandas as pd

from plasma_fcs.errors import InputError, check_choice, check_range
from plasma_fcs.execution.spec import RunSpec
from plasma_fcs.fdm.history import history_frame
from plasma_fcs.grading import flying_qualities as fq
from plasma_fcs.grading import milspec
from plasma_fcs.grading.scaling import CRITERIA_SCALINGS, REFERENCE_SPAN_M, CriteriaScaling
from plasma_fcs.runs.authority import Authority
from plasma_fcs.runs.case import CHORD_M, Case
from plasma_fcs.runs.simulate import fly_trace, hold_trace, rig_for
from plasma_fcs.studies.flight import (
    check_flight,
    flight_field,
    rig_vehicle,
    settle_vehicle,
    vehicle_parameters,
)
from plasma_fcs.studies.sizing_physics import EXTRAPOLATED_NOTE, closed_form_multiplier, placement
from plasma_fcs.vehicles import model_data
from plasma_fcs.vehicles.actuator import BODY_FORCE_RANGE_N_PER_M, POWER_RANGE_W_PER_M
from plasma_fcs.vehicles.dbd import (
    PAPER_BODY_FORCE_N_PER_M,
    PAPER_ELECTRODES_IN_SERIES,
    PAPER_POWER_W_PER_M,
    paper_actuator,
)
from plasma_fcs.vehicles.resources import vehicle_of
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "ACHIEVABLE_DELTA_CZ",
    "CMU_SATURATION_RATIO",
    "CRITERIA",
    "LEVELS",
    "MAX_MULTIPLIER",
    "MIN_MULTIPLIER",
    "MULTIPLIER_RTOL",
    "size_on_rig",
    "size_point",
    "size_run",
    "SizingProblem",
    "SizingResult",
    "STATUSES",
    "TAU_HOLD_S",
]

CRITERIA = ("roll_performance", "tau_R", "roll_rate_oscillation", "paper_t63")
LEVELS = (1, 2, 3)
#: Largest multiplier searched. At x100 the strips' lift increment at alpha = 12 deg would be
#: about 5 in C_z, several times any wing's maximum lift coefficient: beyond it a number means
#: nothing physically. Already beyond x20 the required increment exceeds the wing's own C_z.
MAX_MULTIPLIER = 100.0
#: Smallest multiplier searched when a Level is already met (how much margin there is).
MIN_MULTIPLIER = 1e-3
#: Relative tolerance of the root finder on the multiplier.
MULTIPLIER_RTOL = 1e-6
#: Held command for tau_R and oscillation sizing, s: 15 roll-mode time constants of the damped
#: wing at 15 m/s (0.2 s); on the paper dynamics the rate grows through all of it (unbounded).
TAU_HOLD_S = 3.0
#: REMEMBERED, NOT CHECKED: what the DBD literature reports as achievable, a strip lift increment
#: of about 0.1 in C_z
#: before stall (four times the paper's own 0.025 at 12 deg, 15 m/s). Steady leading-edge DBD on
#: airfoils at Re of order 1e5 - 1e6 gives lift increments of a few hundredths to about 0.1 while
#: the flow is attached, and larger ones (0.2-0.4) only past stall, where it reattaches a
#: separated flow (Post & Corke 2004, AIAA J. 42(11):2177-2184; Corke et al. 2010; Benard &
#: Moreau 2014). The number is an order of magnitude for sizing, not a measured limit of the
#: paper's actuators, and the sources' text was not reached to check it (docs/actuators.md); pass
#: another with ``--achievable-delta-cz``. The body force (``body_force_required_N_per_m``)
#: against the DBD table is the physical comparison.
ACHIEVABLE_DELTA_CZ = 0.1
#: The C_mu law of the model (plasma_wing.xml, aero/plasma/increment-scale): the increment grows
#: linearly with C_mu up to this many times the C_mu of its 15 m/s data, then saturates.
CMU_SATURATION_RATIO = 4.0
STATUSES = ("already met", "sized", "unreachable", "autorotation")


@dataclass(frozen=True)
class SizingProblem:
    """One sizing question: which multiplier makes ``criterion`` reach ``level`` at one point.

    Parameters
    ----------
    level : int
        1, 2 or 3 (the paper's t63 has only a Level 3 bound).
    criterion : str
        One of `CRITERIA`.
    airspeed_m_s, alpha_deg : float
        The point (validated as `Case` validates them).
    dynamics, law, roll_axis, plasma_lag_s, dt_s, plasma_scaling, wing, aircraft : as in `Case`
        (``aircraft``: any rig vehicle, a built-in or a description's).
    flight_class, category, speed_range : the MIL-F-8785C rows.
    target_deg : float
        The closed-loop command of the t63 criterion, deg.
    achievable_delta_cz : float
        The strip lift increment taken as achievable, for the iso-line and the ratio.
    criteria : {"unscaled", "froude"}
        MIL-F-8785C's limits as written, or Froude-scaled to the wing's span.
    reference_span_m : float
        The Froude reference's span, m (default 11, a Cessna 172).
    paper_body_force_N_per_m : float
        Body force per metre of span of the paper's actuator as measured in the tunnel (the one
        behind the dC_z table), N/m (default the estimate of `plasma_fcs.vehicles.dbd`).
    paper_power_W_per_m : float
        Its electrical power per metre of span, W/m (default 180 W over the tunnel's 0.2 m).
    """

    level: int = 1
    criterion: str = "roll_performance"
    airspeed_m_s: float = flight_field("airspeed_m_s")
    alpha_deg: float = flight_field("alpha_deg")
    dynamics: str = flight_field("dynamics", "physical")
    law: str = flight_field("law")
    flight_class: str = "I"
    category: str = "A"
    speed_range: str | None = None
    target_deg: float = flight_field("target_deg")
    dt_s: float = flight_field("dt_s")
    roll_axis: str = flight_field("roll_axis")
    plasma_lag_s: float | None = flight_field("plasma_lag_s")
    achievable_delta_cz: float = ACHIEVABLE_DELTA_CZ
    plasma_scaling: str = flight_field("plasma_scaling")
    wing: str | None = None
    criteria: str = "unscaled"
    reference_span_m: float = REFERENCE_SPAN_M
    paper_body_force_N_per_m: float = PAPER_BODY_FORCE_N_PER_M
    paper_power_W_per_m: float = PAPER_POWER_W_PER_M
    aircraft: str | Vehicle | None = None

    def __post_init__(self) -> None:
        rig_vehicle(settle_vehicle(self))
        check_flight(self)
        if isinstance(self.level, bool) or self.level not in LEVELS:
            raise InputError(f"level must be 1, 2 or 3, got {self.level!r}")
        check_choice("criterion", self.criterion, CRITERIA)
        if self.criterion == "paper_t63" and self.level != 3:
            raise InputError("level: the paper's t63 has only a Level 3 bound (10 s); use level=3")
        milspec.check_class(self.flight_class, self.category)
        milspec.roll_performance(self.flight_class, self.category, self.speed_range)
        if not (
            isinstance(self.achievable_delta_cz, (int, float))
            and math.isfinite(self.achievable_delta_cz)
            and self.achievable_delta_cz > 0
        ):
            raise InputError(
                f"achievable_delta_cz must be a number > 0, got {self.achievable_delta_cz!r}"
            )
        check_range(
            "paper_body_force_N_per_m",
            self.paper_body_force_N_per_m,
            *BODY_FORCE_RANGE_N_PER_M,
            low_open=True,
        )
        check_range(
            "paper_power_W_per_m", self.paper_power_W_per_m, *POWER_RANGE_W_PER_M, low_open=True
        )
        check_choice("criteria", self.criteria, CRITERIA_SCALINGS)
        self.scaling()
        self.case()

    def scaling(self) -> CriteriaScaling:
        """The criteria's scaling, with the wing's span (`Vehicle.span_m`)."""
        return CriteriaScaling(
            self.criteria, vehicle_of(self.aircraft).span_m, self.reference_span_m
        )

    def case(self, multiplier: float = 1.0, duration_s: float | None = None) -> Case:
        return Case(
            alpha_deg=self.alpha_deg,
            target_deg=self.target_deg,
            airspeed_m_s=self.airspeed_m_s,
            dt_s=self.dt_s,
            duration_s=duration_s,
            law=self.law,
            authority=Authority(scale=multiplier),
            dynamics=self.dynamics,
            roll_axis=self.roll_axis,
            plasma_lag_s=self.plasma_lag_s,
            plasma_scaling=self.plasma_scaling,
            wing=self.wing,
            aircraft=self.aircraft,
        )

    def limit(self, scaled: bool = True) -> tuple[float, str, float | None]:
        """(the Level's limit, its sense "max"/"min", the bank change in deg or None), scaled
        as ``criteria`` says (``scaled=False``: as written).

        Examples
        --------
        >>> SizingProblem(level=1).limit()     # Class I, Category A: 60 deg in 1.3 s
        (1.3, 'max', 60.0)
        >>> limit = SizingProblem(level=1, criteria="froude").limit()[0]
        >>> round(limit, 4)                    # 1.3 s x sqrt(3 / 11)
        0.6789
        """
        scaling = self.scaling() if scaled else CriteriaScaling()
        if self.criterion == "paper_t63":
            return scaling.limit(fq.PAPER_T63_BOUND_S, "s"), "max", None
        if self.criterion == "roll_performance":
            req = milspec.roll_performance(self.flight_class, self.category, self.speed_range)
        elif self.criterion == "tau_R":
            req = milspec.roll_mode_time_constant(self.flight_class, self.category)
        else:
            req = milspec.roll_rate_oscillation(self.category)
        req = scaling.apply(req)
        return req.limits[self.level - 1], req.sense, req.bank_change_deg


@dataclass(frozen=True)
class SizingResult:
    """The answer to one `SizingProblem`.

    Attributes
    ----------
    problem : SizingProblem
    status : {"already met", "sized", "unreachable", "autorotation"}
    multiplier : float
        Smallest multiplier on today's authority that reaches the Level (NaN if unreachable;
        below 1 when already met: the margin; `MIN_MULTIPLIER` when met at any authority).
    limit : float
        The Level's limit (s, or the oscillation ratio).
    value_today, value_at_multiplier : float
        The criterion flown at x1 and at the multiplier (NaN where it has no value).
    delta_cz_today, delta_cz_required : float
        Effective lift increment of a plasma bank's strips, today and required.
    delta_cz_table_required : float
        The same in the tunnel data's terms (over the calibration factor).
    cmu_today, cmu_required : float
        Momentum coefficient F' / (qbar c), today (ASSUMED body force) and required (linear).
    cmu_ratio_required : float
        The required C_mu over the C_mu of the 15 m/s data, k r (r = qbar(15 m/s) / qbar).
    within_cmu_saturation : bool
        Whether the model's C_mu law can give the increment at all: the increment saturates at
        `CMU_SATURATION_RATIO` times its 15 m/s value (issue 11's g = min(r, 4)), so k g <= 4.
    achievable_multiplier : float
        The multiplier at which the strips would give the literature's achievable increment.
    flights : int
        JSBSim flights the search took.
    reason : str
        The answer in words, with the limiting number when unreachable.
    limit_unscaled : float
        The Level's limit as MIL-F-8785C writes it (equal to ``limit`` when unscaled).
    scale_time_factor : float
        sqrt(b / b_ref) when Froude-scaled, else 1.
    multiplier_closed_form : float
        The first-order closed form's multiplier (roll performance only; NaN otherwise).
    body_force_tunnel_N_per_m, body_force_today_N_per_m, body_force_required_N_per_m : float
        Body force per metre of span: the paper's actuator as measured, today's (calibrated to
        R1), and required (k times today's), N/m.
    body_force_per_electrode_required_N_per_m : float
        The required one over the electrodes in series (the 19 adding), N/m.
    power_today_W, power_required_W : float
        One bank's electrical power, today and required (power per metre proportional to body
        force, ASSUMED), W.
    table_note : str
        `EXTRAPOLATED_NOTE` when the required increment in tunnel terms exceeds the largest the
        section data hold, else "within the table's range".
    placement : str
        The required body force per electrode against the DBD table.
    """

    problem: SizingProblem
    status: str
    multiplier: float
    limit: float
    value_today: float
    value_at_multiplier: float
    delta_cz_today: float
    delta_cz_required: float
    delta_cz_table_required: float
    cmu_today: float
    cmu_required: float
    cmu_ratio_required: float
    within_cmu_saturation: bool
    achievable_multiplier: float
    flights: int
    reason: str
    limit_unscaled: float = math.nan
    scale_time_factor: float = 1.0
    multiplier_closed_form: float = math.nan
    body_force_tunnel_N_per_m: float = math.nan
    body_force_today_N_per_m: float = math.nan
    body_force_required_N_per_m: float = math.nan
    body_force_per_electrode_required_N_per_m: float = math.nan
    power_today_W: float = math.nan
    power_required_W: float = math.nan
    table_note: str = ""
    placement: str = ""

    def to_dict(self) -> dict:
        """A flat, JSON-ready dict (problem fields first; NaN as None)."""
        out = vehicle_parameters(asdict(self.problem), self.problem)
        for key, value in asdict(self).items():
            if key != "problem":
                out[key] = value
        out["multiplier_over_achievable"] = self.multiplier / self.achievable_multiplier
        out["span_m"] = vehicle_of(self.problem.aircraft).span_m
        return {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in out.items()
        }


class _Flier:
    """Flies one problem's trial multipliers on one rig and measures the criterion's margin."""

    def __init__(self, rig, problem: SizingProblem) -> None:
        self.rig, self.problem = rig, problem
        self.limit, self.sense, self.bank = problem.limit()
        self.scaling = problem.scaling()
        self.flights = 0
        self.cache: dict[float, tuple[float, float, str]] = {}

    def _hold(self, k: float, duration_s: float) -> pd.DataFrame:
        self.flights += 1
        case = self.problem.case(k, duration_s)
        return history_frame(hold_trace(self.rig, case, 1.0, duration_s), case.alpha_deg)

    def criterion(self, k: float, duration_s: float | None = None) -> fq.Criterion:
        """The criterion flown at multiplier k (the full-length flight)."""
        p = self.problem
        if p.criterion == "paper_t63":
            self.flights += 1
            # past the 10 s bound t63 is beyond Level 3 whatever it is: fly no longer than that
            # (a weak trial authority would otherwise lengthen the run as 1 / sqrt(k))
            case = p.case(k, duration_s=self.limit + 1.0)
            self.rig.start(0.0)  # the law reads its nominal authority from the state: the IC's
            history = history_frame(fly_trace(self.rig, case), case.alpha_deg)
            return fq.paper_t63(history, self.scaling)
        if p.criterion == "roll_performance":
            history = self._hold(k, duration_s or 1.5 * self.limit)
            return fq.roll_performance(
                history, p.flight_class, p.category, p.speed_range, self.scaling
            )
        history = self._hold(k, duration_s or TAU_HOLD_S)
        if p.criterion == "tau_R":
            return fq.tau_r(history, p.flight_class, p.category, scaling=self.scaling)[0]
        return fq.roll_rate_oscillation(history, p.category, self.scaling)

    def margin(self, k: float) -> float:
        """>= 0 when the Level is met at multiplier k."""
        if k in self.cache:
            return self.cache[k][0]
        if self.problem.criterion == "roll_performance":
            history = self._hold(k, self.limit + 2 * self.problem.dt_s)
            time = history["time_s"].to_numpy()
            phi = fq.unwrapped_phi_deg(history)
            bank_at_limit = float(np.interp(self.limit, time, phi - phi[0]))
            m = bank_at_limit / self.bank - 1.0
            self.cache[k] = (m, math.nan, f"{bank_at_limit:.4g} deg at {self.limit:g} s")
            return m
        c = self.criterion(k)
        if c.value is None:
            m = 1.0 if (c.level is not None and c.level <= self.problem.level) else -1.0
        elif self.sense == "max":
            m = (self.limit - c.value) / self.limit
        elif math.isinf(self.limit):  # Level 3 of the oscillation: only the direction counts
            m = 1.0 if c.level is not None else -1.0
        else:
            m = (c.value - self.limit) / max(abs(self.limit), 1e-12)
        self.cache[k] = (m, math.nan if c.value is None else c.value, c.reason)
        return m


def _root(flier: _Flier, low: float, high: float) -> float:
    from scipy.optimize import brentq

    return float(brentq(flier.margin, low, high, rtol=MULTIPLIER_RTOL, xtol=1e-12))


def size_on_rig(rig, problem: SizingProblem) -> SizingResult:
    """Answer ``problem`` by flying ``rig`` (built for its point) at trial multipliers."""
    flier = _Flier(rig, problem)
    p = problem
    rig.start(0.0)  # the damping probe and model numbers at the initial condition
    if p.dynamics == "physical" and rig.roll_damping_Nm_s() >= 0.0:
        status, k = "autorotation", math.nan
        how = (
            f"not sized: the roll mode diverges (roll damping {rig.roll_damping_Nm_s():+.3g} "
            "N m s/rad >= 0, the stalled wing autorotates), so the roll criteria do not apply"
        )
    elif flier.margin(1.0) >= 0.0:
        if flier.margin(MIN_MULTIPLIER) >= 0.0:
            status, k = "already met", MIN_MULTIPLIER
            how = (
                f"already met at any authority down to x{MIN_MULTIPLIER:g}: set by the roll "
                "dynamics, not by the plasma"
            )
        else:
            status, k = "already met", _root(flier, MIN_MULTIPLIER, 1.0)
            how = f"already met; still met down to x{k:.4g} of today's authority"
    else:
        low, high = 1.0, 1.0
        step = 4.0 if p.criterion == "roll_performance" else 10.0
        while flier.margin(high) < 0.0 and high < MAX_MULTIPLIER:
            low, high = high, min(MAX_MULTIPLIER, high * step)
        if flier.margin(high) < 0.0:
            status, k = "unreachable", math.nan
            how = _unreachable_reason(flier)
        else:
            status, k = "sized", _root(flier, low, high)
            how = f"needs x{k:.4g} today's plasma authority"
    limit = flier.limit
    today = flier.criterion(1.0) if status != "autorotation" else None
    at_k = flier.criterion(k) if math.isfinite(k) else None
    # physical meaning: today's effective strip increment from the rig's moment, read at the
    # initial condition (qbar, and the C_mu factor with it, drifts in the last bits in flight)
    rig.start(0.0)
    strip_k = model_data.constant(model_data.STRIP_K, p.aircraft)
    calibration = model_data.constant(model_data.CALIBRATION, p.aircraft)
    qbar = rig.qbar_Pa
    dcz_today = rig.nominal_moment_Nm / (qbar * rig.wing_area_m2 * rig.span_m * strip_k)
    # the body force today: calibrated to R1 (module docstring of sizing_physics); a rig that
    # holds C_mu constant (plasma_scaling "constant") holds F' / qbar constant instead
    actuator = paper_actuator(calibrated=True, calibration_factor=calibration)
    force_ratio = 1.0 if p.plasma_scaling == "cmu" else 1.0 / rig.cmu_ratio
    force_tunnel = p.paper_body_force_N_per_m
    force_today = calibration * force_tunnel * force_ratio
    bank_length_m = actuator.electrode_length_m / 2.0  # one side fires
    power_today = calibration * p.paper_power_W_per_m * force_ratio * bank_length_m
    cmu_today = force_today / (qbar * CHORD_M)
    achievable = p.achievable_delta_cz / dcz_today
    dcz_table_required = k * dcz_today / calibration
    beyond = math.isfinite(dcz_table_required) and dcz_table_required > _table_max(p.aircraft)
    closed = math.nan
    if p.criterion == "roll_performance" and status != "autorotation":
        closed = closed_form_multiplier(
            rig.nominal_moment_Nm, rig.ixx_kg_m2, -rig.roll_damping_Nm_s(), limit, flier.bank
        )
    per_electrode = k * force_today / PAPER_ELECTRODES_IN_SERIES
    value = lambda c: math.nan if c is None or c.value is None else float(c.value)  # noqa: E731
    return SizingResult(
        problem=p,
        status=status,
        multiplier=k,
        limit=limit,
        value_today=value(today),
        value_at_multiplier=value(at_k),
        delta_cz_today=dcz_today,
        delta_cz_required=k * dcz_today,
        delta_cz_table_required=dcz_table_required,
        cmu_today=cmu_today,
        cmu_required=k * cmu_today,
        cmu_ratio_required=k * rig.cmu_ratio,
        within_cmu_saturation=bool(
            math.isfinite(k) and k * rig.increment_scale <= CMU_SATURATION_RATIO
        ),
        achievable_multiplier=achievable,
        flights=flier.flights,
        reason=f"Level {p.level} {p.criterion} (limit {limit:.4g}, {p.criteria} criteria) at "
        f"{p.airspeed_m_s:g} m/s, alpha {p.alpha_deg:g} deg, {p.dynamics} dynamics: {how}",
        limit_unscaled=p.limit(scaled=False)[0],
        scale_time_factor=flier.scaling.time_factor,
        multiplier_closed_form=closed,
        body_force_tunnel_N_per_m=force_tunnel,
        body_force_today_N_per_m=force_today,
        body_force_required_N_per_m=k * force_today,
        body_force_per_electrode_required_N_per_m=per_electrode,
        power_today_W=power_today,
        power_required_W=k * power_today,
        table_note=EXTRAPOLATED_NOTE if beyond else "within the table's range",
        placement=placement(per_electrode),
    )


@lru_cache(maxsize=8)
def _table_max(wing: str | Vehicle) -> float:
    """The largest plasma lift increment the section data hold at any alpha (C_z,on - C_z,off)."""
    alpha, on = model_data.table(model_data.CZ_ON, wing)
    alpha_off, off = model_data.table(model_data.CZ_OFF, wing)
    return float(np.max(on - np.interp(alpha, alpha_off, off)))


def _unreachable_reason(flier: _Flier) -> str:
    p = flier.problem
    if p.criterion == "tau_R" and p.dynamics == "paper":
        return (
            "no multiplier reaches it: the paper dynamics have no roll damping, so the held-"
            "command roll rate grows without bound at any authority and no first-order roll "
            f"mode (tau_R) exists (flown at x1 and x{MAX_MULTIPLIER:g})"
        )
    if p.criterion == "roll_performance":
        history = flier._hold(MAX_MULTIPLIER, flier.limit + 2 * p.dt_s)
        phi = fq.unwrapped_phi_deg(history)
        reached = float(np.interp(flier.limit, history["time_s"].to_numpy(), phi - phi[0]))
        rate = float(history["p_deg_s"].iloc[-1])
        speed = p.airspeed_m_s
        span = flier.rig.span_m
        helix = math.radians(rate) * span / (2 * speed)
        outer = 1.0625  # centre of the outermost plasma strip, m (Systems/physical_roll.xml)
        vanish = math.degrees(math.radians(p.alpha_deg) * speed / outer)
        needed = flier.bank / flier.limit
        return (
            f"no multiplier up to x{MAX_MULTIPLIER:g} reaches it: at x{MAX_MULTIPLIER:g} the "
            f"wing banks {reached:.1f} deg in {flier.limit:g} s (the Level needs "
            f"{flier.bank:g} deg, an average {needed:.1f} deg/s) and its roll rate levels "
            f"off at {rate:.1f} deg/s (helix angle pb/2U = {helix:.3f} rad): the roll "
            "damping caps the steady roll rate, and the rising wing's plasma strips lose "
            "their angle of attack as it rolls (alpha - p y/U), so their lift increment "
            f"vanishes on the outermost strip at p = alpha U / y = {vanish:.1f} deg/s, "
            "whatever the authority"
        )
    c = flier.criterion(MAX_MULTIPLIER)
    return (
        f"no multiplier up to x{MAX_MULTIPLIER:g} reaches it: at x{MAX_MULTIPLIER:g} "
        f"{c.criterion} = {'n/a' if c.value is None else format(c.value, '.4g')} "
        f"(Level {c.level_label}; {c.reason})"
    )


def size_point(problem: SizingProblem) -> SizingResult:
    """Answer one sizing problem on a fresh rig."""
    return size_on_rig(rig_for(problem.case()), problem)


def size_run(rig, spec: RunSpec, columns: dict, *, problem: dict) -> dict:
    """The worker's side of a sizing grid or table (the `RunSpec.evaluate` hook): size the
    problem at the spec's point on the worker's rig; the SizingResult as flat columns."""
    point = SizingProblem(
        **{**problem, "airspeed_m_s": spec.case.airspeed_m_s, "alpha_deg": spec.case.alpha_deg}
    )
    record = size_on_rig(rig, point).to_dict()
    return {
        k: (math.nan if v is None else v)
        for k, v in record.items()
        if k
        not in (
            "level",
            "criterion",
            "dynamics",
            "law",
            "flight_class",
            "category",
            "speed_range",
            "target_deg",
            "dt_s",
            "roll_axis",
            "plasma_lag_s",
            "achievable_delta_cz",
            "alpha_deg",
            "plasma_scaling",
            "wing",
            "aircraft",
            "criteria",
            "reference_span_m",
            "paper_body_force_N_per_m",
            "paper_power_W_per_m",
        )
    }
