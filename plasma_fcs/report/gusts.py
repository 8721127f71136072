"""The report's "free flight in turbulence" section (issue 13).

`gust_report` flies a `plasma_fcs.studies.gusts.GustStudy` through the campaign machinery and returns
the section as a `plasma_fcs.report.free_flight.FreeFlightReport` (sections, tables, figure
writers, summary); `with_gusts` appends it to the free-flight section's, the one hook in
`plasma_fcs.report.build`. Plotting takes results only: nothing here flies beside the study.
"""

from __future__ import annotations

from functools import partial
from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.patches import Patch

from plasma_fcs.execution.campaign import Execution
from plasma_fcs.report.render import Section
from plasma_fcs.runs.gusts import HOLD_PEAK_DEG, HOLD_RMS_DEG, LEAD_IN_S
from plasma_fcs.runs.turbulence import LEVELS
from plasma_fcs.studies.gusts import GustResult, GustStudy, run_gust_study, study_levels, verdict
from plasma_fcs.studies.sizes import DEFAULT_GUST_SEEDS

#: Gust fields per point in the report by default (the study command defaults to 10; the report
#: flies the whole paper besides): `plasma_fcs.studies.sizes` says why, ``--gust-seeds`` and
#: ``--full`` change it.
REPORT_SEEDS = DEFAULT_GUST_SEEDS


def _plot_distributions(result: GustResult) -> Figure:
    runs = result.runs[result.runs["label"].str.startswith("hold")]
    law = result.study.law
    targets = sorted(set(runs["target_deg"]))
    fig = Figure(figsize=(12, 4), layout="tight")  # laid out when drawn
    axes = fig.subplots(1, len(targets) + 1)
    levels = list(dict.fromkeys(runs["turbulence"]))
    controls = ((law, "tab:blue", "plasma"), ("none", "tab:grey", "no roll control"))
    for ax, target in zip(axes, targets):
        # one tick per intensity under its pair of boxes (plasma, none), told apart by colour:
        # a label per box collides on a panel a third of the figure wide
        data, positions, colours = [], [], []
        for i, level in enumerate(levels):
            for j, (control, colour, _) in enumerate(controls):
                rows = runs[
                    (runs["turbulence"] == level)
                    & (runs["target_deg"] == target)
                    & (runs["control"] == control)
                ]
                data.append(rows["rms_error_deg"].to_numpy())
                positions.append(3 * i + 1 + j)
                colours.append(colour)
        box = ax.boxplot(data, positions=positions, widths=0.8, patch_artist=True)
        for patch, colour in zip(box["boxes"], colours):
            patch.set_facecolor(colour)
        ax.set_xticks([3 * i + 1.5 for i in range(len(levels))], levels, fontsize=8)
        ax.set_xlim(0, 3 * len(levels))
        ax.axhline(HOLD_RMS_DEG, color="tab:red", ls="--", lw=1, label="RMS limit 2 deg")
        ax.set_yscale("log")
        ax.set_ylabel("RMS bank error over the window, deg")
        ax.set_title(f"bank hold at {target:g} deg")
        handles = [Patch(facecolor=colour, label=name) for _, colour, name in controls]
        ax.legend(handles=[*handles, *ax.get_legend_handles_labels()[0]], fontsize=7)
    ax = axes[-1]
    limit = result.runs[result.runs["label"] == "limit"]
    for seed, rows in limit.groupby("seed"):
        rows = rows.sort_values("w20_kt")
        ax.plot(rows["w20_kt"], rows["rms_error_deg"], "o-", ms=3, lw=1, label=f"seed {seed}")
    ax.axhline(HOLD_RMS_DEG, color="tab:red", ls="--", lw=1)
    ax.axvline(LEVELS["light"][0], color="k", ls=":", lw=1)
    ax.text(LEVELS["light"][0], ax.get_ylim()[0], " light", fontsize=7, va="bottom")
    ax.set_xlabel("wind speed at 20 ft, kt")
    ax.set_ylabel("RMS bank error, deg (wings level, plasma)")
    ax.set_yscale("log")
    ax.set_title("the intensity limit")
    ax.legend(fontsize=6)
    return fig


def representative_runs(result: GustResult) -> tuple[int, int]:
    """Indices of the time-history figure's two runs: light turbulence, wings level, the study's
    first seed, with the law and with the plasma off."""
    runs = result.runs
    pick = runs[
        (runs["label"] == "hold 0")
        & (runs["turbulence"] == "light")
        & (runs["seed"] == result.study.seed)
    ]
    law = int(pick[pick["control"] == result.study.law]["index"].iloc[0])
    off = int(pick[pick["control"] == "none"]["index"].iloc[0])
    return law, off


def _plot_history(result: GustResult) -> Figure:
    law_index, off_index = representative_runs(result)
    law, off = result.history_of(law_index), result.history_of(off_index)
    fig = Figure(figsize=(8, 7), layout="tight")  # laid out when drawn
    a, b, c = fig.subplots(3, 1, sharex=True)
    a.plot(off["time_s"], off["phi_deg"], color="tab:grey", label="no roll control")
    a.plot(law["time_s"], law["phi_deg"], color="tab:blue", label=f"plasma, {result.study.law} law")
    for y in (-HOLD_PEAK_DEG, HOLD_PEAK_DEG):
        a.axhline(y, color="tab:red", ls="--", lw=1)
    a.axvline(LEAD_IN_S, color="k", ls=":", lw=1)
    a.set_ylabel("bank angle, deg")
    a.legend(fontsize=8)
    b.plot(law["time_s"], law["u"], color="tab:blue", lw=0.5)
    b.set_ylabel("plasma command")
    c.plot(off["time_s"], off["beta_deg"], color="tab:grey", lw=1)
    c.plot(law["time_s"], law["beta_deg"], color="tab:blue", lw=1)
    c.set_ylabel("sideslip, deg")
    c.set_xlabel("time, s (statistics from the dotted line)")
    return fig


def gust_section(result: GustResult) -> Section:
    """The section's text, tables and figure references, from a study's result."""
    study, limit = result.study, result.limit
    holds = result.holds.copy()
    columns = [
        "turbulence",
        "w20_kt",
        "target_deg",
        "control",
        "seeds",
        "rms_error_median_deg",
        "rms_error_p10_deg",
        "rms_error_p90_deg",
        "peak_error_max_deg",
        "duty_mean",
        "plasma_energy_mean_J",
        "switches_per_s_mean",
        "hold_fraction",
        "rms_beta_mean_deg",
    ]
    series = result.runs[result.runs["label"] == "series"]
    per_seed = ", ".join(f"{v:g}" for v in limit["per_seed_kt"].values())
    section = (
        Section("Free flight in turbulence: bank control by plasma alone")
        .p(verdict(result))
        .p(
            f"Each run flies the trimmed UAV at {study.airspeed_m_s:g} m/s and 100 m over terrain at "
            "0 ft in JSBSim's own MIL-F-8785C turbulence (FGWinds, turb-type 3: the MIL-STD-1797A "
            "discrete Dryden form; intensity from the wind speed at 20 ft, W20 = 15, 30, 45 kt for "
            "light, moderate, severe, MIL-F-8785C Fig. 11), a "
            f"{LEAD_IN_S:g} s lead-in and then a {study.window_s:g} s window in which the bank error "
            "is measured. Pitch attitude is held by the elevator and airspeed by the throttle, both "
            "JSBSim systems (aircraft/plasma_uav/Systems/uav_autopilot.xml, gains and design in "
            f"the file); the rudder coordinates the turn ({'on' if study.coordination else 'off'}). "
            f"The bank is the plasma's alone, commanded by the {study.law} law from Python, one "
            "evaluation per JSBSim step, with the free-flight roll mode as its model (the UAV's "
            "nominal M / I_x at trim and tau_R of its linearisation); 'none' is the same flight "
            "with the plasma off. Seed k is the same gust field for every point, with and without "
            f"plasma ({study.seeds} seeds)."
        )
        .table(holds[columns + (["fields_decided"] if holds["fields_decided"].any() else [])])
        .p(_climb_words(result))
        .figure(
            "figures/gust_distributions.png",
            "Left and middle: RMS bank error over the window against intensity, plasma (blue) and "
            "no roll control (grey), wings level and in the bank hold, over the seeds. Right: RMS "
            "bank error of the wings-level hold with plasma against the wind speed at 20 ft, one "
            "line per seed through the grid values its search flew; the intensity limit is "
            "where it crosses 2 deg (or the peak 5 deg).",
        )
        .p(
            f"Intensity limit of plasma alone (wings level, |error| <= {HOLD_PEAK_DEG:g} deg and RMS "
            f"<= {HOLD_RMS_DEG:g} deg for {study.window_s:g} s): median {limit['median_kt']:g} kt "
            f"W20, range {limit.get('min_kt', np.nan):g}-{limit.get('max_kt', np.nan):g} kt over "
            f"{limit.get('seeds', 0)} seeds (per seed: {per_seed}), on the grid "
            f"{', '.join(f'{w:g}' for w in study.limit_grid_kt)} kt. Light turbulence is "
            f"{LEVELS['light'][0]:g} kt."
        )
        .figure(
            "figures/gust_history.png",
            "A representative run: light turbulence, wings level, the first seed; bank angle with "
            "and without plasma (the +-5 deg band dashed), the plasma command, and the sideslip.",
        )
        .p(
            f"Command series in gusts (R5 in free flight, {study.series_level} turbulence, commands "
            f"{study.series} from the window's start): median RMS tracking error "
            f"{series['rms_error_deg'].median():.2f} deg, largest error "
            f"{series['peak_error_deg'].max():.2f} deg over {len(series)} seeds; the paper's 10 deg "
            "series seconds apart is out of reach in free flight, where full plasma rolls the UAV "
            "at about 2 deg/s (a tau_R-limited steady rate a tau_R)."
        )
        .items(
            [
                "Why: the plasma's moment (0.55 N m at trim) is smaller than the gusts'. The roll "
                "gust alone (JSBSim's sigma_p = 4.8 deg/s RMS at light intensity, 100 m; statistics "
                "test) acts through the roll damping, whose derivative is L_p = I_x / tau_R = "
                "4.06 / 0.185 = 22 N m s/rad: an RMS gust moment of about 1.8 N m, three times the "
                "plasma's full moment; the lateral gust acts through the dihedral "
                "effect (C_l_beta) on top. In a coordinated turn at 20 deg of bank the body yaw rate "
                "is r = g tan(phi) cos(phi) cos(theta) / V = 0.22 rad/s, and its roll moment "
                "qbar S b C_l_r r b / 2V (C_l_r = 0.129, AVL, plasma_uav.xml) is 1.06 N m, more "
                "than the plasma's 0.55 N m: with the turn "
                "coordinator on, the 20 deg bank is not held even in still air (the UAV overbanks); "
                "uncoordinated, the sideslip's dihedral moment balances it.",
                "JSBSim's departures from MIL-F-8785C (plasma_fcs/runs/turbulence.py): the model is "
                "evaluated at the altitude above sea level (here equal to the height above ground, "
                "the terrain being at 0 ft); the roll gust uses MIL-STD-1797A's 1.9 sigma_w / "
                "sqrt(L_w b), 11 % above the integral of 8785C's Phi_p at this height and span; the "
                "v and w filters are first-order stand-ins for the second-order Dryden spectra "
                "(variance right, spectrum shape not); the u gust is along the mean wind's azimuth "
                "(north), so it turns with respect to the body in a turn.",
                "Assumptions: the lead-in is excluded (the gust filters start from rest); a bank "
                "hold starts banked, from the trim's alpha, theta and airspeed; energy is 180 W per "
                "bank while on; the plasma lag is the physical dynamics' 2 c / U; the inner loops' "
                "gains are stated in their XML and not tuned for plasma.",
            ]
        )
    )
    return section


def _climb_words(result: GustResult) -> str:
    """What the holds' and the limit's searches left unflown, and how to fly it ('' if none)."""
    study = result.study
    words = []
    if study.hold_search == "first_failure":
        flown = set(result.holds["turbulence"])
        skipped = [name for name in study_levels(study) if name not in flown]
        words.append(
            "Each gust field's holds climb the intensities, weakest first, with and without "
            "plasma, and stop after the first at which the law fails: that field's gusts at a "
            "stronger intensity are the same random numbers through the same filters, scaled up "
            "with W20, and its hold is counted as failing there"
            + (
                f" ({' and '.join(skipped)} turbulence not flown: every field had failed at a "
                "weaker intensity)."
                if skipped
                else "."
            )
            + (
                " A stronger intensity's error figures (and the share held with the plasma off) "
                "are over the fields flown there (fields_decided counts the others)."
                if result.holds["fields_decided"].any()
                else ""
            )
        )
    if study.limit_search == "bisection":
        words.append(
            "The intensity limit bisects the W20 grid, taking a field that holds at a W20 to "
            "hold at every weaker one (true of every field of the full-size runs)."
        )
    if words:
        words.append("`plasma-fcs report --full` flies every intensity and the whole W20 grid.")
    return " ".join(words)


def report_study(seeds: int = REPORT_SEEDS, full: bool = False) -> GustStudy:
    """The section's gust study: ``seeds`` fields per point. Each field's holds stop at the
    first intensity at which the law fails and its limit is found by bisecting the W20 grid
    (`plasma_fcs.runs.gust_searches`); ``full`` (the report's ``--full``) flies every level
    and the whole W20 grid."""
    if full:
        return GustStudy(seeds=seeds, limit_search="whole_grid", hold_search="every_level")
    return GustStudy(seeds=seeds, limit_search="bisection", hold_search="first_failure")


def gust_report(
    work_dir: Path,
    execution: Execution = Execution(),
    seeds: int = REPORT_SEEDS,
    study: GustStudy | None = None,
    full: bool = False,
):
    """Fly the section's gust study (``study``, default `report_study` of ``seeds`` and
    ``full``) in ``work_dir`` and return its content."""
    from plasma_fcs.report.free_flight import FreeFlightReport

    study = study if study is not None else report_study(seeds, full)
    result = run_gust_study(study, work_dir, execution)
    summary = {
        "verdict": verdict(result),
        "intensity_limit": result.limit,
        "holds": result.holds.replace({np.nan: None}).to_dict("records"),
    }
    return FreeFlightReport(
        section=gust_section(result),
        tables={"gust_holds": result.holds, "gust_runs": result.runs.drop(columns=["index"])},
        figures={  # built when drawn (`plasma_fcs.report.data.ReportData.add_figure`; issue 22)
            "gust_distributions": partial(_plot_distributions, result),
            "gust_history": partial(_plot_history, result),
        },
        summary=summary,
    )


__all__ = ["gust_report", "gust_section", "report_study", "representative_runs", "REPORT_SEEDS"]
