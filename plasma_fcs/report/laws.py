"""The report's section on the laws that reach the sampled limit (issue 9): every law on the same
cases (`plasma_fcs.studies.law_scenarios`), with its table and figure, and the paper's R4 figure with the
adaptive law. `plasma_fcs.report.build` calls `study`, `table`, `plot` and `section`."""

from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

from plasma_fcs.grading.metrics import response_change
from plasma_fcs.plot.scenarios import plot_scenarios
from plasma_fcs.report.render import Section
from plasma_fcs.runs.authority import Authority
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate
from plasma_fcs.studies.law_scenarios import SCENARIOS, ScenarioComparisonStudy, result_table

__all__ = ["FIGURE", "plot", "r4_with", "section", "study", "table"]

FIGURE = "figures/scenarios.png"


def study(runs: int, seed: int) -> ScenarioComparisonStudy:
    """The comparison the report flies: the paper's nominal case, ``runs`` Monte Carlo runs."""
    return ScenarioComparisonStudy(runs=runs, seed=seed)


def table(result) -> pd.DataFrame:
    """The comparison table of a flown `ScenarioComparisonStudy` (its `StudyResult`)."""
    return result_table(result)


def plot(result) -> Figure:
    """The comparison figure."""
    return plot_scenarios(table(result))


def r4_with(law: str, freq_hz: float = 1.0, fly=simulate) -> tuple[float, float]:
    """The paper's R4 figures with ``law``: largest change in phi, % of the command, and of the
    phase line, %, under 1 + 0.2 sin(2 pi f t) against the same law's nominal roll. ``fly``
    flies a `Case` (default `simulate`; the report's memo, which has flown the paper law's
    nominal roll already)."""
    nominal = fly(Case(law=law)).history
    perturbed = fly(Case(law=law, authority=Authority(1.0, 0.2, freq_hz))).history
    change = response_change(nominal, perturbed)
    return change.max_dphi_pct, change.max_dphase_pct


def section(result, fly=simulate) -> Section:
    """The section: what the laws are, the table, the figure, and what the numbers say
    (``fly``: how its R4 pairs are flown, `r4_with`)."""
    frame = table(result)
    rows = frame.set_index(["scenario", "law"])

    def value(scenario: str, law: str, column: str) -> float:
        return float(rows.loc[(scenario, law), column])

    paper_phi, paper_phase = r4_with("paper", fly=fly)
    adaptive_phi, adaptive_phase = r4_with("adaptive", fly=fly)
    runs = int(rows.loc[("MC +-20 %", "adaptive"), "runs"])
    return (
        Section("Laws that reach the sampled limit")
        .p(
            "Beyond the paper. The paper's law, flown as a sampled controller, switches up to a step "
            "late (JSBSim moves the state with a command only from the next frame) and chatters at "
            "the target. The compensated law predicts the state at the instant its command takes "
            "effect and switches on the step that lands nearest the sampled switching curve, with a "
            "coast step where that helps; on the physical dynamics it uses the damped switching "
            "curve and the plasma lag. The adaptive law adds a recursive least-squares estimate of "
            "the plasma authority (and of the roll damping). Under sensor noise both read the "
            "sensors through an observer and rest inside a noise-sized band (plasma_fcs.runs.sensors)."
        )
        # two tables of three cases each: the page keeps every table short (scenarios.csv
        # holds it whole)
        .table(frame[frame["scenario"].isin(SCENARIOS[:3])])
        .table(frame[frame["scenario"].isin(SCENARIOS[3:])])
        .figure(
            FIGURE,
            "Largest overshoot and switches per second after arrival, "
            "per case and law (worst run).",
        )
        .p(
            f"Nominal: overshoot {value('nominal', 'paper', 'overshoot_pct'):.3f} % with the "
            f"paper's law, {value('nominal', 'compensated', 'overshoot_pct'):.4f} % compensated; "
            f"{value('nominal', 'paper', 'switch_rate_after_arrival_hz'):.0f} switches per second "
            f"after arrival against "
            f"{value('nominal', 'compensated', 'switch_rate_after_arrival_hz'):.0f}; plasma energy "
            f"{value('nominal', 'paper', 'plasma_energy_J'):.0f} J against "
            f"{value('nominal', 'compensated', 'plasma_energy_J'):.0f} J. Monte Carlo +-20 % "
            f"({runs} runs): largest overshoot "
            f"{value('MC +-20 %', 'paper', 'overshoot_pct'):.2f} % (paper), "
            f"{value('MC +-20 %', 'compensated', 'overshoot_pct'):.2f} % (compensated: it knows "
            f"the sampling, not the authority), "
            f"{value('MC +-20 %', 'adaptive', 'overshoot_pct'):.4f} % (adaptive)."
        )
        .p(
            f"R4 with the adaptive law: under 1 + 0.2 sin(2 pi t) the largest change in phi "
            f"against its own nominal roll is {adaptive_phi:.2f} % of the command and the phase "
            f"line moves by {adaptive_phase:.2f} % (the paper's law: {paper_phi:.2f} % and "
            f"{paper_phase:.2f} %)."
        )
    )
