"""Figures of the free-flight results: never runs a simulation itself, never selects a backend
(matplotlib Figures built without pyplot, as plots.py)."""

from __future__ import annotations

import pandas as pd
from matplotlib.figure import Figure

__all__ = ["plot_levels_against_airspeed", "plot_trim_envelope"]


def plot_trim_envelope(table: pd.DataFrame) -> Figure:
    """alpha, elevator and throttle of the trimmed points against airspeed (`trim_sweep` table)."""
    ok = table[table["trimmed"]]
    fig = Figure(figsize=(6, 7), layout="tight")  # laid out when drawn
    axes = fig.subplots(3, 1, sharex=True)
    for ax, column, label in zip(
        axes, ("alpha_deg", "elevator_deg", "throttle"), ("alpha, deg", "elevator, deg", "throttle")
    ):
        ax.plot(ok["airspeed_m_s"], ok[column], "o-")
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
    for v in table.loc[~table["trimmed"], "airspeed_m_s"]:
        for ax in axes:
            ax.axvline(v, color="0.7", ls=":")
    axes[0].set_title("Plasma UAV trim envelope (level flight; dotted: no trim)")
    axes[-1].set_xlabel("airspeed, m/s")
    return fig


def plot_levels_against_airspeed(table: pd.DataFrame, name: str, flight_class: str) -> Figure:
    """The MIL-F-8785C Level of each criterion of a free-flight envelope against airspeed (4:
    beyond Level 3; ungraded criteria left out), and the trim's angle of attack beneath.

    Examples
    --------
    >>> frame = pd.DataFrame({"airspeed_m_s": [12.0, 15.0], "trim_alpha_deg": [8.6, 5.5],
    ...                       "criterion": ["tau_R", "tau_R"], "level": [1.0, float("nan")],
    ...                       "level_label": ["1", "beyond 3"]})
    >>> len(plot_levels_against_airspeed(frame, "uav", "I").axes)
    2
    """
    fig = Figure(figsize=(7, 6), layout="tight")  # laid out when drawn
    top, bottom = fig.subplots(2, 1, sharex=True, height_ratios=(2, 1))
    names = list(dict.fromkeys(table["criterion"]))
    for k, criterion in enumerate(names):
        rows = table[table["criterion"] == criterion]
        level = rows["level"].where(rows["level_label"] != "beyond 3", 4.0)
        if level.isna().all():
            continue  # not evaluated at any airspeed
        offset = (k - (len(names) - 1) / 2) * 0.05  # lines at one Level side by side
        top.plot(rows["airspeed_m_s"], level + offset, marker="o", ms=3, label=criterion)
    top.set_yticks([1, 2, 3, 4], ["1", "2", "3", "beyond 3"])
    top.set_ylim(4.5, 0.5)
    top.set_ylabel("Level")
    top.set_title(f"{name}: MIL-F-8785C Levels in free flight, Class {flight_class}")
    top.grid(alpha=0.3)
    if top.get_legend_handles_labels()[0]:
        top.legend(fontsize=7, loc="lower right")
    else:  # no airspeed trimmed: an empty legend would be matplotlib's warning on the terminal
        top.text(0.5, 0.5, "no airspeed trimmed", transform=top.transAxes, ha="center")
    trims = table.drop_duplicates("airspeed_m_s")
    bottom.plot(trims["airspeed_m_s"], trims["trim_alpha_deg"], "o-")
    bottom.set_ylabel("trim alpha, deg")
    bottom.set_xlabel("airspeed, m/s")
    bottom.grid(alpha=0.3)
    return fig
