"""The report's sections: each a function of the report's data (`plasma_fcs.report.data.ReportData`)
that returns a `Section` of prose, tables and figures, every number in the prose computed from
that data. `SECTION_BUILDERS` is their order; another module adds a section by writing one more
such function (see `plasma_fcs.report.build.build_report`, ``extra_sections``)."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from plasma_fcs.grading import milspec
from plasma_fcs.plot import studies as study_plots
from plasma_fcs.plot.model import plot_dynamics
from plasma_fcs.plot.runs import PLASMA_COEFFICIENT
from plasma_fcs.report.cost import COST_FILE
from plasma_fcs.report.paper_sections import (
    _answer,
    _fmt,
    _level,
    _worst,
    claims_section,
    disturbance_section,
    milspec_section,
    model_section,
    montecarlo_section,
    nominal_section,
    series_section,
    sweep_section,
    tau_section,
)
from plasma_fcs.report.render import Section, number_list, numbers, section_ref
from plasma_fcs.report.tables import (
    NEAR_LIMIT_PCT,
    _missing,
)
from plasma_fcs.studies.envelope import stall_alpha_deg
from plasma_fcs.vehicles import model_data

__all__ = [
    "about_section",
    "assumptions_section",
    "claims_section",
    "disturbance_section",
    "envelope",
    "files_section",
    "free_flight",
    "free_flight_gusts",
    "laws_section",
    "milspec_section",
    "model_choices",
    "model_section",
    "montecarlo_section",
    "nominal_section",
    "physical_section",
    "sampled_laws",
    "SECTION_BUILDERS",
    "SectionBuilder",
    "series_section",
    "summary_section",
    "sweep_section",
    "tau_section",
]

if TYPE_CHECKING:
    from plasma_fcs.report.data import ReportData

SectionBuilder = Callable[["ReportData"], "Section | None"]


def summary_section(data: ReportData) -> Section:
    held = int((data.claims["holds"] == "yes").sum())
    paper_worst, paper_rows = _worst(data, "paper")
    phys_worst, phys_rows = _worst(data, "physical")
    perf = data.criterion("physical", "roll_performance")
    perf_paper = data.criterion("paper", "roll_performance")
    tau = data.criterion("physical", "tau_R")
    bank = milspec.roll_performance(
        data.options.flight_class, data.options.categories[0], data.options.speed_range
    )
    level3 = bank.limits[2]
    why_paper = ", ".join(sorted({r["criterion"] for r in paper_rows}))
    margin = perf_paper.get("margin_pct")
    near = (
        f", only {margin:.2g} % inside its limit"
        if not _missing(margin) and margin < NEAR_LIMIT_PCT
        else ""
    )
    slow = (
        f"a {bank.bank_change_deg:g} deg bank change takes {_fmt(perf['value'])} against the "
        f"{level3:g} s Level 3 limit"
        if perf["value"] is not None
        else f"a {bank.bank_change_deg:g} deg bank change is not reached within the Level 3 "
        f"{level3:g} s"
    )
    text = (
        f"Can plasma alone roll this wing well enough (MIL-F-8785C, Class "
        f"{data.options.flight_class}, Category {', '.join(data.options.categories)})? "
        f"With the paper's dynamics (no roll damping): {_answer(paper_worst)} - the paper's "
        f"claims reproduce ({held} of 5 hold outright) and its {bank.bank_change_deg:g} deg "
        f"roll takes {_fmt(perf_paper['value'], 4)} ({_level(perf_paper['level'])}{near}), "
        "but that model has no "
        f"roll mode at all, so {why_paper} {'is' if ',' not in why_paper else 'are'} "
        f"{'beyond Level 3' if paper_worst == 'beyond 3' else 'Level ' + paper_worst}. "
        f"With the physical dynamics (strip-theory roll damping, plasma lag): "
        f"{_answer(phys_worst)} - the roll mode is quick (tau_R = {_fmt(tau['value'])}, "
        f"{_level(tau['level'])}), but the damping balances the weak plasma moment at a few "
        "deg/s, so "
        f"{slow}."
    )
    return Section("Summary").verdict(text).p(_guide)


def _sections_text(found: list[int]) -> str:
    """ "section 3", "sections 12-18" (numbers from `render.numbers`)."""
    return f"section{'s' if len(found) > 1 else ''} {number_list(found)}"


def _guide(sections: list[Section]) -> str:
    """The summary's guide to the page, its section numbers read from the page as built."""
    claims, criteria = numbers(sections, key="claims"), numbers(sections, key="milspec")
    paper, beyond = numbers(sections, part="paper"), numbers(sections, part="beyond")
    text = (
        f"{_sections_text(claims).capitalize()} checks the paper's claims R1-R5, "
        f"{_sections_text(criteria)} the MIL-F-8785C roll criteria for both dynamics"
    )
    if paper:
        text += f"; {_sections_text(paper)} repeat the paper's figures"
    if beyond:
        text += f"; {_sections_text(beyond)} go beyond the paper"
    return (
        text + ". Every number on this page is computed from the runs in studies/ and the CSV "
        "tables beside it."
    )


def about_section(data: ReportData) -> Section:
    nominal = data.nominal
    return (
        Section("What this is")
        .p(
            "A reproduction, on the JSBSim flight-dynamics engine, of Wei, Niu, Chen and Huang, "
            "'Airfoil Roll Control by Bang-Bang Optimal Control Method with Plasma Actuators' "
            "(arXiv 1204.2491): a NACA 0015 wing, 3 m span, 0.3 m chord, 5.4 kg, I_x = 4.05 kg m^2, "
            "in a 15 m/s freestream, rolled only by two banks of on/off DBD plasma actuators under "
            "the paper's time-optimal bang-bang law. The wing sits on a roll rig (translation "
            "frozen, roll axis along the freestream) with the paper's dynamics: the plasma moment "
            "is the only roll moment, phi'' = +-M / I_x."
        )
        .p(
            f"Names: {PLASMA_COEFFICIENT} is the plasma roll-moment coefficient M / (q S b) with one "
            "bank on (the paper's C_lp; renamed because C_l_p is the roll-damping derivative "
            "dC_l / d(p b / 2U), which the physical dynamics also use). T* is the minimum time of the "
            "nominal model; t63 the time to 63.2 % of a commanded change; tau_R MIL-F-8785C's "
            "roll-mode time constant."
        )
        .p(
            f"Nominal case: M = {nominal.nominal_moment_Nm:.4f} N m at alpha = 12 deg, "
            f"a = M / I_x = {nominal.authority_rad_s2:.4f} rad/s^2, minimum time for 10 deg "
            f"T* = {nominal.minimum_time_s:.3f} s. Runs: {data.options.runs} Monte Carlo runs, "
            f"{data.options.sweep_runs} per sweep point (plus one nominal run each) and "
            f"{data.options.scenario_runs} Monte Carlo runs per law of the law scenarios, seed "
            f"{data.options.seed}."
        )
    )


def physical_section(data: ReportData) -> Section:
    paper, physical = data.nominal, data.physical
    tau = data.criterion("physical", "tau_R")["value"]
    rate = math.degrees(physical.authority_rad_s2 * physical.roll_time_constant_s)
    held = data.physical_holds[1.0]["p_deg_s"].to_numpy()
    steady = float(np.median(held[len(held) // 2 :]))  # as the dynamics figure marks it
    ixx = physical.nominal_moment_Nm / physical.authority_rad_s2  # M / a
    perf = data.criterion("physical", "roll_performance")
    perf_paper = data.criterion("paper", "roll_performance")
    bank = milspec.roll_performance(
        data.options.flight_class, data.options.categories[0], data.options.speed_range
    ).bank_change_deg
    return (
        Section("Beyond the paper: physical dynamics", key="physical", part="beyond")
        .p(
            "The paper's dynamics leave out the wing's own roll damping. The physical dynamics "
            "cut the wing into 24 strips, each seeing alpha + p y / U through the same C_z "
            "tables, with each plasma bank on its own strips and a first-order plasma lag of "
            f"{physical.case.lag_s:g} s (2 c / U, an assumption). At alpha = 12 deg the damping "
            f"is L_p = {-ixx / physical.roll_time_constant_s:.1f} N m s/rad (strip theory, "
            f"C_l_p = -a/6), and it balances the full plasma moment "
            f"({physical.nominal_moment_Nm:.2f} N m) at a steady rate of only "
            f"{steady:.2f} deg/s under the held command (a tau with the plasma-off damping: "
            f"{rate:.2f} deg/s; the bank's own lift increment damps a little more). The 10 deg "
            f"roll takes {physical.metrics.arrival_time_s:.2f} s, "
            f"against {paper.metrics.arrival_time_s:.2f} s with the paper's dynamics."
        )
        .figure(
            data.add_figure(
                "dynamics",
                lambda: plot_dynamics(
                    paper, physical, data.physical_holds, tau if tau is not None else math.inf
                ),
            ),
            "Left: the nominal roll under both dynamics. Right: the held full command "
            "under the physical ones, its first seconds (the whole hold in the inset).",
        )
        .p(
            lambda sections: (
                f"MIL-F-8785C ({section_ref(sections, 'milspec')}): tau_R now "
                f"exists ({_fmt(tau, 4)}, {_level(data.criterion('physical', 'tau_R')['level'])}), "
                f"but roll performance - a {bank:g} deg bank change - takes {_fmt(perf['value'])} "
                f"({_level(perf['level'])}). The paper's model has no roll mode at all and makes the "
                f"same bank change in {_fmt(perf_paper['value'])}."
            )
        )
    )


def laws_section(data: ReportData) -> Section:
    result = data.results["laws"]
    table = data.tables["laws"]
    attached = table[table["minimum_time_s"].notna() & (table["alpha_deg"] <= 14.0)]
    # Past stall the roll mode fades and diverges: overshoots of a thousand per cent there say
    # only that no law can hold a stalled wing, and would hide every other row's maximum.
    stall_deg = stall_alpha_deg(model_data.CZ_OFF, result.study.wing)
    stalled = table[table["alpha_deg"] > stall_deg]
    summary = (
        table[table["alpha_deg"] <= stall_deg]
        .groupby(["law", "plasma_lag_s"], sort=False)
        .agg(
            runs=("arrival_time_s", "size"),
            arrival_over_min_max=("arrival_over_minimum", "max"),
            overshoot_max_pct=("overshoot_pct", "max"),
            switch_rate_after_max_hz=("switch_rate_after_arrival_hz", "max"),
            error_after_max_deg=("error_after_arrival_deg", "max"),
        )
        .reset_index()
    )

    def worst(law: str, column: str, rows=attached, lag_zero: bool = True) -> float:
        lagless = rows["plasma_lag_s"] == 0.0
        part = rows[(rows["law"] == law) & (lagless if lag_zero else ~lagless)]
        return float(part[column].max()) if len(part) else math.nan

    negative = sorted(a for a, tau in result.roll_time_constant_s.items() if tau < 0)
    diverging = ", ".join(f"{a:g}" for a in negative) + " deg" if negative else "no alpha flown"
    overshoots = (
        stalled.groupby("alpha_deg")["overshoot_pct"].max()
        if len(stalled)
        else pd.Series(dtype=float)
    )
    overshoot_text = ", ".join(f"{v:.0f} % at {a:g} deg" for a, v in overshoots.items())
    fast = table[table["arrival_over_minimum"] < 1.0]
    fast_text = (
        f"Ratios below 1 ({len(fast)} runs, down to "
        f"{fast['arrival_over_minimum'].min():.3f} at alpha = "
        f"{', '.join(f'{a:g}' for a in sorted(set(fast['alpha_deg'])))} deg) do not "
        "beat the minimum: arrival is the entry into the 0.1 % band, which a wing still "
        "rolling reaches before a rest-to-rest manoeuvre stops on the target, and T_min "
        "is the one-switch bang-bang of the plant without lag (for the lagged runs a "
        "reference, not a bound)."
        if len(fast)
        else ""
    )
    return (
        Section("Beyond the paper: laws that know the damping", part="beyond")
        .p(
            "Each law against the minimum time T_min of the plant it flies, found numerically "
            "on JSBSim (bang-bang with one switch, the switch time by a root finder; checked "
            "against scipy on the same strip model in the tests), which is longer than the "
            "linear damped roll's closed form (laws.csv, column minimum_time_linear_s) because "
            "the plasma strips of the rising wing lose angle of attack as it rolls. With the "
            "lag at zero - the laws' own model - the damped time-optimal law arrives at up to "
            f"{worst('damped', 'arrival_over_minimum'):.3f} times T_min for alpha up to 14 "
            f"deg, the paper's law at up to {worst('paper', 'arrival_over_minimum'):.3f} "
            "times; but the paper's law "
            "then chatters at the target, up to "
            f"{worst('paper', 'switch_rate_after_arrival_hz', table):.0f} switches per second. "
            "The hold law (band 0.05 deg) stops that: at most "
            f"{worst('hold', 'switch_rate_after_arrival_hz'):.1f} switches per second after "
            f"arrival, error within {worst('hold', 'error_after_arrival_deg'):.3f} deg. With "
            "the plasma lag the laws overshoot their own model and limit-cycle: the hold law "
            "then switches up to "
            f"{worst('hold', 'switch_rate_after_arrival_hz', lag_zero=False):.0f}"
            " times per second with errors up to "
            f"{worst('hold', 'error_after_arrival_deg', lag_zero=False):.2f} deg, and no law "
            "knows the lag. Near and beyond stall the lift slope falls and turns negative: the "
            "roll damping fades, then the roll mode diverges (the stalled wing autorotates; "
            f"tau < 0 at alpha = {diverging}) and no linear minimum time exists"
            + (f"; the largest overshoot there is {overshoot_text}" if overshoot_text else "")
            + "."
        )
        .p(fast_text)
        .figure(
            data.add_figure("laws", lambda: study_plots.plot_laws(result)),
            "Top: arrival over the plant's minimum time (green: within 2 %). Bottom: switches"
            " per second from 0.5 s after arrival (red dotted: 2 per second, holding "
            "rather than chattering). Solid: lag 0; dashed: the physical lag.",
        )
        .table(summary)
        .p(
            f"One row per law and lag over the {len(table) - len(stalled)} runs at or below the "
            f"plasma-off stall ({stall_deg:g} deg)"
            + (
                f"; the {len(stalled)} stalled runs (alpha = "
                f"{', '.join(f'{a:g}' for a in sorted(set(stalled['alpha_deg'])))} deg) are left "
                "out of these maxima (their overshoots are above)"
                if len(stalled)
                else ""
            )
            + f". Every run, {len(table)} in all, is in laws.csv."
        )
    )


def _beyond(section: Section) -> Section:
    """A section another module builds, marked as going beyond the paper (the summary counts it)."""
    section.part = "beyond"
    return section


def model_choices(data: ReportData) -> Section:
    """Issue 11's section (its own module): airspeed scaling and the AR-10 reading, flown."""
    from plasma_fcs.report import model_choices as choices

    flown: dict = {}

    def table(name: str):
        # both tables' rows in one map over the report's workers (issue 22), flown at the first
        # table not kept (a resume that kept both flies nothing)
        if not flown:
            flown.update(zip(("airspeed", "wing"), choices.both_tables(data.options.execution)))
        return flown[name]

    return _beyond(
        choices.model_choices_section(
            data.kept("model_choices_airspeed", lambda: table("airspeed")),
            data.kept("model_choices_wing", lambda: table("wing")),
        )
    )


def envelope(data: ReportData) -> Section:
    """Issue 14's section (its own module): the physical envelope and the sizing table, flown
    through the campaign in the report's working folder."""
    from plasma_fcs.report import envelope as report_envelope

    options = data.options
    part = report_envelope.build(
        data.out_dir / "studies" / "envelope",
        options.flight_class,
        options.categories[0],
        options.speed_range,
        options.execution,
        criteria=options.criteria,
        reference_span_m=options.reference_span_m,
    )
    for name, figure in part.figures.items():
        data.add_figure(name, figure)
    for name, frame in part.tables.items():
        data.add_table(name, frame)
    return _beyond(part.section)


def sampled_laws(data: ReportData) -> Section:
    """Issue 9's section (its own module): every law on the same cases, with table and figure."""
    from plasma_fcs.report import laws as report_laws

    result = data.results["scenarios"]
    data.add_table("scenarios", report_laws.table(result))
    data.add_figure("scenarios", lambda: report_laws.plot(result))
    return _beyond(report_laws.section(result, fly=data.simulate))


def free_flight(data: ReportData) -> Section:
    """Issue 12's section (its own module): the plasma UAV's trim envelope, modes and Levels, and
    its held roll against the rig's."""
    from plasma_fcs.report.free_flight import free_flight_report

    part = free_flight_report(
        data.options.flight_class,
        data.options.categories,
        data.memo,
        speed_range=data.options.speed_range,
    )
    for name, figure in part.figures.items():
        data.add_figure(name, figure)
    for name, frame in part.tables.items():
        data.add_table(name, frame)
    data.summary.setdefault("free_flight", {}).update(part.summary)
    return _beyond(part.section)


def free_flight_gusts(data: ReportData) -> Section:
    """Issue 13's section (its own module): plasma alone against MIL-F-8785C turbulence, flown
    through the campaign in the report's working folder."""
    from plasma_fcs.report.gusts import gust_report

    options = data.options
    part = gust_report(
        data.out_dir / "studies" / "gusts",
        options.execution,
        options.gust_seeds,
        full=options.full,
    )
    for name, figure in part.figures.items():
        data.add_figure(name, figure)
    for name, frame in part.tables.items():
        data.add_table(name, frame)
    data.summary.setdefault("free_flight", {})["turbulence"] = part.summary
    return _beyond(part.section)


def assumptions_section(data: ReportData) -> Section:
    k = model_data.constant(model_data.STRIP_K)
    factor = model_data.constant(model_data.CALIBRATION)
    return Section("Assumptions").items(_assumptions(k, factor))


#: What some of the report's CSV tables hold; every table written is listed, described or not.
FILE_NOTES = {
    "milspec": "the long form of the MIL-F-8785C table, with reasons and margins",
    "metrics": "every run's metrics, all studies",
    "laws": "every run of the law comparison",
}


def files_section(data: ReportData) -> Section:
    """Every CSV the report writes (`ReportData.tables`, the files written beside the page: this
    section is built last of the sections that fly; the cost table, measured after it, is named
    here too), the figures and the study folders."""
    tables = [
        f"{name}.csv" + (f": {FILE_NOTES[name]}" if name in FILE_NOTES else "")
        for name in data.tables
        if f"{name}.csv" != COST_FILE
    ]
    tables.append(f"{COST_FILE}: what this report cost, stage by stage (its last section)")
    return Section("Files").items(
        [
            *tables,
            f"figures/*.png: the {len(data.figures)} figures",
            "studies/*/: the finished runs of each study "
            "(plasma-fcs report --resume continues an interrupted report)",
        ]
    )


#: The report's sections, in order. ``build_report(..., extra_sections=...)`` inserts more
#: before `assumptions_section`.
SECTION_BUILDERS: list[SectionBuilder] = [
    summary_section,
    about_section,
    claims_section,
    milspec_section,
    tau_section,
    model_section,
    nominal_section,
    montecarlo_section,
    sweep_section,
    disturbance_section,
    series_section,
    physical_section,
    laws_section,
    sampled_laws,
    model_choices,
    envelope,
    free_flight,
    free_flight_gusts,
    assumptions_section,
    files_section,
]


def _assumptions(k: float, factor: float) -> list[str]:
    return [
        "The paper's C_z and C_lp (here ΔC_l,plasma) figures are lost. The C_z tables (plasma "
        "off and on) are smooth "
        "reconstructions that hold every number the paper states: C_z(12 deg) = 0.705 off and 0.73 "
        "on, nearly linear below stall, stall at 17 deg off and 20 deg on (3 deg later), the "
        "increment largest near 20 deg. Above stall they blend into a fit to measured NACA 0015 "
        "section data (Sheldahl and Klimas, 1981).",
        "The tunnel model (0.9 m span, aspect ratio 3) coefficients are used unchanged for the 3 m "
        "simulation wing (aspect ratio 10); the paper converted them in a way it does not describe.",
        f"Each plasma bank is assumed to span 0.75 m centred on its semi-span; strip theory then "
        f"gives ΔC_l,plasma = {k:.4f} dC_z. That moment is {1 / factor:.2f} of what the paper's "
        f"1.5 s needs, so the shipped table is strip theory times {factor:.4f}, calibrated to R1.",
        "Paper dynamics: the plasma moment is the only roll moment (no aerodynamic roll damping), "
        "the angle of attack stays constant while rolling, pitch and yaw are held.",
        "The law runs once per 1 ms JSBSim step and acts one step late (a sampled controller with "
        "a one-sample delay); the JSBSim-system version of the law does the same: the same "
        "switches, phi to 1e-12 rad.",
        "Plasma power: 180 W per bank while on (the paper's 22 kV, 180 W, 4.7 kHz); the paper's "
        "law never switches both banks off, so it chatters at the target and the energy grows "
        "with the run length.",
        "Monte Carlo: the true moment is drawn uniformly in [0.8, 1.2] x nominal, once per run; "
        "disturbances multiply it by 1 + 0.2 sin(2 pi f t) from t = 0. The law always assumes "
        "the nominal moment.",
    ]
