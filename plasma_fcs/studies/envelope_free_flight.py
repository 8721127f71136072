"""The envelope and the sizing of a free-flight vehicle with plasma banks, in 6-DOF free flight.

A free-flight vehicle (the plasma UAV, a UAV description, a JSBSim aircraft with plasma
retrofitted) has no angle-of-attack axis to sweep: at each airspeed it is trimmed level by FGTrim
(`plasma_fcs.fdm.free_flight.FreeFlight`), and the trim sets its angle of attack. So:

* **envelope** (`FreeFlightEnvelopeStudy`): at each airspeed, the trim, then MIL-F-8785C for the
  vehicle's Class and one Category (`plasma_fcs.runs.free_flight.grade_free_flight`): the
  linearised lateral-directional modes (tau_R Table VII, the spiral Table VIII, the Dutch roll
  Table VI) and the roll performance of the held full plasma command flown from trim (Table IX).
  One run per airspeed, through the campaign (parallel, resumable; each run trims its own
  vehicle afresh, so that serial and parallel give the same numbers).
* **size** (`size_free_flight`): the smallest multiplier k on today's plasma authority (k times
  today's body force per metre, as long as the model's C_mu law stays linear) at which the held
  full command reaches the Level's bank change within the Level's time (Table IX), by
  bisection on flown free-flight runs (each trial a held roll from the trim, of the Level's time;
  the search `plasma_fcs.studies.flown_multiplier`, shared with `retrofit_roll`), up to the
  vehicle's physical bound (`plasma_fcs.studies.flown_multiplier.physical_bound`: the wing's whole
  section lift range, C_l 2, over a half span at the trim);
  beside it the first-order closed form of a rigid roll, I p' = k M - D p, with M the trim's
  plasma moment, I = M / a from the model's nominal authority a, and D = I / tau_R from the
  linearisation (`plasma_fcs.studies.sizing_physics.closed_form_multiplier`). Free flight adds
  to that what the closed form leaves out: the Dutch roll, the sideslip and the turn.

The Class defaults to the vehicle's by weight and kind (`plasma_fcs.runs.flight_class`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.budget import check_study
from plasma_fcs.errors import InputError, JSBSimError, check_range
from plasma_fcs.execution.campaign import Execution, run_campaign
from plasma_fcs.grading import milspec
from plasma_fcs.grading.scaling import REFERENCE_SPAN_M, CriteriaScaling
from plasma_fcs.runs.case import DT_RANGE_S, PLASMA_SCALINGS, airspeed_range_m_s
from plasma_fcs.runs.flight_class import vehicle_class
from plasma_fcs.runs.free_flight import ROLL_HOLD_S, grade_free_flight
from plasma_fcs.runs.simulate_free_flight import ALTITUDE_RANGE_M
from plasma_fcs.studies.flown_multiplier import (
    SECTION_LIFT_RANGE,
    flown_multiplier,
    physical_bound,
    time_to_bank_s,
)
from plasma_fcs.studies.sizing_physics import closed_form_multiplier
from plasma_fcs.vehicles.paper_tunnel import CMU_SATURATION_RATIO
from plasma_fcs.vehicles.resources import vehicle_of
from plasma_fcs.vehicles.vehicle import Vehicle

__all__ = [
    "FreeFlightEnvelopeStudy",
    "FreeFlightSizing",
    "free_flight_envelope",
    "size_free_flight",
    "write_free_flight_envelope",
]

#: The envelope's table: one row per (airspeed, criterion).
COLUMNS = (
    "airspeed_m_s",
    "trim_alpha_deg",
    "trim_throttle",
    "criterion",
    "value",
    "unit",
    "level",
    "level_label",
    "reason",
)


def _free_vehicle(aircraft) -> Vehicle:
    vehicle = vehicle_of(aircraft) if not isinstance(aircraft, Vehicle) else aircraft
    vehicle.check_supports("plasma", "aircraft")
    vehicle.check_kind("free_flight", "aircraft")
    return vehicle


def _flight(
    vehicle: Vehicle,
    airspeed_m_s: float,
    dt_s: float,
    plasma_scaling: str,
    altitude_m: float = 100.0,
):
    from plasma_fcs.fdm.free_flight import FreeFlight

    return FreeFlight(
        aircraft=vehicle,
        airspeed_m_s=airspeed_m_s,
        altitude_m=altitude_m,
        dt_s=dt_s,
        plasma_lag_s=vehicle.default_plasma_lag_s(airspeed_m_s),  # the physical default, 2 c / U
        plasma_scaling=plasma_scaling,
    )


@dataclass(frozen=True)
class FreeFlightEnvelopeStudy:
    """The free-flight envelope: one trim and its grading per airspeed (module docstring).

    Parameters
    ----------
    aircraft : str or Vehicle
        A free-flight vehicle with plasma banks.
    airspeeds_m_s : tuple of float
        Airspeeds, m/s, each in [5, 40].
    flight_class : str or None
        MIL-F-8785C Class; None: by the vehicle's weight and kind (the result says which rule).
    category, speed_range : str
        The Category graded and, for Classes III and IV, the speed range.
    dt_s : float
        JSBSim step, s, in (0, 0.05].
    plasma_scaling : {"cmu", "constant"}
        As in `plasma_fcs.runs.case.Case`.
    criteria, reference_span_m :
        The limits as written or Froude-scaled to the vehicle's span (`CriteriaScaling`).

    Examples
    --------
    >>> study = FreeFlightEnvelopeStudy("plasma_uav", (12.0, 15.0))
    >>> study.flight_class, [spec.airspeed_m_s for spec in study.specs()]
    ('I', [12.0, 15.0])
    """

    aircraft: str | Vehicle
    airspeeds_m_s: tuple[float, ...]
    flight_class: str | None = None
    category: str = "A"
    speed_range: str | None = None
    dt_s: float = 0.001
    plasma_scaling: str = "cmu"
    criteria: str = "unscaled"
    reference_span_m: float = REFERENCE_SPAN_M
    class_rule: str = field(default="", init=False)
    kind: str = field(default="envelope_free_flight", init=False)

    def __post_init__(self) -> None:
        vehicle = _free_vehicle(self.aircraft)
        object.__setattr__(self, "aircraft", vehicle)
        speeds = tuple(float(x) for x in self.airspeeds_m_s)
        if not speeds:
            raise InputError("airspeeds_m_s needs at least one value")
        for speed in speeds:
            check_range("airspeeds_m_s", speed, *airspeed_range_m_s(vehicle))
        object.__setattr__(self, "airspeeds_m_s", speeds)
        rule = vehicle_class(vehicle, self.flight_class)
        object.__setattr__(self, "flight_class", rule.flight_class)
        object.__setattr__(self, "class_rule", str(rule))
        milspec.check_class(self.flight_class, self.category)
        milspec.roll_performance(self.flight_class, self.category, self.speed_range)
        check_range("dt_s", self.dt_s, *DT_RANGE_S, low_open=True)
        if self.plasma_scaling not in PLASMA_SCALINGS:
            raise InputError(
                f"plasma_scaling must be one of {', '.join(PLASMA_SCALINGS)}, "
                f"got {self.plasma_scaling!r}"
            )
        self.scaling()
        check_study(
            len(speeds) * ROLL_HOLD_S / self.dt_s,
            len(speeds),
            0,
            advice="fewer airspeeds_m_s or raise dt_s",
            at_least=True,
        )

    def scaling(self) -> CriteriaScaling:
        return CriteriaScaling(self.criteria, self.aircraft.span_m, self.reference_span_m)

    def specs(self) -> list[_PointSpec]:
        return [_PointSpec(i, self, speed) for i, speed in enumerate(self.airspeeds_m_s)]

    def parameters(self) -> dict:
        return {
            "aircraft": self.aircraft.to_dict(),
            "airspeeds_m_s": list(self.airspeeds_m_s),
            "flight_class": self.flight_class,
            "category": self.category,
            "speed_range": self.speed_range,
            "dt_s": self.dt_s,
            "plasma_scaling": self.plasma_scaling,
            "criteria": self.criteria,
            "reference_span_m": self.reference_span_m,
        }


@dataclass(frozen=True)
class _PointSpec:
    """One airspeed of the envelope, as the campaign's workers fly it (`execute`)."""

    index: int
    study: FreeFlightEnvelopeStudy
    airspeed_m_s: float
    label: str = "trim"
    history_stride: int = 0

    def execute(self) -> dict[str, dict[str, np.ndarray]]:
        s = self.study
        try:
            flight = _flight(s.aircraft, self.airspeed_m_s, s.dt_s, s.plasma_scaling)
        except JSBSimError as exc:  # no trim at this airspeed: one row that says why
            return {"metrics": {k: np.array([v]) for k, v in self._untrimmed(str(exc)).items()}}
        table = grade_free_flight(
            flight, s.flight_class, (s.category,), s.scaling(), speed_range=s.speed_range
        )
        rows = len(table)
        labels = table["level"].astype(str)  # grade_free_flight's: "1".."3", "beyond 3", "-"
        level = labels.map(lambda v: float(v) if v in ("1", "2", "3") else math.nan)
        value = table["value"].map(lambda v: math.nan if v is None else float(v))
        return {
            "metrics": {
                "index": np.full(rows, self.index),
                "airspeed_m_s": np.full(rows, self.airspeed_m_s),
                "trim_alpha_deg": np.full(rows, flight.trim.alpha_deg),
                "trim_throttle": np.full(rows, flight.trim.throttle),
                "criterion": table["criterion"].to_numpy(dtype=str),
                "value": value.to_numpy(dtype=float),
                "unit": table["unit"].to_numpy(dtype=str),
                "level": level.to_numpy(dtype=float),
                "level_label": labels.to_numpy(dtype=str),
                "reason": table["reason"].to_numpy(dtype=str),
            }
        }

    def _untrimmed(self, reason: str) -> dict:
        return {
            "index": self.index,
            "airspeed_m_s": self.airspeed_m_s,
            "trim_alpha_deg": math.nan,
            "trim_throttle": math.nan,
            "criterion": "trim",
            "value": math.nan,
            "unit": "-",
            "level": math.nan,
            "level_label": "no trim",
            "reason": reason,
        }


def free_flight_envelope(
    study: FreeFlightEnvelopeStudy, out_dir: Path, execution: Execution = Execution()
) -> pd.DataFrame:
    """Fly the envelope (the missing airspeeds, on resume); one row per airspeed and criterion
    (`COLUMNS`)."""
    tables = run_campaign(out_dir, study.kind, study.parameters(), study.specs(), execution)
    metrics = tables["metrics"].sort_values(["index"], kind="stable").reset_index(drop=True)
    return metrics[list(COLUMNS)]


def write_free_flight_envelope(
    study: FreeFlightEnvelopeStudy, table: pd.DataFrame, out_dir: Path
) -> dict:
    """Write ``envelope.csv``, ``envelope.png`` (the Levels against airspeed) and
    ``summary.json``, whole or not at all; return the summary."""
    import json

    from plasma_fcs.outputs import OutputFiles
    from plasma_fcs.plot.free_flight import plot_levels_against_airspeed
    from plasma_fcs.studies.results import json_records

    out = Path(out_dir)
    summary = {
        "kind": study.kind,
        "aircraft": study.aircraft.name,
        "flight_class": study.flight_class,
        "class_rule": study.class_rule,
        "category": study.category,
        "criteria": study.criteria,
        "airspeeds_m_s": list(study.airspeeds_m_s),
        "rows": json_records(table),
    }
    targets = {n: out / n for n in ("envelope.csv", "envelope.png", "summary.json")}
    with OutputFiles(targets) as files:
        table.to_csv(files.temporary("envelope.csv"), index=False)
        figure = plot_levels_against_airspeed(table, study.aircraft.name, study.flight_class)
        figure.savefig(files.temporary("envelope.png"), format="png", dpi=110)
        files.temporary("summary.json").write_text(
            json.dumps(summary, indent=2, allow_nan=False) + "\n"
        )
        files.commit()
    return summary


@dataclass(frozen=True)
class FreeFlightSizing:
    """The answer of `size_free_flight`.

    Attributes
    ----------
    status : {"already met", "sized", "unreachable"}
    multiplier : float
        The smallest multiplier on today's plasma authority that meets the Level (NaN when
        unreachable up to ``multiplier_bound``); 1 or less when already met (then the smallest
        that still meets it).
    multiplier_closed_form : float
        The first-order rigid roll's (module docstring).
    limit_s, bank_change_deg : float
        The Level's time and bank change (Table IX; scaled as the criteria say).
    bank_today_deg : float
        The bank reached at the Level's time at today's authority.
    authority_rad_s2, roll_tau_s, moment_Nm : float
        The trim's nominal plasma authority M / I_x, the linearisation's tau_R, and M.
    flights : int
        Flown free-flight runs.
    multiplier_bound : float
        The physical bound searched up to (`plasma_fcs.studies.flown_multiplier
        .physical_bound`).
    cmu_ratio : float
        C_mu / C_mu,ref of today's banks at the trim (the C_mu model's linear range ends at
        `CMU_SATURATION_RATIO`).
    body_force_N_per_m, power_W_per_m : float
        What the multiplier means for the vehicle's actuator (`Vehicle.plasma_body_force_N_per_m`
        and `Vehicle.plasma_power_W_per_m` times it; the power at today's N per W, an
        ASSUMPTION as in `plasma_fcs.studies.sizing_physics`); NaN when unreachable.
    body_force_reachable : bool
        Whether a body force gives the multiplier within the C_mu model's linear range
        (multiplier x cmu_ratio <= `CMU_SATURATION_RATIO`); beyond it no body force does.
    """

    aircraft: str
    airspeed_m_s: float
    flight_class: str
    class_rule: str
    category: str
    level: int
    status: str
    multiplier: float
    multiplier_closed_form: float
    limit_s: float
    bank_change_deg: float
    bank_today_deg: float
    authority_rad_s2: float
    roll_tau_s: float
    moment_Nm: float
    trim_alpha_deg: float
    flights: int
    reason: str
    multiplier_bound: float
    cmu_ratio: float
    body_force_N_per_m: float
    power_W_per_m: float
    body_force_reachable: bool

    def to_dict(self) -> dict:
        out = dict(self.__dict__)
        return {
            k: (None if isinstance(v, float) and not math.isfinite(v) else v)
            for k, v in out.items()
        }


def size_free_flight(
    aircraft: str | Vehicle,
    *,
    level: int = 1,
    airspeed_m_s: float | None = None,
    altitude_m: float = 100.0,
    flight_class: str | None = None,
    category: str = "A",
    speed_range: str | None = None,
    dt_s: float = 0.001,
    plasma_scaling: str = "cmu",
    scaling: CriteriaScaling | None = None,
) -> FreeFlightSizing:
    """The smallest multiplier on a free-flight vehicle's plasma authority at which its held
    full command meets MIL-F-8785C's roll performance (Table IX) at ``level`` (module
    docstring); flown in this process, trimmed at ``airspeed_m_s`` (m/s; default the
    vehicle's reference) and ``altitude_m`` (m, in [0, 30000]).

    Examples
    --------
    >>> result = size_free_flight("plasma_uav", level=3)                 # doctest: +SKIP
    >>> result.status, round(result.multiplier, 1)                      # doctest: +SKIP
    ('sized', 8.4)
    """
    vehicle = _free_vehicle(aircraft)
    if isinstance(level, bool) or level not in (1, 2, 3):
        raise InputError(f"level must be 1, 2 or 3, got {level!r}")
    speed = vehicle.reference_airspeed_m_s if airspeed_m_s is None else float(airspeed_m_s)
    check_range("airspeed_m_s", speed, *airspeed_range_m_s(vehicle))
    check_range("altitude_m", altitude_m, *ALTITUDE_RANGE_M)
    rule = vehicle_class(vehicle, flight_class)
    scaling = scaling or CriteriaScaling("unscaled", vehicle.span_m, REFERENCE_SPAN_M)
    requirement = scaling.apply(milspec.roll_performance(rule.flight_class, category, speed_range))
    limit_s, bank_deg = requirement.limits[level - 1], requirement.bank_change_deg
    flight = _flight(vehicle, speed, dt_s, plasma_scaling, altitude_m)
    authority = flight.nominal_authority_rad_s2  # the trim's, read before any flight
    moment, tau = float(flight.nominal_moment_Nm), float(flight.roll_time_constant_s())
    bound = physical_bound(flight, vehicle.span_m, vehicle.chord_m)  # at the trim, unflown
    cmu_ratio = float(flight.cmu_ratio) if plasma_scaling == "cmu" else 1.0
    start_rad = float(flight.fly(lambda phi, p, target: 0.0, np.zeros(2)).phi_rad[0])
    reached: list[float] = []
    time_to_bank_s(flight, 1.0, 180.0, limit_s, start_rad, reached)
    today = abs(reached[0])
    ixx = moment / authority
    closed = float(
        closed_form_multiplier(moment, ixx, ixx / tau if tau > 0 else 0.0, limit_s, bank_deg)
    )
    found = flown_multiplier(
        flight, bank_deg, limit_s, bound=bound, guess=min(closed, bound), start_rad=start_rad
    )
    rule_text = f"Level {level}, Class {rule.flight_class} Category {category}"
    if not found.reachable:
        status = "unreachable"
        reason = (
            f"no multiplier up to the physical bound x{bound:.4g} reaches {bank_deg:g} deg in "
            f"{limit_s:g} s ({rule_text}, {requirement.reference}): beyond it a section lift "
            f"change of C_l {SECTION_LIFT_RANGE:g} over a whole half wing at {speed:g} m/s "
            f"would not give the moment; today {today:.3g} deg at {limit_s:g} s"
        )
    else:
        status = "already met" if found.multiplier <= 1.0 else "sized"
        reason = (
            f"{rule_text} roll performance: {bank_deg:g} deg in {limit_s:g} s "
            f"({requirement.reference}); today {today:.3g} deg at {limit_s:g} s, in free flight "
            f"from the trim at {speed:g} m/s"
        )
    return FreeFlightSizing(
        vehicle.name, speed, rule.flight_class, str(rule), category, level, status,
        found.multiplier, closed, limit_s, bank_deg, today, authority, tau, moment,
        flight.trim.alpha_deg, found.flights + 1, reason, bound, cmu_ratio,
        found.multiplier * vehicle.plasma_body_force_N_per_m,
        found.multiplier * vehicle.plasma_power_W_per_m,
        found.reachable and found.multiplier * cmu_ratio <= CMU_SATURATION_RATIO,
    )  # fmt: skip
