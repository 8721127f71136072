"""Free flight in turbulence: one gust run, its metrics, and the run a campaign worker executes.

A gust run flies the trimmed UAV (`plasma_fcs.fdm.free_flight.FreeFlight`) in JSBSim's MIL-F-8785C turbulence
(`plasma_fcs.runs.turbulence`), with the inner loops of ``Systems/uav_autopilot.xml`` holding pitch
(elevator) and airspeed (throttle) and, optionally, the rudder coordinating; the bank angle is
the plasma's alone, commanded by one of the project's laws from Python, one evaluation per
JSBSim step, or left alone (``law="none"``: no roll control, the baseline).

A JSBSim aircraft with plasma retrofitted (`plasma_fcs.vehicles.retrofit`, e.g. the c172x) flies
no inner loops (`flies_inner_loops`): the UAV's inner-loop gains are not this aircraft's: its
elevator and throttle are held at the trim's (and its rudder, the coordinator being one of the
loops); its airspeed and pitch drift with the gusts and are reported (``airspeed_error_m_s``,
``pitch_error_deg``). The project's own UAVs, built in or described by a TOML file, fly the loops.

Assumptions a flight-test engineer would ask about, all stated here and in the report:

* The laws' model is the free-flight roll mode: the nominal plasma authority M / I_x of the UAV's
  own model at its trim angle of attack, and τ_R from JSBSim's linearisation of the trimmed UAV
  (issue 12; `FreeFlight.roll_time_constant_s`), never the rig's. The plasma lag is the physical
  dynamics' default 2 c / U.
* Run = a lead-in (`LEAD_IN_S`, excluded from the statistics: the gust filters start from rest
  and need a few correlation times of the lateral gust, L_u / 2V = 8.8 s at 100 m, to become
  stationary) followed by the evaluation window (60 s by default).
* A bank hold at a non-zero target starts in that bank (ic/phi), wings released from the trim's
  α, θ and airspeed, so that "plasma" and "none" are compared from the same state; a wings-level
  hold starts from trim.
* Holding the bank means |φ - φ_T| <= 5 deg throughout the window and RMS <= 2 deg
  (`HOLD_PEAK_DEG`, `HOLD_RMS_DEG`).
* Plasma energy: the vehicle's power per side while on (`Vehicle.plasma_power_W`: the paper's
  180 W for the built-in UAVs), both sides never on together.
* A run whose JSBSim state stops being finite (a departed aircraft's integration blowing up) has
  diverged: its error, sideslip, airspeed and pitch figures are NaN (undefined, never a number
  of the rows before), ``diverged_s`` the time of its first non-finite row, and it does not hold.
"""

from __future__ import annotations

import dataclasses
import threading
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from plasma_fcs.errors import InputError, check_choice, check_range
from plasma_fcs.fdm.history import history_columns
from plasma_fcs.grading.metrics import PLASMA_POWER_W
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.series import CommandSeries
from plasma_fcs.runs.turbulence import NONE, Turbulence
from plasma_fcs.units import RAD_PER_DEG
from plasma_fcs.vehicles.builtin import plasma_uav
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "CONTROLS",
    "first_non_finite_s",
    "flies_inner_loops",
    "fly_gust",
    "GUST_HISTORY_COLUMNS",
    "gust_law",
    "gust_metrics",
    "GUST_TARGET_RANGE_DEG",
    "GustCase",
    "GustMetrics",
    "GustRun",
    "GustSpec",
    "HOLD_PEAK_DEG",
    "HOLD_RMS_DEG",
    "LEAD_IN_S",
    "NO_INNER_LOOPS",
    "roll_model",
    "run_tables",
    "RollModel",
    "trimmed_vehicle",
    "vehicle_for",
    "WINDOW_RANGE_S",
]

#: What a study says of a vehicle that flies no inner loops (`flies_inner_loops`).
NO_INNER_LOOPS = (
    "no inner loops: the UAV's inner-loop gains are not this aircraft's: its elevator and "
    "throttle (and rudder) are held at the trim's; its airspeed and pitch drift with the gusts "
    "and are reported"
)

#: The bank-hold criterion of the issue: peak and RMS bank error over the window, deg.
HOLD_PEAK_DEG = 5.0
HOLD_RMS_DEG = 2.0
#: Lead-in excluded from the statistics, s (module docstring).
LEAD_IN_S = 10.0
#: Control choices: one of the project's laws, or none (the plasma stays off).
CONTROLS = ("paper", "damped", "hold", "compensated", "adaptive", "none")
#: Targets a bank hold accepts, deg (the UAV has no trim beyond a steep turn).
GUST_TARGET_RANGE_DEG = (-45.0, 45.0)
#: Window length, s (at most an hour of flight per run).
WINDOW_RANGE_S = (1.0, 3600.0)
#: History columns kept by a study run.
GUST_HISTORY_COLUMNS = (
    "time_s",
    "phi_deg",
    "p_deg_s",
    "target_deg",
    "u",
    "beta_deg",
    "airspeed_m_s",
)


@dataclass(frozen=True)
class GustCase:
    """What one gust run flies.

    Parameters
    ----------
    turbulence : Turbulence
        Intensity (`plasma_fcs.runs.turbulence.parse_turbulence`); NONE: still air.
    seed : int
        The gust field (JSBSim's atmosphere/randomseed is seed + 1), in [0, 2**31 - 2].
    target_deg : float
        Bank angle to hold, deg, in [-45, 45].
    control : str
        A law name (`CONTROLS`) or "none".
    window_s : float
        Evaluation window after the lead-in, s.
    dt_s : float
        JSBSim step, s.
    airspeed_m_s : float or None
        Trim airspeed, m/s; None (default): the aircraft's reference airspeed.
    coordination : bool
        Rudder turn coordinator on; False for a vehicle that flies none of the UAV's inner loops
        (`flies_inner_loops`: the coordinator is one of them), so the case says what flies.
    series : CommandSeries or None
        A command series (times from the start of the window) instead of one held target.
    lead_in_s : float
        Lead-in before the window, s, in [0, 600].
    aircraft : Vehicle
        The free-flight vehicle with plasma that flies (default the built-in plasma_uav), with
        the inner loops and law properties of ``plasma_fcs.vehicles.properties.UAV_ALL``.

    Examples
    --------
    >>> from plasma_fcs.runs.turbulence import parse_turbulence
    >>> GustCase(parse_turbulence("light"), seed=3).duration_s
    70.0
    """

    turbulence: Turbulence = NONE
    seed: int = 0
    target_deg: float = 0.0
    control: str = "compensated"
    window_s: float = 60.0
    dt_s: float = 0.001
    airspeed_m_s: float | None = None
    coordination: bool = True
    series: CommandSeries | None = None
    lead_in_s: float = LEAD_IN_S
    aircraft: Vehicle = plasma_uav

    def __post_init__(self) -> None:
        check_gust_vehicle(self.aircraft)
        if not flies_inner_loops(self.aircraft):
            object.__setattr__(self, "coordination", False)
        if self.airspeed_m_s is None:
            object.__setattr__(self, "airspeed_m_s", self.aircraft.reference_airspeed_m_s)
        if not isinstance(self.turbulence, Turbulence):
            raise InputError("turbulence must be a Turbulence (plasma_fcs.runs.turbulence)")
        check_choice("control", self.control, CONTROLS)
        check_range("seed", self.seed, 0, 2**31 - 2)
        check_range("target_deg", self.target_deg, *GUST_TARGET_RANGE_DEG)
        check_range("window_s", self.window_s, *WINDOW_RANGE_S)
        check_range("lead_in_s", self.lead_in_s, 0.0, 600.0)
        # the law case validates dt and airspeed with the project's ranges
        self.law_case()

    @property
    def duration_s(self) -> float:
        return self.lead_in_s + self.window_s

    @property
    def n_steps(self) -> int:
        return int(round(self.duration_s / self.dt_s))

    def law_case(self) -> Case:
        """The `Case` the law is built from: the free-flight (physical) dynamics at the trim."""
        law = self.control if self.control != "none" else "paper"
        return Case(
            target_deg=self.target_deg or 10.0,
            dt_s=self.dt_s,
            law=law,
            dynamics="physical",
            airspeed_m_s=self.airspeed_m_s,
            # the lag 2 c / U is the vehicle's own chord (plasma_uav's is the rig's 0.3 m)
            aircraft=self.aircraft,
        )

    def targets_rad(self, time_s: np.ndarray) -> np.ndarray:
        if self.series is None:
            return np.full(time_s.shape, self.target_deg * RAD_PER_DEG)
        inside = np.maximum(time_s - self.lead_in_s, 0.0)
        before = time_s < self.lead_in_s
        targets = self.series.targets_rad_at(inside)
        targets[before] = self.target_deg * RAD_PER_DEG
        return targets


def flies_inner_loops(aircraft: Vehicle) -> bool:
    """Whether the UAV's inner loops (``Systems/uav_autopilot.xml``: pitch by the elevator,
    airspeed by the throttle, the rudder coordinator) fly ``aircraft`` in a gust run.

    Their gains were designed for the plasma UAV (the file's comment), which the project's own
    UAVs share, built in or described by a TOML file; a JSBSim aircraft with plasma retrofitted
    (a `~plasma_fcs.vehicles.jsbsim_vehicle.JSBSimVehicle`) carries the same file but is not that
    airframe (the c172x's elevator and engine are not the UAV's): it flies with elevator,
    throttle and rudder held at its trim's (`Vehicle.flies_uav_inner_loops`).

    >>> from plasma_fcs.vehicles.builtin import plasma_uav
    >>> flies_inner_loops(plasma_uav)
    True
    """
    return aircraft.flies_uav_inner_loops


def check_gust_vehicle(aircraft) -> None:
    """Refuse, in one line, anything but a free-flight `Vehicle` with plasma banks (a gust run
    holds the bank with the plasma alone, in free flight)."""
    if not isinstance(aircraft, Vehicle):
        raise InputError(f"aircraft must be a Vehicle (plasma_fcs.vehicles), got {aircraft!r}")
    aircraft.check_kind("free_flight", "aircraft")
    aircraft.check_supports("plasma", "aircraft")


@dataclass(frozen=True)
class GustMetrics:
    """Bank-holding figures of one gust run over its window.

    Attributes
    ----------
    rms_error_deg, peak_error_deg : float
        RMS and largest |φ - φ_T| over the window, deg.
    duty : float
        Fraction of the window with a plasma bank on.
    plasma_energy_J : float
        Electrical energy over the window, J: the vehicle's plasma power (the paper's 180 W for
        the built-ins, a retrofit's banks' own) times the time a side is on.
    switches_per_s : float
        Changes of the plasma command per second over the window.
    holds : bool
        peak <= 5 deg and RMS <= 2 deg (False for a diverged run).
    rms_beta_deg, airspeed_error_m_s : float
        RMS sideslip, deg, and largest |V - V_trim|, m/s, over the window (the inner loops'
        quality, or, with none, the drift).
    pitch_error_deg : float
        Largest |theta - theta_trim| over the window, deg (NaN when no pitch was given).
    diverged_s : float
        Time of the run's first row with a non-finite bank, rate, sideslip, airspeed or pitch, s
        (JSBSim's integration blew up: every figure above but the plasma's is then NaN); NaN
        when it did not diverge.
    """

    rms_error_deg: float
    peak_error_deg: float
    duty: float
    plasma_energy_J: float
    switches_per_s: float
    holds: bool
    rms_beta_deg: float
    airspeed_error_m_s: float
    pitch_error_deg: float = np.nan
    diverged_s: float = np.nan


def first_non_finite_s(time_s: np.ndarray, *columns: np.ndarray) -> float:
    """The time of the first row where any of ``columns`` is not finite, s; NaN if none is.

    >>> first_non_finite_s(np.arange(3.0), np.array([0.0, np.nan, 1.0]))
    1.0
    """
    bad = np.zeros(time_s.shape, dtype=bool)
    for column in columns:
        bad |= ~np.isfinite(column)
    rows = np.flatnonzero(bad)
    return float(time_s[rows[0]]) if rows.size else np.nan


def gust_metrics(
    time_s: np.ndarray,
    phi_deg: np.ndarray,
    target_deg: np.ndarray,
    u: np.ndarray,
    beta_deg: np.ndarray,
    airspeed_m_s: np.ndarray,
    window_start_s: float,
    trim_airspeed_m_s: float,
    plasma_power_W: float = PLASMA_POWER_W,
    plasma_power_right_W: float | None = None,
    theta_deg: np.ndarray | None = None,
    trim_theta_deg: float = 0.0,
) -> GustMetrics:
    """`GustMetrics` of the rows at and after ``window_start_s`` (pure: arrays in, numbers out).

    ``plasma_power_W`` is the vehicle's electrical power while one side's banks are on, W
    (`~plasma_fcs.vehicles.vehicle.Vehicle.plasma_power_W`: the paper's 180 W for the built-ins),
    the left's (a positive command) when ``plasma_power_right_W`` (a negative command's) differs.
    ``theta_deg`` (deg, one per row) and ``trim_theta_deg`` give the pitch drift; a non-finite
    row of the run (from its start, lead-in included) makes it diverged (`GustMetrics`).

    >>> t = np.arange(0.0, 2.0, 0.5)
    >>> m = gust_metrics(t, np.array([9., 1., -1., 3.]), np.zeros(4), np.array([0, 1, 1, -1]),
    ...                  np.zeros(4), np.full(4, 15.0), 0.5, 15.0)
    >>> m.peak_error_deg, round(m.rms_error_deg, 3), m.holds
    (3.0, 1.915, True)
    """
    inside = time_s >= window_start_s - 1e-9
    if inside.sum() < 2:
        raise ValueError("the window holds fewer than two rows")
    t, error = time_s[inside], phi_deg[inside] - target_deg[inside]
    command = u[inside]
    dt = float(np.median(np.diff(t)))
    span_s = t[-1] - t[0] + dt
    on_s = float(np.count_nonzero(command[:-1]) * dt)
    if plasma_power_right_W is None:
        energy_J = plasma_power_W * on_s
    else:  # each side's power times its own time on, as `step_metrics_arrays`
        left_s = float(np.count_nonzero(command[:-1] > 0.0) * dt)
        energy_J = plasma_power_W * left_s + plasma_power_right_W * (on_s - left_s)
    pitch = [] if theta_deg is None else [theta_deg]
    diverged_s = first_non_finite_s(time_s, phi_deg, beta_deg, airspeed_m_s, *pitch)
    if not np.isnan(diverged_s):
        # numbers of the rows before the blow-up would flatter it: none, and it does not hold
        rms = peak = rms_beta = airspeed_error = pitch_error = np.nan
    else:
        rms = float(np.sqrt(np.mean(error**2)))
        peak = float(np.max(np.abs(error)))
        rms_beta = float(np.sqrt(np.mean(beta_deg[inside] ** 2)))
        airspeed_error = float(np.max(np.abs(airspeed_m_s[inside] - trim_airspeed_m_s)))
        pitch_error = (
            np.nan
            if theta_deg is None
            else float(np.max(np.abs(theta_deg[inside] - trim_theta_deg)))
        )
    return GustMetrics(
        rms_error_deg=rms,
        peak_error_deg=peak,
        duty=on_s / (span_s - dt),
        plasma_energy_J=energy_J,
        switches_per_s=float(np.count_nonzero(np.diff(command))) / span_s,
        holds=bool(peak <= HOLD_PEAK_DEG and rms <= HOLD_RMS_DEG),
        rms_beta_deg=rms_beta,
        airspeed_error_m_s=airspeed_error,
        pitch_error_deg=pitch_error,
        diverged_s=diverged_s,
    )


def vehicle_for(case: GustCase):
    """`trimmed_vehicle` (37 ms: cheap beside a run) with the roll model of its configuration,
    measured once per thread. Fresh, not reused: JSBSim's initial condition object rebuilds its
    orientation from the Euler angles of the last one at every ic/phi or ic/theta write, so a
    reused FDM starts each run a few ulps away from the last (psi 0 becomes 2 pi), and a
    bang-bang loop in turbulence amplifies that: a run must not depend on its worker's last."""
    vehicle = trimmed_vehicle(case)
    vehicle._gust_roll_model = _thread_model(
        threading.get_ident(), case.aircraft, case.airspeed_m_s, case.dt_s, case.law_case().lag_s
    )
    return vehicle


def trimmed_vehicle(case: GustCase):
    """``case.aircraft`` trimmed at the case's airspeed, step and plasma lag, as its run starts
    (a `JSBSimError`, FGTrim's reason, if it does not trim)."""
    from plasma_fcs.fdm.free_flight import FreeFlight

    speed, lag_s = case.airspeed_m_s, case.law_case().lag_s
    return FreeFlight(
        aircraft=case.aircraft, airspeed_m_s=speed, dt_s=case.dt_s, plasma_lag_s=lag_s
    )


@lru_cache(maxsize=8)
def _thread_model(thread: int, aircraft: Vehicle, airspeed_m_s: float, dt_s: float, lag_s: float):
    from plasma_fcs.fdm.free_flight import FreeFlight

    return roll_model(
        FreeFlight(aircraft=aircraft, airspeed_m_s=airspeed_m_s, dt_s=dt_s, plasma_lag_s=lag_s)
    )


@dataclass(frozen=True)
class RollModel:
    """The laws' model of the free-flight roll mode, read once at the trim: the nominal authority
    M / I_x (the model's law/authority-rad_sec2 follows the angle of attack after a run, so it is
    read before any) and tau_R of JSBSim's linearisation."""

    nominal_authority_rad_s2: float
    tau_s: float

    def roll_time_constant_s(self) -> float:
        return self.tau_s


def roll_model(vehicle) -> RollModel:
    """``vehicle``'s `RollModel`, measured on first use and kept with it (the vehicles of
    `vehicle_for` are measured right after their trim)."""
    model = getattr(vehicle, "_gust_roll_model", None)
    if model is None:
        model = RollModel(vehicle.nominal_authority_rad_s2, vehicle.roll_time_constant_s())
        vehicle._gust_roll_model = model
    return model


def _off(phi_rad: float, p_rad_s: float, target_rad: float) -> float:
    return 0.0


def gust_law(case: GustCase, vehicle):
    """The case's law built on the free-flight roll mode of ``vehicle`` (or the plasma off)."""
    if case.control == "none":
        return _off
    from plasma_fcs.runs.simulate import law_for

    return law_for(case.law_case(), roll_model(vehicle))


@dataclass(frozen=True)
class GustRun:
    """One gust run: the case, its history columns (SI-named arrays) and metrics."""

    case: GustCase
    columns: dict
    metrics: GustMetrics
    trim_airspeed_m_s: float


def fly_gust(case: GustCase, vehicle=None) -> GustRun:
    """Fly one gust run on JSBSim and measure it.

    Parameters
    ----------
    case : GustCase
    vehicle : FreeFlight, optional
        A trimmed UAV at the case's airspeed and step (default: a fresh one, `vehicle_for`).

    Examples
    --------
    >>> from plasma_fcs.runs.turbulence import parse_turbulence
    >>> run = fly_gust(GustCase(parse_turbulence("light"), window_s=5.0))   # doctest: +SKIP
    >>> run.metrics.rms_error_deg > 0                                        # doctest: +SKIP
    True
    """
    vehicle = vehicle if vehicle is not None else vehicle_for(case)
    law = gust_law(case, vehicle)  # first: the model is read at the trim, before any run
    turbulence = case.turbulence
    vehicle.set_turbulence(turbulence.w20_fps, turbulence.severity, case.seed)
    # off (elevator, throttle and rudder at the trim's) where the UAV's gains are not the
    # aircraft's; the coordinator is a loop of the same channel: off with it
    vehicle.set_autopilot(flies_inner_loops(case.aircraft), case.coordination)
    vehicle.set_initial_bank(case.target_deg)
    time_s = np.arange(case.n_steps + 1) * case.dt_s
    try:
        trace = vehicle.fly(law, case.targets_rad(time_s))
    finally:
        vehicle.set_initial_bank(0.0)
    columns = history_columns(trace)
    columns.update(trace.extra)
    trim_v = vehicle.trim.airspeed_m_s
    metrics = gust_metrics(
        columns["time_s"],
        columns["phi_deg"],
        columns["target_deg"],
        columns["u"],
        columns["beta_deg"],
        columns["airspeed_m_s"],
        case.lead_in_s,
        trim_v,
        case.aircraft.plasma_power_W,
        case.aircraft.plasma_power_right_W,
        columns["theta_deg"],
        vehicle.trim.theta_deg,
    )
    return GustRun(case=case, columns=columns, metrics=metrics, trim_airspeed_m_s=trim_v)


@dataclass(frozen=True)
class GustSpec:
    """One run of a gust campaign (`plasma_fcs.execution.campaign`): ``execute()`` is what a worker runs.

    Attributes
    ----------
    index : int
        Position in the study.
    case : GustCase
    label : str
        The study part ("hold 0", "hold 20", "series").
    history_stride : int
        Keep every n-th history row (0: none).
    row_index : int or None
        The run's ``index`` in the study's tables, when it is not its position in the campaign
        (`plasma_fcs.studies.gusts.GustStudy.specs`); None: ``index``.
    """

    index: int
    case: GustCase
    label: str = ""
    history_stride: int = 0
    row_index: int | None = None

    def execute(self) -> dict[str, dict[str, np.ndarray]]:
        row = self.index if self.row_index is None else self.row_index
        return run_tables(row, self.label, self.case, self.history_stride)


def run_tables(
    index: int, label: str, case: GustCase, history_stride: int
) -> dict[str, dict[str, np.ndarray]]:
    """One gust run flown: its metrics row and, with a stride, its kept history."""
    run = fly_gust(case)
    row = {
        "index": index,
        "label": label,
        "seed": case.seed,
        "turbulence": case.turbulence.name,
        "w20_kt": case.turbulence.w20_kt,
        "target_deg": case.target_deg,
        "control": case.control,
        "coordination": case.coordination,  # what flew (`GustCase`)
        "inner_loops": flies_inner_loops(case.aircraft),
        "window_s": case.window_s,
        "dt_s": case.dt_s,
        "airspeed_m_s": case.airspeed_m_s,
        **dataclasses.asdict(run.metrics),
    }
    tables = {"metrics": {k: np.array([v]) for k, v in row.items()}}
    if history_stride > 0:
        kept = {c: run.columns[c][::history_stride] for c in GUST_HISTORY_COLUMNS}
        tables["history"] = {"index": np.full(len(kept["time_s"]), index), **kept}
    return tables
