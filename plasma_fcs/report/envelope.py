"""The report's "envelope" section: a coarse flying-qualities envelope of the physical dynamics and
an actuator-sizing table for Levels 1, 2 and 3 at the nominal point.

`build` flies it (the envelope through the campaign, resumable under the report's working folder;
the sizing on one rig per dynamics) and returns an `EnvelopePart`: the section, its figures (as
Figures, saved by the report) and its tables. report.py only has to place them.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass
from functools import partial
from pathlib import Path

import pandas as pd

from plasma_fcs.execution.campaign import Execution, run_campaign
from plasma_fcs.execution.runner import RunSpec
from plasma_fcs.grading import milspec
from plasma_fcs.report.render import Section
from plasma_fcs.studies.envelope import EnvelopeStudy, run_envelope
from plasma_fcs.studies.sizing import (
    ACHIEVABLE_DELTA_CZ,
    ASSUMED_BODY_FORCE_N_PER_M,
    MAX_MULTIPLIER,
    SizingProblem,
    size_run,
)

__all__ = [
    "build",
    "EnvelopePart",
    "REPORT_AIRSPEEDS_M_S",
    "REPORT_ALPHAS_DEG",
    "REPORT_HOLD_MARGIN",
    "REPORT_MIN_HOLD_S",
    "SIZING_ROWS",
    "sizing_table",
]

#: The report's coarse grid: three airspeeds across the issue's 8-30 m/s, alpha from attached
#: flow through stall (16 deg) into autorotation (20 deg), physical dynamics. With the sizing
#: table, about 11 s of CPU (benchmarks/envelope_report.py).
REPORT_AIRSPEEDS_M_S = (10.0, 20.0, 30.0)
REPORT_ALPHAS_DEG = (4.0, 8.0, 12.0, 16.0, 20.0)
#: The coarse envelope's held command: past the Level 3 roll-performance time (so that "beyond
#: Level 3" is measured, not assumed) and at least 15 roll-mode time constants (0.2 s) for the
#: tau_R fit; shorter than the CLI's 6 s to keep the report's added time small.
REPORT_MIN_HOLD_S = 3.0
REPORT_HOLD_MARGIN = 1.2
#: What the sizing table asks at the nominal point (15 m/s, 12 deg): roll performance at each
#: Level for both dynamics; tau_R, oscillation and t63 once each (met or unreachable at one
#: Level decides the others).
SIZING_ROWS = [("roll_performance", level) for level in (1, 2, 3)] + [
    ("tau_R", 1),
    ("tau_R", 3),
    ("roll_rate_oscillation", 1),
]


@dataclass(frozen=True)
class EnvelopePart:
    """What the report adds: ``section``, ``figures`` (name -> Figure, saved as
    figures/<name>.png) and ``tables`` (name -> DataFrame, saved as <name>.csv)."""

    section: Section
    figures: dict
    tables: dict


def _sizing_problems(
    flight_class: str, category: str, speed_range: str | None
) -> list[SizingProblem]:
    problems = []
    for dynamics in ("paper", "physical"):
        for criterion, level in SIZING_ROWS:
            if dynamics == "paper" and criterion == "tau_R" and level == 1:
                continue  # unbounded at every Level: the Level 3 row says it
            if dynamics == "physical" and criterion == "tau_R" and level == 3:
                continue  # met at Level 1 implies Level 3
            problems.append(
                SizingProblem(
                    level=level,
                    criterion=criterion,
                    dynamics=dynamics,
                    flight_class=flight_class,
                    category=category,
                    speed_range=speed_range,
                )
            )
    return problems


def sizing_table(
    work_dir: Path,
    flight_class: str = "I",
    category: str = "A",
    speed_range: str | None = None,
    execution: Execution = Execution(progress=False),
) -> pd.DataFrame:
    """Levels 1-3 at the nominal point for both dynamics: status, multiplier, dC_z and C_mu.

    Each row is one run of a campaign (parallel, resumable in ``work_dir``), sized in the
    worker by `plasma_fcs.studies.sizing.size_on_rig`."""
    problems = _sizing_problems(flight_class, category, speed_range)
    specs = [
        RunSpec(
            i,
            p.case(duration_s=p.dt_s),
            "sizing",
            i,
            history_stride=0,
            hold_command=0.0,
            evaluate=partial(size_run, problem=asdict(p)),
        )
        for i, p in enumerate(problems)
    ]
    parameters = json.loads(json.dumps([asdict(p) for p in problems]))
    metrics = (
        run_campaign(work_dir, "sizing-table", {"problems": parameters}, specs, execution)[
            "metrics"
        ]
        .sort_values("index")
        .reset_index(drop=True)
    )
    rows = []
    for p, (_, m) in zip(problems, metrics.iterrows()):
        rows.append(
            {
                "dynamics": p.dynamics,
                "criterion": p.criterion,
                "level": p.level,
                "limit": m["limit"],
                "today": m["value_today"],
                "status": str(m["status"]),
                "multiplier": m["multiplier"],
                "delta_cz_required": m["delta_cz_required"],
                "cmu_required_pct": 100 * m["cmu_required"],
                "cmu_over_15ms_data": m["cmu_ratio_required"],
                "within_cmu_saturation": bool(m["within_cmu_saturation"]),
                "over_achievable": m["multiplier_over_achievable"],
                "flights": int(m["flights"]),
                "reason": str(m["reason"]),
            }
        )
    return pd.DataFrame(rows)


def build(
    work_dir: Path, flight_class: str, category: str, speed_range: str | None, execution: Execution
) -> EnvelopePart:
    """Fly the coarse envelope (resumable in ``work_dir``) and the sizing table (in
    ``work_dir.parent / "sizing"``)."""
    level_3_s = milspec.roll_performance(flight_class, category, speed_range).limits[2]
    study = EnvelopeStudy(
        airspeeds_m_s=REPORT_AIRSPEEDS_M_S,
        alphas_deg=REPORT_ALPHAS_DEG,
        dynamics="physical",
        flight_class=flight_class,
        category=category,
        speed_range=speed_range,
        hold_s=max(REPORT_MIN_HOLD_S, REPORT_HOLD_MARGIN * level_3_s),
    )
    result = run_envelope(study, work_dir, execution)
    sizing = sizing_table(
        work_dir.parent / "sizing", flight_class, category, speed_range, execution
    )
    table = result.table
    shown = table[
        [
            "airspeed_m_s",
            "alpha_deg",
            "regime",
            "tau_R_value",
            "tau_R_label",
            "roll_performance_label",
            "bank_at_hold_end_deg",
            "steady_rate_deg_s",
            "roll_rate_oscillation_label",
            "paper_t63_value",
            "paper_t63_label",
            "combined_label",
        ]
    ]

    def cell(criterion, level, dynamics="physical", column="multiplier"):
        rows = sizing[
            (sizing["criterion"] == criterion)
            & (sizing["level"] == level)
            & (sizing["dynamics"] == dynamics)
        ]
        return rows[column].iloc[0] if len(rows) else math.nan

    k1, k3 = cell("roll_performance", 1), cell("roll_performance", 3)
    attached = table[table["regime"] == "attached"]
    section = (
        Section(
            f"The envelope, and how much plasma a Level needs (Class {flight_class}, "
            f"Category {category})"
        )
        .p(
            "The answer above holds at one point (alpha = 12 deg, 15 m/s). The envelope flies the "
            "held full command and the closed loop at every point of a coarse airspeed x alpha "
            "grid with the physical dynamics and grades each as plasma-fcs check does: "
            f"{len(attached)} of {len(table)} points are attached flow; roll performance there is "
            f"Level {', '.join(sorted(set(attached['roll_performance_label'])))}, tau_R Level "
            f"{', '.join(sorted(set(attached['tau_R_label'])))}. Points past the plasma-off stall "
            f"({result.stall_alpha_deg:g} deg) are flagged; where the roll damping turns positive "
            "the stalled wing autorotates, the roll mode diverges, and the point is marked, not "
            "graded. plasma-fcs envelope flies any grid (default 8-30 m/s x 2-16 deg)."
        )
        .figure(
            "figures/envelope.png",
            "Level maps over airspeed x alpha, physical dynamics: "
            "discrete Levels, hatched stall, cross-hatched autorotation; dashed: plasma-off "
            "stall, dotted: plasma on.",
        )
        .table(shown)
        .p(
            "Sizing (plasma-fcs size): the smallest multiplier on today's plasma authority that "
            "reaches each Level, found by a bracketing root finder (brentq) on the flown JSBSim "
            "response. With the physical dynamics at the nominal point, roll performance needs "
            f"x{k1:.3g} for Level 1 and x{k3:.3g} for Level 3: the plasma strips would have to "
            f"add dC_z = {cell('roll_performance', 1, column='delta_cz_required'):.2f} "
            f"(Level 1) to {cell('roll_performance', 3, column='delta_cz_required'):.2f} "
            "(Level 3) to the lift of their part of the wing, against 0.054 today and about "
            f"{ACHIEVABLE_DELTA_CZ:g} that the DBD literature reports before stall. tau_R is "
            "already met (it is set by the roll damping, not by the plasma); with the paper's "
            "dynamics no multiplier gives a tau_R (no damping, no first-order roll mode). The "
            "paper dynamics need only x"
            f"{cell('roll_performance', 1, 'paper'):.3g} for Level 1 roll performance: they "
            f"leave out the damping that makes the answer {k1 / cell('roll_performance', 1, 'paper'):.1f} "
            "times larger."
        )
        .table(sizing.drop(columns=["reason"]))
        .items(
            [
                f"multiplier: on today's plasma moment (paper dynamics) or the strips' lift increment "
                f"(physical); 'already met' gives the smallest multiplier that still meets it "
                f"(0.001: at any authority); 'unreachable': not reached up to x{MAX_MULTIPLIER:g} "
                "(the reason column of sizing.csv says why, with the limiting number).",
                "delta_cz_required: the lift increment the strips of one bank must produce "
                "(today's is M / (qbar S b k_strip) = 0.054 at 12 deg, the tunnel data's 0.025 times "
                "the calibration factor).",
                f"cmu_required_pct: the momentum coefficient F' / (qbar c), if the lift increment is "
                f"linear in it, from an ASSUMED body force of {1000 * ASSUMED_BODY_FORCE_N_PER_M:g} "
                "mN/m today (the paper gives 22 kV, 180 W, 4.7 kHz, no force); cmu_over_15ms_data: "
                "the same over the C_mu of the 15 m/s data; within_cmu_saturation: whether the "
                "model's C_mu law (the increment linear in C_mu up to 4 times that C_mu, then "
                "saturated) can give the increment at all.",
                f"over_achievable: the multiplier over the one that would give dC_z = "
                f"{ACHIEVABLE_DELTA_CZ:g}, the order of the best pre-stall DBD lift increments "
                "reported (Post & Corke 2004, AIAA J. 42:2177; Corke, Enloe & Wilkinson 2010, Annu. "
                "Rev. Fluid Mech. 42:505; Benard & Moreau 2014, Exp. Fluids 55:1846): above 1, "
                "beyond what DBD actuators are known to do.",
            ]
        )
    )
    return EnvelopePart(
        section=section,
        figures={"envelope": result.figure()},
        tables={"envelope": table, "sizing": sizing},
    )
