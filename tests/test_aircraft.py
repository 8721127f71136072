"""The aircraft XML holds every fact the paper states, and JSBSim loads it cleanly."""

from __future__ import annotations

import math

import numpy as np
import pytest
from conftest import AREA_M2, IXX_KG_M2, QBAR_PA, SPAN_M, xml_table, xml_value

from plasma_fcs.fdm.rig import Rig

# The tolerance on the two stated lift points.
CZ_TOL = 0.005


def test_lift_at_12_deg_matches_the_paper():
    alpha, off = xml_table("aero/coefficient/Cz-off")
    _, on = xml_table("aero/coefficient/Cz-on")
    i = int(np.flatnonzero(alpha == 12.0)[0])
    assert off[i] == pytest.approx(0.705, abs=CZ_TOL)
    assert on[i] == pytest.approx(0.73, abs=CZ_TOL)
    assert (on[i] - off[i]) / off[i] == pytest.approx(0.0356, abs=0.002)  # "+3.56 %"


@pytest.mark.parametrize(
    "name", ["aero/coefficient/Cz-off", "aero/coefficient/Cz-on", "aero/coefficient/Clp-plasma"]
)
def test_tables_are_odd_and_cover_plus_minus_30_deg(name):
    alpha, value = xml_table(name)
    assert alpha.min() <= -30 and alpha.max() >= 30
    assert np.array_equal(alpha, -alpha[::-1])
    np.testing.assert_allclose(value, -value[::-1], atol=1e-12)
    assert np.all(np.diff(alpha) > 0)


def test_plasma_delays_stall_by_3_deg_and_the_increment_peaks_near_20_deg():
    alpha, off = xml_table("aero/coefficient/Cz-off")
    _, on = xml_table("aero/coefficient/Cz-on")
    positive = (alpha >= 0) & (alpha <= 30)
    stall_off = alpha[positive][np.argmax(off[positive])]
    stall_on = alpha[positive][np.argmax(on[positive])]
    assert stall_on - stall_off == 3.0
    assert 15.0 <= stall_off <= 18.0  # AR-3 tunnel model: 2-D stall plus ~4 deg induced angle
    peak = alpha[positive][np.argmax((on - off)[positive])]
    assert 18.0 <= peak <= 21.0


def test_lift_is_nearly_linear_below_stall():
    alpha, off = xml_table("aero/coefficient/Cz-off")
    low = (alpha > 0) & (alpha <= 12)
    slope_per_deg = off[low] / alpha[low]
    # within 2 % of the slope through the stated 12-deg point, 0.705 / 12 per deg
    np.testing.assert_allclose(slope_per_deg, 0.705 / 12, rtol=0.02)


def test_clp_is_strip_theory_times_the_r1_calibration():
    alpha, off = xml_table("aero/coefficient/Cz-off")
    _, on = xml_table("aero/coefficient/Cz-on")
    _, clp = xml_table("aero/coefficient/Clp-plasma")
    # Hand-derived strip factor: each 0.75 m bank centred on its semi-span, arm 0.75 m.
    k = (0.75 * 0.3) * 0.75 / (AREA_M2 * SPAN_M)
    assert xml_value("aero/plasma/strip-theory-k") == pytest.approx(k, rel=1e-5)
    calibration = xml_value("aero/plasma/calibration-factor")
    np.testing.assert_allclose(clp, calibration * k * (on - off), atol=2e-7)
    # R1 calibration: T* = 2 sqrt(dphi Ix / M) = 1.5 s for 10 deg at 12 deg.
    i = int(np.flatnonzero(alpha == 12.0)[0])
    moment = clp[i] * QBAR_PA * AREA_M2 * SPAN_M
    assert 2 * math.sqrt(math.radians(10) * IXX_KG_M2 / moment) == pytest.approx(1.5, abs=1e-3)


def test_jsbsim_loads_the_model_without_warnings_and_reads_the_paper_numbers():
    rig = Rig(alpha_deg=12.0, airspeed_m_s=15.0, dt_s=0.001)
    assert rig.warnings == []
    assert rig.ixx_kg_m2 == pytest.approx(IXX_KG_M2, rel=1e-7)
    assert rig.qbar_Pa == pytest.approx(QBAR_PA, rel=1e-4)  # JSBSim's sea-level density
    assert rig.span_m == pytest.approx(SPAN_M, rel=1e-9)
    # 4 dphi Ix / T*^2 for dphi = 10 deg, T* = 1.5 s, with JSBSim's qbar
    assert rig.nominal_moment_Nm == pytest.approx(4 * math.radians(10) * 4.05 / 1.5**2, rel=1e-4)
