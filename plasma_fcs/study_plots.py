"""The paper's study figures, rebuilt from study results (no simulation here): Figs. MC1, MC2,
disturbance and TVphi."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from typing import TYPE_CHECKING  # noqa: E402

from .flying_qualities import PAPER_T63_BOUND_S as PAPER_LEVEL3_T63_S  # noqa: E402
from .plots import switching_curve_deg  # noqa: E402

if TYPE_CHECKING:  # a type only: plotting must not pull in the simulator
    from .study_results import StudyResult

DPI = 110


def _phase_axes(ax, target_deg: float, authority_rad_s2: float, p_max_deg_s: float) -> None:
    rates = np.linspace(-1.15 * p_max_deg_s, 1.15 * p_max_deg_s, 201)
    ax.plot(switching_curve_deg(target_deg, authority_rad_s2, rates), rates, "k--", lw=1,
            label="switching curve (nominal)")
    ax.set_xlabel("bank angle phi [deg]")
    ax.set_ylabel("roll rate p [deg/s]")
    ax.grid(alpha=0.3)


def plot_montecarlo(result: StudyResult, path: Path) -> None:
    """Fig. MC1: every Monte Carlo phi(t) and phase line, the nominal run on top."""
    study = result.study
    fig, (ax_t, ax_ph) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    nominal = result.metrics[result.metrics["label"] == "nominal"]["index"].iloc[0]
    p_max = 1e-6
    for index, history in result.histories.groupby("index", sort=True):
        is_nominal = index == nominal
        style = dict(color="k", lw=1.6, zorder=3, label="nominal") if is_nominal else dict(
            color="tab:blue", lw=0.5, alpha=0.35)
        ax_t.plot(history["time_s"], history["phi_deg"], **style)
        ax_ph.plot(history["phi_deg"], history["p_deg_s"], **style)
        p_max = max(p_max, float(np.abs(history["p_deg_s"]).max()))
    ax_t.axhline(study.target_deg, color="grey", lw=0.8, ls=":")
    ax_t.set_xlabel("time [s]")
    ax_t.set_ylabel("bank angle phi [deg]")
    ax_t.set_title(f"Monte Carlo: {study.runs} runs, moment in [{1 - study.spread:g}, "
                   f"{1 + study.spread:g}] x nominal")
    ax_t.grid(alpha=0.3)
    ax_t.legend(loc="lower right")
    _phase_axes(ax_ph, study.target_deg, result.authority_rad_s2[study.alpha_deg], p_max)
    ax_ph.set_title("Phase lines")
    ax_ph.legend(loc="lower left")
    fig.savefig(path, format="png", dpi=DPI)
    plt.close(fig)


def plot_sweep(result: StudyResult, path: Path) -> None:
    """Fig. MC2: t63 error bars against target (at one alpha) and against alpha (one target)."""
    study = result.study
    table = result.sweep_table()
    lines = [(table[table["alpha_deg"] == study.target_alpha_deg].sort_values("target_deg"),
              "target_deg", f"target bank angle [deg] (alpha = {study.target_alpha_deg:g} deg)"),
             (table[table["target_deg"] == study.alpha_target_deg].sort_values("alpha_deg"),
              "alpha_deg", f"angle of attack [deg] (target = {study.alpha_target_deg:g} deg)")]
    lines = [line for line, source in zip(lines, (study.targets_deg, study.alphas_deg)) if source]
    fig, axes = plt.subplots(1, len(lines), figsize=(5.5 * len(lines), 4.2),
                             constrained_layout=True, squeeze=False)
    for ax, (rows, column, label) in zip(axes[0], lines):
        x = rows[column].to_numpy()
        mean = rows["t63_mean_s"].to_numpy()
        ax.errorbar(x, mean, yerr=[mean - rows["t63_min_s"], rows["t63_max_s"] - mean],
                    fmt="o", ms=4, capsize=3, lw=1, label="Monte Carlo mean, min-max")
        ax.errorbar(x, mean, yerr=rows["t63_std_s"].to_numpy(), fmt="none", lw=3, alpha=0.5,
                    label="+- 1 std")
        ax.plot(x, rows["t63_nominal_s"], "k.", ms=3, label="nominal")
        ax.axhline(PAPER_LEVEL3_T63_S, color="tab:red", ls="--", lw=1,
                   label="MIL-F-8785C Level 3 (10 s)")
        ax.set_yscale("log")
        ax.set_xlabel(label)
        ax.set_ylabel("t63: time to 63.2 % of the command [s]")
        ax.grid(alpha=0.3, which="both")
        ax.legend(loc="upper left", fontsize=8)
    fig.suptitle(f"Paper's 'roll-mode time constant' (t63), {study.runs} runs per point, "
                 f"spread {study.spread:g}")
    fig.savefig(path, format="png", dpi=DPI)
    plt.close(fig)


def plot_disturbance(result: StudyResult, path: Path) -> None:
    """The paper's disturbance figure: moment, phi(t) and phase line at each frequency."""
    study = result.study
    nominal = result.history_of(0)
    perturbed = result.metrics[result.metrics["label"] != "nominal"]
    fig, axes = plt.subplots(len(perturbed), 3, figsize=(13, 3.4 * len(perturbed)),
                             constrained_layout=True, squeeze=False)
    authority = result.authority_rad_s2[study.alpha_deg]
    for row_axes, (_, row) in zip(axes, perturbed.iterrows()):
        history = result.history_of(int(row["index"]))
        ax_m, ax_t, ax_ph = row_axes
        ax_m.plot(history["time_s"], history["roll_moment_Nm"], lw=0.6, label=row["label"])
        ax_m.plot(nominal["time_s"], nominal["roll_moment_Nm"], "k", lw=0.6, alpha=0.5,
                  label="nominal")
        ax_m.set_xlabel("time [s]")
        ax_m.set_ylabel("plasma roll moment [N m]")
        ax_m.set_title(f"+-{100 * study.amplitude:g} % at {row['sine_freq_hz']:g} Hz")
        ax_t.plot(nominal["time_s"], nominal["phi_deg"], "k", lw=1, label="nominal")
        ax_t.plot(history["time_s"], history["phi_deg"], "tab:orange", lw=1, ls="--",
                  label=row["label"])
        ax_t.set_xlabel("time [s]")
        ax_t.set_ylabel("bank angle phi [deg]")
        ax_ph.plot(nominal["phi_deg"], nominal["p_deg_s"], "k", lw=1, label="nominal")
        ax_ph.plot(history["phi_deg"], history["p_deg_s"], "tab:orange", lw=1, ls="--",
                   label=row["label"])
        _phase_axes(ax_ph, study.target_deg, authority,
                    float(np.abs(history["p_deg_s"]).max()))
        for ax in row_axes:
            ax.grid(alpha=0.3)
            ax.legend(loc="best", fontsize=8)
    fig.savefig(path, format="png", dpi=DPI)
    plt.close(fig)


def plot_series(result: StudyResult, path: Path) -> None:
    """Fig. TVphi: the commands and the bank angle, nominal and perturbed."""
    fig, ax = plt.subplots(figsize=(10, 4.2), constrained_layout=True)
    nominal = result.history_of(0)
    ax.step(nominal["time_s"], nominal["target_deg"], where="post", color="grey", lw=1,
            label="command")
    styles = (dict(color="k", ls="-"), dict(color="tab:orange", ls="--"))
    for (_, row), style in zip(result.metrics.iterrows(), styles):
        history = result.history_of(int(row["index"]))
        ax.plot(history["time_s"], history["phi_deg"], lw=1.2, label=row["label"], **style)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("bank angle phi [deg]")
    ax.set_title(f"Series of roll commands at alpha = {result.study.alpha_deg:g} deg")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    fig.savefig(path, format="png", dpi=DPI)
    plt.close(fig)


def plot_laws(result: StudyResult, path: Path) -> None:
    """Law comparison on the physical dynamics: arrival over the true minimum time, and the
    switch rate after arrival, against target (one alpha) and against alpha (one target)."""
    study = result.study
    table = result.law_table()
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), constrained_layout=True)
    lines = [(table[table["alpha_deg"] == study.target_alpha_deg], "target_deg",
              f"target [deg] (alpha = {study.target_alpha_deg:g} deg)"),
             (table[table["target_deg"] == study.alpha_target_deg], "alpha_deg",
              f"angle of attack [deg] (target = {study.alpha_target_deg:g} deg)")]
    for column, (rows, x, label) in enumerate(lines):
        for (law, lag), group in rows.groupby(["law", "plasma_lag_s"], sort=False):
            group = group.sort_values(x)
            style = "-" if lag == 0 else "--"
            name = f"{law}, lag {lag:g} s"
            axes[0, column].plot(group[x], group["arrival_over_minimum"], style, marker="o",
                                 ms=3, label=name)
            axes[1, column].plot(group[x], group["switch_rate_after_arrival_hz"], style,
                                 marker="o", ms=3, label=name)
        axes[0, column].axhspan(0.98, 1.02, color="tab:green", alpha=0.15, label="+-2 %")
        axes[0, column].set_ylabel("arrival / true minimum time")
        axes[1, column].axhline(2.0, color="tab:red", ls=":", lw=1, label="2 switches/s")
        axes[1, column].set_yscale("symlog", linthresh=1.0)
        axes[1, column].set_ylim(bottom=0.0)
        axes[1, column].set_ylabel("switches per second after arrival")
        for ax in axes[:, column]:
            ax.set_xlabel(label)
            ax.grid(alpha=0.3)
        axes[0, column].legend(fontsize=7)
    fig.suptitle("Laws on the physical dynamics (roll damping from strip theory)")
    fig.savefig(path, format="png", dpi=DPI)
    plt.close(fig)
