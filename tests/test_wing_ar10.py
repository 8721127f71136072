"""The AR-10 reading of the tunnel data (aircraft plasma_wing_ar10, ``--wing ar10``) against
Helmbold's formula, strip theory and the R1 calibration."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest
from conftest import AREA_M2, IXX_KG_M2, QBAR_PA, SPAN_M, SPEED_M_S

from plasma_fcs.fdm.rig import Rig
from plasma_fcs.runs.case import Case
from plasma_fcs.runs.simulate import simulate
from plasma_fcs.vehicles import model_data

#: The issue's bound on the AR-10 slope against Helmbold's.
HELMBOLD_REL = 0.005
#: Damping and time constant against strip theory (as tests/test_physical.py).
PHYSICS_REL = 0.02
#: Below 10 deg the separation sigmoids blend in less than 0.1 % of the (unscaled) post-stall
#: branch, so the increment is F times the tunnel's to within this.
ATTACHED_REL = 0.01
#: NACA 0015 section slope, /rad: 0.11 per deg (Sheldahl & Klimas, Re 1e6; DESIGN.md).
SECTION_SLOPE_PER_RAD = 0.11 * 180 / math.pi


def helmbold(aspect: float, a0: float = SECTION_SLOPE_PER_RAD) -> float:
    """Helmbold's lift slope of a straight wing, /rad."""
    k = a0 / (math.pi * aspect)
    return a0 / (math.sqrt(1 + k * k) + k)


def table(name: str, wing: str):
    return model_data.table(name, wing)


def slope_per_rad(wing: str) -> float:
    """Least-squares slope of C_z,off through the origin over 0..8 deg, /rad."""
    alpha, cz = table("aero/coefficient/Cz-off", wing)
    mask = (alpha >= 0) & (alpha <= 8)
    x = np.radians(alpha[mask])
    return float(x @ cz[mask] / (x @ x))


def test_ar10_slope_is_helmbolds_and_ar3_keeps_the_tunnels():
    assert slope_per_rad("ar10") == pytest.approx(helmbold(10.0), rel=HELMBOLD_REL)
    assert slope_per_rad("ar3") == pytest.approx(helmbold(3.0), rel=HELMBOLD_REL)


def test_the_plasma_increment_is_converted_by_the_same_factor():
    factor = slope_per_rad("ar10") / slope_per_rad("ar3")
    alpha, off3 = table("aero/coefficient/Cz-off", "ar3")
    _, on3 = table("aero/coefficient/Cz-on", "ar3")
    _, off10 = table("aero/coefficient/Cz-off", "ar10")
    _, on10 = table("aero/coefficient/Cz-on", "ar10")
    attached = (alpha > 0) & (alpha <= 10)
    np.testing.assert_allclose(
        (on10 - off10)[attached], factor * (on3 - off3)[attached], rtol=ATTACHED_REL
    )


def test_the_ar10_table_is_recalibrated_to_r1():
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001, wing="ar10")
    assert rig.warnings == []
    # T* = 2 sqrt(dphi Ix / M) = 1.5 s for 10 deg at 12 deg, as the paper says
    t_star = 2 * math.sqrt(math.radians(10.0) * IXX_KG_M2 / rig.nominal_moment_Nm)
    assert t_star == pytest.approx(1.5, abs=1e-3)
    # the calibration over strip theory, by hand: C_lp(R1) / (k dC_z(12 deg))
    alpha, off = table("aero/coefficient/Cz-off", "ar10")
    _, on = table("aero/coefficient/Cz-on", "ar10")
    i = int(np.flatnonzero(alpha == 12.0)[0])
    k = (0.75 * 0.3) * 0.75 / (AREA_M2 * SPAN_M)
    clp_r1 = 4 * math.radians(10.0) * IXX_KG_M2 / 1.5**2 / (QBAR_PA * AREA_M2 * SPAN_M)
    assert model_data.constant("aero/plasma/calibration-factor", "ar10") == pytest.approx(
        clp_r1 / (k * (on[i] - off[i])), rel=1e-4
    )  # tables and factor written to 6 decimals


@pytest.mark.parametrize("alpha_deg", [4.0, 8.0])
def test_ar10_roll_damping_is_strip_theory_with_helmbolds_slope(alpha_deg):
    damping = -helmbold(10.0) / 6 * QBAR_PA * AREA_M2 * SPAN_M**2 / (2 * SPEED_M_S)
    rig = Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical", wing="ar10")
    assert rig.roll_damping_Nm_s() == pytest.approx(damping, rel=PHYSICS_REL)
    ar3 = Rig(alpha_deg=alpha_deg, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical")
    assert ar3.roll_time_constant_s() / rig.roll_time_constant_s() == pytest.approx(
        helmbold(10.0) / helmbold(3.0), rel=PHYSICS_REL
    )


def test_wing_reaches_the_case_and_the_command_line(tmp_path):
    result = simulate(Case(wing="ar10", dynamics="physical", plasma_lag_s=0.0))
    assert result.roll_time_constant_s == pytest.approx(
        Rig(
            alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001, dynamics="physical", wing="ar10"
        ).roll_time_constant_s(),
        rel=1e-12,
    )
    run = subprocess.run(
        [sys.executable, "-m", "plasma_fcs", "simulate", "--wing", "ar7"],
        capture_output=True,
        text=True,
        timeout=120,
        cwd=tmp_path,
    )
    assert run.returncode == 2 and "--wing" in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1
