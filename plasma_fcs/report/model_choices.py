"""The report's section on two modelling choices: the plasma authority against airspeed (C_mu
scaling or a constant coefficient) and the reading of the tunnel data (AR-3 as measured, or
converted to the AR-10 simulation wing by Helmbold's slope).

Every number is flown on JSBSim here, at alpha = 12 deg with the physical dynamics (strip theory
with roll damping, the default plasma lag 2 c / U): the nominal plasma moment M, the roll-mode
time constant tau_R = I_x / (-L_p), the steady roll rate and the time to a 30 deg bank under a
held full command from wings level, and the plant's minimum time for 0 -> 30 deg. ``python -m
plasma_fcs.report.model_choices`` prints the two tables as Markdown (the README quotes them).
"""

from __future__ import annotations

import math

import numpy as np
import pandas as pd

from plasma_fcs.execution.campaign import Execution
from plasma_fcs.fdm.rig import Rig
from plasma_fcs.grading.metrics import first_crossing_time
from plasma_fcs.report.render import Section, to_markdown
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.plant_minimum_time import plant_minimum_time
from plasma_fcs.runs.simulate import simulate_hold
from plasma_fcs.vehicles import model_data
from plasma_fcs.vehicles.actuator import PLASMA_SCALINGS

__all__ = [
    "airspeed_table",
    "ALPHA_DEG",
    "BANK_DEG",
    "both_tables",
    "held_roll",
    "main",
    "model_choices_section",
    "SPEEDS_M_S",
    "wing_table",
    "WINGS",
]

#: The airspeeds the issue asks about, m/s.
SPEEDS_M_S = (10.0, 15.0, 20.0, 30.0)
ALPHA_DEG = 12.0
#: The bank angle of the roll-performance column, deg (MIL-F-8785C Table IXa's Class I bank).
BANK_DEG = 30.0


def held_roll(case: Case, rig: Rig) -> tuple[float, float]:
    """(steady roll rate in deg/s, time to BANK_DEG in s) under a held full left-bank command."""
    a, tau = rig.nominal_authority_rad_s2, rig.roll_time_constant_s()
    # long enough for the bank at the linear model's steady rate a tau, and for the rate to settle
    duration = 1.5 * (math.radians(BANK_DEG) / (a * tau) + 10 * tau) + 1.0
    history = simulate_hold(case, 1.0, duration)
    time, phi = history["time_s"].to_numpy(), history["phi_deg"].to_numpy()
    return float(history["p_deg_s"].iloc[-1]), first_crossing_time(time, phi, BANK_DEG)


def _row(case: Case) -> dict:
    rig = Rig(
        alpha_deg=case.alpha_deg,
        airspeed_m_s=case.airspeed_m_s,
        dt_s=case.dt_s,
        dynamics="physical",
        plasma_scaling=case.plasma_scaling,
        aircraft=case.aircraft,
    )
    rate, t_bank = held_roll(case, rig)
    damping = rig.roll_damping_Nm_s()
    qbar, span, area = rig.qbar_Pa, rig.span_m, rig.area_m2
    return {
        "moment_Nm": rig.nominal_moment_Nm,
        "g": rig.increment_scale,
        "tau_R_s": rig.roll_time_constant_s(),
        # the damping derivative L_p / (qbar S b (b / 2U))
        "C_l_p": damping * 2 * case.airspeed_m_s / (qbar * area * span**2),
        "steady_rate_deg_s": rate,
        f"t_{BANK_DEG:g}deg_s": t_bank,
        "t_min_0_30deg_s": plant_minimum_time(
            math.radians(BANK_DEG), alpha_deg=case.alpha_deg, rig=rig
        ).time_s,
    }


def _rows(cases: list[Case], execution: Execution | None) -> list[dict]:
    """`_row` of each case: in this process, or spread over ``execution``'s workers (each row
    is its own fresh rig's: the same numbers either way, issue 22)."""
    if execution is None:
        return [_row(case) for case in cases]
    from plasma_fcs.execution.calls import map_rows

    return map_rows(_row, cases, execution, kind="model choices")


def _airspeed_cases(speeds_m_s) -> tuple[list, list[Case]]:
    points = [(scaling, speed) for scaling in PLASMA_SCALINGS for speed in speeds_m_s]
    cases = [
        Case(alpha_deg=ALPHA_DEG, airspeed_m_s=speed, dynamics="physical", plasma_scaling=scaling)
        for scaling, speed in points
    ]
    return points, cases


def _airspeed_frame(points: list, rows: list[dict]) -> pd.DataFrame:
    frame = [{"plasma_scaling": s, "airspeed_m_s": u, **row} for (s, u), row in zip(points, rows)]
    return pd.DataFrame(frame).drop(columns=["C_l_p"])


#: The two readings of the tunnel data the wing table compares.
WINGS = ("ar3", "ar10")


def _wing_cases() -> list[Case]:
    return [Case(alpha_deg=ALPHA_DEG, dynamics="physical", wing=wing) for wing in WINGS]


def _wing_frame(flown: list[dict]) -> pd.DataFrame:
    rows = []
    for wing, row in zip(WINGS, flown):
        alpha, cz = model_data.table("aero/coefficient/Cz-off", wing)
        mask = (alpha >= 0) & (alpha <= 8)
        x = np.radians(alpha[mask])
        rows.append(
            {
                "wing": wing,
                "lift_slope_per_rad": float(x @ cz[mask] / (x @ x)),
                "calibration": model_data.constant("aero/plasma/calibration-factor", wing),
                **{k: v for k, v in row.items() if k != "g"},
            }
        )
    return pd.DataFrame(rows)


def airspeed_table(speeds_m_s=SPEEDS_M_S, execution: Execution | None = None) -> pd.DataFrame:
    """Both plasma scalings across airspeed, AR-3 wing, physical dynamics at 12 deg
    (``execution``: the rows spread over its workers; None: flown here)."""
    points, cases = _airspeed_cases(speeds_m_s)
    return _airspeed_frame(points, _rows(cases, execution))


def wing_table(execution: Execution | None = None) -> pd.DataFrame:
    """The two readings of the tunnel data side by side, 15 m/s, physical dynamics at 12 deg
    (``execution`` as for `airspeed_table`)."""
    return _wing_frame(_rows(_wing_cases(), execution))


def both_tables(
    execution: Execution | None = None, speeds_m_s=SPEEDS_M_S
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(`airspeed_table`, `wing_table`), their rows flown as one map over ``execution``'s
    workers (issue 22: two maps one after the other left a core idle at the end of each); each
    row is its own fresh rig's, so the tables are those of the two calls, bit for bit."""
    points, cases = _airspeed_cases(speeds_m_s)
    rows = _rows(cases + _wing_cases(), execution)
    return _airspeed_frame(points, rows[: len(cases)]), _wing_frame(rows[len(cases) :])


def model_choices_section(
    speeds: pd.DataFrame | None = None, wings: pd.DataFrame | None = None
) -> Section:
    """The report section (computes both tables unless given)."""
    speeds = airspeed_table() if speeds is None else speeds
    wings = wing_table() if wings is None else wings
    bank = f"t_{BANK_DEG:g}deg_s"

    def at(scaling, speed, column):
        row = speeds[(speeds["plasma_scaling"] == scaling) & (speeds["airspeed_m_s"] == speed)]
        return float(row[column].iloc[0])

    low, high = min(SPEEDS_M_S), max(SPEEDS_M_S)
    ar3, ar10 = (wings[wings["wing"] == w].iloc[0] for w in WINGS)
    return (
        Section("Beyond the paper: plasma authority against airspeed, and the wing's aspect ratio")
        .p(
            "The tables are the paper's 15 m/s tunnel data. A DBD actuator's body force is fixed "
            "by its voltage and frequency, so its momentum coefficient C_mu = F' / (qbar c) falls "
            "as 1/qbar; by default (plasma scaling 'cmu') the plasma lift increment is scaled by "
            "g = min(C_mu / C_mu(15 m/s), 4), linear below a saturation at 7.5 m/s (an "
            "assumption, stated with its sources in the aircraft XML). The moment is then the "
            "same at every speed above 7.5 m/s, while the wing's roll damping grows as U. "
            "'constant' keeps the 15 m/s coefficient, and the moment grows as U^2."
        )
        .p(
            f"With C_mu scaling, from {low:g} to {high:g} m/s: tau_R falls from "
            f"{at('cmu', low, 'tau_R_s'):.3f} s to {at('cmu', high, 'tau_R_s'):.3f} s (as 1/U), "
            f"the steady roll rate under full plasma from "
            f"{at('cmu', low, 'steady_rate_deg_s'):.2f} to "
            f"{at('cmu', high, 'steady_rate_deg_s'):.2f} deg/s, and the time to a "
            f"{BANK_DEG:g} deg bank grows from {at('cmu', low, bank):.1f} s to "
            f"{at('cmu', high, bank):.1f} s: the faster the wing flies, the less the plasma "
            f"can roll it. With a constant coefficient the steady rate instead grows "
            f"({at('constant', low, 'steady_rate_deg_s'):.2f} to "
            f"{at('constant', high, 'steady_rate_deg_s'):.2f} deg/s) and the time to "
            f"{BANK_DEG:g} deg falls ({at('constant', low, bank):.1f} s to "
            f"{at('constant', high, bank):.1f} s), which a DBD actuator does not do. tau_R is "
            "the same for both (the plasma-off damping)."
        )
        .table(speeds)
        .p(
            f"The wing: the tables keep the AR-3 tunnel model's lift slope "
            f"({ar3['lift_slope_per_rad']:.2f} /rad), the paper's reading. Converted to the "
            f"aspect-ratio-10 simulation wing by Helmbold's slope "
            f"({ar10['lift_slope_per_rad']:.2f} /rad; plasma increment by the same factor, "
            f"ΔC_l,plasma recalibrated to R1, factor {ar10['calibration']:.3f} instead of "
            f"{ar3['calibration']:.3f}), the plasma moment at 12 deg is the same and the roll "
            f"damping is {ar10['C_l_p'] / ar3['C_l_p']:.2f} times stronger by strip theory: "
            f"tau_R {ar10['tau_R_s']:.3f} s against {ar3['tau_R_s']:.3f} s, steady rate "
            f"{ar10['steady_rate_deg_s']:.2f} against {ar3['steady_rate_deg_s']:.2f} deg/s. "
            "Strip theory over-predicts the damping of an AR-10 wing (lifting line: C_l_p about "
            "-0.64), so the AR-10 numbers bound the damping from above. plasma-fcs --wing ar10 "
            "flies this reading; the rest of this report flies the AR-3 one."
        )
        .table(wings)
    )


def main() -> None:
    """Print both tables as Markdown."""
    text = to_markdown("Model choices", [model_choices_section()])
    print(text)


if __name__ == "__main__":
    main()
