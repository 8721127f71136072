"""One run: a case flown on the rig by its law, returned as a result object."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd

from .case import Case
from .history import history_frame
from .law import paper_law
from .metrics import StepMetrics, minimum_time_s, step_metrics
from .rig import Rig, sim_time_grid
from .series import CommandSeries, tracking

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
        Rest-to-rest minimum time T* of the nominal double integrator, s.
    """

    case: Case
    history: pd.DataFrame
    metrics: StepMetrics
    authority_rad_s2: float
    nominal_moment_Nm: float
    minimum_time_s: float


def simulate(case: Case, *, verbose: bool = False) -> RunResult:
    """Fly ``case`` on a fresh rig and return its `RunResult`.

    Examples
    --------
    >>> result = simulate(Case(alpha_deg=12.0, target_deg=10.0))   # doctest: +SKIP
    >>> round(result.minimum_time_s, 2)                             # doctest: +SKIP
    1.5
    """
    rig = Rig(alpha_deg=case.alpha_deg, airspeed_m_s=case.airspeed_m_s, dt_s=case.dt_s,
              verbose=verbose)
    authority = rig.nominal_authority_rad_s2
    t_star = minimum_time_s(case.target_rad, authority)
    duration = case.duration_s if case.duration_s is not None else 2 * t_star + SETTLE_MARGIN_S
    law = paper_law(authority)
    trace = rig.fly(law, np.full(case.steps(duration) + 1, case.target_rad))
    history = history_frame(trace, case.alpha_deg)
    return RunResult(case=case, history=history, metrics=step_metrics(history),
                     authority_rad_s2=authority, nominal_moment_Nm=rig.nominal_moment_Nm,
                     minimum_time_s=t_star)


@dataclass(frozen=True)
class SeriesResult:
    """A flown command series: its history and the tracking of each command.

    Attributes
    ----------
    series : CommandSeries
    alpha_deg : float
    history : pandas.DataFrame
        As for `RunResult`; target_deg follows the commands.
    tracking : pandas.DataFrame
        One row per command (see `plasma_fcs.series.tracking`).
    authority_rad_s2 : float
        Nominal roll acceleration M / I_x assumed by the law, rad/s^2.
    """

    series: CommandSeries
    alpha_deg: float
    history: pd.DataFrame
    tracking: pd.DataFrame
    authority_rad_s2: float


def simulate_series(series: CommandSeries, *, alpha_deg: float = 12.0, duration_s: float,
                    dt_s: float = 0.001, airspeed_m_s: float = 15.0, verbose: bool = False
                    ) -> SeriesResult:
    """Fly a command series with the paper's law in Python, one evaluation per JSBSim step.

    Parameters
    ----------
    series : CommandSeries
    alpha_deg, airspeed_m_s, dt_s : float
        As in `Case` (validated the same way).
    duration_s : float
        Length of the run, s (the last command should have time to settle).
    """
    Case(alpha_deg=alpha_deg, target_deg=series.targets_deg[0], airspeed_m_s=airspeed_m_s,
         dt_s=dt_s, duration_s=duration_s)  # validates the shared parameters
    rig = Rig(alpha_deg=alpha_deg, airspeed_m_s=airspeed_m_s, dt_s=dt_s, verbose=verbose)
    n_rows = int(round(duration_s / dt_s)) + 1
    targets = series.targets_rad_at(sim_time_grid(n_rows, dt_s))
    trace = rig.fly(paper_law(rig.nominal_authority_rad_s2), targets)
    history = history_frame(trace, alpha_deg)
    return SeriesResult(series=series, alpha_deg=alpha_deg, history=history,
                        tracking=tracking(history, series, rig.nominal_authority_rad_s2),
                        authority_rad_s2=rig.nominal_authority_rad_s2)
