"""Figures from results: never runs a simulation itself, never selects a matplotlib backend.

Every function returns a `matplotlib.figure.Figure` built without pyplot, so it neither opens a
window nor changes a notebook's backend: show it in a notebook by leaving it as a cell's value,
write it with ``fig.savefig("roll.png")``.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
from matplotlib.figure import Figure

from plasma_fcs.units import DEG_PER_RAD, RAD_PER_DEG

__all__ = [
    "DPI",
    "PLASMA_COEFFICIENT",
    "plot_nominal",
    "save_png",
    "switching_curve_deg",
    "window_mean",
]

if TYPE_CHECKING:  # a type only: plotting must not pull in the simulator
    from plasma_fcs.runs.simulate import RunResult

#: Resolution of the PNGs the package writes, dots per inch.
DPI = 110
#: The plasma roll-moment coefficient, as every text and figure names it (not C_l_p: that is the
#: roll-damping derivative dC_l / d(p b / 2U)).
PLASMA_COEFFICIENT = "ΔC_l,plasma"


def save_png(fig: Figure, path: str | Path) -> None:
    """Write a figure as PNG at the package's resolution."""
    fig.savefig(path, format="png", dpi=DPI)


def switching_curve_deg(
    target_deg: float, authority_rad_s2: float, p_deg_s: np.ndarray
) -> np.ndarray:
    """Bank angle on the paper's on-off line, phi = phi_T - p |p| / (2a), deg, for rates in deg/s.

    Examples
    --------
    >>> switching_curve_deg(10.0, 0.2, np.array([0.0]))
    array([10.])
    """
    p = np.asarray(p_deg_s) * RAD_PER_DEG
    return target_deg - p * np.abs(p) / (2.0 * authority_rad_s2) * DEG_PER_RAD


def window_mean(time_s: np.ndarray, values: np.ndarray, window_s: float) -> np.ndarray:
    """Centred moving average over ``window_s`` (shorter at the ends), same length as ``values``.

    A bang-bang moment chatters at the sampling rate; its window average is what the wing feels.

    Examples
    --------
    >>> window_mean(np.arange(5.0), np.array([0.0, 2.0, 0.0, 2.0, 0.0]), 3.0)
    array([1.        , 0.66666667, 1.33333333, 0.66666667, 1.        ])
    """
    t = np.asarray(time_s, float)
    y = np.asarray(values, float)
    step = float(np.median(np.diff(t))) if len(t) > 1 else 1.0
    half = max(0, int(window_s / step / 2 + 1e-9))
    cumulative = np.concatenate(([0.0], np.cumsum(y)))
    lo = np.clip(np.arange(len(y)) - half, 0, len(y))
    hi = np.clip(np.arange(len(y)) + half + 1, 0, len(y))
    return (cumulative[hi] - cumulative[lo]) / (hi - lo)


def plot_nominal(result: RunResult) -> Figure:
    """The paper's nominal figure: phi(t), u(t) and p(t) beside the phase portrait.

    Parameters
    ----------
    result : RunResult
        A flown case (`plasma_fcs.runs.simulate`).

    Returns
    -------
    matplotlib.figure.Figure
        Left, stacked: bank angle with the target and T*, the command u (+1 left bank, -1 right
        bank), the roll rate. Right: the phase portrait with the switching curve.

    Examples
    --------
    >>> import io
    >>> from plasma_fcs import Case, simulate
    >>> fig = plot_nominal(simulate(Case()))
    >>> fig.axes[0].get_title(), fig.axes[-1].get_title()
    ('Roll 0 -> 10 deg at alpha = 12 deg', 'Phase portrait')
    >>> fig.savefig(io.BytesIO(), format="png")  # or fig.savefig("roll.png")
    """
    history = result.history
    target = float(history["target_deg"].iloc[0])
    t = history["time_s"].to_numpy()
    fig = Figure(figsize=(11, 5.6), layout="constrained")
    grid = fig.add_gridspec(3, 2, height_ratios=(2.0, 1.0, 1.2))
    ax_t = fig.add_subplot(grid[0, 0])
    ax_u = fig.add_subplot(grid[1, 0], sharex=ax_t)
    ax_p = fig.add_subplot(grid[2, 0], sharex=ax_t)
    ax_ph = fig.add_subplot(grid[:, 1])
    ax_t.plot(t, history["phi_deg"], label="phi (JSBSim, Python law)")
    ax_t.axhline(target, color="k", lw=0.8, ls=":", label=f"target {target:g} deg")
    if np.isfinite(result.minimum_time_s):
        ax_t.axvline(
            result.minimum_time_s,
            color="grey",
            lw=0.8,
            ls="--",
            label=f"T* = {result.minimum_time_s:.3f} s (minimum time)",
        )
    ax_t.set_ylabel("bank angle phi [deg]")
    ax_t.set_title(f"Roll 0 -> {target:g} deg at alpha = {result.case.alpha_deg:g} deg")
    ax_t.legend(loc="lower right", fontsize=8)
    ax_u.step(t, history["u"], where="post", color="tab:purple", lw=0.9)
    ax_u.set_yticks([-1, 0, 1])
    ax_u.set_ylim(-1.3, 1.3)
    ax_u.set_ylabel("command u")
    ax_u.set_title("Plasma command: +1 left bank, -1 right bank (bang-bang)", fontsize=9)
    ax_p.plot(t, history["p_deg_s"], color="tab:green")
    ax_p.set_ylabel("roll rate p [deg/s]")
    ax_p.set_title("Roll rate", fontsize=9)
    ax_p.set_xlabel("time [s]")
    for ax in (ax_t, ax_u, ax_p):
        ax.grid(alpha=0.3)

    p = history["p_deg_s"].to_numpy()
    span = max(abs(p).max(), 1e-6) * 1.15
    rates = np.linspace(-span, span, 201)
    ax_ph.plot(history["phi_deg"], p, label="phase line")
    ax_ph.plot(
        switching_curve_deg(target, result.authority_rad_s2, rates),
        rates,
        "k--",
        lw=1,
        label="switching curve (on-off line)",
    )
    ax_ph.plot([target], [0.0], "ko", ms=4, label="target at rest")
    ax_ph.set_xlabel("bank angle phi [deg]")
    ax_ph.set_ylabel("roll rate p [deg/s]")
    ax_ph.set_title("Phase portrait")
    ax_ph.legend(loc="lower left", fontsize=8)
    ax_ph.grid(alpha=0.3)
    return fig
