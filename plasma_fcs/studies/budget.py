"""A study's cost, from its description alone, before its runs are described or flown.

`check_study_budget` counts a study's runs and bounds each run's steps from the model's nominal
authority (and, for the physical dynamics, its roll time constant) at each angle of attack, with
the weakest moment the study draws; `plasma_fcs.budget` holds the bounds.
"""

from __future__ import annotations

import math
from functools import lru_cache

from plasma_fcs.budget import check_study
from plasma_fcs.fdm.model_check import ensure_model_loads
from plasma_fcs.runs.authority import Authority
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import (
    nominal_authority_rad_s2,
    physical_roll_time_constant_s,
    run_rows,
)
from plasma_fcs.studies.definitions import (
    DisturbanceStudy,
    LawComparisonStudy,
    MonteCarloStudy,
    SeriesStudy,
    SweepStudy,
    _flow,
)

__all__ = ["check_study_budget"]


@lru_cache(maxsize=4096)
def _authority(case_key: tuple) -> float:
    alpha_deg, airspeed_m_s, plasma_scaling, aircraft = case_key
    return nominal_authority_rad_s2(alpha_deg, airspeed_m_s, plasma_scaling, aircraft)


@lru_cache(maxsize=4096)
def _tau(case_key: tuple) -> float:
    alpha_deg, airspeed_m_s, _, aircraft = case_key
    return physical_roll_time_constant_s(alpha_deg, airspeed_m_s, aircraft)


def _groups(study):
    """(count, case, series, history stride) for groups of runs of equal (bounded) cost."""
    if isinstance(study, MonteCarloStudy):
        weakest = Authority(1.0 - study.spread)
        return [
            (1, study.case(), None, study.history_stride),
            (study.runs, study.case(weakest), None, study.history_stride),
        ]
    if isinstance(study, SweepStudy):
        weakest = Authority(1.0 - study.spread)
        groups = []
        for alpha, target in study.points():
            groups.append(
                (
                    1,
                    Case(alpha_deg=alpha, target_deg=target, dt_s=study.dt_s, **_flow(study)),
                    None,
                    0,
                )
            )
            groups.append(
                (
                    study.runs,
                    Case(
                        alpha_deg=alpha,
                        target_deg=target,
                        dt_s=study.dt_s,
                        authority=weakest,
                        **_flow(study),
                    ),
                    None,
                    0,
                )
            )
        return groups
    if isinstance(study, DisturbanceStudy):
        nominal = Case(
            alpha_deg=study.alpha_deg, target_deg=study.target_deg, dt_s=study.dt_s, **_flow(study)
        )
        return [(len(study.freqs_hz) + 1, nominal, None, 1)]
    if isinstance(study, SeriesStudy):
        base = Case(
            alpha_deg=study.alpha_deg,
            target_deg=study.series.targets_deg[0],
            dt_s=study.dt_s,
            **_flow(study),
        )
        return [(2 if study.amplitude > 0 else 1, base, study.series, 1)]
    if isinstance(study, LawComparisonStudy):
        return [(1, case, None, 0) for case in study._cases()]
    # any other study (the law scenarios): its own run descriptions, one group each
    return [(1, spec.case, spec.series, spec.history_stride) for spec in study.specs()]


_ADVICE = {
    "montecarlo": "lower runs, raise dt_s, lower spread, or keep fewer history rows "
    "(raise history_stride; 0 keeps none)",
    "sweep": "lower runs, fewer targets_deg or alphas_deg, raise dt_s, or lower spread",
    "disturbance": "fewer freqs_hz or raise dt_s",
    "series": "raise dt_s or shorten the commands",
    "laws": "fewer targets_deg or alphas_deg, or raise dt_s",
    "scenarios": "lower runs",
}


def check_study_budget(study) -> None:
    """Raise `InputError` if ``study`` would exceed `plasma_fcs.budget`'s bounds.

    Examples
    --------
    >>> from plasma_fcs.studies.definitions import MonteCarloStudy
    >>> check_study_budget(MonteCarloStudy(runs=100))               # doctest: +SKIP
    """
    ensure_model_loads()  # the bounds load the model: a JSBSim crash must be an error first
    total_steps, total_runs, kept = 0.0, 0, 0.0
    for count, case, series, stride in _groups(study):
        key = (case.alpha_deg, case.airspeed_m_s, case.plasma_scaling, case.aircraft)
        authority = _authority(key)
        tau = _tau(key) if case.dynamics == "physical" else math.inf
        weak = (
            " or lower spread (its weakest draw flies longest)" if case.authority.scale < 1 else ""
        )
        rows = run_rows(case, authority, tau if tau > 0 else math.inf, series, advice=weak)
        total_steps += count * (rows - 1)
        total_runs += count
        if stride > 0:
            kept += count * math.ceil(rows / stride)
    check_study(total_steps, total_runs, kept, advice=_ADVICE[study.kind])
