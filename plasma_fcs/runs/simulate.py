"""Runs: a case (or a command series) flown on the rig by its law, returned as result objects."""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import pandas as pd

from plasma_fcs.budget import run_steps
from plasma_fcs.errors import InputError
from plasma_fcs.fdm.door import sim_time_grid
from plasma_fcs.fdm.history import Trace, history_frame
from plasma_fcs.fdm.model_check import ensure_model_loads
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.grading.metrics import StepMetrics, minimum_time_damped_s, step_metrics
from plasma_fcs.laws.bang_bang import damped_law, hold_law, paper_law
from plasma_fcs.laws.compensated import compensated_law
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.plant_minimum_time import plant_minimum_time
from plasma_fcs.runs.series import CommandSeries, series_duration_s, tracking
from plasma_fcs.vehicles.builtin import DEFAULT
from plasma_fcs.vehicles.resources import vehicle_of
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "apply_authority",
    "default_duration_s",
    "fly_case",
    "fly_trace",
    "free_flight_trim_alpha_deg",
    "hold_trace",
    "law_for",
    "model_roll_time_constant_s",
    "nominal_authority_rad_s2",
    "physical_roll_time_constant_s",
    "rig_for",
    "run_duration_s",
    "run_rows",
    "RunResult",
    "SeriesResult",
    "SETTLE_MARGIN_S",
    "simulate",
    "simulate_hold",
    "simulate_series",
]

#: Default run length: 2 T* + this margin, s.
SETTLE_MARGIN_S = 1.0


@dataclass(frozen=True)
class RunResult:
    """A flown case: its history, metrics and the nominal model numbers the law used.

    Attributes
    ----------
    case : Case
    history : pandas.DataFrame
        Columns ``time_s, phi_deg, p_deg_s, alpha_deg, target_deg, u, roll_moment_Nm``.
    metrics : StepMetrics
    authority_rad_s2 : float
        Nominal roll acceleration M / I_x assumed by the law, rad/s^2.
    nominal_moment_Nm : float
        Nominal plasma moment M at the case's angle of attack, N m.
    minimum_time_s : float
        Rest-to-rest minimum time of the nominal model, s: the double integrator's
        T* = 2 sqrt(dphi / a) for the paper dynamics; for the physical ones in wind-axis roll the
        plant's own, found numerically on JSBSim (`plasma_fcs.runs.plant_minimum_time`: the strip
        model without lag), else the linear damped roll's closed form.
    roll_time_constant_s : float
        The model's roll-mode time constant I_x / (-L_p), s (inf without roll damping).
    increment_scale : float
        g, the C_mu scaling of the plasma increment at the case's airspeed (1 at 15 m/s).
    minimum_time_linear_s : float
        The cross-check: the closed form of the linear model (double integrator, or damped roll
        with the model's a and tau), s.
    """

    case: Case
    history: pd.DataFrame
    metrics: StepMetrics
    authority_rad_s2: float
    nominal_moment_Nm: float
    minimum_time_s: float
    roll_time_constant_s: float = math.inf
    increment_scale: float = 1.0
    minimum_time_linear_s: float = math.nan


@dataclass(frozen=True)
class SeriesResult:
    """A flown command series: its history and the tracking of each command.

    Attributes
    ----------
    series : CommandSeries
    case : Case
        Angle of attack, step, duration and authority of the run.
    history : pandas.DataFrame
        As for `RunResult`; target_deg follows the commands.
    tracking : pandas.DataFrame
        One row per command (see `plasma_fcs.runs.series.tracking`).
    authority_rad_s2 : float
        Nominal roll acceleration M / I_x assumed by the law, rad/s^2.
    """

    series: CommandSeries
    case: Case
    history: pd.DataFrame
    tracking: pd.DataFrame
    authority_rad_s2: float


def default_duration_s(case: Case, authority_rad_s2: float, tau_s: float = math.inf) -> float:
    """The case's duration, or 2 T_min + 1 s (long enough to settle) when it has none; T_min is
    the minimum time of the nominal model (damped when ``tau_s`` is finite)."""
    if case.duration_s is not None:
        return case.duration_s
    return 2.0 * minimum_time_damped_s(case.target_rad, authority_rad_s2, tau_s) + SETTLE_MARGIN_S


def apply_authority(rig: Rig, case: Case) -> None:
    """Give the rig the case's true plasma authority (the law keeps assuming the nominal one)
    and its sensors."""
    rig.set_authority(
        case.authority.scale, case.authority.sine_amplitude, case.authority.sine_freq_hz
    )
    sensors = case.sensors
    rig.set_sensors(
        math.radians(sensors.noise_phi_deg),
        math.radians(sensors.noise_p_deg_s),
        sensors.bits,
        sensors.delay_steps(case.dt_s),
        sensors.seed,
    )


def model_roll_time_constant_s(rig: Rig, case: Case) -> float:
    """The nominal model's roll-mode time constant: the rig's for the physical dynamics,
    infinite for the paper's (no roll damping)."""
    return rig.roll_time_constant_s() if case.dynamics == "physical" else math.inf


def law_for(case: Case, rig: Rig):
    """The case's law, with the nominal model numbers it needs, read from the rig."""
    authority = rig.nominal_authority_rad_s2
    if case.law == "damped":
        tau = rig.roll_time_constant_s()
        # a divergent roll mode (stalled wing) has no damped-law form: the paper's law applies
        return damped_law(authority, tau if tau > 0 else math.inf)
    if case.law == "hold":
        return hold_law(authority, math.radians(case.hold_band_deg))
    if case.law in ("compensated", "adaptive"):
        tau = model_roll_time_constant_s(rig, case)
        # a divergent roll mode (stalled wing) has no damped form: the undamped prediction
        tau = tau if tau > 0 else math.inf
        lag = case.lag_s if case.lag_s < tau else 0.0
        sensors = case.sensors
        if case.law == "adaptive":
            from plasma_fcs.laws.adaptive import adaptive_law

            law = adaptive_law(
                authority,
                case.dt_s,
                tau,
                lag,
                noisy=bool(sensors.noise_phi_deg or sensors.noise_p_deg_s or sensors.bits),
            )
        else:
            law = compensated_law(authority, case.dt_s, tau, lag)
        law.set_delay(sensors.delay_steps(case.dt_s))
        if sensors.noise_phi_deg or sensors.noise_p_deg_s:
            law.enable_observer(
                math.radians(sensors.noise_phi_deg), math.radians(sensors.noise_p_deg_s)
            )
        if sensors.bits:  # a quantisation step is not noise: rest within it
            band, rate = sensors.quantisation_band()
            law.rest_band_rad, law.rest_rate_rad_s = (
                max(law.rest_band_rad, band),
                max(law.rest_rate_rad_s, rate),
            )
            law.set_authority(law.authority_rad_s2)
        return law
    return paper_law(authority)


def fly_case(rig: Rig, case: Case, series: CommandSeries | None = None) -> pd.DataFrame:
    """Fly ``case`` (or ``series`` at the case's alpha, dt and authority) on ``rig``.

    The rig must have been built for the case's angle of attack, airspeed and step.

    Returns
    -------
    pandas.DataFrame
        The history.
    """
    return history_frame(fly_trace(rig, case, series), case.alpha_deg)


def fly_trace(
    rig: Rig,
    case: Case,
    series: CommandSeries | None = None,
    until_fraction: float | None = None,
) -> Trace:
    """As `fly_case`, returning the rig's raw `Trace` (SI arrays).

    ``until_fraction`` (single rolls only): end the run at the first row at or beyond this
    fraction of the commanded bank angle (the rig starts wings level), for a study that needs
    nothing after that crossing; the rows flown are exactly the whole run's first rows."""
    authority = rig.nominal_authority_rad_s2
    law = law_for(case, rig)
    apply_authority(rig, case)
    tau = model_roll_time_constant_s(rig, case) if series is None else math.inf
    n_rows = run_rows(case, authority, tau, series)  # bounded before anything is allocated
    if series is None:
        targets = np.full(n_rows, case.target_rad)
    else:
        targets = series.targets_rad_at(sim_time_grid(n_rows, case.dt_s))
    until = (
        None if until_fraction is None or series is not None else until_fraction * case.target_rad
    )
    return rig.fly(law, targets, until)


def run_duration_s(
    case: Case,
    authority_rad_s2: float,
    tau_s: float = math.inf,
    series: CommandSeries | None = None,
) -> float:
    """How long `fly_trace` flies ``case`` (or ``series``), s; inf if it would never end.

    A weaker true moment than nominal needs longer: a single roll is sized for the weaker of the
    two (``authority_rad_s2`` times the case's scale, when below 1).
    """
    if case.duration_s is not None:
        return float(case.duration_s)
    try:
        if series is not None:
            return float(series_duration_s(series, authority_rad_s2))
        slowest = authority_rad_s2 * min(1.0, case.authority.scale)
        if not slowest > 0:
            return math.inf
        return float(default_duration_s(case, slowest, tau_s))
    except (ZeroDivisionError, OverflowError, ValueError):
        return math.inf


def run_rows(
    case: Case,
    authority_rad_s2: float,
    tau_s: float = math.inf,
    series: CommandSeries | None = None,
    advice: str | None = None,
) -> int:
    """Rows of the history `fly_trace` returns (steps + 1), within `budget.MAX_RUN_STEPS`.

    Raises
    ------
    InputError
        If the run would take too many steps; the message says what to change.
    """
    weak = series is None and case.duration_s is None and case.authority.scale < 1.0
    if advice is None and weak:
        advice = (
            ", shorten duration_s or raise the authority scale (the default length grows "
            "as 1 / sqrt(scale))"
        )
    return (
        run_steps(run_duration_s(case, authority_rad_s2, tau_s, series), case.dt_s, advice=advice)
        + 1
    )


def rig_for(case: Case, *, verbose: bool = False) -> Rig:
    """A fresh rig for the case's angle of attack, airspeed and step; for a free-flight vehicle,
    its `plasma_fcs.fdm.free_flight.FreeFlight` trimmed level at the case's airspeed (the case's
    angle of attack does not apply: the trim sets it), which flies the same laws and traces."""
    ensure_model_loads(case.aircraft)  # a JSBSim crash becomes an error, not an abort
    if case.vehicle.kind == "free_flight":
        from plasma_fcs.fdm.free_flight import FreeFlight

        return FreeFlight(
            aircraft=case.vehicle,
            airspeed_m_s=case.airspeed_m_s,
            dt_s=case.dt_s,
            plasma_lag_s=case.lag_s,
            plasma_scaling=case.plasma_scaling,
            verbose=verbose,
        )
    return Rig(
        alpha_deg=case.alpha_deg,
        airspeed_m_s=case.airspeed_m_s,
        dt_s=case.dt_s,
        dynamics=case.dynamics,
        roll_axis=case.roll_axis,
        plasma_lag_s=case.lag_s,
        plasma_scaling=case.plasma_scaling,
        aircraft=case.aircraft,
        verbose=verbose,
    )


def simulate(case: Case, *, verbose: bool = False) -> RunResult:
    """Fly ``case`` on a fresh rig and return its `RunResult`.

    Examples
    --------
    >>> result = simulate(Case(alpha_deg=12.0, target_deg=10.0))
    >>> round(result.minimum_time_s, 2), result.metrics.overshoot_pct < 1.0
    (1.5, True)
    """
    rig = rig_for(case, verbose=verbose)
    history = fly_case(rig, case)
    authority = rig.nominal_authority_rad_s2
    tau = model_roll_time_constant_s(rig, case)
    # a divergent roll mode (tau < 0, stalled wing) has no rest-to-rest minimum time
    linear = minimum_time_damped_s(case.target_rad, authority, tau) if tau > 0 else math.nan
    t_min = linear
    if case.dynamics == "physical" and case.roll_axis == "wind":
        plant = Rig(
            alpha_deg=case.alpha_deg,
            airspeed_m_s=case.airspeed_m_s,
            dt_s=case.dt_s,
            dynamics="physical",
            plasma_scaling=case.plasma_scaling,
            aircraft=case.aircraft,
        )
        t_min = plant_minimum_time(case.target_rad, alpha_deg=case.alpha_deg, rig=plant).time_s
    return RunResult(
        case=case,
        history=history,
        metrics=step_metrics(
            history, case.vehicle.plasma_power_W, case.vehicle.plasma_power_right_W
        ),
        authority_rad_s2=authority,
        nominal_moment_Nm=rig.nominal_moment_Nm,
        minimum_time_s=t_min,
        roll_time_constant_s=tau,
        increment_scale=rig.increment_scale,
        minimum_time_linear_s=linear,
    )


def simulate_series(
    series: CommandSeries, case: Case | None = None, *, verbose: bool = False
) -> SeriesResult:
    """Fly a command series with the case's law in Python, one evaluation per JSBSim step.

    Parameters
    ----------
    series : CommandSeries
    case : Case, optional
        Angle of attack, airspeed, step, authority and duration (its target is ignored; default
        duration: the last command's time plus time to settle, `series_duration_s`).

    Examples
    --------
    >>> result = simulate_series(CommandSeries.parse("0:10,3:-10"))
    >>> result.tracking["reached"].tolist()
    [True, True]
    """
    case = case if case is not None else Case(target_deg=series.targets_deg[0])
    if case.dynamics != "paper":
        raise InputError(
            "command series fly the paper dynamics only: their tracking delay is "
            "measured against the double integrator's time-optimal response"
        )
    rig = rig_for(case, verbose=verbose)
    history = fly_case(rig, case, series)
    authority = rig.nominal_authority_rad_s2
    return SeriesResult(
        series=series,
        case=case,
        history=history,
        tracking=tracking(history, series, authority),
        authority_rad_s2=authority,
    )


@lru_cache(maxsize=256)  # a model constant at each alpha: loading a rig for it costs 25 ms
def nominal_authority_rad_s2(
    alpha_deg: float,
    airspeed_m_s: float = DEFAULT.reference_airspeed_m_s,
    plasma_scaling: str = "cmu",
    aircraft: str | Vehicle = DEFAULT.name,
) -> float:
    """The law's nominal roll acceleration M / I_x at ``alpha_deg``, rad/s^2 (from the model of
    the rig vehicle ``aircraft``: a built-in name, an old wing reading "ar3"/"ar10", a Vehicle;
    a free-flight vehicle's at its level trim at ``airspeed_m_s``, whatever ``alpha_deg``)."""
    if vehicle_of(aircraft).kind == "free_flight":
        return _free_flight_numbers(vehicle_of(aircraft), airspeed_m_s, plasma_scaling)[0]
    return Rig(
        alpha_deg=alpha_deg,
        airspeed_m_s=airspeed_m_s,
        dt_s=0.001,
        plasma_scaling=plasma_scaling,
        aircraft=vehicle_of(aircraft),
    ).nominal_authority_rad_s2


@lru_cache(maxsize=256)
def physical_roll_time_constant_s(
    alpha_deg: float,
    airspeed_m_s: float = DEFAULT.reference_airspeed_m_s,
    aircraft: str | Vehicle = DEFAULT.name,
) -> float:
    """The physical model's roll-mode time constant I_x / (-L_p) at ``alpha_deg``, s (negative:
    a divergent roll mode, the stalled wing autorotates). The plasma-off damping: the same for
    either plasma scaling. A free-flight vehicle's: JSBSim's linearisation at its level trim."""
    if vehicle_of(aircraft).kind == "free_flight":
        return _free_flight_numbers(vehicle_of(aircraft), airspeed_m_s, "cmu")[1]
    return Rig(
        alpha_deg=alpha_deg,
        airspeed_m_s=airspeed_m_s,
        dt_s=0.001,
        dynamics="physical",
        aircraft=vehicle_of(aircraft),
    ).roll_time_constant_s()


@lru_cache(maxsize=64)
def _free_flight_numbers(vehicle: Vehicle, airspeed_m_s: float, plasma_scaling: str):
    """(nominal authority M / I_x, rad/s^2; roll time constant, s; trim alpha, deg) of a
    free-flight vehicle trimmed level at ``airspeed_m_s`` (a trim costs far more than a rig: once
    per process)."""
    from plasma_fcs.fdm.free_flight import FreeFlight

    flight = FreeFlight(aircraft=vehicle, airspeed_m_s=airspeed_m_s, plasma_scaling=plasma_scaling)
    return flight.nominal_authority_rad_s2, flight.roll_time_constant_s(), flight.trim.alpha_deg


def free_flight_trim_alpha_deg(vehicle: Vehicle, airspeed_m_s: float) -> float:
    """The angle of attack, deg, of a free-flight vehicle's level trim at ``airspeed_m_s``."""
    return float(_free_flight_numbers(vehicle, airspeed_m_s, "cmu")[2])


def simulate_hold(
    case: Case, command: float, duration_s: float, *, verbose: bool = False
) -> pd.DataFrame:
    """Hold the plasma ``command`` (-1, 0 or +1) from wings level at rest for ``duration_s``:
    the open-loop step response that MIL-F-8785C's roll criteria are defined on.

    Returns
    -------
    pandas.DataFrame
        The history (target_deg is 0: there is no target).

    Examples
    --------
    >>> history = simulate_hold(Case(dynamics="physical"), 1.0, 2.0)
    >>> bool(3.0 < history["p_deg_s"].iloc[-1] < 3.5)  # the damped rate levels off at a tau
    True
    """
    rig = rig_for(case, verbose=verbose)
    return history_frame(hold_trace(rig, case, command, duration_s), case.alpha_deg)


def hold_trace(rig: Rig, case: Case, command: float, duration_s: float) -> Trace:
    """As `simulate_hold` on an existing rig built for the case, returning the raw `Trace`."""
    if duration_s is None:
        raise InputError("a held command needs a duration (duration_s)")
    apply_authority(rig, case)
    return rig.hold(float(command), case.steps(duration_s))
