"""The paper's study figures, rebuilt from study results (no simulation here): Figs. MC1, MC2,
disturbance and TVphi, and the law comparison.

Each function returns a `matplotlib.figure.Figure` built without pyplot (no backend is selected,
no window opens); write it with ``fig.savefig(path)`` or `plasma_fcs.plot.runs.save_png`.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from matplotlib.figure import Figure

from plasma_fcs.grading.flying_qualities import PAPER_T63_BOUND_S as PAPER_LEVEL3_T63_S
from plasma_fcs.plot.runs import DPI, switching_curve_deg, window_mean  # noqa: F401 - DPI re-exported

__all__ = [
    "CHATTER_REFERENCE_HZ",
    "MOMENT_WINDOW_S",
    "plot_disturbance",
    "plot_laws",
    "plot_montecarlo",
    "plot_series",
    "plot_sweep",
    "StudyResult",
]

#: A study's result as the figures read it (`plasma_fcs.studies.results.StudyResult`): its
#: ``study``, ``metrics`` and ``histories`` (and the tables it derives). Figures never import the
#: studies, which draw with them.
StudyResult = Any

#: Window of the averaged plasma moment in the disturbance figure, s: five periods of the law's
#: 20 ms limit cycle at the target, short against the 1 Hz disturbance.
MOMENT_WINDOW_S = 0.1
#: The reference line of the law figure: a switch rate a plasma supply and an observer would
#: call "holding" rather than "chattering", switches/s.
CHATTER_REFERENCE_HZ = 2.0


def _phase_axes(ax, target_deg: float, authority_rad_s2: float, p_max_deg_s: float) -> None:
    rates = np.linspace(-1.15 * p_max_deg_s, 1.15 * p_max_deg_s, 201)
    ax.plot(
        switching_curve_deg(target_deg, authority_rad_s2, rates),
        rates,
        "k--",
        lw=1,
        label="switching curve (nominal)",
    )
    ax.set_xlabel("bank angle phi [deg]")
    ax.set_ylabel("roll rate p [deg/s]")
    ax.grid(alpha=0.3)


def plot_montecarlo(result: StudyResult) -> Figure:
    """Fig. MC1: every Monte Carlo phi(t) and phase line, the nominal run on top."""
    study = result.study
    fig = Figure(figsize=(11, 4.2), layout="constrained")
    ax_t, ax_ph = fig.subplots(1, 2)
    nominal = result.metrics[result.metrics["label"] == "nominal"]["index"].iloc[0]
    p_max = 1e-6
    for index, history in result.histories.groupby("index", sort=True):
        is_nominal = index == nominal
        style = (
            dict(color="k", lw=1.6, zorder=3, label="nominal")
            if is_nominal
            else dict(color="tab:blue", lw=0.5, alpha=0.35)
        )
        ax_t.plot(history["time_s"], history["phi_deg"], **style)
        ax_ph.plot(history["phi_deg"], history["p_deg_s"], **style)
        p_max = max(p_max, float(np.abs(history["p_deg_s"]).max()))
    ax_t.axhline(study.target_deg, color="grey", lw=0.8, ls=":")
    ax_t.set_xlabel("time [s]")
    ax_t.set_ylabel("bank angle phi [deg]")
    ax_t.set_title(
        f"Monte Carlo: {study.runs} runs, moment in [{1 - study.spread:g}, "
        f"{1 + study.spread:g}] x nominal"
    )
    ax_t.grid(alpha=0.3)
    ax_t.plot([], [], color="tab:blue", lw=0.8, label=f"{study.runs} random runs")
    ax_t.legend(loc="lower right")
    _phase_axes(ax_ph, study.target_deg, result.authority_rad_s2[study.alpha_deg], p_max)
    ax_ph.set_title("Phase lines")
    ax_ph.legend(loc="lower left")
    return fig


def plot_sweep(result: StudyResult) -> Figure:
    """Fig. MC2: t63 error bars against target (at one alpha) and against alpha (one target)."""
    study = result.study
    table = result.sweep_table()
    lines = [
        (
            table[table["alpha_deg"] == study.target_alpha_deg].sort_values("target_deg"),
            "target_deg",
            f"target bank angle [deg] (alpha = {study.target_alpha_deg:g} deg)",
        ),
        (
            table[table["target_deg"] == study.alpha_target_deg].sort_values("alpha_deg"),
            "alpha_deg",
            f"angle of attack [deg] (target = {study.alpha_target_deg:g} deg)",
        ),
    ]
    lines = [line for line, source in zip(lines, (study.targets_deg, study.alphas_deg)) if source]
    fig = Figure(figsize=(5.5 * len(lines), 4.6), layout="constrained")
    axes = fig.subplots(1, len(lines), squeeze=False)
    for ax, (rows, column, label) in zip(axes[0], lines):
        x = rows[column].to_numpy()
        mean = rows["t63_mean_s"].to_numpy()
        ax.errorbar(
            x,
            mean,
            yerr=[mean - rows["t63_min_s"], rows["t63_max_s"] - mean],
            fmt="o",
            ms=4,
            capsize=3,
            lw=1,
            label="Monte Carlo mean, min-max",
        )
        ax.errorbar(
            x,
            mean,
            yerr=rows["t63_std_s"].to_numpy(),
            fmt="none",
            lw=3,
            alpha=0.5,
            label="+- 1 std",
        )
        ax.plot(x, rows["t63_nominal_s"], "k.", ms=3, label="nominal")
        ax.axhline(
            PAPER_LEVEL3_T63_S, color="tab:red", ls="--", lw=1, label="MIL-F-8785C Level 3 (10 s)"
        )
        ax.set_yscale("log")
        ax.set_ylim(top=2 * PAPER_LEVEL3_T63_S)  # room for the 10 s line, none wasted
        ax.set_xlabel(label)
        ax.set_ylabel("t63: time to 63.2 % of the command [s]")
        ax.set_title("t63 against " + ("target" if column == "target_deg" else "angle of attack"))
        ax.grid(alpha=0.3, which="both")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=4, fontsize=8)  # off the data
    fig.suptitle(
        f"Paper's 'roll-mode time constant' (t63), {study.runs} runs per point, "
        f"spread {study.spread:g}"
    )
    return fig


def plot_disturbance(result: StudyResult) -> Figure:
    """The paper's disturbance figure: moment, phi(t) and phase line at each frequency.

    The moment chatters at the law's 1 ms step, so the moment panel shows its
    `MOMENT_WINDOW_S` window average (what the wing integrates), with the raw perturbed moment
    faint behind it.
    """
    study = result.study
    nominal = result.history_of(0)
    perturbed = result.metrics[result.metrics["label"] != "nominal"]
    fig = Figure(figsize=(13, 3.5 * len(perturbed)), layout="constrained")
    axes = fig.subplots(len(perturbed), 3, squeeze=False)
    authority = result.authority_rad_s2[study.alpha_deg]
    t_nom = nominal["time_s"].to_numpy()
    for row_axes, (_, row) in zip(axes, perturbed.iterrows()):
        history = result.history_of(int(row["index"]))
        t = history["time_s"].to_numpy()
        ax_m, ax_t, ax_ph = row_axes
        ax_m.plot(
            t,
            history["roll_moment_Nm"],
            color="tab:orange",
            lw=0.3,
            alpha=0.25,
            label=f"{row['label']}, raw",
        )
        ax_m.plot(
            t,
            window_mean(t, history["roll_moment_Nm"].to_numpy(), MOMENT_WINDOW_S),
            color="tab:orange",
            lw=1.2,
            label=f"{row['label']}, {1000 * MOMENT_WINDOW_S:g} ms mean",
        )
        ax_m.plot(
            t_nom,
            window_mean(t_nom, nominal["roll_moment_Nm"].to_numpy(), MOMENT_WINDOW_S),
            "k",
            lw=1.0,
            label=f"nominal, {1000 * MOMENT_WINDOW_S:g} ms mean",
        )
        ax_m.set_xlabel("time [s]")
        ax_m.set_ylabel("plasma roll moment [N m]")
        ax_m.set_title(f"Moment, +-{100 * study.amplitude:g} % at {row['sine_freq_hz']:g} Hz")
        ax_t.plot(t_nom, nominal["phi_deg"], "k", lw=1, label="nominal")
        ax_t.plot(t, history["phi_deg"], "tab:orange", lw=1, ls="--", label=row["label"])
        ax_t.axhline(study.target_deg, color="grey", lw=0.8, ls=":", label="target")
        ax_t.set_xlabel("time [s]")
        ax_t.set_ylabel("bank angle phi [deg]")
        ax_t.set_title(f"Bank angle, {row['sine_freq_hz']:g} Hz")
        ax_ph.plot(nominal["phi_deg"], nominal["p_deg_s"], "k", lw=1, label="nominal")
        ax_ph.plot(
            history["phi_deg"], history["p_deg_s"], "tab:orange", lw=1, ls="--", label=row["label"]
        )
        _phase_axes(ax_ph, study.target_deg, authority, float(np.abs(history["p_deg_s"]).max()))
        ax_ph.set_title(f"Phase line, {row['sine_freq_hz']:g} Hz")
        for ax in row_axes:
            ax.grid(alpha=0.3)
        ax_m.legend(loc="upper right", fontsize=7, framealpha=0.9)
        ax_t.legend(loc="lower right", fontsize=7)
        ax_ph.legend(loc="upper right", fontsize=7)
    return fig


def plot_series(result: StudyResult) -> Figure:
    """Fig. TVphi: the commands and the bank angle, nominal and perturbed."""
    fig = Figure(figsize=(10, 4.2), layout="constrained")
    ax = fig.subplots()
    nominal = result.history_of(0)
    ax.step(
        nominal["time_s"], nominal["target_deg"], where="post", color="grey", lw=1, label="command"
    )
    styles = (dict(color="k", ls="-"), dict(color="tab:orange", ls="--"))
    for (_, row), style in zip(result.metrics.iterrows(), styles):
        history = result.history_of(int(row["index"]))
        ax.plot(history["time_s"], history["phi_deg"], lw=1.2, label=row["label"], **style)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("bank angle phi [deg]")
    ax.set_title(f"Series of roll commands at alpha = {result.study.alpha_deg:g} deg")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    return fig


def plot_laws(result: StudyResult) -> Figure:
    """Law comparison on the physical dynamics: arrival over the plant's minimum time, and the
    switch rate after arrival, against target (one alpha) and against alpha (one target)."""
    study = result.study
    table = result.law_table()
    fig = Figure(figsize=(12, 8), layout="constrained")
    axes = fig.subplots(2, 2)
    lines = [
        (
            table[table["alpha_deg"] == study.target_alpha_deg],
            "target_deg",
            f"target [deg] (alpha = {study.target_alpha_deg:g} deg)",
            f"against target, alpha = {study.target_alpha_deg:g} deg",
        ),
        (
            table[table["target_deg"] == study.alpha_target_deg],
            "alpha_deg",
            f"angle of attack [deg] (target = {study.alpha_target_deg:g} deg)",
            f"against alpha, target = {study.alpha_target_deg:g} deg",
        ),
    ]
    for column, (rows, x, label, where) in enumerate(lines):
        for (law, lag), group in rows.groupby(["law", "plasma_lag_s"], sort=False):
            group = group.sort_values(x)
            style = "-" if lag == 0 else "--"
            name = f"{law} law, plasma lag {lag:g} s"
            axes[0, column].plot(
                group[x], group["arrival_over_minimum"], style, marker="o", ms=3, label=name
            )
            axes[1, column].plot(
                group[x], group["switch_rate_after_arrival_hz"], style, marker="o", ms=3, label=name
            )
        axes[0, column].axhspan(
            0.98, 1.02, color="tab:green", alpha=0.15, label="within 2 % of the minimum time"
        )
        axes[0, column].set_ylabel("arrival / plant's minimum time")
        axes[0, column].set_title(f"Arrival over the minimum time, {where}")
        axes[1, column].axhline(
            CHATTER_REFERENCE_HZ,
            color="tab:red",
            ls=":",
            lw=1,
            label=f"{CHATTER_REFERENCE_HZ:g} switches/s: holding, not chattering",
        )
        axes[1, column].set_yscale("symlog", linthresh=1.0)
        axes[1, column].set_ylim(bottom=0.0)
        axes[1, column].set_ylabel("switches per second after arrival")
        axes[1, column].set_title(f"Actuator chatter after arrival, {where}")
        for ax in axes[:, column]:
            ax.set_xlabel(label)
            ax.grid(alpha=0.3)
    handles, labels = [], []
    for ax in axes[:, 0]:
        for handle, text in zip(*ax.get_legend_handles_labels()):
            if text not in labels:
                handles.append(handle)
                labels.append(text)
    fig.legend(handles, labels, loc="outside lower center", ncols=3, fontsize=8)
    fig.suptitle(
        "Laws on the physical dynamics (roll damping from strip theory), against the "
        "plant's numerical minimum time"
    )
    return fig
