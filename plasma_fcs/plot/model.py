"""The report's own figures (the model's tables, held commands, paper against physical dynamics),
from results only: no simulation, no backend selected, each a `matplotlib.figure.Figure`."""

from __future__ import annotations

import numpy as np
from matplotlib.figure import Figure

from plasma_fcs.grading.flying_qualities import unwrapped_phi_deg
from plasma_fcs.plot.runs import PLASMA_COEFFICIENT
from plasma_fcs.vehicles import model_data

__all__ = ["plot_dynamics", "plot_hold", "plot_model", "ZOOM_S"]

#: The dynamics figure's zoom: the roll happens in the first seconds of the 40 s hold, s.
ZOOM_S = 1.5


def plot_model() -> Figure:
    """The model's C_z (plasma off and on) and ΔC_l,plasma tables, with the paper's stated points.

    Examples
    --------
    >>> fig = plot_model()
    >>> len(fig.axes)
    2
    """
    alpha, off = model_data.table(model_data.CZ_OFF)
    _, on = model_data.table(model_data.CZ_ON)
    _, clp = model_data.table(model_data.CLP)
    keep = (alpha >= -5) & (alpha <= 30)
    fig = Figure(figsize=(11, 4.2), layout="constrained")
    ax_z, ax_l = fig.subplots(1, 2)
    ax_z.plot(alpha[keep], off[keep], "k-", label="C_z plasma off")
    ax_z.plot(alpha[keep], on[keep], "tab:orange", label="C_z plasma on")
    ax_z.plot([12, 12], [0.705, 0.73], "rs", ms=6, label="paper: 0.705 / 0.73 at 12 deg")
    stall_off, stall_on = (alpha[keep][np.argmax(v[keep])] for v in (off, on))
    for stall, colour in ((stall_off, "k"), (stall_on, "tab:orange")):
        ax_z.axvline(stall, ls=":", color=colour, lw=1)
    ax_z.plot([], [], "k:", lw=1, label="stall angles (dotted)")
    ax_z.set_xlabel("angle of attack [deg]")
    ax_z.set_ylabel("C_z = F_z / (q S)")
    ax_z.set_title(f"Lift (reconstructed; stall {stall_off:g} deg, plasma {stall_on:g} deg)")
    ax_z.grid(alpha=0.3)
    ax_z.legend(loc="lower right", fontsize=8)
    k, factor = model_data.constant(model_data.STRIP_K), model_data.constant(model_data.CALIBRATION)
    ax_l.plot(
        alpha[keep],
        clp[keep],
        "tab:blue",
        label=f"{PLASMA_COEFFICIENT} shipped (strip theory x {factor:.3f})",
    )
    ax_l.plot(
        alpha[keep],
        clp[keep] / factor,
        "tab:blue",
        ls="--",
        lw=1,
        label=f"strip theory, k = {k:.4f}",
    )
    i12 = int(np.flatnonzero(alpha == 12.0)[0])
    ax_l.plot([12], [clp[i12]], "rs", ms=6, label="calibrated to R1 (T* = 1.5 s) at 12 deg")
    ax_l.set_xlabel("angle of attack [deg]")
    ax_l.set_ylabel(f"{PLASMA_COEFFICIENT}, left bank on")
    ax_l.set_yscale("log")
    ax_l.set_ylim(1e-4, 0.1)
    ax_l.set_title("Plasma roll-moment coefficient: large near 20 deg")
    ax_l.grid(alpha=0.3, which="both")
    ax_l.legend(loc="upper left", fontsize=8)
    return fig


def plot_hold(holds: dict) -> Figure:
    """Held full commands (the MIL-F-8785C step input): bank angle and roll rate.

    ``holds`` maps the command (+1.0, -1.0) to its history.
    """
    fig = Figure(figsize=(11, 3.8), layout="constrained")
    ax_phi, ax_p = fig.subplots(1, 2)
    for command, history in holds.items():
        label = "left bank held (u = +1)" if command > 0 else "right bank held (u = -1)"
        ax_phi.plot(history["time_s"], unwrapped_phi_deg(history), label=label)
        ax_p.plot(history["time_s"], history["p_deg_s"], label=label)
    ax_phi.set_xlabel("time [s]")
    ax_phi.set_ylabel("bank angle change [deg]")
    ax_phi.set_title("Bank angle under a held full command")
    ax_p.set_xlabel("time [s]")
    ax_p.set_ylabel("roll rate p [deg/s]")
    ax_p.set_title("No roll damping: the rate never levels off")
    for ax in (ax_phi, ax_p):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return fig


def plot_dynamics(paper, physical, physical_holds: dict, tau_s: float) -> Figure:
    """Paper against physical dynamics: the nominal roll, and the held full command (zoomed on
    its first `ZOOM_S` seconds, the whole record in an inset), with the fitted tau_R marked."""
    fig = Figure(figsize=(11, 4.2), layout="constrained")
    ax_t, ax_p = fig.subplots(1, 2)
    for result, label in (
        (paper, "paper dynamics (no roll damping)"),
        (physical, f"physical (roll damping, plasma lag {physical.case.lag_s:g} s)"),
    ):
        ax_t.plot(result.history["time_s"], result.history["phi_deg"], label=label)
    ax_t.axhline(10.0, color="grey", ls=":", lw=0.8, label="target 10 deg")
    ax_t.set_xlabel("time [s]")
    ax_t.set_ylabel("bank angle phi [deg]")
    ax_t.set_title("0 -> 10 deg at alpha = 12 deg, the paper's law")
    held = physical_holds[1.0]
    t, p = held["time_s"].to_numpy(), held["p_deg_s"].to_numpy()
    zoom = t <= ZOOM_S
    ax_p.plot(t[zoom], p[zoom], label="physical, left bank held")
    steady = float(np.median(p[len(p) // 2 :]))
    ax_p.axhline(steady, color="grey", ls=":", lw=0.8, label=f"steady rate {steady:.2f} deg/s")
    if np.isfinite(tau_s):
        ax_p.axvline(
            tau_s,
            color="tab:red",
            ls="--",
            lw=0.8,
            label=f"tau_R = {tau_s:.3f} s (fit, section 'Roll-mode time constant')",
        )
    ax_p.set_xlim(0, ZOOM_S)
    ax_p.set_xlabel("time [s]")
    ax_p.set_ylabel("roll rate p [deg/s]")
    ax_p.set_title(f"Held full command, first {ZOOM_S:g} s: the rate levels off")
    inset = ax_p.inset_axes((0.5, 0.12, 0.45, 0.35))
    inset.plot(t[::20], p[::20], lw=0.8)
    inset.set_title(f"whole {t[-1]:.0f} s hold", fontsize=7)
    inset.tick_params(labelsize=6)
    for ax in (ax_t, ax_p):
        ax.grid(alpha=0.3)
    ax_t.legend(fontsize=8, loc="lower right")
    ax_p.legend(fontsize=7, loc="upper left")
    return fig
