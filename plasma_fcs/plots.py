"""Figures from results: never runs a simulation itself.

Uses matplotlib's non-interactive Agg backend, so it works on a machine with no screen.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from typing import TYPE_CHECKING  # noqa: E402

from .units import DEG_PER_RAD, RAD_PER_DEG  # noqa: E402

if TYPE_CHECKING:  # a type only: plotting must not pull in the simulator
    from .simulate import RunResult


def switching_curve_deg(target_deg: float, authority_rad_s2: float,
                        p_deg_s: np.ndarray) -> np.ndarray:
    """Bank angle on the paper's on-off line, phi = phi_T - p |p| / (2a), deg, for rates in deg/s."""
    p = np.asarray(p_deg_s) * RAD_PER_DEG
    return target_deg - p * np.abs(p) / (2.0 * authority_rad_s2) * DEG_PER_RAD


def plot_nominal(result: RunResult, path: Path) -> None:
    """Write the paper's nominal figure: phi(t), and the phase portrait with the switching curve.

    Parameters
    ----------
    result : RunResult
        A flown case.
    path : Path
        PNG file to write.
    """
    history = result.history
    target = float(history["target_deg"].iloc[0])
    fig, (ax_t, ax_ph) = plt.subplots(1, 2, figsize=(11, 4.2), constrained_layout=True)
    ax_t.plot(history["time_s"], history["phi_deg"], label="phi (JSBSim, Python law)")
    ax_t.axhline(target, color="k", lw=0.8, ls=":", label="target")
    ax_t.axvline(result.minimum_time_s, color="grey", lw=0.8, ls="--",
                 label=f"T* = {result.minimum_time_s:.3f} s")
    ax_t.set_xlabel("time [s]")
    ax_t.set_ylabel("bank angle phi [deg]")
    ax_t.set_title(f"Roll 0 -> {target:g} deg at alpha = {result.case.alpha_deg:g} deg")
    ax_t.legend(loc="lower right")
    ax_t.grid(alpha=0.3)

    p = history["p_deg_s"].to_numpy()
    span = max(abs(p).max(), 1e-6) * 1.15
    rates = np.linspace(-span, span, 201)
    ax_ph.plot(history["phi_deg"], p, label="phase line")
    ax_ph.plot(switching_curve_deg(target, result.authority_rad_s2, rates), rates, "k--", lw=1,
               label="switching curve (on-off line)")
    ax_ph.plot([target], [0.0], "ko", ms=4)
    ax_ph.set_xlabel("bank angle phi [deg]")
    ax_ph.set_ylabel("roll rate p [deg/s]")
    ax_ph.set_title("Phase portrait")
    ax_ph.legend(loc="lower left")
    ax_ph.grid(alpha=0.3)
    fig.savefig(path, format="png", dpi=110)
    plt.close(fig)
