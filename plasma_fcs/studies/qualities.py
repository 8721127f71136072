"""A JSBSim aircraft's flying qualities across airspeeds: trim, modes and MIL-F-8785C Levels at
each speed of a range, as one result object (`QualitiesResult`) with its tables.

Each airspeed is trimmed (`plasma_fcs.runs.aircraft.trim_aircraft`), linearised and graded per
Category; a speed that does not trim is kept as a row with FGTrim's reason. With ``cross_check``
every mode is also fitted from the nonlinear response (minutes of flight per speed instead of a
fraction of a second: off by default).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pandas as pd

from plasma_fcs.budget import check_study, run_steps
from plasma_fcs.errors import InputError, JSBSimError
from plasma_fcs.grading.milspec import CATEGORIES, check_class
from plasma_fcs.grading.milspec_class import RULE_TEXT
from plasma_fcs.runs.aircraft import (
    MAX_FIT_S,
    AircraftModes,
    aircraft_modes,
    grade_aircraft,
    trim_aircraft,
)
from plasma_fcs.runs.flight_class import vehicle_class
from plasma_fcs.studies.definitions import parse_range
from plasma_fcs.vehicles.jsbsim_vehicle import JSBSimVehicle

__all__ = ["MAX_AIRSPEEDS", "parse_airspeeds", "qualities", "QualitiesResult"]

#: Airspeeds one page grades: each is a trim and a linearisation (and with the cross-check about
#: a minute of flight); more than this is a typo in the range, not a page.
MAX_AIRSPEEDS = 60
_G = 9.80665
#: The free responses' step, s (`plasma_fcs.fdm.aircraft.Aircraft`'s default).
FREE_RESPONSE_DT_S = 0.005


def parse_airspeeds(text: str, name: str = "airspeeds_m_s") -> tuple[float, ...]:
    """``A:B:S`` (m/s, inclusive) or one speed, through the package's one range parser.

    Examples
    --------
    >>> parse_airspeeds("40:60:10")
    (40.0, 50.0, 60.0)
    """
    return parse_range(text, name, max_points=MAX_AIRSPEEDS)


@dataclass(frozen=True)
class QualitiesResult:
    """The graded speeds of one aircraft.

    Attributes
    ----------
    vehicle : JSBSimVehicle
    altitude_m : float
    flight_class : str
        The Class graded, and ``class_rule`` how it was chosen.
    points : tuple of (float, AircraftModes or None, str)
        Per airspeed (m/s): the trim and modes, or None and the reason it did not trim.
    """

    vehicle: JSBSimVehicle
    altitude_m: float
    flight_class: str
    class_rule: str
    points: tuple
    cross_checked: bool

    @property
    def trimmed(self) -> list[tuple[float, AircraftModes]]:
        return [(v, r) for v, r, _ in self.points if r is not None]

    def levels(self) -> pd.DataFrame:
        """One row per airspeed, Category and criterion: value, unit, Level, reference."""
        rows = []
        for speed, result in self.trimmed:
            for category in CATEGORIES:
                for c in grade_aircraft(result, self.flight_class, category):
                    rows.append(
                        {
                            "airspeed_m_s": speed,
                            "category": category,
                            "criterion": c.criterion,
                            "value": c.value,
                            "unit": c.unit,
                            "level": c.level,
                            "reference": c.reference,
                            "reason": c.reason,
                        }
                    )
        return pd.DataFrame(rows)

    def table(self) -> pd.DataFrame:
        """One row per airspeed: the trim, the modes, n/alpha and the Levels
        (``level_<Category>_<criterion>``; 4 stands for beyond Level 3), or the reason."""
        levels = self.levels()
        rows = []
        for speed, result, reason in self.points:
            row = {"airspeed_m_s": speed, "trimmed": result is not None, "reason": reason}
            if result is not None:
                t, m = result.trim, result.modes
                row.update(
                    alpha_deg=t.alpha_deg,
                    theta_deg=t.theta_deg,
                    flight_path_deg=t.flight_path_deg,
                    elevator_deg=t.elevator_deg,
                    pitch_trim=t.pitch_trim,
                    throttle=t.throttle,
                    aileron=t.aileron,
                    rudder=t.rudder,
                    trim_mode=t.mode,
                    roll_tau_s=m.roll_tau_s,
                    spiral_root_1_s=m.spiral_root_1_s,
                    dutch_roll_zeta=_get(m.dutch_roll, "zeta"),
                    dutch_roll_omega_rad_s=_get(m.dutch_roll, "omega_rad_s"),
                    roll_spiral_zeta_omega_rad_s=_get(m.roll_spiral, "zeta_omega_rad_s"),
                    short_period_zeta=_get(m.short_period, "zeta"),
                    short_period_omega_rad_s=_get(m.short_period, "omega_rad_s"),
                    short_period_roots_1_s=" ".join(f"{r:.4g}" for r in m.short_period_roots),
                    phugoid_zeta=_get(m.phugoid, "zeta"),
                    phugoid_omega_rad_s=_get(m.phugoid, "omega_rad_s"),
                    n_alpha_g_per_rad=result.n_alpha_g_per_rad,
                    dutch_roll_phi_beta=m.dutch_roll_phi_beta,
                )
                if self.cross_checked and result.checks:
                    row["worst_fit_error"] = max(c.relative_error for c in result.checks)
                here = levels[levels["airspeed_m_s"] == speed]
                for rec in here.to_dict("records"):
                    level = rec["level"]  # None (beyond Level 3) reads back as NaN
                    beyond = level is None or (isinstance(level, float) and math.isnan(level))
                    row[f"level_{rec['category']}_{rec['criterion']}"] = 4 if beyond else int(level)
            rows.append(row)
        return pd.DataFrame(rows)


def _get(osc, name):
    return math.nan if osc is None else getattr(osc, name)


def qualities(
    vehicle: JSBSimVehicle,
    airspeeds_m_s,
    altitude_m: float,
    *,
    flight_class: str | None = None,
    cross_check: bool = False,
    verbose: bool = False,
) -> QualitiesResult:
    """Trim, linearise and grade ``vehicle`` at each airspeed (m/s) at ``altitude_m`` (m).

    Parameters
    ----------
    flight_class : str, optional
        MIL-F-8785C Class; default from the weight at the first trimmed speed
        and kind (`plasma_fcs.grading.milspec_class.class_by_kind`).
    cross_check : bool
        Fit every mode from the nonlinear response too (`plasma_fcs.runs.aircraft`).

    Raises
    ------
    InputError
        For a bad Class, more than `MAX_AIRSPEEDS` speeds, or a vehicle that is not a JSBSim
        aircraft.
    JSBSimError
        If no airspeed trims (the message gives the first speed's reason).
    """
    if not isinstance(vehicle, JSBSimVehicle):
        raise InputError(f"aircraft must be a JSBSim aircraft, got {vehicle!r}")
    speeds = [float(v) for v in airspeeds_m_s]
    if not speeds or len(speeds) > MAX_AIRSPEEDS:
        raise InputError(f"airspeeds_m_s must hold 1 to {MAX_AIRSPEEDS} speeds, got {len(speeds)}")
    if flight_class is not None:
        check_class(flight_class, "A")
    if cross_check:  # the package's bounds, as every study: six flown responses per speed
        steps = run_steps(MAX_FIT_S, FREE_RESPONSE_DT_S)
        check_study(6 * steps * len(speeds), 6 * len(speeds), 0, advice="grade fewer airspeeds")
    points = []
    for speed in speeds:
        try:
            aircraft, _ = trim_aircraft(vehicle, speed, altitude_m, verbose=verbose)
        except JSBSimError as exc:
            points.append((speed, None, str(exc)))
            continue
        points.append((speed, aircraft_modes(aircraft, cross_check=cross_check), ""))
    trimmed = [r for _, r, _ in points if r is not None]
    if not trimmed:
        raise JSBSimError(f"no airspeed trims: {points[0][2]}")
    if flight_class is None:
        chosen = vehicle_class(vehicle, None, trimmed[0].trim.weight_N / _G)
        flight_class = chosen.flight_class
        rule = f"{chosen.reason}; the rule: {RULE_TEXT}"
    else:
        rule = "as given"
    return QualitiesResult(
        vehicle=vehicle,
        altitude_m=float(altitude_m),
        flight_class=flight_class,
        class_rule=rule,
        points=tuple(points),
        cross_checked=cross_check,
    )
