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
from plasma_fcs.execution.spec import RunSpec
from plasma_fcs.grading import milspec
from plasma_fcs.grading.scaling import REFERENCE_SPAN_M
from plasma_fcs.report.render import Section
from plasma_fcs.studies.envelope import EnvelopeStudy, run_envelope
from plasma_fcs.studies.sizing import (
    ACHIEVABLE_DELTA_CZ,
    MAX_MULTIPLIER,
    SizingProblem,
    size_run,
)
from plasma_fcs.vehicles.dbd import LITERATURE
from plasma_fcs.vehicles.dbd import PAPER_ELECTRODES_IN_SERIES as ELECTRODES

__all__ = [
    "build",
    "EnvelopePart",
    "REPORT_AIRSPEEDS_M_S",
    "REPORT_ALPHAS_DEG",
    "REPORT_HOLD_MARGIN",
    "REPORT_MIN_HOLD_S",
    "SIZING_ROWS",
    "SIZING_SHOWN",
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


#: The sizing table's columns on the page (nine: the page's width); sizing.csv has them all.
SIZING_SHOWN = [
    "dynamics",
    "criterion",
    "level",
    "status",
    "multiplier",
    "multiplier_froude",
    "multiplier_closed_form",
    "body_force_required_N_per_m",
    "power_required_W",
]


@dataclass(frozen=True)
class EnvelopePart:
    """What the report adds: ``section``, ``figures`` (name -> a callable that builds the
    Figure, saved as figures/<name>.png) and ``tables`` (name -> DataFrame, saved as
    <name>.csv)."""

    section: Section
    figures: dict
    tables: dict


def _sizing_problems(
    flight_class: str,
    category: str,
    speed_range: str | None,
    criteria: str = "unscaled",
    reference_span_m: float = REFERENCE_SPAN_M,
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
                    criteria=criteria,
                    reference_span_m=reference_span_m,
                )
            )
    return problems


def sizing_table(
    work_dir: Path,
    flight_class: str = "I",
    category: str = "A",
    speed_range: str | None = None,
    execution: Execution = Execution(progress=False),
    reference_span_m: float = REFERENCE_SPAN_M,
) -> pd.DataFrame:
    """Levels 1-3 at the nominal point for both dynamics: status, multiplier, dC_z and C_mu,
    the body force and power, against the criteria as written and Froude-scaled (both columns).

    Each row is one run of a campaign (parallel, resumable in ``work_dir``), sized in the
    worker by `plasma_fcs.studies.sizing.size_on_rig`."""
    unscaled = _sizing_problems(flight_class, category, speed_range)
    froude = _sizing_problems(flight_class, category, speed_range, "froude", reference_span_m)
    problems = unscaled + froude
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
    scaled = metrics.iloc[len(unscaled) :].reset_index(drop=True)
    rows = []
    for p, (_, m), (_, f) in zip(
        unscaled, metrics.iloc[: len(unscaled)].iterrows(), scaled.iterrows()
    ):
        rows.append(
            {
                "dynamics": p.dynamics,
                "criterion": p.criterion,
                "level": p.level,
                "limit": m["limit"],
                "limit_froude": f["limit"],
                "today": m["value_today"],
                "status": str(m["status"]),
                "multiplier": m["multiplier"],
                "multiplier_froude": f["multiplier"],
                "multiplier_closed_form": m["multiplier_closed_form"],
                "body_force_required_N_per_m": m["body_force_required_N_per_m"],
                "body_force_froude_N_per_m": f["body_force_required_N_per_m"],
                "power_required_W": m["power_required_W"],
                "power_froude_W": f["power_required_W"],
                "delta_cz_required": m["delta_cz_required"],
                "table_note": str(m["table_note"]),
                "cmu_required_pct": 100 * m["cmu_required"],
                "cmu_over_15ms_data": m["cmu_ratio_required"],
                "within_cmu_saturation": bool(m["within_cmu_saturation"]),
                "over_achievable": m["multiplier_over_achievable"],
                "flights": int(m["flights"]),
                "reason": str(m["reason"]),
            }
        )
    return pd.DataFrame(rows)


def dbd_table() -> pd.DataFrame:
    """The table of what DBD actuators reach, with what was checked in each source."""
    return pd.DataFrame([asdict(row) for row in LITERATURE])


def build(
    work_dir: Path,
    flight_class: str,
    category: str,
    speed_range: str | None,
    execution: Execution,
    criteria: str = "unscaled",
    reference_span_m: float = REFERENCE_SPAN_M,
) -> EnvelopePart:
    """Fly the coarse envelope (resumable in ``work_dir``, graded against ``criteria``) and the
    sizing table (in ``work_dir.parent / "sizing"``, both criteria side by side)."""
    level_3_s = milspec.roll_performance(flight_class, category, speed_range).limits[2]
    study = EnvelopeStudy(
        airspeeds_m_s=REPORT_AIRSPEEDS_M_S,
        alphas_deg=REPORT_ALPHAS_DEG,
        dynamics="physical",
        flight_class=flight_class,
        category=category,
        speed_range=speed_range,
        hold_s=max(REPORT_MIN_HOLD_S, REPORT_HOLD_MARGIN * level_3_s),
        criteria=criteria,
        reference_span_m=reference_span_m,
    )
    result = run_envelope(study, work_dir, execution)
    sizing = sizing_table(
        work_dir.parent / "sizing", flight_class, category, speed_range, execution, reference_span_m
    )
    verdict = "multiplier" if criteria == "unscaled" else "multiplier_froude"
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
            "Sizing (plasma-fcs size; the multiplier column against MIL-F-8785C as written): the "
            "smallest multiplier on today's plasma authority that "
            "reaches each Level, found by a bracketing root finder (brentq) on the flown JSBSim "
            "response. With the physical dynamics at the nominal point, roll performance needs "
            f"x{k1:.3g} for Level 1 and x{k3:.3g} for Level 3: the plasma strips would have to "
            f"add dC_z = {cell('roll_performance', 1, column='delta_cz_required'):.2f} "
            f"(Level 1) to {cell('roll_performance', 3, column='delta_cz_required'):.2f} "
            "(Level 3) to the lift of their part of the wing, against 0.054 today and about "
            f"{ACHIEVABLE_DELTA_CZ:g}, an order remembered from the DBD literature before stall "
            "(not checked against its sources). tau_R is "
            "already met (it is set by the roll damping, not by the plasma); with the paper's "
            "dynamics no multiplier gives a tau_R (no damping, no first-order roll mode). The "
            "paper dynamics need only x"
            f"{cell('roll_performance', 1, 'paper'):.3g} for Level 1 roll performance: they "
            f"leave out the damping that makes the answer {k1 / cell('roll_performance', 1, 'paper'):.1f} "
            "times larger."
        )
        .table(sizing[SIZING_SHOWN])
        .p(_physical_paragraph(sizing, criteria, reference_span_m, verdict))
        .table(dbd_table())
        .items(
            [
                f"multiplier: on today's plasma moment (paper dynamics) or the strips' lift increment "
                f"(physical); 'already met' gives the smallest multiplier that still meets it "
                f"(0.001: at any authority); 'unreachable': not reached up to x{MAX_MULTIPLIER:g} "
                "(the reason column of sizing.csv says why, with the limiting number). The page "
                "shows nine columns; sizing.csv has all of them (limits, dC_z, C_mu, the table "
                "note, the Froude body force and power).",
                "delta_cz_required: the lift increment the strips of one bank must produce "
                "(today's is M / (qbar S b k_strip) = 0.054 at 12 deg, the tunnel data's 0.025 times "
                "the calibration factor).",
                "multiplier_froude, limit_froude, body_force_froude_N_per_m, power_froude_W: the "
                f"same against the Froude-scaled limits (b_ref = {reference_span_m:g} m); the "
                f"verdict uses the {criteria} column. multiplier_closed_form: the first-order "
                "closed form (a rigid roll I p' = k M - D p; docs/actuators.md).",
                "body_force_required_N_per_m: F' per metre of span, k times today's (the paper's "
                "actuator estimated from its 6-8 m/s jet, rho u^2 theta with theta = 1 mm, its 19 "
                "electrodes counted as adding, times the R1 calibration factor); power_required_W: "
                "one 0.75 m bank at the paper's 180 W per 0.2 m, proportional to body force "
                "(ASSUMED); table_note: 'extrapolated beyond the table: not a prediction' where the "
                "increment in tunnel terms exceeds the largest the section data hold.",
                "cmu_required_pct: the momentum coefficient F' / (qbar c), if the lift increment is "
                "linear in it (the model of plasma_wing.xml); cmu_over_15ms_data: "
                "the same over the C_mu of the 15 m/s data; within_cmu_saturation: whether the "
                "model's C_mu law (the increment linear in C_mu up to 4 times that C_mu, then "
                "saturated) can give the increment at all.",
                f"over_achievable: the multiplier over the one that would give dC_z = "
                f"{ACHIEVABLE_DELTA_CZ:g}, an order of the best pre-stall DBD lift increments "
                "remembered from Post & Corke 2004, Corke, Enloe & Wilkinson 2010 and Benard & "
                "Moreau 2014, not checked against their text here (docs/actuators.md).",
            ]
        )
    )
    return EnvelopePart(
        section=section,
        # built when drawn, by the figure workers (issue 22: building it here was 0.07 CPU-s in
        # the report's own process, spent even by a resume that keeps the figure)
        figures={"envelope": result.figure},
        tables={"envelope": table, "sizing": sizing},
    )


def _physical_paragraph(
    sizing: pd.DataFrame, criteria: str, reference_span_m: float, verdict: str
) -> str:
    """The Level 1 answer in N/m and W, unscaled and Froude-scaled, and the verdict's column."""
    rows = sizing[
        (sizing["criterion"] == "roll_performance")
        & (sizing["level"] == 1)
        & (sizing["dynamics"] == "physical")
    ]
    if rows.empty:
        return "No physical Level 1 roll-performance row was sized."
    row = rows.iloc[0]
    force = row["body_force_required_N_per_m"]
    ratio = row["multiplier_froude"] / row["multiplier"]
    return (
        f"In physical units (physical dynamics, Level 1 roll performance): x{row['multiplier']:.3g} "
        f"(first-order closed form x{row['multiplier_closed_form']:.3g}; the strip model needs "
        "more because the rising wing's plasma strips lose angle of attack as it rolls) is "
        f"{force:.3g} N/m of body force per metre of span, {force / ELECTRODES:.3g} N/m per "
        f"electrode of the {ELECTRODES} in series, and {row['power_required_W']:.3g} W for one bank; {row['table_note']}. "
        f"Against the limits Froude-scaled to the 3 m wing from a {reference_span_m:g} m "
        f"reference (a Cessna 172 by default; times x sqrt(b/b_ref)), Level 1 needs "
        f"x{row['multiplier_froude']:.3g}, {ratio:.2g} times more, "
        f"{row['body_force_froude_N_per_m']:.3g} N/m. The verdict uses the {criteria} column "
        f"({verdict}). Set beside the table of what DBD actuators reach below (every number "
        "there says whether it was checked against its source): the strongest single AC-DBD of "
        "the planning range, about 0.1 N/m, is not a checked number."
    )
