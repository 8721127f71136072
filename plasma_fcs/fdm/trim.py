"""A trimmed level-flight state of the free-flight UAV, as a result object (SI and degrees)."""

from __future__ import annotations

from dataclasses import asdict, dataclass

__all__ = ["TrimPoint"]


@dataclass(frozen=True)
class TrimPoint:
    """Level flight found by JSBSim's FGTrim (longitudinal).

    Attributes
    ----------
    airspeed_m_s : float
        True airspeed, m/s.
    alpha_deg, theta_deg : float
        Angle of attack and pitch angle, deg (equal in level flight).
    elevator_deg : float
        Elevator deflection, deg, positive trailing edge down.
    pitch_trim : float
        FGTrim's normalised pitch-trim command, in [-1, 1].
    throttle : float
        Throttle, in [0, 1].
    udot_m_s2, wdot_m_s2 : float
        Residual body-axis accelerations, m/s^2.
    qdot_rad_s2 : float
        Residual pitch acceleration, rad/s^2.
    """

    airspeed_m_s: float
    alpha_deg: float
    theta_deg: float
    elevator_deg: float
    pitch_trim: float
    throttle: float
    udot_m_s2: float
    wdot_m_s2: float
    qdot_rad_s2: float

    def to_dict(self) -> dict:
        return asdict(self)
