"""The report's sections on the paper's own studies: claims R1-R5, MIL-F-8785C, tau_R, the model, the nominal roll, Monte Carlo, sweeps, disturbances and the command series."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from plasma_fcs.grading.metrics import ARRIVAL_BAND
from plasma_fcs.plot import studies as study_plots
from plasma_fcs.plot.model import plot_hold, plot_model
from plasma_fcs.plot.runs import PLASMA_COEFFICIENT, plot_nominal
from plasma_fcs.report.render import Section, section_ref
from plasma_fcs.report.tables import (
    NEAR_LIMIT_PCT,
    PHYSICAL_HOLD_S,
    SERIES_COMMANDS,
    milspec_pivot,
)
from plasma_fcs.vehicles import model_data

__all__ = [
    "claims_section",
    "disturbance_section",
    "milspec_section",
    "model_section",
    "montecarlo_section",
    "nominal_section",
    "series_section",
    "sweep_section",
    "tau_section",
]

if TYPE_CHECKING:
    from plasma_fcs.report.data import ReportData


def _worst(data: ReportData, dynamics: str) -> tuple[str, list[dict]]:
    """The worst MIL-F-8785C Level over tau_R, roll performance and oscillation, and its rows."""
    table = data.milspec
    rows = table[
        (table["dynamics"] == dynamics)
        & (table["criterion"] != "paper_t63")
        & (table["level"] != "-")
    ]
    order = {"1": 1, "2": 2, "3": 3, "beyond 3": 4}
    worst = max(rows["level"], key=order.get)
    return worst, [r for r in rows.to_dict(orient="records") if r["level"] == worst]


def _answer(worst: str) -> str:
    return {
        "1": "yes, Level 1 throughout",
        "2": "adequately, at Level 2",
        "3": "only at Level 3 (controllable, not adequate)",
    }.get(worst, "no")


def _level(level: str) -> str:
    """A Level label for a sentence: "Level 2", "beyond Level 3", "not evaluated"."""
    return {"beyond 3": "beyond Level 3", "-": "not evaluated"}.get(level, f"Level {level}")


def _fmt(value, digits: int = 3, unit: str = " s") -> str:
    return (
        "-"
        if value is None or (isinstance(value, float) and math.isnan(value))
        else (f"{value:.{digits}g}{unit}")
    )


def claims_section(data: ReportData) -> Section:
    m = data.nominal.metrics
    track = data.tables["tracking"]
    reached = track[track["reached"].astype(bool)]
    negative = reached[reached["delay_s"] < 0]
    section = (
        Section("The paper's claims, R1-R5", key="claims")
        .table(data.claims)
        .p(
            "R4's phase-line change is the largest distance between the perturbed and nominal "
            "phase lines in the plane (phi / commanded change, p / nominal peak rate); the paper "
            "gives no measure. R5's tracking delay is the time, beyond the time-optimal response "
            f"from the same state, that the wing takes to come within {100 * ARRIVAL_BAND:g} % of "
            "each command; a command replaced before it is reached is 'superseded'. Under the "
            "classical reading (time to half the step) larger steps exceed 0.5 s: see tracking.csv, "
            "column t50_s."
        )
    )
    section.p(
        f"Faster than T*? R1's arrival ({m.arrival_time_s:.3f} s) comes before T* = "
        f"{data.nominal.minimum_time_s:.3f} s, and {len(negative)} of {len(reached)} tracking "
        "delays are negative. Neither beats the minimum time. T* is the time to stop exactly on "
        f"the target; arrival is the first entry into the +-{100 * ARRIVAL_BAND:g} % band, and "
        "the ideal response time of a delay is the time-optimal trajectory's entry into that "
        "band, decelerating to rest. The sampled law brakes one 1 ms step late, so the wing "
        f"enters the band still rolling faster (and overshoots a little, {m.overshoot_pct:.3f} % "
        "in R1) - earlier than a trajectory that stops exactly on the target. In the perturbed "
        "series the true moment is also above nominal half of the time, while the time-optimal "
        "reference assumes the nominal moment."
    )
    return section


def milspec_section(data: ReportData) -> Section:
    pivot, notes = milspec_pivot(data.milspec, data.options)
    flagged = int(
        pivot.apply(lambda r: "[!]" in r["paper dynamics"] + r["physical dynamics"], axis=1).sum()
    )
    section = (
        Section(f"MIL-F-8785C roll criteria, Class {data.options.flight_class}", key="milspec")
        .table(pivot)
        .notes(notes)
    )
    section.p(
        lambda sections: (
            "Each cell: the Level the value earns, and the value. paper_t63 is the "
            "paper's figure of merit (closed-loop bank angle to 63.2 % of the command) and is "
            "compared, as the paper does, with the 10 s Level 3 bound of Table VII only: 'within the "
            "bound' is all it can say, not a poor rating. tau_R is the specification's roll-mode time "
            f"constant ({section_ref(sections, 'tau')}). Roll performance is the time to the table's bank-angle change under a held full "
            "command from wings level, the worse of left and right. [!] marks a value within "
            f"{NEAR_LIMIT_PCT:g} % of a Level limit ({flagged} here): one change in the model could "
            "move it across. The long table with every reason is milspec.csv."
        )
    )
    return section.figure(
        data.add_figure("hold", lambda: plot_hold(data.holds)),
        "Held full commands from wings level (paper dynamics): the MIL-F-8785C step input.",
    )


def tau_section(data: ReportData) -> Section:
    checks = data.cross_checks
    fit, no_lag, linear, closed, short = checks["tau_R_s"].tolist()
    per_mille = None if None in (short, fit) else 1000 * (short / fit - 1)
    return (
        Section("Roll-mode time constant tau_R", key="tau")
        .verdict(
            f"tau_R = {_fmt(fit, 4)} (physical dynamics): the fit below, the value "
            "every table and figure of this report uses."
        )
        .table(checks)
        .p(
            f"The plasma lag adds {_fmt(fit - no_lag, 2) if None not in (fit, no_lag) else '-'}"
            f" to the fitted time constant; with the lag at 0 the fit "
            f"({_fmt(no_lag, 4)}) is below the plasma-off value ({_fmt(linear, 4)}) "
            "because the bank's own lift increment adds damping. The linearisation and the "
            f"closed form agree ({_fmt(linear, 4)} and {_fmt(closed, 4)}). plasma-fcs check "
            "on a closed-loop history fits that history's first held segment only, and reads "
            f"{_fmt(short, 4)} on the nominal roll "
            f"({_fmt(per_mille, 2, ' per mille')}"
            f" off); the {PHYSICAL_HOLD_S:g} s held command here is the specification's "
            "input."
        )
    )


def model_section(data: ReportData) -> Section:
    k = model_data.constant(model_data.STRIP_K)
    factor = model_data.constant(model_data.CALIBRATION)
    return (
        Section("The model's tables", part="paper")
        .figure(
            data.add_figure("model", plot_model),
            f"C_z plasma off/on and {PLASMA_COEFFICIENT} as the model uses them; red squares: the "
            "paper's stated points; dotted: the stall angles.",
        )
        .p(
            f"{PLASMA_COEFFICIENT} = k dC_z with the strip-theory k = {k:.4f}, times the calibration "
            f"factor {factor:.4f} that makes the nominal case reach 10 deg in T* = 1.5 s."
        )
    )


def nominal_section(data: ReportData) -> Section:
    m = data.nominal.metrics
    return Section("Nominal roll", part="paper").figure(
        data.add_figure("nominal", lambda: plot_nominal(data.nominal)),
        f"0 -> 10 deg at alpha = 12 deg: t63 = {m.t63_s:.3f} s, arrival {m.arrival_time_s:.3f} "
        f"s, overshoot {m.overshoot_pct:.2f} %, {m.switches} switches. Left: bank angle, the "
        "plasma command u (bang-bang: +1 left bank, -1 right bank, chattering at the target) and "
        "the roll rate; right: the phase portrait and the paper's on-off switching curve.",
    )


def montecarlo_section(data: ReportData) -> Section:
    result = data.results["montecarlo"]
    return (
        Section("Monte Carlo (Fig. MC1)", part="paper")
        .figure(
            data.add_figure("montecarlo", lambda: study_plots.plot_montecarlo(result)),
            f"Every run's phi(t) and phase line ({result.study.runs} random runs and the nominal "
            "one); the law assumes the nominal moment.",
        )
        .table(result.summary())
    )


def sweep_section(data: ReportData) -> Section:
    table = data.tables["sweep"]
    shown = table[
        [
            "alpha_deg",
            "target_deg",
            "runs",
            "t63_nominal_s",
            "t63_mean_s",
            "t63_min_s",
            "t63_max_s",
            "below_level3",
        ]
    ]
    return (
        Section("t63 against target and angle of attack (Fig. MC2)", part="paper")
        .figure(
            data.add_figure("sweep", lambda: study_plots.plot_sweep(data.results["sweep"])),
            "Mean with min-max and +-1 std over the Monte Carlo runs; red dashed: the 10 s Level 3 "
            "bound the paper quotes.",
        )
        .table(shown)
        .p("Percentiles and standard deviations: sweep.csv.")
    )


def disturbance_section(data: ReportData) -> Section:
    result = data.results["disturbance"]
    return (
        Section("Sinusoidal disturbances, 1 Hz and 30 Hz", part="paper")
        .figure(
            data.add_figure("disturbance", lambda: study_plots.plot_disturbance(result)),
            f"Plasma moment (its {1000 * study_plots.MOMENT_WINDOW_S:g} ms window average; the raw "
            "bang-bang moment faint behind), "
            "phi(t) and phase line, with the moment varied as 1 + 0.2 sin(2 pi f t) from t = 0.",
        )
        .table(data.tables["disturbance"])
    )


def series_section(data: ReportData) -> Section:
    table = data.tables["tracking"]
    shown = table[
        [
            "run",
            "command_time_s",
            "target_deg",
            "reached",
            "arrival_time_s",
            "response_time_s",
            "ideal_response_time_s",
            "delay_s",
            "t50_s",
        ]
    ]
    return (
        Section("A series of roll commands (Fig. TVphi)", part="paper")
        .figure(
            data.add_figure("series", lambda: study_plots.plot_series(data.results["series"])),
            f"Commands {SERIES_COMMANDS} (s:deg), nominal and with 20 % at 1 Hz.",
        )
        .table(shown)
        .p(
            lambda sections: (
                "delay_s is response time minus the time-optimal (ideal) response "
                "time from the same state with the nominal moment. Negative: the wing entered the "
                "arrival band still rolling, ahead of the time-optimal trajectory that stops on the "
                "target, and in the perturbed run with more than the nominal moment part of the time "
                f"({section_ref(sections, 'claims')})."
            )
        )
    )
