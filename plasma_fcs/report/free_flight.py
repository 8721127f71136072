"""The report's "free flight" section: the plasma UAV trimmed, its modes graded, its held roll.

`free_flight_report` flies everything the section needs and returns it as a `FreeFlightReport`
(sections, tables, figure writers, a JSON summary); `plasma_fcs.report.build` only places it.

* the trim envelope: FGTrim from 10 to 30 m/s in 2 m/s steps;
* the modes at 15 m/s (FGLinearization, cross-checked by the nonlinear fits) with their
  MIL-F-8785C Levels, against the rig's physical roll mode at the same angle of attack;
* the held full plasma command in free flight (elevator and throttle at trim) against the same
  command on the rig (physical dynamics, same angle of attack and airspeed).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import pandas as pd
from matplotlib.figure import Figure

from plasma_fcs.fdm.rig import Rig
from plasma_fcs.grading.flying_qualities import evaluate
from plasma_fcs.report.render import Section
from plasma_fcs.runs import free_flight
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate_hold
from plasma_fcs.vehicles.builtin import plasma_uav

__all__ = [
    "AIRSPEED_M_S",
    "envelope_caption",
    "ENVELOPE_M_S",
    "free_flight_report",
    "FreeFlightReport",
]

#: The trim envelope's airspeeds, m/s.
ENVELOPE_M_S = tuple(np.arange(10.0, 30.0 + 1e-9, 2.0))
#: Airspeed of the modes and the held roll, m/s: the UAV's reference airspeed (the paper's).
AIRSPEED_M_S = plasma_uav.reference_airspeed_m_s


@dataclass(frozen=True)
class FreeFlightReport:
    """What the report needs from free flight."""

    section: Section
    tables: dict[str, pd.DataFrame]
    #: name -> a callable that builds the Figure when it is drawn
    figures: dict[str, Callable[[], Figure]] = field(default_factory=dict)
    summary: dict = field(default_factory=dict)


def _plot_rolls(free: pd.DataFrame, rig: pd.DataFrame) -> Figure:
    fig = Figure(figsize=(7, 6), layout="tight")  # laid out when drawn
    a, b = fig.subplots(2, 1, sharex=True)
    for frame, label in ((free, "free flight (UAV)"), (rig, "rig, physical dynamics")):
        a.plot(frame["time_s"], frame["phi_deg"], label=label)
        b.plot(frame["time_s"], frame["p_deg_s"], label=label)
    if "beta_deg" in free:
        b.plot(free["time_s"], free["beta_deg"], "--", label="free flight: sideslip, deg")
    a.set_ylabel("bank angle, deg")
    b.set_ylabel("roll rate, deg/s")
    b.set_xlabel("time from the held full command, s")
    a.legend()
    b.legend()
    for ax in (a, b):
        ax.grid(True, alpha=0.3)
    return fig


def envelope_caption(envelope: pd.DataFrame) -> str:
    """The trim envelope's caption, from its table."""
    ok = envelope[envelope["trimmed"]]
    low, high = ok["airspeed_m_s"].min(), ok["airspeed_m_s"].max()
    top = float(ok.loc[ok["airspeed_m_s"] == high, "throttle"].iloc[0])
    failed = envelope.loc[~envelope["trimmed"], "airspeed_m_s"]
    below = (
        f"; at {', '.join(f'{v:g}' for v in failed)} m/s FGTrim finds no level flight (the "
        "wing's C_z table cannot carry the weight below its stall)"
        if len(failed)
        else ""
    )
    return f"Level trim from {low:g} to {high:g} m/s, throttle {top:.0%} at {high:g} m/s{below}."


def _fly(flight_class: str, categories, speed_range: str | None = None) -> dict:
    """Everything the section shows, flown: its frames and numbers (plain values, so that the
    report's memo keeps them for ``--resume``); ``speed_range`` the report's (Classes III and
    IV: their roll performance's row of Tables IXb and IXf)."""
    envelope = free_flight.trim_sweep(ENVELOPE_M_S)
    check = free_flight.modes_check(AIRSPEED_M_S)
    vehicle = free_flight.uav(AIRSPEED_M_S)
    alpha = vehicle.trim.alpha_deg
    grades = free_flight.grade_free_flight(
        vehicle, flight_class, categories, speed_range=speed_range
    )
    free_hold = free_flight.held_roll_history(vehicle)
    rig_case = Case(alpha_deg=alpha, airspeed_m_s=AIRSPEED_M_S, dynamics="physical")
    rig_hold = simulate_hold(rig_case, 1.0, free_flight.ROLL_HOLD_S)
    rig_rows = []
    for category in categories:
        for c in evaluate(rig_hold, flight_class, category, speed_range):
            if c.criterion in ("tau_R", "roll_performance"):
                rig_rows.append(
                    dict(c.to_dict(), category=category, level=c.level_label, vehicle="rig")
                )
    rig_table = pd.DataFrame(rig_rows)
    levels = pd.concat([grades.assign(vehicle="UAV, free flight"), rig_table], ignore_index=True)
    levels = levels[
        ["vehicle", "category", "criterion", "value", "unit", "level", "reference", "reason"]
    ]
    lin, fit = check.linear, check.fitted_dutch_roll
    modes = pd.DataFrame(
        [
            {
                "mode": "roll subsidence",
                "quantity": "tau_R, s",
                "linear": lin.roll_tau_s,
                "nonlinear fit": check.fitted_roll_tau_s,
            },
            {
                "mode": "spiral",
                "quantity": "root lambda_S, 1/s",
                "linear": lin.spiral_root_1_s,
                "nonlinear fit": check.fitted_spiral_root_1_s,
            },
            {
                "mode": "spiral",
                "quantity": "time to double, s",
                "linear": lin.spiral_time_to_double_s,
                "nonlinear fit": math.log(2) / check.fitted_spiral_root_1_s
                if check.fitted_spiral_root_1_s > 0
                else np.nan,
            },
            {
                "mode": "Dutch roll",
                "quantity": "zeta_d",
                "linear": lin.dutch_roll.zeta,
                "nonlinear fit": fit.zeta,
            },
            {
                "mode": "Dutch roll",
                "quantity": "omega_nd, rad/s",
                "linear": lin.dutch_roll.omega_rad_s,
                "nonlinear fit": fit.omega_rad_s,
            },
            {
                "mode": "Dutch roll",
                "quantity": "zeta_d omega_nd, rad/s",
                "linear": lin.dutch_roll.zeta_omega_rad_s,
                "nonlinear fit": fit.zeta_omega_rad_s,
            },
            {
                "mode": "short period",
                "quantity": "zeta / omega_n, rad/s",
                "linear": f"{lin.short_period.zeta:.3f} / {lin.short_period.omega_rad_s:.3f}",
                "nonlinear fit": np.nan,
            },
            {
                "mode": "phugoid",
                "quantity": "zeta / omega_n, rad/s",
                "linear": f"{lin.phugoid.zeta:.3f} / {lin.phugoid.omega_rad_s:.3f}",
                "nonlinear fit": np.nan,
            },
        ]
    )
    rig = Rig(alpha_deg=alpha, airspeed_m_s=AIRSPEED_M_S, dt_s=0.001, dynamics="physical")
    return {
        "envelope": envelope,
        "modes": modes,
        "levels": levels,
        "free_hold": free_hold[["time_s", "phi_deg", "p_deg_s", "psi_deg", "beta_deg"]],
        "rig_hold": rig_hold[["time_s", "phi_deg", "p_deg_s"]],
        "alpha_deg": float(alpha),
        "roll_tau_s": float(lin.roll_tau_s),
        "rig_tau_s": float(rig.roll_time_constant_s()),
        "dutch_roll_zeta": float(lin.dutch_roll.zeta),
        "spiral_time_to_double_s": float(lin.spiral_time_to_double_s),
        "trim_15": vehicle.trim.to_dict(),
        "modes_15": check.to_dict(),
    }


def free_flight_report(
    flight_class: str = "I", categories=("A", "B", "C"), memo=None, speed_range=None
) -> FreeFlightReport:
    """Fly the free-flight section's runs (through the report's ``memo``,
    `plasma_fcs.report.memo.RunMemo`: read back on ``--resume``) and return its content,
    graded at ``flight_class`` and, for Classes III and IV, ``speed_range`` (L, M, H; IV also
    VL)."""
    from plasma_fcs.plot.free_flight import plot_trim_envelope

    categories = tuple(categories)
    # a speed range joins the memo's key only when given: a report without one resumes as before
    key = (flight_class, categories) + (() if speed_range is None else (speed_range,))
    flown = (
        _fly(flight_class, categories, speed_range)
        if memo is None
        else memo.part("free_flight", key, lambda: _fly(flight_class, categories, speed_range))
    )
    envelope, modes, levels = flown["envelope"], flown["modes"], flown["levels"]
    free_hold, rig_hold = flown["free_hold"], flown["rig_hold"]
    alpha, rig_tau, roll_tau = flown["alpha_deg"], flown["rig_tau_s"], flown["roll_tau_s"]
    gap_pct = 100.0 * (roll_tau / rig_tau - 1.0)
    section = (
        Section("Free flight: the plasma wing on a small UAV")
        .p(
            "The wing, flying its own aspect ratio (10: the tunnel data converted by Helmbold's "
            "slope, induced drag with lifting line's e), with the rig's plasma banks, strip-theory "
            "roll damping brought to AVL's and C_mu scaling, on a 6.6 kg UAV (boom, horizontal tail with elevator, vertical tail with rudder, "
            "4 deg dihedral, tractor motor; no ailerons) in 6-DOF JSBSim. The configuration's "
            "derivatives are AVL's vortex lattice, cross-checked by AeroSandbox's "
            "(airframes/plasma_uav.toml, airframes/plasma_uav_derivatives.json). Level flight is JSBSim's own "
            "trim (FGTrim); the modes are its linearisation (FGLinearization), cross-checked by Prony "
            "fits of the nonlinear responses to a held-and-released plasma command (roll) and a rudder "
            "doublet (Dutch roll, spiral)."
        )
        .table(
            envelope[
                [
                    "airspeed_m_s",
                    "trimmed",
                    "alpha_deg",
                    "elevator_deg",
                    "throttle",
                    "udot_m_s2",
                    "wdot_m_s2",
                    "qdot_rad_s2",
                    "reason",
                ]
            ]
        )
        .figure("figures/trim_envelope.png", envelope_caption(envelope))
        .table(modes)
        .p(
            f"At {AIRSPEED_M_S:g} m/s (alpha {alpha:.2f} deg) the free-flight roll subsidence, "
            f"tau_R = {roll_tau:.3f} s, is the rig's I_x / (-L_p) = {rig_tau:.3f} s (physical "
            f"dynamics, same alpha) {gap_pct:+.1f} %: the wing's own damping dominates; the tail and "
            "the coupling with sideslip make the difference. What the rig cannot show is the other "
            "two lateral modes: a lightly damped Dutch roll (zeta_d = "
            f"{flown['dutch_roll_zeta']:.3f}) and a divergent spiral (time to double "
            f"{flown['spiral_time_to_double_s']:.1f} s). After "
            f"{free_flight.ROLL_HOLD_S:g} s of held full plasma command the UAV has banked "
            f"{free_hold['phi_deg'].iloc[-1]:.1f} deg and turned {free_hold['psi_deg'].iloc[-1]:.1f} "
            f"deg, the rig has rolled {rig_hold['phi_deg'].iloc[-1]:.1f} deg."
        )
        .table(
            # the UAV's rows, then the rig's: two short tables (free_flight_milspec.csv has both)
            levels[levels["vehicle"] != "rig"]
        )
        .table(levels[levels["vehicle"] == "rig"])
        .figure(
            "figures/free_flight_roll.png",
            "A held full plasma command from trim: free flight "
            "against the rig (physical dynamics, same alpha and airspeed; the rig's held-command rows "
            "above fit its first-order roll rate).",
        )
        .p(
            "Table VI and 3.3.1.4 are carried with a transcription caveat (milspec.py): their cells "
            "were checked against independent transcriptions, not against the specification's page."
        )
    )
    summary = {
        "trim_15": flown["trim_15"],
        "modes_15": flown["modes_15"],
        "levels": levels.replace({np.nan: None}).to_dict("records"),
    }
    return FreeFlightReport(
        section=section,
        tables={
            "free_flight_trim": envelope,
            "free_flight_modes": modes,
            "free_flight_milspec": levels,
        },
        figures={  # drawn only when written (`plasma_fcs.report.data.ReportData.add_figure`)
            "trim_envelope": lambda: plot_trim_envelope(envelope),
            "free_flight_roll": lambda: _plot_rolls(free_hold, rig_hold),
        },
        summary=summary,
    )
