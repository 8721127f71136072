"""Actuator sizing over a grid, and the Python face of ``plasma-fcs size``.

Each grid point is one run of a campaign (`plasma_fcs.execution.campaign`: parallel, resumable, Dask): the
worker sizes it on its cached rig for the point with `plasma_fcs.studies.sizing.size_on_rig` (through the
`RunSpec.evaluate` hook, `plasma_fcs.studies.sizing.size_run`), so a map costs what its points cost.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field, replace
from functools import partial
from pathlib import Path

import numpy as np
import pandas as pd

from plasma_fcs.budget import check_study
from plasma_fcs.errors import InputError
from plasma_fcs.execution.campaign import Execution, run_campaign
from plasma_fcs.execution.spec import RunSpec
from plasma_fcs.grading.scaling import REFERENCE_SPAN_M
from plasma_fcs.studies.definitions import parse_range
from plasma_fcs.studies.flight import vehicle_parameters
from plasma_fcs.studies.sizing import ACHIEVABLE_DELTA_CZ, SizingProblem, size_point, size_run
from plasma_fcs.vehicles.builtin import plasma_wing
from plasma_fcs.vehicles.dbd import PAPER_BODY_FORCE_N_PER_M, PAPER_POWER_W_PER_M

__all__ = ["POINT_STEPS", "RESULT_COLUMNS", "run_sizing", "size", "SizingGrid", "SizingStudy"]


#: The result's columns of a sizing table, after the point (problem fields are the grid's).
RESULT_COLUMNS = (
    "status",
    "multiplier",
    "multiplier_closed_form",
    "limit",
    "limit_unscaled",
    "scale_time_factor",
    "value_today",
    "value_at_multiplier",
    "delta_cz_today",
    "delta_cz_required",
    "delta_cz_table_required",
    "table_note",
    "cmu_today",
    "cmu_required",
    "cmu_ratio_required",
    "within_cmu_saturation",
    "body_force_tunnel_N_per_m",
    "body_force_today_N_per_m",
    "body_force_required_N_per_m",
    "body_force_per_electrode_required_N_per_m",
    "power_today_W",
    "power_required_W",
    "placement",
    "achievable_multiplier",
    "multiplier_over_achievable",
    "flights",
    "reason",
)

#: What one grid point costs the budget, in steps of the closed loop: its root search flies a
#: few holds, 0.25-0.4 s a point on one core (measured), at about 160 000 steps a second.
POINT_STEPS = 40_000


@dataclass(frozen=True)
class SizingGrid:
    """Sizing over a grid: ``table`` (one row per point) and ``figure()`` (the map)."""

    problem: SizingProblem
    table: pd.DataFrame

    def figure(self):
        """The required-multiplier map with iso-lines at x1 and at the achievable increment."""
        from plasma_fcs.plot.envelope import sizing_figure

        return sizing_figure(self)


@dataclass(frozen=True)
class SizingStudy:
    """A sizing grid as a campaign (parallel, resumable, Dask): one run per point."""

    problem: SizingProblem
    airspeeds_m_s: tuple[float, ...]
    alphas_deg: tuple[float, ...]
    kind: str = field(default="sizing", init=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "airspeeds_m_s", tuple(float(x) for x in self.airspeeds_m_s))
        object.__setattr__(self, "alphas_deg", tuple(float(x) for x in self.alphas_deg))
        if not self.airspeeds_m_s or not self.alphas_deg:
            raise InputError("airspeeds_m_s and alphas_deg need at least one value each")
        points = len(self.airspeeds_m_s) * len(self.alphas_deg)
        check_study(  # before a point is described
            points * POINT_STEPS,
            points,
            0,
            advice="fewer airspeeds_m_s or alphas_deg",
        )
        for speed in self.airspeeds_m_s:
            replace(self.problem, airspeed_m_s=speed)
        for alpha in self.alphas_deg:
            replace(self.problem, alpha_deg=alpha)

    def points(self) -> list[tuple[float, float]]:
        return [(u, a) for u in self.airspeeds_m_s for a in self.alphas_deg]

    def specs(self) -> list[RunSpec]:
        # the problem's fields, its vehicle as the value itself (a description's Vehicle pickles)
        problem = dict(asdict(self.problem), aircraft=self.problem.aircraft)
        evaluate = partial(size_run, problem=problem)
        # the run itself is one step with the banks off: the sizing flies in the hook, on the
        # worker's cached rig for the point
        return [
            RunSpec(
                i,
                replace(self.problem, airspeed_m_s=u, alpha_deg=a).case(
                    duration_s=self.problem.dt_s
                ),
                "sizing",
                i,
                history_stride=0,
                hold_command=0.0,
                evaluate=evaluate,
            )
            for i, (u, a) in enumerate(self.points())
        ]

    def parameters(self) -> dict:
        return json.loads(
            json.dumps(
                {
                    "problem": vehicle_parameters(asdict(self.problem), self.problem),
                    "airspeeds_m_s": list(self.airspeeds_m_s),
                    "alphas_deg": list(self.alphas_deg),
                }
            )
        )


def run_sizing(study: SizingStudy, out_dir: Path, execution: Execution = Execution()) -> SizingGrid:
    """Fly a sizing grid through the campaign (the missing points, on resume)."""
    tables = run_campaign(out_dir, study.kind, study.parameters(), study.specs(), execution)
    metrics = tables["metrics"].sort_values("index").reset_index(drop=True)
    p = study.problem
    keep = ["airspeed_m_s", "alpha_deg", *RESULT_COLUMNS]
    table = metrics[keep].copy()
    table["within_cmu_saturation"] = table["within_cmu_saturation"].astype(bool)
    table["status"] = table["status"].astype(str)
    for text in ("reason", "table_note", "placement"):
        table[text] = table[text].astype(str)
    table.insert(0, "criteria", p.criteria)
    table.insert(0, "dynamics", p.dynamics)
    table.insert(0, "criterion", p.criterion)
    table.insert(0, "level", p.level)
    return SizingGrid(p, table)


def size(
    level: int = 1,
    criterion: str = "roll_performance",
    airspeed_m_s=plasma_wing.reference_airspeed_m_s,
    alpha_deg=12.0,
    *,
    dynamics: str = "physical",
    law: str = "paper",
    flight_class: str = "I",
    category: str = "A",
    speed_range: str | None = None,
    achievable_delta_cz: float = ACHIEVABLE_DELTA_CZ,
    plasma_scaling: str = "cmu",
    wing: str | None = None,
    criteria: str = "unscaled",
    reference_span_m: float = REFERENCE_SPAN_M,
    paper_body_force_N_per_m: float = PAPER_BODY_FORCE_N_PER_M,
    paper_power_W_per_m: float = PAPER_POWER_W_PER_M,
    aircraft=None,
    out_dir: Path | None = None,
    execution: Execution | None = None,
) -> SizingGrid:
    """The smallest multiplier on today's plasma authority that reaches a Level; the Python face
    of ``plasma-fcs size``.

    Parameters
    ----------
    level : int
        1, 2 or 3.
    criterion : str
        ``"roll_performance"`` (default), ``"tau_R"``, ``"roll_rate_oscillation"`` or
        ``"paper_t63"`` (Level 3 only).
    airspeed_m_s, alpha_deg : float, sequence of float, or str
        One point, or a grid (a sequence, or ``START:STOP:STEP``), m/s and deg.
    dynamics, law : str
        As in `Case`; default the physical dynamics (roll damping), where the question is hard.
    flight_class, category, speed_range : str
        MIL-F-8785C rows.
    achievable_delta_cz : float
        Strip lift increment taken as achievable (default `ACHIEVABLE_DELTA_CZ`).
    plasma_scaling : {"cmu", "constant"}
        The plasma authority against airspeed (`Case`).
    wing : {"ar3", "ar10"}, optional
        The reading of the tunnel data (`Case`; default the paper's, "ar3").
    aircraft : str or Vehicle, optional
        The rig flown (a built-in name, a description's `Vehicle`; default from ``wing``). A
        free-flight vehicle's sizing is
        `plasma_fcs.studies.envelope_free_flight.size_free_flight`.
    criteria : {"unscaled", "froude"}
        MIL-F-8785C's limits as written (default), or Froude-scaled to the wing's span
        (`plasma_fcs.grading.scaling`).
    reference_span_m : float
        Froude reference span, m (default 11, a Cessna 172).
    paper_body_force_N_per_m, paper_power_W_per_m : float
        The paper's actuator as measured (default the estimates of `plasma_fcs.vehicles.dbd`).
    out_dir : Path, optional
        Campaign folder for a grid (resumable); default a temporary folder.
    execution : Execution, optional
        Workers, scheduler, resume of a grid.

    Returns
    -------
    SizingGrid
        ``.table``: one row per point (status, multiplier, limit, the criterion today and at the
        multiplier, dC_z and C_mu today and required, reason); ``.figure()``: the map.

    Examples
    --------
    >>> from plasma_fcs import size
    >>> row = size(level=3, dynamics="paper").table.iloc[0]
    >>> row["status"], round(float(row["multiplier"]), 3)
    ('already met', 0.999)
    """
    import tempfile

    def grid(values, name):
        if isinstance(values, str):
            return parse_range(values, name)
        if np.ndim(values) == 0:
            return (float(values),)
        return tuple(float(v) for v in values)

    speeds, alphas = grid(airspeed_m_s, "airspeed_m_s"), grid(alpha_deg, "alpha_deg")
    problem = SizingProblem(
        level=level,
        criterion=criterion,
        airspeed_m_s=speeds[0],
        alpha_deg=alphas[0],
        dynamics=dynamics,
        law=law,
        flight_class=flight_class,
        category=category,
        speed_range=speed_range,
        achievable_delta_cz=achievable_delta_cz,
        plasma_scaling=plasma_scaling,
        wing=wing,
        criteria=criteria,
        reference_span_m=reference_span_m,
        paper_body_force_N_per_m=paper_body_force_N_per_m,
        paper_power_W_per_m=paper_power_W_per_m,
        aircraft=aircraft,
    )
    if len(speeds) == 1 and len(alphas) == 1 and out_dir is None:
        record = size_point(problem).to_dict()
        row = {k: (math.nan if v is None else v) for k, v in record.items()}
        columns = [
            "level",
            "criterion",
            "dynamics",
            "criteria",
            "reference_span_m",
            "span_m",
            "airspeed_m_s",
            "alpha_deg",
            *RESULT_COLUMNS,
        ]
        return SizingGrid(problem, pd.DataFrame([{c: row[c] for c in columns}]))
    study = SizingStudy(problem, speeds, alphas)
    execution = execution or Execution(progress=False)
    if out_dir is not None:
        return run_sizing(study, Path(out_dir), execution)
    with tempfile.TemporaryDirectory(prefix="plasma-fcs-size-") as folder:
        return run_sizing(study, Path(folder) / "sizing", execution)
