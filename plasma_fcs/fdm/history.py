"""Time histories: a run's trace as a DataFrame with the unit in every column name."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from plasma_fcs.units import DEG_PER_RAD

__all__ = ["COLUMNS", "ESTIMATE_COLUMN", "history_columns", "history_frame", "Trace"]

#: Columns of a history, in order.
COLUMNS = ("time_s", "phi_deg", "p_deg_s", "alpha_deg", "target_deg", "u", "roll_moment_Nm")
#: The adaptive law's extra column: the authority estimate it used at each step, rad/s^2.
ESTIMATE_COLUMN = "authority_estimate_rad_s2"


@dataclass(frozen=True)
class Trace:
    """Raw arrays of one closed-loop run, SI units, one row per JSBSim step (n_steps + 1 rows).

    Row k holds the state at t_k, the law's command issued at t_k, and the roll moment that acts
    on the wing over [t_k, t_k+1] (in the Python loop that is the previous step's command: see
    the note on frame ordering in `plasma_fcs.fdm.door`).
    """

    time_s: np.ndarray
    phi_rad: np.ndarray
    p_rad_s: np.ndarray
    target_rad: np.ndarray
    u: np.ndarray
    roll_moment_Nm: np.ndarray
    #: Further recorded columns, already unit-named (free flight: theta_deg, psi_deg, beta_deg,
    #: alpha_deg, altitude_m, airspeed_m_s); empty on the rig.
    extra: dict = field(default_factory=dict)
    #: The adaptive law's authority estimate used at each step, rad/s^2 (None for other laws).
    authority_estimate_rad_s2: np.ndarray | None = None
    #: What the law read, when the run has sensors (None: the true state).
    phi_sensed_rad: np.ndarray | None = None
    p_sensed_rad_s: np.ndarray | None = None


def history_columns(trace: Trace) -> dict[str, np.ndarray]:
    """The trace as unit-named arrays (deg, deg/s, N m): every history column but alpha_deg
    (then phi_sensed_deg, p_sensed_deg_s when the run has sensors, and `ESTIMATE_COLUMN` when
    the law estimates the authority)."""
    columns = {
        "time_s": trace.time_s,
        "phi_deg": trace.phi_rad * DEG_PER_RAD,
        "p_deg_s": trace.p_rad_s * DEG_PER_RAD,
        "target_deg": trace.target_rad * DEG_PER_RAD,
        "u": trace.u,
        "roll_moment_Nm": trace.roll_moment_Nm,
    }
    if trace.phi_sensed_rad is not None:
        columns["phi_sensed_deg"] = trace.phi_sensed_rad * DEG_PER_RAD
        columns["p_sensed_deg_s"] = trace.p_sensed_rad_s * DEG_PER_RAD
    if trace.authority_estimate_rad_s2 is not None:
        columns[ESTIMATE_COLUMN] = trace.authority_estimate_rad_s2
    return columns


def history_frame(trace: Trace, alpha_deg: float) -> pd.DataFrame:
    """Build the history DataFrame of a run.

    Parameters
    ----------
    trace : Trace
        The rig's raw arrays (SI).
    alpha_deg : float
        The run's angle of attack, deg.

    Returns
    -------
    pandas.DataFrame
        Columns `COLUMNS` (then `ESTIMATE_COLUMN` for the adaptive law); row k is the state at time_s[k], the law's command u issued then, and
        the roll moment acting over the following step. alpha_deg is the case's angle of attack;
        in body-axis roll the wing's own angle of attack changes as it rolls (it is not recorded).
    """
    columns = history_columns(trace)
    columns["alpha_deg"] = np.full(trace.time_s.shape, float(alpha_deg))
    columns.update(trace.extra)  # free flight records its own alpha_deg
    order = list(COLUMNS) + [name for name in columns if name not in COLUMNS]
    return pd.DataFrame(columns, columns=order)
